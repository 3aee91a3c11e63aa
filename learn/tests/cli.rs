//! The command line: hints and solutions, and bad input, which gets one line and exit code 2.

use std::path::Path;
use std::process::Command;

fn learn(args: &[&str]) -> (i32, String, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_learn"))
        .args(args)
        .current_dir(env!("CARGO_TARGET_TMPDIR"))
        .output()
        .expect("learn runs");
    (
        output.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// A folder that is no copy, so that no learner's copy of the repository is picked.
fn nowhere() -> String {
    Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("learn-no-copy")
        .display()
        .to_string()
}

#[test]
fn a_hint_names_the_section_and_says_what_the_function_does() {
    let (code, out, _) = learn(&["hint", "light_visible"]);
    assert_eq!(code, 0);
    assert!(out.starts_with(
        "light_visible: the book's chapter 4, \"Shadows\" (book/src/chapter4-shadows.md), in stages/stage4_shadows/src/shading.rs\n\n    pub fn light_visible(scene: &Scene, hit: &Hit, epsilon: f64) -> bool\n\nWhether the light is in sight"
    ), "{out}");
    assert!(out.ends_with(
        "The reference's version: cargo learn solution light_visible\n"
    ));
}

#[test]
fn a_solution_is_the_reference_function_whole() {
    let (code, out, _) = learn(&["solution", "Sphere::intersect"]);
    assert_eq!(code, 0);
    assert!(out.starts_with("// common/src/sphere.rs, the reference (chapter 1, section \"Where a ray meets a sphere\"):\n/// Distance along the ray"), "{out}");
    assert!(out.contains("\npub fn intersect(&self, ray: &Ray) -> Option<f64> {\n    let oc = ray.origin - self.center;\n"), "{out}");
    assert!(out.ends_with(
        "    (far > 0.0).then_some(far) // inside the sphere, or the sphere is behind the ray\n}\n"
    ));
    let (code, out, _) = learn(&[
        "solution",
        "radiance",
        "--chapter",
        "4",
        "--copy",
        &nowhere(),
    ]);
    assert_eq!(code, 0);
    assert!(
        out.contains("direct_light(scene, &hit, albedo, epsilon)"),
        "{out}"
    );
}

#[test]
fn bad_input_gets_one_line_and_exit_code_2() {
    let taken = Path::new(env!("CARGO_TARGET_TMPDIR")).join("learn-taken");
    std::fs::create_dir_all(&taken).expect("folder");
    std::fs::write(taken.join("mine.txt"), "mine").expect("file");
    let taken = taken.display().to_string();
    let no_copy = nowhere();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["new", "16"],
            "there is no chapter 16 to write: the chapters are 1 to 15",
        ),
        (vec!["new", "0"], "there is no chapter 0"),
        (vec!["new", "x"], "invalid value 'x'"),
        (vec!["new", "2", &taken], "already exists and is not empty"),
        (vec!["check", &no_copy], "there is no copy in"),
        (
            vec!["check", &taken],
            "is not a learner's copy (it has no learn.json)",
        ),
        (vec!["next", &no_copy], "there is no copy in"),
        (
            vec!["hint", "nothing"],
            "no chapter has a function nothing to write",
        ),
        (
            vec!["hint", "radiance", "--copy", &no_copy],
            "several chapters have a function radiance: say which, stage1_light::radiance (chapter 1), stage3_colors::radiance (chapter 3)",
        ),
        (
            vec!["hint", "radiance", "--chapter", "2"],
            "chapter 2 has no function radiance",
        ),
        (
            vec!["solution", "flat", "--apply", "--copy", &taken],
            "is not a learner's copy",
        ),
        (vec!["frobnicate"], "unrecognized subcommand 'frobnicate'"),
        (
            vec!["check", "--size"],
            "a value is required for '--size <SIZE>'",
        ),
    ];
    for (args, says) in cases {
        let (code, out, err) = learn(&args);
        assert_eq!(code, 2, "{args:?}: {out}{err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: one line, not {err}");
        assert!(err.contains(says), "{args:?} should say {says}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn help_lists_the_commands_and_the_exit_codes() {
    let (code, out, _) = learn(&["--help"]);
    assert_eq!(code, 0);
    for words in [
        "new",
        "next",
        "check",
        "hint",
        "solution",
        "list",
        "Exit codes: 0 done",
    ] {
        assert!(out.contains(words), "{words}: {out}");
    }
    let (code, out, _) = learn(&["list", &nowhere()]);
    assert_eq!(code, 2, "{out}");
    let (code, out, _) = learn(&["check", "--help"]);
    assert_eq!(code, 0);
    assert!(out.contains("--size <SIZE>"), "{out}");
}

#[test]
fn a_copy_is_made_with_todo_bodies_and_a_full_folder_is_refused_after() {
    let root = Path::new(env!("CARGO_TARGET_TMPDIR")).join("learn-new-6");
    let _ = std::fs::remove_dir_all(&root);
    let folder = root.display().to_string();
    let (code, out, err) = learn(&["new", "6", &folder]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("Made your copy for chapter 6 (Glass) in learn-new-6. Chapters 1 to 5 are the reference's.\n"), "{out}");
    let refract = std::fs::read_to_string(
        root.join("stages/stage6_refraction/src/refract.rs"),
    )
    .expect("refract.rs");
    assert!(refract.contains("pub fn refract(i: DVec3, n: DVec3, eta: f64) -> Option<DVec3> {\n    // Yours to write: the book's chapter 6, section \"The refracted direction\". Stuck? `cargo learn hint refract`\n    let _ = (i, n, eta); // delete this line when you use them\n    todo!(\"write refract (chapter 6, section \\\"The refracted direction\\\")\")\n}"), "{refract}");
    assert!(!root.join("stages/stage7_gamma").exists());
    assert!(!root.join("stages/stage6_refraction/tests").exists());
    let (code, out, _) = learn(&["list", &folder]);
    assert_eq!(code, 0);
    assert!(
        out.contains(
            "  refract  in stages/stage6_refraction/src/refract.rs  [todo]"
        ),
        "{out}"
    );
    assert!(
        out.contains(
            "  reflect  in stages/stage5_mirror/src/reflect.rs  [written]"
        ),
        "{out}"
    );
    let (code, _, err) = learn(&["new", "6", &folder]);
    assert_eq!(code, 2, "{err}");
    let (code, _, err) = learn(&["check", &folder, "--chapter", "7"]);
    assert_eq!(
        (code, err.trim()),
        (
            2,
            "error: your copy is at chapter 6: `cargo learn next` adds the next one"
        )
    );
    let (code, _, err) =
        learn(&["solution", "channel", "--apply", "--copy", &folder]);
    assert_eq!(code, 2);
    assert!(
        err.contains("channel is in chapter 7, which your copy has not reached"),
        "{err}"
    );
}
