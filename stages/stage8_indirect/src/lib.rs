//! # Chapter 8: indirect light
//!
//! Until now a diffuse surface was lit by the light alone. In a room, it is also
//! lit by every other surface: the floor brightens the underside of the sphere, a
//! red wall tints what stands near it. The light arriving at a point from all
//! directions is an integral (the rendering equation), which this chapter estimates
//! by Monte Carlo: at each diffuse hit, besides the direct light, one random
//! direction is followed, and what comes back along it, times the albedo, is added.
//! Averaged over many paths per pixel, the noise fades as `1 / sqrt(n)` (Figures 9
//! to 12: 1, 10, 100 and 1000 paths per pixel).

pub mod chapter;
mod fast;
mod mistakes;
mod options;
pub mod packed;
mod packed_scene;
mod path;
mod roulette;
pub mod sampler_check;
mod sampling;
mod scene;
pub mod side_by_side;

pub use mistakes::Mistake;
pub use options::{Flags, Options};
pub use packed_scene::PackedScene;
pub use path::radiance;
pub use roulette::survives;
pub use sampling::{cosine_direction, tangent_frame};
pub use scene::{POWER, scene};

use std::time::Duration;

use common::{CameraRays, DVec3, Material, Stage};
use stage4_shadows::EPSILON;

/// Paths per pixel of a default run: Figure 11.
pub const SAMPLES: u32 = 100;

/// The stage: Figures 9 to 12, by the number of samples.
#[derive(Clone, Copy, Debug)]
pub struct Stage8 {
    /// How far from the surface secondary rays start.
    pub epsilon: f64,
    /// Paths traced per pixel and averaged.
    pub samples: u32,
    /// Seed of the random numbers; each pixel draws from its own stream derived
    /// from it.
    pub seed: u64,
    /// End paths at random at diffuse bounces (Russian roulette), weighting the
    /// survivors so the estimate stays unbiased. Off for the figures.
    pub roulette: bool,
    /// Run the chapter's own code, one path at a time ([`Stage8::mean_radiance`]),
    /// instead of the fast engine of Appendix A ([`Stage8::mean_radiance_fast`]).
    /// The pixels are the same.
    pub plain: bool,
    /// Draw one of the chapter's classic mistakes instead (with the chapter's
    /// code).
    pub mistake: Option<Mistake>,
}

impl Default for Stage8 {
    fn default() -> Self {
        Stage8 {
            epsilon: EPSILON,
            samples: SAMPLES,
            seed: 0,
            roulette: false,
            plain: false,
            mistake: None,
        }
    }
}

impl Stage for Stage8 {
    const NAME: &'static str = "stage8_indirect";
    type Scene = PackedScene;

    fn scene(&self) -> PackedScene {
        PackedScene::new(scene())
    }

    fn shades(&self, material: &Material) -> bool {
        matches!(
            material,
            Material::Diffuse { .. } | Material::Mirror | Material::Glass { .. }
        )
    }

    /// The mean radiance of `samples` paths through the pixel's centre.
    fn pixel(
        &self,
        scene: &PackedScene,
        camera: &CameraRays,
        x: u32,
        y: u32,
    ) -> DVec3 {
        let ray = camera.through_pixel(x, y);
        if let Some(mistake) = self.mistake {
            return self.mean_radiance_with(mistake, scene, ray, x, y);
        }
        if self.plain {
            self.mean_radiance(scene, ray, x, y)
        } else {
            self.mean_radiance_fast(scene, ray, x, y)
        }
    }

    fn summary(
        &self,
        _scene: &PackedScene,
        _width: u32,
        _height: u32,
        elapsed: Duration,
    ) -> String {
        let per_sample = elapsed.as_secs_f64() / f64::from(self.samples);
        let plural = if self.samples == 1 { "" } else { "s" };
        let samples = self.samples;
        format!(
            " ({samples} sample{plural} per pixel, {per_sample:.4} s per sample)"
        )
    }

    fn channel(&self) -> common::encode::Channel {
        stage7_gamma::channel
    }
}
