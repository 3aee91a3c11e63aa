//! # Chapter 10: a spherical lamp
//!
//! A point light casts shadows with edges as sharp as a knife's: a point is either
//! in sight of it or not. A real lamp has a size, and from the edge of a shadow
//! part of it is hidden, part in sight: the shadow fades over a penumbra. Here the
//! light becomes a glowing ball. Its direct light at a point is an integral over
//! the cone of directions in which the ball is seen; one shadow ray per diffuse
//! hit, in a direction drawn evenly over that cone, estimates it (next-event
//! estimation). Rays can now meet the lamp: the camera and mirrors show it, and a
//! diffuse bounce that meets it adds nothing, since the shadow ray already counted
//! its light. With a radius of 0 the light is chapter 9's point, and the stage
//! renders chapter 9's pixels bit for bit.

mod chance;
pub mod chapter;
mod cone;
mod direct;
pub mod function_check;
mod lamp;
mod mistakes;
mod options;
mod path;
pub mod sampler_check;
mod scene;

pub use chance::radiance_by_chance;
pub use cone::Cone;
pub use direct::{direct_at, direct_from_lamp};
pub use lamp::Lamp;
pub use mistakes::Mistake;
pub use options::{Flags, Options};
pub use path::radiance;
pub use scene::{LAMP_RADIUS, scene};

use std::time::Duration;

use common::random::PixelRng;
use common::{CameraRays, DVec3, Filter, Material, Ray, Stage};
use stage9_antialiasing::Scene;
use stage9_antialiasing::{Paths, Stage9, pixel_point};

/// The stage: the chapter's figure.
#[derive(Clone, Copy, Debug)]
pub struct Stage10 {
    /// How the paths of a pixel are traced.
    pub paths: Paths,
    /// The filter of the chapter's scene, if not its own.
    pub filter: Option<Filter>,
    /// The radius of the chapter's lamp, if not its own.
    pub lamp_radius: Option<f64>,
    /// Gather the lamp's light only by meeting it ([`radiance_by_chance`]).
    pub by_chance: bool,
    /// Draw one of the chapter's classic mistakes instead.
    pub mistake: Option<Mistake>,
}

impl Default for Stage10 {
    fn default() -> Self {
        Stage10 {
            paths: Stage9::default().paths,
            filter: None,
            lamp_radius: None,
            by_chance: false,
            mistake: None,
        }
    }
}

impl Stage10 {
    // ANCHOR: mean_radiance
    /// The estimate of pixel (x, y): chapter 9's mean of paths through points of
    /// the pixel, each path followed by this chapter's loop.
    pub fn mean_radiance(
        &self,
        scene: &Scene,
        camera: &CameraRays,
        x: u32,
        y: u32,
    ) -> DVec3 {
        self.mean_of(scene, camera, x, y, radiance)
    }

    /// The mean of paths through points of the pixel, each followed by `path`.
    pub fn mean_of(
        &self,
        scene: &Scene,
        camera: &CameraRays,
        x: u32,
        y: u32,
        path: impl Fn(&Scene, Ray, &mut PixelRng, f64, bool) -> DVec3,
    ) -> DVec3 {
        let Paths {
            epsilon, roulette, ..
        } = self.paths;
        self.paths.mean(x, y, |camera_rng, rng| {
            let (u, v) = pixel_point(&scene.filter, x, y, camera_rng);
            path(scene, camera.through(u, v), rng, epsilon, roulette)
        })
    }
    // ANCHOR_END: mean_radiance
}

impl Stage for Stage10 {
    const NAME: &'static str = "stage10_area_light";
    type Scene = Scene;

    fn scene(&self) -> Scene {
        let mut scene = scene();
        scene.filter = self.filter.unwrap_or(scene.filter);
        scene.light.radius = self.lamp_radius.unwrap_or(scene.light.radius);
        scene
    }

    fn shades(&self, material: &Material) -> bool {
        matches!(
            material,
            Material::Diffuse { .. } | Material::Mirror | Material::Glass { .. }
        )
    }

    fn pixel(&self, scene: &Scene, camera: &CameraRays, x: u32, y: u32) -> DVec3 {
        match (self.mistake, self.by_chance) {
            (Some(mistake), _) => {
                self.mean_of(scene, camera, x, y, |s, r, rng, e, ro| {
                    mistake.radiance(s, r, rng, e, ro)
                })
            }
            (None, true) => self.mean_of(scene, camera, x, y, radiance_by_chance),
            (None, false) => self.mean_radiance(scene, camera, x, y),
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
