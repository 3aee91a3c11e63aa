//! Shading of chapter 3: diffuse surfaces with an albedo.

use std::f64::consts::PI;

use common::{DVec3, Material, Ray};
use stage1_light::irradiance;
use stage2_spheres::Scene;

// ANCHOR: radiance
/// Radiance towards the camera from the first surface the ray meets: the diffuse
/// BRDF, `albedo / pi`, times the irradiance from the light.
pub fn radiance(scene: &Scene, ray: &Ray) -> DVec3 {
    let Some(hit) = scene.hit(ray) else {
        return DVec3::ZERO;
    };
    let Material::Diffuse { albedo } = *hit.material else {
        // Not shaded here: `Stage::shades` refuses such scenes up front.
        return DVec3::ZERO;
    };
    albedo / PI * irradiance(&scene.light, hit.point, hit.normal)
}
// ANCHOR_END: radiance

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_coloured_surface_sends_back_its_albedo_of_the_white_radiance() {
        let scene = crate::scene();
        let ray = Ray::new(DVec3::new(0.0, 0.0, 30.0), DVec3::NEG_Z);
        let white = stage1_light::radiance(&scene, &ray);
        let grey = radiance(&scene, &ray);
        assert!((grey - 0.8 * white).length() < 1e-12, "{grey} vs {white}");
    }
}
