//! Scenes as data: reading a scene from JSON (`--scene`), checking it, and printing one
//! (`--describe`).

use std::f64::consts::PI;
use std::fmt;
use std::path::Path;

use glam::DVec3;

use crate::filter::Filter;
use crate::material::Material;
use crate::scene::Scene;

/// The most bounces a scene may ask for; each one is a level of recursion.
pub const MAX_BOUNCES: u32 = 64;

/// The widest pixel filter a scene may ask for, in pixels.
pub const MAX_FILTER_SIZE: f64 = 100.0;

/// The brightest a spherical lamp may be: its radiance `power / (4 pi^2 radius^2)` must stay far
/// inside what a 32-bit pixel holds (3.4e38).
pub const MAX_LAMP_RADIANCE: f64 = 1e30;

/// A scene that cannot be read or cannot be rendered, with where the problem is.
#[derive(Debug, PartialEq)]
pub struct SceneError(pub String);

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SceneError {}

/// Reads and checks the scene in a JSON file.
pub fn load(path: &Path) -> Result<Scene, SceneError> {
    let name = path.display();
    let text = std::fs::read_to_string(path)
        .map_err(|e| SceneError(format!("cannot read scene file {name}: {e}")))?;
    parse(&text).map_err(|SceneError(why)| SceneError(format!("{name}: {why}")))
}

/// Reads and checks a scene from JSON text.
pub fn parse(text: &str) -> Result<Scene, SceneError> {
    let mut json = serde_json::Deserializer::from_str(text);
    let scene: Scene = serde_path_to_error::deserialize(&mut json).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        if path == "." || inner.is_syntax() || inner.is_eof() {
            SceneError(inner.to_string())
        } else {
            SceneError(format!("{path}: {inner}"))
        }
    })?;
    json.end().map_err(|e| SceneError(e.to_string()))?;
    validate(&scene)?;
    Ok(scene)
}

/// The scene as pretty JSON, with each vector on one line.
pub fn describe(scene: &Scene) -> String {
    let pretty =
        serde_json::to_string_pretty(scene).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"));
    inline_number_arrays(&pretty)
}

/// Checks what JSON cannot say is wrong: ranges, and numbers that must be finite.
pub fn validate(scene: &Scene) -> Result<(), SceneError> {
    let camera = &scene.camera;
    vector("camera.position", camera.position)?;
    vector("camera.look_at", camera.look_at)?;
    vector("camera.up", camera.up)?;
    let view = camera.look_at - camera.position;
    if view.length() == 0.0 {
        return fail(
            "camera.look_at",
            "must differ from camera.position",
            camera.look_at.to_array(),
        );
    }
    if view.cross(camera.up).length() <= 1e-12 * view.length() * camera.up.length() {
        return fail(
            "camera.up",
            "must not be zero or parallel to the view direction",
            camera.up.to_array(),
        );
    }
    open_range("camera.fov_degrees", camera.fov_degrees, 0.0, 180.0)?;
    at_least("camera.aperture_radius", camera.aperture_radius, 0.0)?;
    if let Some(focus) = camera.focus_distance {
        positive("camera.focus_distance", focus)?;
    }

    let light = &scene.light;
    vector("light.position", light.position)?;
    at_least("light.power", light.power, 0.0)?;
    at_least("light.radius", light.radius, 0.0)?;
    if light.is_lamp() {
        let radiance = light.power / (4.0 * PI * PI * light.radius * light.radius);
        if radiance.is_nan() || radiance > MAX_LAMP_RADIANCE {
            return fail(
                "light.radius",
                &format!(
                    "must be 0 (a point) or large enough that the lamp's radiance, power / (4 pi^2 radius^2), is at most {MAX_LAMP_RADIANCE:e} (it is {radiance:e})"
                ),
                light.radius,
            );
        }
    }

    for (index, sphere) in scene.spheres.iter().enumerate() {
        let field = |name: &str| format!("spheres[{index}].{name}");
        vector(&field("center"), sphere.center)?;
        positive(&field("radius"), sphere.radius)?;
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
            Material::Glass { ior } => positive(&field("material.ior"), ior)?,
        }
    }

    if scene.bounces > MAX_BOUNCES {
        return fail(
            "bounces",
            &format!("must be from 0 to {MAX_BOUNCES}"),
            scene.bounces,
        );
    }
    open_range("gamma", scene.gamma, 0.0, 10.0)?;
    match scene.filter {
        Filter::Box { width } => up_to("filter.width", width, MAX_FILTER_SIZE)?,
        Filter::Gaussian { sigma } => up_to("filter.sigma", sigma, MAX_FILTER_SIZE)?,
        _ => {}
    }
    Ok(())
}

fn fail<T: fmt::Debug>(field: &str, rule: &str, value: T) -> Result<(), SceneError> {
    Err(SceneError(format!("{field} {rule}, got {value:?}")))
}

fn vector(field: &str, value: DVec3) -> Result<(), SceneError> {
    if value.is_finite() {
        Ok(())
    } else {
        fail(field, "must be finite", value.to_array())
    }
}

fn positive(field: &str, value: f64) -> Result<(), SceneError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        fail(field, "must be a finite number > 0", value)
    }
}

fn up_to(field: &str, value: f64, high: f64) -> Result<(), SceneError> {
    if value > 0.0 && value <= high {
        Ok(())
    } else {
        fail(field, &format!("must be > 0 and at most {high}"), value)
    }
}

fn at_least(field: &str, value: f64, low: f64) -> Result<(), SceneError> {
    if value.is_finite() && value >= low {
        Ok(())
    } else {
        fail(field, &format!("must be a finite number >= {low}"), value)
    }
}

fn open_range(field: &str, value: f64, low: f64, high: f64) -> Result<(), SceneError> {
    if value > low && value < high {
        Ok(())
    } else {
        fail(
            field,
            &format!("must be between {low} and {high} (exclusive)"),
            value,
        )
    }
}

/// Rewrites `[\n  1.0,\n  2.0\n]` as `[1.0, 2.0]` wherever an array holds only numbers.
fn inline_number_arrays(pretty: &str) -> String {
    let mut out = String::with_capacity(pretty.len());
    let mut rest = pretty;
    while let Some(open) = rest.find('[') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        match after.find(']') {
            Some(close)
                if after[..close]
                    .chars()
                    .all(|c| c.is_ascii_digit() || " \n,.-+eE".contains(c)) =>
            {
                let items: Vec<&str> = after[..close].split(',').map(str::trim).collect();
                out.push('[');
                out.push_str(&items.join(", "));
                out.push(']');
                rest = &after[close + 1..];
            }
            _ => {
                out.push('[');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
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
                radius: 0.0,
            },
            spheres: vec![
                Sphere::new(
                    "ball",
                    DVec3::ZERO,
                    10.0,
                    Material::Diffuse {
                        albedo: DVec3::splat(0.8),
                    },
                ),
                Sphere::new("mirror", DVec3::X * 20.0, 10.0, Material::Mirror),
                Sphere::new("", DVec3::X * -20.0, 10.0, Material::Glass { ior: 1.3 }),
            ]
            .into(),
            bounces: 5,
            gamma: 2.2,
            filter: crate::filter::Filter::Centre,
        }
    }

    #[test]
    fn a_described_scene_reads_back_the_same() {
        let text = describe(&scene());
        assert!(text.contains("\"position\": [0.0, 0.0, 55.0]"), "{text}");
        assert_eq!(parse(&text).unwrap(), scene());
    }

    fn error_of(edit: impl FnOnce(&mut serde_json::Value)) -> String {
        let mut json: serde_json::Value = serde_json::from_str(&describe(&scene())).unwrap();
        edit(&mut json);
        parse(&json.to_string()).unwrap_err().0
    }

    #[test]
    fn errors_name_the_field() {
        type Edit = fn(&mut serde_json::Value);
        let cases: Vec<(Edit, &str)> = vec![
            (
                |j| j["spheres"][1]["radius"] = (-1.0).into(),
                "spheres[1].radius",
            ),
            (
                |j| j["spheres"][0]["material"]["albedo"][1] = 1.5.into(),
                "spheres[0].material.albedo",
            ),
            (
                |j| j["spheres"][2]["material"]["type"] = "metal".into(),
                "unknown variant `metal`",
            ),
            (
                |j| j["spheres"][1]["center"] = serde_json::Value::Null,
                "spheres[1].center",
            ),
            (
                |j| j["camera"]["fov_degrees"] = 180.0.into(),
                "camera.fov_degrees",
            ),
            (
                |j| j["camera"]["look_at"] = serde_json::json!([0.0, 0.0, 55.0]),
                "camera.look_at",
            ),
            (|j| j["light"]["power"] = (-5.0).into(), "light.power"),
            (|j| j["bounces"] = 1000.into(), "bounces"),
            (|j| j["gamma"] = 0.0.into(), "gamma"),
            (
                |j| j["light"]["colour"] = 1.0.into(),
                "unknown field `colour`",
            ),
            (
                |j| j["spheres"][0]["center"] = serde_json::json!([1.0, 2.0]),
                "spheres[0].center",
            ),
            (|j| j["light"]["radius"] = (-1.0).into(), "light.radius"),
            (|j| j["light"]["radius"] = 1e-20.into(), "light.radius"),
            (
                |j| j["camera"]["aperture_radius"] = (-0.5).into(),
                "camera.aperture_radius",
            ),
            (
                |j| j["camera"]["focus_distance"] = 0.0.into(),
                "camera.focus_distance",
            ),
            (
                |j| j["filter"] = serde_json::json!({"type": "box", "width": 0.0}),
                "filter.width",
            ),
            (
                |j| j["filter"] = serde_json::json!({"type": "gaussian", "sigma": 1e9}),
                "filter.sigma",
            ),
            (
                |j| j["filter"] = serde_json::json!({"type": "tent"}),
                "unknown variant `tent`",
            ),
            (
                |j| j["filter"] = serde_json::json!({"type": "gaussian"}),
                "missing field `sigma`",
            ),
        ];
        for (edit, expected) in cases {
            let error = error_of(edit);
            assert!(
                error.contains(expected),
                "expected {expected:?} in {error:?}"
            );
            assert!(!error.contains('\n'), "{error}");
        }
    }

    #[test]
    fn the_fields_of_later_chapters_read_back_and_are_left_out_when_unused() {
        let plain = describe(&scene());
        let json: serde_json::Value = serde_json::from_str(&plain).unwrap();
        assert!(json["light"].get("radius").is_none(), "{plain}");
        assert!(json.get("filter").is_none(), "{plain}");
        for field in ["aperture_radius", "focus_distance"] {
            assert!(json["camera"].get(field).is_none(), "{field} in {plain}");
        }
        let mut later = scene();
        later.light.radius = 2.0;
        later.camera.aperture_radius = 0.5;
        later.camera.focus_distance = Some(40.0);
        later.filter = Filter::Gaussian { sigma: 0.5 };
        let text = describe(&later);
        assert!(text.contains("\"radius\": 2.0"), "{text}");
        assert!(text.contains("\"type\": \"gaussian\""), "{text}");
        assert_eq!(parse(&text).unwrap(), later);
    }

    #[test]
    fn a_missing_field_says_where_it_is_missing() {
        let error = error_of(|j| {
            j["spheres"][1].as_object_mut().unwrap().remove("radius");
        });
        assert!(
            error.starts_with("spheres[1]: missing field `radius`"),
            "{error}"
        );
    }

    #[test]
    fn syntax_errors_give_line_and_column() {
        let error = parse("{\n  \"camera\": [1, 2,,]\n}").unwrap_err().0;
        assert!(error.contains("line 2 column"), "{error}");
        let error = parse("{\"bounces\": NaN}").unwrap_err().0;
        assert!(error.contains("line 1 column"), "{error}");
    }

    #[test]
    fn trailing_text_after_the_scene_is_refused() {
        let text = describe(&scene()) + " {}";
        assert!(parse(&text).is_err());
    }
}
