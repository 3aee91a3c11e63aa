//! Scenes as data: reading a scene from JSON (`--scene`), checking it, and printing
//! one (`--describe`).

mod json;
pub mod limits;
pub(crate) mod material;
mod read;

use std::fmt;
use std::path::Path;

use crate::scene::Scene;

pub use limits::{
    LIGHT_CLEARANCE, MAX_BOUNCES, MAX_COORDINATE, MAX_FILTER_SIZE, MAX_FOV_DEGREES,
    MAX_IOR, MAX_LAMP_RADIANCE, MAX_POWER, MAX_RADIUS, MIN_CAMERA_LENGTH,
    MIN_FOV_DEGREES, MIN_IOR, MIN_RADIUS, validate,
};
pub use read::MAX_SCENE_BYTES;

/// A scene that cannot be rendered, with where the problem is.
#[derive(Debug, PartialEq)]
pub struct SceneError(pub String);

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SceneError {}

/// Why a scene file gave no scene.
#[derive(Debug, PartialEq)]
pub enum LoadError {
    /// The file is there but the system would not let it be read (permission, a
    /// read error).
    Unreadable(String),
    /// The path names no file, or the file holds no scene that can be rendered.
    Invalid(String),
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LoadError::Unreadable(why) | LoadError::Invalid(why) => {
                f.write_str(why)
            }
        }
    }
}

impl std::error::Error for LoadError {}

/// Reads and checks the scene in a JSON file of at most [`MAX_SCENE_BYTES`].
pub fn load(path: &Path) -> Result<Scene, LoadError> {
    let text = read::text(path)?;
    parse(&text).map_err(|SceneError(why)| {
        LoadError::Invalid(format!("{}: {why}", path.display()))
    })
}

/// Reads and checks a scene from JSON text.
pub fn parse(text: &str) -> Result<Scene, SceneError> {
    let mut json = serde_json::Deserializer::from_str(text);
    let scene: Scene =
        serde_path_to_error::deserialize(&mut json).map_err(|e| {
            let path = e.path().to_string();
            SceneError(json::message(&path, &e.into_inner()))
        })?;
    json.end().map_err(|e| SceneError(e.to_string()))?;
    validate(&scene)?;
    Ok(scene)
}

/// The scene as pretty JSON, with each vector on one line.
pub fn describe(scene: &Scene) -> String {
    let pretty = serde_json::to_string_pretty(scene)
        .unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"));
    json::inline_number_arrays(&pretty)
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::*;
    use crate::camera::Camera;
    use crate::light::PointLight;
    use crate::material::Material;
    use crate::sphere::Sphere;

    fn scene() -> Scene {
        Scene {
            camera: Camera::course(),
            light: PointLight::new(DVec3::new(-10.0, 20.0, 40.0), 1e5),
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
                Sphere::new(
                    "",
                    DVec3::X * -20.0,
                    10.0,
                    Material::Glass { ior: 1.3 },
                ),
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
        let mut json: serde_json::Value =
            serde_json::from_str(&describe(&scene())).unwrap();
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
        use crate::filter::Filter;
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
        let unknown = text.replace("\"gaussian\"", "\"tent\"");
        assert!(
            parse(&unknown)
                .unwrap_err()
                .0
                .contains("unknown variant `tent`")
        );
        let missing = text.replace("\"sigma\": 0.5", "\"width\": 1.0");
        assert!(parse(&missing).is_err());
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
    fn names_with_brackets_and_quotes_come_back_unchanged() {
        let mut scene = scene();
        let names = ["pos[1,2]", "[3, 4]", "q \"[5,6]\"", "b\\[7]", "[\n8]"];
        let mut spheres: Vec<Sphere> = scene.spheres.to_vec();
        for (sphere, name) in spheres.iter_mut().zip(names) {
            sphere.name = name.to_string();
        }
        scene.spheres = spheres.into();
        let text = describe(&scene);
        assert_eq!(parse(&text).unwrap(), scene, "{text}");
    }

    #[test]
    fn a_vector_of_four_numbers_names_its_field() {
        let error = error_of(|j| {
            j["spheres"][0]["center"] = serde_json::json!([1, 2, 3, 4])
        });
        assert!(
            error.starts_with(
                "spheres[0].center must be an array of 3 numbers (line 1 column"
            ),
            "{error}"
        );
        let error = error_of(|j| j["camera"]["up"] = serde_json::json!([1, 2]));
        assert!(error.starts_with("camera.up"), "{error}");
    }

    #[test]
    fn a_mirror_with_fields_is_refused() {
        let error = error_of(|j| {
            j["spheres"][1]["material"]["albedo"] = serde_json::json!([1, 1, 1]);
        });
        assert!(
            error.starts_with("spheres[1].material: unknown field `albedo`"),
            "{error}"
        );
    }

    #[test]
    fn trailing_text_after_the_scene_is_refused() {
        let text = describe(&scene()) + " {}";
        assert!(parse(&text).is_err());
    }
}
