//! Chapter 11: the thin lens seen from the side. Rays from five points of the lens,
//! aimed as `stage11_depth_of_field::through_lens` aims them, at the point where
//! the pinhole's ray meets the plane in focus: they meet there, and before and
//! beyond it they spread over a disc of radius `A |1 - z / f|`, the circle of
//! confusion (`Lens::circle_of_confusion` gives it in pixels, for a point at depth
//! z).

use common::glam::DVec2;
use stage11_depth_of_field::Lens;

use super::style::{BLUE, GREY, INK, LABEL, NOTE, OUTLINE, RED, THIN, WIDTH};
use super::svg::{Anchor, Font, Pen, Svg, View};

/// The caption.
pub const CAPTION: &str = "A thin lens of aperture radius A focused at distance f: the rays from every point of the lens through one point of the image meet on the plane in focus; at a depth z before or beyond it they cover a disc of radius A |1 − z/f|";

/// The lens of the diagram, in its own units.
pub const LENS: Lens = Lens {
    aperture_radius: 1.0,
    focus_distance: 6.0,
};

/// Where the pinhole's ray meets the plane in focus, above the axis.
pub const IN_FOCUS: f64 = 0.9;

/// The depths where the spread is shown: before and beyond the plane in focus.
pub const DEPTHS: [f64; 2] = [2.5, 10.5];

/// The lens points the rays leave from, as fractions of the aperture radius.
pub const FROM: [f64; 5] = [-1.0, -0.5, 0.0, 0.5, 1.0];

/// The height at depth `z` of the ray from the lens point at height `a` through the
/// focus point: the line from (0, a) through (f, IN_FOCUS).
pub fn height(a: f64, z: f64) -> f64 {
    a + (IN_FOCUS - a) * z / LENS.focus_distance
}

/// The radius of the spread at depth `z`: `A |1 - z / f|`.
pub fn spread(z: f64) -> f64 {
    LENS.aperture_radius * (1.0 - z / LENS.focus_distance).abs()
}

/// The diagram.
pub fn draw() -> String {
    let height_px = 420.0;
    let mut svg = Svg::new(WIDTH, height_px, CAPTION);
    let far = 11.6;
    let view = View::fit(
        DVec2::new(-0.9, -2.2),
        DVec2::new(far + 0.4, 2.6),
        DVec2::new(10.0, 10.0),
        DVec2::new(WIDTH - 20.0, height_px - 60.0),
    );
    let a = LENS.aperture_radius;
    let f = LENS.focus_distance;

    // The axis, the lens and the plane in focus.
    svg.line(
        view.at(DVec2::new(-0.6, 0.0)),
        view.at(DVec2::new(far, 0.0)),
        &THIN,
    );
    let lens = [
        view.at(DVec2::new(0.0, a)),
        view.at(DVec2::new(0.18, 0.0)),
        view.at(DVec2::new(0.0, -a)),
        view.at(DVec2::new(-0.18, 0.0)),
    ];
    svg.id("lens").polygon(&lens, "#ddedf5", Some(&OUTLINE));
    svg.id("focus-plane").line(
        view.at(DVec2::new(f, -2.0)),
        view.at(DVec2::new(f, 2.3)),
        &Pen::solid(INK, 1.6).dashed(),
    );
    svg.text(
        view.at(DVec2::new(-0.6, -a - 0.5)),
        "lens, radius A",
        &LABEL,
    );
    svg.text(
        view.at(DVec2::new(f, 2.35)),
        "plane in focus, distance f",
        &LABEL.anchor(Anchor::Middle),
    );

    // The rays.
    for (k, &from) in FROM.iter().enumerate() {
        let start = DVec2::new(0.0, from * a);
        let end = DVec2::new(far, height(from * a, far));
        let pen = if from == 0.0 {
            Pen::solid(BLUE, 2.6)
        } else {
            Pen::solid(BLUE, 1.5)
        };
        svg.id(&format!("ray-{k}"))
            .line(view.at(start), view.at(end), &pen);
    }
    svg.id("in-focus")
        .dot(view.at(DVec2::new(f, IN_FOCUS)), 5.0, RED);
    svg.text(
        view.at(DVec2::new(f + 0.25, IN_FOCUS - 0.45)),
        "one point",
        &Font::new(NOTE.size, RED),
    );

    // The spread before and beyond.
    for (k, &z) in DEPTHS.iter().enumerate() {
        let centre = height(0.0, z);
        let radius = spread(z);
        let (low, high) = (centre - radius, centre + radius);
        let x = z;
        let pen = Pen::solid(RED, 2.6);
        svg.id(&format!("spread-{k}")).line(
            view.at(DVec2::new(x, low)),
            view.at(DVec2::new(x, high)),
            &pen,
        );
        let tick = 0.12;
        for y in [low, high] {
            svg.line(
                view.at(DVec2::new(x - tick, y)),
                view.at(DVec2::new(x + tick, y)),
                &pen,
            );
        }
        svg.line(
            view.at(DVec2::new(x, -2.0)),
            view.at(DVec2::new(x, 2.0)),
            &Pen::solid(GREY, 1.0).dotted(),
        );
        let anchor = if k == 0 { Anchor::Middle } else { Anchor::End };
        svg.text(
            view.at(DVec2::new(x + 0.5 * f64::from(k as u8), -2.15)),
            &format!("z = {z}: radius {radius:.2} A"),
            &Font::new(NOTE.size, RED).anchor(anchor),
        );
    }
    svg.text(
        DVec2::new(WIDTH / 2.0, height_px - 12.0),
        &format!("A = 1, f = {f}: a point at depth z is spread over a disc of radius A |1 − z/f|"),
        &NOTE.anchor(Anchor::Middle),
    );
    svg.finish()
}
