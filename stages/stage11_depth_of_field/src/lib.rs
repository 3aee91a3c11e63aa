//! # Chapter 11: depth of field
//!
//! A pinhole lets through one ray per point of the image, so everything is sharp,
//! near and far. A camera has a lens: light from one point of the scene enters over
//! the whole aperture and is bent to meet again at one point of the image, if the
//! point lies at the distance the lens is focused at; from nearer or farther, it
//! spreads over a small disc, the circle of confusion. Here the eye becomes a thin
//! lens: each path starts from a random point of the aperture and is aimed at the
//! point of the plane in focus that the pinhole's ray would reach. With an aperture
//! of radius 0 the stage draws no point of the lens and renders chapter 10's
//! pixels, bit for bit.

pub mod chapter;
pub mod function_check;
mod lens;
mod mistakes;
mod options;
pub mod sampler_check;
mod scene;

pub use lens::{Lens, disc_point, through_lens};
pub use mistakes::Mistake;
pub use options::{Flags, Options};
pub use scene::{APERTURE_RADIUS, FOCUS_DISTANCE, scene};

use std::time::Duration;

use common::random::PixelRng;
use common::{CameraRays, DVec3, Filter, Material, Ray, Stage};
use stage9_antialiasing::Scene;
use stage9_antialiasing::{Paths, Stage9, pixel_point};
use stage10_area_light::radiance;

/// The stage: the chapter's figure.
#[derive(Clone, Copy, Debug)]
pub struct Stage11 {
    /// How the paths of a pixel are traced.
    pub paths: Paths,
    /// The filter of the chapter's scene, if not its own.
    pub filter: Option<Filter>,
    /// The aperture radius of the chapter's lens, if not its own.
    pub aperture_radius: Option<f64>,
    /// The focus distance of the chapter's lens, if not its own.
    pub focus_distance: Option<f64>,
    /// The radius of the chapter's lamp, if not its own.
    pub lamp_radius: Option<f64>,
    /// Draw one of the chapter's classic mistakes instead.
    pub mistake: Option<Mistake>,
}

impl Default for Stage11 {
    fn default() -> Self {
        Stage11 {
            paths: Stage9::default().paths,
            filter: None,
            aperture_radius: None,
            focus_distance: None,
            lamp_radius: None,
            mistake: None,
        }
    }
}

impl Stage11 {
    // ANCHOR: mean_radiance
    /// The estimate of pixel (x, y): chapter 9's mean of paths through points of
    /// the pixel, each starting from a point of the lens and followed by chapter
    /// 10's loop.
    pub fn mean_radiance(
        &self,
        scene: &Scene,
        camera: &CameraRays,
        x: u32,
        y: u32,
    ) -> DVec3 {
        self.mean_of(scene, camera, x, y, radiance)
    }

    /// The mean of paths through points of the pixel and of the lens, each followed
    /// by `path` in `scene`: this chapter's scene, or a later chapter's built
    /// around it (`AsRef`).
    pub fn mean_of<S: AsRef<Scene>>(
        &self,
        scene: &S,
        camera: &CameraRays,
        x: u32,
        y: u32,
        path: impl Fn(&S, Ray, &mut PixelRng, f64, bool) -> DVec3,
    ) -> DVec3 {
        let Paths {
            epsilon, roulette, ..
        } = self.paths;
        let filtered: &Scene = scene.as_ref();
        let lens = Lens::of(&filtered.camera);
        self.paths.mean(x, y, |camera_rng, rng| {
            let (u, v) = pixel_point(&filtered.filter, x, y, camera_rng);
            let ray = match &lens {
                Some(lens) => through_lens(camera, lens, u, v, camera_rng),
                None => camera.through(u, v), // a pinhole
            };
            path(scene, ray, rng, epsilon, roulette)
        })
    }
    // ANCHOR_END: mean_radiance
}

impl Stage for Stage11 {
    const NAME: &'static str = "stage11_depth_of_field";
    type Scene = Scene;

    fn scene(&self) -> Scene {
        let mut scene = scene();
        scene.filter = self.filter.unwrap_or(scene.filter);
        scene.light.radius = self.lamp_radius.unwrap_or(scene.light.radius);
        let camera = &mut scene.camera;
        camera.aperture_radius =
            self.aperture_radius.unwrap_or(camera.aperture_radius);
        camera.focus_distance = self.focus_distance.or(camera.focus_distance);
        scene
    }

    fn shades(&self, material: &Material) -> bool {
        matches!(
            material,
            Material::Diffuse { .. } | Material::Mirror | Material::Glass { .. }
        )
    }

    fn pixel(&self, scene: &Scene, camera: &CameraRays, x: u32, y: u32) -> DVec3 {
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
