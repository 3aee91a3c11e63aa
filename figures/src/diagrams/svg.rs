//! A small SVG writer: lines, arrows, circles, arcs, polygons and text labels,
//! built as a string.
//!
//! Coordinates are SVG user units (x to the right, y down) inside a `viewBox` of
//! the picture's size, so the picture scales with the page. Every number is printed
//! with two decimals at most (trailing zeros dropped, never `-0`), so the same
//! drawing gives the same bytes on every machine. [`View`] maps a diagram's own
//! coordinates (y up) onto the picture.

use std::fmt::Write;

use common::glam::DVec2;

/// A colour, written `#rrggbb`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Colour(pub u8, pub u8, pub u8);

impl Colour {
    /// The colour of `0xrrggbb`.
    pub const fn hex(rgb: u32) -> Self {
        Colour((rgb >> 16) as u8, (rgb >> 8) as u8, rgb as u8)
    }
}

impl std::fmt::Display for Colour {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "#{:02x}{:02x}{:02x}", self.0, self.1, self.2)
    }
}

/// A stroke: colour, width and an optional dash pattern.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pen {
    /// Its colour.
    pub colour: Colour,
    /// Width in user units.
    pub width: f64,
    /// Dash pattern (`"6 4"`), or `None` for a solid line.
    pub dash: Option<&'static str>,
}

impl Pen {
    /// A solid pen.
    pub const fn solid(colour: Colour, width: f64) -> Self {
        Pen {
            colour,
            width,
            dash: None,
        }
    }

    /// The same pen, dashed.
    pub const fn dashed(self) -> Self {
        Pen {
            dash: Some("7 5"),
            ..self
        }
    }

    /// The same pen, dotted.
    pub const fn dotted(self) -> Self {
        Pen {
            dash: Some("2 4"),
            ..self
        }
    }

    /// The same pen, another width.
    pub const fn width(self, width: f64) -> Self {
        Pen { width, ..self }
    }
}

/// Where a label stands relative to its point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// The point is at the label's left end.
    Start,
    /// The point is at the label's middle.
    Middle,
    /// The point is at the label's right end.
    End,
}

/// How a label is written: size, colour, anchor, weight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Font {
    /// Size in user units.
    pub size: f64,
    /// Its colour.
    pub colour: Colour,
    /// Where the label stands relative to its point.
    pub anchor: Anchor,
    /// Bold or not.
    pub bold: bool,
}

impl Font {
    /// A regular font of the given size and colour, starting at its point.
    pub const fn new(size: f64, colour: Colour) -> Self {
        Font {
            size,
            colour,
            anchor: Anchor::Start,
            bold: false,
        }
    }

    /// The same font, anchored otherwise.
    pub const fn anchor(self, anchor: Anchor) -> Self {
        Font { anchor, ..self }
    }

    /// The same font, another colour.
    pub const fn colour(self, colour: Colour) -> Self {
        Font { colour, ..self }
    }

    /// The same font, bold.
    pub const fn bold(self) -> Self {
        Font { bold: true, ..self }
    }
}

/// An SVG picture being drawn.
#[derive(Clone, Debug)]
pub struct Svg {
    width: f64,
    height: f64,
    body: String,
    next_id: Option<String>,
}

impl Svg {
    /// An empty picture of `width` x `height` user units on a white background;
    /// `title` is what a screen reader says of it.
    pub fn new(width: f64, height: f64, title: &str) -> Self {
        let mut svg = Svg {
            width,
            height,
            body: String::new(),
            next_id: None,
        };
        let _ = writeln!(svg.body, "<title>{}</title>", escape(title));
        let _ = writeln!(
            svg.body,
            r#"<rect x="0" y="0" width="{}" height="{}" fill="white"/>"#,
            num(width),
            num(height)
        );
        svg
    }

    /// Gives the next element drawn an `id` (the tests find elements by it).
    pub fn id(&mut self, id: &str) -> &mut Self {
        self.next_id = Some(id.to_string());
        self
    }

    fn open(&mut self, element: &str) {
        self.body.push('<');
        self.body.push_str(element);
        if let Some(id) = self.next_id.take() {
            let _ = write!(self.body, r#" id="{}""#, escape(&id));
        }
    }

    fn stroke(&mut self, pen: &Pen) {
        let _ = write!(
            self.body,
            r#" stroke="{}" stroke-width="{}""#,
            pen.colour,
            num(pen.width)
        );
        if let Some(dash) = pen.dash {
            let _ = write!(self.body, r#" stroke-dasharray="{dash}""#);
        }
    }

    /// A straight line from `a` to `b`.
    pub fn line(&mut self, a: DVec2, b: DVec2, pen: &Pen) -> &mut Self {
        self.open("line");
        let _ = write!(
            self.body,
            r#" x1="{}" y1="{}" x2="{}" y2="{}""#,
            num(a.x),
            num(a.y),
            num(b.x),
            num(b.y)
        );
        self.stroke(pen);
        self.body.push_str(" stroke-linecap=\"round\"/>\n");
        self
    }

    /// A line from `a` to `b` with an arrowhead at `b`, sized to the pen.
    pub fn arrow(&mut self, a: DVec2, b: DVec2, pen: &Pen) -> &mut Self {
        let length = (b - a).length();
        let head = (4.0 * pen.width + 6.0).min(0.5 * length);
        let along = (b - a) / length;
        let across = along.perp();
        let base = b - head * along;
        // The line stops inside the head, so its round cap does not show past the
        // tip.
        self.line(a, b - 0.6 * head * along, pen);
        let half = 0.38 * head;
        self.polygon(
            &[b, base + half * across, base - half * across],
            &pen.colour.to_string(),
            None,
        )
    }

    /// A polyline through `points`.
    pub fn polyline(&mut self, points: &[DVec2], pen: &Pen) -> &mut Self {
        self.open("polyline");
        let _ = write!(
            self.body,
            r#" points="{}" fill="none""#,
            points_list(points)
        );
        self.stroke(pen);
        self.body
            .push_str(" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n");
        self
    }

    /// A closed polygon filled with `fill` and outlined with `pen` if given.
    pub fn polygon(
        &mut self,
        points: &[DVec2],
        fill: &str,
        pen: Option<&Pen>,
    ) -> &mut Self {
        self.open("polygon");
        let _ = write!(
            self.body,
            r#" points="{}" fill="{}""#,
            points_list(points),
            fill
        );
        if let Some(pen) = pen {
            self.stroke(pen);
            self.body.push_str(" stroke-linejoin=\"round\"");
        }
        self.body.push_str("/>\n");
        self
    }

    /// An axis-aligned rectangle from its top-left corner and size.
    pub fn rect(
        &mut self,
        corner: DVec2,
        size: DVec2,
        fill: &str,
        pen: Option<&Pen>,
    ) -> &mut Self {
        let points = [
            corner,
            corner + DVec2::new(size.x, 0.0),
            corner + size,
            corner + DVec2::new(0.0, size.y),
        ];
        self.polygon(&points, fill, pen)
    }

    /// A circle of centre `c` and radius `r`, outlined with `pen` and filled with
    /// `fill`.
    pub fn circle(
        &mut self,
        c: DVec2,
        r: f64,
        pen: Option<&Pen>,
        fill: &str,
    ) -> &mut Self {
        self.open("circle");
        let _ = write!(
            self.body,
            r#" cx="{}" cy="{}" r="{}" fill="{}""#,
            num(c.x),
            num(c.y),
            num(r),
            fill
        );
        if let Some(pen) = pen {
            self.stroke(pen);
        }
        self.body.push_str("/>\n");
        self
    }

    /// A filled dot.
    pub fn dot(&mut self, c: DVec2, r: f64, colour: Colour) -> &mut Self {
        self.circle(c, r, None, &colour.to_string())
    }

    /// An arc of the circle of centre `c` and radius `r`, from the angle `from` to
    /// the angle `to` (radians, counter-clockwise as seen on the page, 0 pointing
    /// right).
    pub fn arc(
        &mut self,
        c: DVec2,
        r: f64,
        from: f64,
        to: f64,
        pen: &Pen,
    ) -> &mut Self {
        let start = c + r * on_page(from);
        let end = c + r * on_page(to);
        let large = u8::from((to - from).abs() > std::f64::consts::PI);
        // Counter-clockwise on the page, with y down, is SVG's negative sweep.
        let sweep = u8::from(to < from);
        self.open("path");
        let _ = write!(
            self.body,
            r#" d="M {} {} A {} {} 0 {large} {sweep} {} {}" fill="none""#,
            num(start.x),
            num(start.y),
            num(r),
            num(r),
            num(end.x),
            num(end.y)
        );
        self.stroke(pen);
        self.body.push_str("/>\n");
        self
    }

    /// A text label at `p` (its baseline). In `label`, `_x` or `_{xy}` writes a
    /// subscript, `^x` or `^{xy}` a superscript, and `\_` an underscore.
    pub fn text(&mut self, p: DVec2, label: &str, font: &Font) -> &mut Self {
        self.text_turned(p, 0.0, label, font)
    }

    /// A text label at `p`, turned by `angle` radians (counter-clockwise on the
    /// page) about it.
    pub fn text_turned(
        &mut self,
        p: DVec2,
        angle: f64,
        label: &str,
        font: &Font,
    ) -> &mut Self {
        self.open("text");
        let anchor = match font.anchor {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        };
        let _ = write!(
            self.body,
            r#" x="{}" y="{}" font-size="{}" fill="{}" text-anchor="{anchor}""#,
            num(p.x),
            num(p.y),
            num(font.size),
            font.colour
        );
        if font.bold {
            self.body.push_str(r#" font-weight="bold""#);
        }
        if angle != 0.0 {
            let _ = write!(
                self.body,
                r#" transform="rotate({} {} {})""#,
                num(-angle.to_degrees()),
                num(p.x),
                num(p.y)
            );
        }
        // A white halo keeps a label readable where it crosses a line.
        self.body.push_str(
            r#" stroke="white" stroke-width="4" stroke-linejoin="round" paint-order="stroke">"#,
        );
        self.body.push_str(&rich_text(label, font.size));
        self.body.push_str("</text>\n");
        self
    }

    /// The finished SVG document.
    pub fn finish(&self) -> String {
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {w} {h}\" width=\"{w}\" height=\"{h}\" font-family=\"sans-serif\">\n{}</svg>\n",
            self.body,
            w = num(self.width),
            h = num(self.height),
        )
    }
}

/// The unit vector at angle `a` (counter-clockwise on the page) in page coordinates
/// (y down).
pub fn on_page(a: f64) -> DVec2 {
    DVec2::new(libm::cos(a), -libm::sin(a))
}

/// A number with at most two decimals, trailing zeros dropped, and no negative
/// zero.
pub fn num(x: f64) -> String {
    let mut text = format!("{x:.2}");
    if text.contains('.') {
        while text.ends_with('0') {
            text.pop();
        }
        if text.ends_with('.') {
            text.pop();
        }
    }
    if text == "-0" { "0".to_string() } else { text }
}

fn points_list(points: &[DVec2]) -> String {
    points
        .iter()
        .map(|p| format!("{},{}", num(p.x), num(p.y)))
        .collect::<Vec<_>>()
        .join(" ")
}

/// `&`, `<`, `>` and `"` as XML writes them.
pub fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The label's text, with its sub- and superscripts as shifted, smaller `tspan`s.
fn rich_text(label: &str, size: f64) -> String {
    // Split into runs of (baseline shift, text): 0 for plain text, +1 sub, -1
    // superscript.
    let mut runs: Vec<(i8, String)> = vec![(0, String::new())];
    let mut chars = label.chars().peekable();
    while let Some(c) = chars.next() {
        let shift = match c {
            '_' => 1,
            '^' => -1,
            '\\' => {
                // An escaped character: `\_` is an underscore.
                let c = chars.next().unwrap_or('\\');
                match runs.last_mut() {
                    Some((0, text)) => text.push(c),
                    _ => runs.push((0, c.to_string())),
                }
                continue;
            }
            _ => {
                match runs.last_mut() {
                    Some((0, text)) => text.push(c),
                    _ => runs.push((0, c.to_string())),
                }
                continue;
            }
        };
        let mut script = String::new();
        if chars.peek() == Some(&'{') {
            chars.next();
            script.extend(chars.by_ref().take_while(|&c| c != '}'));
        } else {
            script.extend(chars.next());
        }
        runs.push((shift, script));
    }
    let step = 0.35 * size;
    let mut out = String::new();
    let mut baseline = 0;
    for (shift, text) in runs.iter().filter(|(_, text)| !text.is_empty()) {
        if *shift == 0 && baseline == 0 {
            out.push_str(&escape(text));
            continue;
        }
        let dy = f64::from(shift - baseline) * step;
        let _ = write!(out, r#"<tspan dy="{}""#, num(dy));
        if *shift != 0 {
            let _ = write!(out, r#" font-size="{}""#, num(0.72 * size));
        }
        let _ = write!(out, ">{}</tspan>", escape(text));
        baseline = *shift;
    }
    out
}

/// A map from a diagram's own coordinates (x to the right, y up) onto the picture:
/// uniform scale, y flipped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Picture units per diagram unit.
    pub scale: f64,
    /// Where the diagram's point (0, 0) lands on the picture.
    pub origin: DVec2,
}

impl View {
    /// The view that puts the diagram's rectangle `[min, max]` into the picture's
    /// rectangle of top-left `corner` and `size`, as large as fits, centred.
    pub fn fit(min: DVec2, max: DVec2, corner: DVec2, size: DVec2) -> Self {
        let span = max - min;
        let scale = (size.x / span.x).min(size.y / span.y);
        let used = span * scale;
        let left_top = corner + (size - used) / 2.0;
        View {
            scale,
            origin: DVec2::new(
                left_top.x - min.x * scale,
                left_top.y + max.y * scale,
            ),
        }
    }

    /// The picture's point for the diagram's point `p`.
    pub fn at(&self, p: DVec2) -> DVec2 {
        DVec2::new(
            self.origin.x + p.x * self.scale,
            self.origin.y - p.y * self.scale,
        )
    }

    /// A picture length for a diagram length.
    pub fn len(&self, d: f64) -> f64 {
        d * self.scale
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_stable() {
        assert_eq!(num(1.0), "1");
        assert_eq!(num(1.5), "1.5");
        assert_eq!(num(1.239), "1.24");
        assert_eq!(num(-0.001), "0");
        assert_eq!(num(-2.5), "-2.5");
        assert_eq!(num(300.0), "300");
    }

    #[test]
    fn labels_are_escaped_and_scripts_shifted() {
        let mut svg = Svg::new(10.0, 10.0, "a < b");
        svg.text(
            DVec2::ZERO,
            "θ_1 & t^{2}",
            &Font::new(20.0, Colour(0, 0, 0)),
        );
        let text = svg.finish();
        assert!(text.contains("<title>a &lt; b</title>"));
        assert!(text.contains("θ<tspan dy=\"7\" font-size=\"14.4\">1</tspan>"));
        assert!(text.contains("&amp;"));
        svg.text(
            DVec2::ZERO,
            "cosine\\_direction",
            &Font::new(20.0, Colour(0, 0, 0)),
        );
        assert!(svg.finish().contains(">cosine_direction</text>"));
        assert!(text.contains("<tspan dy=\"-7\"> &amp; t</tspan>"));
        assert!(text.contains("<tspan dy=\"-7\" font-size=\"14.4\">2</tspan>"));
    }

    #[test]
    fn a_view_flips_y_and_fits() {
        let view = View::fit(
            DVec2::new(-1.0, -1.0),
            DVec2::new(1.0, 1.0),
            DVec2::ZERO,
            DVec2::new(200.0, 100.0),
        );
        assert_eq!(view.at(DVec2::new(-1.0, 1.0)), DVec2::new(50.0, 0.0));
        assert_eq!(view.at(DVec2::new(1.0, -1.0)), DVec2::new(150.0, 100.0));
    }
}
