//! The two scene queries on their own: closest hit and shadow test, over rays like those of a
//! path tracer in the course's room (nine spheres). Run with `cargo bench -p common`.

use common::random::PixelRng;
use common::{Camera, DVec3, Material, PointLight, Ray, Scene, Sphere};
use divan::Bencher;
use divan::counter::ItemsCount;

fn main() {
    divan::main();
}

/// The room of the course with three spheres in it.
fn room() -> Scene {
    let diffuse = Material::Diffuse {
        albedo: DVec3::splat(0.5),
    };
    let sphere = |x: f64, y: f64, z: f64, r: f64| Sphere::new("", DVec3::new(x, y, z), r, diffuse);
    Scene {
        camera: Camera::course(),
        light: PointLight {
            position: DVec3::new(-10.0, 20.0, 40.0),
            intensity: 1e4,
        },
        spheres: vec![
            sphere(0.0, 0.0, 0.0, 10.0),
            sphere(-21.0, -0.25, -8.0, 10.0),
            sphere(21.0, -0.25, -8.0, 10.0),
            sphere(-1000.0, 0.0, 0.0, 940.0),
            sphere(1000.0, 0.0, 0.0, 940.0),
            sphere(0.0, 0.0, -1000.0, 940.0),
            sphere(0.0, 0.0, 1000.0, 940.0),
            sphere(0.0, 1000.0, 0.0, 940.0),
            sphere(0.0, -1000.0, 0.0, 990.0),
        ]
        .into(),
        bounces: 5,
        gamma: 2.2,
    }
}

const RAYS: usize = 4096;

/// Rays from points inside the room in random directions.
fn rays() -> Vec<Ray> {
    let mut rng = PixelRng::new(1, 2, 3);
    (0..RAYS)
        .map(|_| {
            let mut u = || rng.uniform() * 2.0 - 1.0;
            let origin = DVec3::new(40.0 * u(), 5.0 + 4.0 * u(), 40.0 * u());
            let direction = DVec3::new(u(), u(), u()).normalize();
            Ray::new(origin, direction)
        })
        .collect()
}

#[divan::bench]
fn closest_hit(bencher: Bencher) {
    let scene = room();
    let rays = rays();
    bencher.counter(ItemsCount::new(RAYS)).bench(|| {
        rays.iter()
            .filter(|ray| scene.hit(divan::black_box(ray)).is_some())
            .count()
    });
}

#[divan::bench]
fn shadow_test(bencher: Bencher) {
    let scene = room();
    let rays = rays();
    let light = scene.light.position;
    let shadow_rays: Vec<(Ray, f64)> = rays
        .iter()
        .map(|ray| {
            let to_light = light - ray.origin;
            let distance = to_light.length();
            (Ray::new(ray.origin, to_light / distance), distance)
        })
        .collect();
    bencher.counter(ItemsCount::new(RAYS)).bench(|| {
        shadow_rays
            .iter()
            .filter(|(ray, distance)| scene.blocks(divan::black_box(ray), *distance))
            .count()
    });
}

#[divan::bench]
fn closest_index_only(bencher: Bencher) {
    let scene = room();
    let rays = rays();
    bencher.counter(ItemsCount::new(RAYS)).bench(|| {
        rays.iter()
            .filter(|ray| scene.spheres.closest(divan::black_box(ray)).is_some())
            .count()
    });
}
