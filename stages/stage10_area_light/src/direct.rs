//! Direct light from the lamp: next-event estimation, one shadow ray per diffuse
//! hit, aimed at a random point of the lamp.

use std::f64::consts::PI;

use common::random::PixelRng;
use common::{DVec3, Hit, Ray};
use stage4_shadows::direct_light;
use stage9_antialiasing::Scene;

use crate::cone::Cone;
use crate::lamp::Lamp;

// ANCHOR: direct_from_lamp
/// The light that a diffuse surface of the given albedo sends back from the lamp,
/// estimated with one direction drawn evenly over the cone in which the lamp is
/// seen. The integral of `(albedo / pi) L cos` over the cone, sampled with the
/// density `1 / solid_angle`, is estimated by `(albedo / pi) L cos * solid_angle`
/// when the shadow ray reaches the lamp, and by nothing when something is in the
/// way or the direction is below the surface.
///
/// `None` from inside the lamp, where no cone can be aimed at: the path then counts
/// the lamp's light when its next ray meets it.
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
        // This part of the lamp is below the surface's horizon.
        return Some(DVec3::ZERO);
    }
    let shadow_ray = Ray::new(hit.point + epsilon * hit.normal, direction);
    if scene
        .hit(&shadow_ray)
        .is_some_and(|blocker| blocker.t < distance)
    {
        return Some(DVec3::ZERO); // something stands between the point and the lamp
    }
    Some(albedo * (lamp.radiance * cos * cone.solid_angle() / PI))
}
// ANCHOR_END: direct_from_lamp

// ANCHOR: direct_at
/// The direct light at a diffuse hit: chapter 4's from a point light, or the lamp's
/// by a shadow ray into its cone ([`direct_from_lamp`]). `None` from inside the
/// lamp.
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
