//! The two scene queries on their own: closest hit and shadow test, over rays like
//! those of a path tracer in the course's room (nine spheres), the chapters' plain
//! way and the packed way of the fast engine (Appendix A). Run with
//! `cargo bench -p stage8_indirect --bench queries`.

use common::random::PixelRng;
use common::{Camera, DVec3, Hit, Material, PointLight, Ray, Sphere};
use divan::Bencher;
use divan::counter::ItemsCount;
use stage8_indirect::PackedScene as Scene;

fn main() {
    divan::main();
}

/// The room of the course with three spheres in it.
fn room() -> Scene {
    let diffuse = Material::Diffuse {
        albedo: DVec3::splat(0.5),
    };
    let sphere = |x: f64, y: f64, z: f64, r: f64| {
        Sphere::new("", DVec3::new(x, y, z), r, diffuse)
    };
    let light = PointLight::new(DVec3::new(-10.0, 20.0, 40.0), 1e4);
    let room = common::Scene::new(
        Camera::course(),
        light,
        vec![
            sphere(0.0, 0.0, 0.0, 10.0),
            sphere(-21.0, -0.25, -8.0, 10.0),
            sphere(21.0, -0.25, -8.0, 10.0),
            sphere(-1000.0, 0.0, 0.0, 940.0),
            sphere(1000.0, 0.0, 0.0, 940.0),
            sphere(0.0, 0.0, -1000.0, 940.0),
            sphere(0.0, 0.0, 1000.0, 940.0),
            sphere(0.0, 1000.0, 0.0, 940.0),
            sphere(0.0, -1000.0, 0.0, 990.0),
        ],
    );
    Scene::new(room.into())
}

/// The closest hit as the fast engine finds it: the packed query, then the hit
/// point and normal.
fn packed_hit<'a>(scene: &'a Scene, ray: &Ray) -> Option<Hit<'a>> {
    let (index, t) = scene.packed.closest(ray)?;
    Some(Hit::on_sphere(ray, t, index, &scene.spheres[index]))
}

const RAYS: usize = 4096;

/// Rays from points inside the room in random directions.
fn rays() -> Vec<Ray> {
    let mut rng = PixelRng::new(1, 2, 3, 0);
    (0..RAYS)
        .map(|_| {
            let mut u = || rng.uniform() * 2.0 - 1.0;
            let origin = DVec3::new(40.0 * u(), 5.0 + 4.0 * u(), 40.0 * u());
            let direction = DVec3::new(u(), u(), u()).normalize();
            Ray::new(origin, direction)
        })
        .collect()
}

/// The closest hit, chapter 2's loop over the spheres.
#[divan::bench]
fn closest_hit_plain(bencher: Bencher) {
    let scene = room();
    let rays = rays();
    bencher.counter(ItemsCount::new(RAYS)).bench(|| {
        rays.iter()
            .filter(|ray| scene.hit(divan::black_box(ray)).is_some())
            .count()
    });
}

/// The closest hit, the spheres packed four to a SIMD group.
#[divan::bench]
fn closest_hit(bencher: Bencher) {
    let scene = room();
    let rays = rays();
    bencher.counter(ItemsCount::new(RAYS)).bench(|| {
        rays.iter()
            .filter(|ray| packed_hit(&scene, divan::black_box(ray)).is_some())
            .count()
    });
}

/// Rays from the points of [`rays`] towards the light, with the distance to it.
fn shadow_rays(scene: &Scene) -> Vec<(Ray, f64)> {
    let light = scene.light.position;
    rays()
        .iter()
        .map(|ray| {
            let to_light = light - ray.origin;
            let distance = to_light.length();
            (Ray::new(ray.origin, to_light / distance), distance)
        })
        .collect()
}

/// Chapter 4's shadow ray: the closest hit along the ray to the light, closer than
/// the light?
#[divan::bench]
fn shadow_ray_plain(bencher: Bencher) {
    let scene = room();
    let shadow_rays = shadow_rays(&scene);
    bencher.counter(ItemsCount::new(RAYS)).bench(|| {
        shadow_rays
            .iter()
            .filter(|(ray, distance)| {
                scene
                    .hit(divan::black_box(ray))
                    .is_some_and(|hit| hit.t < *distance)
            })
            .count()
    });
}

/// A ray towards the light, tested for anything closer than the light, packed.
#[divan::bench]
fn blocks(bencher: Bencher) {
    let scene = room();
    let shadow_rays = shadow_rays(&scene);
    bencher.counter(ItemsCount::new(RAYS)).bench(|| {
        shadow_rays
            .iter()
            .filter(|(ray, distance)| {
                scene
                    .packed
                    .any_closer_than(divan::black_box(ray), *distance)
            })
            .count()
    });
}

/// Closest hits one after the other, each ray starting where the last one hit, as
/// along a path: the time of one query when it cannot overlap with the next (its
/// latency).
#[divan::bench]
fn closest_hit_chained(bencher: Bencher) {
    let scene = room();
    let directions: Vec<DVec3> = rays().iter().map(|ray| ray.direction).collect();
    bencher.counter(ItemsCount::new(RAYS)).bench(|| {
        let mut ray = Ray::new(DVec3::new(0.0, 5.0, 30.0), DVec3::NEG_Z);
        for &direction in &directions {
            let Some(hit) = packed_hit(&scene, divan::black_box(&ray)) else {
                break;
            };
            let d = if direction.dot(hit.normal) < 0.0 {
                -direction
            } else {
                direction
            };
            ray = Ray::new(hit.point + 1e-4 * hit.normal, d);
        }
        ray
    });
}

/// As `closest_hit_chained`, with only the sphere query: no hit point or normal.
/// Each ray starts at the middle of the last one's path, so it never leaves the
/// room.
#[divan::bench]
fn closest_index_chained(bencher: Bencher) {
    let scene = room();
    let directions: Vec<DVec3> = rays().iter().map(|ray| ray.direction).collect();
    bencher.counter(ItemsCount::new(RAYS)).bench(|| {
        let mut ray = Ray::new(DVec3::new(0.0, 5.0, 30.0), DVec3::NEG_Z);
        let mut hits = 0;
        for &direction in &directions {
            let Some((_, t)) = scene.packed.closest(divan::black_box(&ray)) else {
                break;
            };
            hits += 1;
            ray = Ray::new(ray.at(t * 0.5), direction);
        }
        assert_eq!(hits, RAYS);
        ray
    });
}

/// Four chains of closest hits advanced side by side: each query waits on its own
/// chain only, so the processor can work on four at once.
#[divan::bench]
fn closest_hit_four_chains(bencher: Bencher) {
    let scene = room();
    let directions: Vec<DVec3> = rays().iter().map(|ray| ray.direction).collect();
    bencher.counter(ItemsCount::new(RAYS)).bench(|| {
        let start = |x: f64| Ray::new(DVec3::new(x, 5.0, 30.0), DVec3::NEG_Z);
        let mut rays = [start(-3.0), start(-1.0), start(1.0), start(3.0)];
        for four in directions.chunks_exact(4) {
            for (ray, &direction) in rays.iter_mut().zip(four) {
                let Some(hit) = packed_hit(&scene, divan::black_box(ray)) else {
                    break;
                };
                let d = if direction.dot(hit.normal) < 0.0 {
                    -direction
                } else {
                    direction
                };
                *ray = Ray::new(hit.point + 1e-4 * hit.normal, d);
            }
        }
        rays
    });
}

/// The closest hit of four rays at once (one per SIMD lane), counted per ray.
#[divan::bench]
fn closest_of_four(bencher: Bencher) {
    let scene = room();
    let rays = rays();
    bencher.counter(ItemsCount::new(RAYS)).bench(|| {
        rays.chunks_exact(4)
            .map(|four| {
                let four = [four[0], four[1], four[2], four[3]];
                scene
                    .packed
                    .closest_of_four(divan::black_box(&four))
                    .iter()
                    .flatten()
                    .count()
            })
            .sum::<usize>()
    });
}

/// The fast engine's shadow query: does anything lie between a point and the light,
/// asked from the light's end?
#[divan::bench]
fn shadowed(bencher: Bencher) {
    let scene = room();
    let light = scene.light.position;
    let points: Vec<DVec3> = rays().iter().map(|ray| ray.origin).collect();
    bencher.counter(ItemsCount::new(RAYS)).bench(|| {
        points
            .iter()
            .filter(|&&point| {
                scene.packed.any_between(light, divan::black_box(point))
            })
            .count()
    });
}
