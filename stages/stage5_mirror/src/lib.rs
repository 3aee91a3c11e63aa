//! # Chapter 5: a mirror
//!
//! A mirror has no colour of its own: it shows what lies in the reflected
//! direction. Where a ray hits the mirror sphere, a new ray leaves the hit point in
//! the direction `r = i - 2 <i, N> N`, and the pixel takes the radiance that ray
//! brings back. That ray may hit the mirror again, so shading becomes recursive,
//! bounded by the scene's number of bounces (Figure 6).

pub mod chapter;
pub mod function_check;
mod mistakes;
mod options;
mod reflect;
mod scene;
mod shading;

pub use mistakes::Mistake;
pub use options::Options;
pub use reflect::reflect;
pub use scene::{mirror_sphere, on_the_floor, scene};
pub use shading::radiance;
/// The flags every later stage keeps: stage4_shadows's, since chapter 5 adds none.
pub use stage4_shadows::Flags;

use common::{CameraRays, DVec3, Material, Stage};
use stage2_spheres::Scene;
use stage4_shadows::EPSILON;

/// The stage: Figure 6.
#[derive(Clone, Copy, Debug)]
pub struct Stage5 {
    /// How far above the surface secondary rays (shadow, reflected) start.
    pub epsilon: f64,
    /// Draw one of the chapter's classic mistakes instead.
    pub mistake: Option<Mistake>,
}

impl Default for Stage5 {
    fn default() -> Self {
        Stage5 {
            epsilon: EPSILON,
            mistake: None,
        }
    }
}

impl Stage for Stage5 {
    const NAME: &'static str = "stage5_mirror";
    type Scene = Scene;

    fn scene(&self) -> Scene {
        scene()
    }

    fn shades(&self, material: &Material) -> bool {
        matches!(material, Material::Diffuse { .. } | Material::Mirror)
    }

    fn pixel(&self, scene: &Scene, camera: &CameraRays, x: u32, y: u32) -> DVec3 {
        let ray = camera.through_pixel(x, y);
        match self.mistake {
            Some(mistake) => {
                mistake.radiance(scene, &ray, self.epsilon, scene.bounces)
            }
            None => radiance(scene, &ray, self.epsilon, scene.bounces),
        }
    }
}
