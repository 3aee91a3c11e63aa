//! The book's numbers that only a render at full size can give, recomputed: each is
//! rendered here as the book's command says, written as the book writes it, and
//! looked for on its page. The numbers a quick computation gives are checked by
//! `tests/numbers.rs` on every test run; these take minutes, so they are a script:
//!
//!     cargo run --release -p figures --bin numbers
//!
//! It prints each number and whether its page says it, and exits 1 if one does not.

use std::path::Path;
use std::process::ExitCode;

use figures::{cores, spaced, stages};

/// Renders `stage` with `arguments` and returns its 8-bit pixels and linear mean.
fn render(
    stage: &str,
    arguments: &str,
) -> Result<(Vec<u8>, common::glam::DVec3), String> {
    let arguments: Vec<&str> = arguments.split_whitespace().collect();
    let rendered =
        stages::render(stage, &arguments, cores()).map_err(|e| e.to_string())?;
    Ok((
        rendered
            .image
            .to_rgb8(figures::stages::display(rendered.gamma)),
        rendered.image.mean(),
    ))
}

/// How two 8-bit images differ: the pixels that differ in any channel, their mean
/// value in `b` over their mean value in `a`, and the largest step of a channel.
fn change(a: &[u8], b: &[u8]) -> (usize, f64, u8) {
    let (mut pixels, mut sum_a, mut sum_b, mut largest) = (0, 0u64, 0u64, 0u8);
    for (pa, pb) in a.chunks(3).zip(b.chunks(3)) {
        if pa != pb {
            pixels += 1;
            sum_a += pa.iter().map(|&v| u64::from(v)).sum::<u64>();
            sum_b += pb.iter().map(|&v| u64::from(v)).sum::<u64>();
            for (x, y) in pa.iter().zip(pb) {
                largest = largest.max(x.abs_diff(*y));
            }
        }
    }
    let ratio = if sum_a == 0 {
        1.0
    } else {
        sum_b as f64 / sum_a as f64
    };
    (pixels, ratio, largest)
}

fn on_page(page: &str, text: &str) -> bool {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../book/src")
        .join(page);
    std::fs::read_to_string(path)
        .map(|t| {
            t.split_whitespace()
                .collect::<Vec<_>>()
                .join(" ")
                .contains(text)
        })
        .unwrap_or(false)
}

fn main() -> ExitCode {
    let mut numbers: Vec<(&str, String)> = Vec::new();
    let mut failed = false;
    let mut run =
        |what: &str, f: &dyn Fn() -> Result<(&'static str, String), String>| {
            eprintln!("{what}...");
            match f() {
                Ok(number) => numbers.push(number),
                Err(why) => {
                    eprintln!("error: {what}: {why}");
                    failed = true;
                }
            }
        };
    run("chapter 13, a ray through the plane", &|| {
        let base =
            "--lamp-radius 0 --aperture 0 --samples 8 --width 256 --height 256";
        let (right, _) = render("stage13_meshes", base)?;
        let (wrong, _) = render(
            "stage13_meshes",
            &format!("{base} --mistake through-the-plane"),
        )?;
        let (pixels, ratio, largest) = change(&right, &wrong);
        Ok((
            "chapter13-meshes.md",
            format!(
                "{} of the {} pixels differ, {:.1} % brighter where they do, by at most {largest}",
                spaced(pixels as u64),
                spaced((right.len() / 3) as u64),
                100.0 * (ratio - 1.0)
            ),
        ))
    });
    run(
        "chapter 13, Exercise 2: the offset along the smooth normal",
        &|| {
            let (right, _) = render("stage13_meshes", "--samples 4")?;
            let (wrong, _) =
                render("stage13_meshes", "--samples 4 --mistake smooth-offset")?;
            let (pixels, _, largest) = change(&right, &wrong);
            Ok((
                "chapter13-meshes.md",
                format!(
                    "{} of the {} pixels differ ({:.1} %), none by more than {largest} of 255",
                    spaced(pixels as u64),
                    spaced((right.len() / 3) as u64),
                    100.0 * pixels as f64 / (right.len() / 3) as f64
                ),
            ))
        },
    );
    run("chapter 8, 30 bounces instead of 5", &|| {
        let folder = std::env::temp_dir().join("course-numbers");
        std::fs::create_dir_all(&folder).map_err(|e| e.to_string())?;
        let mut scene = stages::find("stage8_indirect")
            .and_then(|s| s.scene())
            .map_err(|e| e.to_string())?;
        scene.bounces = 30;
        let file = folder.join("thirty.json");
        let text = serde_json::to_string(&scene).map_err(|e| e.to_string())?;
        std::fs::write(&file, text).map_err(|e| e.to_string())?;
        let size = "--width 128 --height 128 --samples 1000";
        let (_, five) = render("stage8_indirect", size)?;
        let (_, thirty) = render(
            "stage8_indirect",
            &format!("{size} --scene {}", file.display()),
        )?;
        let more = |k: usize| 100.0 * (thirty[k] / five[k] - 1.0);
        let (low, high) = (
            more(0).min(more(1)).min(more(2)),
            more(0).max(more(1)).max(more(2)),
        );
        Ok((
            "chapter8-indirect.md",
            format!(
                "the image's mean radiance is {low:.1} % to {high:.1} % higher"
            ),
        ))
    });
    let mut missing = 0;
    for (page, text) in &numbers {
        let found = on_page(page, text);
        missing += usize::from(!found);
        println!(
            "{}  {page}: {text}",
            if found { "ok      " } else { "MISSING " }
        );
    }
    if failed || missing > 0 {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}
