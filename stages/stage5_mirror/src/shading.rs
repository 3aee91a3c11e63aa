//! Shading of chapter 5: diffuse surfaces and mirrors.

use common::{DVec3, Material, Ray};
use stage2_spheres::Scene;
use stage4_shadows::direct_light;

use crate::reflect::reflect;

// ANCHOR: radiance
/// Radiance towards the ray's origin from what it meets: direct light on a diffuse
/// surface, and on a mirror, the radiance of the reflected ray, as long as bounces
/// are left.
pub fn radiance(
    scene: &Scene,
    ray: &Ray,
    epsilon: f64,
    bounces_left: u32,
) -> DVec3 {
    let Some(hit) = scene.hit(ray) else {
        return DVec3::ZERO;
    };
    match *hit.material {
        Material::Diffuse { albedo } => direct_light(scene, &hit, albedo, epsilon),
        // No bounce left: the path brings back no light.
        _ if bounces_left == 0 => DVec3::ZERO,
        Material::Mirror => {
            let direction = reflect(ray.direction, hit.normal);
            let reflected = Ray::new(hit.point + epsilon * hit.normal, direction);
            radiance(scene, &reflected, epsilon, bounces_left - 1)
        }
        // Not shaded here: `Stage::shades` refuses such scenes up front.
        _ => DVec3::ZERO,
    }
}
// ANCHOR_END: radiance

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene;
    use stage4_shadows::EPSILON;

    #[test]
    fn the_mirror_shows_what_the_reflected_ray_sees() {
        let scene = scene();
        let mirror = crate::mirror_sphere();
        // Straight at the mirror's front: the ray comes back along itself, to the
        // wall behind the camera.
        let ray =
            Ray::new(mirror.center + DVec3::new(0.0, 0.0, 30.0), DVec3::NEG_Z);
        let seen = radiance(&scene, &ray, EPSILON, 5);
        let back = Ray::new(
            mirror.center + DVec3::new(0.0, 0.0, 10.0 + EPSILON),
            DVec3::Z,
        );
        let expected = stage4_shadows::radiance(&scene, &back, EPSILON);
        assert!((seen - expected).length() < 1e-9, "{seen} vs {expected}");
        assert!(seen.length() > 0.0);
    }

    #[test]
    fn with_no_bounces_left_the_mirror_is_black() {
        let scene = scene();
        let mirror = crate::mirror_sphere();
        let ray =
            Ray::new(mirror.center + DVec3::new(0.0, 0.0, 30.0), DVec3::NEG_Z);
        assert_eq!(radiance(&scene, &ray, EPSILON, 0), DVec3::ZERO);
    }

    #[test]
    fn between_two_mirrors_the_bounces_run_out() {
        // Two mirrors facing each other, nothing else: the ray bounces until none
        // are left.
        let mut mirrors = scene();
        mirrors.spheres = vec![
            common::Sphere::new(
                "a",
                DVec3::new(0.0, 0.0, -20.0),
                10.0,
                Material::Mirror,
            ),
            common::Sphere::new(
                "b",
                DVec3::new(0.0, 0.0, 20.0),
                10.0,
                Material::Mirror,
            ),
        ]
        .into();
        let ray = Ray::new(DVec3::ZERO, DVec3::NEG_Z);
        assert_eq!(radiance(&mirrors, &ray, EPSILON, 64), DVec3::ZERO);
    }
}
