//! Chapter 2's scene made of a scene file: chapter 1's. Not part of the listings:
//! the tool's.

use std::path::Path;

use common::scene_file::LoadError;
use common::{CourseScene, SceneFile};

use crate::closest::Scene;

impl CourseScene for Scene {
    fn spheres_scene(&self) -> &common::Scene {
        &self.earlier
    }

    fn from_file(file: SceneFile, folder: &Path) -> Result<Self, LoadError> {
        Ok(common::Scene::from_file(file, folder)?.into())
    }

    fn to_file(&self) -> SceneFile {
        self.earlier.to_file()
    }
}
