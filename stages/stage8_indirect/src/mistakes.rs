//! Chapter 8's classic mistakes, drawn on purpose with `--mistake` for the book's
//! "What goes wrong": the chapter's path loop ([`radiance`](crate::radiance)) with
//! one thing wrong.

use clap::ValueEnum;
use common::random::PixelRng;
use common::{DVec3, Material, Ray};
use stage2_spheres::Scene;
use stage4_shadows::direct_light;
use stage5_mirror::reflect;
use stage6_refraction::through_glass;

use crate::Stage8;
use crate::sampling::cosine_direction;

/// A mistake of chapter 8.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// Directions drawn with density cos/pi but divided by the uniform density 1/(2
    /// pi): each bounce weighs its light by 2 cos instead of 1, so light arriving
    /// at a slant counts too little and light along the normal too much
    UniformDensity,
    /// The path's weight not multiplied by the albedo at a bounce: every surface
    /// sends back all the light that reaches it, whatever its colour
    NoAlbedoWeight,
}

impl Stage8 {
    /// [`Stage8::mean_radiance`] with `mistake` made in every path.
    pub fn mean_radiance_with(
        &self,
        mistake: Mistake,
        scene: &Scene,
        ray: Ray,
        x: u32,
        y: u32,
    ) -> DVec3 {
        let mut sum = DVec3::ZERO;
        for sample in 0..self.samples {
            let mut rng = PixelRng::new(self.seed, x, y, sample);
            sum += mistake.radiance(scene, ray, &mut rng, self.epsilon);
        }
        sum / f64::from(self.samples)
    }
}

impl Mistake {
    /// The light one random path brings back along `ray`, with this mistake made.
    pub fn radiance(
        self,
        scene: &Scene,
        ray: Ray,
        rng: &mut PixelRng,
        epsilon: f64,
    ) -> DVec3 {
        let mut radiance = DVec3::ZERO;
        let mut weight = DVec3::ONE;
        let mut ray = ray;
        let mut bounces_left = scene.bounces;
        loop {
            let Some(hit) = scene.hit(&ray) else {
                return radiance;
            };
            let (point, normal) = (hit.point, hit.normal);
            ray = match *hit.material {
                Material::Diffuse { albedo } => {
                    radiance += weight * direct_light(scene, &hit, albedo, epsilon);
                    if bounces_left == 0 {
                        return radiance;
                    }
                    let direction = cosine_direction(normal, rng);
                    weight *= match self {
                        // (albedo / pi) cos / (1 / (2 pi)) = 2 albedo cos
                        Mistake::UniformDensity => {
                            2.0 * albedo * direction.dot(normal)
                        }
                        Mistake::NoAlbedoWeight => DVec3::ONE,
                    };
                    Ray::new(point + epsilon * normal, direction)
                }
                _ if bounces_left == 0 => return radiance,
                Material::Mirror => Ray::new(
                    point + epsilon * normal,
                    reflect(ray.direction, normal),
                ),
                Material::Glass { ior } => through_glass(&ray, &hit, ior, epsilon),
                _ => return radiance,
            };
            bounces_left -= 1;
        }
    }
}
