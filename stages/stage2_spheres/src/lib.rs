//! # Chapter 2: several spheres
//!
//! The centre sphere now stands in a room. There are no planes in this course, only
//! spheres: the walls, floor and ceiling are six huge spheres, of which the camera
//! sees only the near caps, nearly flat. A ray may pass through several spheres;
//! the one it meets first is the one seen: chapter 2's scene ([`Scene`]) is chapter
//! 1's, whose hit is the closest of the spheres (`Scene::closest_hit`). Shading is
//! still chapter 1's (Figure 2).

pub mod chapter;
mod closest;
mod file;
pub mod function_check;
mod mistakes;
mod options;
mod scene;
mod shading;

pub use closest::Scene;
pub use mistakes::Mistake;
pub use options::Options;
pub use scene::{POWER, room, scene};
pub use shading::radiance;

use common::{CameraRays, DVec3, Material, Stage};

/// The stage: Figure 2.
#[derive(Clone, Copy, Debug, Default)]
pub struct Stage2 {
    /// Draw one of the chapter's classic mistakes instead.
    pub mistake: Option<Mistake>,
}

impl Stage for Stage2 {
    const NAME: &'static str = "stage2_spheres";
    type Scene = Scene;

    fn scene(&self) -> Scene {
        scene()
    }

    fn shades(&self, material: &Material) -> bool {
        matches!(material, Material::Diffuse { .. })
    }

    fn pixel(&self, scene: &Scene, camera: &CameraRays, x: u32, y: u32) -> DVec3 {
        let ray = camera.through_pixel(x, y);
        match self.mistake {
            Some(mistake) => mistake.radiance(scene, &ray),
            None => radiance(scene, &ray),
        }
    }
}
