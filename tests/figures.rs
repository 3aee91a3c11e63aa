//! Every figure of the course, rendered small and pinned by a snapshot.
//!
//! A snapshot changes only when the pixels change. When one does, the test writes,
//! beside the snapshot's picture in `tests/snapshots/images/`, a `.changed.png`
//! with the old image, the new one and a map of where they differ, and says how
//! many pixels changed and by how much; `cargo insta review` shows the old and new
//! block colours and accepts or rejects the change. Once a snapshot is accepted,
//! the next run updates its picture. With `CI` set, nothing is written: a changed
//! snapshot, or a picture that does not match its snapshot, fails.

use std::path::{Path, PathBuf};

use course_tests::picture::{change, write_side_by_side};
use figures::FIGURES;

const SIZE: u32 = 64;

/// The snapshot's name for a figure file: `fig04-shadow-acne.png` is
/// `fig04_shadow_acne`, `mistakes/ch2-first-hit.png` is `mistakes_ch2_first_hit`.
fn snapshot_name(file: &str) -> String {
    file.trim_end_matches(".png").replace(['-', '/'], "_")
}

fn images() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("snapshots/images")
}

/// The 8-bit pixels of a committed snapshot picture, if it is there and of the
/// right size.
fn committed(path: &Path) -> Option<Vec<u8>> {
    let picture = image::open(path).ok()?.to_rgb8();
    (picture.dimensions() == (SIZE, SIZE)).then(|| picture.into_raw())
}

#[test]
fn every_figure_matches_its_snapshot() {
    let ci = std::env::var_os("CI")
        .is_some_and(|v| !v.is_empty() && v != "0" && v != "false");
    let only = std::env::var("FIGURES").unwrap_or_default();
    let wanted = |figure: &&figures::Figure| {
        only.is_empty()
            || only.split(',').any(|word| {
                figure.stage.contains(word) || figure.file.contains(word)
            })
    };
    let mut failed = Vec::new();
    let mut checked = 0;
    for figure in FIGURES.iter().filter(wanted) {
        checked += 1;
        let size = SIZE.to_string();
        let mut arguments: Vec<&str> =
            figure.arguments.split_whitespace().collect();
        arguments.extend(["--width", &size, "--height", &size]);
        let rendered =
            figures::stages::render(figure.stage, &arguments, 2).expect("render");
        let display = figures::stages::display(rendered.gamma);
        let text = course_tests::snapshot(
            figure.stage,
            figure.arguments,
            &rendered.image,
            display,
        );
        let new = rendered.image.to_rgb8(display);
        let name = snapshot_name(figure.file);
        let picture = images().join(format!("{name}.png"));
        let old = committed(&picture);
        let accepted = std::panic::catch_unwind(|| {
            insta::assert_snapshot!(name.as_str(), text);
        })
        .is_ok();
        let changed = images().join(format!("{name}.changed.png"));
        match (accepted, old) {
            (true, Some(old)) if old == new => {
                let _ = std::fs::remove_file(&changed);
            }
            (true, _) if ci => failed
                .push(format!("{name}: its picture {picture:?} is out of date")),
            (true, _) => {
                // An accepted snapshot: its picture follows it.
                let png = common::output::Format::Png;
                common::output::write(&picture, &rendered.image, png, display)
                    .expect("snapshot picture");
                let _ = std::fs::remove_file(&changed);
            }
            (false, Some(old)) => {
                let what = change(&old, &new);
                if !ci {
                    write_side_by_side(&changed, SIZE, SIZE, &old, &new)
                        .expect("picture");
                }
                failed.push(format!(
                    "{name}: {what}; old, new and difference in {changed:?}"
                ));
            }
            (false, None) => {
                failed.push(format!("{name}: a new snapshot, with no picture yet"))
            }
        }
    }
    assert!(checked > 0, "no figure's stage or file contains {only:?}");
    assert!(failed.is_empty(), "snapshots:\n{}", failed.join("\n"));
}
