//! # Chapter 6: a glass sphere
//!
//! Light that enters glass bends towards the normal, and bends back on the way out (Snell's law,
//! `n1 sin(theta1) = n2 sin(theta2)`). A ray that hits the glass sphere goes on in the refracted
//! direction, through the sphere and out of it, and the pixel takes what it finds there: the
//! room, upside down, as through a lens (Figure 7).
//!
//! Leaving the glass at a grazing angle, there is no refracted direction: the square root in the
//! formula has a negative argument. The light is then reflected entirely, inside the glass (total
//! internal reflection), and so is our ray.

mod options;
mod refract;
mod scene;
mod shading;

pub use options::Options;
pub use refract::refract;
pub use scene::{IOR, glass_sphere, scene};
pub use shading::{radiance, through_glass};

use common::{CameraRays, DVec3, Material, Scene, Stage};
use stage4_shadows::EPSILON;

/// The stage: Figure 7.
#[derive(Clone, Copy, Debug)]
pub struct Stage6 {
    /// How far from the surface secondary rays (shadow, reflected, refracted) start.
    pub epsilon: f64,
}

impl Default for Stage6 {
    fn default() -> Self {
        Stage6 { epsilon: EPSILON }
    }
}

impl Stage for Stage6 {
    const NAME: &'static str = "stage6_refraction";

    fn scene(&self) -> Scene {
        scene()
    }

    fn shades(&self, material: &Material) -> bool {
        matches!(
            material,
            Material::Diffuse { .. } | Material::Mirror | Material::Glass { .. }
        )
    }

    fn pixel(&self, scene: &Scene, camera: &CameraRays, x: u32, y: u32) -> DVec3 {
        radiance(
            scene,
            &camera.through_pixel(x, y),
            self.epsilon,
            scene.bounces,
        )
    }
}
