//! Where a stage runs faster code than its chapter shows, the two give the same
//! pixels: every figure of such a stage (8, 14 and 15) is rendered with its fast
//! engine and with `--plain` (the chapter's code, one path at a time), at 64 x 64;
//! Figure 11, chapter 14's bunny and chapter 15's test card at 512 x 512 too.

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
