//! Chapter 9: where the paths of one pixel go through it. Sixty-four points of the
//! pixel in the middle of a 3 x 3 block, drawn by `stage9_antialiasing::box_offset`
//! and `gaussian_offset` from one seeded camera stream (`camera_stream`):
//! through the centre (chapter 8), evenly over the pixel (box), and normally around
//! its centre (Gaussian, sigma 0.5 pixel), with the circles of one and two sigma.

use common::glam::DVec2;
use stage9_antialiasing::{BOX_WIDTH, SIGMA, box_offset, gaussian_offset};

use super::style::{BLUE, GREY, INK, LABEL, NOTE, RED, WIDTH};
use super::svg::{Anchor, Pen, Svg};

/// The caption.
pub const CAPTION: &str = "Sixty-four paths of one pixel: all through its centre (chapter 8), spread evenly over it (box), or around its centre with a normal distribution of σ = 0.5 pixel (Gaussian), which reaches into the neighbouring pixels";

/// How many points each panel draws.
pub const COUNT: usize = 64;

/// The side of one pixel in the picture.
pub const PIXEL: f64 = 56.0;

/// The centres of the three panels' middle pixels, in the picture.
pub const CENTRES: [DVec2; 3] = [
    DVec2::new(112.0, 170.0),
    DVec2::new(320.0, 170.0),
    DVec2::new(528.0, 170.0),
];

/// Offsets from a pixel's centre, in pixels.
pub type Offsets = Vec<(f64, f64)>;

/// The offsets of the points, in pixels, for the box and the Gaussian: successive
/// draws of the camera stream of seed 0, pixel (0, 0), sample 0.
pub fn offsets() -> (Offsets, Offsets) {
    let mut rng = stage9_antialiasing::camera_stream(0, 0, 0, 0);
    let boxed = (0..COUNT)
        .map(|_| box_offset(BOX_WIDTH, &mut rng))
        .collect();
    let normal = (0..COUNT)
        .map(|_| gaussian_offset(SIGMA, &mut rng))
        .collect();
    (boxed, normal)
}

/// The picture's point of an offset (dx, dy), in pixels, from the centre `c` (rows
/// go down, as in the image).
pub fn at(c: DVec2, (dx, dy): (f64, f64)) -> DVec2 {
    c + PIXEL * DVec2::new(dx, dy)
}

fn grid(svg: &mut Svg, c: DVec2) {
    let half = 1.5 * PIXEL;
    svg.rect(
        c - DVec2::splat(PIXEL / 2.0),
        DVec2::splat(PIXEL),
        "#eef1f5",
        None,
    );
    let pen = Pen::solid(GREY, 1.2);
    for k in 0..4 {
        let offset = -half + PIXEL * f64::from(k);
        svg.line(
            c + DVec2::new(offset, -half),
            c + DVec2::new(offset, half),
            &pen,
        );
        svg.line(
            c + DVec2::new(-half, offset),
            c + DVec2::new(half, offset),
            &pen,
        );
    }
}

/// The diagram.
pub fn draw() -> String {
    let height = 360.0;
    let mut svg = Svg::new(WIDTH, height, CAPTION);
    let (boxed, normal) = offsets();
    let titles = ["centre", "box", "Gaussian"];
    for (c, title) in CENTRES.iter().zip(titles) {
        grid(&mut svg, *c);
        svg.text(
            DVec2::new(c.x, 40.0),
            title,
            &LABEL.anchor(Anchor::Middle).bold(),
        );
    }
    svg.id("centre").dot(CENTRES[0], 5.0, RED);
    svg.text(
        CENTRES[0] + DVec2::new(0.0, 1.5 * PIXEL + 36.0),
        &format!("all {COUNT} paths here"),
        &NOTE.anchor(Anchor::Middle),
    );
    for (k, &offset) in boxed.iter().enumerate() {
        svg.id(&format!("box-{k}"))
            .dot(at(CENTRES[1], offset), 3.0, BLUE);
    }
    svg.text(
        CENTRES[1] + DVec2::new(0.0, 1.5 * PIXEL + 36.0),
        "evenly over the pixel",
        &NOTE.anchor(Anchor::Middle),
    );
    for sigmas in [1.0, 2.0] {
        let pen = Pen::solid(INK, 1.4).dashed();
        svg.circle(CENTRES[2], sigmas * SIGMA * PIXEL, Some(&pen), "none");
    }
    for (k, &offset) in normal.iter().enumerate() {
        svg.id(&format!("gaussian-{k}"))
            .dot(at(CENTRES[2], offset), 3.0, BLUE);
    }
    svg.text(
        CENTRES[2] + DVec2::new(0.0, 1.5 * PIXEL + 36.0),
        &format!("σ = {SIGMA} pixel"),
        &NOTE.anchor(Anchor::Middle),
    );
    svg.text(
        CENTRES[2] + DVec2::new(0.0, 1.5 * PIXEL + 60.0),
        "circles at σ and 2σ",
        &NOTE.anchor(Anchor::Middle),
    );
    svg.text(
        DVec2::new(WIDTH / 2.0, height - 14.0),
        "each path counts the same: the filter is in where the points fall",
        &NOTE.anchor(Anchor::Middle),
    );
    svg.finish()
}
