//! Chapter 7's classic mistake, drawn on purpose with `--mistake` for the book's
//! "What goes wrong".

use crate::Scene;
use clap::ValueEnum;

/// A mistake of chapter 7.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// Gamma encoding applied twice (once by hand, once on the way to the file):
    /// the power 1/2.2 of the power 1/2.2, a washed-out image
    GammaTwice,
}

impl Mistake {
    /// The scene written with this mistake made.
    pub fn scene(self, scene: Scene) -> Scene {
        match self {
            // (v^(1/g))^(1/g) = v^(1/g^2): encoding twice is encoding once for
            // gamma g^2.
            Mistake::GammaTwice => {
                let mut twice = scene;
                twice.gamma *= twice.gamma;
                twice
            }
        }
    }
}
