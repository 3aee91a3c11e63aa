//! Chapter 15's classic mistakes, drawn on purpose with `--mistake` for the book's
//! "What goes wrong": the chapter's loop ([`path`](crate::path)) with textures
//! looked up wrong.

use crate::picture::TEXTURE_GAMMA;
use clap::ValueEnum;
use common::DVec3;
use common::glam::DVec2;

use crate::texture::Texture;

use crate::path::LookUp;

/// A mistake of chapter 15.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// The picture's row taken as `v * height`, from its top, though `v` runs up
    /// from its bottom: the picture comes out upside down
    UpsideDown,
    /// The picture's values used as albedo as they are stored, encoded for a
    /// display, not decoded to linear values first: every texel too bright, mid-tones
    /// most of all, and the picture looks washed out
    NotDecoded,
}

impl Mistake {
    // ANCHOR: look_up
    /// How this mistake looks a texture up.
    pub fn look_up(self) -> LookUp {
        match self {
            Mistake::UpsideDown => |texture, uv| {
                texture.albedo(DVec2::new(uv.x, 1.0 - uv.y)) // v from the top
            },
            Mistake::NotDecoded => |texture, uv| encoded(texture, uv),
        }
    }
    // ANCHOR_END: look_up
}

/// The albedo at `uv` as the picture stores it: the linear value encoded again
/// with the power `1 / 2.2` (a checker is not a picture, and stays as it is).
fn encoded(texture: &Texture, uv: DVec2) -> DVec3 {
    let albedo = texture.albedo(uv);
    if texture.picture().is_none() {
        return albedo;
    }
    let encode = |c: f64| libm::pow(c, 1.0 / TEXTURE_GAMMA);
    DVec3::new(encode(albedo.x), encode(albedo.y), encode(albedo.z))
}
