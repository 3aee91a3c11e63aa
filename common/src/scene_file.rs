//! Scenes as data: reading a scene from JSON (`--scene`), checking it, and printing
//! one (`--describe`).

mod form;
mod json;
pub mod limits;
mod mesh_file;
mod texture_file;

use std::fmt;
use std::path::Path;

pub use form::SceneFile;
pub use mesh_file::{MeshFile, Model};
pub use texture_file::TextureFile;

use crate::files as read;
pub use crate::files::{LoadError, MAX_MODEL_BYTES, MAX_SCENE_BYTES};
pub use limits::{
    LIGHT_CLEARANCE, MAX_BOUNCES, MAX_COORDINATE, MAX_FOV_DEGREES, MAX_IOR,
    MAX_POWER, MAX_RADIUS, MAX_SUBDIVISIONS, MAX_TEAPOT_STEPS, MIN_CAMERA_LENGTH,
    MIN_FOV_DEGREES, MIN_IOR, MIN_RADIUS, validate,
};
pub use limits::{MAX_FILTER_SIZE, MAX_LAMP_RADIANCE};

/// A scene that cannot be rendered, with where the problem is.
#[derive(Debug, PartialEq)]
pub struct SceneError(pub String);

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SceneError {}

/// Reads and checks the scene in a JSON file of at most [`MAX_SCENE_BYTES`]: its
/// fields and numbers. The files it names (OBJ models, PNG pictures) are read by
/// the chapters that use them, relative to the scene file's folder
/// ([`folder_of`]), when a stage makes its scene of it
/// ([`CourseScene::from_file`](crate::CourseScene::from_file)).
pub fn load(path: &Path) -> Result<SceneFile, LoadError> {
    let text = read::text(path)?;
    parse(&text).map_err(|SceneError(why)| {
        LoadError::Invalid(format!("{}: {why}", path.display()))
    })
}

/// The folder in which the files a scene file names are found: the scene file's.
pub fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    }
}

/// Reads a scene from JSON text and checks its fields and numbers, without reading
/// the files it names.
pub fn parse(text: &str) -> Result<SceneFile, SceneError> {
    let mut json = serde_json::Deserializer::from_str(text);
    let scene: SceneFile =
        serde_path_to_error::deserialize(&mut json).map_err(|e| {
            let path = e.path().to_string();
            SceneError(json::message(&path, &e.into_inner()))
        })?;
    json.end().map_err(|e| SceneError(e.to_string()))?;
    validate(&scene)?;
    Ok(scene)
}

/// The scene as pretty JSON, with each vector on one line.
pub fn describe(scene: &SceneFile) -> String {
    let pretty = serde_json::to_string_pretty(scene)
        .unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"));
    json::inline_number_arrays(&pretty)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::Camera;
    use crate::light::PointLight;
    use crate::material::Material;
    use crate::sphere::Sphere;
    use glam::DVec3;

    fn scene() -> SceneFile {
        SceneFile {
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
            meshes: Vec::new(),
            textures: Vec::new(),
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
        later.filter = crate::filter::Filter::Gaussian { sigma: 0.5 };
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

    fn with_meshes() -> SceneFile {
        let mut scene = scene();
        scene.meshes.push(MeshFile {
            name: "ball".to_string(),
            model: Model::Icosphere { subdivisions: 1 },
            scale: 3.0,
            turn_degrees: 0.0,
            position: DVec3::Y,
            material: Material::Textured { texture: 0 },
        });
        scene.textures.push(TextureFile::Checker {
            even: DVec3::ONE,
            odd: DVec3::ZERO,
            squares: [8, 4],
        });
        scene
    }

    #[test]
    fn meshes_and_textures_read_back_and_are_left_out_when_there_are_none() {
        assert!(!describe(&scene()).contains("meshes"));
        let text = describe(&with_meshes());
        assert!(
            text.contains(r#""model": {"#) && text.contains(r#""squares": [8, 4]"#),
            "{text}"
        );
        assert_eq!(parse(&text).unwrap(), with_meshes());
        let text = text.replace(r#""texture": 0"#, r#""texture": 3"#);
        let error = parse(&text).unwrap_err().0;
        assert!(
            error.starts_with(
                "meshes[0].material.texture must name one of the scene's 1 textures"
            ),
            "{error}"
        );
    }

    #[test]
    fn a_scene_file_names_its_path_in_its_errors_and_its_folder_holds_its_files() {
        let folder = tempfile::tempdir().unwrap();
        let path = folder.path().join("scene.json");
        let text =
            describe(&scene()).replace(r#""bounces": 5"#, r#""bounces": 1000"#);
        std::fs::write(&path, text).unwrap();
        let error = load(&path).unwrap_err().to_string();
        assert!(
            error.starts_with(&format!("{}: bounces", path.display())),
            "{error}"
        );
        assert_eq!(folder_of(&path), folder.path());
        assert_eq!(folder_of(Path::new("scene.json")), Path::new("."));
    }

    #[test]
    fn the_numbers_of_meshes_and_textures_are_checked() {
        type Edit = fn(&mut serde_json::Value);
        let cases: Vec<(Edit, &str)> = vec![
            (|j| j["meshes"][0]["scale"] = 0.0.into(), "meshes[0].scale"),
            (
                |j| {
                    j["meshes"][0]["model"] =
                        serde_json::json!({"type": "teapot", "steps": 0})
                },
                "meshes[0].model.steps must be from 1 to 128",
            ),
            (
                |j| j["meshes"][0]["model"]["subdivisions"] = 9.into(),
                "meshes[0].model.subdivisions must be from 0 to 7",
            ),
            (
                |j| j["meshes"][0]["model"] = serde_json::json!({"type": "dragon"}),
                "unknown variant `dragon`",
            ),
            (
                |j| j["textures"][0]["squares"] = serde_json::json!([0, 1]),
                "textures[0].squares",
            ),
            (
                |j| j["textures"][0]["odd"] = serde_json::json!([2.0, 0.0, 0.0]),
                "textures[0].odd",
            ),
            (
                |j| j["meshes"][0]["position"] = serde_json::json!([1.0, "x", 0.0]),
                "meshes[0].position",
            ),
        ];
        for (edit, expected) in cases {
            let mut json: serde_json::Value =
                serde_json::from_str(&describe(&with_meshes())).unwrap();
            edit(&mut json);
            let error = parse(&json.to_string()).unwrap_err().0;
            assert!(
                error.contains(expected),
                "expected {expected:?} in {error:?}"
            );
            assert!(!error.contains('\n'), "{error}");
        }
    }

    #[test]
    fn unknown_fields_are_refused_in_every_tagged_part_of_a_scene() {
        let described = describe(&scene());
        for (part, with) in [
            (
                "\"bounces\"",
                r#""filter": {"type": "centre", "sigma": 2.0}, "bounces""#,
            ),
            (
                "\"bounces\"",
                r#""filter": {"type": "box", "width": 1.0, "sigma": 2.0}, "bounces""#,
            ),
            (
                "\"bounces\"",
                r#""textures": [{"type": "test_card", "file": "a.png"}], "bounces""#,
            ),
            (
                "\"bounces\"",
                r#""meshes": [{"model": {"type": "bunny", "steps": 3}, "material": {"type": "mirror"}}], "bounces""#,
            ),
        ] {
            let text = described.replacen(part, with, 1);
            let error = parse(&text).expect_err(with).to_string();
            assert!(error.contains("unknown field"), "{with}: {error}");
        }
    }
}
