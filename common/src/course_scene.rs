//! What the course's tool needs of a chapter's scene: to read it from a scene file,
//! to describe it, and the camera and gamma of its image. Part I's scene of spheres
//! is one; each chapter of Part II that adds to the scene defines its own, around
//! the one before.

use std::path::Path;

use crate::files::LoadError;
use crate::scene::Scene;
use crate::scene_file::SceneFile;

/// A chapter's scene, as the tool reads, checks and describes it.
pub trait CourseScene: Sized + Sync {
    /// The scene of spheres at its heart: the camera, the light, the spheres, the
    /// bounces and the gamma.
    fn spheres_scene(&self) -> &Scene;

    /// What this chapter's scene keeps of a scene file, with the files it names
    /// (models, pictures) read from `folder` where the chapter uses them: chapter
    /// 13 makes its meshes' triangles here, chapter 15 reads its pictures. An
    /// error is one line, naming the part of the scene and the file.
    fn from_file(file: SceneFile, folder: &Path) -> Result<Self, LoadError>;

    /// The scene as a file would hold it, for `--describe` and for the checks of
    /// its materials and features.
    fn to_file(&self) -> SceneFile;
}

impl CourseScene for Scene {
    fn spheres_scene(&self) -> &Scene {
        self
    }

    fn from_file(file: SceneFile, _folder: &Path) -> Result<Self, LoadError> {
        Ok(Scene {
            camera: file.camera,
            light: file.light,
            spheres: file.spheres,
            bounces: file.bounces,
            gamma: file.gamma,
        })
    }

    fn to_file(&self) -> SceneFile {
        SceneFile::of(self)
    }
}
