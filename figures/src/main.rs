//! `cargo run --release -p figures -- --book`: renders every figure of the book at
//! 512 x 512 into `book/src/figures/`, with the manifest (`manifest.json`, `manifest.md`),
//! the table of render times of chapter 8 (`times.md`), its convergence plot
//! (`convergence.svg`), and the diagrams (`diagrams/*.svg`).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::Parser;
use common::output::{self, Format};
use figures::convergence;
use figures::manifest::{Entry, Manifest};
use figures::{FIGURES, cores, render};

/// Renders the figures of the book, their manifest, and the convergence plot of
/// chapter 8: about eight minutes on two cores (`--only FILE` for one figure).
/// `--book` writes them into the book
/// (book/src/figures/), `--out DIR` into another folder.
#[derive(Parser)]
#[command(name = "figures", version)]
#[command(group(clap::ArgGroup::new("where").required(true).args(["book", "out"])))]
struct Options {
    /// Write into the book's folder of figures, book/src/figures/
    #[arg(long)]
    book: bool,

    /// Write into this folder instead
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,

    /// Render only the figures with these file names (the others keep their
    /// manifest entries)
    #[arg(long, value_name = "FILE")]
    only: Vec<String>,

    /// Do not measure the convergence of chapter 8 (it takes about a minute)
    #[arg(long)]
    no_convergence: bool,

    /// Write only the diagrams (`diagrams/*.svg`, well under a second), not the
    /// figures
    #[arg(long)]
    diagrams_only: bool,
}

fn main() -> ExitCode {
    let options: Options = common::cli::parse();
    match run(&options) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(options: &Options) -> Result<(), Box<dyn std::error::Error>> {
    let book = Path::new(env!("CARGO_MANIFEST_DIR")).join("../book/src/figures");
    let out = options.out.as_ref().unwrap_or(&book);
    if !out.is_dir() {
        return Err(format!("{} is not a folder", out.display()).into());
    }
    for name in &options.only {
        if !FIGURES.iter().any(|f| f.file == *name) {
            return Err(format!("--only {name}: no such figure").into());
        }
    }
    for file in figures::diagrams::write_all(out)? {
        println!("{}/{file} written", figures::diagrams::FOLDER);
    }
    // The convergence plot is drawn again from the measurements kept beside it.
    if let Ok(text) = std::fs::read_to_string(out.join("convergence.json")) {
        let kept: convergence::Convergence = serde_json::from_str(&text)?;
        convergence::plot(&kept, &out.join("convergence.svg"))?;
        println!("convergence.svg written");
    }
    if options.diagrams_only {
        return Ok(());
    }
    let manifest_path = out.join("manifest.json");
    let previous: Option<Manifest> = std::fs::read_to_string(&manifest_path)
        .ok()
        .and_then(|text| serde_json::from_str(&text).ok());
    let threads = cores();
    let here = figures::machine();
    // Figures made again alone keep the others' times, and say where theirs were
    // measured if it was elsewhere.
    let machine = match (&previous, options.only.is_empty()) {
        (Some(previous), false) => previous.machine.clone(),
        _ => here.clone(),
    };
    let mut entries = Vec::new();
    for figure in FIGURES.iter() {
        let wanted = options.only.is_empty()
            || options.only.iter().any(|f| f == figure.file);
        if !wanted {
            if let Some(entry) = previous
                .as_ref()
                .and_then(|m| m.figures.iter().find(|e| e.file == figure.file))
            {
                entries.push(entry.clone());
            }
            continue;
        }
        let rendered = render(figure, threads)?;
        let path = out.join(figure.file);
        if let Some(folder) = path.parent() {
            std::fs::create_dir_all(folder)?;
        }
        let display = figures::stages::display(rendered.gamma);
        output::write(&path, &rendered.image, Format::Png, display)?;
        println!(
            "{}: {} in {:.3} s ({})",
            figure.file,
            figure.command(),
            rendered.seconds,
            rendered.hash
        );
        entries.push(Entry {
            file: figure.file.to_string(),
            report: figure.report,
            caption: figure.caption.to_string(),
            stage: figure.stage.to_string(),
            arguments: figure.arguments.to_string(),
            command: figure.command(),
            width: rendered.image.width(),
            height: rendered.image.height(),
            pixels: rendered.hash,
            seconds: rendered.seconds,
            rays: rendered.rays,
            machine: (here != machine).then(|| here.clone()),
            by: rendered.by.map(str::to_string),
        });
    }
    let manifest = Manifest {
        machine,
        figures: entries,
    };
    write_text(
        &manifest_path,
        &(serde_json::to_string_pretty(&manifest)? + "\n"),
    )?;
    write_text(&out.join("manifest.md"), &manifest.to_markdown())?;
    write_text(&out.join("times.md"), &times(&manifest))?;
    if !options.no_convergence {
        let measured = convergence::measure(threads, |line| println!("{line}"));
        write_text(
            &out.join("convergence.json"),
            &(serde_json::to_string_pretty(&measured)? + "\n"),
        )?;
        write_text(&out.join("convergence.md"), &measured.to_markdown())?;
        convergence::plot(&measured, &out.join("convergence.svg"))?;
        println!("convergence.svg written");
    }
    Ok(())
}

/// The table of chapter 8's render times beside the report's.
fn times(manifest: &Manifest) -> String {
    let report = [
        (1, "19.3 s"),
        (10, "201.7 s"),
        (100, "1982.8 s"),
        (1000, "not given"),
    ];
    let mut text = String::from(
        "| samples per pixel, n | this course, 512 x 512 | seconds per sample | the report |\n|---|---|---|---|\n",
    );
    for (n, theirs) in report {
        let arguments = format!("--samples {n}");
        if let Some(e) = manifest
            .figures
            .iter()
            .find(|e| e.stage == "stage8_indirect" && e.arguments == arguments)
        {
            text.push_str(&format!(
                "| {n} | {:.2} s | {:.4} | {theirs} |\n",
                e.seconds,
                e.seconds / f64::from(n)
            ));
        }
    }
    text.push_str(&format!("\nThis course's times: {}.\n", manifest.machine));
    text
}

fn write_text(path: &Path, text: &str) -> std::io::Result<()> {
    figures::write::atomically(path, text.as_bytes())
}
