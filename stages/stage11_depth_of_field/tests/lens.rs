//! The thin lens against its geometry: rays through one point of the image meet on
//! the plane in focus and spread over a disc elsewhere, the disc the circle of
//! confusion predicts, and a small lamp out of focus is drawn as that disc, with
//! the light it sends unchanged.

use std::f64::consts::PI;

use common::{Camera, DVec3, Image, PointLight};
use course_tests::render_scene;
use stage9_antialiasing::Stage9;
use stage11_depth_of_field::{Lens, Mistake, Stage11, through_lens};

fn camera(aperture_radius: f64, focus: f64, fov_degrees: f64) -> Camera {
    Camera {
        aperture_radius,
        focus_distance: Some(focus),
        fov_degrees,
        ..Camera::course()
    }
}

#[test]
fn rays_through_one_image_point_meet_on_the_focus_plane_and_fill_a_disc_elsewhere()
{
    let (aperture, focus) = (1.5, 45.0);
    let camera = camera(aperture, focus, 60.0);
    let rays = camera.rays(512, 512);
    let lens = Lens::of(&camera).expect("a lens");
    let forward = rays.forward();
    let mut rng = stage9_antialiasing::camera_stream(1, 2, 3, 4);
    for (u, v) in [(256.0, 256.0), (10.5, 30.25), (500.0, 480.0)] {
        // Where the pinhole's ray through (u, v) is at depth z along the view
        // direction.
        let pinhole_at =
            |z: f64| rays.origin() + rays.towards(u, v) * (z / rays.depth());
        for z in [focus, 20.0, 100.0] {
            let radius = aperture * (1.0 - z / focus).abs();
            let n = 4000;
            let (mut farthest, mut sum_squares) = (0.0f64, 0.0);
            for _ in 0..n {
                let ray = through_lens(&rays, &lens, u, v, &mut rng);
                let s = (z - (ray.origin - rays.origin()).dot(forward))
                    / ray.direction.dot(forward);
                let off = (ray.at(s) - pinhole_at(z)).length();
                farthest = farthest.max(off);
                sum_squares += off * off;
            }
            if z == focus {
                assert!(
                    farthest < 1e-9 * z,
                    "({u}, {v}): {farthest} off on the focus plane"
                );
                continue;
            }
            assert!(
                farthest <= radius * (1.0 + 1e-9),
                "{farthest} beyond {radius}"
            );
            assert!(
                farthest > 0.97 * radius,
                "{farthest} fills the disc of {radius}?"
            );
            // Evenly over the disc: the mean squared distance is radius^2 / 2.
            let mean = sum_squares / f64::from(n);
            let standard_error =
                radius * radius / (12.0f64.sqrt() * f64::from(n).sqrt());
            assert!(
                (mean - radius * radius / 2.0).abs() < 5.0 * standard_error,
                "z = {z}: mean squared distance {mean}, expected {}",
                radius * radius / 2.0
            );
        }
    }
}

const SIZE: u32 = 64;
const FOV: f64 = 20.0;
const LAMP_DEPTH: f64 = 40.0;
const LAMP_RADIUS: f64 = 0.5;

/// A small lamp of radiance 1 on the view axis, `LAMP_DEPTH` in front of the
/// camera, and nothing else.
fn small_lamp(camera: Camera) -> stage9_antialiasing::Scene {
    let lamp = PointLight {
        position: camera.position + DVec3::NEG_Z * LAMP_DEPTH,
        power: 4.0 * PI * PI * LAMP_RADIUS * LAMP_RADIUS,
        radius: LAMP_RADIUS,
    };
    stage9_antialiasing::Scene {
        earlier: common::Scene::new(camera, lamp, Vec::new()).into(),
        filter: common::Filter::Centre,
    }
}

/// The image's total light, and its spread: the mean squared distance from the
/// centroid, weighted by the light, in pixels squared.
fn total_and_spread(image: &Image) -> (f64, f64) {
    let (mut total, mut sum_x, mut sum_y) = (0.0, 0.0, 0.0);
    let at = |k: u32| f64::from(k) + 0.5;
    for y in 0..SIZE {
        for x in 0..SIZE {
            let w = image.get(x, y).x;
            total += w;
            sum_x += w * at(x);
            sum_y += w * at(y);
        }
    }
    let (cx, cy) = (sum_x / total, sum_y / total);
    let mut spread = 0.0;
    for y in 0..SIZE {
        for x in 0..SIZE {
            let (dx, dy) = (at(x) - cx, at(y) - cy);
            spread += image.get(x, y).x * (dx * dx + dy * dy);
        }
    }
    (total, spread / total)
}

fn render(camera: Camera, mistake: Option<Mistake>) -> Image {
    let mut paths = Stage9::default().paths;
    paths.samples = 256;
    let stage = Stage11 {
        paths,
        mistake,
        ..Stage11::default()
    };
    render_scene(&stage, &small_lamp(camera), SIZE, SIZE, 2)
}

#[test]
fn a_small_lamp_out_of_focus_is_drawn_as_the_circle_of_confusion() {
    // The image from each point of the lens is the pinhole's image shifted by up to
    // the circle of confusion's radius c, so the lamp's disc (radius rho) is spread
    // over a disc of radius c: its spread is rho^2 / 2 + c^2 / 2 (uniform discs:
    // R^2 / 2 each), and its total light is the same as in focus, the area of the
    // lamp's disc. About 4000 of the image's paths meet the lamp, so both are known
    // to about 1.6 % (one standard error); the bounds are 3 of them.
    let aperture = 1.0;
    let depth = camera(aperture, 10.0, FOV).rays(SIZE, SIZE).depth();
    let rho = depth * LAMP_RADIUS
        / (LAMP_DEPTH * LAMP_DEPTH - LAMP_RADIUS * LAMP_RADIUS).sqrt();
    let (_, sharp_spread) =
        total_and_spread(&render(camera(aperture, LAMP_DEPTH, FOV), None));
    // The light of the lamp's disc, of radiance 1: its area in pixels.
    let disc = PI * rho * rho;
    // In focus: the lamp's own disc, plus the grid of pixel centres that samples it
    // (about 1/6 pixel squared).
    assert!(
        (sharp_spread - rho * rho / 2.0).abs() < 0.25,
        "in focus: spread {sharp_spread}, the lamp's disc alone {}",
        rho * rho / 2.0
    );
    let mut measured = Vec::new();
    for focus in [10.0, 25.0, 80.0] {
        let lens = Lens {
            aperture_radius: aperture,
            focus_distance: focus,
        };
        let c = lens.circle_of_confusion(depth, LAMP_DEPTH);
        let (total, spread) =
            total_and_spread(&render(camera(aperture, focus, FOV), None));
        let expected = rho * rho / 2.0 + c * c / 2.0;
        assert!(
            (spread / expected - 1.0).abs() < 0.05,
            "focus {focus}: spread {spread} px^2, expected {expected} (c = {c} px)"
        );
        assert!(
            (total / disc - 1.0).abs() < 0.05,
            "focus {focus}: total light {total} against the disc's {disc}"
        );
        measured.push((c, spread, expected));
    }
    // The chapter's "How we know" quotes these measurements: they must be these.
    let page = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../book/src/chapter11-depth-of-field.md"),
    )
    .expect("chapter 11's page");
    let page = page.split_whitespace().collect::<Vec<_>>().join(" ");
    let [(c, s10, e10), (_, s25, e25), (_, s80, e80)] = measured[..] else {
        panic!("three focus distances");
    };
    let quoted = format!(
        "(radius $\\rho = {rho:.2}$ pixels) spread over the circle of confusion: its light-weighted mean squared distance from its centre is $\\rho^2/2 + c^2/2$, and its total light is the lamp disc's area. For the lens focused at 10 ($c = {c:.1}$ pixels) that spread is measured as {s10:.1} pixels squared against {e10:.1} predicted; at 25, {s25:.2} against {e25:.2}; at 80, {s80:.2} against {e80:.2}."
    );
    assert!(page.contains(&quoted), "chapter 11 should say: {quoted}");
}

#[test]
fn rays_in_the_pinholes_direction_blur_even_the_plane_in_focus() {
    // The mistake: each ray keeps the pinhole's direction, so from a point of the
    // lens at offset l the whole image moves by l, seen from the lamp's depth: a
    // disc of radius A depth / z, in focus or not.
    let aperture = 1.0;
    let in_focus = camera(aperture, LAMP_DEPTH, FOV);
    let depth = in_focus.rays(SIZE, SIZE).depth();
    let (_, sharp) = total_and_spread(&render(in_focus, None));
    let (_, blurred) =
        total_and_spread(&render(in_focus, Some(Mistake::PinholeDirection)));
    let shift = aperture * depth / LAMP_DEPTH;
    let expected = sharp + shift * shift / 2.0;
    assert!(
        (blurred / expected - 1.0).abs() < 0.05,
        "spread {blurred}, expected {expected}"
    );
}
