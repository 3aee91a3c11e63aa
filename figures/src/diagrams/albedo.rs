//! Chapter 3: albedo per channel. White light, (1, 1, 1), arrives at two walls of
//! the room; each scatters back, in every direction and channel by channel, its
//! albedo times what arrives (`stage3_colors::albedo_of`).

use common::DVec3;
use common::glam::DVec2;

use super::style::{INK, LABEL, NOTE, OUTLINE, WIDTH};
use super::svg::{Anchor, Colour, Font, Pen, Svg, on_page};

/// The caption.
pub const CAPTION: &str = "Albedo, channel by channel: white light (1, 1, 1) in; out, in every direction, the albedo times it: (0.9, 0.2, 0.3) from the right wall, (0.1, 0.6, 0.7) from the back wall";

/// The walls drawn.
pub const WALLS: [&str; 2] = ["right", "back"];

/// The names and colours of the three channels.
const CHANNELS: [(&str, Colour); 3] = [
    ("r", Colour::hex(0xc62828)),
    ("g", Colour::hex(0x2e7d32)),
    ("b", Colour::hex(0x1f4fb0)),
];

/// Height of a bar of 1.
pub const BAR: f64 = 110.0;

/// An albedo as an 8-bit colour, the way chapter 3's image writes it (linear, no
/// gamma).
fn swatch(albedo: DVec3) -> Colour {
    let byte = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    Colour(byte(albedo.x), byte(albedo.y), byte(albedo.z))
}

/// Three bars, one per channel, standing on `base` from `left`; each gets an id
/// `{prefix}-{channel}`.
fn bars(svg: &mut Svg, left: f64, base: f64, values: DVec3, prefix: &str) {
    for (c, &(channel, colour)) in CHANNELS.iter().enumerate() {
        let x = left + 30.0 * c as f64;
        let h = values[c] * BAR;
        svg.id(&format!("{prefix}-{channel}")).rect(
            DVec2::new(x, base - h),
            DVec2::new(24.0, h),
            &colour.to_string(),
            None,
        );
        svg.text(
            DVec2::new(x + 12.0, base - h - 6.0),
            &format!("{}", values[c]),
            &Font::new(16.0, colour).anchor(Anchor::Middle),
        );
    }
    svg.line(
        DVec2::new(left - 6.0, base),
        DVec2::new(left + 90.0, base),
        &Pen::solid(INK, 1.4),
    );
}

/// The diagram.
pub fn draw() -> String {
    let height = 440.0;
    let mut svg = Svg::new(WIDTH, height, CAPTION);
    let panel = WIDTH / 2.0;
    let surface = 170.0;
    for (k, &name) in WALLS.iter().enumerate() {
        let albedo = stage3_colors::albedo_of(name);
        let left = panel * k as f64;
        let hit = DVec2::new(left + panel / 2.0, surface);
        let colour = swatch(albedo);
        svg.text(
            DVec2::new(hit.x, 30.0),
            &format!("{name} wall"),
            &LABEL.anchor(Anchor::Middle).bold(),
        );
        // The wall, its colour under its surface; the white light in, and the light
        // scattered back in every direction above the surface.
        svg.rect(
            DVec2::new(left + 30.0, surface),
            DVec2::new(panel - 60.0, 22.0),
            &colour.to_string(),
            None,
        );
        svg.line(
            DVec2::new(left + 30.0, surface),
            DVec2::new(left + panel - 30.0, surface),
            &OUTLINE,
        );
        for step in 1..8 {
            let a = std::f64::consts::PI * f64::from(step) / 8.0;
            let pen = Pen::solid(colour, 3.0);
            svg.arrow(hit + 8.0 * on_page(a), hit + 70.0 * on_page(a), &pen);
        }
        let from = hit + 120.0 * on_page(130f64.to_radians());
        svg.arrow(from, hit, &Pen::solid(INK, 3.0));
        svg.text(
            from + DVec2::new(-6.0, -10.0),
            "white light",
            &NOTE.anchor(Anchor::Middle),
        );
        svg.text(
            hit + DVec2::new(0.0, 52.0),
            &format!("albedo ({}, {}, {})", albedo.x, albedo.y, albedo.z),
            &LABEL.anchor(Anchor::Middle),
        );
        // The same as numbers: in, and out.
        let base = height - 50.0;
        bars(
            &mut svg,
            left + 20.0,
            base,
            DVec3::ONE,
            &format!("in-{name}"),
        );
        svg.arrow(
            DVec2::new(left + 124.0, base - 50.0),
            DVec2::new(left + 182.0, base - 50.0),
            &Pen::solid(INK, 2.0),
        );
        svg.text(
            DVec2::new(left + 153.0, base - 62.0),
            "× albedo",
            &NOTE.anchor(Anchor::Middle),
        );
        bars(&mut svg, left + 206.0, base, albedo, &format!("out-{name}"));
        svg.text(
            DVec2::new(left + 62.0, base + 26.0),
            "in",
            &NOTE.anchor(Anchor::Middle),
        );
        svg.text(
            DVec2::new(left + 248.0, base + 26.0),
            "out",
            &NOTE.anchor(Anchor::Middle),
        );
    }
    svg.finish()
}
