//! Chapter 10's lamp against answers known in closed form, and its two estimators
//! against each other.
//!
//! A lamp of radius r and power P at the centre of a closed diffuse sphere of
//! radius R and albedo a. The lamp's surface has the radiance `L = P / (4 pi^2
//! r^2)`. From a point of the wall, the lamp fills a cone of half-angle
//! `theta_max`, `sin(theta_max) = r / R`, around the normal, so the wall receives
//! the irradiance `pi L sin^2(theta_max) = P / (4 pi R^2)`, as from a point light.
//! The light the wall sends back is spread evenly (by symmetry), and of the light
//! leaving a point of the wall, the fraction `sin^2(theta_max) = r^2 / R^2` (its
//! cosine- weighted share of directions) falls on the lamp, which is black and
//! keeps it; the rest reaches the wall. So each bounce multiplies by `a (1 - r^2 /
//! R^2)`, and a point of the wall seen from inside, with D bounces, has the
//! radiance
//!
//! `L_wall = (a / pi) P / (4 pi R^2) (1 + q + q^2 + ... + q^D)`, with `q = a (1 -
//! r^2 / R^2)`.
//!
//! A camera ray that meets the lamp sees `L` itself.

use std::f64::consts::PI;
use std::ops::Range;

use common::random::PixelRng;
use common::{Camera, DVec3, Hit, Material, PointLight, Scene, Sphere};
use course_tests::render_scene;
use stage9_antialiasing::Stage9;
use stage10_area_light::{Lamp, Stage10, direct_from_lamp};

const RADIUS: f64 = 10.0;
const ALBEDO: f64 = 0.5;
const POWER: f64 = 4000.0;
const SIZE: u32 = 16;

fn closed_sphere(
    lamp_at: DVec3,
    lamp_radius: f64,
    bounces: u32,
) -> stage9_antialiasing::Scene {
    let camera = Camera {
        position: DVec3::new(0.0, 0.0, 7.0),
        look_at: DVec3::new(0.0, 0.0, -1.0),
        ..Camera::course()
    };
    let lamp = PointLight {
        position: lamp_at,
        power: POWER,
        radius: lamp_radius,
    };
    let wall = Sphere::new(
        "inside",
        DVec3::ZERO,
        RADIUS,
        Material::Diffuse {
            albedo: DVec3::splat(ALBEDO),
        },
    );
    let mut scene = Scene::new(camera, lamp, vec![wall]);
    scene.bounces = bounces;
    stage9_antialiasing::Scene {
        earlier: scene.into(),
        filter: common::Filter::Centre,
    }
}

fn stage(samples: u32, by_chance: bool) -> Stage10 {
    let mut paths = Stage9::default().paths;
    paths.samples = samples;
    Stage10 {
        paths,
        by_chance,
        ..Stage10::default()
    }
}

/// The closed form above.
fn wall_radiance(lamp_radius: f64, bounces: u32) -> f64 {
    let q = ALBEDO * (1.0 - lamp_radius * lamp_radius / (RADIUS * RADIUS));
    let series: f64 = (0..=bounces).map(|k| libm::pow(q, f64::from(k))).sum();
    ALBEDO / PI * POWER / (4.0 * PI * RADIUS * RADIUS) * series
}

fn lamp_radiance(lamp_radius: f64) -> f64 {
    POWER / (4.0 * PI * PI * lamp_radius * lamp_radius)
}

/// Whether the camera ray through the centre of pixel (x, y) meets the lamp.
fn sees_the_lamp(scene: &Scene, x: u32, y: u32) -> bool {
    let ray = scene.camera.rays(SIZE, SIZE).through_pixel(x, y);
    Lamp::of(&scene.light)
        .expect("a lamp")
        .met_first(&ray, scene.hit(&ray).map(|hit| hit.t))
}

/// The mean of `value(x, y)` over the pixels of columns `xs` and rows `ys` that
/// `keep`, and its standard error.
fn mean_over(
    xs: Range<u32>,
    ys: Range<u32>,
    keep: impl Fn(u32, u32) -> bool,
    value: impl Fn(u32, u32) -> f64,
) -> (f64, f64, usize) {
    let values: Vec<f64> = ys
        .flat_map(|y| xs.clone().map(move |x| (x, y)))
        .filter(|&(x, y)| keep(x, y))
        .map(|(x, y)| value(x, y))
        .collect();
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let variance =
        values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1.0);
    (mean, (variance / n).sqrt(), values.len())
}

/// Renders the closed sphere with the lamp at its centre and checks the closed form:
/// with the camera facing the lamp (`facing`), part of the image sees it; else the
/// camera looks at the wall, away from the lamp, and all of it sees the wall.
fn check_closed_form(
    lamp_radius: f64,
    bounces: u32,
    by_chance: bool,
    samples: u32,
    facing: bool,
) {
    let mut scene = closed_sphere(DVec3::ZERO, lamp_radius, bounces);
    if !facing {
        scene.camera.look_at = scene.camera.position + DVec3::X;
    }
    let image = render_scene(&stage(samples, by_chance), &scene, SIZE, SIZE, 2);
    let (lamp, wall) = (
        lamp_radiance(lamp_radius),
        wall_radiance(lamp_radius, bounces),
    );
    let how =
        format!("r = {lamp_radius}, {bounces} bounces, by chance {by_chance}");
    // Pixels whose rays all meet the lamp see its radiance exactly.
    let mut lamp_pixels = 0;
    for y in 0..SIZE {
        for x in 0..SIZE {
            if sees_the_lamp(&scene, x, y) {
                lamp_pixels += 1;
                let value = image.get(x, y).x;
                assert!(
                    (value - lamp).abs() < 1e-6 * lamp,
                    "{how}: lamp pixel {value} vs {lamp}"
                );
            }
        }
    }
    if facing {
        assert!(
            lamp_pixels > 10,
            "{how}: only {lamp_pixels} pixels see the lamp"
        );
    } else {
        assert_eq!(lamp_pixels, 0, "{how}: the camera looks away from the lamp");
    }
    let all = 0..SIZE;
    let (low, high) = (0..SIZE / 2, SIZE / 2..SIZE);
    for (name, xs, ys) in [
        ("image", all.clone(), all),
        ("top left", low.clone(), low.clone()),
        ("top right", high.clone(), low.clone()),
        ("bottom left", low.clone(), high.clone()),
        ("bottom right", high.clone(), high),
    ] {
        let (mean, standard_error, n) = mean_over(
            xs,
            ys,
            |x, y| !sees_the_lamp(&scene, x, y),
            |x, y| image.get(x, y).x - wall,
        );
        let tolerance = 5.0 * standard_error + 1e-6 * wall;
        if std::env::var_os("SHOW_NUMBERS").is_some() && name == "image" {
            eprintln!(
                "{how}: closed form {wall:.6}, estimate {:.6} +- {standard_error:.6} ({n} pixels)",
                wall + mean
            );
        }
        assert!(
            mean.abs() < tolerance,
            "{how}, {name} ({n} pixels): off the closed form {wall} by {mean:e} (tolerance {tolerance:e})"
        );
    }
}

#[test]
fn the_closed_form_has_the_terms_it_should() {
    // No lamp to block the light: the point light's series 1 + a + ... + a^D of
    // chapter 8.
    let direct = ALBEDO / PI * POWER / (4.0 * PI * RADIUS * RADIUS);
    assert!((wall_radiance(0.0, 5) / direct - 1.96875).abs() < 1e-12);
    // r = 5: each bounce keeps a (1 - 1/4) = 3/8; two bounces give 1 + 3/8 + 9/64.
    assert!(
        (wall_radiance(5.0, 2) / direct - (1.0 + 0.375 + 0.140625)).abs() < 1e-12
    );
}

#[test]
fn a_lamp_at_the_centre_gives_the_closed_form_with_shadow_rays() {
    check_closed_form(2.0, 0, false, 16, true);
    check_closed_form(2.0, 1, false, 32, true);
    check_closed_form(4.0, 5, false, 64, true);
    check_closed_form(4.0, 5, false, 64, false);
}

#[test]
fn a_lamp_at_the_centre_gives_the_closed_form_found_by_chance() {
    check_closed_form(2.0, 0, true, 256, true);
    check_closed_form(4.0, 5, true, 256, false);
}

#[test]
fn shadow_rays_and_chance_agree_with_the_lamp_off_centre() {
    // No closed form here: the two estimators must agree with each other, over the
    // image and over each quarter, within five standard errors of their difference.
    let scene = closed_sphere(DVec3::new(3.0, 2.0, -4.0), 2.5, 5);
    let sampled = render_scene(&stage(64, false), &scene, SIZE, SIZE, 2);
    let by_chance = render_scene(&stage(512, true), &scene, SIZE, SIZE, 2);
    let all = 0..SIZE;
    let (low, high) = (0..SIZE / 2, SIZE / 2..SIZE);
    for (name, xs, ys) in [
        ("image", all.clone(), all),
        ("top left", low.clone(), low.clone()),
        ("top right", high.clone(), low.clone()),
        ("bottom left", low.clone(), high.clone()),
        ("bottom right", high.clone(), high),
    ] {
        let (mean, standard_error, _) = mean_over(
            xs,
            ys,
            |_, _| true,
            |x, y| sampled.get(x, y).x - by_chance.get(x, y).x,
        );
        assert!(
            mean.abs() < 5.0 * standard_error + 1e-9,
            "{name}: differ by {mean:e} (standard error {standard_error:e})"
        );
    }
}

#[test]
fn counting_the_lamp_twice_fails_the_closed_form_by_what_it_adds() {
    // The mistake: a diffuse bounce that meets the lamp adds its radiance too. From
    // a point of the wall with a bounce left, the bounce meets the lamp with the
    // probability r^2 / R^2 and then adds a L, on average a L r^2 / R^2 = (a / pi)
    // P / (4 pi R^2): the direct light again. With one bounce, the wall is (2 + q)
    // / (1 + q) times as bright as it should be.
    let (radius, bounces) = (4.0, 1);
    let scene = closed_sphere(DVec3::ZERO, radius, bounces);
    let mut wrong = stage(256, false);
    wrong.mistake = Some(stage10_area_light::Mistake::CountedTwice);
    let image = render_scene(&wrong, &scene, SIZE, SIZE, 2);
    let q = ALBEDO * (1.0 - radius * radius / (RADIUS * RADIUS));
    let right = wall_radiance(radius, bounces);
    let expected = right * (2.0 + q) / (1.0 + q);
    let (mean, standard_error, _) = mean_over(
        0..SIZE,
        0..SIZE,
        |x, y| !sees_the_lamp(&scene, x, y),
        |x, y| image.get(x, y).x,
    );
    assert!(
        (mean - expected).abs() < 5.0 * standard_error,
        "{mean} vs {expected} (standard error {standard_error})"
    );
    assert!(
        (mean - right).abs() > 20.0 * standard_error,
        "{mean} vs {right} (standard error {standard_error})"
    );
}

/// A hit on a surface of normal `normal` at `point`, facing the lamp.
fn hit_at<'a>(point: DVec3, normal: DVec3, material: &'a Material) -> Hit<'a> {
    Hit {
        t: 1.0,
        point,
        normal,
        outside: true,
        material,
        name: "test",
        index: 0,
    }
}

fn empty_scene(lamp: PointLight) -> stage9_antialiasing::Scene {
    stage9_antialiasing::Scene {
        earlier: Scene::new(Camera::course(), lamp, Vec::new()).into(),
        filter: common::Filter::Centre,
    }
}

#[test]
fn a_lamp_in_full_view_lights_a_point_as_a_point_light_would() {
    // The irradiance from a ball of even radiance, entirely above the horizon, is
    // that of a point light of the same power at its centre: P cos(alpha) / (4 pi
    // d^2).
    let white = Material::Diffuse { albedo: DVec3::ONE };
    for (radius, alpha) in [(3.0f64, 0.0f64), (3.0, 40.0), (1.0, 70.0)] {
        let lamp = PointLight {
            position: DVec3::new(0.0, 10.0, 0.0),
            power: 1000.0,
            radius,
        };
        let scene = empty_scene(lamp);
        let (sin, cos) = libm::sincos(alpha.to_radians());
        let normal = DVec3::new(sin, cos, 0.0);
        let hit = hit_at(DVec3::ZERO, normal, &white);
        let expected = 1.0 / PI * 1000.0 * cos / (4.0 * PI * 100.0);
        let ball = Lamp::of(&lamp).expect("a lamp");
        let mut rng = PixelRng::new(1, 2, 3, 4);
        let n = 100_000;
        let values: Vec<f64> = (0..n)
            .map(|_| {
                direct_from_lamp(&scene, &hit, DVec3::ONE, &ball, 1e-4, &mut rng)
                    .expect("outside the lamp")
                    .x
            })
            .collect();
        let mean = values.iter().sum::<f64>() / f64::from(n);
        let spread = values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>()
            / f64::from(n);
        let standard_error = (spread / f64::from(n)).sqrt();
        assert!(
            (mean - expected).abs() < 5.0 * standard_error + 1e-12 * expected,
            "r = {radius}, alpha = {alpha}: {mean} vs {expected} (standard error {standard_error})"
        );
    }
}

#[test]
fn a_tiny_lamp_far_away_is_the_point_light_to_rounding() {
    // r / d = 1e-9: the cone's size is computed without cancellation, so each
    // sample is the point light's value, P cos / (4 pi^2 d^2) times the albedo, to
    // rounding. (The lamp is straight above the point, so that the direction's
    // spread of 1e-9 changes the cosine only by 1e-18.)
    let white = Material::Diffuse { albedo: DVec3::ONE };
    let lamp = PointLight {
        position: DVec3::new(0.0, 50.0, 0.0),
        power: 1.5e4,
        radius: 5e-8,
    };
    let scene = empty_scene(lamp);
    let hit = hit_at(DVec3::ZERO, DVec3::Y, &white);
    let point = PointLight {
        radius: 0.0,
        ..lamp
    };
    let point_scene = empty_scene(point);
    let expected =
        stage4_shadows::direct_light(&point_scene, &hit, DVec3::ONE, 1e-4).x;
    let ball = Lamp::of(&lamp).expect("a lamp");
    let mut rng = PixelRng::new(9, 9, 9, 9);
    for _ in 0..1000 {
        let value =
            direct_from_lamp(&scene, &hit, DVec3::ONE, &ball, 1e-4, &mut rng)
                .expect("outside")
                .x;
        assert!(
            (value / expected - 1.0).abs() < 1e-12,
            "{value} vs {expected}"
        );
    }
}
