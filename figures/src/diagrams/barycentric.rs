//! Chapter 13: where a ray meets a triangle, `P = p0 + b1 e1 + b2 e2`
//! (`stage13_meshes::triangle::intersect`), for a camera ray of chapter 13's figure: the
//! triangle of the teapot it meets, drawn in its own plane, and the point reached
//! along the two edges.

use common::Stage;
use common::glam::{DVec2, DVec3};
use stage13_meshes::{Stage13, Surface};

use super::style::{
    BLUE, GREEN, INK, LABEL, NOTE, OUTLINE, SPHERE_FILL, THIN, WIDTH,
};
use super::svg::{Anchor, Pen, Svg, View};

/// The caption.
pub const CAPTION: &str = "A ray meets the triangle p0 p1 p2 at P = p0 + b1 e1 + b2 e2, with e1 = p1 − p0 and e2 = p2 − p0: inside when b1 ≥ 0, b2 ≥ 0 and b1 + b2 ≤ 1; the same weights 1 − b1 − b2, b1, b2 blend the corners' normals into the smooth normal at P";

/// The image size of chapter 13's figure.
pub const IMAGE: u32 = 512;

/// The drawn geometry, in the scene's coordinates.
#[derive(Clone, Copy, Debug)]
pub struct Geometry {
    /// The triangle's corners.
    pub corners: [DVec3; 3],
    /// The normals at its corners, on the side of the ray.
    pub normals: [DVec3; 3],
    /// The barycentric coordinates of the hit.
    pub b1: f64,
    /// The second one.
    pub b2: f64,
    /// The pixel whose camera ray it is.
    pub pixel: (u32, u32),
}

/// Of the camera rays of chapter 13's figure (through the centres of every eighth
/// pixel, a pinhole's), the one that meets a triangle of the teapot nearest its
/// middle, where all three weights are about 1/3.
pub fn geometry() -> Geometry {
    let scene = Stage13::default().scene();
    let rays = scene.camera.rays(IMAGE, IMAGE);
    let mut best: Option<(f64, Geometry)> = None;
    for y in (0..IMAGE).step_by(8) {
        for x in (0..IMAGE).step_by(8) {
            let Some(hit) = scene.hit(&rays.through_pixel(x, y)) else {
                continue;
            };
            let Surface::Triangle {
                mesh,
                index,
                b1,
                b2,
            } = hit.surface
            else {
                continue;
            };
            let off = (b1 - 1.0 / 3.0).abs() + (b2 - 1.0 / 3.0).abs();
            if best.as_ref().is_none_or(|(o, _)| off < *o) {
                let triangles = &scene.meshes[mesh].triangles;
                let side = if hit.outside { 1.0 } else { -1.0 };
                let normals = triangles.triangles[index]
                    .map(|v| side * triangles.normals[v as usize]);
                let corners = triangles.corners(index);
                let pixel = (x, y);
                let found = Geometry {
                    corners,
                    normals,
                    b1,
                    b2,
                    pixel,
                };
                best = Some((off, found));
            }
        }
    }
    best.expect("the teapot is in the picture").1
}

/// The diagram.
pub fn draw() -> String {
    let g = geometry();
    let [p0, p1, p2] = g.corners;
    let (e1, e2) = (p1 - p0, p2 - p0);
    // The triangle's plane: e1 along x, the rest of e2 along y; the normals drawn
    // as their tilt in that plane plus an upward part, seen slightly from above.
    let x = e1.normalize();
    let face = e1.cross(e2).normalize();
    let y = face.cross(x);
    let flat = |p: DVec3| DVec2::new((p - p0).dot(x), (p - p0).dot(y));
    let (q0, q1, q2) = (flat(p0), flat(p1), flat(p2));
    let point = q0 + g.b1 * (q1 - q0) + g.b2 * (q2 - q0);
    let low = q0.min(q1).min(q2);
    let high = q0.max(q1).max(q2);
    let margin = 0.25 * (high - low).max_element();
    let height = 470.0;
    let view = View::fit(
        low - DVec2::splat(margin),
        high + DVec2::splat(margin),
        DVec2::new(0.0, 0.0),
        DVec2::new(WIDTH, height - 90.0),
    );
    let mut svg = Svg::new(WIDTH, height, CAPTION);
    let corners = [view.at(q0), view.at(q1), view.at(q2)];
    svg.id("triangle")
        .polygon(&corners, SPHERE_FILL, Some(&OUTLINE));

    // P reached along the edges: b1 e1, then b2 e2.
    let along = q0 + g.b1 * (q1 - q0);
    svg.id("b1e1")
        .arrow(view.at(q0), view.at(along), &Pen::solid(BLUE, 2.6));
    svg.id("b2e2")
        .arrow(view.at(along), view.at(point), &Pen::solid(GREEN, 2.6));
    svg.line(view.at(along), view.at(q1), &THIN.dashed());
    let mid1 = view.at(0.5 * (q0 + along));
    svg.text(
        mid1 + DVec2::new(0.0, 34.0),
        &format!("b1 e1, b1 = {:.3}", g.b1),
        &LABEL.colour(BLUE).anchor(Anchor::Middle),
    );
    let mid2 = view.at(0.5 * (along + point));
    svg.text(
        mid2 + DVec2::new(-14.0, -6.0),
        &format!("b2 e2, b2 = {:.3}", g.b2),
        &LABEL.colour(GREEN).anchor(Anchor::End),
    );

    svg.dot(view.at(point), 5.0, INK);
    svg.text(
        view.at(point) + DVec2::new(-12.0, -10.0),
        "P",
        &LABEL.anchor(Anchor::End),
    );
    for (q, name) in [(q0, "p0"), (q1, "p1"), (q2, "p2")] {
        let out = (view.at(q) - view.at((q0 + q1 + q2) / 3.0)).normalize() * 22.0;
        svg.text(
            view.at(q) + out + DVec2::new(0.0, 7.0),
            name,
            &LABEL.anchor(Anchor::Middle),
        );
    }

    svg.text(
        DVec2::new(WIDTH / 2.0, height - 56.0),
        "P = (1 − b1 − b2) p0 + b1 p1 + b2 p2",
        &LABEL.anchor(Anchor::Middle),
    );
    svg.text(
        DVec2::new(WIDTH / 2.0, height - 26.0),
        &format!(
            "the teapot's triangle met by the ray of pixel ({}, {}) of its figure",
            g.pixel.0, g.pixel.1
        ),
        &NOTE.anchor(Anchor::Middle),
    );
    svg.finish()
}
