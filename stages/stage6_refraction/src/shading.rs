//! Shading of chapter 6: diffuse surfaces, mirrors and glass.

use common::{DVec3, Hit, Material, Ray};
use stage2_spheres::Scene;
use stage4_shadows::direct_light;
use stage5_mirror::reflect;

use crate::refract::refract;

// ANCHOR: through_glass
/// The ray that goes on from a hit on glass: refracted through the surface, or
/// reflected when it meets the surface beyond the critical angle (total internal
/// reflection). It starts on the side it goes on.
pub fn through_glass(ray: &Ray, hit: &Hit, ior: f64, epsilon: f64) -> Ray {
    // Entering, the ray goes from air (1) into glass (ior); leaving, the other way.
    let eta = if hit.outside { 1.0 / ior } else { ior };
    let (point, normal) = (hit.point, hit.normal);
    match refract(ray.direction, normal, eta) {
        Some(direction) => Ray::new(point - epsilon * normal, direction),
        None => Ray::new(point + epsilon * normal, reflect(ray.direction, normal)),
    }
}
// ANCHOR_END: through_glass

// ANCHOR: radiance
/// Radiance towards the ray's origin from what it meets: direct light on a diffuse
/// surface; on a mirror, what the reflected ray brings; through glass, what the
/// refracted ray brings.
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
        Material::Glass { ior } => {
            let next = through_glass(ray, &hit, ior, epsilon);
            radiance(scene, &next, epsilon, bounces_left - 1)
        }
        // Not shaded here: `Stage::shades` refuses such scenes up front.
        _ => DVec3::ZERO,
    }
}
// ANCHOR_END: radiance

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{glass_sphere, scene};
    use stage4_shadows::EPSILON;

    #[test]
    fn a_ray_through_the_centre_of_the_glass_leaves_undeflected() {
        let scene = scene();
        let glass = glass_sphere();
        let ray = Ray::new(glass.center + DVec3::new(0.0, 0.0, 30.0), DVec3::NEG_Z);
        let through = radiance(&scene, &ray, EPSILON, 5);
        // Without the glass, the same ray would go on to the same point of the back
        // wall.
        let beyond = Ray::new(
            glass.center - DVec3::new(0.0, 0.0, 10.0 + EPSILON),
            DVec3::NEG_Z,
        );
        let expected = stage5_mirror::radiance(&scene, &beyond, EPSILON, 3);
        assert!(
            (through - expected).length() < 1e-9,
            "{through} vs {expected}"
        );
    }

    #[test]
    fn rays_that_stay_inside_the_glass_give_no_nan() {
        // Rays from the glass sphere's centre outwards, and rays grazing its
        // inside: they leave the glass or are totally reflected, never NaN.
        let scene = scene();
        let glass = glass_sphere();
        for i in 0..200 {
            let a = f64::from(i) * 0.0314;
            let direction =
                DVec3::new(libm::cos(a), libm::sin(a) * 0.3, libm::sin(a))
                    .normalize();
            let from_centre = Ray::new(glass.center, direction);
            assert!(radiance(&scene, &from_centre, EPSILON, 5).is_finite());
            let near_wall =
                glass.center + direction.any_orthonormal_vector() * 9.999;
            let grazing = Ray::new(near_wall, direction);
            assert!(radiance(&scene, &grazing, EPSILON, 5).is_finite());
        }
    }

    #[test]
    fn total_internal_reflection_follows_the_mirror_direction() {
        // Inside the glass, a ray that meets the surface 80 degrees from the normal
        // (beyond the critical angle, 50.3 degrees) goes on as its mirror
        // reflection, on the inner side. (Inside a sphere it then meets the surface
        // at 80 degrees again, and again: the light stays in the glass until the
        // bounces run out.)
        let scene = scene();
        let glass = glass_sphere();
        let angle = 80f64.to_radians();
        let direction = DVec3::new(libm::sin(angle), libm::cos(angle), 0.0);
        let ray =
            Ray::new(glass.center + DVec3::Y * 10.0 - direction * 2.0, direction);
        let hit = scene.hit(&ray).unwrap();
        assert!(!hit.outside && hit.name == "glass");
        let next = through_glass(&ray, &hit, crate::IOR, EPSILON);
        assert_eq!(
            next.direction,
            stage5_mirror::reflect(ray.direction, hit.normal)
        );
        assert_eq!(next.origin, hit.point + EPSILON * hit.normal);
        assert!(
            (next.direction.dot(hit.normal) + ray.direction.dot(hit.normal)).abs()
                < 1e-12
        );
    }

    #[test]
    fn below_the_critical_angle_the_ray_crosses_into_the_air() {
        let scene = scene();
        let glass = glass_sphere();
        let angle = 30f64.to_radians();
        let direction = DVec3::new(libm::sin(angle), libm::cos(angle), 0.0);
        let ray =
            Ray::new(glass.center + DVec3::Y * 10.0 - direction * 2.0, direction);
        let hit = scene.hit(&ray).unwrap();
        let next = through_glass(&ray, &hit, crate::IOR, EPSILON);
        assert_eq!(
            Some(next.direction),
            refract(ray.direction, hit.normal, crate::IOR)
        );
        assert_eq!(next.origin, hit.point - EPSILON * hit.normal);
        assert!(
            next.direction.dot(hit.normal) < 0.0,
            "it leaves through the surface"
        );
    }

    #[test]
    fn a_grazing_ray_inside_is_reflected_totally() {
        // From inside, at 80 degrees to the normal, far beyond the critical angle
        // of 50 degrees.
        let n = DVec3::Y; // facing the ray, inside the glass
        let i = DVec3::new(
            libm::sin(80f64.to_radians()),
            -libm::cos(80f64.to_radians()),
            0.0,
        );
        assert_eq!(refract(i, n, crate::IOR), None);
    }
}
