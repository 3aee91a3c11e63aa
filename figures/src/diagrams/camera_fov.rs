//! Chapter 1: the camera seen from above: the field of view, the image plane's
//! distance `W / (2 tan(fov/2))`, and the rays through the centres of a row of
//! pixels, from `Camera::course()`'s rays for an image 8 pixels wide.

use common::Camera;
use common::glam::{DVec2, DVec3};

use super::camera_grid::{SIZE, plane_distance};
use super::style::{BLUE, INK, LABEL, NOTE, OUTLINE, RAY, THIN, WIDTH};
use super::svg::{Anchor, Pen, Svg, View};

/// The caption.
pub const CAPTION: &str = "The camera from above: W pixels across the field of view, at the distance where the edges are fov/2 = 30° off the axis";

/// How far the drawn rays go, in units of the plane's distance.
const REACH: f64 = 1.55;

/// The diagram.
pub fn draw() -> String {
    let camera = Camera::course();
    let (w, h) = SIZE;
    let wf = f64::from(w);
    let d = plane_distance(&camera, w);
    let rays = camera.rays(w, h);
    // From above: the camera's x to the right, its forward direction (-z) up the
    // page.
    let top = |v: DVec3| DVec2::new(v.x, -v.z);
    let reach =
        |u: f64| top(rays.through(u, f64::from(h) / 2.0).direction) * (REACH * d);

    let height = 470.0;
    let half = wf / 2.0 * REACH;
    let view = View::fit(
        DVec2::new(-half - 1.0, -1.6),
        DVec2::new(half + 1.0, REACH * d + 0.9),
        DVec2::new(0.0, 10.0),
        DVec2::new(WIDTH, height - 20.0),
    );
    let eye = view.at(DVec2::ZERO);
    let mut svg = Svg::new(WIDTH, height, CAPTION);

    // The rays through the pixels' centres, under everything else.
    for column in 0..w {
        let u = f64::from(column) + 0.5;
        svg.arrow(eye, view.at(reach(u)), &RAY.width(1.6));
    }
    // The edges of the field of view and the axis.
    svg.id("edge-left").line(
        eye,
        view.at(reach(0.0)),
        &Pen::solid(INK, 2.0).dashed(),
    );
    svg.id("edge-right").line(
        eye,
        view.at(reach(wf)),
        &Pen::solid(INK, 2.0).dashed(),
    );
    svg.id("axis").line(
        eye,
        view.at(DVec2::new(0.0, REACH * d)),
        &THIN.dotted().width(2.0),
    );

    // The image plane and its pixels.
    let plane = |x: f64| view.at(DVec2::new(x, d));
    svg.line(plane(-wf / 2.0), plane(wf / 2.0), &OUTLINE.width(3.0));
    for column in 0..=w {
        let x = f64::from(column) - wf / 2.0;
        let tick = DVec2::new(0.0, 7.0);
        svg.line(plane(x) - tick, plane(x) + tick, &OUTLINE);
    }
    for column in 0..w {
        let x = f64::from(column) + 0.5 - wf / 2.0;
        svg.dot(plane(x), 3.5, BLUE);
    }
    svg.text(
        plane(wf / 2.0) + DVec2::new(14.0, 7.0),
        "image plane",
        &LABEL,
    );
    svg.text(
        plane(-wf / 2.0 + 0.5) + DVec2::new(0.0, 30.0),
        "j = 0",
        &NOTE.anchor(Anchor::Middle),
    );
    svg.text(
        plane(wf / 2.0 - 0.5) + DVec2::new(0.0, 30.0),
        &format!("j = {}", w - 1),
        &NOTE.anchor(Anchor::Middle),
    );

    // W across the plane, on a dimension line above it.
    let above = DVec2::new(0.0, -34.0);
    let (left, right) = (plane(-wf / 2.0) + above, plane(wf / 2.0) + above);
    svg.line(left, right, &THIN);
    for end in [left, right] {
        svg.line(
            end - DVec2::new(0.0, 6.0),
            end + DVec2::new(0.0, 6.0),
            &THIN,
        );
    }
    svg.text(
        (left + right) / 2.0 + DVec2::new(0.0, -8.0),
        &format!("W = {w} pixels"),
        &NOTE.anchor(Anchor::Middle),
    );

    // D from the eye to the plane, on a dimension line to the left.
    let side = -wf / 2.0 - 0.8;
    let (near, far) =
        (view.at(DVec2::new(side, 0.0)), view.at(DVec2::new(side, d)));
    svg.line(near, far, &THIN);
    for end in [near, far] {
        svg.line(
            end - DVec2::new(6.0, 0.0),
            end + DVec2::new(6.0, 0.0),
            &THIN,
        );
    }
    svg.text_turned(
        (near + far) / 2.0 + DVec2::new(-10.0, 0.0),
        quarter_turn(),
        &format!("D = W / (2 tan(fov/2)) = {d:.2}"),
        &NOTE.anchor(Anchor::Middle),
    );

    // The angle between the axis and the right edge: half the field of view.
    let radius = view.len(0.55 * d);
    let quarter = quarter_turn();
    let half_fov = camera.fov_degrees.to_radians() / 2.0;
    svg.arc(
        eye,
        radius,
        quarter - half_fov,
        quarter,
        &Pen::solid(INK, 1.8),
    );
    svg.text(
        eye + radius * super::svg::on_page(quarter - half_fov / 2.0)
            + DVec2::new(10.0, 4.0),
        &format!("fov/2 = {}°", camera.fov_degrees / 2.0),
        &LABEL,
    );

    // The eye.
    svg.dot(eye, 6.0, INK);
    svg.text(
        eye + DVec2::new(0.0, 32.0),
        "eye",
        &LABEL.anchor(Anchor::Middle),
    );
    svg.text(
        view.at(DVec2::new(0.0, REACH * d)) + DVec2::new(0.0, -10.0),
        "−z",
        &NOTE.anchor(Anchor::Middle),
    );
    svg.finish()
}

fn quarter_turn() -> f64 {
    std::f64::consts::FRAC_PI_2
}
