//! Every figure of the course, rendered small and pinned by a snapshot.
//!
//! A snapshot changes only when the pixels change. When one does, `cargo insta review` shows the
//! old and new block colours side by side; the commit that accepts it says why the pixels moved.

use course_tests::snapshot;
use insta::assert_snapshot;

const SIZE: u32 = 64;

#[test]
fn figure_01_flat_disc() {
    let stage = stage1_light::Light { flat: true };
    assert_snapshot!("fig01_flat", snapshot(&stage, "--flat", SIZE, SIZE));
}

#[test]
fn figure_01_light() {
    assert_snapshot!(
        "fig01_light",
        snapshot(&stage1_light::Light::default(), "", SIZE, SIZE)
    );
}

#[test]
fn figure_02_spheres() {
    assert_snapshot!(
        "fig02_spheres",
        snapshot(&stage2_spheres::Spheres, "", SIZE, SIZE)
    );
}

#[test]
fn figure_03_colors() {
    assert_snapshot!(
        "fig03_colors",
        snapshot(&stage3_colors::Colors, "", SIZE, SIZE)
    );
}

#[test]
fn figure_04_shadows_without_offset() {
    let stage = stage4_shadows::Shadows { epsilon: 0.0 };
    assert_snapshot!(
        "fig04_shadow_acne",
        snapshot(&stage, "--epsilon 0", SIZE, SIZE)
    );
}

#[test]
fn figure_05_shadows() {
    assert_snapshot!(
        "fig05_shadows",
        snapshot(&stage4_shadows::Shadows::default(), "", SIZE, SIZE)
    );
}

#[test]
fn figure_06_mirror() {
    assert_snapshot!(
        "fig06_mirror",
        snapshot(&stage5_mirror::Mirror::default(), "", SIZE, SIZE)
    );
}

#[test]
fn figure_07_refraction() {
    let stage = stage6_refraction::Refraction::default();
    assert_snapshot!("fig07_refraction", snapshot(&stage, "", SIZE, SIZE));
}

#[test]
fn figure_08_gamma() {
    assert_snapshot!(
        "fig08_gamma",
        snapshot(&stage7_gamma::Gamma::default(), "", SIZE, SIZE)
    );
}

fn indirect(samples: u32) -> stage8_indirect::Indirect {
    stage8_indirect::Indirect {
        samples,
        ..stage8_indirect::Indirect::default()
    }
}

#[test]
fn figure_09_indirect_1_sample() {
    assert_snapshot!(
        "fig09_indirect_1",
        snapshot(&indirect(1), "--samples 1", SIZE, SIZE)
    );
}

#[test]
fn figure_10_indirect_10_samples() {
    assert_snapshot!(
        "fig10_indirect_10",
        snapshot(&indirect(10), "--samples 10", SIZE, SIZE)
    );
}

#[test]
fn figure_11_indirect_100_samples() {
    assert_snapshot!(
        "fig11_indirect_100",
        snapshot(&indirect(100), "--samples 100", SIZE, SIZE)
    );
}

#[test]
fn figure_12_indirect_1000_samples() {
    let options = "--samples 1000";
    assert_snapshot!(
        "fig12_indirect_1000",
        snapshot(&indirect(1000), options, SIZE, SIZE)
    );
}
