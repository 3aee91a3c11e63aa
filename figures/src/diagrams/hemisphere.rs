//! Chapter 8: cosine-weighted directions. Two hundred directions drawn by
//! `stage8_indirect::cosine_direction` about the normal N = z, from one seeded
//! `common::random::PixelRng` stream, seen from the side (with the density
//! `cos θ / π` as a polar curve) and from above, where they fall evenly over the
//! disc.

use common::DVec3;
use common::glam::DVec2;
use common::random::PixelRng;
use stage8_indirect::cosine_direction;

use super::style::{BLUE, GREY, LABEL, NORMAL, NOTE, OUTLINE, RED, WIDTH};
use super::svg::{Anchor, Colour, Font, Pen, Svg};

/// The caption.
pub const CAPTION: &str = "Two hundred directions drawn with density cos θ / π about the normal: from the side, crowded near N, as the polar curve of the density; from above, spread evenly over the disc";

/// How many directions are drawn.
pub const COUNT: usize = 200;

/// The radius of the unit hemisphere in the picture.
pub const RADIUS: f64 = 130.0;

/// Where the side view's origin (the point of the surface) stands.
pub const SIDE_ORIGIN: DVec2 = DVec2::new(160.0, 250.0);

/// Where the top view's centre stands.
pub const TOP_CENTRE: DVec2 = DVec2::new(480.0, 200.0);

/// The lighter blue of the side view's lines, so that many can cross.
const LIGHT_BLUE: Colour = Colour::hex(0x5f86c4);

/// The directions, about N = z, from the stream of seed 0, pixel (0, 0), sample 0.
pub fn directions() -> Vec<DVec3> {
    let mut rng = PixelRng::new(0, 0, 0, 0);
    (0..COUNT)
        .map(|_| cosine_direction(DVec3::Z, &mut rng))
        .collect()
}

/// The diagram.
pub fn draw() -> String {
    let height = 420.0;
    let mut svg = Svg::new(WIDTH, height, CAPTION);
    let all = directions();

    // From the side: x across, the normal up.
    let o = SIDE_ORIGIN;
    svg.text(
        DVec2::new(o.x, 30.0),
        "from the side",
        &LABEL.anchor(Anchor::Middle).bold(),
    );
    svg.arc(o, RADIUS, 0.0, std::f64::consts::PI, &Pen::solid(GREY, 1.4));
    for (k, d) in all.iter().enumerate() {
        let tip = o + RADIUS * DVec2::new(d.x, -d.z);
        svg.id(&format!("side-{k}"))
            .line(o, tip, &Pen::solid(LIGHT_BLUE, 1.0));
    }
    // The density as a polar curve: r = cos θ, a circle through the origin.
    svg.circle(
        o - DVec2::new(0.0, RADIUS / 2.0),
        RADIUS / 2.0,
        Some(&Pen::solid(RED, 2.6)),
        "none",
    );
    svg.line(
        o - DVec2::new(RADIUS + 16.0, 0.0),
        o + DVec2::new(RADIUS + 16.0, 0.0),
        &OUTLINE,
    );
    svg.arrow(o, o - DVec2::new(0.0, RADIUS + 30.0), &NORMAL);
    svg.text(o - DVec2::new(-10.0, RADIUS + 24.0), "N", &LABEL);
    let red = Font::new(LABEL.size, RED);
    svg.text(
        o + DVec2::new(RADIUS * 0.45, -RADIUS * 0.98),
        "density",
        &red,
    );
    svg.text(
        o + DVec2::new(RADIUS * 0.45, -RADIUS * 0.8),
        "cos θ / π",
        &red,
    );
    svg.text(
        o + DVec2::new(0.0, 32.0),
        "surface",
        &NOTE.anchor(Anchor::Middle),
    );

    // From above: the normal towards the reader.
    let c = TOP_CENTRE;
    svg.text(
        DVec2::new(c.x, 30.0),
        "from above",
        &LABEL.anchor(Anchor::Middle).bold(),
    );
    svg.circle(c, RADIUS, Some(&Pen::solid(GREY, 1.4)), "none");
    for (k, d) in all.iter().enumerate() {
        svg.id(&format!("top-{k}")).dot(
            c + RADIUS * DVec2::new(d.x, -d.y),
            2.6,
            BLUE,
        );
    }
    svg.dot(c, 4.0, NORMAL.colour);
    svg.text(
        c + DVec2::new(0.0, RADIUS + 34.0),
        "evenly spread over the disc",
        &NOTE.anchor(Anchor::Middle),
    );
    svg.text(
        DVec2::new(WIDTH / 2.0, height - 14.0),
        &format!(
            "{COUNT} directions from cosine\\_direction, one seeded PixelRng stream"
        ),
        &NOTE.anchor(Anchor::Middle),
    );
    svg.finish()
}
