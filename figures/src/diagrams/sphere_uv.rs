//! Chapter 15: the texture coordinates of a sphere (`sphere_uv`): `u` the
//! longitude, `v` the latitude; lines of constant `u` and `v` on the sphere as the
//! camera sees it, and the same lines on the unit square of the texture.

use std::f64::consts::{PI, TAU};

use common::glam::{DVec2, DVec3};
use common::{Material, Sphere};

use super::style::{
    BLUE, GREY, INK, LABEL, NOTE, OUTLINE, RED, SPHERE_FILL, WIDTH,
};
use super::svg::{Anchor, Pen, Svg, View};

/// The caption.
pub const CAPTION: &str = "A sphere's texture coordinates: u, the longitude, runs around it from 0 to 1, 0.5 facing the camera; v, the latitude, runs from 0 at the bottom to 1 at the top; the picture is wrapped around it, its left and right edges meeting at the back";

/// The point of the sphere with texture coordinates `(u, v)`: the inverse of
/// `sphere_uv` for the unit sphere at the origin.
pub fn point(u: f64, v: f64) -> DVec3 {
    let (sin_lon, cos_lon) = libm::sincos(TAU * (u - 0.5));
    let (sin_polar, cos_polar) = libm::sincos(PI * (1.0 - v));
    DVec3::new(sin_polar * sin_lon, cos_polar, sin_polar * cos_lon)
}

/// The sphere seen from the camera, tilted so that its top shows: `(x, y)` on the
/// page, and whether the point faces the viewer.
fn seen(p: DVec3) -> (DVec2, bool) {
    let (sin, cos) = libm::sincos(20f64.to_radians());
    let y = p.y * cos - p.z * sin;
    let depth = p.z * cos + p.y * sin;
    (DVec2::new(p.x, y), depth >= 0.0)
}

/// The marked point: its texture coordinates.
pub const MARK: (f64, f64) = (0.625, 0.7);

/// The diagram.
pub fn draw() -> String {
    let sphere = Sphere::new("", DVec3::ZERO, 1.0, Material::Mirror);
    let height = 400.0;
    let mut svg = Svg::new(WIDTH, height, CAPTION);
    let globe = View::fit(
        DVec2::splat(-1.15),
        DVec2::splat(1.15),
        DVec2::new(0.0, 20.0),
        DVec2::new(WIDTH / 2.0, height - 90.0),
    );
    svg.circle(
        globe.at(DVec2::ZERO),
        globe.len(1.0),
        Some(&OUTLINE),
        SPHERE_FILL,
    );
    let lines = |svg: &mut Svg, points: &[DVec3], pen: &Pen| {
        let mut run: Vec<DVec2> = Vec::new();
        for &p in points {
            let (page, front) = seen(p);
            if front {
                run.push(globe.at(page));
            } else if run.len() > 1 {
                svg.polyline(&run, pen);
                run.clear();
            } else {
                run.clear();
            }
        }
        if run.len() > 1 {
            svg.polyline(&run, pen);
        }
    };
    let steps = 64;
    for k in 0..8 {
        let u = f64::from(k) / 8.0;
        let meridian: Vec<DVec3> = (0..=steps)
            .map(|i| point(u, f64::from(i) / f64::from(steps)))
            .collect();
        lines(&mut svg, &meridian, &Pen::solid(BLUE, 1.4));
    }
    for k in 1..4 {
        let v = f64::from(k) / 4.0;
        let parallel: Vec<DVec3> = (0..=steps)
            .map(|i| point(f64::from(i) / f64::from(steps), v))
            .collect();
        lines(&mut svg, &parallel, &Pen::solid(RED, 1.4));
    }
    let (u, v) = MARK;
    let mark = point(u, v);
    let back = stage15_textures::sphere_uv(&sphere, mark);
    assert!(
        (back - DVec2::new(u, v)).length() < 1e-12,
        "sphere_uv inverts point"
    );
    let (page, _) = seen(mark);
    svg.dot(globe.at(page), 6.0, INK);
    svg.text(globe.at(page) + DVec2::new(10.0, -8.0), "P", &LABEL);

    // The texture's unit square.
    let square = View::fit(
        DVec2::new(-0.12, -0.12),
        DVec2::new(1.12, 1.12),
        DVec2::new(WIDTH / 2.0, 20.0),
        DVec2::new(WIDTH / 2.0, height - 90.0),
    );
    let corner = square.at(DVec2::new(0.0, 1.0));
    let size = square.at(DVec2::new(1.0, 0.0)) - corner;
    svg.rect(corner, size, SPHERE_FILL, Some(&OUTLINE));
    for k in 1..8 {
        let x = f64::from(k) / 8.0;
        svg.line(
            square.at(DVec2::new(x, 0.0)),
            square.at(DVec2::new(x, 1.0)),
            &Pen::solid(BLUE, 1.4),
        );
    }
    for k in 1..4 {
        let y = f64::from(k) / 4.0;
        svg.line(
            square.at(DVec2::new(0.0, y)),
            square.at(DVec2::new(1.0, y)),
            &Pen::solid(RED, 1.4),
        );
    }
    svg.dot(square.at(DVec2::new(u, v)), 6.0, INK);
    svg.text(
        square.at(DVec2::new(u, v)) + DVec2::new(10.0, -8.0),
        "P",
        &LABEL,
    );
    for (at, text, anchor) in [
        (DVec2::new(0.0, -0.06), "u = 0", Anchor::Middle),
        (DVec2::new(1.0, -0.06), "1", Anchor::Middle),
        (DVec2::new(0.5, -0.06), "0.5", Anchor::Middle),
        (DVec2::new(-0.03, 0.0), "v = 0", Anchor::End),
        (DVec2::new(-0.03, 1.0), "1", Anchor::End),
    ] {
        svg.text(
            square.at(at) + DVec2::new(0.0, 8.0),
            text,
            &NOTE.anchor(anchor),
        );
    }
    svg.text(
        DVec2::new(WIDTH / 2.0, height - 44.0),
        &format!("P: u = {u}, v = {v}"),
        &LABEL.anchor(Anchor::Middle),
    );
    svg.text(
        DVec2::new(WIDTH / 2.0, height - 16.0),
        "blue: u constant, every 1/8 of a turn; red: v constant, every 1/4",
        &NOTE.anchor(Anchor::Middle).colour(GREY),
    );
    svg.finish()
}
