//! A scene as its JSON file holds it: the fields of every chapter, each later
//! chapter's left out of the file when unused. A stage takes from it what its
//! chapter's scene holds (its `CourseScene`), once
//! the tool has checked that the stage renders everything the file asks for.

use serde::{Deserialize, Serialize};

use crate::camera::Camera;
use crate::filter::Filter;
use crate::light::PointLight;
use crate::scene::Scene;
use crate::spheres::Spheres;

use super::mesh_file::MeshFile;
use super::texture_file::TextureFile;

/// The scene of a JSON file (`--scene`), or the one `--describe` prints.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// Where the image is seen from (with a lens from chapter 11).
    pub camera: Camera,
    /// The one light (a lamp with a size from chapter 10).
    pub light: PointLight,
    /// The spheres, in order.
    pub spheres: Spheres,
    /// How many times a path may bounce.
    pub bounces: u32,
    /// The display's gamma.
    pub gamma: f64,
    /// How the paths of a pixel are spread over it (chapter 9): through its centre
    /// by default, which is left out of scene files.
    #[serde(default, skip_serializing_if = "Filter::is_centre")]
    pub filter: Filter,
    /// Meshes of triangles (chapter 13), as described: chapter 13's crate makes
    /// their triangles. None by default, and then left out.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub meshes: Vec<MeshFile>,
    /// The textures that textured materials name by their place in this list
    /// (chapter 15), as described: chapter 15's crate reads their pictures.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub textures: Vec<TextureFile>,
}

impl SceneFile {
    /// The file of a scene of spheres: none of Part II's fields.
    pub fn of(scene: &Scene) -> Self {
        SceneFile {
            camera: scene.camera,
            light: scene.light,
            spheres: scene.spheres.clone(),
            bounces: scene.bounces,
            gamma: scene.gamma,
            filter: Filter::Centre,
            meshes: Vec::new(),
            textures: Vec::new(),
        }
    }
}
