//! Chapter 12's classic mistakes, drawn on purpose with `--mistake` for the book's
//! "What goes wrong": the chapter's path loop ([`radiance`](crate::radiance)) with
//! its glass done wrong.

use clap::ValueEnum;
use common::random::PixelRng;
use common::{DVec3, Hit, Material, Ray};
use stage4_shadows::direct_light;
use stage5_mirror::reflect;
use stage6_refraction::refract;
use stage8_indirect::{cosine_direction, survives};
use stage9_antialiasing::Scene;
use stage10_area_light::{Lamp, direct_from_lamp};

use crate::fresnel::fresnel;
use crate::glass::unit;

/// A mistake of chapter 12.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// The Fresnel reflectance computed with the two indices swapped: from outside,
    /// light past 50 degrees is "totally reflected", and the glass ball wears a
    /// mirror ring
    SwappedIndices,
    /// Both the reflected and the refracted ray followed, each with the path's
    /// whole weight, instead of one of them with its probability: glass sends back
    /// more light than it receives (see it glow with --furnace)
    BothUnweighted,
}

/// Where a path stands: the light it may still gather is worth `weight`.
#[derive(Clone, Copy)]
struct State {
    weight: DVec3,
    bounces_left: u32,
    lamp_counts: bool,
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
        let start = State {
            weight: DVec3::ONE,
            bounces_left: scene.bounces,
            lamp_counts: true,
        };
        self.traced(scene, lamp.as_ref(), ray, start, rng, (epsilon, roulette))
    }

    /// Chapter 12's loop from `ray` on; with both rays followed at glass, it calls
    /// itself.
    fn traced(
        self,
        scene: &Scene,
        lamp: Option<&Lamp>,
        mut ray: Ray,
        mut state: State,
        rng: &mut PixelRng,
        (epsilon, roulette): (f64, bool),
    ) -> DVec3 {
        let mut radiance = DVec3::ZERO;
        loop {
            let hit = scene.hit(&ray);
            if let Some(lamp) = lamp
                && lamp.met_first(&ray, hit.map(|hit| hit.t))
            {
                if state.lamp_counts {
                    radiance += state.weight * lamp.radiance;
                }
                return radiance;
            }
            let Some(hit) = hit else {
                return radiance;
            };
            let (point, normal) = (hit.point, hit.normal);
            ray = match *hit.material {
                Material::Diffuse { albedo } => {
                    match lamp {
                        None => {
                            radiance += state.weight
                                * direct_light(scene, &hit, albedo, epsilon)
                        }
                        Some(lamp) => {
                            match direct_from_lamp(
                                scene, &hit, albedo, lamp, epsilon, rng,
                            ) {
                                Some(direct) => {
                                    radiance += state.weight * direct;
                                    state.lamp_counts = false;
                                }
                                None => state.lamp_counts = true,
                            }
                        }
                    }
                    if state.bounces_left == 0 {
                        return radiance;
                    }
                    state.weight *= albedo;
                    if roulette && !survives(&mut state.weight, albedo, rng) {
                        return radiance;
                    }
                    Ray::new(
                        point + epsilon * normal,
                        cosine_direction(normal, rng),
                    )
                }
                _ if state.bounces_left == 0 => return radiance,
                Material::Mirror => {
                    state.lamp_counts = true;
                    Ray::new(
                        point + epsilon * normal,
                        reflect(ray.direction, normal),
                    )
                }
                Material::Glass { ior } => {
                    state.lamp_counts = true;
                    match self {
                        Mistake::SwappedIndices => {
                            swapped_glass(&ray, &hit, ior, epsilon, rng)
                        }
                        Mistake::BothUnweighted => {
                            let next = State {
                                bounces_left: state.bounces_left - 1,
                                ..state
                            };
                            let eta = if hit.outside { 1.0 / ior } else { ior };
                            let reflected = Ray::new(
                                point + epsilon * normal,
                                unit(reflect(ray.direction, normal)),
                            );
                            let settings = (epsilon, roulette);
                            radiance += self.traced(
                                scene, lamp, reflected, next, rng, settings,
                            );
                            if let Some(direction) =
                                refract(ray.direction, normal, eta)
                            {
                                let refracted = Ray::new(
                                    point - epsilon * normal,
                                    unit(direction),
                                );
                                radiance += self.traced(
                                    scene, lamp, refracted, next, rng, settings,
                                );
                            }
                            return radiance;
                        }
                    }
                }
                _ => return radiance,
            };
            state.bounces_left -= 1;
        }
    }
}

/// Chapter 12's glass, with the indices swapped in the Fresnel reflectance.
fn swapped_glass(
    ray: &Ray,
    hit: &Hit,
    ior: f64,
    epsilon: f64,
    rng: &mut PixelRng,
) -> Ray {
    let eta = if hit.outside { 1.0 / ior } else { ior };
    let (point, normal) = (hit.point, hit.normal);
    let cos_i = -ray.direction.dot(normal);
    // The mistake: n2 / n1.
    let reflectance = fresnel(cos_i, 1.0 / eta).unpolarised();
    let reflected = || {
        Ray::new(
            point + epsilon * normal,
            unit(reflect(ray.direction, normal)),
        )
    };
    if rng.uniform() < reflectance {
        return reflected();
    }
    match refract(ray.direction, normal, eta) {
        Some(direction) => Ray::new(point - epsilon * normal, unit(direction)),
        None => reflected(),
    }
}
