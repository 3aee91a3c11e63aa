//! The figures of the book: which stage makes each, with which arguments, and how
//! to render them. The arguments are parsed by each stage's own command line
//! ([`StageCommand`]), so a figure is exactly what
//! `cargo run --release -p <stage> -- <arguments>` writes.

pub mod convergence;
pub mod diagrams;
pub mod listings;
pub mod manifest;
pub mod pages;
mod prepared;
mod sooner;
pub mod stages;
pub mod write;

use std::sync::LazyLock;

use common::Image;

pub use common::course::Figure;

/// Every figure, in the book's order: chapter by chapter, as the course's list of
/// stages ([`stages::STAGES`]) gives them, each chapter's figures as its crate's
/// `chapter.rs` lists them (the report's, this course's own, the pictures of the
/// chapter's classic mistakes).
pub static FIGURES: LazyLock<Vec<Figure>> = LazyLock::new(|| {
    stages::STAGES
        .iter()
        .flat_map(|stage| stage.chapter.figures.iter().copied())
        .collect()
});

/// A rendered figure.
#[derive(Debug)]
pub struct Rendered {
    /// The linear image.
    pub image: Image,
    /// The gamma it is written for.
    pub gamma: f64,
    /// The hash of its 8-bit pixels.
    pub hash: String,
    /// Render time, seconds (the rendering alone, as the stage's binary reports
    /// it).
    pub seconds: f64,
    /// Rays traced.
    pub rays: u64,
    /// The later chapter's code that rendered it, when not the stage's own
    /// (`sooner.rs`: the same pixels).
    pub by: Option<&'static str>,
}

/// Why a figure could not be rendered.
#[derive(Debug)]
pub struct FigureError(pub String);

impl std::fmt::Display for FigureError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for FigureError {}

/// Renders the figure on `threads` threads: the pixels its stage's binary renders
/// with its arguments, by the faster way to them where there is one
/// ([`stages::StageEntry::render_sooner`]).
pub fn render(figure: &Figure, threads: usize) -> Result<Rendered, FigureError> {
    let arguments: Vec<&str> = figure.arguments.split_whitespace().collect();
    stages::find(figure.stage)
        .and_then(|stage| stage.render_sooner(&arguments, threads))
        .map_err(|FigureError(why)| FigureError(format!("{}: {why}", figure.file)))
}

/// A short description of this machine: its processor, the threads used, the build.
pub fn machine() -> String {
    let model = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|info| {
            info.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "an unknown processor".to_string());
    format!("{model}, {} threads, release build", cores())
}

/// A count as the book writes it: digits in groups of three, a space between, from
/// five digits on (`4176`, `16 702`, `262 144`).
pub fn spaced(n: u64) -> String {
    let text = n.to_string();
    if text.len() < 5 {
        return text;
    }
    let mut out = String::new();
    for (k, c) in text.chars().enumerate() {
        if k > 0 && (text.len() - k).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

/// The number of cores, the figures' number of threads.
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
