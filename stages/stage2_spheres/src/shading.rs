//! Chapter 1's shading, on chapter 2's scene.

use std::f64::consts::PI;

use common::{DVec3, Ray};
use stage1_light::irradiance;

use crate::closest::Scene;

// ANCHOR: radiance
/// Chapter 1's radiance: the white surface's `irradiance / pi`, of the closest
/// surface the ray meets now.
pub fn radiance(scene: &Scene, ray: &Ray) -> DVec3 {
    let Some(hit) = scene.hit(ray) else {
        return DVec3::ZERO; // nothing there: black
    };
    DVec3::splat(irradiance(&scene.light, hit.point, hit.normal) / PI)
}
// ANCHOR_END: radiance
