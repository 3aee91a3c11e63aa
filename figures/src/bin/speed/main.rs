//! `cargo run --release -p figures --bin speed -- --book`: the time of one pass
//! over the image of each stage's own figure at 512 x 512, the chapter's plain code
//! beside the fast engine where a stage has one, measured in one run, alternating
//! the two. Writes the table to `book/src/figures/speed.md` (Appendix A) and prints
//! it.
//!
//! A pass is one path per pixel: the time of a render divided by its samples per
//! pixel. Each measurement is the median of `--repeat` rounds; the machine is
//! shared, so each round renders every stage and engine in turn, rather than one
//! stage's renders one after the other. The table ends with the ratio of the
//! fast engines' passes, chapter 14's figure scene against chapter 8's.
//!
//! With `--growth`, instead: how the fast engine's time per pass, its tree's build
//! and the peak memory grow with a mesh's triangles (`growth.rs`). With `--costs`:
//! what each of Part II's features adds to a pass, from Figure 12's room to chapter
//! 14's figure scene (`costs.rs`).

mod costs;
mod growth;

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

    /// Instead, measure how the fast engine's time per pass and memory grow with a
    /// mesh's triangles, up to ten million (book/src/figures/growth.md with --book)
    #[arg(long, conflicts_with = "costs")]
    growth: bool,

    /// Instead, measure what each of Part II's features adds to a pass of the fast
    /// engine, from Figure 12's room to chapter 14's figure scene
    /// (book/src/figures/costs.md with --book)
    #[arg(long)]
    costs: bool,
}

fn main() -> ExitCode {
    let options: Options = common::cli::parse();
    let (table, file) = if options.growth {
        (growth::table(figures::cores()), "growth.md")
    } else if options.costs {
        (costs::table(options.repeat, options.samples), "costs.md")
    } else {
        (run(&options), "speed.md")
    };
    match table {
        Ok(table) => {
            print!("{table}");
            if !options.book {
                return ExitCode::SUCCESS;
            }
            let out = PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../book/src/figures"
            ))
            .join(file);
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
    let mut fast_of = std::collections::HashMap::new();
    for measured in all {
        let name = measured.stage.name;
        let times: Vec<f64> = measured.times.into_iter().map(median).collect();
        if let [_, fast] = times.as_slice() {
            fast_of.insert(name, *fast);
        }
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
    if let (Some(chapter8), Some(chapter14)) =
        (fast_of.get("stage8_indirect"), fast_of.get("stage14_bvh"))
    {
        table.push_str(&format!(
            "\nBy the fast engines, a pass of chapter 14's figure scene takes {:.2} times a pass of \
             chapter 8's (Figure 12's scene).\n",
            chapter14 / chapter8
        ));
    }
    Ok(table)
}
