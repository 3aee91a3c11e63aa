//! What the course's tool needs of a chapter's scene: to read it from a scene file,
//! to describe it, and the camera and gamma of its image. Part I's scene of spheres
//! is one; each chapter of Part II that adds to the scene defines its own, around
//! the one before.

use crate::scene::Scene;
use crate::scene_file::SceneFile;

/// A chapter's scene, as the tool reads, checks and describes it.
pub trait CourseScene: Sized + Sync {
    /// The scene of spheres at its heart: the camera, the light, the spheres, the
    /// bounces and the gamma.
    fn spheres_scene(&self) -> &Scene;

    /// What this chapter's scene keeps of a scene file. The tool calls it only once
    /// the stage is known to render all the file asks for.
    fn from_file(file: SceneFile) -> Self;

    /// The scene as a file would hold it, for `--describe` and for the checks of
    /// its materials and features.
    fn to_file(&self) -> SceneFile;
}

impl CourseScene for Scene {
    fn spheres_scene(&self) -> &Scene {
        self
    }

    fn from_file(file: SceneFile) -> Self {
        Scene {
            camera: file.camera,
            light: file.light,
            spheres: file.spheres,
            bounces: file.bounces,
            gamma: file.gamma,
        }
    }

    fn to_file(&self) -> SceneFile {
        SceneFile::of(self)
    }
}
