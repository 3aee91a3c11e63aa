//! The check of a figure made of rounding noise (Figure 4, shadow rays without an offset).
//!
//! Whether a point lands a rounding error below its surface, and shadows itself, depends on
//! the order of every operation before it, so a correct answer draws its own speckle. What
//! any correct answer gives: where the clean figure (Figure 5) is black, black too; where it
//! is lit, either the same colour or black (a speckle); and speckle there is, on a good part
//! of the lit pixels (the reference has it on about half of them).

use image::{Rgb, RgbImage};

use crate::compare::{ALLOWED, LEVELS, difference};

/// The least fraction of the clean figure's lit pixels that must be speckle: 1 %.
pub const MIN_SPECKLE: f64 = 0.01;

/// The most: 80 %. Rounding puts some points above their surface whatever the order
/// of the arithmetic (the reference's speckle covers about a quarter of the lit
/// pixels); an image black all over, or a light that never reaches a surface, is
/// all "speckle" and no figure.
pub const MAX_SPECKLE: f64 = 0.8;

/// What a speckled figure holds, against the clean one.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Speckle {
    /// Pixels compared.
    pub pixels: usize,
    /// Pixels lit in the clean figure.
    pub lit: usize,
    /// Of those, the pixels that are black in yours.
    pub speckled: usize,
    /// Of those, the pixels that are black in the reference's noisy figure.
    pub reference_speckled: usize,
    /// Pixels that are neither the clean figure's colour nor speckle.
    pub other: usize,
}

impl Speckle {
    /// Whether the figure is the clean one with speckle on its lit surfaces.
    pub fn passes(&self) -> bool {
        self.other as f64 <= ALLOWED * self.pixels as f64
            && self.speckled as f64 >= MIN_SPECKLE * self.lit as f64
            && self.speckled as f64 <= MAX_SPECKLE * self.lit as f64
    }

    /// The fraction of lit pixels that are speckle in yours, and in the reference.
    pub fn fractions(&self) -> (f64, f64) {
        let lit = self.lit.max(1) as f64;
        (
            self.speckled as f64 / lit,
            self.reference_speckled as f64 / lit,
        )
    }
}

/// What a pixel of a speckled figure is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Class {
    Same,
    Speckle,
    Other,
}

fn is_lit(pixel: &[u8]) -> bool {
    pixel.iter().any(|&c| c > LEVELS)
}

fn class(clean: &[u8], pixel: &[u8]) -> Class {
    if difference(clean, pixel) <= LEVELS {
        Class::Same
    } else if is_lit(clean) && !is_lit(pixel) {
        Class::Speckle
    } else {
        Class::Other
    }
}

/// Checks `yours` against the clean figure, and counts the reference's speckle for the report.
pub fn check(
    clean: &RgbImage,
    noisy_reference: &RgbImage,
    yours: &RgbImage,
) -> Speckle {
    let mut out = Speckle {
        pixels: 0,
        lit: 0,
        speckled: 0,
        reference_speckled: 0,
        other: 0,
    };
    for ((c, r), y) in clean
        .pixels()
        .zip(noisy_reference.pixels())
        .zip(yours.pixels())
    {
        out.pixels += 1;
        out.lit += usize::from(is_lit(&c.0));
        match class(&c.0, &y.0) {
            Class::Same => {}
            Class::Speckle => out.speckled += 1,
            Class::Other => out.other += 1,
        }
        if class(&c.0, &r.0) == Class::Speckle {
            out.reference_speckled += 1;
        }
    }
    out
}

/// The map of a speckled figure: the clean figure dimmed where yours has its colour, white
/// where yours has speckle, red where yours has anything else.
pub fn map(clean: &RgbImage, yours: &RgbImage) -> RgbImage {
    let mut out = RgbImage::new(clean.width(), clean.height());
    for ((o, c), y) in out.pixels_mut().zip(clean.pixels()).zip(yours.pixels()) {
        *o = match class(&c.0, &y.0) {
            Class::Same => Rgb(c.0.map(|v| v / 4)),
            Class::Speckle => Rgb([255, 255, 255]),
            Class::Other => Rgb([255, 0, 0]),
        };
    }
    out
}

/// What the colours of [`map`] mean.
pub const LEGEND: &str = "reference | yours | map: grey where yours is the clean figure, white where it is speckle, red where it is neither";

#[cfg(test)]
mod tests {
    use super::*;

    fn image(pixels: &[[u8; 3]]) -> RgbImage {
        RgbImage::from_raw(pixels.len() as u32, 1, pixels.concat()).unwrap()
    }

    #[test]
    fn speckle_is_black_on_lit_pixels_only() {
        let clean = image(&[[0, 0, 0], [100, 50, 20], [100, 50, 20], [90, 90, 90]]);
        let noisy = image(&[[0, 0, 0], [0, 0, 0], [100, 50, 20], [90, 90, 90]]);
        let check = check(&clean, &noisy, &noisy);
        assert_eq!((check.lit, check.speckled, check.other), (3, 1, 0));
        assert_eq!(check.reference_speckled, 1);
        let wrong = image(&[[50, 0, 0], [0, 0, 0], [100, 50, 20], [90, 90, 90]]);
        assert_eq!(super::check(&clean, &noisy, &wrong).other, 1);
    }
}
