//! Random numbers that do not depend on threads or the clock.
//!
//! Every sample of every pixel has its own stream, derived from the seed, the
//! pixel's position and the sample's number, so a pixel's samples are the same
//! whichever thread renders it, in whatever order, and however many are followed
//! side by side.

use rand_core::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// The random stream of one sample of one pixel: xoshiro256++, a small, fast,
/// portable generator.
#[derive(Clone, Debug)]
pub struct PixelRng(Xoshiro256PlusPlus);

impl PixelRng {
    /// The stream of sample `sample` of pixel (x, y), for the given seed.
    pub fn new(seed: u64, x: u32, y: u32, sample: u32) -> Self {
        let pixel = (u64::from(y) << 32) | u64::from(x);
        PixelRng(Xoshiro256PlusPlus::seed_from_u64(mix(mix(
            mix(seed) ^ pixel
        ) ^ u64::from(
            sample,
        ))))
    }

    // ANCHOR: camera_stream
    /// The stream of the camera's choices for sample `sample` of pixel (x, y):
    /// where in the pixel the path starts (chapter 9) and where on the lens
    /// (chapter 11). It is another stream than the path's own ([`new`](Self::new)),
    /// so that a chapter which starts drawing camera samples leaves the numbers of
    /// every bounce as the chapter before drew them.
    pub fn camera(seed: u64, x: u32, y: u32, sample: u32) -> Self {
        let pixel = (u64::from(y) << 32) | u64::from(x);
        let path = mix(mix(mix(seed) ^ pixel) ^ u64::from(sample));
        PixelRng(Xoshiro256PlusPlus::seed_from_u64(mix(path ^ CAMERA)))
    }
    // ANCHOR_END: camera_stream

    /// A number uniformly distributed in [0, 1), with 53 random bits.
    pub fn uniform(&mut self) -> f64 {
        const SCALE: f64 = 1.0 / (1u64 << 53) as f64;
        (self.0.next_u64() >> 11) as f64 * SCALE
    }
}

/// Told apart from the path's stream by one more mixing with this constant (the
/// first 64 bits of the fractional part of pi).
const CAMERA: u64 = 0x243f_6a88_85a3_08d3;

/// SplitMix64's finaliser: spreads nearby inputs (neighbouring pixels, seeds 1, 2,
/// 3) far apart.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_pixel_and_seed_give_the_same_stream() {
        let mut a = PixelRng::new(7, 3, 4, 5);
        let mut b = PixelRng::new(7, 3, 4, 5);
        for _ in 0..100 {
            assert_eq!(a.uniform().to_bits(), b.uniform().to_bits());
        }
    }

    #[test]
    fn other_pixels_and_seeds_give_other_streams() {
        let first =
            |seed, x, y, sample| PixelRng::new(seed, x, y, sample).uniform();
        let base = first(7, 3, 4, 0);
        assert_ne!(base, first(8, 3, 4, 0));
        assert_ne!(base, first(7, 4, 3, 0));
        assert_ne!(base, first(7, 3, 5, 0));
        assert_ne!(base, first(7, 3, 4, 1));
    }

    #[test]
    fn the_camera_stream_is_not_the_path_stream() {
        let mut path = PixelRng::new(7, 3, 4, 5);
        let mut camera = PixelRng::camera(7, 3, 4, 5);
        let path: Vec<f64> = (0..8).map(|_| path.uniform()).collect();
        let camera: Vec<f64> = (0..8).map(|_| camera.uniform()).collect();
        assert!(path.iter().all(|u| !camera.contains(u)));
        let mut again = PixelRng::camera(7, 3, 4, 5);
        assert_eq!(again.uniform(), camera[0]);
    }

    #[test]
    fn uniform_numbers_lie_in_the_unit_interval_with_the_right_mean() {
        let mut rng = PixelRng::new(1, 0, 0, 0);
        let n = 100_000;
        let mut sum = 0.0;
        for _ in 0..n {
            let u = rng.uniform();
            assert!((0.0..1.0).contains(&u));
            sum += u;
        }
        // The mean of n uniforms has standard deviation 1 / sqrt(12 n); allow 5 of
        // them.
        let tolerance = 5.0 / (12.0 * n as f64).sqrt();
        assert!((sum / n as f64 - 0.5).abs() < tolerance);
    }
}
