//! Chapter 2's classic mistake, drawn on purpose with `--mistake` for the book's
//! "What goes wrong": the chapter's listing with one thing wrong.

use clap::ValueEnum;
use common::{DVec3, Ray};

use crate::Scene;

/// A mistake of chapter 2.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// The first sphere of the list that the ray hits, instead of the closest one
    FirstHit,
}

impl Mistake {
    /// The radiance along the camera ray `ray` with this mistake made.
    pub fn radiance(self, scene: &Scene, ray: &Ray) -> DVec3 {
        match self {
            Mistake::FirstHit => {
                // Chapter 1's hit: the first sphere of the list the ray meets.
                let Some(hit) = scene.earlier.hit(ray) else {
                    return DVec3::ZERO;
                };
                let irradiance =
                    stage1_light::irradiance(&scene.light, hit.point, hit.normal);
                DVec3::splat(irradiance / std::f64::consts::PI)
            }
        }
    }
}
