//! Textures: an albedo that changes over a surface, looked up by texture
//! coordinates (chapter 15).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use common::files::{self as read, LoadError, MAX_MODEL_BYTES};
use common::glam::{DVec2, DVec3};
use common::scene_file::TextureFile;

use crate::picture::{Picture, TEST_CARD_PNG};

// ANCHOR: texture
/// An albedo over the unit square of texture coordinates `(u, v)`, `v` going up:
/// what a textured surface reflects at each point.
#[derive(Clone, Debug, PartialEq)]
pub enum Texture {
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
    /// A picture read from a PNG file (its path relative to the scene file): `(0,
    /// 0)` is its bottom-left corner and `(1, 1)` its top right.
    Image {
        /// The file.
        file: PathBuf,
        /// Its texels, read by [`Texture::load`].
        picture: Arc<Picture>,
    },
    /// The picture built into the course: a card marked TL, TR, BL, BR in its
    /// corners.
    TestCard {
        /// Its texels, decoded by [`Texture::load`].
        picture: Arc<Picture>,
    },
}
// ANCHOR_END: texture

impl Texture {
    /// The texture a scene file describes, its picture read, if it has one: from
    /// its file (relative to the folder `base`), or the built-in one. An error is
    /// one line naming the file.
    pub fn load(file: &TextureFile, base: &Path) -> Result<Texture, LoadError> {
        Ok(match file {
            TextureFile::Checker { even, odd, squares } => Texture::Checker {
                even: *even,
                odd: *odd,
                squares: *squares,
            },
            TextureFile::Image { file } => {
                let path = base.join(file);
                let bytes = read::bytes(&path, "picture", MAX_MODEL_BYTES)?;
                let name = path.display().to_string();
                let decoded =
                    Picture::decode(&bytes, &name).map_err(LoadError::Invalid)?;
                Texture::Image {
                    file: file.clone(),
                    picture: Arc::new(decoded),
                }
            }
            TextureFile::TestCard {} => {
                let decoded = Picture::decode(TEST_CARD_PNG, "the test card")
                    .map_err(LoadError::Invalid)?;
                Texture::TestCard {
                    picture: Arc::new(decoded),
                }
            }
        })
    }

    /// The texture as a scene file describes it.
    pub fn file(&self) -> TextureFile {
        match self {
            Texture::Checker { even, odd, squares } => TextureFile::Checker {
                even: *even,
                odd: *odd,
                squares: *squares,
            },
            Texture::Image { file, .. } => {
                TextureFile::Image { file: file.clone() }
            }
            Texture::TestCard { .. } => TextureFile::TestCard {},
        }
    }

    /// What the texture is called in scene files.
    pub fn name(&self) -> &'static str {
        match self {
            Texture::Checker { .. } => "checker",
            Texture::Image { .. } => "image",
            Texture::TestCard { .. } => "test_card",
        }
    }

    // ANCHOR: albedo
    /// The albedo at the texture coordinates `uv`. A picture's rows run down from
    /// its top, and `v` runs up from its bottom, so row `(1 - v) height`; `u` wraps
    /// around (a sphere's seam).
    pub fn albedo(&self, uv: DVec2) -> DVec3 {
        match self {
            Texture::Checker { even, odd, squares } => {
                let i = (uv.x * f64::from(squares[0])).floor() as i64;
                let j = (uv.y * f64::from(squares[1])).floor() as i64;
                if (i + j).rem_euclid(2) == 0 {
                    *even
                } else {
                    *odd
                }
            }
            Texture::Image { picture, .. } | Texture::TestCard { picture } => {
                let (width, height) = picture.size();
                picture.bilinear(uv.x * width as f64, (1.0 - uv.y) * height as f64)
            }
        }
    }
    // ANCHOR_END: albedo

    /// The picture of an image texture (loaded), or `None` for a checker.
    pub fn picture(&self) -> Option<&Picture> {
        match self {
            Texture::Checker { .. } => None,
            Texture::Image { picture, .. } | Texture::TestCard { picture } => {
                Some(picture)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checker() -> Texture {
        Texture::Checker {
            even: DVec3::ONE,
            odd: DVec3::ZERO,
            squares: [4, 2],
        }
    }

    #[test]
    fn a_checker_alternates_across_u_and_v() {
        let t = checker();
        assert_eq!(t.albedo(DVec2::new(0.1, 0.1)), DVec3::ONE);
        // The next of 4 across u.
        assert_eq!(t.albedo(DVec2::new(0.3, 0.1)), DVec3::ZERO);
        // The next of 2 across v.
        assert_eq!(t.albedo(DVec2::new(0.1, 0.6)), DVec3::ZERO);
        assert_eq!(t.albedo(DVec2::new(0.3, 0.6)), DVec3::ONE);
        assert_eq!(
            t.albedo(DVec2::new(-0.1, 0.1)),
            DVec3::ZERO,
            "and below zero"
        );
    }

    #[test]
    fn the_test_card_reads_the_right_way_up() {
        let card =
            Texture::load(&TextureFile::TestCard {}, Path::new(".")).unwrap();
        // v = 1 is the top: the top left corner (u = 0) is magenta, the bottom left
        // cyan.
        let top_left = card.albedo(DVec2::new(0.02, 0.98));
        assert!(top_left.x > 0.5 && top_left.y < 0.5 && top_left.z > 0.5);
        let bottom_left = card.albedo(DVec2::new(0.02, 0.02));
        assert!(bottom_left.x < 0.5 && bottom_left.y > 0.5 && bottom_left.z > 0.5);
    }

    #[test]
    fn a_texture_reads_back_from_json_and_a_missing_file_is_one_line() {
        let json = serde_json::to_string(&checker().file()).unwrap();
        assert_eq!(
            json,
            r#"{"type":"checker","even":[1.0,1.0,1.0],"odd":[0.0,0.0,0.0],"squares":[4,2]}"#
        );
        let back: TextureFile = serde_json::from_str(&json).unwrap();
        assert_eq!(Texture::load(&back, Path::new(".")).unwrap(), checker());
        let missing: TextureFile =
            serde_json::from_str(r#"{"type":"image","file":"nowhere.png"}"#)
                .unwrap();
        let error = Texture::load(&missing, Path::new("/tmp"))
            .unwrap_err()
            .to_string();
        assert_eq!(error, "cannot read picture /tmp/nowhere.png: no such file");
    }
}
