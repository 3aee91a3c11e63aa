//! The `stage6_refraction` binary as a user runs it.

use course_tests::cli::{
    Case, check_default_run, check_describe_round_trip, check_failures,
    common_cases, describe,
};

const BINARY: &str = env!("CARGO_BIN_EXE_stage6_refraction");

#[test]
fn the_default_run_writes_the_chapter_figure() {
    check_default_run(BINARY, "stage6_refraction");
}

#[test]
fn bad_invocations_fail_with_one_line_and_write_nothing() {
    let scene = describe(BINARY);
    let mut cases = common_cases(&scene);

    cases.push(Case::new(&["--epsilon", "-0.1"], 2, "--epsilon"));
    cases.push(Case::new(&["--epsilon", "NaN"], 2, "--epsilon"));
    check_failures(BINARY, &cases);
}

#[test]
fn the_described_scene_renders_the_same_image() {
    check_describe_round_trip(BINARY, &[]);
}

#[test]
fn full_streams_closed_pipes_and_system_limits_are_met_without_a_panic() {
    course_tests::cli::check_environment(BINARY);
}
