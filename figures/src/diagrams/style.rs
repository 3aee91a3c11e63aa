//! The diagrams' shared look: the picture's width, colours, pens and fonts.

use super::svg::{Colour, Font, Pen};

/// Width of every diagram, in user units (it scales with the page).
pub const WIDTH: f64 = 640.0;

/// Geometry: surfaces, outlines.
pub const INK: Colour = Colour::hex(0x1b1b1b);
/// Construction lines and notes.
pub const GREY: Colour = Colour::hex(0x666666);
/// Rays of the camera and their continuations.
pub const BLUE: Colour = Colour::hex(0x1c57a5);
/// Normals.
pub const RED: Colour = Colour::hex(0xa51d2d);
/// The light and the rays towards it.
pub const ORANGE: Colour = Colour::hex(0xb35300);
/// What works: a light in sight.
pub const GREEN: Colour = Colour::hex(0x26733b);
/// The pale fill of an ordinary sphere.
pub const SPHERE_FILL: &str = "#eef1f5";
/// The pale fill of glass.
pub const GLASS_FILL: &str = "#ddedf5";
/// The pale fill of the inside of a wall's sphere.
pub const WALL_FILL: &str = "#ececec";

/// Outlines of surfaces.
pub const OUTLINE: Pen = Pen::solid(INK, 2.0);
/// Construction lines.
pub const THIN: Pen = Pen::solid(GREY, 1.3);
/// A ray.
pub const RAY: Pen = Pen::solid(BLUE, 2.6);
/// A normal.
pub const NORMAL: Pen = Pen::solid(RED, 2.6);
/// A ray towards the light.
pub const TO_LIGHT: Pen = Pen::solid(ORANGE, 2.4);

/// The main labels.
pub const LABEL: Font = Font::new(21.0, INK);
/// Notes and numbers.
pub const NOTE: Font = Font::new(18.0, GREY);
