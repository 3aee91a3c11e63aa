//! The `stage10_area_light` binary as a user runs it.

use course_tests::cli::{
    Case, check_describe_round_trip, check_failures, common_cases, describe,
    edited, run_in,
};

const BINARY: &str = env!("CARGO_BIN_EXE_stage10_area_light");

fn args(list: &[&str]) -> Vec<String> {
    list.iter().map(|a| a.to_string()).collect()
}

#[test]
fn the_scene_says_its_lamp_and_the_option_changes_it() {
    let scene = describe(BINARY);
    assert!(scene.contains("\"radius\": 8.0\n  },"), "{scene}");
    let folder = tempfile::tempdir().expect("folder");
    let point = run_in(
        BINARY,
        folder.path(),
        &args(&["--describe", "--lamp-radius", "0"]),
    );
    let point = String::from_utf8_lossy(&point.stdout);
    let light = &point[point.find("\"light\"").expect("a light")..];
    assert!(
        !light[..light.find('}').expect("}")].contains("radius"),
        "{point}"
    );
}

#[test]
fn a_small_run_writes_its_image() {
    let folder = tempfile::tempdir().expect("folder");
    for extra in [&[][..], &["--by-chance"], &["--mistake", "counted-twice"]] {
        let mut run = args(&["--width", "12", "--height", "10", "--samples", "2"]);
        run.extend(args(extra));
        let output = run_in(BINARY, folder.path(), &run);
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
    }
}

#[test]
fn bad_invocations_fail_with_one_line_and_write_nothing() {
    let scene = describe(BINARY);
    let with_lens = edited(&scene, |j| j["camera"]["aperture_radius"] = 1.0.into());
    let negative = edited(&scene, |j| j["light"]["radius"] = (-2.0).into());
    let too_small = edited(&scene, |j| j["light"]["radius"] = 1e-30.into());
    let mut cases = common_cases(&scene);
    cases.extend([
        Case::new(&["--lamp-radius", "-1"], 2, "--lamp-radius"),
        Case::new(&["--lamp-radius", "inf"], 2, "--lamp-radius"),
        Case::new(&["--lamp-radius", "big"], 2, "--lamp-radius"),
        Case::new(
            &["--lamp-radius", "2", "--scene", "s.json"],
            2,
            "cannot be used with",
        )
        .with_file("s.json", &scene),
        Case::new(
            &["--by-chance", "--mistake", "counted-twice"],
            2,
            "cannot be used with",
        ),
        Case::new(&["--mistake", "dim"], 2, "--mistake"),
        Case::new(&["--filter", "tent"], 2, "--filter"),
        Case::new(
            &["--scene", "s.json"],
            2,
            "thin lenses arrive in stage11_depth_of_field",
        )
        .with_file("s.json", &with_lens),
        Case::new(
            &["--scene", "s.json"],
            2,
            "light.radius must be from 0 to 1e6",
        )
        .with_file("s.json", &negative),
        Case::new(&["--scene", "s.json"], 2, "the lamp's radiance")
            .with_file("s.json", &too_small),
    ]);
    check_failures(BINARY, &cases);
}

#[test]
fn the_described_scene_renders_the_same_image() {
    check_describe_round_trip(BINARY, &["--samples", "2"]);
}
