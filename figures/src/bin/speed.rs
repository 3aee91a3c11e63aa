//! `cargo run --release -p figures --bin speed -- --book`: the time of one pass
//! over the image of each stage's own figure at 512 x 512, the chapter's plain code
//! beside the fast engine where a stage has one, measured in one run, alternating
//! the two. Writes the table to `book/src/figures/speed.md` (Appendix A) and prints
//! it.
//!
//! A pass is one path per pixel: the time of a render divided by its samples per
//! pixel. Each measurement is the median of `--repeat` rounds; the machine is
//! shared, so each round renders every stage and engine in turn, rather than one
//! stage's renders one after the other.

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
            match figures::write::atomically(&out, table.as_bytes()) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("error: {e}");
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

/// What is measured: a stage, its arguments, and the engines (extra arguments)
/// compared.
struct Measured<'a> {
    stage: &'a StageEntry,
    arguments: Vec<&'a str>,
    engines: &'static [&'static [&'static str]],
    per_pass: u32,
    times: Vec<Vec<f64>>,
}

/// Renders every measured stage with each of its engines, one after the other,
/// `repeat` rounds: a change of the shared machine's load during the run falls on
/// every stage alike, not on the stages measured while it lasted. Keeps the median
/// of each.
fn measure_in_turn(
    all: &mut [Measured<'_>],
    repeat: u32,
) -> Result<(), figures::FigureError> {
    let threads = figures::cores();
    for _ in 0..repeat {
        for measured in all.iter_mut() {
            for (engine, extra) in measured.engines.iter().enumerate() {
                let arguments: Vec<&str> = measured
                    .arguments
                    .iter()
                    .chain(extra.iter())
                    .copied()
                    .collect();
                let rendered = measured.stage.render(&arguments, threads)?;
                measured.times[engine]
                    .push(rendered.seconds / f64::from(measured.per_pass));
            }
        }
    }
    Ok(())
}

fn median(mut times: Vec<f64>) -> f64 {
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

fn run(options: &Options) -> Result<String, Box<dyn std::error::Error>> {
    let samples = options.samples.to_string();
    let mut all = Vec::new();
    for stage in STAGES {
        let mut arguments = vec![];
        let mut per_pass = 1;
        if stage.name == "stage13_meshes" {
            // Chapter 13 tests every triangle for every ray: one pass of it takes
            // as long as sixteen of the others, so one pass is timed.
            arguments.extend(["--samples", "1"]);
        } else if stage.accepts(&["--samples", "1"]) {
            arguments.extend(["--samples", samples.as_str()]);
            per_pass = options.samples;
        }
        let engines: &'static [&'static [&'static str]] = if stage.fast_engine {
            &[&["--plain"], &[]]
        } else {
            &[&[]]
        };
        all.push(Measured {
            stage,
            arguments,
            engines,
            per_pass,
            times: vec![Vec::new(); engines.len()],
        });
    }
    measure_in_turn(&mut all, options.repeat)?;
    let mut table = String::from(
        "| stage | the chapter's code | the fast engine | ratio |\n|---|---|---|---|\n",
    );
    for measured in all {
        let name = measured.stage.name;
        let times: Vec<f64> = measured.times.into_iter().map(median).collect();
        let row = match times.as_slice() {
            [plain, fast] => format!(
                "| `{name}` | {plain:.4} s | {fast:.4} s | {:.1} |\n",
                plain / fast
            ),
            _ => format!("| `{name}` | {:.4} s | | |\n", times[0]),
        };
        eprint!("{row}");
        table.push_str(&row);
    }
    table.push_str(&format!(
        "\nSeconds per pass at 512 x 512 (one path per pixel; a render of {} samples divided by {}, \
         but for stage 13, timed over one pass), median of {} rounds in which every stage and \
         engine is rendered in turn; {}.\n",
        options.samples,
        options.samples,
        options.repeat,
        figures::machine()
    ));
    Ok(table)
}
