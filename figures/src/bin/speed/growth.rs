//! How the fast engine's cost grows with a mesh's triangles: chapter 14's figure
//! scene (the room with its lamp, lens and filter), its model the bunny or the
//! teapot cut ever finer, up to about ten million triangles. For each: the tree's
//! build, the time of one pass over the image, and the process's peak memory.

use std::time::Instant;

use common::Stage;
use common::render::{Watch, render};
use stage13_meshes::{Centre, Stage13, in_room};
use stage14_bvh::Stage14;

/// The models measured: the bunny, then the teapot of `steps` squares along each
/// side of its 32 patches (2 triangles a square): 16 384, 262 144, 1 048 576 and,
/// with 396 steps, 10 036 224 triangles.
const MODELS: &[(Centre, Option<u32>)] = &[
    (Centre::Bunny, None),
    (Centre::Teapot, Some(16)),
    (Centre::Teapot, Some(64)),
    (Centre::Teapot, Some(128)),
    (Centre::Teapot, Some(396)),
];

/// Paths per pixel of a measured render (a pass is a render over them).
const SAMPLES: u32 = 4;

/// Image size of a measured render.
const SIZE: u32 = 512;

/// The table, one row per model, measured in increasing size so that the peak
/// memory read after each is its own (the kernel's peak is reset before each
/// where it can be, `/proc/self/clear_refs`).
pub fn table(threads: usize) -> Result<String, Box<dyn std::error::Error>> {
    let mut rows = String::from(
        "| model | triangles | tree built in | time per pass | peak memory |\n|---|---|---|---|---|\n",
    );
    for &(centre, detail) in MODELS {
        let _ = std::fs::write("/proc/self/clear_refs", "5");
        let mut stage = Stage14::default();
        stage.chapter13 = Stage13 {
            centre,
            detail,
            ..stage.chapter13
        };
        stage.chapter13.chapter12.chapter11.paths.samples = SAMPLES;
        let chapter13 = &stage.chapter13;
        let room = in_room(chapter13.chapter12.scene(), centre, detail);
        let triangles = room.meshes[0].triangles.triangles.len();
        let start = Instant::now();
        let scene = stage.with_bvhs(&room);
        let build = start.elapsed().as_secs_f64();
        drop(room);
        let start = Instant::now();
        render(&stage, &scene, SIZE, SIZE, threads, &Watch::default())?;
        let pass = start.elapsed().as_secs_f64() / f64::from(SAMPLES);
        let peak = peak_kilobytes().map_or("?".to_string(), |kb| {
            format!("{} MB", unbroken(&figures::spaced(kb / 1000)))
        });
        let name = match (centre, detail) {
            (Centre::Bunny, _) => "the bunny".to_string(),
            (_, Some(steps)) => format!("the teapot, {steps} steps"),
            _ => "the teapot".to_string(),
        };
        let row = format!(
            "| {name} | {} | {build:.3} s | {pass:.4} s | {peak} |\n",
            unbroken(&figures::spaced(triangles as u64))
        );
        eprint!("{row}");
        rows.push_str(&row);
    }
    rows.push_str(&format!(
        "\nChapter 14's figure scene with its model changed, by the fast engine, {SIZE} x {SIZE}, \
         {SAMPLES} paths per pixel (a pass is a render over them), {threads} threads; the tree \
         built before the clock starts for the pass; peak memory is the process's largest \
         resident set, the earlier models' freed; {}.\n",
        figures::machine()
    ));
    Ok(rows)
}

/// The process's peak resident set, in kB (`VmHWM` of `/proc/self/status`).
fn peak_kilobytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|line| line.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// A spaced number whose groups stay on one line in a table's narrow cell.
fn unbroken(number: &str) -> String {
    number.replace(' ', "\u{a0}")
}
