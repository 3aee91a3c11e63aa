//! A stage refuses a scene it cannot render: a material it does not shade or a
//! feature (a pixel filter, a spherical lamp, a lens) that arrives in a later
//! chapter, with one line naming the field and the chapter where it arrives. The
//! figures go through the same check as the binaries.

use common::scene_file::describe;
use common::{Filter, SceneFile};
use figures::stages::{self, STAGES};

/// A scene for each feature, with the field its refusal names and the stage it
/// arrives in.
fn featured() -> Vec<(SceneFile, &'static str, &'static str)> {
    // Chapter 4's scene, whose spheres are all diffuse, which every stage shades.
    let plain = stages::find("stage4_shadows")
        .expect("stage")
        .scene()
        .expect("scene");
    let mut filtered = plain.clone();
    filtered.filter = Filter::Box { width: 1.0 };
    let mut lamp = plain.clone();
    lamp.light.radius = 2.0;
    let mut lens = plain;
    lens.camera.aperture_radius = 0.5;
    vec![
        (filtered, "filter is box", "stage9_antialiasing"),
        (lamp, "light.radius is 2.0", "stage10_area_light"),
        (
            lens,
            "camera.aperture_radius is 0.5",
            "stage11_depth_of_field",
        ),
    ]
}

#[test]
fn every_stage_refuses_the_features_of_later_chapters_and_renders_its_own() {
    let folder = tempfile::tempdir().expect("folder");
    for (index, (scene, field, arrives)) in featured().into_iter().enumerate() {
        let path = folder.path().join(format!("scene{index}.json"));
        std::fs::write(&path, describe(&scene)).expect("scene file");
        let path = path.to_str().expect("UTF-8 path");
        let first = STAGES
            .iter()
            .position(|stage| stage.name == arrives)
            .expect("the stage exists");
        for (position, stage) in STAGES.iter().enumerate() {
            let arguments = ["--scene", path, "--width", "8", "--height", "8"];
            let outcome = stage.render(&arguments, 1);
            if position < first {
                let why = outcome.expect_err("refused").0;
                assert!(
                    why.contains(field)
                        && why.contains(&format!(
                            "which {} cannot render",
                            stage.name
                        ))
                        && why.ends_with(&format!("arrive in {arrives})")),
                    "{}: {why}",
                    stage.name
                );
                assert!(!why.contains('\n'));
            } else {
                outcome.unwrap_or_else(|e| {
                    panic!("{} refuses {field}: {e}", stage.name)
                });
            }
        }
    }
}
