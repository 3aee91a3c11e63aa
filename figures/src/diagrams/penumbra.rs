//! Chapter 10: why a lamp's shadow has a soft edge. Seen from the side, a lamp, a
//! ball under it and the floor: from a point of the umbra the ball hides all of the
//! lamp, from a point of the penumbra part of it, elsewhere none. The regions' ends
//! are where a line touching both the lamp and the ball meets the floor: the outer
//! tangents bound the umbra, the crossing ones the penumbra. A point light at the
//! lamp's centre (dashed) has one edge on each side, inside the penumbra.
//!
//! The drawing is the plane through both centres, where the 3-D shadow's edges are
//! these 2-D ones; the tests check it with chapter 10's own `Cone::sample`.

use common::glam::DVec2;

use super::style::{GREY, INK, LABEL, NOTE, ORANGE, OUTLINE, SPHERE_FILL, WIDTH};
use super::svg::{Anchor, Font, Pen, Svg, View};

/// The caption.
pub const CAPTION: &str = "A lamp's soft shadow: from the umbra the ball hides all of the lamp, from the penumbra part of it; the lines that touch both bound them. A point light at the lamp's centre (dashed) casts one hard edge, inside the penumbra";

/// The lamp's centre and radius, in the drawing's units (the floor is y = 0).
pub const LAMP: (DVec2, f64) = (DVec2::new(-8.0, 32.0), 5.0);

/// The ball's centre and radius.
pub const BALL: (DVec2, f64) = (DVec2::new(6.0, 13.0), 6.0);

/// The angles (radians, counter-clockwise from +x) that the circle `(c, r)` spans as
/// seen from `p`: `(low, high)`.
pub fn span(p: DVec2, (c, r): (DVec2, f64)) -> (f64, f64) {
    let to = c - p;
    let axis = libm::atan2(to.y, to.x);
    let half = libm::asin(r / to.length());
    (axis - half, axis + half)
}

/// How much of the lamp (as an angle, 0 to 1) the ball hides from the floor's point
/// `x`.
pub fn hidden(x: f64) -> f64 {
    let p = DVec2::new(x, 0.0);
    let (lamp_low, lamp_high) = span(p, LAMP);
    let (ball_low, ball_high) = span(p, BALL);
    let overlap = (lamp_high.min(ball_high) - lamp_low.max(ball_low)).max(0.0);
    overlap / (lamp_high - lamp_low)
}

/// The floor's ends of the shadow: the penumbra from `.0` to `.1`, the umbra from
/// `.1` to `.2`, the penumbra again to `.3`, found by bisection on [`hidden`], which
/// grows from 0 to 1 and falls back along the floor.
pub fn ends() -> [f64; 4] {
    // The middle of the shadow: the floor point in line with both centres.
    let along = BALL.0 - LAMP.0;
    let middle = LAMP.0.x - along.x * (LAMP.0.y / along.y);
    let bisect =
        |mut inside: f64, mut outside: f64, is_in: &dyn Fn(f64) -> bool| {
            for _ in 0..200 {
                let mid = 0.5 * (inside + outside);
                if is_in(mid) {
                    inside = mid;
                } else {
                    outside = mid;
                }
            }
            0.5 * (inside + outside)
        };
    let some = |x: f64| hidden(x) > 0.0;
    let all = |x: f64| hidden(x) >= 1.0 - 1e-12;
    let (left, right) = (middle - 100.0, middle + 100.0);
    [
        bisect(middle, left, &some),
        bisect(middle, left, &all),
        bisect(middle, right, &all),
        bisect(middle, right, &some),
    ]
}

/// The edge of the lamp's span, seen from the floor's point `x`, that lies on a line
/// touching both circles there: the one nearest an edge of the ball's span.
pub fn touching_angle(x: f64) -> f64 {
    let p = DVec2::new(x, 0.0);
    let (lamp_low, lamp_high) = span(p, LAMP);
    let (ball_low, ball_high) = span(p, BALL);
    let gap = |a: f64| (a - ball_low).abs().min((a - ball_high).abs());
    if gap(lamp_low) < gap(lamp_high) {
        lamp_low
    } else {
        lamp_high
    }
}

/// The point of the circle `(c, r)` that the line from the floor's point `x` at
/// angle `angle` touches.
fn touching(x: f64, angle: f64, (c, r): (DVec2, f64)) -> DVec2 {
    let p = DVec2::new(x, 0.0);
    let length = libm::sqrt((c - p).length_squared() - r * r);
    let (sin, cos) = libm::sincos(angle);
    p + length * DVec2::new(cos, sin)
}

/// The diagram.
pub fn draw() -> String {
    let height = 500.0;
    let mut svg = Svg::new(WIDTH, height, CAPTION);
    let view = View::fit(
        DVec2::new(-16.0, -9.0),
        DVec2::new(60.0, 39.0),
        DVec2::new(10.0, 10.0),
        DVec2::new(WIDTH - 20.0, height - 20.0),
    );
    let [a, b, c, d] = ends();
    let floor = |x: f64| view.at(DVec2::new(x, 0.0));

    // The shadow on the floor: penumbra, umbra, penumbra, as bands under the line.
    let band = |svg: &mut Svg, from: f64, to: f64, fill: &str| {
        let top = floor(from);
        let size = DVec2::new(floor(to).x - top.x, view.len(1.6));
        svg.rect(top, size, fill, None);
    };
    band(&mut svg, a, b, "#b9b9b9");
    band(&mut svg, b, c, "#4d4d4d");
    band(&mut svg, c, d, "#b9b9b9");
    svg.line(floor(-15.0), floor(59.0), &OUTLINE);
    svg.text(floor(-15.0) + DVec2::new(0.0, 28.0), "floor", &NOTE);

    // The four lines that touch both circles, from the floor up to the lamp.
    for (k, x) in [a, b, c, d].into_iter().enumerate() {
        let end = touching(x, touching_angle(x), LAMP);
        svg.id(&format!("edge-{k}")).line(
            floor(x),
            view.at(end),
            &Pen::solid(ORANGE, 1.6),
        );
    }
    // The point light's two edges: from the lamp's centre, touching the ball.
    for (k, x) in point_edges().into_iter().enumerate() {
        svg.id(&format!("point-edge-{k}")).line(
            floor(x),
            view.at(LAMP.0),
            &Pen::solid(INK, 1.4).dashed(),
        );
    }

    svg.id("lamp").circle(
        view.at(LAMP.0),
        view.len(LAMP.1),
        Some(&Pen::solid(ORANGE, 2.4)),
        "#fff4d6",
    );
    svg.dot(view.at(LAMP.0), 3.5, INK);
    svg.id("ball").circle(
        view.at(BALL.0),
        view.len(BALL.1),
        Some(&OUTLINE),
        SPHERE_FILL,
    );
    let orange = Font::new(LABEL.size, ORANGE);
    svg.text(
        view.at(LAMP.0 + DVec2::new(LAMP.1 + 1.2, 1.0)),
        "lamp",
        &orange,
    );
    svg.text(view.at(BALL.0 + DVec2::new(-2.6, -0.8)), "ball", &LABEL);

    // The regions' names, under the floor.
    let under = |x: f64, row: f64| floor(x) + DVec2::new(0.0, row);
    let middle = NOTE.colour(INK).anchor(Anchor::Middle);
    svg.text(under(0.5 * (b + c), 48.0), "umbra: none of", &middle);
    svg.text(under(0.5 * (b + c), 70.0), "the lamp in sight", &middle);
    svg.text(under(0.5 * (a + b), 96.0), "penumbra:", &middle);
    svg.text(under(0.5 * (a + b), 118.0), "part of it", &middle);
    svg.text(under(0.5 * (c + d), 96.0), "penumbra", &middle);
    svg.text(under(0.5 * (d + 59.0), 48.0), "lit: all", &middle);
    svg.text(under(0.5 * (d + 59.0), 70.0), "in sight", &middle);
    svg.text(
        DVec2::new(WIDTH - 16.0, 36.0),
        "dashed: a point light's",
        &NOTE.anchor(Anchor::End),
    );
    svg.text(
        DVec2::new(WIDTH - 16.0, 58.0),
        "hard edges",
        &NOTE.anchor(Anchor::End),
    );
    let key = Font::new(NOTE.size, GREY).anchor(Anchor::End);
    svg.text(
        DVec2::new(WIDTH - 16.0, 90.0),
        "orange: lines touching",
        &key,
    );
    svg.text(DVec2::new(WIDTH - 16.0, 112.0), "both lamp and ball", &key);
    svg.finish()
}

/// Where a point light at the lamp's centre puts its shadow's two edges on the
/// floor: the lines from the centre that touch the ball.
pub fn point_edges() -> [f64; 2] {
    let point = (LAMP.0, 0.0);
    let to = BALL.0 - point.0;
    let axis = libm::atan2(to.y, to.x);
    let half = libm::asin(BALL.1 / to.length());
    [axis + half, axis - half].map(|angle| {
        // The line from the centre at `angle` meets y = 0 at this x.
        let (sin, cos) = libm::sincos(angle);
        point.0.x + (-point.0.y / sin) * cos
    })
}
