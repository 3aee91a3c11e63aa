//! Chapter 7: the gamma curves. A display shows a value `v` as about `v^2.2`;
//! chapter 7 writes `v^(1/2.2)` instead of `v` (`stage7_gamma::channel` with
//! `stage7_gamma::GAMMA`), so what is shown is `v` again.

use common::glam::DVec2;
use stage7_gamma::GAMMA;
use stage7_gamma::channel;

use super::style::{BLUE, GREY, INK, LABEL, NOTE, RED, THIN, WIDTH};
use super::svg::{Anchor, Font, Pen, Svg};

/// The caption.
pub const CAPTION: &str = "Gamma: the display shows v as v^2.2, so a linear 0.2 written as it is shows as 0.03; written as 0.2^(1/2.2) = 0.48, it shows as 0.2";

/// The plot's top-left corner, in the picture.
pub const PLOT_CORNER: DVec2 = DVec2::new(96.0, 24.0);

/// The plot's side, in the picture: the square of values from 0 to 1.
pub const PLOT_SIDE: f64 = 340.0;

/// The linear value followed through the curves.
pub const EXAMPLE: f64 = 0.2;

/// The picture's point of the plot's point (v, w), both in [0, 1].
pub fn plot_point(v: f64, w: f64) -> DVec2 {
    DVec2::new(
        PLOT_CORNER.x + v * PLOT_SIDE,
        PLOT_CORNER.y + (1.0 - w) * PLOT_SIDE,
    )
}

fn curve(f: impl Fn(f64) -> f64) -> Vec<DVec2> {
    // Denser near 0, where v^(1/2.2) rises steeply.
    (0..=120)
        .map(|k| {
            let s = f64::from(k) / 120.0;
            let v = s * s;
            plot_point(v, f(v))
        })
        .collect()
}

/// The diagram.
pub fn draw() -> String {
    let height = 440.0;
    let mut svg = Svg::new(WIDTH, height, CAPTION);
    let axis = Pen::solid(INK, 1.6);
    // Axes, ticks and grid.
    for tick in [0.0, 0.25, 0.5, 0.75, 1.0] {
        let grid = Pen::solid(GREY, 0.6);
        svg.line(plot_point(tick, 0.0), plot_point(tick, 1.0), &grid);
        svg.line(plot_point(0.0, tick), plot_point(1.0, tick), &grid);
        svg.text(
            plot_point(tick, 0.0) + DVec2::new(0.0, 24.0),
            &format!("{tick}"),
            &NOTE.anchor(Anchor::Middle),
        );
        svg.text(
            plot_point(0.0, tick) + DVec2::new(-10.0, 6.0),
            &format!("{tick}"),
            &NOTE.anchor(Anchor::End),
        );
    }
    svg.line(plot_point(0.0, 0.0), plot_point(1.0, 0.0), &axis);
    svg.line(plot_point(0.0, 0.0), plot_point(0.0, 1.0), &axis);
    svg.text(
        plot_point(0.5, 0.0) + DVec2::new(0.0, 50.0),
        "value in",
        &LABEL.anchor(Anchor::Middle),
    );
    svg.text_turned(
        plot_point(0.0, 0.5) + DVec2::new(-52.0, 0.0),
        std::f64::consts::FRAC_PI_2,
        "value out",
        &LABEL.anchor(Anchor::Middle),
    );

    // The three curves.
    let encode = |v: f64| libm::pow(v, 1.0 / GAMMA);
    let display = |v: f64| libm::pow(v, GAMMA);
    svg.id("identity").line(
        plot_point(0.0, 0.0),
        plot_point(1.0, 1.0),
        &Pen::solid(INK, 2.0).dashed(),
    );
    svg.id("encode")
        .polyline(&curve(encode), &Pen::solid(BLUE, 3.0));
    svg.id("display")
        .polyline(&curve(display), &Pen::solid(RED, 3.0));

    // The example: 0.2 written as it is, and written encoded.
    let written = f64::from(channel(EXAMPLE as f32, GAMMA)) / 255.0;
    let shown = display(EXAMPLE);
    let dotted = THIN.dotted().width(2.0);
    // Up to the encoding, across to the diagonal (the written value becomes the
    // display's input), down to the display's curve, and across to what is shown.
    let steps = [
        plot_point(EXAMPLE, 0.0),
        plot_point(EXAMPLE, written),
        plot_point(written, written),
        plot_point(written, EXAMPLE),
        plot_point(0.0, EXAMPLE),
    ];
    svg.polyline(&steps, &dotted);
    svg.id("written")
        .dot(plot_point(EXAMPLE, written), 6.0, BLUE);
    svg.dot(plot_point(written, EXAMPLE), 6.0, RED);
    svg.id("shown").dot(plot_point(EXAMPLE, shown), 6.0, RED);
    svg.text(
        plot_point(EXAMPLE, written) + DVec2::new(-10.0, -28.0),
        &format!("written {written:.2}"),
        &Font::new(NOTE.size, BLUE).anchor(Anchor::End),
    );
    svg.text(
        plot_point(written, EXAMPLE) + DVec2::new(12.0, 22.0),
        &format!("shown {EXAMPLE}"),
        &Font::new(NOTE.size, RED),
    );
    svg.text(
        plot_point(EXAMPLE, shown) + DVec2::new(12.0, -8.0),
        &format!("{EXAMPLE} written as it is: shown {shown:.2}"),
        &Font::new(NOTE.size, RED),
    );

    // The legend.
    let legend = DVec2::new(PLOT_CORNER.x + PLOT_SIDE + 24.0, PLOT_CORNER.y + 20.0);
    let entries = [
        (Pen::solid(BLUE, 3.0), "v^{1/2.2}", "what chapter 7 writes"),
        (Pen::solid(RED, 3.0), "v^{2.2}", "what a display shows"),
        (Pen::solid(INK, 2.0).dashed(), "v", "one after the other"),
    ];
    for (k, (pen, formula, meaning)) in entries.iter().enumerate() {
        let y = legend.y + 74.0 * k as f64;
        svg.line(DVec2::new(legend.x, y), DVec2::new(legend.x + 34.0, y), pen);
        svg.text(DVec2::new(legend.x + 44.0, y + 7.0), formula, &LABEL);
        svg.text(DVec2::new(legend.x, y + 34.0), meaning, &NOTE);
    }
    svg.finish()
}
