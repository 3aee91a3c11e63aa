//! Glass that reflects and refracts: one of the two, chosen with the Fresnel
//! probability.

use common::random::PixelRng;
use common::{DVec3, Hit, Ray};
use stage5_mirror::reflect;
use stage6_refraction::refract;

use crate::fresnel::fresnel;

// ANCHOR: fresnel_glass
/// The ray that goes on from a hit on glass: reflected with the probability `R`
/// that the Fresnel equations give, refracted otherwise. Following one of the two,
/// each with its probability, and counting its light with the path's weight
/// unchanged, is an unbiased estimate of `R` times the reflected light plus `1 - R`
/// times the refracted light. Past the critical angle `R` is 1: chapter 6's total
/// internal reflection.
pub fn fresnel_glass(
    ray: &Ray,
    hit: &Hit,
    ior: f64,
    epsilon: f64,
    rng: &mut PixelRng,
) -> Ray {
    let eta = if hit.outside { 1.0 / ior } else { ior };
    let (point, normal) = (hit.point, hit.normal);
    let cos_i = -ray.direction.dot(normal);
    let reflectance = fresnel(cos_i, eta).unpolarised();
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
        // R = 1 past the critical angle: only rounding could come here.
        None => reflected(),
    }
}
/// The direction made a unit vector again. Inside a ball, a ray may now be
/// reflected dozens of times; the rounding error of each hit point tilts the
/// normal, which stretches the next direction, which moves the next hit point: left
/// alone, the error grows about fivefold at each reflection.
pub fn unit(direction: DVec3) -> DVec3 {
    direction.normalize()
}
// ANCHOR_END: fresnel_glass
