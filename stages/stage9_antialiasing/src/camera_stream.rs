//! The camera's own stream of random numbers (chapter 9).

use common::random::{PixelRng, mix, path_seed};

// ANCHOR: camera_stream
/// Tells the camera's stream apart from the path's: one more mixing with this
/// constant (the first 64 bits of the fractional part of pi).
pub const CAMERA: u64 = 0x243f_6a88_85a3_08d3;

/// The stream of the camera's choices for sample `sample` of pixel (x, y): where
/// in the pixel the path starts (chapter 9) and where on the lens (chapter 11).
/// It is another stream than the path's own (`PixelRng::new`, made from
/// `path_seed`), so that a chapter which starts drawing camera samples leaves the
/// numbers of every bounce as the chapter before drew them.
pub fn camera_stream(seed: u64, x: u32, y: u32, sample: u32) -> PixelRng {
    let path = path_seed(seed, x, y, sample);
    PixelRng::seeded(mix(path ^ CAMERA))
}
// ANCHOR_END: camera_stream

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_camera_stream_is_not_the_path_stream() {
        let mut path = PixelRng::new(7, 3, 4, 5);
        let mut camera = camera_stream(7, 3, 4, 5);
        let path: Vec<f64> = (0..8).map(|_| path.uniform()).collect();
        let camera: Vec<f64> = (0..8).map(|_| camera.uniform()).collect();
        assert!(path.iter().all(|u| !camera.contains(u)));
        let mut again = camera_stream(7, 3, 4, 5);
        assert_eq!(again.uniform(), camera[0]);
    }
}
