//! The Monte Carlo estimator against answers known in closed form.
//!
//! Inside a closed diffuse sphere of radius R and albedo a, lit by a point light of
//! power I, the light that has bounced at least once is spread evenly: between two
//! points of a sphere, `cos * cos / d^2 = 1 / (4 R^2)`, so each bounce sends to
//! every point the irradiance `a^k I / (4 pi R^2)`. The radiance of a point P seen
//! from inside is therefore
//!
//! `L(P) = (a / pi) (E(P) + I / (4 pi R^2) (a + a^2 + ... + a^D))`
//!
//! for D bounces, where E(P) is the direct irradiance at P. With the light at the
//! centre, `E = I / (4 pi R^2)` everywhere, which is the check of the course's
//! design notes. Each test compares the image with L within a tolerance derived
//! from the image itself: five standard errors of the mean, the spread of the
//! pixels over the square root of their number, plus the rounding of 32-bit pixels.

use std::f64::consts::PI;

use std::ops::Range;

use common::{Camera, DVec3, Image, Material, PointLight, Sphere};
use course_tests::render_scene;
use stage2_spheres::Scene;
use stage8_indirect::Stage8;

const RADIUS: f64 = 10.0;
const ALBEDO: f64 = 0.5;
const POWER: f64 = 4000.0;
const SIZE: u32 = 16;

fn closed_sphere(light: DVec3, bounces: u32) -> Scene {
    let inside = common::Scene {
        camera: Camera {
            position: DVec3::new(0.0, 0.0, 5.0),
            look_at: DVec3::new(0.0, 0.0, -1.0),
            up: DVec3::Y,
            fov_degrees: 60.0,
            ..Camera::course()
        },
        light: PointLight::new(light, POWER),
        spheres: vec![Sphere::new(
            "inside",
            DVec3::ZERO,
            RADIUS,
            Material::Diffuse {
                albedo: DVec3::splat(ALBEDO),
            },
        )]
        .into(),
        bounces,
        gamma: 1.0,
    };
    Scene::from(inside)
}

/// The closed form above, at the point the camera sees through pixel (x, y).
fn expected(scene: &Scene, x: u32, y: u32) -> f64 {
    let ray = scene.camera.rays(SIZE, SIZE).through_pixel(x, y);
    let point = scene
        .hit(&ray)
        .expect("inside a closed sphere every ray hits")
        .point;
    let to_light = scene.light.position - point;
    let inward = -point / RADIUS;
    let direct = POWER * to_light.normalize().dot(inward)
        / (4.0 * PI * to_light.length_squared());
    let bounced: f64 = (1..=scene.bounces)
        .map(|k| libm::pow(ALBEDO, f64::from(k)))
        .sum();
    ALBEDO / PI * (direct + POWER / (4.0 * PI * RADIUS * RADIUS) * bounced)
}

/// The mean difference between the image (its red channel) and the closed form over
/// the pixels of columns `xs` and rows `ys`, and its standard error.
fn residual_over(
    image: &Image,
    scene: &Scene,
    xs: Range<u32>,
    ys: Range<u32>,
) -> (f64, f64) {
    let residuals: Vec<f64> = ys
        .flat_map(|y| xs.clone().map(move |x| (x, y)))
        .map(|(x, y)| image.get(x, y).x - expected(scene, x, y))
        .collect();
    let n = residuals.len() as f64;
    let mean = residuals.iter().sum::<f64>() / n;
    let variance = residuals
        .iter()
        .map(|r| (r - mean) * (r - mean))
        .sum::<f64>()
        / (n - 1.0);
    (mean, (variance / n).sqrt())
}

fn residual(image: &Image, scene: &Scene) -> (f64, f64) {
    residual_over(image, scene, 0..SIZE, 0..SIZE)
}

/// Renders the closed sphere and checks the image against the closed form, over the
/// whole image and over each quarter of it (a wrong distribution of directions
/// makes some regions too bright and others too dark, which the whole-image mean
/// would average away). Returns the standard error of the whole image's mean.
fn check(light: DVec3, bounces: u32, samples: u32) -> f64 {
    let scene = closed_sphere(light, bounces);
    let stage = Stage8 {
        samples,
        ..Stage8::default()
    };
    let packed = stage8_indirect::PackedScene::new(scene.clone());
    let image = render_scene(&stage, &packed, SIZE, SIZE, 2);
    let level = expected(&scene, SIZE / 2, SIZE / 2);
    let (all, low, high) = (0..SIZE, 0..SIZE / 2, SIZE / 2..SIZE);
    let regions = [
        ("image", all.clone(), all),
        ("top left", low.clone(), low.clone()),
        ("top right", high.clone(), low.clone()),
        ("bottom left", low.clone(), high.clone()),
        ("bottom right", high.clone(), high),
    ];
    for (name, xs, ys) in regions {
        let (mean, standard_error) = residual_over(&image, &scene, xs, ys);
        let tolerance = 5.0 * standard_error + 1e-6 * level;
        assert!(
            mean.abs() < tolerance,
            "{bounces} bounces, {samples} samples, {name}: off the closed form by {mean:e} \
             (tolerance {tolerance:e}, level {level})"
        );
    }
    residual(&image, &scene).1
}

#[test]
fn light_at_the_centre_no_bounce() {
    check(DVec3::ZERO, 0, 16);
}

#[test]
fn light_at_the_centre_one_bounce() {
    check(DVec3::ZERO, 1, 16);
}

#[test]
fn light_at_the_centre_five_bounces() {
    check(DVec3::ZERO, 5, 16);
}

#[test]
fn the_closed_form_has_the_terms_it_should() {
    // (a/pi) I/(4 pi R^2) (1 + a + ... + a^D): with a = 1/2, 1, 1.5 and 1.96875
    // times the direct light for D = 0, 1 and 5.
    let direct = ALBEDO / PI * POWER / (4.0 * PI * RADIUS * RADIUS);
    for (bounces, factor) in [(0, 1.0), (1, 1.5), (5, 1.96875)] {
        let value = expected(&closed_sphere(DVec3::ZERO, bounces), 3, 5);
        assert!(
            (value / direct - factor).abs() < 1e-12,
            "{bounces}: {}",
            value / direct
        );
    }
}

#[test]
fn light_off_centre_five_bounces() {
    // Here the direct light varies over the sphere, so every bounce is random and
    // the test has a real spread: it checks that directions are drawn with density
    // cos / pi.
    check(DVec3::new(6.0, 4.0, -3.0), 5, 256);
}

#[test]
fn the_error_falls_as_one_over_the_square_root_of_the_samples() {
    let light = DVec3::new(6.0, 4.0, -3.0);
    let few = check(light, 5, 16);
    let many = check(light, 5, 256);
    // 16 times the samples: a quarter of the error. The spread of 256 pixels is
    // itself known to about 5 %, hence the margin.
    let ratio = few / many;
    assert!(
        (3.4..4.7).contains(&ratio),
        "error ratio {ratio}, expected about 4"
    );
}

#[test]
fn russian_roulette_changes_the_noise_not_the_mean() {
    let scene = closed_sphere(DVec3::new(6.0, 4.0, -3.0), 5);
    let stage = Stage8 {
        samples: 64,
        roulette: true,
        ..Stage8::default()
    };
    let packed = stage8_indirect::PackedScene::new(scene.clone());
    let image = render_scene(&stage, &packed, SIZE, SIZE, 2);
    let (mean, standard_error) = residual(&image, &scene);
    assert!(
        mean.abs() < 5.0 * standard_error + 1e-6,
        "{mean:e} vs {standard_error:e}"
    );
}

#[test]
fn no_pixel_is_nan_or_infinite_at_one_sample_for_any_seed() {
    for seed in [0, 1, 2, 3, 42, u64::MAX] {
        let stage = Stage8 {
            samples: 1,
            seed,
            ..Stage8::default()
        };
        let image = course_tests::render(&stage, 64, 64, 2);
        let bad = image
            .pixels()
            .iter()
            .flatten()
            .filter(|v| !v.is_finite())
            .count();
        assert_eq!(bad, 0, "seed {seed}: {bad} channels not finite");
        assert!(image.mean().x > 0.0);
    }
}

#[test]
fn seeds_change_the_noise_and_the_same_seed_gives_the_same_image() {
    let render = |seed| {
        course_tests::render(
            &Stage8 {
                samples: 2,
                seed,
                ..Stage8::default()
            },
            24,
            24,
            2,
        )
    };
    assert!(render(7) == render(7));
    assert!(render(7) != render(8));
}
