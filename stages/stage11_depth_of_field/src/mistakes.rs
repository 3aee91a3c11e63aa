//! Chapter 11's classic mistakes, drawn on purpose with `--mistake` for the book's
//! "What goes wrong": the chapter's lens ray
//! ([`through_lens`](crate::through_lens)) with one thing wrong.

use clap::ValueEnum;
use common::random::PixelRng;
use common::{CameraRays, DVec3, Ray};
use stage9_antialiasing::Scene;
use stage9_antialiasing::{Paths, pixel_point};
use stage10_area_light::radiance;

use crate::Stage11;
use crate::lens::{Lens, disc_point};

/// A mistake of chapter 11.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// The ray starts from a point of the lens but keeps the pinhole's direction,
    /// as if the lens were focused at infinity: nothing is in focus, and what is
    /// near is the most blurred
    PinholeDirection,
    /// The point of the lens drawn on the unit disc and not scaled by the aperture:
    /// a lens of radius 1 whatever the scene asks (see it with --aperture 0.25,
    /// which should be nearly sharp)
    UnscaledLens,
}

impl Mistake {
    /// The estimate of pixel (x, y) with this mistake made: chapter 11's, its lens
    /// rays wrong.
    pub fn mean_radiance(
        self,
        stage: &Stage11,
        scene: &Scene,
        camera: &CameraRays,
        x: u32,
        y: u32,
    ) -> DVec3 {
        let Paths {
            epsilon, roulette, ..
        } = stage.paths;
        let lens = Lens::of(&scene.camera);
        stage.paths.mean(x, y, |camera_rng, rng| {
            let (u, v) = pixel_point(&scene.filter, x, y, camera_rng);
            let ray = match &lens {
                Some(lens) => self.through_lens(camera, lens, u, v, camera_rng),
                None => camera.through(u, v),
            };
            radiance(scene, ray, rng, epsilon, roulette)
        })
    }

    /// The ray through the point `(u, v)` of the image from a random point of the
    /// lens, with this mistake made.
    pub fn through_lens(
        self,
        camera: &CameraRays,
        lens: &Lens,
        u: f64,
        v: f64,
        rng: &mut PixelRng,
    ) -> Ray {
        let towards = camera.towards(u, v);
        let in_focus =
            camera.origin() + towards * (lens.focus_distance / camera.depth());
        let (a, b) = disc_point(rng);
        let radius = match self {
            // The mistake: the unit disc as it was drawn.
            Mistake::UnscaledLens => 1.0,
            Mistake::PinholeDirection => lens.aperture_radius,
        };
        let on_lens =
            camera.origin() + radius * (a * camera.right() + b * camera.up());
        match self {
            Mistake::PinholeDirection => Ray::new(on_lens, towards.normalize()),
            Mistake::UnscaledLens => {
                Ray::new(on_lens, (in_focus - on_lens).normalize())
            }
        }
    }
}
