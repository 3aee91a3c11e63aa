//! How chapter 8's estimate converges: the error of an image of n samples per pixel
//! against a reference of many more, for n from 1 to 1000, and the plot of it
//! beside `1 / sqrt(n)`.

use std::path::Path;
use std::time::Instant;

use common::render::{Watch, render};
use common::{Image, Stage};
use plotters::prelude::*;
use serde::{Deserialize, Serialize};
use stage8_indirect::Stage8;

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

/// Draws the measured errors on log-log axes, with the line `e1 / sqrt(n)` through
/// the first.
pub fn plot(
    convergence: &Convergence,
    path: &Path,
) -> Result<(), Box<dyn std::error::Error>> {
    let points: Vec<(f64, f64)> = convergence
        .points
        .iter()
        .map(|p| (f64::from(p.samples), p.rms_error))
        .collect();
    let first = points.first().ok_or("no points")?.1;
    let last = points.last().ok_or("no points")?;
    let (y_low, y_high) = (last.1 / 2.0, first * 2.0);
    let mut svg = String::new();
    let root = SVGBackend::with_string(&mut svg, (640, 440)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Error against a 16384-sample reference (128 x 128)",
            ("sans-serif", 18),
        )
        .margin(16)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(
            (1f64..1000f64).log_scale(),
            (y_low..y_high).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("samples per pixel, n")
        .y_desc("RMS error (linear radiance)")
        .draw()?;
    let line: Vec<(f64, f64)> = (0..=30)
        .map(|i| libm::pow(10.0, f64::from(i) / 10.0))
        .map(|n| (n, first / n.sqrt()))
        .collect();
    // A wide pale band under the measured line, which follows it so closely that a
    // thin one would be hidden.
    let band = RGBColor(255, 150, 150).stroke_width(8);
    chart
        .draw_series(LineSeries::new(line, band))?
        .label("1 / sqrt(n), through n = 1")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], band));
    chart
        .draw_series(LineSeries::new(points.clone(), BLUE.stroke_width(2)))?
        .label("measured")
        .legend(|(x, y)| {
            PathElement::new(vec![(x, y), (x + 20, y)], BLUE.stroke_width(2))
        });
    chart.draw_series(points.iter().map(|&p| Circle::new(p, 3, BLUE.filled())))?;
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE)
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    drop(chart);
    drop(root);
    crate::write::atomically(path, svg.as_bytes())?;
    Ok(())
}
