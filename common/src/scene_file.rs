//! Scenes as data: reading a scene from JSON (`--scene`), checking it, and printing one
//! (`--describe`).

use std::fmt;
use std::path::Path;

use glam::DVec3;

use crate::material::Material;
use crate::mesh::Model;
use crate::scene::Scene;
use crate::texture::Texture;

/// The most bounces a scene may ask for; each one is a level of recursion.
pub const MAX_BOUNCES: u32 = 64;

/// A scene that cannot be read or cannot be rendered, with where the problem is.
#[derive(Debug, PartialEq)]
pub struct SceneError(pub String);

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SceneError {}

/// The most squares along a side of a teapot patch, and the most subdivisions of an
/// icosphere: about a million triangles.
pub const MAX_TEAPOT_STEPS: u32 = 128;

/// The most times an icosphere's triangles may be cut into four.
pub const MAX_SUBDIVISIONS: u32 = 7;

/// Reads and checks the scene in a JSON file. The files it names (OBJ models, PNG pictures)
/// are found relative to the scene file's folder.
pub fn load(path: &Path) -> Result<Scene, SceneError> {
    let name = path.display();
    let text = std::fs::read_to_string(path)
        .map_err(|e| SceneError(format!("cannot read scene file {name}: {e}")))?;
    let folder = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    };
    parse_in(&text, folder).map_err(|SceneError(why)| SceneError(format!("{name}: {why}")))
}

/// Reads and checks a scene from JSON text, with the files it names relative to the current
/// folder.
pub fn parse(text: &str) -> Result<Scene, SceneError> {
    parse_in(text, Path::new("."))
}

/// Reads and checks a scene from JSON text, with the files it names relative to `folder`:
/// reads its models and pictures, then checks what needs them.
pub fn parse_in(text: &str, folder: &Path) -> Result<Scene, SceneError> {
    let mut scene = parse_json(text)?;
    load_files(&mut scene, folder)?;
    Ok(scene)
}

/// Makes the triangles of each mesh and reads each texture's picture, files relative to
/// `folder`; then checks that each textured mesh has texture coordinates.
pub fn load_files(scene: &mut Scene, folder: &Path) -> Result<(), SceneError> {
    for (index, mesh) in scene.meshes.iter_mut().enumerate() {
        mesh.load(folder)
            .map_err(|why| SceneError(format!("meshes[{index}]: {why}")))?;
    }
    for (index, texture) in scene.textures.iter_mut().enumerate() {
        texture
            .load(folder)
            .map_err(|why| SceneError(format!("textures[{index}]: {why}")))?;
    }
    for (index, mesh) in scene.meshes.iter().enumerate() {
        if matches!(mesh.material, Material::Textured { .. }) && mesh.triangles.uvs.is_empty() {
            return Err(SceneError(format!(
                "meshes[{index}] is textured, but its model has no texture coordinates"
            )));
        }
    }
    Ok(())
}

/// Reads a scene from JSON text and checks its numbers, without reading the files it names.
fn parse_json(text: &str) -> Result<Scene, SceneError> {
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

    vector("light.position", scene.light.position)?;
    at_least("light.power", scene.light.power, 0.0)?;

    for (index, sphere) in scene.spheres.iter().enumerate() {
        let field = |name: &str| format!("spheres[{index}].{name}");
        vector(&field("center"), sphere.center)?;
        positive(&field("radius"), sphere.radius)?;
        material(scene, &field("material"), &sphere.material)?;
    }
    for (index, mesh) in scene.meshes.iter().enumerate() {
        let field = |name: &str| format!("meshes[{index}].{name}");
        match mesh.model {
            Model::Teapot { steps } if !(1..=MAX_TEAPOT_STEPS).contains(&steps) => {
                let rule = format!("must be from 1 to {MAX_TEAPOT_STEPS}");
                return fail(&field("model.steps"), &rule, steps);
            }
            Model::Icosphere { subdivisions } if subdivisions > MAX_SUBDIVISIONS => {
                let rule = format!("must be from 0 to {MAX_SUBDIVISIONS}");
                return fail(&field("model.subdivisions"), &rule, subdivisions);
            }
            _ => {}
        }
        positive(&field("scale"), mesh.scale)?;
        open_range(&field("turn_degrees"), mesh.turn_degrees, -360.1, 360.1)?;
        vector(&field("position"), mesh.position)?;
        material(scene, &field("material"), &mesh.material)?;
    }
    for (index, texture) in scene.textures.iter().enumerate() {
        if let Texture::Checker { even, odd, squares } = texture {
            let field = |name: &str| format!("textures[{index}].{name}");
            albedo(&field("even"), *even)?;
            albedo(&field("odd"), *odd)?;
            if squares.iter().any(|n| !(1..=10_000).contains(n)) {
                return fail(&field("squares"), "must each be from 1 to 10000", squares);
            }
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
    Ok(())
}

/// Checks a material's numbers, and that a texture it names is in the scene's list.
fn material(scene: &Scene, field: &str, material: &Material) -> Result<(), SceneError> {
    match *material {
        Material::Diffuse { albedo: value } => albedo(&format!("{field}.albedo"), value),
        Material::Mirror => Ok(()),
        Material::Glass { ior } => positive(&format!("{field}.ior"), ior),
        Material::Textured { texture } if texture >= scene.textures.len() => fail(
            &format!("{field}.texture"),
            &format!(
                "must name one of the scene's {} textures, from 0",
                scene.textures.len()
            ),
            texture,
        ),
        Material::Textured { .. } => Ok(()),
    }
}

fn albedo(field: &str, albedo: DVec3) -> Result<(), SceneError> {
    for (channel, value) in ["r", "g", "b"].iter().zip(albedo.to_array()) {
        if !(0.0..=1.0).contains(&value) {
            return fail(
                field,
                &format!("must have every channel from 0 to 1 ({channel} is {value})"),
                albedo.to_array(),
            );
        }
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

    fn with_meshes() -> Scene {
        let mut scene = scene();
        let model = Model::Icosphere { subdivisions: 1 };
        let material = Material::Textured { texture: 0 };
        let mesh = crate::mesh::Mesh::new("ball", model, 3.0, DVec3::Y, material).unwrap();
        scene.meshes.push(mesh);
        scene.textures.push(Texture::Checker {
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
        let error = parse(&text).unwrap_err().0;
        assert_eq!(
            error,
            "meshes[0] is textured, but its model has no texture coordinates"
        );
        let text = text.replace(r#""texture": 0"#, r#""texture": 3"#);
        let error = parse(&text).unwrap_err().0;
        assert!(
            error.starts_with("meshes[0].material.texture must name one of the scene's 1"),
            "{error}"
        );
        let mut plain = with_meshes();
        plain.meshes[0].material = Material::Mirror;
        assert_eq!(parse(&describe(&plain)).unwrap(), plain);
    }

    #[test]
    fn a_model_file_is_found_beside_the_scene_file_and_its_errors_say_where() {
        let folder = tempfile::tempdir().unwrap();
        let mut scene = scene();
        let model = Model::Obj {
            file: "models/tri.obj".into(),
        };
        let material = Material::Mirror;
        let mut mesh =
            crate::mesh::Mesh::new("", Model::Bunny, 1.0, DVec3::ZERO, material).unwrap();
        mesh.model = model;
        scene.meshes.push(mesh);
        let path = folder.path().join("scene.json");
        std::fs::write(&path, describe(&scene)).unwrap();
        let error = load(&path).unwrap_err().0;
        assert!(error.contains("meshes[0]: cannot read "), "{error}");
        assert!(error.contains("models/tri.obj"), "{error}");
        std::fs::create_dir(folder.path().join("models")).unwrap();
        let obj = folder.path().join("models/tri.obj");
        std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        let loaded = load(&path).unwrap();
        assert_eq!(loaded.meshes[0].triangles.triangles.len(), 1);
        std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").unwrap();
        let error = load(&path).unwrap_err().0;
        assert!(
            error.ends_with("models/tri.obj: line 4: face vertex index out of bounds"),
            "{error}"
        );
        assert!(!error.contains('\n'));
    }

    #[test]
    fn the_numbers_of_meshes_and_textures_are_checked() {
        type Edit = fn(&mut serde_json::Value);
        let cases: Vec<(Edit, &str)> = vec![
            (|j| j["meshes"][0]["scale"] = 0.0.into(), "meshes[0].scale"),
            (
                |j| j["meshes"][0]["model"] = serde_json::json!({"type": "teapot", "steps": 0}),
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
