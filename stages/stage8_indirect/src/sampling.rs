//! Random directions for diffuse bounces.

use common::DVec3;
use common::random::PixelRng;
use common::turns::sin_cos_turns;

// ANCHOR: tangent_frame
/// Two unit vectors that make, with the unit normal `n`, an orthonormal frame.
pub fn tangent_frame(n: DVec3) -> (DVec3, DVec3) {
    let sign = 1.0f64.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    (
        DVec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x),
        DVec3::new(b, sign + n.y * n.y * a, -n.y),
    )
}
// ANCHOR_END: tangent_frame

// ANCHOR: cosine_direction
/// A random unit direction on the side of `n`, with probability density
/// `cos(theta) / pi` (theta from `n`). With `r1`, `r2` uniform in [0, 1), the
/// report's formula gives, in the frame of `n`:
/// `(cos(2 pi r1) sqrt(1 - r2), sin(2 pi r1) sqrt(1 - r2), sqrt(r2))`.
pub fn cosine_direction(n: DVec3, rng: &mut PixelRng) -> DVec3 {
    let (r1, r2) = (rng.uniform(), rng.uniform());
    // Of the angle 2 pi r1, and the same on every machine.
    let (sin, cos) = sin_cos_turns(r1);
    let across = (1.0 - r2).sqrt();
    let (t1, t2) = tangent_frame(n);
    (cos * across) * t1 + (sin * across) * t2 + r2.sqrt() * n
}
// ANCHOR_END: cosine_direction

#[cfg(test)]
mod tests {
    use super::*;

    fn normals() -> Vec<DVec3> {
        let mut all = vec![DVec3::X, DVec3::NEG_Y, DVec3::Z, DVec3::NEG_Z];
        for i in 0..40 {
            let a = f64::from(i) * 0.7;
            all.push(
                DVec3::new(
                    libm::cos(a),
                    libm::sin(a * 1.3),
                    libm::cos(a * 0.4) - 0.5,
                )
                .normalize(),
            );
        }
        all
    }

    #[test]
    fn the_tangent_frame_is_orthonormal() {
        for n in normals() {
            let (t1, t2) = tangent_frame(n);
            for v in [t1, t2] {
                assert!((v.length() - 1.0).abs() < 1e-14);
                assert!(v.dot(n).abs() < 1e-14);
            }
            assert!(t1.dot(t2).abs() < 1e-14);
        }
    }

    #[test]
    fn directions_are_unit_vectors_on_the_side_of_the_normal() {
        let mut rng = PixelRng::new(3, 1, 2, 0);
        for n in normals() {
            for _ in 0..200 {
                let d = cosine_direction(n, &mut rng);
                assert!((d.length() - 1.0).abs() < 1e-12);
                assert!(d.dot(n) >= 0.0);
            }
        }
    }

    #[test]
    fn directions_follow_the_cosine_law() {
        // With density cos(theta) / pi, cos(theta) has mean 2/3 and mean square 1/2
        // (a uniform hemisphere would give 1/2 and 1/3), and the azimuth is
        // uniform. Each mean is checked to 5 standard errors of n samples.
        let n = DVec3::new(0.3, -0.4, 0.866).normalize();
        let (t1, _) = tangent_frame(n);
        let mut rng = PixelRng::new(11, 0, 0, 0);
        let count = 200_000;
        let (mut sum_cos, mut sum_cos2, mut sum_t1) = (0.0, 0.0, 0.0);
        for _ in 0..count {
            let d = cosine_direction(n, &mut rng);
            let c = d.dot(n);
            sum_cos += c;
            sum_cos2 += c * c;
            sum_t1 += d.dot(t1);
        }
        let k = f64::from(count);
        let (mean_cos, mean_cos2, mean_t1) =
            (sum_cos / k, sum_cos2 / k, sum_t1 / k);
        // Variances under the cosine law: cos: 1/2 - 4/9 = 1/18; cos^2: 1/3 - 1/4 =
        // 1/12; the component along a tangent: E[sin^2 theta cos^2 phi] =
        // (1/2)(1/2) = 1/4.
        let bound = |variance: f64| 5.0 * (variance / k).sqrt();
        assert!(
            (mean_cos - 2.0 / 3.0).abs() < bound(1.0 / 18.0),
            "mean cos {mean_cos}"
        );
        assert!(
            (mean_cos2 - 0.5).abs() < bound(1.0 / 12.0),
            "mean cos^2 {mean_cos2}"
        );
        assert!(
            mean_t1.abs() < bound(0.25),
            "mean tangent component {mean_t1}"
        );
    }
}
