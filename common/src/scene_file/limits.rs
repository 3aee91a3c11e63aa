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
