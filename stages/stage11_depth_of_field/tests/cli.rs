//! The `stage11_depth_of_field` binary as a user runs it.

use course_tests::cli::{
    Case, check_describe_round_trip, check_failures, common_cases, describe,
    edited, run_in,
};

const BINARY: &str = env!("CARGO_BIN_EXE_stage11_depth_of_field");

fn args(list: &[&str]) -> Vec<String> {
    list.iter().map(|a| a.to_string()).collect()
}

#[test]
fn the_scene_says_its_lens_and_the_options_change_it() {
    let scene = describe(BINARY);
    assert!(
        scene.contains("\"aperture_radius\": 2.0,\n    \"focus_distance\": 55.0"),
        "{scene}"
    );
    let folder = tempfile::tempdir().expect("folder");
    let pinhole = run_in(
        BINARY,
        folder.path(),
        &args(&["--describe", "--aperture", "0"]),
    );
    let pinhole = String::from_utf8_lossy(&pinhole.stdout);
    assert!(!pinhole.contains("aperture_radius"), "{pinhole}");
    let far = run_in(
        BINARY,
        folder.path(),
        &args(&["--describe", "--focus", "115"]),
    );
    assert!(
        String::from_utf8_lossy(&far.stdout).contains("\"focus_distance\": 115.0")
    );
}

#[test]
fn bad_invocations_fail_with_one_line_and_write_nothing() {
    let scene = describe(BINARY);
    let negative =
        edited(&scene, |j| j["camera"]["aperture_radius"] = (-1.0).into());
    let no_focus =
        edited(&scene, |j| j["camera"]["focus_distance"] = (-3.0).into());
    let mut cases = common_cases(&scene);
    cases.extend([
        Case::new(&["--aperture", "-1"], 2, "--aperture"),
        Case::new(&["--aperture", "nan"], 2, "--aperture"),
        Case::new(&["--focus", "0"], 2, "--focus"),
        Case::new(&["--focus", "-5"], 2, "--focus"),
        Case::new(&["--focus", "far"], 2, "--focus"),
        Case::new(
            &["--aperture", "1", "--scene", "s.json"],
            2,
            "cannot be used with",
        )
        .with_file("s.json", &scene),
        Case::new(&["--mistake", "blur"], 2, "--mistake"),
        Case::new(
            &["--scene", "s.json"],
            2,
            "camera.aperture_radius must be from 0 to 1e6",
        )
        .with_file("s.json", &negative),
        Case::new(
            &["--scene", "s.json"],
            2,
            "camera.focus_distance must be from 1e-6 to 1e6",
        )
        .with_file("s.json", &no_focus),
    ]);
    check_failures(BINARY, &cases);
}

#[test]
fn the_described_scene_renders_the_same_image() {
    check_describe_round_trip(BINARY, &["--samples", "2"]);
}
