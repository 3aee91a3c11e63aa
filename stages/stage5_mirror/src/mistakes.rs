//! Chapter 5's classic mistake, drawn on purpose with `--mistake` for the book's
//! "What goes wrong": the chapter's listing with one thing wrong.

use clap::ValueEnum;
use common::{DVec3, Material, Ray};
use stage2_spheres::Scene;

use crate::reflect::reflect;

/// A mistake of chapter 5.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// The reflected ray started exactly at the hit point, without the offset: it
    /// may hit its own mirror at once
    MirrorNoOffset,
}

impl Mistake {
    /// The radiance along `ray` with this mistake made: on a mirror, what the
    /// mistaken reflected ray brings back; anything else as the chapter shades it.
    pub fn radiance(
        self,
        scene: &Scene,
        ray: &Ray,
        epsilon: f64,
        bounces_left: u32,
    ) -> DVec3 {
        match self {
            Mistake::MirrorNoOffset => {
                let Some(hit) = scene.hit(ray) else {
                    return DVec3::ZERO;
                };
                if *hit.material != Material::Mirror || bounces_left == 0 {
                    return crate::radiance(scene, ray, epsilon, bounces_left);
                }
                let reflected =
                    Ray::new(hit.point, reflect(ray.direction, hit.normal));
                self.radiance(scene, &reflected, epsilon, bounces_left - 1)
            }
        }
    }
}
