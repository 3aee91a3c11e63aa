//! # Chapter 7: gamma correction
//!
//! A display does not show a pixel value `v` as the brightness `v`: it shows about
//! `v^2.2`. The images of chapters 1 to 6 wrote linear radiance straight into the
//! file, so the screen darkened every mid-tone: a surface receiving a fifth of the
//! light of a white one was shown at a thirtieth of its brightness. Encoding each
//! value as `v^(1/2.2)` before writing it undoes the display's power, so what the
//! screen shows is proportional to the radiance computed.
//!
//! That changes the exposure. Without gamma, the light had to be made brighter than
//! it should be for the far walls to show at all, at the risk of burning out what
//! is near the light. With gamma, the dark parts are lifted by the encoding itself,
//! so the light can be dimmed until nothing burns out, and the image is brighter
//! and less contrasted (Figure 8). The shading is chapter 6's, unchanged.

mod channel;
pub mod chapter;
pub mod function_check;
mod mistakes;
mod options;
mod scene;

pub use channel::channel;
pub use mistakes::Mistake;
pub use options::Options;
pub use scene::{GAMMA, POWER, scene};
/// The flags every later stage keeps: stage6_refraction's, since chapter 7 adds none.
pub use stage6_refraction::Flags;
pub use stage6_refraction::radiance;

use common::encode::Channel;
use common::{CameraRays, DVec3, Material, Stage};
use stage2_spheres::Scene;
use stage4_shadows::EPSILON;

/// The stage: Figure 8.
#[derive(Clone, Copy, Debug)]
pub struct Stage7 {
    /// How far from the surface secondary rays start.
    pub epsilon: f64,
    /// The light's power: [`POWER`] for Figure 8; chapter 6's 5e4 shows gamma's
    /// effect alone.
    pub power: f64,
    /// Draw one of the chapter's classic mistakes instead.
    pub mistake: Option<Mistake>,
}

impl Default for Stage7 {
    fn default() -> Self {
        Stage7 {
            epsilon: EPSILON,
            power: POWER,
            mistake: None,
        }
    }
}

impl Stage for Stage7 {
    const NAME: &'static str = "stage7_gamma";
    type Scene = Scene;

    fn scene(&self) -> Scene {
        let mut scene = scene();
        scene.light.power = self.power;
        match self.mistake {
            Some(mistake) => mistake.scene(scene),
            None => scene,
        }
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

    fn channel(&self) -> Channel {
        channel
    }
}
