//! The image is a function of the arguments alone: the same pixels on 1, 2 or 3 threads.

use common::Stage;
use course_tests::render;

fn same_on_any_number_of_threads<S: Stage>(stage: &S) {
    // An odd size, so that rows do not split evenly between threads.
    let one = render(stage, 37, 29, 1);
    for threads in [2, 3] {
        let many = render(stage, 37, 29, threads);
        assert!(one == many, "{} differs on {threads} threads", S::NAME);
    }
}

#[test]
fn stage1_light() {
    same_on_any_number_of_threads(&stage1_light::Light::default());
    same_on_any_number_of_threads(&stage1_light::Light { flat: true });
}

#[test]
fn stage2_spheres() {
    same_on_any_number_of_threads(&stage2_spheres::Spheres);
}

#[test]
fn stage3_colors() {
    same_on_any_number_of_threads(&stage3_colors::Colors);
}

#[test]
fn stage4_shadows() {
    same_on_any_number_of_threads(&stage4_shadows::Shadows::default());
    same_on_any_number_of_threads(&stage4_shadows::Shadows { epsilon: 0.0 });
}

#[test]
fn stage5_mirror() {
    same_on_any_number_of_threads(&stage5_mirror::Mirror::default());
}

#[test]
fn stage6_refraction() {
    same_on_any_number_of_threads(&stage6_refraction::Refraction::default());
}

#[test]
fn stage7_gamma() {
    same_on_any_number_of_threads(&stage7_gamma::Gamma::default());
}

#[test]
fn stage8_indirect() {
    let stage = stage8_indirect::Indirect {
        samples: 6,
        ..stage8_indirect::Indirect::default()
    };
    same_on_any_number_of_threads(&stage);
    same_on_any_number_of_threads(&stage8_indirect::Indirect {
        roulette: true,
        ..stage
    });
}
