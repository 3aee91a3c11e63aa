//! The law of reflection.

use common::DVec3;

// ANCHOR: reflect
/// The direction of a ray of direction `i` reflected by a surface of unit normal
/// `n`: `i - 2 <i, n> n`. The part of `i` along the normal changes sign, the rest
/// is kept, so the reflected ray leaves at the angle it came in, and it stays a
/// unit vector.
pub fn reflect(i: DVec3, n: DVec3) -> DVec3 {
    i - 2.0 * i.dot(n) * n
}
// ANCHOR_END: reflect

#[cfg(test)]
mod tests {
    use super::*;

    fn directions() -> Vec<DVec3> {
        // A spread of incoming directions, all heading down into the surface y = 0.
        let mut all = Vec::new();
        for i in 0..12 {
            for j in 1..6 {
                let azimuth = f64::from(i) * 0.5;
                let down = f64::from(j) * 0.3;
                all.push(
                    DVec3::new(libm::cos(azimuth), -down, libm::sin(azimuth))
                        .normalize(),
                );
            }
        }
        all
    }

    #[test]
    fn reflection_keeps_the_angle_with_the_normal_and_stays_in_the_plane_of_incidence()
     {
        let n = DVec3::new(0.3, 1.0, -0.2).normalize();
        for i in directions() {
            if i.dot(n) >= 0.0 {
                continue;
            }
            let r = reflect(i, n);
            assert!((r.length() - 1.0).abs() < 1e-15);
            assert!(
                (r.dot(n) + i.dot(n)).abs() < 1e-15,
                "the angle with the normal is kept"
            );
            let plane = i.cross(n);
            assert!(r.dot(plane).abs() < 1e-15, "r lies in the plane of i and n");
        }
    }

    #[test]
    fn a_ray_straight_onto_the_mirror_comes_straight_back() {
        assert_eq!(reflect(DVec3::NEG_Y, DVec3::Y), DVec3::Y);
    }

    #[test]
    fn reflecting_twice_gives_the_ray_back() {
        let n = DVec3::new(1.0, 2.0, 3.0).normalize();
        for i in directions() {
            assert!((reflect(reflect(i, n), n) - i).length() < 1e-15);
        }
    }
}
