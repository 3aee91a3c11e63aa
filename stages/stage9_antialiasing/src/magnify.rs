//! A magnifying glass for the book's figures: part of the image, each pixel drawn
//! as a block.
//!
//! Aliasing is a matter of single pixels, too small to see in a 512 x 512 figure.
//! With `--magnify K`, the stage draws the part of the image one K-th as wide and
//! high, starting at `--magnify-at`, with each of its pixels repeated K x K times:
//! the very pixels of the full image (the same paths, the same random numbers),
//! only larger.

use common::CameraRays;

/// Which part of the image to draw, and how much larger.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Magnifier {
    /// How many times larger: each pixel becomes a block of `factor` x `factor`.
    pub factor: u32,
    /// The top-left corner of the part drawn, as fractions of the image's width and
    /// height.
    pub at: (f64, f64),
}

impl Magnifier {
    /// The pixel of the full image that pixel (x, y) of the magnified one shows.
    pub fn source(&self, camera: &CameraRays, x: u32, y: u32) -> (u32, u32) {
        let (width, height) = camera.size();
        let k = f64::from(self.factor);
        // The window's corner, kept inside the image.
        let x0 = (self.at.0 * width).min(width - width / k).max(0.0).floor() as u32;
        let y0 = (self.at.1 * height)
            .min(height - height / k)
            .max(0.0)
            .floor() as u32;
        (x0 + x / self.factor, y0 + y / self.factor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::Camera;

    #[test]
    fn each_pixel_of_the_window_becomes_a_block() {
        let camera = Camera::course().rays(512, 512);
        let glass = Magnifier {
            factor: 8,
            at: (0.25, 0.5),
        };
        assert_eq!(glass.source(&camera, 0, 0), (128, 256));
        assert_eq!(glass.source(&camera, 7, 7), (128, 256));
        assert_eq!(glass.source(&camera, 8, 15), (129, 257));
        assert_eq!(glass.source(&camera, 511, 511), (191, 319));
    }

    #[test]
    fn the_window_stays_inside_the_image() {
        let camera = Camera::course().rays(64, 40);
        let glass = Magnifier {
            factor: 4,
            at: (1.0, 1.0),
        };
        assert_eq!(glass.source(&camera, 63, 39), (63, 39));
    }
}
