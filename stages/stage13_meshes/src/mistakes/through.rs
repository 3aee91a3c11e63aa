//! Chapter 13's loop without its rule of sides, for `--mistake through-the-plane`:
//! a copy of [`path`](crate::path) whose bounces and reflections go on to whichever
//! side of the triangle's plane they point. Kept apart, as chapter 12 keeps its
//! mistakes, so that the chapter's listing stays the plain loop; its glass is the
//! chapter's own.

use crate::Scene;
use common::random::PixelRng;
use common::{DVec3, Material, Ray};
use stage5_mirror::reflect;
use stage8_indirect::{cosine_direction, survives};
use stage10_area_light::Lamp;

use crate::glass::glass;
use crate::light::{above, direct_at};

/// The light one random path brings back along `ray`, a ray that the smooth
/// normal sends through the triangle's plane followed all the same: it meets the
/// triangle it left at once and scatters there a second time.
pub fn path_through_the_plane(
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
        let (normal, lift) = (hit.normal, above(&hit, epsilon));
        ray = match *hit.material {
            Material::Diffuse { albedo } => {
                let direct =
                    direct_at(scene, &hit, albedo, lamp.as_ref(), epsilon, rng);
                if let Some(direct) = direct {
                    radiance += weight * direct;
                }
                lamp_counts = direct.is_none();
                if bounces_left == 0 {
                    return radiance;
                }
                weight *= albedo;
                if roulette && !survives(&mut weight, albedo, rng) {
                    return radiance;
                }
                Ray::new(lift, cosine_direction(normal, rng)) // the mistake
            }
            _ if bounces_left == 0 => return radiance,
            Material::Mirror => {
                lamp_counts = true;
                Ray::new(lift, reflect(ray.direction, normal)) // the mistake
            }
            Material::Glass { ior } => {
                lamp_counts = true;
                let Some(next) = glass(&ray, &hit, ior, epsilon, rng) else {
                    return radiance;
                };
                next
            }
            _ => return radiance,
        };
        bounces_left -= 1;
    }
}
