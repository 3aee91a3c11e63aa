//! The cost of Figure 12: one pass of a path per pixel over 512 x 512 pixels, five
//! bounces, no Russian roulette, on every core. Figure 12 is a thousand such
//! passes.
//!
//! Run with `cargo bench -p stage8_indirect`. Each iteration renders 16 samples per
//! pixel (one batch of paths side by side, as in a 1000-sample render); divan
//! reports the time of one iteration and, as throughput, samples (passes) per
//! second.

use common::Stage;
use common::render::{Watch, render};
use divan::Bencher;
use divan::counter::ItemsCount;
use stage8_indirect::Stage8;

const SAMPLES: u32 = 16;

fn main() {
    divan::main();
}

fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

#[divan::bench(sample_count = 5, sample_size = 1)]
fn figure_12_passes(bencher: Bencher) {
    let stage = Stage8 {
        samples: SAMPLES,
        ..Stage8::default()
    };
    let scene = stage.scene();
    bencher
        .counter(ItemsCount::new(SAMPLES))
        .bench(|| render(&stage, &scene, 512, 512, cores(), &Watch::default()));
}

#[divan::bench(sample_count = 5, sample_size = 1)]
fn figure_12_passes_one_thread(bencher: Bencher) {
    let stage = Stage8 {
        samples: SAMPLES,
        ..Stage8::default()
    };
    let scene = stage.scene();
    bencher
        .counter(ItemsCount::new(SAMPLES))
        .bench(|| render(&stage, &scene, 512, 512, 1, &Watch::default()));
}
