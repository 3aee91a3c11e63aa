//! The `stage13_meshes` binary as a user runs it: built-in models from any folder,
//! OBJ files beside the scene file, one-line errors for a model that is missing or
//! malformed.

use course_tests::cli::{
    Case, check_describe_round_trip, check_failures, common_cases, describe,
    edited, run_in,
};
use serde_json::json;

const BINARY: &str = env!("CARGO_BIN_EXE_stage13_meshes");

fn args(list: &[&str]) -> Vec<String> {
    list.iter().map(|a| a.to_string()).collect()
}

/// A tetrahedron as an OBJ file: four corners, four faces, no normals.
const TETRAHEDRON: &str =
    "v 0 0 0\nv 8 0 0\nv 0 8 0\nv 0 0 8\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

/// The chapter's scene with its mesh read from `file`.
fn scene_with_obj(file: &str) -> String {
    edited(&describe(BINARY), |scene| {
        scene["meshes"][0]["model"] = json!({"type": "obj", "file": file});
    })
}

#[test]
fn the_built_in_teapot_renders_from_any_folder() {
    let folder = tempfile::tempdir().expect("folder");
    let run = args(&[
        "--width",
        "16",
        "--height",
        "12",
        "--samples",
        "1",
        "-o",
        "teapot.png",
    ]);
    let output = run_in(BINARY, folder.path(), &run);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(folder.path().join("teapot.png").is_file());
    let scene = describe(BINARY);
    assert!(scene.contains("\"type\": \"teapot\""), "{scene}");
}

#[test]
fn a_bare_run_takes_4_paths_and_says_how_to_render_the_figure() {
    let folder = tempfile::tempdir().expect("folder");
    let bare = args(&["--width", "8", "--height", "8", "-o", "bare.png"]);
    let output = run_in(BINARY, folder.path(), &bare);
    assert!(output.status.success());
    let out = String::from_utf8_lossy(&output.stdout);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 2, "{out}");
    assert!(lines[0].contains("4 samples per pixel"), "{out}");
    assert!(
        lines[1].starts_with("4 paths per pixel, for a first look; the chapter's figure has 16: cargo run --release -p stage13_meshes -- --samples 16"),
        "{out}"
    );
    let chosen = args(&[
        "--width",
        "8",
        "--height",
        "8",
        "--samples",
        "2",
        "-o",
        "two.png",
    ]);
    let output = run_in(BINARY, folder.path(), &chosen);
    let out = String::from_utf8_lossy(&output.stdout);
    assert_eq!(out.lines().count(), 1, "{out}");
    assert!(out.contains("2 samples per pixel"), "{out}");
}

#[test]
fn an_obj_file_is_found_beside_the_scene_file_whatever_the_folder() {
    let folder = tempfile::tempdir().expect("folder");
    let models = folder.path().join("scenes/models");
    std::fs::create_dir_all(&models).expect("folders");
    std::fs::write(models.join("tetra.obj"), TETRAHEDRON).expect("model");
    let scene = folder.path().join("scenes/tetra.json");
    std::fs::write(&scene, scene_with_obj("models/tetra.obj")).expect("scene");
    let run = args(&[
        "--scene",
        "scenes/tetra.json",
        "--width",
        "16",
        "--height",
        "12",
        "--samples",
        "1",
    ]);
    let output = run_in(BINARY, folder.path(), &run);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}

#[test]
fn bad_invocations_fail_with_one_line_and_write_nothing() {
    let scene = describe(BINARY);
    let mut cases = common_cases(&scene);
    cases.extend([
        Case::new(&["--model", "dragon"], 2, "--model"),
        Case::new(&["--detail", "200"], 2, "--detail"),
        Case::new(&["--mistake", "inverted"], 2, "--mistake"),
        Case::new(&["--model", "bunny", "--scene", "s.json"], 2, "cannot be used with")
            .with_file("s.json", &scene),
        Case::new(
            &["--scene", "s.json"],
            2,
            "meshes[0]: cannot read model ./missing.obj: no such file",
        )
        .with_file("s.json", &scene_with_obj("missing.obj")),
        Case::new(
            &["--scene", "s.json"],
            2,
            "meshes[0]: ./bad.obj: line 3: position: \"x\" is not a number",
        )
        .with_file("s.json", &scene_with_obj("bad.obj"))
        .with_file("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 x 0\nf 1 2 3\n"),
        Case::new(&["--scene", "s.json"], 2, "./empty.obj: no faces: not a mesh")
            .with_file("s.json", &scene_with_obj("empty.obj"))
            .with_file("empty.obj", "# nothing\n"),
        Case::new(
            &["--scene", "s.json"],
            2,
            "meshes[0] is textured, which stage13_meshes cannot shade (textured surfaces arrive in stage15_textures)",
        )
        .with_file(
            "s.json",
            &edited(&scene, |s| {
                s["meshes"][0]["material"] = json!({"type": "textured", "texture": 0});
                s["textures"] = json!([{"type": "test_card"}]);
            }),
        ),
    ]);
    check_failures(BINARY, &cases);
}

#[test]
fn the_described_scene_renders_the_same_image() {
    check_describe_round_trip(BINARY, &["--samples", "1"]);
}

#[cfg(target_os = "linux")]
#[test]
fn memory_that_runs_out_is_one_line_and_exit_code_1() {
    // The teapot cut into a million triangles, in 100 MB of address space.
    let folder = tempfile::tempdir().expect("folder");
    let script = format!(
        "ulimit -v 100000 && exec {BINARY} --model teapot --detail 128 --width 8 --height 8 --samples 1 -o big.png"
    );
    let output = std::process::Command::new("sh")
        .args(["-c", &script])
        .current_dir(folder.path())
        .output()
        .expect("sh runs");
    let err = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("error: not enough memory (the system refused "),
        "{err}"
    );
    assert!(!folder.path().join("big.png").exists());
}
