//! # Chapter 6: a glass sphere
//!
//! Light that enters glass bends towards the normal, and bends back on the way out
//! (Snell's law, `n1 sin(theta1) = n2 sin(theta2)`). A ray that hits the glass
//! sphere goes on in the refracted direction, through the sphere and out of it, and
//! the pixel takes what it finds there: the room, upside down, as through a lens
//! (Figure 7).
//!
//! Leaving the glass at a grazing angle, there is no refracted direction: the
//! square root in the formula has a negative argument. The light is then reflected
//! entirely, inside the glass (total internal reflection), and so is our ray.

pub mod chapter;
pub mod function_check;
mod mistakes;
mod options;
mod reflections;
mod refract;
mod scene;
mod shading;

pub use mistakes::{Mistake, NAN_COLOUR};
pub use options::Options;
pub use reflections::{Reflections, count_reflections};
pub use refract::refract;
pub use scene::{IOR, air_bubble, glass_sphere, scene, scene_with_bubble};
pub use shading::{radiance, through_glass};
/// The flags every later stage keeps: stage5_mirror's, since chapter 6 adds none.
pub use stage5_mirror::Flags;

use std::time::Duration;

use common::{CameraRays, DVec3, Material, Stage};
use stage2_spheres::Scene;
use stage4_shadows::EPSILON;

/// The stage: Figure 7.
#[derive(Clone, Copy, Debug)]
pub struct Stage6 {
    /// How far from the surface secondary rays (shadow, reflected, refracted)
    /// start.
    pub epsilon: f64,
    /// Put an air bubble inside the glass sphere, where light is totally reflected.
    pub bubble: bool,
    /// Draw one of the chapter's classic mistakes instead.
    pub mistake: Option<Mistake>,
}

impl Default for Stage6 {
    fn default() -> Self {
        Stage6 {
            epsilon: EPSILON,
            bubble: false,
            mistake: None,
        }
    }
}

impl Stage for Stage6 {
    const NAME: &'static str = "stage6_refraction";
    type Scene = Scene;

    fn scene(&self) -> Scene {
        if self.bubble {
            scene_with_bubble()
        } else {
            scene()
        }
    }

    fn shades(&self, material: &Material) -> bool {
        matches!(
            material,
            Material::Diffuse { .. } | Material::Mirror | Material::Glass { .. }
        )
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

    /// How many camera rays reach the glass, and how many are totally reflected in
    /// it.
    fn summary(
        &self,
        scene: &Scene,
        width: u32,
        height: u32,
        _elapsed: Duration,
    ) -> String {
        let counts = count_reflections(scene, width, height, self.epsilon);
        format!(
            " ({} camera rays reach glass, {} of them totally reflected inside it)",
            counts.into_glass, counts.totally_reflected
        )
    }
}
