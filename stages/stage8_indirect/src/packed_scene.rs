//! What stage 8 renders: chapter 2's scene, and its spheres packed for Appendix
//! A's fast engine. Not part of the chapter's listings: the engine's.

use std::ops::Deref;
use std::path::Path;

use common::scene_file::LoadError;
use common::{CourseScene, SceneFile};
use stage2_spheres::Scene;

use crate::packed::Packed;

/// Chapter 2's scene (the one chapter 8's paths are traced in), and the same
/// spheres packed for the fast engine. It reads as chapter 2's scene (`Deref`); it
/// cannot be changed, so the packed copy always matches the spheres.
#[derive(Clone, Debug)]
pub struct PackedScene {
    scene: Scene,
    /// The scene's spheres, packed four to a SIMD group.
    pub packed: Packed,
}

impl PackedScene {
    /// `scene`, its spheres packed.
    pub fn new(scene: Scene) -> Self {
        let packed = Packed::of(&scene.spheres);
        PackedScene { scene, packed }
    }
}

impl Deref for PackedScene {
    type Target = Scene;

    fn deref(&self) -> &Scene {
        &self.scene
    }
}

impl CourseScene for PackedScene {
    fn spheres_scene(&self) -> &common::Scene {
        self.scene.spheres_scene()
    }

    fn from_file(file: SceneFile, folder: &Path) -> Result<Self, LoadError> {
        Ok(PackedScene::new(Scene::from_file(file, folder)?))
    }

    fn to_file(&self) -> SceneFile {
        self.scene.to_file()
    }
}
