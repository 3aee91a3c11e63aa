//! Chapter 13's classic mistakes, drawn on purpose with `--mistake` for the book's
//! "What goes wrong": the chapter's loop ([`path`](crate::path)) with each hit made
//! wrong before it is shaded, or a copy of it without the rule of sides.

mod through;

pub use through::path_through_the_plane;

use crate::Hit;
use clap::ValueEnum;

use crate::path::Seen;

/// A mistake of chapter 13.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// Each triangle shaded with the normal of its plane, not the smooth normal
    /// blended from its vertices': the mesh shows its facets
    FlatNormals,
    /// Rays leaving a mesh offset along the smooth normal, as chapters 4 to 12 did
    /// on spheres, not along the plane's: near a fold where the smooth normal leans
    /// over a neighbouring triangle, the ray can start below that triangle
    SmoothOffset,
    /// A bounce or a reflection that the smooth normal sends through the
    /// triangle's plane followed all the same: it meets the triangle it left at
    /// once and scatters there twice, adding light along the mesh's edges
    ThroughThePlane,
}

impl Mistake {
    // ANCHOR: seen
    /// What this mistake makes of a hit.
    pub fn seen(self) -> Seen {
        match self {
            Mistake::FlatNormals => |_, mut hit| {
                hit.earlier.normal = hit.geometric_normal; // shaded flat
                hit
            },
            Mistake::SmoothOffset => |_, hit| Hit {
                geometric_normal: hit.normal, // offset along the smooth normal
                ..hit
            },
            // Not a change to the hit: the loop is another (`path_through_the_plane`).
            Mistake::ThroughThePlane => |_, hit| hit,
        }
    }
    // ANCHOR_END: seen
}
