//! Chapter 14: the top of the bounding volume hierarchy over chapter 13's teapot
//! (`stage14_bvh::Bvh::build`), seen from the camera, one level a panel: the box
//! around the whole mesh, its two children, their four, their eight, each panel
//! with the level before it drawn faintly for where its boxes came from.

use common::Stage;
use common::glam::DVec2;
use stage13_meshes::Stage13;
use stage14_bvh::Bvh;

use super::style::{BLUE, GREEN, GREY, INK, LABEL, NOTE, ORANGE, WIDTH};
use super::svg::{Anchor, Colour, Pen, Svg, View};

/// The caption.
pub const CAPTION: &str = "The top four levels of the BVH over the teapot of chapter 13, seen from the front, one level a panel: the box around the whole mesh, its two children, their four, their eight, each panel with the level above it in grey; a ray that misses a box skips every triangle in it";

/// Levels drawn below the root.
pub const LEVELS: usize = 3;

/// Each level's colour, from the root down.
const COLOURS: [Colour; 4] = [INK, BLUE, GREEN, ORANGE];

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
    let (panel_width, panel_height, title) = (WIDTH / 2.0, 210.0, 34.0);
    let height = 2.0 * (panel_height + title) + 50.0;
    let mut svg = Svg::new(WIDTH, height, CAPTION);
    for (level, &colour) in COLOURS.iter().enumerate().take(LEVELS + 1) {
        let (column, row) = ((level % 2) as f64, (level / 2) as f64);
        let corner = DVec2::new(column * panel_width, row * (panel_height + title));
        let view = View::fit(
            low - DVec2::splat(margin),
            high + DVec2::splat(margin),
            corner + DVec2::new(8.0, title),
            DVec2::new(panel_width - 16.0, panel_height),
        );
        for index in 0..triangles.triangles.len() {
            let corners = triangles.corners(index).map(|p| view.at(front(p)));
            svg.polygon(&corners, "#d9dde3", None);
        }
        let outline =
            |svg: &mut Svg, bounds: &stage14_bvh::Aabb, fill: &str, pen: &Pen| {
                let (a, b) =
                    (view.at(front(bounds.min)), view.at(front(bounds.max)));
                svg.rect(a.min(b), (b - a).abs(), fill, Some(pen));
            };
        if level > 0 {
            let parent = Pen::solid(GREY, 1.2).dashed();
            for (_, bounds) in boxes.iter().filter(|(l, _)| *l == level - 1) {
                outline(&mut svg, bounds, "none", &parent);
            }
        }
        let pen = Pen::solid(colour, 2.4);
        let mut count = 0;
        // Every other box tinted, so that two that overlap are told apart.
        let tint = format!("{colour}26");
        for (_, bounds) in boxes.iter().filter(|(l, _)| *l == level) {
            let fill = if count % 2 == 0 {
                tint.as_str()
            } else {
                "none"
            };
            svg.id(&format!("level-{level}-box-{count}"));
            outline(&mut svg, bounds, fill, &pen);
            count += 1;
        }
        let words = match level {
            0 => "level 0: the root".to_string(),
            _ => format!("level {level}: {count} boxes"),
        };
        svg.text(
            corner + DVec2::new(panel_width / 2.0, 24.0),
            &words,
            &LABEL.colour(colour).anchor(Anchor::Middle),
        );
    }
    let count = triangles.triangles.len();
    svg.text(
        DVec2::new(WIDTH / 2.0, height - 30.0),
        &format!(
            "{count} triangles, {} boxes in all, {} levels; grey dashes: the level above",
            bvh.node_count(),
            bvh.depth() + 1
        ),
        &NOTE.anchor(Anchor::Middle),
    );
    svg.text(
        DVec2::new(WIDTH / 2.0, height - 8.0),
        "each box drawn as its outline in x and y, seen along the camera's axis",
        &NOTE.anchor(Anchor::Middle),
    );
    svg.finish()
}
