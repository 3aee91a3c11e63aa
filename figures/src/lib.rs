//! The figures of the book: which stage makes each, with which arguments, and how to render
//! them. The arguments are parsed by each stage's own command line ([`StageCommand`]), so a
//! figure is exactly what `cargo run --release -p <stage> -- <arguments>` writes.

pub mod convergence;
pub mod diagrams;
pub mod manifest;
pub mod stages;

use common::Image;

/// One figure of the book.
#[derive(Clone, Copy, Debug)]
pub struct Figure {
    /// File name in `book/src/figures/`.
    pub file: &'static str,
    /// The report's figure number ("0" for the flat disc before Figure 1).
    pub number: u32,
    /// The report's caption.
    pub caption: &'static str,
    /// The stage that renders it.
    pub stage: &'static str,
    /// Its arguments, after `cargo run --release -p <stage> --`.
    pub arguments: &'static str,
    /// Quick enough (well under a second) for the tests to render again.
    pub quick: bool,
}

impl Figure {
    /// The command that renders the figure.
    pub fn command(&self) -> String {
        let base = format!("cargo run --release -p {}", self.stage);
        if self.arguments.is_empty() {
            base
        } else {
            format!("{base} -- {}", self.arguments)
        }
    }
}

/// Every figure, in the book's order.
pub const FIGURES: [Figure; 13] = [
    figure(
        "fig00-flat.png",
        0,
        "The step before lighting: a flat disc",
        "stage1_light",
        "--flat",
        true,
    ),
    figure("fig01-light.png", 1, "Light", "stage1_light", "", true),
    figure(
        "fig02-spheres.png",
        2,
        "Light with multiple spheres",
        "stage2_spheres",
        "",
        true,
    ),
    figure(
        "fig03-colors.png",
        3,
        "Light with multiple spheres with different colors",
        "stage3_colors",
        "",
        true,
    ),
    figure(
        "fig04-shadow-acne.png",
        4,
        "Cast shadows (the noisy one)",
        "stage4_shadows",
        "--epsilon 0",
        true,
    ),
    figure(
        "fig05-shadows.png",
        5,
        "Cast shadows without noise",
        "stage4_shadows",
        "",
        true,
    ),
    figure(
        "fig06-mirror.png",
        6,
        "Specular surface",
        "stage5_mirror",
        "",
        true,
    ),
    figure(
        "fig07-refraction.png",
        7,
        "Transparent surface",
        "stage6_refraction",
        "",
        true,
    ),
    figure(
        "fig08-gamma.png",
        8,
        "Transparent surface with gamma correction",
        "stage7_gamma",
        "",
        true,
    ),
    figure(
        "fig09-indirect-1.png",
        9,
        "Indirect lighting, n = 1",
        "stage8_indirect",
        "--samples 1",
        false,
    ),
    figure(
        "fig10-indirect-10.png",
        10,
        "Indirect lighting, n = 10",
        "stage8_indirect",
        "--samples 10",
        false,
    ),
    figure(
        "fig11-indirect-100.png",
        11,
        "Indirect lighting, n = 100",
        "stage8_indirect",
        "--samples 100",
        false,
    ),
    figure(
        "fig12-indirect-1000.png",
        12,
        "Indirect lighting, n = 1000",
        "stage8_indirect",
        "--samples 1000",
        false,
    ),
];

const fn figure(
    file: &'static str,
    number: u32,
    caption: &'static str,
    stage: &'static str,
    arguments: &'static str,
    quick: bool,
) -> Figure {
    Figure {
        file,
        number,
        caption,
        stage,
        arguments,
        quick,
    }
}

/// A rendered figure.
#[derive(Debug)]
pub struct Rendered {
    /// The linear image.
    pub image: Image,
    /// The gamma it is written for.
    pub gamma: f64,
    /// The hash of its 8-bit pixels.
    pub hash: String,
    /// Render time, seconds (the rendering alone, as the stage's binary reports it).
    pub seconds: f64,
    /// Rays traced.
    pub rays: u64,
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

/// Renders the figure on `threads` threads, as its stage's binary would with its arguments.
pub fn render(figure: &Figure, threads: usize) -> Result<Rendered, FigureError> {
    let arguments: Vec<&str> = figure.arguments.split_whitespace().collect();
    stages::render(figure.stage, &arguments, threads)
        .map_err(|FigureError(why)| FigureError(format!("{}: {why}", figure.file)))
}

/// The number of cores, the figures' number of threads.
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
