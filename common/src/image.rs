//! The image a stage renders: linear radiance per pixel, before any display
//! encoding.

use glam::DVec3;

use crate::encode::Display;

/// A width x height grid of linear RGB radiance, row 0 at the top, stored as 32-bit
/// floats.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    width: u32,
    height: u32,
    pixels: Vec<[f32; 3]>,
}

impl Image {
    /// A black image.
    pub fn new(width: u32, height: u32) -> Self {
        Image {
            width,
            height,
            pixels: vec![[0.0; 3]; width as usize * height as usize],
        }
    }

    /// A black image, or the number of bytes it needed if they cannot be allocated.
    pub fn try_new(width: u32, height: u32) -> Result<Self, usize> {
        let count = width as usize * height as usize;
        let bytes = count.saturating_mul(std::mem::size_of::<[f32; 3]>());
        let mut pixels = Vec::new();
        crate::allocator::fallibly(|| pixels.try_reserve_exact(count))
            .map_err(|_| bytes)?;
        pixels.resize(count, [0.0; 3]);
        Ok(Image {
            width,
            height,
            pixels,
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The radiance of pixel (x, y).
    pub fn get(&self, x: u32, y: u32) -> DVec3 {
        let [r, g, b] = self.pixels[self.index(x, y)];
        DVec3::new(f64::from(r), f64::from(g), f64::from(b))
    }

    /// Sets the radiance of pixel (x, y).
    pub fn set(&mut self, x: u32, y: u32, radiance: DVec3) {
        let index = self.index(x, y);
        self.pixels[index] = to_f32(radiance);
    }

    /// All pixels, row after row.
    pub fn pixels(&self) -> &[[f32; 3]] {
        &self.pixels
    }

    /// All pixels, mutably, row after row: for a renderer that fills them in
    /// parallel.
    pub fn pixels_mut(&mut self) -> &mut [[f32; 3]] {
        &mut self.pixels
    }

    /// The pixels as 8-bit RGB, row after row, each channel encoded as `display`
    /// says.
    pub fn to_rgb8(&self, display: Display) -> Vec<u8> {
        self.pixels
            .iter()
            .flatten()
            .map(|&channel| display.encode(channel))
            .collect()
    }

    /// [`Image::to_rgb8`], or the number of bytes it needed if they cannot be
    /// allocated.
    pub fn try_to_rgb8(&self, display: Display) -> Result<Vec<u8>, usize> {
        let mut bytes = Vec::new();
        self.rgb8_into(&mut bytes, display)?;
        Ok(bytes)
    }

    /// [`Image::to_rgb8`] into `bytes` (emptied first), which allocates only if
    /// their capacity is too small; the error is the number of bytes needed if they
    /// cannot be allocated.
    pub fn rgb8_into(
        &self,
        bytes: &mut Vec<u8>,
        display: Display,
    ) -> Result<(), usize> {
        let count = self.pixels.len().saturating_mul(3);
        bytes.clear();
        crate::allocator::fallibly(|| bytes.try_reserve_exact(count))
            .map_err(|_| count)?;
        bytes.extend(
            self.pixels
                .iter()
                .flatten()
                .map(|&channel| display.encode(channel)),
        );
        Ok(())
    }

    /// The pixels' channels in one run, `r, g, b` after `r, g, b`, without copying
    /// them.
    pub fn into_channels(self) -> Vec<f32> {
        self.pixels.into_flattened()
    }

    /// The mean radiance over the image.
    pub fn mean(&self) -> DVec3 {
        let sum: DVec3 = self
            .pixels
            .iter()
            .map(|&[r, g, b]| DVec3::new(r.into(), g.into(), b.into()))
            .sum();
        sum / self.pixels.len().max(1) as f64
    }

    fn index(&self, x: u32, y: u32) -> usize {
        assert!(
            x < self.width && y < self.height,
            "pixel ({x}, {y}) is outside the image"
        );
        y as usize * self.width as usize + x as usize
    }
}

/// A radiance as the image stores it. A value beyond the range of `f32` becomes the
/// largest `f32` of its sign rather than an infinity, so that no file ever holds
/// one.
pub fn to_f32(radiance: DVec3) -> [f32; 3] {
    radiance.to_array().map(saturate)
}

fn saturate(value: f64) -> f32 {
    let largest = f64::from(f32::MAX);
    value.clamp(-largest, largest) as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radiance_beyond_f32_saturates_and_the_rest_is_kept() {
        let stored = to_f32(DVec3::new(1e308, -1e300, 0.25));
        assert_eq!(stored, [f32::MAX, -f32::MAX, 0.25]);
        assert_eq!(to_f32(DVec3::splat(f64::INFINITY)), [f32::MAX; 3]);
        let ordinary = DVec3::new(0.1, 3.0e38, 1e-40);
        assert_eq!(
            to_f32(ordinary),
            [0.1f64 as f32, 3.0e38f64 as f32, 1e-40f64 as f32]
        );
    }

    #[test]
    fn the_8_bit_and_linear_views_hold_every_channel() {
        let mut image = Image::new(2, 1);
        image.set(1, 0, DVec3::new(0.5, 1.0, 2.0));
        let linear = Display::linear();
        assert_eq!(image.try_to_rgb8(linear), Ok(image.to_rgb8(linear)));
        assert_eq!(image.to_rgb8(linear), vec![0, 0, 0, 128, 255, 255]);
        assert_eq!(image.into_channels(), vec![0.0, 0.0, 0.0, 0.5, 1.0, 2.0]);
    }
}
