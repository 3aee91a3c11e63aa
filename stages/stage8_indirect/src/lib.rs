//! # Chapter 8: indirect light
//!
//! Until now a diffuse surface was lit by the light alone. In a room, it is also lit by every
//! other surface: the floor brightens the underside of the sphere, a red wall tints what stands
//! near it. The light arriving at a point from all directions is an integral (the rendering
//! equation), which this chapter estimates by Monte Carlo: at each diffuse hit, besides the
//! direct light, one random direction is followed, and what comes back along it, times the
//! albedo, is added. Averaged over many paths per pixel, the noise fades as `1 / sqrt(n)`
//! (Figures 9 to 12: 1, 10, 100 and 1000 paths per pixel).

mod options;
mod sampling;
mod scene;
mod shading;

pub use options::Options;
pub use sampling::{cosine_direction, tangent_frame};
pub use scene::{POWER, scene};
pub use shading::LightPath;

use std::time::Duration;

use common::random::PixelRng;
use common::side_by_side::{self, SIDE_BY_SIDE};
use common::{CameraRays, DVec3, Material, Scene, Stage};
use stage4_shadows::EPSILON;

/// Paths per pixel of a default run: Figure 11.
pub const SAMPLES: u32 = 100;

/// The stage: Figures 9 to 12, by the number of samples.
#[derive(Clone, Copy, Debug)]
pub struct Indirect {
    /// How far from the surface secondary rays start.
    pub epsilon: f64,
    /// Paths traced per pixel and averaged.
    pub samples: u32,
    /// Seed of the random numbers; each pixel draws from its own stream derived from it.
    pub seed: u64,
    /// End paths at random at diffuse bounces (Russian roulette), weighting the survivors so the
    /// estimate stays unbiased. Off for the figures.
    pub roulette: bool,
}

impl Default for Indirect {
    fn default() -> Self {
        Indirect {
            epsilon: EPSILON,
            samples: SAMPLES,
            seed: 0,
            roulette: false,
        }
    }
}

impl Stage for Indirect {
    const NAME: &'static str = "stage8_indirect";

    fn scene(&self) -> Scene {
        scene()
    }

    fn shades(&self, _material: &Material) -> bool {
        true
    }

    // ANCHOR: pixel
    /// The mean radiance of `samples` paths through the pixel's centre, each with its own random
    /// numbers, followed side by side, [`SIDE_BY_SIDE`] at a time.
    fn pixel(&self, scene: &Scene, camera: &CameraRays, x: u32, y: u32) -> DVec3 {
        let ray = camera.through_pixel(x, y);
        let path = |sample| {
            let rng = PixelRng::new(self.seed, x, y, sample);
            LightPath::new(ray, scene.bounces, rng, self.epsilon, self.roulette)
        };
        let mut sum = DVec3::ZERO;
        for first in (0..self.samples).step_by(SIDE_BY_SIDE) {
            let count = (self.samples - first).min(SIDE_BY_SIDE as u32) as usize;
            let leader = path(first);
            // Places beyond `count` hold copies of the first path, which are not followed.
            let mut paths: [LightPath; SIDE_BY_SIDE] = std::array::from_fn(|i| match i {
                0 => leader.clone(),
                i if i < count => path(first + i as u32),
                _ => leader.clone(),
            });
            side_by_side::follow(scene, &mut paths[..count]);
            sum += paths[..count]
                .iter()
                .map(|path| path.radiance)
                .sum::<DVec3>();
        }
        sum / f64::from(self.samples)
    }
    // ANCHOR_END: pixel

    fn summary(&self, elapsed: Duration) -> String {
        let per_sample = elapsed.as_secs_f64() / f64::from(self.samples);
        let plural = if self.samples == 1 { "" } else { "s" };
        let samples = self.samples;
        format!(" ({samples} sample{plural} per pixel, {per_sample:.4} s per sample)")
    }
}
