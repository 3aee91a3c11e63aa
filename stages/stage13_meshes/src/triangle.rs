//! Where a ray meets a triangle: the Moller-Trumbore test (chapter 13).

use common::glam::DVec3;

use common::Ray;

/// Where a ray meets a triangle `p0 p1 p2`: at distance `t`, at the point
/// `(1 - b1 - b2) p0 + b1 p1 + b2 p2`. The barycentric coordinates `b1` and `b2`
/// say how far the point is towards `p1` and towards `p2`; all three weights lie
/// between 0 and 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleHit {
    /// Distance along the ray.
    pub t: f64,
    /// The weight of the second corner.
    pub b1: f64,
    /// The weight of the third corner.
    pub b2: f64,
}

// ANCHOR: intersect
/// Where the ray meets the triangle with corners `p0`, `p1`, `p2` in front of its
/// origin, if it does (Moller and Trumbore, 1997).
///
/// A point of the triangle is `p0 + b1 e1 + b2 e2`, with the edges `e1 = p1 - p0`
/// and `e2 = p2 - p0`; the ray meets it where `o + t d = p0 + b1 e1 + b2 e2`. That
/// is three linear equations in `t`, `b1`, `b2`, solved by Cramer's rule: each
/// unknown is a ratio of triple products, and the products shared between them are
/// computed once (`p`, `q`). The point is inside the triangle when `b1 >= 0`,
/// `b2 >= 0` and `b1 + b2 <= 1`.
pub fn intersect(ray: &Ray, [p0, p1, p2]: [DVec3; 3]) -> Option<TriangleHit> {
    let e1 = p1 - p0;
    let e2 = p2 - p0;
    let p = ray.direction.cross(e2);
    let det = e1.dot(p); // zero when the ray runs parallel to the triangle's plane
    if det == 0.0 {
        return None;
    }
    let inverse = 1.0 / det;
    let s = ray.origin - p0;
    let b1 = s.dot(p) * inverse;
    if !(0.0..=1.0).contains(&b1) {
        // Beyond the edge opposite p1 or the edge through p0 and p2 (or NaN)
        return None;
    }
    let q = s.cross(e1);
    let b2 = ray.direction.dot(q) * inverse;
    if !(b2 >= 0.0 && b1 + b2 <= 1.0) {
        return None; // beyond one of the two other edges
    }
    let t = e2.dot(q) * inverse;
    (t > 0.0 && t.is_finite()).then_some(TriangleHit { t, b1, b2 })
}
// ANCHOR_END: intersect

/// The triangle's normal `e1 x e2`, of length twice its area, on the side from
/// which its corners run anticlockwise; zero for a triangle of no area.
pub fn area_normal([p0, p1, p2]: [DVec3; 3]) -> DVec3 {
    (p1 - p0).cross(p2 - p0)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TRIANGLE: [DVec3; 3] = [
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(0.0, 1.0, 0.0),
    ];

    fn down_from(x: f64, y: f64) -> Ray {
        Ray::new(DVec3::new(x, y, 2.0), DVec3::NEG_Z)
    }

    #[test]
    fn a_ray_through_the_triangle_gets_its_distance_and_barycentric_coordinates() {
        let hit = intersect(&down_from(0.25, 0.5), TRIANGLE).unwrap();
        assert_eq!(
            hit,
            TriangleHit {
                t: 2.0,
                b1: 0.25,
                b2: 0.5
            }
        );
        let point = (1.0 - hit.b1 - hit.b2) * TRIANGLE[0]
            + hit.b1 * TRIANGLE[1]
            + hit.b2 * TRIANGLE[2];
        assert_eq!(point, down_from(0.25, 0.5).at(hit.t));
    }

    #[test]
    fn rays_outside_each_edge_miss() {
        for (x, y) in [(-0.1, 0.5), (0.5, -0.1), (0.6, 0.6), (2.0, 2.0)] {
            assert_eq!(intersect(&down_from(x, y), TRIANGLE), None, "({x}, {y})");
        }
    }

    #[test]
    fn the_corners_and_edges_belong_to_the_triangle() {
        for (x, y) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.5, 0.5), (0.0, 0.5)] {
            assert!(
                intersect(&down_from(x, y), TRIANGLE).is_some(),
                "({x}, {y})"
            );
        }
    }

    #[test]
    fn both_sides_are_hit_and_what_is_behind_or_parallel_is_not() {
        let up = Ray::new(DVec3::new(0.2, 0.2, -3.0), DVec3::Z);
        assert_eq!(intersect(&up, TRIANGLE).map(|h| h.t), Some(3.0));
        let away = Ray::new(DVec3::new(0.2, 0.2, 1.0), DVec3::Z);
        assert_eq!(intersect(&away, TRIANGLE), None);
        let parallel = Ray::new(DVec3::new(-1.0, 0.2, 0.0), DVec3::X);
        assert_eq!(intersect(&parallel, TRIANGLE), None);
        let degenerate = [DVec3::ZERO, DVec3::X, 2.0 * DVec3::X];
        assert_eq!(intersect(&down_from(0.5, 0.0), degenerate), None);
    }

    #[test]
    fn the_area_normal_follows_the_corners_order() {
        assert_eq!(area_normal(TRIANGLE), DVec3::Z);
        let [a, b, c] = TRIANGLE;
        assert_eq!(area_normal([a, c, b]), DVec3::NEG_Z);
    }
}
