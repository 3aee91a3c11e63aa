//! The image a stage renders: linear radiance per pixel, before any display encoding.

use glam::DVec3;

use crate::encode;

/// A width x height grid of linear RGB radiance, row 0 at the top, stored as 32-bit floats.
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
        pixels.try_reserve_exact(count).map_err(|_| bytes)?;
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

    /// All pixels, mutably, row after row: for a renderer that fills them in parallel.
    pub fn pixels_mut(&mut self) -> &mut [[f32; 3]] {
        &mut self.pixels
    }

    /// The pixels as 8-bit RGB, row after row: clamped to [0, 1], encoded for a display of the
    /// given gamma, quantised.
    pub fn to_rgb8(&self, gamma: f64) -> Vec<u8> {
        self.pixels
            .iter()
            .flatten()
            .map(|&channel| encode::channel(channel, gamma))
            .collect()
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

/// A radiance as the image stores it.
pub fn to_f32(radiance: DVec3) -> [f32; 3] {
    [radiance.x as f32, radiance.y as f32, radiance.z as f32]
}
