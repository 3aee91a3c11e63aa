//! Scenes that JSON accepts but the arithmetic of the stages cannot render: each is
//! refused before rendering, with exit code 2 and the field named.

use serde_json::{Value, json};

use super::{Case, edited};

/// One refused scene per limit, made from the stage's own scene (`--describe`).
pub fn cases(scene: &str) -> Vec<Case> {
    let bad_scene = |says: &str, edit: &dyn Fn(&mut Value)| {
        Case::new(&["--scene", "s.json"], 2, says)
            .with_file("s.json", &edited(scene, edit))
    };
    vec![
        // A light exactly on a surface point that the camera sees: 0 / 0 in the
        // direct light.
        bad_scene(
            "light.position must not lie on the surface of spheres[0]",
            &|j| {
                let center = vector(&j["spheres"][0]["center"]);
                let radius = j["spheres"][0]["radius"].as_f64().unwrap_or(1.0);
                let eye = vector(&j["camera"]["position"]);
                let toward = [0, 1, 2].map(|i| eye[i] - center[i]);
                let length = toward.iter().map(|v| v * v).sum::<f64>().sqrt();
                let on = [0, 1, 2].map(|i| center[i] + radius * toward[i] / length);
                j["light"]["position"] = json!(on);
            },
        ),
        bad_scene("spheres[0].radius must be from 0.001 to 1e6", &|j| {
            j["spheres"][0]["radius"] = 1e-310.into()
        }),
        bad_scene("light.power must be from 0 to 1e12", &|j| {
            j["light"]["power"] = 1e308.into()
        }),
        bad_scene("camera.fov_degrees must be from 0.001 to 179", &|j| {
            j["camera"]["fov_degrees"] = 5e-324.into()
        }),
        bad_scene(
            "camera.position must have every coordinate from -1e6 to 1e6",
            &|j| j["camera"]["position"] = json!([0.0, 0.0, 1.7e308]),
        ),
        bad_scene("camera.look_at must have every coordinate", &|j| {
            j["camera"]["look_at"] = json!([1e200, 0.0, 0.0])
        }),
        bad_scene("camera.up must have a length of at least 1e-6", &|j| {
            j["camera"]["up"] = json!([0.0, 1e-300, 0.0])
        }),
        bad_scene("camera.up must not be parallel", &|j| {
            let eye = vector(&j["camera"]["position"]);
            let target = vector(&j["camera"]["look_at"]);
            j["camera"]["up"] =
                json!([0, 1, 2].map(|i| 3.0 * (target[i] - eye[i])));
        }),
        bad_scene("camera.look_at must be at least 1e-6 away", &|j| {
            let mut eye = vector(&j["camera"]["position"]);
            eye[0] += 1e-9;
            j["camera"]["look_at"] = json!(eye);
        }),
        bad_scene(
            "spheres[0].center must be an array of 3 numbers (line 1 column",
            &|j| j["spheres"][0]["center"] = json!([1.0, 2.0, 3.0, 4.0]),
        ),
        bad_scene("unknown field `albedo`", &|j| {
            j["spheres"][0]["material"] =
                json!({ "type": "mirror", "albedo": [1, 1, 1] })
        }),
        bad_scene("unknown field `ior`", &|j| {
            j["spheres"][0]["material"] = json!({ "type": "mirror", "ior": 1.5 })
        }),
    ]
}

fn vector(value: &Value) -> [f64; 3] {
    [0, 1, 2].map(|i| value[i].as_f64().unwrap_or(0.0))
}
