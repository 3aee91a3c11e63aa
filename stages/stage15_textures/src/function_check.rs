//! `stage15_textures --check-functions N`: the course's check of the chapter's
//! deterministic functions, run by the stage's own binary (so that `cargo learn
//! check` calls the learner's): N seeded points of spheres and hits of a textured
//! teapot, N texture coordinates on a checker and on a picture, N points of a
//! picture, and the test card's file decoded. Not part of the listings: the tool's.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;

use crate::Scene;
use common::CourseScene;
use common::cases::{Case, pair, point, shown, stream, unit, vector};
use common::glam::DVec2;
use common::scene_file::{MeshFile, Model};
use common::{DVec3, Material, Sphere};
use stage13_meshes::Hit;
use stage13_meshes::Surface;

use crate::picture::{Picture, TEST_CARD_PNG};
use crate::texture::Texture;
use crate::{sphere_uv, uv};

/// A small picture of the tool's, 5 x 3 texels of seeded colours.
fn picture() -> Picture {
    let mut rng = stream(1501, 0);
    let texels = (0..15)
        .map(|_| DVec3::new(rng.uniform(), rng.uniform(), rng.uniform()))
        .collect();
    Picture::new(5, 3, texels)
}

/// The chapter's cases.
pub fn cases(count: u32) -> Vec<Case> {
    let mut all = Vec::new();
    let grey = Material::Diffuse {
        albedo: DVec3::splat(0.8),
    };
    for k in 0..count {
        let mut rng = stream(1502, k);
        let sphere = Sphere::new(
            "ball",
            point(&mut rng, DVec3::ZERO, 30.0),
            0.5 + 20.0 * rng.uniform(),
            grey,
        );
        let on = sphere.center + unit(&mut rng) * sphere.radius;
        all.push(Case::of(
            "sphere_uv",
            format!(
                "the point {} of the sphere of centre {} and radius {}",
                shown(on),
                shown(sphere.center),
                sphere.radius
            ),
            || pair(sphere_uv(&sphere, on)),
        ));
    }
    // A scene of one sphere and the teapot, whose vertices have texture
    // coordinates; hits on both, made here.
    let teapot = MeshFile {
        name: "teapot".to_string(),
        model: Model::Teapot { steps: 2 },
        scale: 1.0,
        turn_degrees: 0.0,
        position: DVec3::ZERO,
        material: grey,
    };
    let ball = Sphere::new("ball", DVec3::new(20.0, 0.0, 0.0), 5.0, grey);
    let spheres = common::Scene::new(
        common::Camera::course(),
        common::PointLight::new(DVec3::Y * 30.0, 1e4),
        vec![ball.clone()],
    );
    let file = common::SceneFile {
        meshes: vec![teapot],
        ..common::SceneFile::of(&spheres)
    };
    let scene = Scene::from_file(file, std::path::Path::new("."))
        .unwrap_or_else(|e| panic!("the checks' teapot: {e}"));
    for k in 0..count {
        let mut rng = stream(1503, k);
        let (surface, at, words) = if k.is_multiple_of(2) {
            let p = ball.center + unit(&mut rng) * ball.radius;
            (
                Surface::Sphere { index: 0 },
                p,
                format!("the sphere's point {}", shown(p)),
            )
        } else {
            let index = (rng.uniform()
                * scene.meshes[0].triangles.triangles.len() as f64)
                as usize;
            let (b1, b2) = (rng.uniform(), rng.uniform());
            let (b1, b2) = if b1 + b2 > 1.0 {
                (1.0 - b1, 1.0 - b2)
            } else {
                (b1, b2)
            };
            let [p0, p1, p2] = scene.meshes[0].triangles.corners(index);
            let p = (1.0 - b1 - b2) * p0 + b1 * p1 + b2 * p2;
            (
                Surface::Triangle {
                    mesh: 0,
                    index,
                    b1,
                    b2,
                },
                p,
                format!(
                    "triangle {index} of the teapot (2 x 2 squares per patch) at b1 = {b1}, b2 = {b2}"
                ),
            )
        };
        let hit = Hit {
            earlier: common::Hit {
                t: 1.0,
                point: at,
                normal: DVec3::Y,
                outside: true,
                material: &ball.material,
                name: "hit",
                index: 0,
            },
            geometric_normal: DVec3::Y,
            surface,
        };
        all.push(Case::of("uv", format!("a hit on {words}"), || {
            pair(uv(&scene, &hit))
        }));
    }
    let small = Arc::new(picture());
    let checker = Texture::Checker {
        even: DVec3::new(0.9, 0.9, 0.9),
        odd: DVec3::new(0.1, 0.2, 0.3),
        squares: [8, 5],
    };
    let image = Texture::Image {
        file: "a 5 x 3 picture".into(),
        picture: Arc::clone(&small),
    };
    for k in 0..count {
        let mut rng = stream(1504, k);
        // A checker in [0, 1) (where its squares are counted from 0, so a truncation
        // is as right as a floor); a picture past its edges too (it wraps sideways).
        let at = if k.is_multiple_of(2) {
            DVec2::new(rng.uniform(), rng.uniform())
        } else {
            DVec2::new(rng.uniform() * 1.2 - 0.1, rng.uniform())
        };
        let (texture, name) = if k.is_multiple_of(2) {
            (&checker, "a checker of 8 x 5 squares")
        } else {
            (&image, "a picture of 5 x 3 texels")
        };
        all.push(Case::of(
            "Texture::albedo",
            format!("{name} at uv = ({}, {})", at.x, at.y),
            || vector(texture.albedo(at)),
        ));
        let (x, y) = (rng.uniform() * 7.0 - 1.0, rng.uniform() * 4.0 - 0.5);
        all.push(Case::of(
            "Picture::bilinear",
            format!("the 5 x 3 picture at ({x}, {y}) texels"),
            || vector(small.bilinear(x, y)),
        ));
    }
    // The test card's file, decoded once (a panic is an answer too).
    let decoded = catch_unwind(AssertUnwindSafe(|| {
        Picture::decode(TEST_CARD_PNG, "the test card")
    }));
    all.push(Case::of(
        "Picture::decode",
        "bytes that are not a PNG file".to_string(),
        || match Picture::decode(b"not a picture", "bytes") {
            Ok(_) => "a picture".to_string(),
            Err(_) => "an error".to_string(),
        },
    ));
    for k in 0..count {
        let mut rng = stream(1505, k);
        let (x, y) = (
            (rng.uniform() * 320.0) as i64,
            (rng.uniform() * 200.0) as i64,
        );
        all.push(Case::of(
            "Picture::decode",
            format!("the test card's PNG file (320 x 200): texel ({x}, {y})"),
            || match &decoded {
                Ok(Ok(card)) => {
                    let (width, height) = card.size();
                    format!("{width} x {height} {}", vector(card.texel(x, y)))
                }
                Ok(Err(_)) => "an error".to_string(),
                Err(_) => panic!("decode panicked"),
            },
        ));
    }
    all
}
