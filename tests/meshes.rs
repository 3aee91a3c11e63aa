//! Chapters 13 to 15 on the ladder of Part II: each renders the chapter before it,
//! bit for bit, when its feature is not in the scene (chapter 14 always: its BVH
//! changes the speed, not the hits); earlier chapters refuse meshes and textures;
//! and a sphere made of triangles comes closer to the true sphere's image as it is
//! cut finer.

use common::scene_file::{MeshFile, Model, TextureFile, describe};
use common::{DVec3, Image, Material, SceneFile};
use figures::stages::{self, STAGES};

/// The image of `stage` with `arguments`, at `size`.
fn image(stage: &str, arguments: &[&str], size: (u32, u32)) -> Image {
    let (width, height) = (size.0.to_string(), size.1.to_string());
    let mut arguments = arguments.to_vec();
    arguments.extend(["--width", &width, "--height", &height]);
    stages::render(stage, &arguments, 2)
        .unwrap_or_else(|e| panic!("{stage} {arguments:?}: {e}"))
        .image
}

fn scene_of(stage: &str) -> SceneFile {
    stages::find(stage).expect("stage").scene().expect("scene")
}

/// Writes `scene` to a file in `folder` and returns its path.
fn scene_file(folder: &tempfile::TempDir, name: &str, scene: &SceneFile) -> String {
    let path = folder.path().join(name);
    std::fs::write(&path, describe(scene)).expect("scene file");
    path.to_str().expect("UTF-8 path").to_string()
}

const VARIED: &[&str] = &["--samples", "5", "--seed", "3", "--roulette"];

#[test]
fn chapter_13_without_meshes_is_chapter_12() {
    let folder = tempfile::tempdir().expect("folder");
    let file = scene_file(&folder, "room.json", &scene_of("stage12_fresnel"));
    for extra in [&["--samples", "6"][..], VARIED] {
        let arguments = [extra, &["--scene", file.as_str()]].concat();
        assert!(
            image("stage13_meshes", &arguments, (40, 32))
                == image("stage12_fresnel", &arguments, (40, 32)),
            "{arguments:?}"
        );
    }
    // The chapter's option for it: the centre sphere itself.
    let sphere = ["--model", "sphere", "--samples", "4"];
    assert!(
        image("stage13_meshes", &sphere, (40, 32))
            == image("stage12_fresnel", &["--samples", "4"], (40, 32))
    );
}

#[test]
fn chapter_14_gives_chapter_13_s_pixels_bit_for_bit() {
    for model in ["teapot", "bunny"] {
        let arguments = ["--model", model, "--samples", "2", "--seed", "5"];
        assert!(
            image("stage14_bvh", &arguments, (24, 20))
                == image("stage13_meshes", &arguments, (24, 20)),
            "{model}"
        );
    }
    let flat = [
        "--model",
        "teapot",
        "--samples",
        "1",
        "--mistake",
        "flat-normals",
    ];
    let without = ["--model", "teapot", "--samples", "1"];
    assert!(
        image("stage13_meshes", &flat, (24, 20))
            != image("stage13_meshes", &without, (24, 20))
    );
}

#[test]
fn chapter_15_without_textures_is_chapter_14() {
    let folder = tempfile::tempdir().expect("folder");
    let teapot = scene_file(&folder, "teapot.json", &scene_of("stage13_meshes"));
    for extra in [&["--samples", "3"][..], VARIED] {
        let arguments = [extra, &["--scene", teapot.as_str()]].concat();
        assert!(
            image("stage15_textures", &arguments, (32, 24))
                == image("stage14_bvh", &arguments, (32, 24)),
            "{arguments:?}"
        );
    }
}

/// A scene of chapter 4 (its spheres are diffuse, which every stage shades) with
/// `edit` made to it.
fn chapter4(edit: impl FnOnce(&mut SceneFile)) -> SceneFile {
    let mut scene = scene_of("stage4_shadows");
    edit(&mut scene);
    scene
}

#[test]
fn meshes_and_textures_are_refused_before_their_chapters() {
    let folder = tempfile::tempdir().expect("folder");
    let grey = Material::Diffuse {
        albedo: DVec3::splat(0.5),
    };
    let ball = Model::Icosphere { subdivisions: 1 };
    let mesh = MeshFile {
        name: "ball".to_string(),
        model: ball,
        scale: 3.0,
        turn_degrees: 0.0,
        position: DVec3::new(0.0, 0.0, 20.0),
        material: grey,
    };
    let with_mesh = chapter4(|s| s.meshes.push(mesh.clone()));
    let textured = chapter4(|s| {
        s.textures.push(TextureFile::TestCard {});
        let mut spheres = s.spheres.to_vec();
        spheres[0].material = Material::Textured { texture: 0 };
        s.spheres = spheres.into();
    });
    let cases = [
        (
            &with_mesh,
            "meshes[0] is the icosphere of 1 subdivisions, which",
            "cannot render (triangle meshes arrive in stage13_meshes)",
            "stage13_meshes",
        ),
        (
            &textured,
            "spheres[0] is textured, which",
            "cannot shade (textured surfaces arrive in stage15_textures)",
            "stage15_textures",
        ),
    ];
    for (index, (scene, start, end, arrives)) in cases.into_iter().enumerate() {
        let file = scene_file(&folder, &format!("s{index}.json"), scene);
        let arguments = ["--scene", file.as_str(), "--width", "8", "--height", "8"];
        let first = STAGES
            .iter()
            .position(|stage| stage.name == arrives)
            .expect("the stage exists");
        for (position, stage) in STAGES.iter().enumerate() {
            let outcome = stage.render(&arguments, 1);
            if position < first {
                let why = outcome.expect_err("refused").0;
                assert!(
                    why.contains(start)
                        && why.ends_with(end)
                        && !why.contains('\n'),
                    "{}: {why}",
                    stage.name
                );
            } else {
                let image = outcome
                    .unwrap_or_else(|e| panic!("{}: {}", stage.name, e.0))
                    .image;
                let finite = image.pixels().iter().flatten().all(|c| c.is_finite());
                assert!(finite, "{}", stage.name);
            }
        }
    }
}

/// The mean absolute difference of two images' linear values.
fn difference(a: &Image, b: &Image) -> f64 {
    let pairs = a.pixels().iter().flatten().zip(b.pixels().iter().flatten());
    let sum: f64 = pairs.map(|(p, q)| f64::from((p - q).abs())).sum();
    sum / (3 * a.pixels().len()) as f64
}

#[test]
fn a_finer_icosphere_comes_closer_to_the_true_sphere() {
    // A point light, a pinhole, one path through each pixel's centre: what differs
    // is the shape and the normals.
    let plain = [
        "--lamp-radius",
        "0",
        "--aperture",
        "0",
        "--filter",
        "centre",
        "--samples",
        "2",
    ];
    let size = (48, 48);
    let sphere = image(
        "stage14_bvh",
        &[&plain[..], &["--model", "sphere"]].concat(),
        size,
    );
    let mut last = f64::INFINITY;
    let mut differences = Vec::new();
    for detail in ["0", "1", "2", "3", "4"] {
        let arguments =
            [&plain[..], &["--model", "icosphere", "--detail", detail]].concat();
        let d = difference(&image("stage14_bvh", &arguments, size), &sphere);
        differences.push(d);
        assert!(d < last, "subdivisions {detail}: {differences:?}");
        last = d;
    }
    println!(
        "mean difference from the true sphere, subdivisions 0 to 4: {differences:?}"
    );
    assert!(
        differences[4] < 0.2 * differences[0],
        "the finest is much closer: {differences:?}"
    );
}
