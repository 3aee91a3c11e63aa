//! The figures of the book: which stage makes each, with which arguments, and how to render
//! them. The arguments are parsed by each stage's own command line ([`StageCommand`]), so a
//! figure is exactly what `cargo run --release -p <stage> -- <arguments>` writes.

pub mod convergence;
pub mod manifest;

use std::time::Instant;

use common::cli::StageCommand;
use common::hash::pixel_hash;
use common::render::{self, Watch};
use common::{Image, Stage};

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
    match figure.stage {
        "stage1_light" => render_with::<stage1_light::Options>(figure, threads),
        "stage2_spheres" => render_with::<stage2_spheres::Options>(figure, threads),
        "stage3_colors" => render_with::<stage3_colors::Options>(figure, threads),
        "stage4_shadows" => render_with::<stage4_shadows::Options>(figure, threads),
        "stage5_mirror" => render_with::<stage5_mirror::Options>(figure, threads),
        "stage6_refraction" => render_with::<stage6_refraction::Options>(figure, threads),
        "stage7_gamma" => render_with::<stage7_gamma::Options>(figure, threads),
        "stage8_indirect" => render_with::<stage8_indirect::Options>(figure, threads),
        other => Err(FigureError(format!(
            "{}: no stage called {other}",
            figure.file
        ))),
    }
}

fn render_with<C: StageCommand>(figure: &Figure, threads: usize) -> Result<Rendered, FigureError> {
    let args = std::iter::once(figure.stage).chain(figure.arguments.split_whitespace());
    let command =
        C::try_parse_from(args).map_err(|e| FigureError(format!("{}: {e}", figure.file)))?;
    let (stage, common) = (command.stage(), command.common());
    let scene = stage.scene();
    let start = Instant::now();
    let rendered = render::render(
        &stage,
        &scene,
        common.width,
        common.height,
        threads,
        &Watch::default(),
    )
    .map_err(|e| FigureError(format!("{}: {e}", figure.file)))?;
    let seconds = start.elapsed().as_secs_f64();
    let hash = pixel_hash(
        common.width,
        common.height,
        &rendered.image.to_rgb8(scene.gamma),
    );
    Ok(Rendered {
        image: rendered.image,
        gamma: scene.gamma,
        hash,
        seconds,
        rays: rendered.rays,
    })
}

/// The number of cores, the figures' number of threads.
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
