//! What a surface does with the light that reaches it.

mod file;

use glam::DVec3;
use serde::{Deserialize, Serialize};

// ANCHOR: material
/// A sphere's material. Each chapter adds one; a stage refuses the ones it cannot
/// shade yet.
///
/// The list grows with the course, so a `match` on it outside `common` needs a `_`
/// arm: the stages use it for what they do not shade (their `Stage::shades` refuses
/// such scenes first).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
// Read through MaterialFile, which refuses a mirror's unknown fields.
#[serde(from = "file::MaterialFile")]
pub enum Material {
    /// Scatters light equally in every direction (Lambert): BRDF `albedo / pi`.
    Diffuse {
        /// The fraction of light reflected, per colour channel, from 0 to 1.
        albedo: DVec3,
    },
    /// A perfect mirror (chapter 5).
    Mirror,
    /// A transparent surface that refracts light (chapter 6).
    Glass {
        /// Refractive index of the inside; the outside is air, index 1.
        ior: f64,
    },
    /// Diffuse, with an albedo that changes over the surface: a texture of the
    /// scene's list, looked up at the point's texture coordinates (chapter 15).
    Textured {
        /// The texture's index in `Scene::textures`.
        texture: usize,
    },
}
// ANCHOR_END: material

impl Material {
    /// The material's name as the scene files spell it.
    pub fn name(&self) -> &'static str {
        match self {
            Material::Diffuse { .. } => "diffuse",
            Material::Mirror => "mirror",
            Material::Glass { .. } => "glass",
            Material::Textured { .. } => "textured",
        }
    }
}

impl Material {
    /// The stage that first shades this material.
    pub fn first_stage(&self) -> &'static str {
        match self {
            Material::Diffuse { .. } => "stage1_light",
            Material::Mirror => "stage5_mirror",
            Material::Glass { .. } => "stage6_refraction",
            Material::Textured { .. } => "stage15_textures",
        }
    }
}
