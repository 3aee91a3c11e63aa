//! Chapter 14: the top of the bounding volume hierarchy over chapter 13's teapot
//! (`stage14_bvh::Bvh::build`), seen from the camera: the box around the whole
//! mesh, its two children, their four, and so on down three levels.

use common::Stage;
use common::glam::DVec2;
use stage13_meshes::Stage13;
use stage14_bvh::Bvh;

use super::style::{BLUE, GREEN, INK, LABEL, NOTE, ORANGE, RED, WIDTH};
use super::svg::{Anchor, Pen, Svg, View};

/// The caption.
pub const CAPTION: &str = "The top of the BVH over the teapot of chapter 13, seen from the front: the box around the whole mesh (black), its two children (blue), their four (green), their eight (orange); a ray that misses a box skips every triangle in it";

/// Levels drawn below the root.
pub const LEVELS: usize = 3;

/// The diagram.
pub fn draw() -> String {
    let scene = Stage13::default().scene();
    let triangles = &scene.meshes[0].triangles;
    let bvh = Bvh::build(triangles);
    let boxes = bvh.boxes(LEVELS);
    let front = |p: common::DVec3| DVec2::new(p.x, p.y);
    let root = boxes[0].1;
    let (low, high) = (front(root.min), front(root.max));
    let margin = 0.04 * (high - low).max_element();
    let height = 470.0;
    let view = View::fit(
        low - DVec2::splat(margin),
        high + DVec2::splat(margin),
        DVec2::new(0.0, 0.0),
        DVec2::new(WIDTH, height - 70.0),
    );
    let mut svg = Svg::new(WIDTH, height, CAPTION);
    for index in 0..triangles.triangles.len() {
        let corners = triangles.corners(index).map(|p| view.at(front(p)));
        svg.polygon(&corners, "#d9dde3", None);
    }
    let colours = [INK, BLUE, GREEN, ORANGE, RED];
    for &(level, bounds) in boxes.iter().rev() {
        let (a, b) = (view.at(front(bounds.min)), view.at(front(bounds.max)));
        let corner = a.min(b);
        let size = (b - a).abs();
        let width = 3.0 - 0.5 * level as f64;
        svg.rect(
            corner,
            size,
            "none",
            Some(&Pen::solid(colours[level], width)),
        );
    }
    let count = triangles.triangles.len();
    svg.text(
        DVec2::new(WIDTH / 2.0, height - 40.0),
        &format!(
            "{count} triangles, {} boxes in all, {} levels",
            bvh.node_count(),
            bvh.depth() + 1
        ),
        &LABEL.anchor(Anchor::Middle),
    );
    svg.text(
        DVec2::new(WIDTH / 2.0, height - 14.0),
        "each box drawn as its outline in x and y, seen along the camera's axis",
        &NOTE.anchor(Anchor::Middle),
    );
    svg.finish()
}
