//! How chapter 8's estimate converges: the error of an image of n samples per pixel
//! against a reference of many more, for n from 1 to 1000, and the plot of it
//! beside `1 / sqrt(n)`.

use std::path::Path;
use std::time::Instant;

use common::glam::DVec2;
use common::render::{Watch, render};
use common::{Image, Stage};
use serde::{Deserialize, Serialize};
use stage8_indirect::Stage8;

use crate::diagrams::style::{BLUE, GREY, INK, LABEL, NOTE, WIDTH};
use crate::diagrams::svg::{Anchor, Colour, Pen, Svg};

/// Width and height of the images compared (smaller than the figures, so that the
/// reference, with its many samples, takes under a minute).
pub const SIZE: u32 = 128;

/// Samples per pixel of the reference.
pub const REFERENCE_SAMPLES: u32 = 16384;

/// The sample counts measured.
pub const SERIES: [u32; 10] = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000];

/// The measured convergence.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Convergence {
    /// Width and height of the images.
    pub size: u32,
    /// Samples per pixel of the reference, rendered with another seed than the
    /// series.
    pub reference_samples: u32,
    /// One point per sample count.
    pub points: Vec<Point>,
}

/// The error at one sample count.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Point {
    /// Samples per pixel.
    pub samples: u32,
    /// Root mean square difference from the reference, over pixels and channels, in
    /// linear radiance.
    pub rms_error: f64,
    /// Render time of the image, seconds.
    pub seconds: f64,
}

impl Convergence {
    /// The measurements as a Markdown table, with the error times `sqrt(n)`, which
    /// is constant when the error falls as `1 / sqrt(n)`.
    pub fn to_markdown(&self) -> String {
        let mut text = String::from(
            "| samples per pixel, n | RMS error | error x sqrt(n) | render time |\n|---|---|---|---|\n",
        );
        for p in &self.points {
            text.push_str(&format!(
                "| {} | {:.5} | {:.4} | {:.3} s |\n",
                p.samples,
                p.rms_error,
                p.rms_error * f64::from(p.samples).sqrt(),
                p.seconds
            ));
        }
        text.push_str(&format!(
            "\nAt {0} x {0}, against a reference of {1} samples per pixel rendered with another seed; \
             the reference's own error, about {2:.5}, lifts the last points a little.\n",
            self.size,
            self.reference_samples,
            self.points.first().map_or(0.0, |p| p.rms_error) / f64::from(self.reference_samples).sqrt(),
        ));
        text
    }
}

fn image(samples: u32, seed: u64, threads: usize) -> (Image, f64) {
    let stage = Stage8 {
        samples,
        seed,
        ..Stage8::default()
    };
    let scene = stage.scene();
    let start = Instant::now();
    let rendered = render(&stage, &scene, SIZE, SIZE, threads, &Watch::default())
        .expect("render");
    (rendered.image, start.elapsed().as_secs_f64())
}

fn rms_difference(a: &Image, b: &Image) -> f64 {
    let squares: f64 = a
        .pixels()
        .iter()
        .flatten()
        .zip(b.pixels().iter().flatten())
        .map(|(&x, &y)| {
            let d = f64::from(x) - f64::from(y);
            d * d
        })
        .sum();
    (squares / (a.pixels().len() * 3) as f64).sqrt()
}

/// Renders the reference and the series, and measures the error of each.
pub fn measure(threads: usize, mut progress: impl FnMut(&str)) -> Convergence {
    progress(&format!(
        "convergence: reference, {REFERENCE_SAMPLES} samples at {SIZE} x {SIZE}"
    ));
    let (reference, _) = image(REFERENCE_SAMPLES, 1, threads);
    let points = SERIES
        .iter()
        .map(|&samples| {
            let (image, seconds) = image(samples, 0, threads);
            let rms_error = rms_difference(&image, &reference);
            progress(&format!(
                "convergence: n = {samples}, RMS error {rms_error:.5}"
            ));
            Point {
                samples,
                rms_error,
                seconds,
            }
        })
        .collect();
    Convergence {
        size: SIZE,
        reference_samples: REFERENCE_SAMPLES,
        points,
    }
}

/// The plot's axes: samples per pixel from 1 to 1000, the error from 0.001 to 0.2,
/// both on logarithmic scales.
const X_RANGE: (f64, f64) = (1.0, 1000.0);
const Y_RANGE: (f64, f64) = (0.001, 0.2);

/// The labelled ticks: 1, 2 and 5 in every decade.
const X_TICKS: [f64; 10] =
    [1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0];
const Y_TICKS: [f64; 8] = [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2];

/// The plot's area in the picture: its top-left corner and size.
const CORNER: DVec2 = DVec2::new(96.0, 20.0);
const AREA: DVec2 = DVec2::new(520.0, 340.0);

/// The picture's point of (n, error), on the logarithmic axes.
fn plot_point(n: f64, error: f64) -> DVec2 {
    let along = |v: f64, (low, high): (f64, f64)| {
        (libm::log10(v) - libm::log10(low)) / (libm::log10(high) - libm::log10(low))
    };
    DVec2::new(
        CORNER.x + along(n, X_RANGE) * AREA.x,
        CORNER.y + (1.0 - along(error, Y_RANGE)) * AREA.y,
    )
}

/// A tick's label: `1`, `20`, `0.005`, as short as the number allows.
fn tick_label(v: f64) -> String {
    let text = format!("{v:.3}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    text.to_string()
}

/// The measured errors on log-log axes, with the line `e1 / sqrt(n)` through the
/// first, as an SVG picture (the same bytes for the same measurements).
pub fn plot_svg(convergence: &Convergence) -> String {
    let mut svg = Svg::new(
        WIDTH,
        432.0,
        "RMS error of chapter 8's image against the number of samples per pixel, on log-log axes, beside the line 1 / sqrt(n) through the first point",
    );
    let grid = Pen::solid(GREY, 0.5);
    let axis = Pen::solid(INK, 1.6);
    for x in X_TICKS {
        svg.line(plot_point(x, Y_RANGE.0), plot_point(x, Y_RANGE.1), &grid);
        svg.text(
            plot_point(x, Y_RANGE.0) + DVec2::new(0.0, 24.0),
            &tick_label(x),
            &NOTE.anchor(Anchor::Middle),
        );
    }
    for y in Y_TICKS {
        svg.line(plot_point(X_RANGE.0, y), plot_point(X_RANGE.1, y), &grid);
        svg.text(
            plot_point(X_RANGE.0, y) + DVec2::new(-10.0, 6.0),
            &tick_label(y),
            &NOTE.anchor(Anchor::End),
        );
    }
    svg.line(
        plot_point(X_RANGE.0, Y_RANGE.0),
        plot_point(X_RANGE.1, Y_RANGE.0),
        &axis,
    );
    svg.line(
        plot_point(X_RANGE.0, Y_RANGE.0),
        plot_point(X_RANGE.0, Y_RANGE.1),
        &axis,
    );
    svg.text(
        DVec2::new(CORNER.x + AREA.x / 2.0, CORNER.y + AREA.y + 56.0),
        "samples per pixel, n",
        &LABEL.anchor(Anchor::Middle),
    );
    svg.text_turned(
        DVec2::new(24.0, CORNER.y + AREA.y / 2.0),
        std::f64::consts::FRAC_PI_2,
        "RMS error",
        &LABEL.anchor(Anchor::Middle),
    );
    if let Some(first) = convergence.points.first() {
        // A wide pale band under the measured line, which follows it so closely
        // that a thin one would be hidden.
        let line: Vec<DVec2> = (0..=30)
            .map(|i| libm::pow(10.0, f64::from(i) / 10.0))
            .map(|n| plot_point(n, first.rms_error / libm::sqrt(n)))
            .collect();
        svg.polyline(&line, &Pen::solid(BAND, 9.0));
    }
    let measured: Vec<DVec2> = convergence
        .points
        .iter()
        .map(|p| plot_point(f64::from(p.samples), p.rms_error))
        .collect();
    svg.polyline(&measured, &Pen::solid(BLUE, 2.4));
    for &p in &measured {
        svg.dot(p, 4.0, BLUE);
    }
    // The key, in the empty upper right.
    let key = plot_point(60.0, 0.15);
    svg.line(key, key + DVec2::new(36.0, 0.0), &Pen::solid(BAND, 9.0));
    svg.text(
        key + DVec2::new(46.0, 6.0),
        "1 / sqrt(n)",
        &NOTE.colour(INK),
    );
    let key = key + DVec2::new(0.0, 30.0);
    svg.line(key, key + DVec2::new(36.0, 0.0), &Pen::solid(BLUE, 2.4));
    svg.dot(key + DVec2::new(18.0, 0.0), 4.0, BLUE);
    svg.text(key + DVec2::new(46.0, 6.0), "measured", &NOTE.colour(INK));
    svg.finish()
}

/// The pale red of the `1 / sqrt(n)` band.
const BAND: Colour = Colour::hex(0xf4a3a3);

/// Writes [`plot_svg`] to `path`, whole or not at all.
pub fn plot(
    convergence: &Convergence,
    path: &Path,
) -> Result<(), Box<dyn std::error::Error>> {
    crate::write::atomically(path, plot_svg(convergence).as_bytes())?;
    Ok(())
}
