//! The `stage1_light` binary as a user runs it.

use course_tests::cli::{
    Case, check_default_run, check_describe_round_trip, check_failures,
    common_cases, describe, unshadable,
};
use serde_json::json;

const BINARY: &str = env!("CARGO_BIN_EXE_stage1_light");

#[test]
fn the_default_run_writes_the_chapter_figure() {
    check_default_run(BINARY, "stage1_light");
}

#[test]
fn bad_invocations_fail_with_one_line_and_write_nothing() {
    let scene = describe(BINARY);
    let mut cases = common_cases(&scene);
    cases.push(unshadable(&scene, json!({ "type": "mirror" })));
    cases.push(unshadable(&scene, json!({ "type": "glass", "ior": 1.5 })));
    cases.push(Case::new(&["--flat=yes"], 2, "--flat"));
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

/// Long enough to write (a 4096 x 4096 BMP) for a signal to arrive before the
/// rename.
const BIG: &[&str] = &["--flat", "--width", "4096", "--height", "4096"];

#[test]
fn ctrl_c_while_the_file_is_written_keeps_the_old_one() {
    course_tests::cli::signals::interrupt_while_writing(BINARY, BIG, "bmp", "-INT");
}

#[test]
fn sigterm_while_the_file_is_written_keeps_the_old_one() {
    course_tests::cli::signals::interrupt_while_writing(
        BINARY, BIG, "bmp", "-TERM",
    );
}

#[test]
fn sighup_while_the_file_is_written_keeps_the_old_one() {
    course_tests::cli::signals::interrupt_while_writing(BINARY, BIG, "bmp", "-HUP");
}

#[test]
fn a_file_of_another_user_in_a_sticky_folder_is_refused_before_rendering() {
    course_tests::cli::environment::check_sticky_folder(BINARY);
}
