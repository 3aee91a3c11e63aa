//! Where a stage runs faster code than its chapter shows, the two give the same
//! pixels: every figure of such a stage (8, 14 and 15) is rendered with its fast
//! engine and with `--plain` (the chapter's code, one path at a time), at 64 x 64;
//! Figure 11, chapter 14's bunny and chapter 15's test card at 512 x 512 too.
//! Where the figure job renders a chapter's figures another way (chapters 9 to
//! 13, `figures/src/sooner.rs`), every figure it renders that way is rendered by
//! the stage's own code too, and compared.

use figures::{FIGURES, stages};

fn both_ways(stage: &str, arguments: &[&str]) -> (String, String) {
    let fast = stages::render(stage, arguments, 2).expect("render").hash;
    let mut plain_arguments = arguments.to_vec();
    plain_arguments.push("--plain");
    let plain = stages::render(stage, &plain_arguments, 2)
        .expect("render")
        .hash;
    (fast, plain)
}

#[test]
fn every_figure_of_a_fast_stage_is_the_same_with_the_chapters_code() {
    let mut compared = 0;
    for figure in FIGURES.iter() {
        if !stages::find(figure.stage).expect("stage").fast_engine {
            continue;
        }
        let mut arguments: Vec<&str> =
            figure.arguments.split_whitespace().collect();
        arguments.extend(["--width", "64", "--height", "64"]);
        let (fast, plain) = both_ways(figure.stage, &arguments);
        assert_eq!(fast, plain, "{} at 64 x 64", figure.command());
        compared += 1;
    }
    assert!(compared >= 4, "only {compared} figures compared");
}

#[test]
fn figure_11_is_the_same_with_the_chapters_code_at_full_size() {
    let (fast, plain) = both_ways("stage8_indirect", &["--samples", "100"]);
    assert_eq!(fast, plain);
}

#[test]
fn the_bunny_and_the_test_card_are_the_same_with_the_chapters_code_at_full_size() {
    // Part II's fast engine (Appendix A, part two), on the default figures of
    // chapters 14 and 15; 8 paths per pixel rather than 100, each path being
    // followed alike.
    for stage in ["stage14_bvh", "stage15_textures"] {
        let (fast, plain) = both_ways(stage, &["--samples", "8"]);
        assert_eq!(fast, plain, "{stage} at 512 x 512");
    }
}

#[test]
fn figure_5_is_the_same_from_the_fast_shadow_test() {
    // Chapter 8's fast engine on chapter 4's scene (no bounces, so a diffuse hit
    // gathers its direct light alone, and one sample): its shadow test from the
    // light's end gives chapter 4's shadow rays' picture, Figure 5, at full size.
    let folder = tempfile::tempdir().expect("folder");
    let scene = folder.path().join("chapter4.json");
    let chapter4 = stages::find("stage4_shadows")
        .expect("stage")
        .scene()
        .expect("scene");
    std::fs::write(&scene, common::scene_file::describe(&chapter4))
        .expect("scene file");
    let scene = scene.to_str().expect("UTF-8 path");
    let figure5 = stages::render("stage4_shadows", &[], 2)
        .expect("render")
        .hash;
    let (fast, plain) =
        both_ways("stage8_indirect", &["--samples", "1", "--scene", scene]);
    assert_eq!(fast, figure5, "the fast engine");
    assert_eq!(plain, figure5, "chapter 8's code");
}

/// The figures the figure job renders by a faster way than their stage's own
/// code, rendered at `size` both ways: the number compared.
fn sooner_and_own(size: &str, samples: Option<&str>) -> usize {
    let mut compared = 0;
    for figure in FIGURES.iter() {
        let stage = stages::find(figure.stage).expect("stage");
        let Some(sooner) = stage.sooner else {
            continue;
        };
        let mut arguments: Vec<&str> =
            figure.arguments.split_whitespace().collect();
        if let Some(samples) = samples {
            if arguments.contains(&"--samples") {
                continue; // the figure's own number of paths would be overridden
            }
            arguments.extend(["--samples", samples]);
        }
        arguments.extend(["--width", size, "--height", size]);
        let Some(faster) = sooner(&arguments, 2) else {
            continue;
        };
        let own = stage.render(&arguments, 2).expect("render").hash;
        assert_eq!(
            faster.expect("render").hash,
            own,
            "{} at {size} x {size}",
            figure.command()
        );
        compared += 1;
    }
    compared
}

#[test]
fn every_figure_the_figure_job_renders_sooner_is_the_stages_own() {
    // Chapter 9's four figures, 10's four, 11's three, 12's one and 13's four.
    let compared = sooner_and_own("64", None);
    assert_eq!(compared, 16, "figures compared");
}

#[test]
fn chapters_9_to_12_by_the_fast_engine_are_the_chapters_at_full_size() {
    // Each chapter's own figure at 512 x 512, 4 paths per pixel.
    for name in [
        "stage9_antialiasing",
        "stage10_area_light",
        "stage11_depth_of_field",
        "stage12_fresnel",
    ] {
        let stage = stages::find(name).expect("stage");
        let sooner = stage.sooner.expect("a faster way");
        let arguments = ["--samples", "4"];
        let faster = sooner(&arguments, 2).expect("rendered").expect("render");
        let own = stage.render(&arguments, 2).expect("render");
        assert_eq!(faster.hash, own.hash, "{name} at 512 x 512");
    }
}

#[test]
fn the_teapot_through_the_tree_is_chapter_13s_at_a_larger_size() {
    // Chapter 13's brute force takes a minute a pass at 512 x 512; 160 x 160 at 2
    // paths per pixel gives every ray of the figure's kinds.
    let chapter13 = stages::find("stage13_meshes").expect("stage");
    let sooner = chapter13.sooner.expect("a faster way");
    let arguments = ["--samples", "2", "--width", "160", "--height", "160"];
    let faster = sooner(&arguments, 2).expect("rendered").expect("render");
    let own = chapter13.render(&arguments, 2).expect("render");
    assert_eq!(faster.hash, own.hash);
}

#[test]
fn without_an_offset_the_fast_engines_give_the_chapters_acne() {
    // At --epsilon 0 every ray leaving a surface starts on it, and whether it meets
    // that surface again is decided by rounding: the fast engines must round as
    // the chapters do (their shadow rays are asked from their own end there).
    for stage in ["stage8_indirect", "stage14_bvh", "stage15_textures"] {
        for extra in [&[][..], &["--lamp-radius", "0"][..]] {
            if stage == "stage8_indirect" && !extra.is_empty() {
                continue;
            }
            let mut arguments = vec![
                "--samples",
                "2",
                "--epsilon",
                "0",
                "--width",
                "64",
                "--height",
                "64",
            ];
            arguments.extend(extra);
            let (fast, plain) = both_ways(stage, &arguments);
            assert_eq!(fast, plain, "{stage} {arguments:?}");
        }
    }
}
