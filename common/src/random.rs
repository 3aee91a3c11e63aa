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
        PixelRng::seeded(path_seed(seed, x, y, sample))
    }

    /// The stream that starts from `seed`: xoshiro256++ seeded by SplitMix64, as
    /// [`new`](Self::new) seeds it from [`path_seed`]. A chapter that needs another
    /// stream for the same sample (chapter 9's camera) makes its seed from
    /// [`path_seed`] and [`mix`].
    pub fn seeded(seed: u64) -> Self {
        PixelRng(Xoshiro256PlusPlus::seed_from_u64(seed))
    }

    /// A number uniformly distributed in [0, 1), with 53 random bits.
    pub fn uniform(&mut self) -> f64 {
        const SCALE: f64 = 1.0 / (1u64 << 53) as f64;
        (self.0.next_u64() >> 11) as f64 * SCALE
    }
}

/// The number the stream of sample `sample` of pixel (x, y) starts from, for the
/// given seed: the seed, the pixel and the sample mixed in turn.
pub fn path_seed(seed: u64, x: u32, y: u32, sample: u32) -> u64 {
    let pixel = (u64::from(y) << 32) | u64::from(x);
    mix(mix(mix(seed) ^ pixel) ^ u64::from(sample))
}

/// SplitMix64's finaliser: spreads nearby inputs (neighbouring pixels, seeds 1, 2,
/// 3) far apart.
pub fn mix(mut z: u64) -> u64 {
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
    fn a_stream_is_its_seed_and_another_seed_another_stream() {
        let mut path = PixelRng::new(7, 3, 4, 5);
        let mut same = PixelRng::seeded(path_seed(7, 3, 4, 5));
        let mut other = PixelRng::seeded(mix(path_seed(7, 3, 4, 5)));
        let (a, b, c) = (path.uniform(), same.uniform(), other.uniform());
        assert_eq!(a.to_bits(), b.to_bits());
        assert_ne!(a, c);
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
