//! The cone of directions in which a lamp is seen from a point, and directions
//! drawn in it.

use std::f64::consts::PI;

use common::DVec3;
use common::random::PixelRng;
use common::turns::sin_cos_turns;
use stage8_indirect::tangent_frame;

use crate::lamp::Lamp;

// ANCHOR: cone
/// The directions from a point to a ball: a cone around the direction of its
/// centre, of half-angle `theta_max`, with `sin(theta_max) = r / d` at distance `d`
/// from the centre.
#[derive(Clone, Copy, Debug)]
pub struct Cone {
    /// Unit direction from the point to the lamp's centre.
    pub axis: DVec3,
    /// Distance from the point to the lamp's centre.
    pub distance: f64,
    /// The lamp's radius.
    pub radius: f64,
    /// `1 - cos(theta_max)`, computed without cancellation.
    pub one_minus_cos_max: f64,
}

impl Cone {
    /// The cone of directions in which `lamp` is seen from `point`, or `None` from
    /// inside the lamp, which is then seen in every direction.
    pub fn towards(lamp: &Lamp, point: DVec3) -> Option<Cone> {
        let to_centre = lamp.ball.center - point;
        let d2 = to_centre.length_squared();
        let r = lamp.ball.radius;
        if d2 <= r * r {
            return None;
        }
        let sin2_max = r * r / d2;
        let cos_max = (1.0 - sin2_max).sqrt();
        // 1 - cos = (1 - cos^2) / (1 + cos) = sin^2 / (1 + cos): for a small lamp
        // far away, cos_max is within rounding of 1, and 1 - cos_max computed as
        // written would lose every digit, or be 0.
        let one_minus_cos_max = sin2_max / (1.0 + cos_max);
        let distance = d2.sqrt();
        Some(Cone {
            axis: to_centre / distance,
            distance,
            radius: r,
            one_minus_cos_max,
        })
    }

    // ANCHOR_END: cone

    // ANCHOR: sample
    /// The cone's solid angle, `2 pi (1 - cos(theta_max))`.
    pub fn solid_angle(&self) -> f64 {
        2.0 * PI * self.one_minus_cos_max
    }

    /// A direction drawn evenly (with density `1 / solid_angle`) over the cone:
    /// `cos(theta)` uniform between `cos(theta_max)` and 1, the angle around the
    /// axis uniform. Returns the direction and the distance along it to the lamp's
    /// surface.
    pub fn sample(&self, rng: &mut PixelRng) -> (DVec3, f64) {
        let (u1, u2) = (rng.uniform(), rng.uniform());
        // 1 - cos(theta), kept small.
        let one_minus_cos = u1 * self.one_minus_cos_max;
        let cos = 1.0 - one_minus_cos;
        let sin2 = one_minus_cos * (2.0 - one_minus_cos); // (1 - cos)(1 + cos)
        let sin = sin2.sqrt();
        let (sin_phi, cos_phi) = sin_cos_turns(u2);
        let (t1, t2) = tangent_frame(self.axis);
        let direction =
            (sin * cos_phi) * t1 + (sin * sin_phi) * t2 + cos * self.axis;
        // Where the ray meets the ball: the nearer root of |t w - c|^2 = r^2.
        let (d, r) = (self.distance, self.radius);
        let across = (r * r - d * d * sin2).max(0.0).sqrt();
        (direction, d * cos - across)
    }
    // ANCHOR_END: sample
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::PointLight;

    fn lamp(radius: f64) -> Lamp {
        Lamp::of(&PointLight {
            position: DVec3::new(1.0, 2.0, 3.0),
            power: 100.0,
            radius,
        })
        .unwrap()
    }

    #[test]
    fn every_direction_drawn_meets_the_lamp_within_the_cone() {
        let lamp = lamp(2.0);
        let point = DVec3::new(-5.0, 0.0, 9.0);
        let cone = Cone::towards(&lamp, point).unwrap();
        let cos_max = 1.0 - cone.one_minus_cos_max;
        let mut rng = PixelRng::new(1, 2, 3, 4);
        for _ in 0..2000 {
            let (direction, distance) = cone.sample(&mut rng);
            assert!((direction.length() - 1.0).abs() < 1e-12);
            assert!(direction.dot(cone.axis) >= cos_max - 1e-12);
            let ray = common::Ray::new(point, direction);
            let t = lamp.ball.intersect(&ray).expect("meets the lamp");
            assert!((t - distance).abs() < 1e-9 * distance, "{t} vs {distance}");
        }
    }

    #[test]
    fn the_cone_of_a_small_far_lamp_keeps_its_digits() {
        // r / d = 1e-9: sin^2 = 1e-18, below the rounding of 1.0, so 1 - sqrt(1 -
        // sin^2) is 0; sin^2 / (1 + cos) is sin^2 / 2 to the last digit.
        let lamp = lamp(1e-9);
        let point = DVec3::new(1.0, 2.0, 4.0);
        let cone = Cone::towards(&lamp, point).unwrap();
        let naive = 1.0 - (1.0 - 1e-18f64).sqrt();
        assert_eq!(naive, 0.0);
        assert!((cone.one_minus_cos_max / 5e-19 - 1.0).abs() < 1e-12);
        // Its solid angle is the lamp's disc seen from afar, pi r^2 / d^2.
        assert!((cone.solid_angle() / (PI * 1e-18) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn directions_spread_evenly_over_the_cone() {
        // Evenly over the solid angle: 1 - cos(theta) is uniform between 0 and 1 -
        // cos(max), of mean half of it and variance a twelfth of its square; and no
        // side is favoured.
        let lamp = lamp(3.0);
        let cone = Cone::towards(&lamp, DVec3::new(-4.0, 1.0, 9.0)).unwrap();
        let (t1, t2) = tangent_frame(cone.axis);
        let mut rng = PixelRng::new(8, 7, 6, 5);
        let n = 100_000;
        let (mut sum, mut sum_t1, mut sum_t2) = (0.0, 0.0, 0.0);
        for _ in 0..n {
            let (direction, _) = cone.sample(&mut rng);
            sum += (1.0 - direction.dot(cone.axis)) / cone.one_minus_cos_max;
            sum_t1 += direction.dot(t1);
            sum_t2 += direction.dot(t2);
        }
        let n = f64::from(n);
        let bound = 5.0 * (1.0 / 12.0 / n).sqrt();
        assert!((sum / n - 0.5).abs() < bound, "{}", sum / n);
        let sin_max =
            (cone.one_minus_cos_max * (2.0 - cone.one_minus_cos_max)).sqrt();
        for side in [sum_t1, sum_t2] {
            assert!((side / n).abs() < 5.0 * sin_max / n.sqrt(), "{}", side / n);
        }
    }

    #[test]
    fn from_inside_the_lamp_there_is_no_cone() {
        let lamp = lamp(2.0);
        assert!(Cone::towards(&lamp, DVec3::new(1.0, 2.0, 4.0)).is_none());
    }
}
