//! Snell's law, as a direction.

use common::DVec3;

// ANCHOR: refract
/// The direction of a ray of unit direction `i` refracted at a surface of unit
/// normal `n` (facing the incoming ray, `<i, n> < 0`), where `eta = n1 / n2` is the
/// ratio of the index the ray leaves to the index it enters. `None` when there is
/// no refracted ray: total internal reflection.
///
/// The refracted direction has a tangent part `eta (i - <i, n> n)`, the incoming
/// one scaled, and a normal part `-sqrt(1 - eta^2 (1 - <i, n>^2)) n` that makes it
/// a unit vector.
pub fn refract(i: DVec3, n: DVec3, eta: f64) -> Option<DVec3> {
    let cos_i = i.dot(n);
    let sin2_t = eta * eta * (1.0 - cos_i * cos_i); // sin^2 of the refracted angle
    if sin2_t > 1.0 {
        // sin(theta2) would exceed 1: the light is reflected, not refracted.
        return None;
    }
    Some(eta * (i - cos_i * n) - (1.0 - sin2_t).sqrt() * n)
}
// ANCHOR_END: refract

#[cfg(test)]
mod tests {
    use super::*;

    /// Sine of the angle between a unit direction and the normal.
    fn sin_to(direction: DVec3, n: DVec3) -> f64 {
        direction.cross(n).length()
    }

    fn incoming(n: DVec3, angle_degrees: f64) -> DVec3 {
        // A unit direction heading into the surface at the given angle from -n.
        let tangent = n.any_orthonormal_vector();
        let a = angle_degrees.to_radians();
        (-libm::cos(a) * n + libm::sin(a) * tangent).normalize()
    }

    #[test]
    fn refraction_obeys_snell_and_gives_unit_directions() {
        let n = DVec3::new(0.2, 0.9, -0.3).normalize();
        for (n1, n2) in [(1.0, 1.3), (1.3, 1.0), (1.0, 2.4), (1.5, 1.33)] {
            for step in 0..90 {
                let i = incoming(n, f64::from(step));
                let Some(t) = refract(i, n, n1 / n2) else {
                    assert!(
                        n1 > n2,
                        "only a ray leaving the denser medium is totally reflected"
                    );
                    continue;
                };
                assert!((t.length() - 1.0).abs() < 1e-12, "|t| = {}", t.length());
                let snell = n1 * sin_to(i, n) - n2 * sin_to(t, n);
                assert!(
                    snell.abs() < 1e-12,
                    "n1 sin1 - n2 sin2 = {snell} at {step} degrees"
                );
                assert!(
                    t.dot(n) < 0.0,
                    "the refracted ray goes through the surface"
                );
                let plane = i.cross(n);
                assert!(
                    t.dot(plane).abs() < 1e-12,
                    "t stays in the plane of incidence"
                );
            }
        }
    }

    #[test]
    fn total_internal_reflection_starts_at_the_critical_angle() {
        let n = DVec3::Y;
        let critical = libm::asin(1.0 / 1.3).to_degrees(); // 50.28 degrees
        assert!(refract(incoming(n, critical - 0.01), n, 1.3).is_some());
        assert!(refract(incoming(n, critical + 0.01), n, 1.3).is_none());
    }

    #[test]
    fn a_ray_along_the_normal_goes_straight_through() {
        assert_eq!(
            refract(DVec3::NEG_Y, DVec3::Y, 1.0 / 1.3),
            Some(DVec3::NEG_Y)
        );
    }

    #[test]
    fn grazing_rays_give_no_nan() {
        let n = DVec3::Y;
        for eta in [1.0 / 1.3, 1.0, 1.3] {
            for cos in [0.0f64, 1e-300, 1e-17, 1e-9] {
                let i = DVec3::new((1.0 - cos * cos).sqrt(), -cos, 0.0);
                if let Some(t) = refract(i, n, eta) {
                    assert!(
                        t.is_finite() && (t.length() - 1.0).abs() < 1e-12,
                        "{t} for eta {eta}"
                    );
                }
            }
        }
    }
}
