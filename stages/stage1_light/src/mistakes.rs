//! Chapter 1's classic mistakes, drawn on purpose with `--mistake` for the book's
//! "What goes wrong". None of this is the chapter's code: each is its listing with
//! one thing wrong.

use std::f64::consts::PI;

use clap::ValueEnum;
use common::{DVec3, Ray, Scene};

/// A mistake of chapter 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// Irradiance without the cosine: every point lit as if it faced the light
    NoCosine,
    /// The report's formula as the pixel, without the 1/pi of the BRDF: pi times
    /// too bright
    NoPi,
    /// The camera ray's direction left unnormalised (its length is about 443
    /// pixels), so the ray-sphere equation, which assumes a unit direction, gives
    /// wrong distances
    UnnormalisedRay,
}

impl Mistake {
    /// The radiance along the camera ray `ray` with this mistake made.
    pub fn radiance(self, scene: &Scene, ray: &Ray) -> DVec3 {
        match self {
            Mistake::NoCosine => {
                let Some(hit) = scene.hit(ray) else {
                    return DVec3::ZERO;
                };
                let d2 = (scene.light.position - hit.point).length_squared();
                DVec3::splat(scene.light.power / (4.0 * PI * d2) / PI)
            }
            Mistake::NoPi => {
                let Some(hit) = scene.hit(ray) else {
                    return DVec3::ZERO;
                };
                DVec3::splat(crate::irradiance(&scene.light, hit.point, hit.normal))
            }
            Mistake::UnnormalisedRay => {
                // The direction before `normalize()`: the camera's formula gives a
                // vector whose length is the image plane's distance, W / (2 tan(30
                // degrees)) = 443.4 at the course's 512 pixels, and a little more
                // off the centre.
                let long = Ray {
                    origin: ray.origin,
                    direction: ray.direction * 443.4,
                };
                let Some(hit) = scene.hit(&long) else {
                    return DVec3::ZERO;
                };
                DVec3::splat(
                    crate::irradiance(&scene.light, hit.point, hit.normal) / PI,
                )
            }
        }
    }
}
