//! Chapter 14's classic mistake, drawn on purpose with `--mistake` for the book's
//! "What goes wrong".

use crate::bvh::Bvh;
use clap::ValueEnum;
use stage13_meshes::TriangleMesh;

/// A mistake of chapter 14.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// Each box of the tree drawn around the centres of its triangles (the points
    /// the split sorts), not around their corners: the triangles reach out of their
    /// boxes, and rays through those parts pass without testing them
    CentreBoxes,
}

impl Mistake {
    /// The tree this mistake builds over `mesh`.
    pub fn build(self, mesh: &TriangleMesh) -> Bvh {
        match self {
            Mistake::CentreBoxes => Bvh::build_around_centres(mesh),
        }
    }
}
