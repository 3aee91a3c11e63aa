//! A mesh as a scene file describes it (chapter 13): which model, where it stands,
//! what it is made of. Chapter 13's crate makes its triangles.

use std::path::PathBuf;

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::material::Material;

// ANCHOR: model
/// Where a mesh's triangles come from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
#[serde(from = "ModelFile")]
pub enum Model {
    /// The Stanford bunny, built in: 3674 triangles, 9.66 units high, standing on y
    /// = 0.
    Bunny,
    /// The Utah teapot, built in: its 32 patches each cut into `steps x steps`
    /// squares of two triangles, 3.15 units high, standing on y = 0.
    Teapot {
        /// Squares along each side of a patch, from 1 to 128.
        steps: u32,
    },
    /// The unit sphere as triangles: an icosahedron subdivided `subdivisions` times
    /// (20 x 4^n triangles), centred on the origin.
    Icosphere {
        /// Times each triangle is cut into four, from 0 to 7.
        subdivisions: u32,
    },
    /// A Wavefront OBJ file, its path relative to the scene file.
    Obj {
        /// The file.
        file: PathBuf,
    },
}
// ANCHOR_END: model

/// [`Model`] as a scene file spells it: the bunny as a variant with no fields, which
/// refuses any (`{"type": "bunny", "steps": 3}` would otherwise be taken without a
/// word).
#[derive(Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
enum ModelFile {
    Bunny {},
    Teapot { steps: u32 },
    Icosphere { subdivisions: u32 },
    Obj { file: PathBuf },
}

impl From<ModelFile> for Model {
    fn from(read: ModelFile) -> Self {
        match read {
            ModelFile::Bunny {} => Model::Bunny,
            ModelFile::Teapot { steps } => Model::Teapot { steps },
            ModelFile::Icosphere { subdivisions } => {
                Model::Icosphere { subdivisions }
            }
            ModelFile::Obj { file } => Model::Obj { file },
        }
    }
}

impl Model {
    /// The model as a message names it: "the bunny", "the OBJ model cube.obj".
    pub fn name(&self) -> String {
        match self {
            Model::Bunny => "the bunny".to_string(),
            Model::Teapot { steps } => format!("the teapot of {steps} steps"),
            Model::Icosphere { subdivisions } => {
                format!("the icosphere of {subdivisions} subdivisions")
            }
            Model::Obj { file } => format!("the OBJ model {}", file.display()),
        }
    }
}

/// A mesh of a scene file: a model, scaled, turned about the vertical and moved
/// into place, and the material of all its triangles.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshFile {
    /// A name for people reading the scene ("bunny"); the renderer ignores it.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub name: String,
    /// Its triangles, as the model has them.
    pub model: Model,
    /// How much larger than the model it is (1 by default).
    #[serde(default = "one", skip_serializing_if = "is_one")]
    pub scale: f64,
    /// How far it is turned about the y axis, in degrees, anticlockwise seen from
    /// above.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub turn_degrees: f64,
    /// Where the model's origin goes, after scaling and turning.
    #[serde(default, skip_serializing_if = "is_origin")]
    pub position: DVec3,
    /// What every triangle of it is made of.
    pub material: Material,
}

fn one() -> f64 {
    1.0
}

fn is_one(value: &f64) -> bool {
    *value == 1.0
}

fn is_zero(value: &f64) -> bool {
    *value == 0.0
}

fn is_origin(value: &DVec3) -> bool {
    *value == DVec3::ZERO
}
