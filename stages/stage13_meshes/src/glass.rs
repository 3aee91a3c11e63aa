//! Glass on a mesh: chapter 12's, with the reflected ray started above the surface
//! and the refracted one below it, along the geometric normal.

use common::random::PixelRng;
use common::{Hit, Ray};
use stage5_mirror::reflect;
use stage6_refraction::refract;
use stage12_fresnel::{fresnel, unit};

use crate::light::above;

/// Where a ray entering the surface starts: a little below the point, along the
/// geometric normal.
pub fn below(hit: &Hit, epsilon: f64) -> common::DVec3 {
    hit.point - epsilon * hit.geometric_normal
}

// ANCHOR: glass
/// Chapter 12's glass: reflected with the Fresnel probability, refracted otherwise,
/// about the smooth normal; the reflected ray starts [`above`] the surface and the
/// refracted one [`below`] it.
pub fn glass(
    ray: &Ray,
    hit: &Hit,
    ior: f64,
    epsilon: f64,
    rng: &mut PixelRng,
) -> Ray {
    let eta = if hit.outside { 1.0 / ior } else { ior };
    let normal = hit.normal;
    // The smooth normal may lean past a grazing ray: then the ray arrives along the
    // surface, where glass reflects everything.
    let cos_i = f64::max(-ray.direction.dot(normal), 0.0);
    let reflectance = fresnel(cos_i, eta).unpolarised();
    let reflected =
        || Ray::new(above(hit, epsilon), unit(reflect(ray.direction, normal)));
    if rng.uniform() < reflectance {
        return reflected();
    }
    match refract(ray.direction, normal, eta) {
        Some(direction) => Ray::new(below(hit, epsilon), unit(direction)),
        None => reflected(),
    }
}
// ANCHOR_END: glass
