//! `cargo run --release -p figures --bin speed -- --book`: the time of one pass over the
//! image of each stage's own figure at 512 x 512, the chapter's plain code beside
//! the fast engine where a stage has one, measured in one run, alternating the two.
//! Writes the table to `book/src/figures/speed.md` (Appendix A) and prints it.
//!
//! A pass is one path per pixel: the time of a render divided by its samples per
//! pixel. Each measurement is the median of `--repeat` renders; the machine is
//! shared, so the two engines are measured in turn, render after render, rather
//! than one after the other.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser;
use figures::stages::{STAGES, StageEntry};

/// Times each stage's figure, plain and fast.
#[derive(Parser)]
#[command(name = "speed")]
struct Options {
    /// Renders per measurement (the median is kept)
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u32).range(1..=100))]
    repeat: u32,

    /// Samples per pixel for the stages that take them (a pass is a render over
    /// them)
    #[arg(long, default_value_t = 16, value_parser = clap::value_parser!(u32).range(1..=1000))]
    samples: u32,

    /// Also write the table into the book, book/src/figures/speed.md (Appendix A)
    #[arg(long)]
    book: bool,
}

fn main() -> ExitCode {
    let options: Options = common::cli::parse();
    match run(&options) {
        Ok(table) => {
            print!("{table}");
            if !options.book {
                return ExitCode::SUCCESS;
            }
            let out = PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../book/src/figures/speed.md"
            ));
            match std::fs::write(&out, &table) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("error: cannot write {}: {e}", out.display());
                    ExitCode::FAILURE
                }
            }
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Seconds per pass of `stage` with `arguments`, for each of the `engines` (extra
/// arguments), rendered in turn `repeat` times; the median of each.
fn passes(
    stage: &StageEntry,
    arguments: &[&str],
    engines: &[&[&str]],
    repeat: u32,
    samples: u32,
) -> Result<Vec<f64>, figures::FigureError> {
    let threads = figures::cores();
    let mut times = vec![Vec::new(); engines.len()];
    for _ in 0..repeat {
        for (engine, extra) in engines.iter().enumerate() {
            let all: Vec<&str> =
                arguments.iter().chain(extra.iter()).copied().collect();
            let rendered = stage.render(&all, threads)?;
            times[engine].push(rendered.seconds / f64::from(samples));
        }
    }
    Ok(times
        .into_iter()
        .map(|mut t| {
            t.sort_by(f64::total_cmp);
            t[t.len() / 2]
        })
        .collect())
}

fn run(options: &Options) -> Result<String, Box<dyn std::error::Error>> {
    let samples = options.samples.to_string();
    let mut table = String::from(
        "| stage | the chapter's code | the fast engine | ratio |\n|---|---|---|---|\n",
    );
    for stage in STAGES {
        let mut arguments = vec![];
        let mut per_pass = 1;
        if stage.accepts(&["--samples", "1"]) {
            arguments.extend(["--samples", samples.as_str()]);
            per_pass = options.samples;
        }
        let engines: &[&[&str]] = if stage.fast_engine {
            &[&["--plain"], &[]]
        } else {
            &[&[]]
        };
        let times = passes(stage, &arguments, engines, options.repeat, per_pass)?;
        let row = match times.as_slice() {
            [plain, fast] => format!(
                "| `{}` | {plain:.4} s | {fast:.4} s | {:.1} |\n",
                stage.name,
                plain / fast
            ),
            _ => format!("| `{}` | {:.4} s | | |\n", stage.name, times[0]),
        };
        eprint!("{row}");
        table.push_str(&row);
    }
    table.push_str(&format!(
        "\nSeconds per pass at 512 x 512 (one path per pixel; a render of {} samples divided by {}), \
         median of {} renders, the engines measured in turn; {}.\n",
        options.samples,
        options.samples,
        options.repeat,
        figures::machine()
    ));
    Ok(table)
}
