//! Every figure of the course, rendered small and pinned by a snapshot.
//!
//! A snapshot changes only when the pixels change. When one does, `cargo insta review` shows the
//! old and new block colours side by side; the commit that accepts it says why the pixels moved.

use figures::FIGURES;

/// The snapshot's name for a figure file: `fig04-shadow-acne.png` is `fig04_shadow_acne`,
/// `mistakes/ch2-first-hit.png` is `mistakes_ch2_first_hit`.
fn snapshot_name(file: &str) -> String {
    file.trim_end_matches(".png").replace(['-', '/'], "_")
}

#[test]
fn every_figure_matches_its_snapshot() {
    let mut failed = Vec::new();
    for figure in FIGURES {
        let mut arguments: Vec<&str> = figure.arguments.split_whitespace().collect();
        arguments.extend(["--width", "64", "--height", "64"]);
        let rendered = figures::stages::render(figure.stage, &arguments, 2).expect("render");
        let text = course_tests::snapshot(
            figure.stage,
            figure.arguments,
            &rendered.image,
            rendered.gamma,
        );
        let name = snapshot_name(figure.file);
        let outcome = std::panic::catch_unwind(|| {
            insta::assert_snapshot!(name.as_str(), text);
        });
        if outcome.is_err() {
            failed.push(name);
        }
    }
    assert!(
        failed.is_empty(),
        "changed or missing snapshots: {failed:?}"
    );
}
