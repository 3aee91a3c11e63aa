//! A texture as a scene file describes it (chapter 15). Chapter 15's crate reads
//! its picture.

use std::path::PathBuf;

use glam::DVec3;
use serde::{Deserialize, Serialize};

/// A texture of a scene file, named by textured materials by its place in the
/// scene's list.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum TextureFile {
    /// A checkerboard: `squares[0]` squares across `u` from 0 to 1 and `squares[1]`
    /// across `v`, the one at the origin `even`, its neighbours `odd`.
    Checker {
        /// The albedo of half the squares, the one at `(0, 0)` among them.
        even: DVec3,
        /// The albedo of the other half.
        odd: DVec3,
        /// How many squares across `u` and across `v`, from 1 to 10000.
        squares: [u32; 2],
    },
    /// A picture read from a PNG file, its path relative to the scene file.
    Image {
        /// The file.
        file: PathBuf,
    },
    /// The picture built into the course: a card marked TL, TR, BL, BR in its
    /// corners.
    TestCard {},
}

impl TextureFile {
    /// What the texture is called in scene files.
    pub fn name(&self) -> &'static str {
        match self {
            TextureFile::Checker { .. } => "checker",
            TextureFile::Image { .. } => "image",
            TextureFile::TestCard {} => "test_card",
        }
    }
}
