//! The ladder of Part II: each of chapters 9 to 12 adds one feature, and with that
//! feature switched off it renders the chapter before it, bit for bit. That holds
//! because each feature draws its random numbers only when it is on, and the
//! camera's draws come from a stream of their own (`camera_stream`), so the
//! bounces draw the numbers chapter 8 drew.

use common::scene_file::describe;
use common::{Image, SceneFile};
use figures::stages;

/// The image of `stage` with `arguments`, at 48 x 40.
fn image(stage: &str, arguments: &[&str]) -> Image {
    let mut arguments = arguments.to_vec();
    arguments.extend(["--width", "48", "--height", "40"]);
    stages::render(stage, &arguments, 2)
        .unwrap_or_else(|e| panic!("{stage} {arguments:?}: {e}"))
        .image
}

fn assert_same(upper: (&str, &[&str]), lower: (&str, &[&str])) {
    assert!(
        image(upper.0, upper.1) == image(lower.0, lower.1),
        "{} {:?} differs from {} {:?}",
        upper.0,
        upper.1,
        lower.0,
        lower.1
    );
}

const VARIED: &[&str] = &["--samples", "7", "--seed", "3", "--roulette"];

#[test]
fn chapter_9_with_the_centre_filter_is_chapter_8() {
    let centre = ["--filter", "centre", "--samples", "20"];
    assert_same(
        ("stage9_antialiasing", &centre),
        ("stage8_indirect", &["--samples", "20"]),
    );
    let plain = ["--samples", "20", "--plain"];
    assert_same(
        ("stage9_antialiasing", &centre),
        ("stage8_indirect", &plain),
    );
    let varied = [VARIED, &["--filter", "centre", "--epsilon", "0.001"]].concat();
    let chapter8 = [VARIED, &["--epsilon", "0.001"]].concat();
    assert_same(
        ("stage9_antialiasing", &varied),
        ("stage8_indirect", &chapter8),
    );
}

#[test]
fn chapter_10_with_a_point_light_is_chapter_9() {
    assert_same(
        ("stage10_area_light", &["--lamp-radius", "0"]),
        ("stage9_antialiasing", &[]),
    );
    let varied = [VARIED, &["--filter", "box"]].concat();
    let point = [&varied[..], &["--lamp-radius", "0"]].concat();
    assert_same(
        ("stage10_area_light", &point),
        ("stage9_antialiasing", &varied),
    );
}

#[test]
fn chapter_11_with_a_pinhole_is_chapter_10() {
    assert_same(
        ("stage11_depth_of_field", &["--aperture", "0"]),
        ("stage10_area_light", &[]),
    );
    let varied = [VARIED, &["--lamp-radius", "3"]].concat();
    let pinhole = [&varied[..], &["--aperture", "0"]].concat();
    assert_same(
        ("stage11_depth_of_field", &pinhole),
        ("stage10_area_light", &varied),
    );
}

/// Writes `scene` to a file in `folder` and returns its path.
fn scene_file(folder: &tempfile::TempDir, name: &str, scene: &SceneFile) -> String {
    let path = folder.path().join(name);
    std::fs::write(&path, describe(scene)).expect("scene file");
    path.to_str().expect("UTF-8 path").to_string()
}

fn without_glass(scene: SceneFile) -> SceneFile {
    let spheres = Vec::from(scene.spheres)
        .into_iter()
        .filter(|sphere| sphere.name != "glass")
        .collect::<Vec<_>>();
    SceneFile {
        spheres: spheres.into(),
        ..scene
    }
}

fn scene_of(stage: &str) -> SceneFile {
    stages::find(stage).expect("stage").scene().expect("scene")
}

#[test]
fn chapter_12_without_glass_is_chapter_11() {
    let folder = tempfile::tempdir().expect("folder");
    let no_glass = without_glass(scene_of("stage12_fresnel"));
    assert!(no_glass.spheres.len() < scene_of("stage12_fresnel").spheres.len());
    let file = scene_file(&folder, "no-glass.json", &no_glass);
    let arguments = ["--scene", file.as_str(), "--samples", "20"];
    assert_same(
        ("stage12_fresnel", &arguments),
        ("stage11_depth_of_field", &arguments),
    );
    // With glass, the two differ: glass now reflects.
    assert!(
        image("stage12_fresnel", &["--samples", "4"])
            != image("stage11_depth_of_field", &["--samples", "4"])
    );
}

#[test]
fn chapter_12_with_every_feature_off_is_chapter_8() {
    // Chapter 8's scene without its glass: a point light, the pixel's centre, a
    // pinhole.
    let folder = tempfile::tempdir().expect("folder");
    let file = scene_file(
        &folder,
        "chapter8.json",
        &without_glass(scene_of("stage8_indirect")),
    );
    let arguments = [VARIED, &["--scene", file.as_str()]].concat();
    for stage in [
        "stage9_antialiasing",
        "stage10_area_light",
        "stage11_depth_of_field",
        "stage12_fresnel",
    ] {
        assert_same((stage, &arguments), ("stage8_indirect", &arguments));
    }
}
