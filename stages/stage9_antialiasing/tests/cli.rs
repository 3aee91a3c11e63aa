//! The `stage9_antialiasing` binary as a user runs it.

use course_tests::cli::{
    Case, check_describe_round_trip, check_failures, common_cases, describe,
    edited, run_in,
};

const BINARY: &str = env!("CARGO_BIN_EXE_stage9_antialiasing");

fn args(list: &[&str]) -> Vec<String> {
    list.iter().map(|a| a.to_string()).collect()
}

#[test]
fn a_small_run_says_what_it_wrote_and_how_fast() {
    let folder = tempfile::tempdir().expect("folder");
    let run = args(&["--width", "16", "--height", "12", "--samples", "2"]);
    let output = run_in(BINARY, folder.path(), &run);
    let line = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(
        line.starts_with("wrote renders/stage9_antialiasing-width16-height12-samples2.png: 16 x 12 pixels, rendered in "),
        "{line}"
    );
    assert!(line.contains("(2 samples per pixel, "), "{line}");
}

#[test]
fn the_scene_says_its_filter_and_the_option_changes_it() {
    let scene = describe(BINARY);
    assert!(
        scene.contains(
            "\"filter\": {\n    \"type\": \"gaussian\",\n    \"sigma\": 0.5\n  }"
        ),
        "{scene}"
    );
    let folder = tempfile::tempdir().expect("folder");
    let boxed = run_in(
        BINARY,
        folder.path(),
        &args(&["--describe", "--filter", "box"]),
    );
    let boxed = String::from_utf8_lossy(&boxed.stdout);
    assert!(boxed.contains("\"type\": \"box\""), "{boxed}");
    let centre = run_in(
        BINARY,
        folder.path(),
        &args(&["--describe", "--filter", "centre"]),
    );
    assert!(!String::from_utf8_lossy(&centre.stdout).contains("filter"));
}

#[test]
fn bad_invocations_fail_with_one_line_and_write_nothing() {
    let scene = describe(BINARY);
    let with_lamp = edited(&scene, |j| j["light"]["radius"] = 2.0.into());
    let with_lens = edited(&scene, |j| j["camera"]["aperture_radius"] = 1.0.into());
    let bad_sigma = edited(&scene, |j| j["filter"]["sigma"] = (-1.0).into());
    let mut cases = common_cases(&scene);
    cases.extend([
        Case::new(&["--filter", "tent"], 2, "--filter"),
        Case::new(&["--filter"], 2, "--filter"),
        Case::new(
            &["--filter", "box", "--scene", "s.json"],
            2,
            "cannot be used with",
        )
        .with_file("s.json", &scene),
        Case::new(&["--magnify", "1"], 2, "--magnify"),
        Case::new(&["--magnify", "100"], 2, "--magnify"),
        Case::new(
            &["--magnify", "4", "--magnify-at", "0.5"],
            2,
            "--magnify-at",
        ),
        Case::new(
            &["--magnify", "4", "--magnify-at", "2,0"],
            2,
            "--magnify-at",
        ),
        Case::new(&["--magnify-at", "0.1,0.1"], 2, "--magnify"),
        Case::new(&["--mistake", "jaggies"], 2, "--mistake"),
        Case::new(&["--samples", "0"], 2, "--samples"),
        Case::new(
            &["--scene", "s.json"],
            2,
            "spherical lamps arrive in stage10_area_light",
        )
        .with_file("s.json", &with_lamp),
        Case::new(
            &["--scene", "s.json"],
            2,
            "thin lenses arrive in stage11_depth_of_field",
        )
        .with_file("s.json", &with_lens),
        Case::new(&["--scene", "s.json"], 2, "filter.sigma must be > 0")
            .with_file("s.json", &bad_sigma),
    ]);
    check_failures(BINARY, &cases);
}

#[test]
fn the_described_scene_renders_the_same_image() {
    check_describe_round_trip(BINARY, &["--samples", "2"]);
}
