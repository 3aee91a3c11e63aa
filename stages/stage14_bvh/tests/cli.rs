//! The `stage14_bvh` binary as a user runs it.

use course_tests::cli::{
    Case, check_describe_round_trip, check_failures, common_cases, describe,
};

const BINARY: &str = env!("CARGO_BIN_EXE_stage14_bvh");

#[test]
fn the_chapter_shows_the_bunny() {
    assert!(describe(BINARY).contains("\"type\": \"bunny\""));
}

#[test]
fn bad_invocations_fail_with_one_line_and_write_nothing() {
    let scene = describe(BINARY);
    let mut cases = common_cases(&scene);
    cases.extend([
        Case::new(&["--mistake", "median"], 2, "--mistake"),
        Case::new(&["--model", "cube"], 2, "--model"),
    ]);
    check_failures(BINARY, &cases);
}

#[test]
fn the_described_scene_renders_the_same_image() {
    check_describe_round_trip(BINARY, &["--samples", "1"]);
}
