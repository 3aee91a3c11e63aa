//! The scene of chapter 9: chapter 8's, with a Gaussian pixel filter.

use common::{Filter, Scene};

/// The standard deviation of the Gaussian filter, in pixels: pbrt's default, wide
/// enough to smooth an edge over about two pixels, narrow enough to keep the image
/// sharp.
pub const SIGMA: f64 = 0.5;

/// The box filter's side, in pixels: the pixel itself.
pub const BOX_WIDTH: f64 = 1.0;

// ANCHOR: scene
/// Chapter 8's scene, each pixel's paths spread by a Gaussian filter.
pub fn scene() -> Scene {
    Scene {
        filter: Filter::Gaussian { sigma: SIGMA },
        ..stage8_indirect::scene()
    }
}
// ANCHOR_END: scene
