//! The check of a Monte Carlo estimate, which a correct answer that draws its random numbers
//! in another order computes with other noise.
//!
//! The learner's image is compared with a converged reference (many more paths per pixel)
//! block by block: over each block of [`BLOCK`] x [`BLOCK`] pixels, the mean of the residuals
//! (yours minus the converged reference) is divided by its standard error, estimated from the
//! same residuals; that estimate contains both images' noise and none of the picture, since
//! the converged reference has the same expectation. For a correct answer each of these `t`
//! values is near normal (63 degrees of freedom): beyond [`Z`] = 4 with probability 2e-4, so
//! about 0.1 of the 768 values of a 128 x 128 image, where [`MAX_OUTLYING`] allows 2 % of the
//! blocks. Besides, the image's mean must be within [`MAX_BIAS`] of the reference's (its
//! standard error, [`Converged::error`], is about 0.1 % for chapter 8's room; where it is
//! more than a quarter of that, within [`Z`] standard errors), and its noise (relative to its mean) no more than
//! [`MAX_NOISE`] times the reference's at the same number of paths.

use common::Image;
use image::{Rgb, RgbImage};

/// The side of a block, in pixels.
pub const BLOCK: u32 = 8;

/// How many standard errors a block's mean may be off.
pub const Z: f64 = 4.0;

/// The fraction of blocks that may be off by more than [`Z`] standard errors.
pub const MAX_OUTLYING: f64 = 0.02;

/// How far the mean of the image, per channel, may be from the reference's: 2 %.
pub const MAX_BIAS: f64 = 0.02;

/// How much noisier than the reference's at the same number of paths yours may be.
pub const MAX_NOISE: f64 = 2.0;

/// One block of the image.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Block {
    /// Its column of blocks.
    pub x: u32,
    /// Its row of blocks.
    pub y: u32,
    /// The standard errors its mean is off by, per channel (infinite where a pixel is NaN).
    pub z: [f64; 3],
}

impl Block {
    /// The largest of its three values, in size, with its sign.
    pub fn worst(&self) -> f64 {
        self.z
            .iter()
            .copied()
            .max_by(|a, b| a.abs().total_cmp(&b.abs()))
            .unwrap_or(0.0)
    }
}

/// How a Monte Carlo image compares with the converged reference.
#[derive(Clone, Debug, PartialEq)]
pub struct Converged {
    /// Every block.
    pub blocks: Vec<Block>,
    /// The blocks off by more than [`Z`] standard errors.
    pub outlying: usize,
    /// The image's mean over the reference's, per channel.
    pub ratio: [f64; 3],
    /// The standard error of that ratio (the largest of the three channels').
    pub error: f64,
    /// Your noise over the reference's at the same number of paths: the ratio of their
    /// standard deviations, each relative to the image's mean.
    pub noise: f64,
    /// Pixels that are NaN or infinite.
    pub nan: usize,
}

impl Converged {
    /// How far the image's mean may be from the reference's: [`MAX_BIAS`], or [`Z`] times
    /// its standard error where the scene is so noisy that this is more (a glass ball seen
    /// close up, which shows the lamp through caustics).
    pub fn max_bias(&self) -> f64 {
        MAX_BIAS.max(Z * self.error)
    }

    /// Whether the image is the reference's estimate, within its noise.
    pub fn passes(&self) -> bool {
        self.nan == 0
            && self.outlying as f64 <= MAX_OUTLYING * self.blocks.len() as f64
            && self
                .ratio
                .iter()
                .all(|r| (r - 1.0).abs() <= self.max_bias())
            && self.noise <= MAX_NOISE
    }
}

/// The residuals of one block and channel: their mean and their sample variance.
fn residuals(
    converged: &Image,
    image: &Image,
    bx: u32,
    by: u32,
    channel: usize,
) -> (f64, f64, bool) {
    let (mut sum, mut squares, mut n, mut finite) = (0.0, 0.0, 0.0, true);
    for y in by * BLOCK..((by + 1) * BLOCK).min(image.height()) {
        for x in bx * BLOCK..((bx + 1) * BLOCK).min(image.width()) {
            let r = image.get(x, y)[channel] - converged.get(x, y)[channel];
            finite &= r.is_finite();
            sum += r;
            squares += r * r;
            n += 1.0;
        }
    }
    let mean = sum / n;
    let variance = (squares - n * mean * mean) / (n - 1.0).max(1.0);
    (mean, variance.max(0.0), finite)
}

fn z_value(mean: f64, variance: f64, pixels: f64, finite: bool) -> f64 {
    if !finite {
        return f64::INFINITY;
    }
    let error = (variance / pixels).sqrt();
    if error > 0.0 {
        mean / error
    } else if mean == 0.0 {
        0.0
    } else {
        mean.signum() * f64::INFINITY
    }
}

/// Compares `yours` with the `converged` reference; `same` is the reference's own estimate at
/// your number of paths, whose noise yours is measured against.
pub fn compare(converged: &Image, yours: &Image, same: &Image) -> Converged {
    let columns = yours.width().div_ceil(BLOCK);
    let rows = yours.height().div_ceil(BLOCK);
    let mut blocks = Vec::new();
    let (mut your_variance, mut same_variance) = (0.0, 0.0);
    // Per channel: the sum over blocks of pixels x variance, for the error of the image's mean.
    let mut spread = [0.0; 3];
    for by in 0..rows {
        for bx in 0..columns {
            let pixels = f64::from(
                (BLOCK.min(yours.width() - bx * BLOCK))
                    * (BLOCK.min(yours.height() - by * BLOCK)),
            );
            let mut z = [0.0; 3];
            for (c, value) in z.iter_mut().enumerate() {
                let (mean, variance, finite) =
                    residuals(converged, yours, bx, by, c);
                *value = z_value(mean, variance, pixels, finite);
                if finite {
                    your_variance += variance;
                    spread[c] += pixels * variance;
                }
                same_variance += residuals(converged, same, bx, by, c).1;
            }
            blocks.push(Block { x: bx, y: by, z });
        }
    }
    let outlying = blocks.iter().filter(|b| b.worst().abs() > Z).count();
    let (yours_mean, reference_mean) = (yours.mean(), converged.mean());
    let ratio = [0, 1, 2].map(|c| yours_mean[c] / reference_mean[c]);
    let count = f64::from(yours.width() * yours.height());
    let error = (0..3)
        .map(|c| spread[c].sqrt() / count / reference_mean[c].abs().max(1e-30))
        .fold(0.0, f64::max);
    let nan = yours
        .pixels()
        .iter()
        .filter(|p| p.iter().any(|v| !v.is_finite()))
        .count();
    // Relative noise: a picture twice as bright has twice the noise, and is already told.
    let brightness = |mean: common::DVec3| mean.element_sum().abs().max(1e-30);
    let noise = if same_variance > 0.0 {
        (your_variance / same_variance).sqrt() * brightness(same.mean())
            / brightness(yours_mean)
    } else {
        1.0
    };
    Converged {
        blocks,
        outlying,
        ratio,
        error,
        noise,
        nan,
    }
}

/// The map of the blocks: the reference dimmed where a block agrees, red where yours is
/// brighter by more than [`Z`] standard errors, blue where it is darker.
pub fn map(reference: &RgbImage, converged: &Converged) -> RgbImage {
    let mut out = RgbImage::new(reference.width(), reference.height());
    for block in &converged.blocks {
        let z = block.worst();
        for y in block.y * BLOCK..((block.y + 1) * BLOCK).min(out.height()) {
            for x in block.x * BLOCK..((block.x + 1) * BLOCK).min(out.width()) {
                let level = (96.0 + 159.0 * (z.abs() / 20.0).min(1.0)) as u8;
                let colour = if z.abs() <= Z {
                    Rgb(reference.get_pixel(x, y).0.map(|v| v / 4))
                } else if z > 0.0 {
                    Rgb([level, 0, 0])
                } else {
                    Rgb([0, level / 2, level])
                };
                out.put_pixel(x, y, colour);
            }
        }
    }
    out
}

/// What the colours of [`map`] mean.
pub const LEGEND: &str = "converged reference | yours | blocks: grey where within 4 standard errors, red where yours is brighter, blue where darker";

#[cfg(test)]
mod tests {
    use super::*;
    use common::DVec3;

    /// A smooth picture plus noise of a given size, drawn from a fixed little generator.
    fn noisy(scale: f64, noise: f64, seed: u64) -> Image {
        let mut state = seed;
        let mut uniform = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut image = Image::new(64, 64);
        for y in 0..64 {
            for x in 0..64 {
                let base = 0.2
                    + 0.5 * f64::from(x) / 64.0
                    + if y > 32 { 0.2 } else { 0.0 };
                let n = noise * (uniform() + uniform() + uniform() - 1.5);
                image.set(x, y, DVec3::splat(scale * base + n));
            }
        }
        image
    }

    #[test]
    fn other_noise_of_the_same_estimate_passes() {
        let converged = noisy(1.0, 0.002, 1);
        let result = compare(&converged, &noisy(1.0, 0.1, 2), &noisy(1.0, 0.1, 3));
        assert!(result.passes(), "{result:?}");
        assert!((result.noise - 1.0).abs() < 0.1);
    }

    #[test]
    fn a_bias_a_nan_or_too_much_noise_fails() {
        let converged = noisy(1.0, 0.002, 1);
        let same = noisy(1.0, 0.1, 3);
        let biased = compare(&converged, &noisy(1.05, 0.1, 2), &same);
        assert!(!biased.passes());
        assert!(biased.ratio[0] > 1.04);
        let mut nan = noisy(1.0, 0.1, 2);
        nan.set(3, 3, DVec3::NAN);
        let with_nan = compare(&converged, &nan, &same);
        assert_eq!((with_nan.nan, with_nan.passes()), (1, false));
        let loud = compare(&converged, &noisy(1.0, 0.3, 2), &same);
        assert!(!loud.passes() && loud.noise > 2.5, "{}", loud.noise);
    }
}
