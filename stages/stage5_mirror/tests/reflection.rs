//! The law of reflection, for random directions and normals (proptest).

use common::DVec3;
use proptest::prelude::*;
use stage5_mirror::reflect;

fn unit() -> impl Strategy<Value = DVec3> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
        .prop_map(|(x, y, z)| DVec3::new(x, y, z))
        .prop_filter("not too short to normalise", |v| v.length() > 1e-3)
        .prop_map(|v| v.normalize())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(5000))]

    #[test]
    fn reflection_is_a_unit_vector_at_the_angle_of_incidence(i in unit(), n in unit()) {
        let n = if i.dot(n) > 0.0 { -n } else { n }; // the normal faces the incoming ray
        let r = reflect(i, n);
        prop_assert!(r.is_finite());
        prop_assert!((r.length() - 1.0).abs() < 1e-12);
        prop_assert!((r.dot(n) + i.dot(n)).abs() < 1e-12, "angle with the normal changed");
        prop_assert!(r.dot(n) >= -1e-15, "the reflected ray leaves the surface");
        prop_assert!(r.dot(i.cross(n)).abs() < 1e-12, "out of the plane of incidence");
    }
}
