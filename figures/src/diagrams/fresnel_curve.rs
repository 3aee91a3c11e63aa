//! Chapter 12: the Fresnel reflectance of the course's glass (index 1.3) against
//! the angle of arrival, from `stage12_fresnel::fresnel`: its two polarisations and
//! their mean, and Schlick's approximation (`stage12_fresnel::schlick`) beside it;
//! from air into glass, and from glass into air, where it reaches 1 at the critical
//! angle.

use common::glam::DVec2;
use stage6_refraction::IOR;
use stage12_fresnel::{fresnel, schlick};

use super::style::{BLUE, GREY, INK, LABEL, NOTE, RED, WIDTH};
use super::svg::{Anchor, Pen, Svg};

/// The caption.
pub const CAPTION: &str = "The fraction of light glass of index 1.3 reflects, against the angle of arrival: each polarisation, their mean R, and Schlick's approximation; from air, and from inside the glass, where R reaches 1 at the critical angle";

/// The plots' left edge and width, in the picture.
pub const PLOT_LEFT: f64 = 78.0;
/// The plots' width.
pub const PLOT_WIDTH: f64 = 380.0;
/// Each plot's height.
pub const PLOT_HEIGHT: f64 = 190.0;
/// The top edges of the two plots: from air, from glass.
pub const PLOT_TOPS: [f64; 2] = [40.0, 330.0];

/// The picture's point of the angle `degrees` and the reflectance `r` in plot `k`.
pub fn plot_point(k: usize, degrees: f64, r: f64) -> DVec2 {
    DVec2::new(
        PLOT_LEFT + degrees / 90.0 * PLOT_WIDTH,
        PLOT_TOPS[k] + (1.0 - r) * PLOT_HEIGHT,
    )
}

/// `eta = n1 / n2` for each plot: from air into the glass, and out of it.
pub const ETAS: [f64; 2] = [1.0 / IOR, IOR];

fn curve(k: usize, f: impl Fn(f64) -> f64) -> Vec<DVec2> {
    (0..=360)
        .map(|step| {
            let degrees = f64::from(step) / 4.0;
            plot_point(k, degrees, f(libm::cos(degrees.to_radians())))
        })
        .collect()
}

fn frame(svg: &mut Svg, k: usize, title: &str) {
    let grid = Pen::solid(GREY, 0.6);
    for tick in [0.0, 30.0, 60.0, 90.0] {
        svg.line(plot_point(k, tick, 0.0), plot_point(k, tick, 1.0), &grid);
        svg.text(
            plot_point(k, tick, 0.0) + DVec2::new(0.0, 22.0),
            &format!("{tick}°"),
            &NOTE.anchor(Anchor::Middle),
        );
    }
    for tick in [0.0, 0.5, 1.0] {
        svg.line(plot_point(k, 0.0, tick), plot_point(k, 90.0, tick), &grid);
        svg.text(
            plot_point(k, 0.0, tick) + DVec2::new(-10.0, 6.0),
            &format!("{tick}"),
            &NOTE.anchor(Anchor::End),
        );
    }
    let axis = Pen::solid(INK, 1.6);
    svg.line(plot_point(k, 0.0, 0.0), plot_point(k, 90.0, 0.0), &axis);
    svg.line(plot_point(k, 0.0, 0.0), plot_point(k, 0.0, 1.0), &axis);
    svg.text(
        DVec2::new(PLOT_LEFT, PLOT_TOPS[k] - 12.0),
        title,
        &LABEL.bold(),
    );
}

/// The diagram.
pub fn draw() -> String {
    let height = 600.0;
    let mut svg = Svg::new(WIDTH, height, CAPTION);
    let titles = ["from air into glass", "from glass into air"];
    for (k, eta) in ETAS.into_iter().enumerate() {
        frame(&mut svg, k, titles[k]);
        let thin = |colour| Pen::solid(colour, 1.4);
        svg.id(&format!("s-{k}"))
            .polyline(&curve(k, |c| fresnel(c, eta).s), &thin(GREY).dotted());
        svg.id(&format!("p-{k}"))
            .polyline(&curve(k, |c| fresnel(c, eta).p), &thin(GREY).dashed());
        svg.id(&format!("exact-{k}")).polyline(
            &curve(k, |c| fresnel(c, eta).unpolarised()),
            &Pen::solid(BLUE, 3.0),
        );
        svg.id(&format!("schlick-{k}")).polyline(
            &curve(k, |c| schlick(c, eta)),
            &Pen::solid(RED, 2.0).dashed(),
        );
        // Brewster's angle, where p vanishes: tan = n2 / n1.
        let brewster = libm::atan(1.0 / eta).to_degrees();
        svg.id(&format!("brewster-{k}")).dot(
            plot_point(k, brewster, 0.0),
            5.0,
            INK,
        );
        svg.line(
            plot_point(k, brewster, 0.0),
            plot_point(k, brewster, 0.3),
            &Pen::solid(INK, 1.0).dotted(),
        );
        svg.text(
            plot_point(k, brewster, 0.3) + DVec2::new(-6.0, -6.0),
            &format!("Brewster {brewster:.1}°"),
            &NOTE.anchor(Anchor::End),
        );
    }
    let r0 = fresnel(1.0, ETAS[0]).unpolarised();
    svg.text(
        plot_point(0, 0.0, r0) + DVec2::new(10.0, -10.0),
        &format!("R(0) = {r0:.3}"),
        &NOTE,
    );
    let critical = libm::asin(1.0 / IOR).to_degrees();
    svg.id("critical").line(
        plot_point(1, critical, 0.0),
        plot_point(1, critical, 1.0),
        &Pen::solid(INK, 1.4).dashed(),
    );
    svg.text(
        plot_point(1, critical, 1.0) + DVec2::new(6.0, 20.0),
        &format!("critical {critical:.1}°: R = 1 beyond"),
        &NOTE,
    );

    // The legend.
    let legend = DVec2::new(PLOT_LEFT + PLOT_WIDTH + 28.0, PLOT_TOPS[0] + 16.0);
    let entries = [
        (Pen::solid(BLUE, 3.0), "R", "their mean"),
        (Pen::solid(RED, 2.0).dashed(), "Schlick", "approximates R"),
        (Pen::solid(GREY, 1.4).dotted(), "R_s", "across"),
        (Pen::solid(GREY, 1.4).dashed(), "R_p", "along"),
    ];
    for (k, (pen, name, meaning)) in entries.iter().enumerate() {
        let y = legend.y + 64.0 * k as f64;
        svg.line(DVec2::new(legend.x, y), DVec2::new(legend.x + 30.0, y), pen);
        svg.text(DVec2::new(legend.x + 38.0, y + 7.0), name, &LABEL);
        svg.text(DVec2::new(legend.x, y + 30.0), meaning, &NOTE);
    }
    svg.text(
        DVec2::new(WIDTH / 2.0, height - 16.0),
        "angle of arrival from the normal",
        &LABEL.anchor(Anchor::Middle),
    );
    svg.finish()
}
