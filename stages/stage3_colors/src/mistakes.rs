//! Chapter 3's classic mistake, drawn on purpose with `--mistake` for the book's
//! "What goes wrong": the chapter's listing with one thing wrong.

use std::f64::consts::PI;

use clap::ValueEnum;
use common::{DVec3, Material, Ray};
use stage1_light::irradiance;
use stage2_spheres::Scene;

/// A mistake of chapter 3.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// Colours from 0 to 255 instead of 0 to 1: every surface sends back up to 255
    /// times the light it receives
    Albedo255,
}

impl Mistake {
    /// The radiance along the camera ray `ray` with this mistake made.
    pub fn radiance(self, scene: &Scene, ray: &Ray) -> DVec3 {
        match self {
            Mistake::Albedo255 => {
                let Some(hit) = scene.hit(ray) else {
                    return DVec3::ZERO;
                };
                let Material::Diffuse { albedo } = *hit.material else {
                    return DVec3::ZERO;
                };
                255.0 * albedo / PI
                    * irradiance(&scene.light, hit.point, hit.normal)
            }
        }
    }
}
