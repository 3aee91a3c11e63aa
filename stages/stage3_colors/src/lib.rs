//! # Chapter 3: colours
//!
//! Each sphere gets an albedo: the fraction of the light it sends back, per colour
//! channel. The white diffuse surface of chapter 1 had a BRDF of `1 / pi`; a
//! coloured one has `albedo / pi` (Figure 3).

pub mod chapter;
pub mod function_check;
mod mistakes;
mod options;
mod scene;
mod shading;

pub use mistakes::Mistake;
pub use options::Options;
pub use scene::{POWER, albedo_of, scene};
pub use shading::radiance;

use common::{CameraRays, DVec3, Material, Stage};
use stage2_spheres::Scene;

/// The stage: Figure 3.
#[derive(Clone, Copy, Debug, Default)]
pub struct Stage3 {
    /// Draw one of the chapter's classic mistakes instead.
    pub mistake: Option<Mistake>,
}

impl Stage for Stage3 {
    const NAME: &'static str = "stage3_colors";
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
