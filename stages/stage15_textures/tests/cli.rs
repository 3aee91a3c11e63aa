//! The `stage15_textures` binary as a user runs it: pictures beside the scene file,
//! one-line errors for a picture that is missing or not a PNG.

use course_tests::cli::{
    Case, check_describe_round_trip, check_failures, common_cases, describe,
    edited, run_in,
};
use serde_json::json;

const BINARY: &str = env!("CARGO_BIN_EXE_stage15_textures");

/// The chapter's scene with its texture read from `file`.
fn scene_with_picture(file: &str) -> String {
    edited(&describe(BINARY), |scene| {
        scene["textures"][0] = json!({"type": "image", "file": file});
    })
}

#[test]
fn a_png_beside_the_scene_file_is_the_texture() {
    let folder = tempfile::tempdir().expect("folder");
    let pictures = folder.path().join("scenes");
    std::fs::create_dir_all(&pictures).expect("folder");
    let png = image::RgbImage::from_fn(4, 2, |x, y| {
        image::Rgb([60 * x as u8, 100 * y as u8, 9])
    });
    png.save(pictures.join("small.png")).expect("picture");
    std::fs::write(pictures.join("s.json"), scene_with_picture("small.png"))
        .expect("scene");
    let args: Vec<String> = [
        "--scene",
        "scenes/s.json",
        "--width",
        "16",
        "--height",
        "12",
        "--samples",
        "1",
    ]
    .iter()
    .map(|a| a.to_string())
    .collect();
    let output = run_in(BINARY, folder.path(), &args);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}

#[test]
fn bad_invocations_fail_with_one_line_and_write_nothing() {
    let scene = describe(BINARY);
    assert!(scene.contains("\"type\": \"test_card\""), "{scene}");
    let mut cases = common_cases(&scene);
    cases.extend([
        Case::new(&["--texture", "wood"], 2, "--texture"),
        Case::new(&["--mistake", "sideways"], 2, "--mistake"),
        Case::new(&["--scene", "s.json"], 2, "textures[0]: cannot read picture ./none.png: no such file")
            .with_file("s.json", &scene_with_picture("none.png")),
        Case::new(&["--scene", "s.json"], 2, "textures[0]: ./fake.png: not a PNG picture")
            .with_file("s.json", &scene_with_picture("fake.png"))
            .with_file("fake.png", "not a picture"),
        Case::new(&["--scene", "s.json"], 2, "spheres[0].material.texture must name one of the scene's 1 textures")
            .with_file("s.json", &edited(&scene, |s| s["spheres"][0]["material"]["texture"] = json!(4))),
        Case::new(&["--scene", "s.json"], 2, "meshes[0] is textured, but its model has no texture coordinates")
            .with_file(
                "s.json",
                &edited(&scene, |s| {
                    s["meshes"] = json!([{"model": {"type": "bunny"}, "material": {"type": "textured", "texture": 0}}]);
                }),
            ),
    ]);
    check_failures(BINARY, &cases);
}

#[test]
fn the_described_scene_renders_the_same_image() {
    check_describe_round_trip(BINARY, &["--samples", "1"]);
}
