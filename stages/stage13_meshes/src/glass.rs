//! Glass on a mesh: chapter 12's, with the reflected ray started above the surface
//! and the refracted one below it, along the geometric normal.

use crate::Hit;
use common::Ray;
use common::random::PixelRng;
use stage5_mirror::reflect;
use stage6_refraction::refract;
use stage12_fresnel::{fresnel, unit};

use crate::light::above;
use crate::side::leaves;

/// Where a ray entering the surface starts: a little below the point, along the
/// geometric normal.
pub fn below(hit: &Hit, epsilon: f64) -> common::DVec3 {
    hit.point - epsilon * hit.geometric_normal
}

// ANCHOR: glass
/// Chapter 12's glass: reflected with the Fresnel probability, refracted otherwise,
/// about the smooth normal; the reflected ray starts [`above`] the surface and the
/// refracted one [`below`] it. `None` when the smooth normal sends the ray to the
/// wrong side of the triangle's plane ([`leaves`]): it carries no light.
pub fn glass(
    ray: &Ray,
    hit: &Hit,
    ior: f64,
    epsilon: f64,
    rng: &mut PixelRng,
) -> Option<Ray> {
    let eta = if hit.outside { 1.0 / ior } else { ior };
    let normal = hit.normal;
    // The smooth normal may lean past a grazing ray: then the ray arrives along the
    // surface, where glass reflects everything.
    let cos_i = f64::max(-ray.direction.dot(normal), 0.0);
    let reflectance = fresnel(cos_i, eta).unpolarised();
    let reflected = || {
        let direction = unit(reflect(ray.direction, normal));
        leaves(hit, direction, true)
            .then(|| Ray::new(above(hit, epsilon), direction))
    };
    if rng.uniform() < reflectance {
        return reflected();
    }
    match refract(ray.direction, normal, eta) {
        Some(direction) => {
            let direction = unit(direction);
            leaves(hit, direction, false)
                .then(|| Ray::new(below(hit, epsilon), direction))
        }
        None => reflected(),
    }
}
// ANCHOR_END: glass
