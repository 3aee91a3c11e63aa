//! The comparison of two 8-bit images, and its tolerance.
//!
//! A correct answer computed in another order (another grouping of the same products, another
//! form of the quadratic) differs from the reference by a few units in the last place of an
//! `f64`. Rounded to 8 bits, that can move a value that lies on a rounding boundary by one
//! level, and nothing more; and at the few pixels whose ray grazes an edge (a silhouette, the
//! limit of a shadow, the critical angle of the glass) it can flip the whole answer. So: no
//! channel may differ by more than [`LEVELS`] on all but a fraction [`ALLOWED`] of the pixels.
//! A mistake that shifts every value by under a level (truncating instead of rounding, say)
//! would pass that, so the mean signed difference of the agreeing pixels must also stay under
//! [`MAX_SHIFT`] of a level, where a correct answer gives 0 to a thousandth.

use image::RgbImage;

/// The largest difference of a channel, in 8-bit levels, that counts as agreeing.
pub const LEVELS: u8 = 1;

/// The fraction of pixels that may differ by more than [`LEVELS`]: 0.1 %.
pub const ALLOWED: f64 = 0.001;

/// The largest mean signed difference of a channel over the agreeing pixels, in levels.
pub const MAX_SHIFT: f64 = 0.1;

/// How two 8-bit images of the same size differ.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// Pixels compared.
    pub pixels: usize,
    /// Pixels with a channel that differs by more than [`LEVELS`].
    pub differing: usize,
    /// The largest difference of a channel, and the first pixel (x, y) that has it.
    pub largest: (u8, u32, u32),
    /// The mean of yours minus the reference, per channel, over the agreeing pixels.
    pub shift: [f64; 3],
    /// Which pixels differ, row after row.
    pub mask: Vec<bool>,
}

impl Comparison {
    /// The fraction of pixels that differ.
    pub fn fraction(&self) -> f64 {
        self.differing as f64 / self.pixels.max(1) as f64
    }

    /// Whether the images agree within the tolerance.
    pub fn passes(&self) -> bool {
        self.fraction() <= ALLOWED
            && self.shift.iter().all(|s| s.abs() <= MAX_SHIFT)
    }
}

/// The largest difference of a channel between two pixels.
pub fn difference(a: &[u8], b: &[u8]) -> u8 {
    a.iter()
        .zip(b)
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap_or(0)
}

/// Compares `yours` with `reference`, which must have the same size.
pub fn compare(reference: &RgbImage, yours: &RgbImage) -> Comparison {
    let (width, height) = reference.dimensions();
    let mut differing = 0;
    let mut largest = (0, 0, 0);
    let mut shift = [0.0; 3];
    let mut agreeing = 0usize;
    let mut mask = Vec::with_capacity(width as usize * height as usize);
    for y in 0..height {
        for x in 0..width {
            let (r, m) = (reference.get_pixel(x, y).0, yours.get_pixel(x, y).0);
            let d = difference(&r, &m);
            if d > largest.0 {
                largest = (d, x, y);
            }
            let differs = d > LEVELS;
            mask.push(differs);
            if differs {
                differing += 1;
            } else {
                agreeing += 1;
                for c in 0..3 {
                    shift[c] += f64::from(m[c]) - f64::from(r[c]);
                }
            }
        }
    }
    let shift = shift.map(|s| s / agreeing.max(1) as f64);
    Comparison {
        pixels: mask.len(),
        differing,
        largest,
        shift,
        mask,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grey(width: u32, height: u32, level: u8) -> RgbImage {
        RgbImage::from_pixel(width, height, image::Rgb([level; 3]))
    }

    #[test]
    fn one_level_everywhere_but_a_few_pixels_passes() {
        let reference = grey(100, 100, 100);
        let mut yours = reference.clone();
        for i in 0..5000u32 {
            // Half the pixels one level up, half one down: no shift on average.
            let level = if i % 2 == 0 { 101 } else { 99 };
            yours.put_pixel(i % 100, i / 100, image::Rgb([level; 3]));
        }
        for i in 0..10 {
            yours.put_pixel(i, 99, image::Rgb([255, 0, 0]));
        }
        let comparison = compare(&reference, &yours);
        assert_eq!(comparison.differing, 10);
        assert_eq!(comparison.largest, (155, 0, 99));
        assert!(comparison.passes(), "{comparison:?}");
    }

    #[test]
    fn more_than_a_tenth_of_a_percent_fails() {
        let reference = grey(100, 100, 100);
        let mut yours = reference.clone();
        for i in 0..11 {
            yours.put_pixel(i, 0, image::Rgb([102, 100, 100]));
        }
        let comparison = compare(&reference, &yours);
        assert_eq!(comparison.differing, 11);
        assert!(!comparison.passes());
    }

    #[test]
    fn a_shift_of_under_a_level_everywhere_fails() {
        let reference = grey(10, 10, 100);
        let mut yours = reference.clone();
        for x in 0..10 {
            for y in 0..5 {
                yours.put_pixel(x, y, image::Rgb([99; 3]));
            }
        }
        let comparison = compare(&reference, &yours);
        assert_eq!(comparison.differing, 0);
        assert!((comparison.shift[0] + 0.5).abs() < 1e-12);
        assert!(!comparison.passes());
    }
}
