//! The `stage12_fresnel` binary as a user runs it.

use course_tests::cli::{
    Case, check_describe_round_trip, check_failures, common_cases, describe, run_in,
};

const BINARY: &str = env!("CARGO_BIN_EXE_stage12_fresnel");

fn args(list: &[&str]) -> Vec<String> {
    list.iter().map(|a| a.to_string()).collect()
}

#[test]
fn the_furnace_is_a_scene_of_its_own() {
    let folder = tempfile::tempdir().expect("folder");
    let output = run_in(BINARY, folder.path(), &args(&["--describe", "--furnace"]));
    let scene = String::from_utf8_lossy(&output.stdout);
    assert!(scene.contains("\"radius\": 100.0"), "{scene}");
    assert!(scene.contains("\"bounces\": 64"), "{scene}");
}

#[test]
fn bad_invocations_fail_with_one_line_and_write_nothing() {
    let scene = describe(BINARY);
    let mut cases = common_cases(&scene);
    cases.extend([
        Case::new(&["--furnace", "--aperture", "1"], 2, "cannot be used with"),
        Case::new(
            &["--furnace", "--scene", "s.json"],
            2,
            "cannot be used with",
        )
        .with_file("s.json", &scene),
        Case::new(&["--mistake", "schlick"], 2, "--mistake"),
        Case::new(&["--furnace=yes"], 2, "--furnace"),
        Case::new(&["--lamp-radius", "-2"], 2, "--lamp-radius"),
        Case::new(&["--focus", "0"], 2, "--focus"),
    ]);
    check_failures(BINARY, &cases);
}

#[test]
fn the_described_scene_renders_the_same_image() {
    check_describe_round_trip(BINARY, &["--samples", "2"]);
}
