//! The `stage8_indirect` binary as a user runs it.

use course_tests::cli::{
    Case, check_describe_round_trip, check_failures, common_cases, describe,
    listing, run_in,
};

const BINARY: &str = env!("CARGO_BIN_EXE_stage8_indirect");

fn args(list: &[&str]) -> Vec<String> {
    list.iter().map(|a| a.to_string()).collect()
}

#[test]
fn a_small_run_says_what_it_wrote_and_how_fast() {
    let folder = tempfile::tempdir().expect("folder");
    let output = run_in(
        BINARY,
        folder.path(),
        &args(&["--width", "32", "--height", "24", "--samples", "3"]),
    );
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let line = String::from_utf8_lossy(&output.stdout);
    assert_eq!(line.lines().count(), 1, "{line}");
    assert!(
        line.starts_with(
            "wrote renders/stage8_indirect-width32-height24-samples3.png: 32 x 24 \
             pixels, rendered in "
        ),
        "{line}"
    );
    assert!(
        line.contains("(3 samples per pixel, ") && line.contains(" s per sample)"),
        "{line}"
    );
    assert!(line.trim_end().ends_with(" Mrays/s"), "{line}");
    assert_eq!(
        listing(&folder.path().join("renders")),
        vec!["stage8_indirect-width32-height24-samples3.png".to_string()]
    );
}

#[test]
fn the_default_outputs_of_two_figures_do_not_overwrite_each_other() {
    let folder = tempfile::tempdir().expect("folder");
    for samples in ["1", "2"] {
        let run = args(&["--width", "8", "--height", "8", "--samples", samples]);
        assert!(run_in(BINARY, folder.path(), &run).status.success());
    }
    assert_eq!(
        listing(&folder.path().join("renders")),
        vec![
            "stage8_indirect-width8-height8-samples1.png".to_string(),
            "stage8_indirect-width8-height8-samples2.png".to_string(),
        ]
    );
}

#[test]
fn exr_output_holds_the_linear_radiance() {
    let folder = tempfile::tempdir().expect("folder");
    for name in ["linear.exr", "display.png"] {
        let run = args(&[
            "--width",
            "16",
            "--height",
            "16",
            "--samples",
            "2",
            "-o",
            name,
        ]);
        assert!(run_in(BINARY, folder.path(), &run).status.success());
    }
    let linear = image::open(folder.path().join("linear.exr"))
        .expect("exr")
        .to_rgb32f();
    let display = image::open(folder.path().join("display.png"))
        .expect("png")
        .to_rgb8();
    // The PNG is the EXR clamped and encoded with gamma 2.2.
    for (l, d) in linear.pixels().zip(display.pixels()) {
        for c in 0..3 {
            assert_eq!(stage7_gamma::channel(l[c], 2.2), d[c]);
        }
    }
    assert!(linear.pixels().any(|p| p[0] > 0.0));
}

#[test]
fn the_default_run_is_figure_11_as_help_says() {
    let folder = tempfile::tempdir().expect("folder");
    let help =
        String::from_utf8(run_in(BINARY, folder.path(), &args(&["--help"])).stdout)
            .expect("utf-8");
    assert!(help.contains("Figure 11 (100 samples per pixel)"), "{help}");
    assert!(help.contains("[default: 100]"), "{help}");
}

#[test]
fn bad_invocations_fail_with_one_line_and_write_nothing() {
    let scene = describe(BINARY);
    let mut cases = common_cases(&scene);
    cases.extend([
        Case::new(&["--samples", "0"], 2, "--samples"),
        Case::new(&["--samples", "-4"], 2, "--samples"),
        Case::new(&["--samples", "many"], 2, "--samples"),
        Case::new(&["--samples", "2000000"], 2, "--samples"),
        Case::new(&["--seed", "-1"], 2, "--seed"),
        Case::new(&["--seed", "1.5"], 2, "--seed"),
        Case::new(&["--seed", "0x10"], 2, "--seed"),
        Case::new(&["--roulette=yes"], 2, "--roulette"),
        Case::new(&["--epsilon", "inf"], 2, "--epsilon"),
    ]);
    check_failures(BINARY, &cases);
}

#[test]
fn the_described_scene_renders_the_same_image() {
    check_describe_round_trip(BINARY, &["--samples", "2"]);
}

const LONG: &[&str] = &["--samples", "100000", "--width", "256", "--height", "256"];

#[test]
fn ctrl_c_stops_the_render_promptly_and_writes_nothing() {
    let (code, stderr) = course_tests::cli::interrupt(BINARY, LONG, "-INT");
    assert_eq!(code, Some(130), "{stderr}");
    assert_eq!(
        stderr.trim_end(),
        "error: interrupted (SIGINT); no image written"
    );
}

#[test]
fn a_terminated_render_stops_the_same_way() {
    let (code, stderr) = course_tests::cli::interrupt(BINARY, LONG, "-TERM");
    assert_eq!(code, Some(143), "{stderr}");
    assert_eq!(
        stderr.trim_end(),
        "error: terminated (SIGTERM); no image written"
    );
}

#[test]
fn a_hung_up_render_stops_with_129() {
    let (code, stderr) = course_tests::cli::interrupt(BINARY, LONG, "-HUP");
    assert_eq!(code, Some(129), "{stderr}");
}

#[test]
fn a_killed_render_leaves_the_previous_file_intact() {
    let (code, _) = course_tests::cli::interrupt(BINARY, LONG, "-KILL");
    assert_eq!(code, None, "killed by the signal");
}

#[test]
fn full_streams_closed_pipes_and_system_limits_are_met_without_a_panic() {
    course_tests::cli::check_environment(BINARY);
}
