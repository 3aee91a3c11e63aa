//! # Chapter 2: several spheres
//!
//! The centre sphere now stands in a room. There are no planes in this course, only
//! spheres: the walls, floor and ceiling are six huge spheres, of which the camera
//! sees only the near caps, nearly flat. A ray may pass through several spheres;
//! the one it meets first is the one seen (the closest hit, `Scene::closest_hit` in
//! `common`). Shading is still chapter 1's (Figure 2).

pub mod function_check;
mod mistakes;
mod options;
mod scene;

pub use mistakes::Mistake;
pub use options::Options;
pub use scene::{POWER, room, scene};
pub use stage1_light::radiance;

use common::{CameraRays, DVec3, Material, Scene, Stage};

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
