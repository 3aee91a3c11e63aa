//! Scenes as data: reading a scene from JSON (`--scene`), checking it, and printing
//! one (`--describe`).

mod form;
mod json;
pub mod limits;

use std::fmt;
use std::path::Path;

use glam::DVec3;

use crate::material::Material;
pub use form::SceneFile;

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

/// Reads and checks the scene in a JSON file of at most [`MAX_SCENE_BYTES`]. The
/// files it names (OBJ models, PNG pictures) are found relative to the scene file's
/// folder.
pub fn load(path: &Path) -> Result<SceneFile, LoadError> {
    let text = read::text(path)?;
    let folder = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    };
    let name = path.display();
    let in_file = |why: String| format!("{name}: {why}");
    let mut scene = parse_numbers(&text)
        .map_err(|SceneError(why)| LoadError::Invalid(in_file(why)))?;
    load_files(&mut scene, folder).map_err(|error| match error {
        LoadError::Unreadable(why) => LoadError::Unreadable(in_file(why)),
        LoadError::Invalid(why) => LoadError::Invalid(in_file(why)),
    })?;
    Ok(scene)
}

/// Reads and checks a scene from JSON text, with the files it names relative to
/// the current folder.
pub fn parse(text: &str) -> Result<SceneFile, SceneError> {
    let mut scene = parse_numbers(text)?;
    load_files(&mut scene, Path::new("."))
        .map_err(|error| SceneError(error.to_string()))?;
    Ok(scene)
}

/// Makes the triangles of each mesh and reads each texture's picture, files
/// relative to `folder`; then checks that each textured mesh has texture
/// coordinates, and that every mesh stays within the scene's coordinates. Each
/// error is one line, naming the mesh or texture and the file.
pub fn load_files(scene: &mut SceneFile, folder: &Path) -> Result<(), LoadError> {
    for (index, mesh) in scene.meshes.iter_mut().enumerate() {
        let named = |why: String| format!("meshes[{index}]: {why}");
        mesh.load(folder).map_err(|error| match error {
            LoadError::Unreadable(why) => LoadError::Unreadable(named(why)),
            LoadError::Invalid(why) => LoadError::Invalid(named(why)),
        })?;
    }
    for (index, texture) in scene.textures.iter_mut().enumerate() {
        let named = |why: String| format!("textures[{index}]: {why}");
        texture.load(folder).map_err(|error| match error {
            LoadError::Unreadable(why) => LoadError::Unreadable(named(why)),
            LoadError::Invalid(why) => LoadError::Invalid(named(why)),
        })?;
    }
    for (index, mesh) in scene.meshes.iter().enumerate() {
        let textured = matches!(mesh.material, Material::Textured { .. });
        if textured && mesh.triangles.uvs.is_empty() {
            return Err(LoadError::Invalid(format!(
                "meshes[{index}] is textured, but its model has no texture coordinates"
            )));
        }
        let (min, max) = mesh.triangles.bounds();
        let reach = min.abs().max(max.abs()).max_element();
        if reach > MAX_COORDINATE {
            return Err(LoadError::Invalid(format!(
                "meshes[{index}] reaches {reach} from the origin once placed, {} beyond the {MAX_COORDINATE:e} a coordinate may be",
                reach - MAX_COORDINATE
            )));
        }
        // As for spheres: on a surface the light's 1 / d^2 has no value.
        let light = scene.light.position;
        let clearance = LIGHT_CLEARANCE * reach.max(1.0);
        let triangles = &mesh.triangles;
        let nearest = (0..triangles.triangles.len())
            .map(|t| distance_to_triangle(light, triangles.corners(t)))
            .fold(f64::INFINITY, f64::min);
        if nearest < clearance {
            return Err(LoadError::Invalid(format!(
                "light.position must not lie on the surface of meshes[{index}] (it is {nearest:.3e} from it; the least is {clearance:.3e})"
            )));
        }
    }
    Ok(())
}

/// The distance from `p` to the nearest point of the triangle `[a, b, c]` (Ericson,
/// Real-Time Collision Detection, 5.1.5: which region of the triangle's plane `p`
/// projects to, a corner's, an edge's or the inside).
fn distance_to_triangle(p: DVec3, [a, b, c]: [DVec3; 3]) -> f64 {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return p.distance(a);
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return p.distance(b);
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return p.distance(a + ab * (d1 / (d1 - d3)));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return p.distance(c);
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return p.distance(a + ac * (d2 / (d2 - d6)));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return p.distance(b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
    }
    let total = va + vb + vc;
    if total == 0.0 {
        // No area: the nearest of its three edges' ends will do.
        return p.distance(a).min(p.distance(b)).min(p.distance(c));
    }
    p.distance(a + ab * (vb / total) + ac * (vc / total))
}

/// Reads a scene from JSON text and checks its numbers, without reading the files
/// it names.
fn parse_numbers(text: &str) -> Result<SceneFile, SceneError> {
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
        let model = crate::mesh::Model::Icosphere { subdivisions: 1 };
        let material = Material::Textured { texture: 0 };
        let mesh =
            crate::mesh::Mesh::new("ball", model, 3.0, DVec3::Y, material).unwrap();
        scene.meshes.push(mesh);
        scene.textures.push(crate::texture::Texture::Checker {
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
            error.starts_with(
                "meshes[0].material.texture must name one of the scene's 1 textures"
            ),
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
        let model = crate::mesh::Model::Obj {
            file: "models/tri.obj".into(),
        };
        let material = Material::Mirror;
        let mut mesh = crate::mesh::Mesh::new(
            "",
            crate::mesh::Model::Bunny,
            1.0,
            DVec3::ZERO,
            material,
        )
        .unwrap();
        mesh.model = model;
        scene.meshes.push(mesh);
        let path = folder.path().join("scene.json");
        std::fs::write(&path, describe(&scene)).unwrap();
        let error = load(&path).unwrap_err().to_string();
        assert!(error.contains("meshes[0]: cannot read model "), "{error}");
        assert!(error.ends_with("models/tri.obj: no such file"), "{error}");
        std::fs::create_dir(folder.path().join("models")).unwrap();
        let obj = folder.path().join("models/tri.obj");
        std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        let loaded = load(&path).unwrap();
        assert_eq!(loaded.meshes[0].triangles.triangles.len(), 1);
        std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").unwrap();
        let error = load(&path).unwrap_err().to_string();
        assert!(
            error.ends_with(
                "models/tri.obj: line 4: face corner \"4\" names a position 4, and 3 are defined above it"
            ),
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

    /// The test scene with a mesh read from `obj.obj` in `folder` (written with
    /// `text`), and the path its scene file is to have there.
    fn with_obj(folder: &Path, text: &str) -> (SceneFile, std::path::PathBuf) {
        std::fs::write(folder.join("obj.obj"), text).unwrap();
        let mut scene = scene();
        let mut mesh = crate::mesh::Mesh::new(
            "",
            crate::mesh::Model::Bunny,
            1.0,
            DVec3::ZERO,
            Material::Mirror,
        )
        .unwrap();
        mesh.model = crate::mesh::Model::Obj {
            file: "obj.obj".into(),
        };
        scene.meshes.push(mesh);
        (scene, folder.join("scene.json"))
    }

    #[test]
    fn a_light_on_a_triangle_of_a_mesh_is_refused_and_one_beside_it_is_not() {
        let folder = tempfile::tempdir().unwrap();
        let (mut scene, path) =
            with_obj(folder.path(), "v -5 0 -5\nv 5 0 -5\nv 0 0 5\nf 1 2 3\n");
        for (height, refused) in
            [(0.0, true), (1e-300, true), (1e-7, true), (1e-3, false)]
        {
            scene.light.position = DVec3::new(0.5, height, 0.5);
            std::fs::write(&path, describe(&scene)).unwrap();
            let result = load(&path);
            assert_eq!(result.is_err(), refused, "{height}: {result:?}");
            if let Err(error) = result {
                assert!(
                    error.to_string().contains(
                        ": light.position must not lie on the surface of meshes[0]"
                    ),
                    "{error}"
                );
            }
        }
    }

    #[test]
    fn the_distance_to_a_triangle_is_the_least_over_its_points() {
        let corners = [
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(4.0, 0.0, 0.0),
            DVec3::new(1.0, 3.0, 0.0),
        ];
        let mut rng = crate::random::PixelRng::new(1, 2, 3, 4);
        for _ in 0..200 {
            let p = DVec3::new(rng.uniform(), rng.uniform(), rng.uniform()) * 10.0
                - 3.0;
            let mut least = f64::INFINITY;
            for i in 0..=100 {
                for j in 0..=(100 - i) {
                    let (u, v) = (f64::from(i) / 100.0, f64::from(j) / 100.0);
                    let q = corners[0]
                        + u * (corners[1] - corners[0])
                        + v * (corners[2] - corners[0]);
                    least = least.min(p.distance(q));
                }
            }
            let exact = distance_to_triangle(p, corners);
            assert!(
                exact <= least + 1e-12 && least - exact < 0.05,
                "{p}: {exact} {least}"
            );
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

    #[test]
    fn a_mesh_past_the_limit_says_by_how_much() {
        let folder = tempfile::tempdir().unwrap();
        let far = "v 1000000.5 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n";
        let (scene, path) = with_obj(folder.path(), far);
        std::fs::write(&path, describe(&scene)).unwrap();
        let error = load(&path).unwrap_err().to_string();
        assert!(
            error.ends_with("meshes[0] reaches 1000000.5 from the origin once placed, 0.5 beyond the 1e6 a coordinate may be"),
            "{error}"
        );
    }
}
