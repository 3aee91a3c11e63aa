//! Chapter 1: the eye, the grid of pixels in front of it, and the ray through one
//! pixel's centre, from `Camera::course()` and its `through_pixel`, for an image of
//! 8 x 6 pixels.

use common::glam::{DVec2, DVec3};
use common::{Camera, Ray};

use super::style::{BLUE, GREY, INK, LABEL, NOTE, OUTLINE, RAY, THIN, WIDTH};
use super::svg::{Anchor, Pen, Svg, View};

/// The caption.
pub const CAPTION: &str = "The eye, the image plane of W × H pixels at the distance W / (2 tan(fov/2)), and the ray through the centre of pixel (5, 1)";

/// The image's size, in pixels.
pub const SIZE: (u32, u32) = (8, 6);

/// The pixel whose ray is drawn: column j, row i.
pub const PIXEL: (u32, u32) = (5, 1);

/// The distance of the image plane from the eye, in pixels: `W / (2 tan(fov/2))`.
pub fn plane_distance(camera: &Camera, width: u32) -> f64 {
    f64::from(width) / (2.0 * libm::tan(camera.fov_degrees.to_radians() / 2.0))
}

/// The camera ray through the centre of the pixel, as `common` computes it.
pub fn pixel_ray() -> Ray {
    let (w, h) = SIZE;
    Camera::course().rays(w, h).through_pixel(PIXEL.0, PIXEL.1)
}

/// An oblique view of the camera's frame (x right, y up, looking down -z), from the
/// right and above, onto the page.
fn project(p: DVec3) -> DVec2 {
    let (forward, right, up) = (-p.z, p.x, p.y);
    let (sin_yaw, cos_yaw) = libm::sincos(40f64.to_radians());
    let (sin_pitch, cos_pitch) = libm::sincos(22f64.to_radians());
    let depth = -forward * sin_yaw + right * cos_yaw;
    DVec2::new(
        forward * cos_yaw + right * sin_yaw,
        up * cos_pitch - depth * sin_pitch,
    )
}

/// The diagram.
pub fn draw() -> String {
    let camera = Camera::course();
    let (w, h) = SIZE;
    let (wf, hf) = (f64::from(w), f64::from(h));
    let d = plane_distance(&camera, w);
    let ray = pixel_ray();
    // In the camera's frame, with the eye at the origin: where the ray crosses the
    // plane z = -D.
    let crossing = ray.direction * (d / -ray.direction.z);
    let beyond = crossing * 1.9;
    let on_plane = |x: f64, y: f64| DVec3::new(x, y, -d);

    let corners = [
        on_plane(-wf / 2.0, -hf / 2.0),
        on_plane(wf / 2.0, -hf / 2.0),
        on_plane(wf / 2.0, hf / 2.0),
        on_plane(-wf / 2.0, hf / 2.0),
    ];
    let mut extent = vec![
        project(DVec3::ZERO),
        project(beyond),
        project(DVec3::new(0.0, -hf / 2.0 - 2.0, 0.0)),
    ];
    extent.extend(corners.iter().map(|&c| project(c)));
    let min = extent.iter().fold(DVec2::INFINITY, |a, &b| a.min(b));
    let max = extent.iter().fold(DVec2::NEG_INFINITY, |a, &b| a.max(b));
    let height = 470.0;
    let view = View::fit(
        min,
        max,
        DVec2::new(30.0, 60.0),
        DVec2::new(WIDTH - 60.0, height - 110.0),
    );
    let at = |p: DVec3| view.at(project(p));
    let mut svg = Svg::new(WIDTH, height, CAPTION);

    // The frustum: the eye to the grid's corners.
    for &corner in &corners {
        svg.line(at(DVec3::ZERO), at(corner), &THIN.dashed());
    }
    // The pixel whose ray is drawn, then the grid over it.
    let (j, i) = (f64::from(PIXEL.0), f64::from(PIXEL.1));
    let (left, top) = (j - wf / 2.0, hf / 2.0 - i);
    let cell = [
        on_plane(left, top),
        on_plane(left + 1.0, top),
        on_plane(left + 1.0, top - 1.0),
        on_plane(left, top - 1.0),
    ];
    let cell: Vec<DVec2> = cell.iter().map(|&c| at(c)).collect();
    svg.id("pixel").polygon(&cell, "#bcd3ee", None);
    let grid = Pen::solid(INK, 1.2);
    for column in 0..=w {
        let x = f64::from(column) - wf / 2.0;
        svg.line(at(on_plane(x, -hf / 2.0)), at(on_plane(x, hf / 2.0)), &grid);
    }
    for row in 0..=h {
        let y = f64::from(row) - hf / 2.0;
        svg.line(at(on_plane(-wf / 2.0, y)), at(on_plane(wf / 2.0, y)), &grid);
    }
    let outline: Vec<DVec2> = corners.iter().map(|&c| at(c)).collect();
    svg.polygon(&outline, "none", Some(&OUTLINE));

    // The axis to the middle of the plane, and its length on a dimension line
    // below.
    svg.line(
        at(DVec3::ZERO),
        at(on_plane(0.0, 0.0)),
        &THIN.dotted().width(2.0),
    );
    svg.dot(at(on_plane(0.0, 0.0)), 3.0, GREY);
    let below = DVec3::new(0.0, -hf / 2.0 - 2.0, 0.0);
    let (from, to) = (at(below), at(on_plane(0.0, 0.0) + below));
    svg.line(from, to, &THIN);
    let tick = (to - from).normalize().perp() * 7.0;
    for end in [from, to] {
        svg.line(end - tick, end + tick, &THIN);
    }
    let along = to - from;
    svg.text_turned(
        (from + to) / 2.0 - along.normalize().perp() * 24.0,
        libm::atan2(-along.y, along.x),
        &format!("D = W / (2 tan(fov/2)) = {d:.2}"),
        &NOTE.anchor(Anchor::Middle),
    );

    // The ray through the pixel's centre.
    svg.id("ray").arrow(at(DVec3::ZERO), at(beyond), &RAY);
    svg.dot(at(crossing), 4.0, BLUE);

    // The eye and its axes.
    let eye = at(DVec3::ZERO);
    svg.dot(eye, 6.0, INK);
    let axis = Pen::solid(INK, 1.6);
    for (direction, name, offset) in [
        (DVec3::X, "x", DVec2::new(8.0, 4.0)),
        (DVec3::Y, "y", DVec2::new(-18.0, 6.0)),
    ] {
        let tip = at(direction * 2.0);
        svg.arrow(eye, tip, &axis);
        svg.text(tip + offset, name, &NOTE);
    }
    let pos = camera.position;
    svg.text(
        eye + DVec2::new(-12.0, 42.0),
        &format!("eye at ({}, {}, {}),", pos.x, pos.y, pos.z),
        &LABEL.anchor(Anchor::Middle),
    );
    svg.text(
        eye + DVec2::new(-12.0, 66.0),
        "looking down −z",
        &LABEL.anchor(Anchor::Middle),
    );

    // Labels.
    svg.text(
        DVec2::new(WIDTH - 16.0, at(corners[1]).y + 40.0),
        &format!("image plane, W × H = {w} × {h}"),
        &LABEL.anchor(Anchor::End),
    );
    let cell_right = (cell[1] + cell[2]) / 2.0;
    let note = DVec2::new(WIDTH - 24.0, cell_right.y + 70.0);
    svg.line(cell_right, note + DVec2::new(-60.0, -24.0), &THIN);
    svg.text(
        note,
        &format!("pixel (j, i) = ({}, {})", PIXEL.0, PIXEL.1),
        &LABEL.anchor(Anchor::End),
    );
    svg.text(
        note + DVec2::new(0.0, 24.0),
        "column j, row i from the top",
        &NOTE.anchor(Anchor::End),
    );
    svg.text(
        at(beyond) + DVec2::new(-6.0, -20.0),
        "the ray through its centre",
        &LABEL.anchor(Anchor::End),
    );
    svg.finish()
}
