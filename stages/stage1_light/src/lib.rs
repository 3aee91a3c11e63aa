//! # Chapter 1: light
//!
//! A ray leaves the camera through each pixel. Where it meets the sphere, the pixel
//! shows the light that the surface sends back towards the camera: the radiance.
//! This chapter's surface is white and diffuse, lit by one point light (Figure 1).
//! With `--flat`, the pixel is simply white wherever the ray hits, which is the
//! step before any lighting.

pub mod chapter;
pub mod function_check;
mod mistakes;
mod options;
mod scene;
mod shading;

pub use mistakes::Mistake;
pub use options::Options;
pub use scene::{POWER, scene};
pub use shading::{flat, irradiance, radiance};

use common::{CameraRays, DVec3, Material, Scene, Stage};

/// The stage: Figure 1, or the flat disc before it.
#[derive(Clone, Copy, Debug, Default)]
pub struct Stage1 {
    /// Draw every hit white, without lighting.
    pub flat: bool,
    /// Draw one of the chapter's classic mistakes instead.
    pub mistake: Option<Mistake>,
}

// ANCHOR: stage
impl Stage for Stage1 {
    const NAME: &'static str = "stage1_light";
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
            None if self.flat => flat(scene, &ray),
            None => radiance(scene, &ray),
        }
    }
}
// ANCHOR_END: stage
