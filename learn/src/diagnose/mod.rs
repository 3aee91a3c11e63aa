//! The likely cause of a difference, when it has a recognisable look: NaN pixels, an image
//! that is black, upside down or mirrored, an 8-bit encoding that is not the display's, a
//! constant factor (pi, 4 pi, ...), black speckle, shadows in other places; and where it
//! differs, surface by surface.

mod encoding;
mod factor;
mod meshes;
mod places;
mod shapes;

pub use factor::ratio;
pub use places::{places, thousands};

use common::Image;
use image::RgbImage;

use crate::compare::{Comparison, LEVELS};
use crate::surfaces::Surfaces;

/// What the check knows about a figure that differs.
#[derive(Clone, Copy, Debug)]
pub struct Evidence<'a> {
    /// The reference, 8-bit.
    pub reference: &'a RgbImage,
    /// The learner's, 8-bit, as their binary wrote it.
    pub yours: &'a RgbImage,
    /// The reference's linear radiance.
    pub reference_linear: &'a Image,
    /// The learner's linear radiance (their EXR), if their binary wrote one.
    pub yours_linear: Option<&'a Image>,
    /// The display gamma of the figure.
    pub gamma: f64,
    /// The surface each pixel shows.
    pub surfaces: &'a Surfaces,
    /// How the 8-bit images differ.
    pub comparison: &'a Comparison,
    /// The chapter being checked, which tells what a mistake can be.
    pub chapter: u32,
}

/// Lit, in 8-bit levels: above this.
const LIT: u8 = 8;

/// The likely causes, most telling first; empty when none is recognised.
pub fn likely_causes(e: &Evidence) -> Vec<String> {
    let mut causes = Vec::new();
    if let Some(nan) = nan(e) {
        causes.push(nan);
    }
    let decisive = [
        shapes::black,
        shapes::orientation,
        encoding::encoding,
        factor::factor,
    ];
    for rule in decisive {
        if let Some(cause) = rule(e) {
            causes.push(cause);
            return causes;
        }
    }
    if let Some(cause) = meshes::only_on(e) {
        causes.push(cause);
        return causes;
    }
    match shapes::speckle(e) {
        // Speckle clusters too: what is black beyond it is the same mistake.
        Some(speckle) => causes.push(speckle),
        None => {
            let shadows = shapes::shadows(e);
            let moved = shadows.is_some();
            causes.extend(shadows);
            if moved {
                causes.extend(meshes::moved(e));
            }
        }
    }
    causes
}

fn nan(e: &Evidence) -> Option<String> {
    let linear = e.yours_linear?;
    let count = linear
        .pixels()
        .iter()
        .filter(|p| p.iter().any(|c| !c.is_finite()))
        .count();
    (count > 0).then(|| {
        format!(
            "{} pixels are NaN or infinite (black in your PNG, yellow in the difference map): \
             a square root of a negative number (refraction beyond the critical angle needs total \
             internal reflection) or a division by zero",
            places::thousands(count)
        )
    })
}

pub(crate) fn dark(pixel: &[u8]) -> bool {
    pixel.iter().all(|&c| c <= LEVELS)
}

pub(crate) fn lit(pixel: &[u8]) -> bool {
    pixel.iter().any(|&c| c > LIT)
}
