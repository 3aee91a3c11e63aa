//! # Chapter 9: anti-aliasing
//!
//! A pixel is not a point: it is a small square of the image, and its colour should
//! be the light arriving over all of it. Until now every path of a pixel went
//! through its centre, so an edge crossing a pixel left it wholly one side or the
//! other: staircases along every silhouette. Here each path goes through its own
//! point of the pixel, drawn at random from a filter (a box, or a Gaussian by the
//! Box-Muller transform). The points are drawn in proportion to the filter, so
//! every path counts the same in the mean, and the edges come out smooth. With
//! `--filter centre` the stage draws no point and renders chapter 8's pixels, bit
//! for bit: the camera's choices have a random stream of their own.
//!
//! This chapter, like the ones after it, runs its own plain code: chapter 8's fast
//! engine (Appendix A) stays with chapter 8.

mod camera_stream;
pub mod chapter;
mod filter;
pub mod function_check;
mod magnify;
mod mistakes;
mod options;
mod pixel;
pub mod sampler_check;
mod scene;

pub use camera_stream::camera_stream;
pub use filter::{box_offset, filter_offset, filter_weight, gaussian_offset};
pub use magnify::Magnifier;
pub use mistakes::Mistake;
pub use options::{FilterKind, Flags, Options};
pub use pixel::{Paths, pixel_point};
pub use scene::{BOX_WIDTH, SIGMA, Scene, scene};

use std::time::Duration;

use common::{CameraRays, DVec3, Filter, Material, Stage};
use stage4_shadows::EPSILON;
use stage8_indirect::radiance;

/// Paths per pixel of a default run.
pub const SAMPLES: u32 = 100;

/// The stage: the chapter's figure, or parts of it magnified.
#[derive(Clone, Copy, Debug)]
pub struct Stage9 {
    /// How the paths of a pixel are traced.
    pub paths: Paths,
    /// The filter of the chapter's scene, if not its own.
    pub filter: Option<Filter>,
    /// Draw part of the image larger.
    pub magnifier: Option<Magnifier>,
    /// Draw one of the chapter's classic mistakes instead.
    pub mistake: Option<Mistake>,
}

impl Default for Stage9 {
    fn default() -> Self {
        Stage9 {
            paths: Paths {
                samples: SAMPLES,
                seed: 0,
                epsilon: EPSILON,
                roulette: false,
            },
            filter: None,
            magnifier: None,
            mistake: None,
        }
    }
}

impl Stage9 {
    // ANCHOR: mean_radiance
    /// The estimate of pixel (x, y): the mean of paths through points of the pixel
    /// drawn from the scene's filter, each followed as in chapter 8.
    pub fn mean_radiance(
        &self,
        scene: &Scene,
        camera: &CameraRays,
        x: u32,
        y: u32,
    ) -> DVec3 {
        let Paths {
            epsilon, roulette, ..
        } = self.paths;
        self.paths.mean(x, y, |camera_rng, rng| {
            let (u, v) = pixel_point(&scene.filter, x, y, camera_rng);
            radiance(scene, camera.through(u, v), rng, epsilon, roulette)
        })
    }
    // ANCHOR_END: mean_radiance
}

impl Stage for Stage9 {
    const NAME: &'static str = "stage9_antialiasing";
    type Scene = Scene;

    fn scene(&self) -> Scene {
        let mut scene = scene();
        scene.filter = self.filter.unwrap_or(scene.filter);
        scene
    }

    fn shades(&self, material: &Material) -> bool {
        matches!(
            material,
            Material::Diffuse { .. } | Material::Mirror | Material::Glass { .. }
        )
    }

    fn pixel(&self, scene: &Scene, camera: &CameraRays, x: u32, y: u32) -> DVec3 {
        let (x, y) = match self.magnifier {
            Some(glass) => glass.source(camera, x, y),
            None => (x, y),
        };
        match self.mistake {
            Some(mistake) => mistake.mean_radiance(self, scene, camera, x, y),
            None => self.mean_radiance(scene, camera, x, y),
        }
    }

    fn summary(
        &self,
        _scene: &Scene,
        _width: u32,
        _height: u32,
        elapsed: Duration,
    ) -> String {
        self.paths.summary(elapsed)
    }

    fn channel(&self) -> common::encode::Channel {
        stage7_gamma::channel
    }
}
