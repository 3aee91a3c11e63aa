//! Each stage's scene, as `--describe` prints it, pinned: a new scene field for a
//! later chapter must leave the JSON of the earlier chapters byte for byte as it
//! was.

use common::scene_file::describe;
use figures::stages::STAGES;

#[test]
fn every_stage_describes_its_scene_as_before() {
    let mut failed = Vec::new();
    for stage in STAGES {
        let json = describe(&stage.scene().expect("scene"));
        let outcome = std::panic::catch_unwind(|| {
            insta::assert_snapshot!(format!("describe_{}", stage.name), json);
        });
        if outcome.is_err() {
            failed.push(stage.name);
        }
    }
    assert!(failed.is_empty(), "changed or missing: {failed:?}");
}
