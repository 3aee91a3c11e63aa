//! No NaN and no infinity in any output of Part II: every figure rendered with one
//! path per pixel for several seeds (where a single unlucky path would show), and
//! scenes at the edges of what the chapters handle: a lamp that touches the floor,
//! points and a camera inside the lamp, a lamp far smaller than a rounding error of
//! its distance.

use common::scene_file::describe;
use common::{DVec3, Image, Material, SceneFile, Sphere};
use figures::{FIGURES, stages};

fn count_not_finite(image: &Image) -> usize {
    image
        .pixels()
        .iter()
        .flatten()
        .filter(|v| !v.is_finite())
        .count()
}

#[test]
fn every_figure_of_part_two_is_finite_for_any_seed() {
    for figure in FIGURES.iter().filter(|f| {
        [
            "stage9", "stage10", "stage11", "stage12", "stage13", "stage14",
            "stage15",
        ]
        .iter()
        .any(|s| f.stage.starts_with(&format!("{s}_")))
    }) {
        for seed in ["0", "1", "12345", "18446744073709551615"] {
            let mut arguments = without_samples(figure.arguments);
            arguments.extend([
                "--samples",
                "1",
                "--seed",
                seed,
                "--width",
                "24",
                "--height",
                "24",
            ]);
            let image = stages::render(figure.stage, &arguments, 2)
                .expect("render")
                .image;
            assert_eq!(
                count_not_finite(&image),
                0,
                "{} {arguments:?}",
                figure.file
            );
        }
    }
}

/// The arguments, without `--samples N`.
fn without_samples(arguments: &str) -> Vec<&str> {
    let mut kept = Vec::new();
    let mut words = arguments.split_whitespace();
    while let Some(word) = words.next() {
        if word == "--samples" {
            words.next();
        } else {
            kept.push(word);
        }
    }
    kept
}

fn render_scene(stage: &str, scene: &SceneFile, samples: &str) -> Image {
    let folder = tempfile::tempdir().expect("folder");
    let path = folder.path().join("scene.json");
    std::fs::write(&path, describe(scene)).expect("scene file");
    let path = path.to_str().expect("UTF-8 path");
    let arguments = [
        "--scene",
        path,
        "--samples",
        samples,
        "--width",
        "24",
        "--height",
        "24",
    ];
    stages::render(stage, &arguments, 2).expect("render").image
}

/// Chapter 12's scene through a pinhole, which chapter 10 can render too.
fn chapter12() -> SceneFile {
    let mut scene = stages::find("stage12_fresnel")
        .expect("stage")
        .scene()
        .expect("scene");
    scene.camera.aperture_radius = 0.0;
    scene
}

#[test]
fn lamps_at_the_edges_give_finite_pixels() {
    let mut touching = chapter12();
    // Radius 8: through the floor.
    touching.light.position = DVec3::new(0.0, -5.0, 20.0);
    let mut around_the_camera = chapter12();
    // The camera is inside.
    around_the_camera.light.position = DVec3::new(0.0, 0.0, 50.0);
    let mut swallowing = chapter12();
    swallowing.light.position = DVec3::ZERO;
    swallowing.light.radius = 15.0; // the centre sphere is inside the lamp
    let mut tiny = chapter12();
    tiny.light.radius = 1e-12;
    let mut inside_glass = chapter12();
    // Within the glass sphere.
    inside_glass.light.position = DVec3::new(21.0, 0.0, -8.0);
    inside_glass.light.radius = 2.0;
    for (name, scene) in [
        ("touching", touching),
        ("around the camera", around_the_camera),
        ("swallowing", swallowing),
        ("tiny", tiny),
        ("inside glass", inside_glass),
    ] {
        for stage in [
            "stage10_area_light",
            "stage11_depth_of_field",
            "stage12_fresnel",
        ] {
            let image = render_scene(stage, &scene, "2");
            assert_eq!(count_not_finite(&image), 0, "{stage}, lamp {name}");
        }
    }
}

#[test]
fn a_diffuse_sphere_inside_the_lamp_is_lit_by_the_lamp_around_it() {
    // Inside the lamp no shadow ray can be aimed at it: the lamp is everywhere. The
    // path counts it when its next ray meets it, so a white sphere inside a lamp of
    // radiance L, with no bounce left after that, sends back L (its albedo times
    // the light from every direction).
    let mut scene = chapter12();
    scene.spheres = vec![Sphere::new(
        "white",
        DVec3::ZERO,
        5.0,
        Material::Diffuse { albedo: DVec3::ONE },
    )]
    .into();
    scene.light.position = DVec3::ZERO;
    scene.light.radius = 100.0;
    let pi = std::f64::consts::PI;
    scene.light.power = 0.5 * 4.0 * pi * pi * 100.0 * 100.0;
    scene.bounces = 1;
    let image = render_scene("stage10_area_light", &scene, "4");
    for pixel in image.pixels() {
        for channel in pixel {
            assert!((channel - 0.5).abs() < 1e-6, "{channel}");
        }
    }
}
