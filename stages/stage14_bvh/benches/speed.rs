//! Appendix A's measurements for chapters 13 and 14 (`cargo bench -p stage14_bvh`):
//!
//! - the bunny in the course's room, 512 x 512, 5 bounces, one path per pixel:
//!   every triangle tested (chapter 13) against the BVH (chapter 14), in rays per
//!   second, and the time to build the bunny's BVH;
//! - chapter 8's room with a finely cut teapot in place of the centre sphere,
//!   through the BVH, against chapter 8's room of spheres alone.
//!
//! The machine is shared: each pair is measured in turn, several times, and the
//! median is printed. The BVHs are built before the clock starts; their build is
//! timed on its own.

use std::time::{Duration, Instant};

use common::Stage;
use common::render::{Watch, render};
use stage8_indirect::Stage8;
use stage13_meshes::Scene;
use stage13_meshes::{Centre, Stage13, in_room};
use stage14_bvh::Bvh;
use stage14_bvh::Stage14;

const SIZE: u32 = 512;

/// Teapot steps of the fine teapot: 32 x 64 x 64 x 2 = 262 144 triangles, less
/// those of no area.
const FINE: u32 = 64;

fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Rays per second of one render of `scene` by `stage`.
fn rays_per_second<S: Stage>(stage: &S, scene: &S::Scene) -> f64 {
    let start = Instant::now();
    let rendered = render(stage, scene, SIZE, SIZE, cores(), &Watch::default())
        .expect("render");
    rendered.rays as f64 / start.elapsed().as_secs_f64()
}

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

/// Medians of `rounds` measurements of `a` and `b`, taken in turn.
fn alternate(
    rounds: usize,
    a: impl Fn() -> f64,
    b: impl Fn() -> f64,
) -> (f64, f64) {
    let (mut first, mut second) = (Vec::new(), Vec::new());
    for _ in 0..rounds {
        first.push(a());
        second.push(b());
    }
    (median(first), median(second))
}

fn build_time(scene: &Scene) -> Duration {
    let times: Vec<f64> = (0..7)
        .map(|_| {
            let start = Instant::now();
            let bvh = Bvh::build(&scene.meshes[0].triangles);
            let seconds = start.elapsed().as_secs_f64();
            std::hint::black_box(bvh);
            seconds
        })
        .collect();
    Duration::from_secs_f64(median(times))
}

fn main() {
    let samples = |n| stage9_paths(n);
    // The bunny in the course's room (chapter 14's scene), one path per pixel.
    let brute = Stage13 {
        centre: Centre::Bunny,
        chapter12: samples(1),
        ..Stage13::default()
    };
    let bvh = Stage14 {
        chapter13: brute,
        mistake: None,
        plain: true, // chapter 14's own code
    };
    let bunny = brute.scene(); // chapter 13's: no trees
    let triangles = bunny.meshes[0].triangles.triangles.len();
    let built = bvh.with_bvhs(&bunny);
    let build = build_time(&bunny);
    println!(
        "bunny: {triangles} triangles, BVH built in {build:.2?} (median of 7)"
    );
    let (brute_rate, bvh_rate) = alternate(
        3,
        || rays_per_second(&brute, &bunny),
        || rays_per_second(&bvh, &built),
    );
    println!(
        "bunny, {SIZE} x {SIZE}, 5 bounces, 1 path per pixel: brute force {:.3} Mrays/s, BVH {:.2} Mrays/s: {:.0} times faster",
        brute_rate / 1e6,
        bvh_rate / 1e6,
        bvh_rate / brute_rate
    );

    // Chapter 8's room, and the same room with the fine teapot in the middle.
    let plain_room = stage8_indirect::scene();
    let room = stage8_indirect::PackedScene::new(plain_room.clone());
    let spheres = stage9_antialiasing::Scene {
        earlier: plain_room,
        filter: common::Filter::Centre,
    };
    let room13 = in_room(spheres.clone(), Centre::Sphere, None);
    let teapot = in_room(spheres, Centre::Teapot, Some(FINE));
    let triangles = teapot.meshes[0].triangles.triangles.len();
    let stage = Stage14 {
        chapter13: Stage13 {
            chapter12: samples(4),
            ..Stage13::default()
        },
        mistake: None,
        plain: true,
    };
    let build = build_time(&teapot);
    let teapot = stage.with_bvhs(&teapot);
    println!(
        "teapot of {FINE} steps: {triangles} triangles, BVH built in {build:.2?}"
    );
    let plain = Stage8 {
        samples: 4,
        plain: true,
        ..Stage8::default()
    };
    let (room_rate, teapot_rate) = alternate(
        5,
        || rays_per_second(&plain, &room),
        || rays_per_second(&stage, &teapot),
    );
    let (room14_rate, fast_rate) = alternate(
        5,
        || rays_per_second(&stage, &room13),
        || {
            let fast = Stage8 {
                samples: 4,
                ..Stage8::default()
            };
            rays_per_second(&fast, &room)
        },
    );
    println!(
        "chapter 8's room, 4 paths per pixel: chapter 8's plain code {:.2} Mrays/s, chapter 14's code {:.2} Mrays/s, chapter 8's fast engine {:.2} Mrays/s",
        room_rate / 1e6,
        room14_rate / 1e6,
        fast_rate / 1e6
    );
    println!(
        "the room with the teapot, through the BVH: {:.2} Mrays/s, {:.2} of the room's plain rate, {:.2} of chapter 14's own rate on the room",
        teapot_rate / 1e6,
        teapot_rate / room_rate,
        teapot_rate / room14_rate
    );
}

/// Chapter 12's stage with `samples` paths per pixel and chapter 12's other
/// defaults.
fn stage9_paths(samples: u32) -> stage12_fresnel::Stage12 {
    let mut stage = stage12_fresnel::Stage12::default();
    stage.chapter11.paths.samples = samples;
    stage
}
