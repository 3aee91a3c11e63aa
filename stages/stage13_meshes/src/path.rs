//! Chapter 13's paths: chapter 12's loop, with rays leaving a surface offset along
//! the geometric normal.

use crate::{Hit, Scene};
use common::random::PixelRng;
use common::{DVec3, Material, Ray};
use stage5_mirror::reflect;
use stage8_indirect::{cosine_direction, survives};
use stage10_area_light::Lamp;

use crate::glass::glass;
use crate::light::{above, direct_at};
use crate::side::leaves;

/// What a path makes of each hit before shading it (the scene is the one hit).
pub type Seen = for<'a> fn(&'a Scene, Hit<'a>) -> Hit<'a>;

/// The light one random path brings back along `ray`: [`path`] with every hit
/// shaded as it is.
pub fn radiance(
    scene: &Scene,
    ray: Ray,
    rng: &mut PixelRng,
    epsilon: f64,
    roulette: bool,
) -> DVec3 {
    path(scene, ray, rng, epsilon, roulette, |_, hit| hit)
}

// ANCHOR: path
/// The light one random path brings back along `ray`: chapter 12's loop, where
/// meshes are hit like spheres (`scene.hit` meets both), shaded with their smooth
/// normal, and every ray leaving a surface starts along its geometric normal
/// ([`above`]); a ray the smooth normal sends through the triangle's plane
/// carries no light ([`leaves`]). `seen` is what the loop makes of each hit (the
/// chapter's mistakes change it; [`radiance`] leaves it alone). Without meshes,
/// this is chapter 12's loop exactly: for a sphere both normals are the same.
pub fn path(
    scene: &Scene,
    ray: Ray,
    rng: &mut PixelRng,
    epsilon: f64,
    roulette: bool,
    seen: Seen,
) -> DVec3 {
    let lamp = Lamp::of(&scene.light);
    let mut radiance = DVec3::ZERO; // the light gathered so far
    let mut weight = DVec3::ONE; // what the light found next is worth
    let mut ray = ray;
    let mut bounces_left = scene.bounces;
    let mut lamp_counts = true; // whether meeting the lamp adds its light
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
        let Some(hit) = hit.map(|hit| seen(scene, hit)) else {
            return radiance; // the path leaves the scene
        };
        let (normal, lift) = (hit.normal, above(&hit, epsilon));
        ray = match *hit.material {
            Material::Diffuse { albedo } => {
                let direct =
                    direct_at(scene, &hit, albedo, lamp.as_ref(), epsilon, rng);
                if let Some(direct) = direct {
                    radiance += weight * direct;
                }
                // Counted by the shadow ray, the lamp must not be added again by
                // the next ray; inside the lamp there was no shadow ray.
                lamp_counts = direct.is_none();
                if bounces_left == 0 {
                    return radiance;
                }
                weight *= albedo;
                if roulette && !survives(&mut weight, albedo, rng) {
                    return radiance;
                }
                let direction = cosine_direction(normal, rng);
                if !leaves(&hit, direction, true) {
                    return radiance; // into the triangle's plane: no light
                }
                Ray::new(lift, direction)
            }
            // No bounce left for a mirror or glass.
            _ if bounces_left == 0 => return radiance,
            Material::Mirror => {
                lamp_counts = true;
                let direction = reflect(ray.direction, normal);
                if !leaves(&hit, direction, true) {
                    return radiance;
                }
                Ray::new(lift, direction)
            }
            Material::Glass { ior } => {
                lamp_counts = true;
                let Some(next) = glass(&ray, &hit, ior, epsilon, rng) else {
                    return radiance;
                };
                next
            }
            // Not shaded here: `Stage::shades` refuses such scenes first.
            _ => return radiance,
        };
        bounces_left -= 1;
    }
}
// ANCHOR_END: path
