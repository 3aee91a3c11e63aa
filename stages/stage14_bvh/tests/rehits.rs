//! A ray leaving a smooth mesh never meets the triangle it leaves: chapter 13's loop
//! ends a path whose next direction the smooth normal sends through the triangle's
//! plane (`stage13_meshes::leaves`). Counted over paths through the chapter's bunny
//! room, with every hit of every path watched: a hit on the same triangle as the one
//! before is the ray meeting what it just left (a ray that leaves a flat triangle on
//! the side it should can never meet it again).

use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

use common::random::PixelRng;
use common::{DVec3, Stage};
use stage8_indirect::cosine_direction;
use stage13_meshes::{Hit, Scene, Surface};
use stage14_bvh::Stage14;

thread_local! {
    /// The hit before, in the path being traced.
    static LAST: Cell<Option<(usize, usize)>> = const { Cell::new(None) };
}

/// Hits on a mesh's triangles; of those, hits that meet the triangle hit just
/// before at once; and of directions drawn about the smooth normal at the hits on
/// triangles, those that point through the triangle's plane.
static TRIANGLE_HITS: AtomicUsize = AtomicUsize::new(0);
static REHITS: AtomicUsize = AtomicUsize::new(0);
static THROUGH_THE_PLANE: AtomicUsize = AtomicUsize::new(0);

/// Watches each hit of a path, and leaves it as it is.
fn watch<'a>(_scene: &'a Scene, hit: Hit<'a>) -> Hit<'a> {
    let triangle = match hit.surface {
        Surface::Triangle { mesh, index, .. } => Some((mesh, index)),
        Surface::Sphere { .. } => None,
    };
    let before = LAST.with(|last| last.replace(triangle));
    if let Some(triangle) = triangle {
        TRIANGLE_HITS.fetch_add(1, Ordering::Relaxed);
        if before == Some(triangle) {
            REHITS.fetch_add(1, Ordering::Relaxed);
        }
        // What the sampler would have sent through the plane here.
        let mut rng = PixelRng::new(7, hit.point.x.to_bits() as u32, 0, 0);
        for _ in 0..16 {
            let d = cosine_direction(hit.normal, &mut rng);
            if d.dot(hit.geometric_normal) <= 0.0 {
                THROUGH_THE_PLANE.fetch_add(1, Ordering::Relaxed);
            }
        }
    }
    hit
}

#[test]
fn no_path_meets_the_triangle_it_leaves() {
    let stage = Stage14::default();
    let scene = stage.scene(); // with its trees
    let size = 48;
    let camera = scene.camera.rays(size, size);
    let epsilon = stage4_shadows::EPSILON;
    let mut radiance = DVec3::ZERO;
    for y in 0..size {
        for x in 0..size {
            for sample in 0..16 {
                LAST.with(|last| last.set(None));
                let mut rng = PixelRng::new(0, x, y, sample);
                let ray = camera.through_pixel(x, y);
                radiance += stage13_meshes::path(
                    &scene, ray, &mut rng, epsilon, false, watch,
                );
            }
        }
    }
    let hits = TRIANGLE_HITS.load(Ordering::Relaxed);
    let through = THROUGH_THE_PLANE.load(Ordering::Relaxed);
    eprintln!(
        "{hits} hits on the bunny; {through} of {} directions drawn there point through the plane",
        16 * hits
    );
    assert!(hits > 1000, "the paths should meet the bunny: {hits}");
    assert!(through > 0, "the smooth normals never lean: nothing tested");
    assert_eq!(REHITS.load(Ordering::Relaxed), 0);
    assert!(radiance.is_finite() && radiance.min_element() > 0.0);
}
