//! How a pixel is made of the light around it: the pixel filter, as scene data.
//!
//! Until chapter 9 every path of a pixel goes through its centre. A filter says how
//! the points a pixel's paths go through are spread around that centre; chapter 9
//! draws them.

use serde::{Deserialize, Serialize};

// ANCHOR: filter
/// The pixel filter: the density of the points, around a pixel's centre, that its
/// paths go through. Chapter 9 draws them; earlier chapters know only the centre.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
#[serde(from = "FilterFile")]
pub enum Filter {
    /// Every path through the centre of its pixel: chapters 1 to 8, and the default
    /// (left out of scene files).
    #[default]
    Centre,
    /// Points spread evenly over a square centred on the pixel.
    Box {
        /// The side of the square, in pixels: 1 is the pixel itself.
        width: f64,
    },
    /// Points spread as a normal distribution around the pixel's centre.
    Gaussian {
        /// Its standard deviation along each axis, in pixels.
        sigma: f64,
    },
}
// ANCHOR_END: filter

/// [`Filter`] as a scene file spells it: the centre as a variant with no fields,
/// which refuses any (serde lets a unit variant of a tagged enum take unknown
/// fields without a word: `{"type": "centre", "sigma": 2}`).
#[derive(Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
enum FilterFile {
    Centre {},
    Box { width: f64 },
    Gaussian { sigma: f64 },
}

impl From<FilterFile> for Filter {
    fn from(read: FilterFile) -> Self {
        match read {
            FilterFile::Centre {} => Filter::Centre,
            FilterFile::Box { width } => Filter::Box { width },
            FilterFile::Gaussian { sigma } => Filter::Gaussian { sigma },
        }
    }
}

impl Filter {
    /// The filter's name as scene files and `--filter` spell it.
    pub fn name(&self) -> &'static str {
        match self {
            Filter::Centre => "centre",
            Filter::Box { .. } => "box",
            Filter::Gaussian { .. } => "gaussian",
        }
    }

    /// Whether this is the centre of the pixel, chapters 1 to 8's: left out of
    /// scene files.
    pub fn is_centre(&self) -> bool {
        *self == Filter::Centre
    }
}
