//! The furnace: a glass ball inside a sphere that glows evenly all around it. Glass
//! absorbs nothing and emits nothing, so whatever a ray does in the ball, it ends
//! on the furnace's wall: every pixel must be the wall's radiance, the ball
//! invisible. Following reflection or refraction with the Fresnel probabilities
//! keeps that; following both with the whole weight makes the ball glow. The
//! furnace checks energy, not the Fresnel curve: with the indices swapped the
//! reflectance is wrong but still a probability, and the ball still vanishes.

use common::Image;
use figures::stages;
use stage12_fresnel::FURNACE_RADIANCE;

fn furnace(samples: &str, extra: &[&str]) -> Image {
    let mut arguments = vec![
        "--furnace",
        "--samples",
        samples,
        "--width",
        "48",
        "--height",
        "48",
    ];
    arguments.extend(extra);
    stages::render("stage12_fresnel", &arguments, 2)
        .expect("render")
        .image
}

/// Pixels whose red channel is off the wall's radiance by more than `tolerance`.
fn off(image: &Image, tolerance: f64) -> usize {
    image
        .pixels()
        .iter()
        .filter(|p| (f64::from(p[0]) - FURNACE_RADIANCE).abs() > tolerance)
        .count()
}

#[test]
fn a_glass_ball_vanishes_in_the_furnace() {
    let image = furnace("16", &[]);
    // A path that bounces inside the ball more than 64 times is cut short and
    // brings back nothing: it happens only at grazing angles, with a probability
    // below one in a thousand.
    assert_eq!(off(&image, 1e-6), 0, "pixels that show the ball");
}

#[test]
fn swapped_indices_are_wrong_but_lose_no_light() {
    let image = furnace("16", &["--mistake", "swapped-indices"]);
    assert_eq!(off(&image, 1e-6), 0);
}

#[test]
fn following_both_rays_with_the_whole_weight_makes_the_ball_glow() {
    let image = furnace("1", &["--mistake", "both-unweighted"]);
    let brighter = image
        .pixels()
        .iter()
        .filter(|p| f64::from(p[0]) > 1.5 * FURNACE_RADIANCE)
        .count();
    // The ball covers about a tenth of the image (radius 10 at distance 55, 60
    // degrees).
    assert!(brighter > 150, "only {brighter} pixels glow");
}
