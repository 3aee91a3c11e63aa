//! Appendix A's packed queries answer as the spheres tested one by one, for random
//! spheres and rays (proptest).

use common::{DVec3, Material, Ray, Sphere};
use proptest::prelude::*;
use stage8_indirect::packed::Packed;

fn vector(range: f64) -> impl Strategy<Value = DVec3> {
    (-range..range, -range..range, -range..range)
        .prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn unit() -> impl Strategy<Value = DVec3> {
    vector(1.0)
        .prop_filter("not too short to normalise", |v| v.length() > 1e-3)
        .prop_map(|v| v.normalize())
}

fn sphere() -> impl Strategy<Value = Sphere> {
    (vector(100.0), 0.01f64..1000.0).prop_map(|(center, radius)| {
        Sphere::new("", center, radius, Material::Mirror)
    })
}

fn ray() -> impl Strategy<Value = Ray> {
    (vector(1000.0), unit())
        .prop_map(|(origin, direction)| Ray::new(origin, direction))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn the_packed_queries_answer_as_the_spheres_one_by_one(spheres in prop::collection::vec(sphere(), 0..13), rays in prop::array::uniform4(ray()), distance in 0.0f64..3000.0) {
        let packed = Packed::of(&spheres);
        let one_by_one = |ray: &Ray| {
            let mut best: Option<(usize, f64)> = None;
            for (i, sphere) in spheres.iter().enumerate() {
                if let Some(t) = sphere.intersect(ray)
                    && best.is_none_or(|(_, b)| t < b) { best = Some((i, t)); }
            }
            best
        };
        for (ray, four) in rays.iter().zip(packed.closest_of_four(&rays)) {
            prop_assert_eq!(packed.closest(ray), one_by_one(ray));
            prop_assert_eq!(four, one_by_one(ray));
            let blocked = spheres.iter().any(|s| s.intersect(ray).is_some_and(|t| t < distance));
            prop_assert_eq!(packed.any_closer_than(ray, distance), blocked);
        }
    }

    #[test]
    fn the_shadow_query_agrees_with_a_ray_towards_the_light(spheres in prop::collection::vec(sphere(), 0..13), light in vector(1000.0), point in vector(1000.0)) {
        let packed = Packed::of(&spheres);
        let to_light = light - point;
        let distance = to_light.length();
        prop_assume!(distance > 1e-6);
        let ray = Ray::new(point, to_light / distance);
        // Decided from the light's end, the answer may differ only for a sphere
        // whose surface passes within rounding error of either end of the segment,
        // or touches it.
        let ambiguous = spheres.iter().any(|s| {
            let near_end = |p: DVec3| ((p - s.center).length() - s.radius).abs() < 1e-9 * (1.0 + s.radius);
            let oc = point - s.center;
            let b = ray.direction.dot(oc);
            let graze = (b * b - (oc.length_squared() - s.radius * s.radius)).abs() < 1e-9 * (1.0 + oc.length_squared());
            near_end(point) || near_end(light) || graze
        });
        prop_assume!(!ambiguous);
        let blocked = spheres.iter().any(|s| s.intersect(&ray).is_some_and(|t| t < distance));
        prop_assert_eq!(packed.any_between(light, point), blocked);
    }
}
