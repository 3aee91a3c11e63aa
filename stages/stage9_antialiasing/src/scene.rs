//! The scene of chapter 9: chapter 8's, with a pixel filter.

use std::ops::{Deref, DerefMut};
use std::path::Path;

use common::scene_file::LoadError;
use common::{CourseScene, Filter, SceneFile};

/// The standard deviation of the Gaussian filter, in pixels: pbrt's default, wide
/// enough to smooth an edge over about two pixels, narrow enough to keep the image
/// sharp.
pub const SIGMA: f64 = 0.5;

/// The box filter's side, in pixels: the pixel itself.
pub const BOX_WIDTH: f64 = 1.0;

// ANCHOR: scene_type
/// What chapter 9 renders: chapter 8's scene of spheres, and how the paths of a
/// pixel are spread over it. Everything of chapter 8's scene reads as before
/// (`scene.spheres`, `scene.hit(&ray)`): Rust's `Deref` turns `scene.spheres` into
/// `scene.earlier.spheres`.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Chapter 8's scene: the camera, the light, the spheres, the bounces, the
    /// gamma.
    pub earlier: stage2_spheres::Scene,
    /// How the paths of a pixel are spread over it: through its centre, as until
    /// now, or over a box or a Gaussian.
    pub filter: Filter,
}

impl Deref for Scene {
    type Target = stage2_spheres::Scene;

    fn deref(&self) -> &stage2_spheres::Scene {
        &self.earlier
    }
}
// ANCHOR_END: scene_type

impl DerefMut for Scene {
    fn deref_mut(&mut self) -> &mut stage2_spheres::Scene {
        &mut self.earlier
    }
}

impl AsRef<Scene> for Scene {
    fn as_ref(&self) -> &Scene {
        self
    }
}

impl CourseScene for Scene {
    fn spheres_scene(&self) -> &common::Scene {
        &self.earlier.earlier
    }

    fn from_file(file: SceneFile, folder: &Path) -> Result<Self, LoadError> {
        let filter = file.filter;
        Ok(Scene {
            earlier: stage2_spheres::Scene::from_file(file, folder)?,
            filter,
        })
    }

    fn to_file(&self) -> SceneFile {
        SceneFile {
            filter: self.filter,
            ..self.earlier.to_file()
        }
    }
}

// ANCHOR: scene
/// Chapter 8's scene, each pixel's paths spread by a Gaussian filter.
pub fn scene() -> Scene {
    Scene {
        earlier: stage8_indirect::scene(),
        filter: Filter::Gaussian { sigma: SIGMA },
    }
}
// ANCHOR_END: scene
