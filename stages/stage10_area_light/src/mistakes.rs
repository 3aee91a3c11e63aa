//! Chapter 10's classic mistakes, drawn on purpose with `--mistake` for the book's
//! "What goes wrong": the chapter's path loop ([`radiance`](crate::radiance)) with
//! one thing wrong.

use std::f64::consts::PI;

use clap::ValueEnum;
use common::random::PixelRng;
use common::{DVec3, Hit, Material, Ray};
use stage4_shadows::direct_light;
use stage5_mirror::reflect;
use stage6_refraction::through_glass;
use stage8_indirect::{cosine_direction, survives};
use stage9_antialiasing::Scene;

use crate::cone::Cone;
use crate::direct::direct_from_lamp;
use crate::lamp::Lamp;

/// A mistake of chapter 10.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// A diffuse bounce that meets the lamp adds its radiance, although the shadow
    /// ray at that bounce already counted it: the lamp's direct light counted
    /// twice, and speckled with the bounces that happen to meet it
    CountedTwice,
    /// The cone's size computed as 1 - cos(theta_max), as written: for a small lamp
    /// far away cos(theta_max) rounds to 1 and the lamp's light to nothing (see it
    /// with --lamp-radius 1e-7)
    OneMinusCos,
}

impl Mistake {
    /// The light one random path brings back along `ray`, with this mistake made.
    pub fn radiance(
        self,
        scene: &Scene,
        ray: Ray,
        rng: &mut PixelRng,
        epsilon: f64,
        roulette: bool,
    ) -> DVec3 {
        let lamp = Lamp::of(&scene.light);
        let mut radiance = DVec3::ZERO;
        let mut weight = DVec3::ONE;
        let mut ray = ray;
        let mut bounces_left = scene.bounces;
        let mut lamp_counts = true;
        loop {
            let hit = scene.hit(&ray);
            if let Some(lamp) = &lamp
                && lamp.met_first(&ray, hit.map(|hit| hit.t))
            {
                if lamp_counts {
                    radiance += weight * lamp.radiance;
                }
                return radiance;
            }
            let Some(hit) = hit else {
                return radiance;
            };
            let (point, normal) = (hit.point, hit.normal);
            ray = match *hit.material {
                Material::Diffuse { albedo } => {
                    let direct = match &lamp {
                        None => Some(direct_light(scene, &hit, albedo, epsilon)),
                        Some(lamp) => {
                            self.direct(scene, &hit, albedo, lamp, epsilon, rng)
                        }
                    };
                    if let Some(direct) = direct {
                        radiance += weight * direct;
                    }
                    // The mistake of counting twice: the next ray adds the lamp
                    // again.
                    lamp_counts = self == Mistake::CountedTwice || direct.is_none();
                    if bounces_left == 0 {
                        return radiance;
                    }
                    weight *= albedo;
                    if roulette && !survives(&mut weight, albedo, rng) {
                        return radiance;
                    }
                    Ray::new(
                        point + epsilon * normal,
                        cosine_direction(normal, rng),
                    )
                }
                _ if bounces_left == 0 => return radiance,
                Material::Mirror => {
                    lamp_counts = true;
                    Ray::new(
                        point + epsilon * normal,
                        reflect(ray.direction, normal),
                    )
                }
                Material::Glass { ior } => {
                    lamp_counts = true;
                    through_glass(&ray, &hit, ior, epsilon)
                }
                _ => return radiance,
            };
            bounces_left -= 1;
        }
    }

    fn direct(
        self,
        scene: &Scene,
        hit: &Hit,
        albedo: DVec3,
        lamp: &Lamp,
        epsilon: f64,
        rng: &mut PixelRng,
    ) -> Option<DVec3> {
        match self {
            Mistake::CountedTwice => {
                direct_from_lamp(scene, hit, albedo, lamp, epsilon, rng)
            }
            Mistake::OneMinusCos => {
                let cone = Cone::towards(lamp, hit.point)?;
                let r = lamp.ball.radius;
                let sin2_max = r * r / (cone.distance * cone.distance);
                let naive = Cone {
                    one_minus_cos_max: 1.0 - (1.0 - sin2_max).sqrt(),
                    ..cone
                };
                let (direction, distance) = naive.sample(rng);
                let cos = direction.dot(hit.normal);
                let shadow_ray =
                    Ray::new(hit.point + epsilon * hit.normal, direction);
                if cos <= 0.0
                    || scene.hit(&shadow_ray).is_some_and(|b| b.t < distance)
                {
                    return Some(DVec3::ZERO);
                }
                Some(albedo * (lamp.radiance * cos * naive.solid_angle() / PI))
            }
        }
    }
}
