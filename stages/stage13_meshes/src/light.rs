//! Direct light at a point of a mesh: chapters 4 and 10's, with the shadow ray
//! started along the geometric normal.

use std::f64::consts::PI;

use crate::{Hit, Scene};
use common::random::PixelRng;
use common::{DVec3, Ray};
use stage10_area_light::{Cone, Lamp};

// ANCHOR: above
/// Where a ray leaving the surface on the side the ray came from starts: a little
/// above the point, along the normal of the triangle's plane (or the sphere's
/// normal). The smooth normal leans away from the plane, and a point a little along
/// it can lie below the plane: the ray would meet the triangle it leaves.
pub fn above(hit: &Hit, epsilon: f64) -> DVec3 {
    hit.point + epsilon * hit.geometric_normal
}
// ANCHOR_END: above

// ANCHOR: direct_light
/// Chapter 4's direct light from a point light: `albedo / pi` times the irradiance
/// `I / (4 pi d^2) <l, N>`, with `N` the smooth normal, or black when the light is
/// behind the surface or something lies between. The shadow ray starts
/// [`above`] the surface and asks only whether something is in the way
/// ([`Scene::blocked`]).
pub fn direct_light(
    scene: &Scene,
    hit: &Hit,
    albedo: DVec3,
    epsilon: f64,
) -> DVec3 {
    let light = &scene.light;
    let to_light = light.position - hit.point;
    let d2 = to_light.length_squared();
    let cos = to_light.dot(hit.normal) / d2.sqrt();
    if cos <= 0.0 {
        return DVec3::ZERO; // the light is behind the surface
    }
    let origin = above(hit, epsilon);
    let to_light = light.position - origin;
    let distance = to_light.length();
    if scene.blocked(&Ray::new(origin, to_light / distance), distance) {
        return DVec3::ZERO; // in the shadow of something
    }
    albedo * (light.power * cos / (4.0 * PI * PI * d2))
}
// ANCHOR_END: direct_light

// ANCHOR: direct_from_lamp
/// Chapter 10's direct light from the lamp, one shadow ray aimed at a random point
/// of it, started [`above`] the surface. `None` from inside the lamp.
pub fn direct_from_lamp(
    scene: &Scene,
    hit: &Hit,
    albedo: DVec3,
    lamp: &Lamp,
    epsilon: f64,
    rng: &mut PixelRng,
) -> Option<DVec3> {
    let cone = Cone::towards(lamp, hit.point)?;
    let (direction, distance) = cone.sample(rng);
    let cos = direction.dot(hit.normal);
    if cos <= 0.0 {
        return Some(DVec3::ZERO); // this part of the lamp is below the horizon
    }
    if scene.blocked(&Ray::new(above(hit, epsilon), direction), distance) {
        return Some(DVec3::ZERO); // something stands between the point and the lamp
    }
    Some(albedo * (lamp.radiance * cos * cone.solid_angle() / PI))
}
// ANCHOR_END: direct_from_lamp

// ANCHOR: direct_at
/// The direct light at a diffuse hit, as chapter 10's `direct_at` chose it: from
/// the point light, or from the lamp by a shadow ray into its cone, each started
/// [`above`] the surface. `None` from inside the lamp.
pub fn direct_at(
    scene: &Scene,
    hit: &Hit,
    albedo: DVec3,
    lamp: Option<&Lamp>,
    epsilon: f64,
    rng: &mut PixelRng,
) -> Option<DVec3> {
    match lamp {
        None => Some(direct_light(scene, hit, albedo, epsilon)),
        Some(lamp) => direct_from_lamp(scene, hit, albedo, lamp, epsilon, rng),
    }
}
// ANCHOR_END: direct_at
