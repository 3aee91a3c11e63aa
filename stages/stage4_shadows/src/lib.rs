//! # Chapter 4: cast shadows
//!
//! A point is lit only if the light can see it. From the hit point, a shadow ray
//! goes towards the light; if it meets a sphere before reaching the light, the
//! point is in shadow (Figure 5).
//!
//! The shadow ray must not start exactly on the surface: the computed hit point
//! lies a rounding error above or below it, and from below, the shadow ray hits its
//! own surface at once. Half the points then shadow themselves, which is the
//! speckle of Figure 4 (`--epsilon 0`). Starting the shadow ray at `P + epsilon N`,
//! a little above the surface, removes it.

pub mod chapter;
pub mod function_check;
mod mistakes;
mod options;
mod shading;

pub use mistakes::Mistake;
pub use options::{Flags, Options};
pub use shading::{direct_light, light_visible, radiance};
/// Chapter 3's scene: only the shading changes.
pub use stage3_colors::scene;

use common::{CameraRays, DVec3, Material, Stage};
use stage2_spheres::Scene;

/// The default offset of the shadow ray's origin, in scene units (the centre
/// sphere's radius is 10): far above the rounding error of a hit point, far below
/// anything one can see.
pub const EPSILON: f64 = 1e-4;

/// The stage: Figure 5, or Figure 4 with `epsilon` 0.
#[derive(Clone, Copy, Debug)]
pub struct Stage4 {
    /// How far above the surface the shadow ray starts.
    pub epsilon: f64,
    /// Draw one of the chapter's classic mistakes instead.
    pub mistake: Option<Mistake>,
}

impl Default for Stage4 {
    fn default() -> Self {
        Stage4 {
            epsilon: EPSILON,
            mistake: None,
        }
    }
}

impl Stage for Stage4 {
    const NAME: &'static str = "stage4_shadows";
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
            Some(mistake) => mistake.radiance(scene, &ray, self.epsilon),
            None => radiance(scene, &ray, self.epsilon),
        }
    }
}
