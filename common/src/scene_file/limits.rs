//! What JSON cannot say is wrong: the ranges a scene's numbers must lie in.
//!
//! The limits keep every accepted scene within what the arithmetic of the stages handles: every
//! pixel finite, every camera ray distinct. Within them, squares and products of coordinates
//! stay far from the range of `f64`, a hit point is computed to within about `1e-9` of the
//! surface, a normal (`(P - C) / r`) is a unit vector to within rounding, and the light's
//! `power / d^2` at any surface point is at most about `1e24`.

use std::fmt;

use glam::DVec3;

use super::SceneError;
use crate::material::Material;
use crate::scene::Scene;

/// The largest coordinate of a position (camera, light, sphere centre), in either direction.
pub const MAX_COORDINATE: f64 = 1e6;
/// The smallest sphere radius.
pub const MIN_RADIUS: f64 = 1e-3;
/// The largest sphere radius.
pub const MAX_RADIUS: f64 = 1e6;
/// The largest light power.
pub const MAX_POWER: f64 = 1e12;
/// The narrowest horizontal field of view, in degrees.
pub const MIN_FOV_DEGREES: f64 = 1e-3;
/// The widest horizontal field of view, in degrees.
pub const MAX_FOV_DEGREES: f64 = 179.0;
/// The smallest refractive index.
pub const MIN_IOR: f64 = 0.01;
/// The largest refractive index.
pub const MAX_IOR: f64 = 100.0;
/// The shortest distance from the camera to the point it looks at, and the shortest `up`.
pub const MIN_CAMERA_LENGTH: f64 = 1e-6;
/// How close the light may come to a sphere's surface: this fraction of the radius, and never
/// less than this distance. On the surface the light's `1 / d^2` has no value.
pub const LIGHT_CLEARANCE: f64 = 1e-6;
/// The most bounces a scene may ask for; each one is a level of recursion.
pub const MAX_BOUNCES: u32 = 64;

/// Checks the scene's numbers against the limits above, naming the first field out of them.
pub fn validate(scene: &Scene) -> Result<(), SceneError> {
    camera(scene)?;
    let light = &scene.light;
    position("light.position", light.position)?;
    within("light.power", light.power, 0.0, MAX_POWER, "1e12")?;
    for (index, sphere) in scene.spheres.iter().enumerate() {
        let field = |name: &str| format!("spheres[{index}].{name}");
        position(&field("center"), sphere.center)?;
        within(
            &field("radius"),
            sphere.radius,
            MIN_RADIUS,
            MAX_RADIUS,
            "1e6",
        )?;
        match sphere.material {
            Material::Diffuse { albedo } => {
                for (channel, value) in ["r", "g", "b"].iter().zip(albedo.to_array()) {
                    if !(0.0..=1.0).contains(&value) {
                        return fail(
                            &field("material.albedo"),
                            &format!("must have every channel from 0 to 1 ({channel} is {value})"),
                            albedo.to_array(),
                        );
                    }
                }
            }
            Material::Mirror => {}
            Material::Glass { ior } => {
                within(&field("material.ior"), ior, MIN_IOR, MAX_IOR, "100")?
            }
        }
        let clearance = LIGHT_CLEARANCE * sphere.radius.max(1.0);
        let gap = ((light.position - sphere.center).length() - sphere.radius).abs();
        if gap < clearance {
            return fail(
                "light.position",
                &format!(
                    "must not lie on the surface of spheres[{index}] (it is {gap:e} from it; the least is {clearance:e})"
                ),
                light.position.to_array(),
            );
        }
    }
    if scene.bounces > MAX_BOUNCES {
        return fail(
            "bounces",
            &format!("must be from 0 to {MAX_BOUNCES}"),
            scene.bounces,
        );
    }
    if !(scene.gamma > 0.0 && scene.gamma < 10.0) {
        return fail("gamma", "must be between 0 and 10 (exclusive)", scene.gamma);
    }
    Ok(())
}

/// The camera: positions in range, a view direction, an `up` not along it, a field of view.
fn camera(scene: &Scene) -> Result<(), SceneError> {
    let camera = &scene.camera;
    position("camera.position", camera.position)?;
    position("camera.look_at", camera.look_at)?;
    position("camera.up", camera.up)?;
    let view = camera.look_at - camera.position;
    if view.length() < MIN_CAMERA_LENGTH {
        return fail(
            "camera.look_at",
            "must be at least 1e-6 away from camera.position",
            camera.look_at.to_array(),
        );
    }
    if camera.up.length() < MIN_CAMERA_LENGTH {
        return fail(
            "camera.up",
            "must have a length of at least 1e-6",
            camera.up.to_array(),
        );
    }
    if view.normalize().cross(camera.up.normalize()).length() <= 1e-12 {
        return fail(
            "camera.up",
            "must not be parallel to the view direction (camera.look_at - camera.position)",
            camera.up.to_array(),
        );
    }
    within(
        "camera.fov_degrees",
        camera.fov_degrees,
        MIN_FOV_DEGREES,
        MAX_FOV_DEGREES,
        "179",
    )
}

fn fail<T: fmt::Debug>(field: &str, rule: &str, value: T) -> Result<(), SceneError> {
    Err(SceneError(format!("{field} {rule}, got {value:?}")))
}

fn position(field: &str, value: DVec3) -> Result<(), SceneError> {
    if value.is_finite() && value.abs().max_element() <= MAX_COORDINATE {
        Ok(())
    } else {
        fail(
            field,
            "must have every coordinate from -1e6 to 1e6",
            value.to_array(),
        )
    }
}

/// `low <= value <= high`, where `high` reads `high_text` in the message.
fn within(field: &str, value: f64, low: f64, high: f64, high_text: &str) -> Result<(), SceneError> {
    if (low..=high).contains(&value) {
        Ok(())
    } else {
        fail(field, &format!("must be from {low} to {high_text}"), value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::Camera;
    use crate::light::PointLight;
    use crate::sphere::Sphere;

    fn scene() -> Scene {
        Scene {
            camera: Camera::course(),
            light: PointLight {
                position: DVec3::new(-10.0, 20.0, 40.0),
                power: 1e5,
            },
            spheres: vec![Sphere::new(
                "ball",
                DVec3::ZERO,
                10.0,
                Material::Glass { ior: 1.3 },
            )]
            .into(),
            bounces: 5,
            gamma: 2.2,
        }
    }

    fn error(edit: impl FnOnce(&mut Scene)) -> String {
        let mut scene = scene();
        edit(&mut scene);
        validate(&scene).unwrap_err().0
    }

    #[test]
    fn the_scene_of_the_course_is_within_the_limits_and_so_are_the_limits() {
        assert_eq!(validate(&scene()), Ok(()));
        let mut edge = scene();
        edge.camera.fov_degrees = MAX_FOV_DEGREES;
        edge.light.power = MAX_POWER;
        edge.light.position = DVec3::splat(-MAX_COORDINATE);
        edge.spheres = vec![
            Sphere::new("small", DVec3::X * 5.0, MIN_RADIUS, Material::Mirror),
            Sphere::new(
                "big",
                DVec3::ZERO,
                MAX_RADIUS,
                Material::Glass { ior: MIN_IOR },
            ),
        ]
        .into();
        assert_eq!(validate(&edge), Ok(()));
    }

    #[test]
    fn numbers_the_arithmetic_cannot_handle_are_refused_by_field() {
        type Edit = fn(&mut Scene);
        let cases: [(Edit, &str); 11] = [
            (
                |s| s.camera.fov_degrees = 5e-324,
                "camera.fov_degrees must be from 0.001 to 179",
            ),
            (|s| s.camera.fov_degrees = 179.5, "camera.fov_degrees"),
            (
                |s| s.camera.position.z = 1.7e308,
                "camera.position must have every coordinate",
            ),
            (
                |s| s.camera.look_at.x = 1e200,
                "camera.look_at must have every coordinate",
            ),
            (
                |s| s.camera.up = DVec3::new(0.0, 1e-300, 0.0),
                "camera.up must have a length",
            ),
            (
                |s| s.camera.up = DVec3::new(0.0, 0.0, -3.0),
                "camera.up must not be parallel",
            ),
            (
                |s| s.camera.look_at = s.camera.position + 1e-9,
                "camera.look_at must be at least",
            ),
            (
                |s| s.light.power = 1e308,
                "light.power must be from 0 to 1e12",
            ),
            (
                |s| s.light.position.y = f64::MAX,
                "light.position must have every coordinate",
            ),
            (|s| s.gamma = 10.0, "gamma"),
            (|s| s.bounces = 65, "bounces"),
        ];
        for (edit, says) in cases {
            let message = error(edit);
            assert!(message.contains(says), "expected {says:?} in {message:?}");
        }
        let radius = |r: f64| {
            let mut scene = scene();
            scene.spheres = vec![Sphere::new("", DVec3::ZERO, r, Material::Mirror)].into();
            validate(&scene).map_err(|e| e.0)
        };
        for r in [1e-310, 0.0, 9.9e-4, 1.1e6] {
            assert!(
                radius(r)
                    .unwrap_err()
                    .contains("spheres[0].radius must be from 0.001 to 1e6")
            );
        }
        let ior = |ior: f64| {
            let mut scene = scene();
            scene.spheres = vec![Sphere::new("", DVec3::ZERO, 1.0, Material::Glass { ior })].into();
            validate(&scene).map_err(|e| e.0)
        };
        assert!(
            ior(1e-300)
                .unwrap_err()
                .contains("spheres[0].material.ior must be from 0.01 to 100")
        );
        assert!(ior(1e300).is_err());
    }

    #[test]
    fn a_light_on_a_surface_is_refused_and_one_just_off_it_is_not() {
        let on = |position: DVec3| {
            let mut scene = scene();
            scene.light.position = position;
            validate(&scene).map_err(|e| e.0)
        };
        // The point of the ball the camera sees at the centre of the image, and nearly there.
        let message = on(DVec3::new(0.0, 0.0, 10.0)).unwrap_err();
        assert!(
            message.starts_with("light.position must not lie on the surface of spheres[0]"),
            "{message}"
        );
        assert!(on(DVec3::new(0.0, 0.0, 10.0 + 5e-6)).is_err());
        assert!(on(DVec3::new(0.0, 0.0, 10.0 - 5e-6)).is_err());
        assert_eq!(on(DVec3::new(0.0, 0.0, 10.0 + 2e-5)), Ok(()));
        assert_eq!(
            on(DVec3::ZERO),
            Ok(()),
            "the centre is far from the surface"
        );
    }
}
