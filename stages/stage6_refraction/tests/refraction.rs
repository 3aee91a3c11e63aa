//! Snell's law, for random directions, normals and indices (proptest).

use common::DVec3;
use proptest::prelude::*;
use stage6_refraction::refract;

fn unit() -> impl Strategy<Value = DVec3> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
        .prop_map(|(x, y, z)| DVec3::new(x, y, z))
        .prop_filter("not too short to normalise", |v| v.length() > 1e-3)
        .prop_map(|v| v.normalize())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(5000))]

    #[test]
    fn refraction_obeys_snell_or_reflects_totally(i in unit(), n in unit(), eta in 0.2f64..5.0) {
        let n = if i.dot(n) > 0.0 { -n } else { n }; // the normal faces the incoming ray
        let sin_i = i.cross(n).length();
        match refract(i, n, eta) {
            Some(t) => {
                prop_assert!(t.is_finite());
                prop_assert!((t.length() - 1.0).abs() < 1e-12, "|t| = {}", t.length());
                let sin_t = t.cross(n).length();
                prop_assert!((eta * sin_i - sin_t).abs() < 1e-12, "n1 sin1 = {}, n2 sin2 = {}", eta * sin_i, sin_t);
                prop_assert!(t.dot(n) <= 0.0, "the refracted ray crosses the surface");
                prop_assert!(t.dot(i.cross(n)).abs() < 1e-12, "out of the plane of incidence");
            }
            None => prop_assert!(eta * sin_i > 1.0 - 1e-12, "no refracted ray although eta sin = {}", eta * sin_i),
        }
    }
}
