//! Chapter 12's paths: chapter 10's loop, with glass that reflects as well as refracts.

use common::random::PixelRng;
use common::{DVec3, Material, Ray, Scene};
use stage4_shadows::direct_light;
use stage5_mirror::reflect;
use stage8_indirect::{cosine_direction, survives};
use stage10_area_light::{Lamp, direct_from_lamp};

use crate::glass::fresnel_glass;

// ANCHOR: radiance
/// The light one random path brings back along `ray`: chapter 10's loop, where glass reflects
/// or refracts at random with the Fresnel probabilities ([`fresnel_glass`]). Without glass in
/// the scene, this is chapter 10's loop exactly: the random number glass draws is the only new
/// one.
pub fn radiance(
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
    let mut lamp_counts = true; // whether the lamp's light is still to be added if it is met
    loop {
        let hit = scene.hit(&ray);
        if let Some(lamp) = &lamp
            && lamp.met_first(&ray, hit.map(|hit| hit.t))
        {
            if lamp_counts {
                radiance += weight * lamp.radiance;
            }
            return radiance; // the lamp is black: nothing goes on from it
        }
        let Some(hit) = hit else {
            return radiance; // the path leaves the scene
        };
        let (point, normal) = (hit.point, hit.normal);
        ray = match *hit.material {
            Material::Diffuse { albedo } => {
                match &lamp {
                    None => radiance += weight * direct_light(scene, &hit, albedo, epsilon),
                    Some(lamp) => match direct_from_lamp(scene, &hit, albedo, lamp, epsilon, rng) {
                        Some(direct) => {
                            radiance += weight * direct;
                            lamp_counts = false; // counted: the next ray must not add it again
                        }
                        None => lamp_counts = true, // inside the lamp: the next ray counts it
                    },
                }
                if bounces_left == 0 {
                    return radiance;
                }
                weight *= albedo;
                if roulette && !survives(&mut weight, albedo, rng) {
                    return radiance;
                }
                Ray::new(point + epsilon * normal, cosine_direction(normal, rng))
            }
            _ if bounces_left == 0 => return radiance,
            Material::Mirror => {
                lamp_counts = true; // a mirror shows the lamp: no shadow ray looked there
                Ray::new(point + epsilon * normal, reflect(ray.direction, normal))
            }
            // ANCHOR: glass_arm
            Material::Glass { ior } => {
                lamp_counts = true;
                fresnel_glass(&ray, &hit, ior, epsilon, rng) // reflected or refracted, at random
            }
            // ANCHOR_END: glass_arm
            _ => return radiance, // not shaded here: `Stage::shades` refuses such scenes first
        };
        bounces_left -= 1;
    }
}
// ANCHOR_END: radiance
