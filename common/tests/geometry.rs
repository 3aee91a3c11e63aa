//! Properties of the geometry, for random spheres and rays (proptest).

use common::{Camera, DVec3, Material, PointLight, Ray, Scene, Sphere};
use proptest::prelude::*;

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

/// The two roots of `t^2 + 2 b t + k = 0`, smaller first, by the formula that
/// avoids cancellation (an independent check of `Sphere::intersect`), or `None` if
/// there are none.
fn roots(sphere: &Sphere, ray: &Ray) -> Option<(f64, f64)> {
    let oc = ray.origin - sphere.center;
    let b = ray.direction.dot(oc);
    let k = oc.length_squared() - sphere.radius * sphere.radius;
    let discriminant = b * b - k;
    if discriminant < 0.0 {
        return None;
    }
    let q = -b - b.signum() * discriminant.sqrt();
    let (r1, r2) = if q == 0.0 { (0.0, 0.0) } else { (q, k / q) };
    Some((r1.min(r2), r1.max(r2)))
}

fn scene(spheres: Vec<Sphere>) -> Scene {
    Scene {
        camera: Camera::course(),
        light: PointLight::new(DVec3::ZERO, 1.0),
        spheres: spheres.into(),
        bounces: 0,
        gamma: 1.0,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn a_hit_lies_on_the_sphere(sphere in sphere(), ray in ray()) {
        if let Some(t) = sphere.intersect(&ray) {
            prop_assert!(t > 0.0 && t.is_finite());
            let distance = (ray.at(t) - sphere.center).length();
            prop_assert!(((distance - sphere.radius) / sphere.radius).abs() < 1e-9,
                "hit at {distance} from the centre of a sphere of radius {}", sphere.radius);
        }
    }

    #[test]
    fn the_hit_is_the_nearest_positive_root(sphere in sphere(), ray in ray()) {
        let tolerance = |t: f64| 1e-9 * (1.0 + t.abs());
        match (sphere.intersect(&ray), roots(&sphere, &ray)) {
            (Some(t), Some((near, far))) => {
                let expected = if near > tolerance(near) { near } else { far };
                prop_assert!((t - expected).abs() < tolerance(expected), "t = {t}, roots {near}, {far}");
            }
            (Some(t), None) => prop_assert!(false, "hit at {t} but no root"),
            (None, Some((_, far))) => prop_assert!(far < tolerance(far), "missed a root at {far}"),
            (None, None) => {}
        }
    }

    #[test]
    fn the_scene_normal_is_a_unit_vector_facing_the_ray(spheres in prop::collection::vec(sphere(), 1..12), ray in ray()) {
        let scene = scene(spheres);
        if let Some(hit) = scene.hit(&ray) {
            prop_assert!((hit.normal.length() - 1.0).abs() < 1e-12);
            prop_assert!(hit.normal.dot(ray.direction) <= 0.0);
            prop_assert!(hit.point.is_finite() && hit.t.is_finite());
        }
    }
}
