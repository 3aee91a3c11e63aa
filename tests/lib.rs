//! Helpers for the course's tests: render a stage small, describe the result for a
//! snapshot, and run a stage's binary with bad arguments.

pub mod cli;
pub mod picture;

use std::fmt::Write;

use common::encode::Display;
use common::hash::pixel_hash;
use common::render::{self, Watch};
use common::{CourseScene, Image, SceneFile, Stage};

/// Renders the stage's own scene at `width` x `height` on `threads` threads.
pub fn render<S: Stage>(
    stage: &S,
    width: u32,
    height: u32,
    threads: usize,
) -> Image {
    render_scene(stage, &stage.scene(), width, height, threads)
}

/// Renders `scene` with the stage's shading.
pub fn render_scene<S: Stage>(
    stage: &S,
    scene: &S::Scene,
    width: u32,
    height: u32,
    threads: usize,
) -> Image {
    render::render(stage, scene, width, height, threads, &Watch::default())
        .expect("render")
        .image
}

/// Renders the scene a scene file holds, as the stage's scene type keeps it (for
/// chapter 14 and later: without trees, every triangle tested, the same pixels).
pub fn render_file<S: Stage>(
    stage: &S,
    file: SceneFile,
    width: u32,
    height: u32,
    threads: usize,
) -> Image {
    render_scene(stage, &scene_of::<S::Scene>(file), width, height, threads)
}

/// A chapter's scene of a scene file, its models and pictures read relative to the
/// workspace's root (the built-in ones are read from nowhere).
pub fn scene_of<S: CourseScene>(file: SceneFile) -> S {
    let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    S::from_file(file, &folder).unwrap_or_else(|e| panic!("the scene file: {e}"))
}

/// What a snapshot holds: the stage, its options, the size, the hash of the 8-bit
/// pixels, and a grid of block-average colours, so that a changed snapshot can be
/// read in review.
pub fn snapshot(
    stage: &str,
    options: &str,
    image: &Image,
    display: Display,
) -> String {
    let (width, height) = (image.width(), image.height());
    let rgb8 = image.to_rgb8(display);
    let mut text = String::new();
    let _ = writeln!(text, "stage: {stage}");
    let options = if options.is_empty() {
        "(defaults)"
    } else {
        options
    };
    let _ = writeln!(text, "options: {options}");
    let _ = writeln!(text, "size: {width} x {height}");
    let _ = writeln!(text, "pixels: {}", pixel_hash(width, height, &rgb8));
    let _ = writeln!(
        text,
        "block means, 8 x 8 blocks of 8-bit RGB, top row first:"
    );
    text.push_str(&block_means(&rgb8, width, height, 8));
    text
}

/// The mean 8-bit colour of each block of a `blocks` x `blocks` grid over the
/// image, as hex.
pub fn block_means(rgb8: &[u8], width: u32, height: u32, blocks: u32) -> String {
    let mut text = String::new();
    for by in 0..blocks {
        let (y0, y1) = (by * height / blocks, (by + 1) * height / blocks);
        let mut row = Vec::new();
        for bx in 0..blocks {
            let (x0, x1) = (bx * width / blocks, (bx + 1) * width / blocks);
            let mut sum = [0u64; 3];
            let mut count = 0u64;
            for y in y0..y1 {
                for x in x0..x1 {
                    let i = 3 * (y as usize * width as usize + x as usize);
                    for c in 0..3 {
                        sum[c] += u64::from(rgb8[i + c]);
                    }
                    count += 1;
                }
            }
            let mean = sum.map(|s| (s + count / 2) / count.max(1));
            row.push(format!("{:02x}{:02x}{:02x}", mean[0], mean[1], mean[2]));
        }
        let _ = writeln!(text, "  {}", row.join(" "));
    }
    text
}
