//! Chapter 6: refraction by Snell's law (`stage6_refraction::refract`, index 1.3).
//! A ray entering the glass bends towards the normal; rays leaving it from a point
//! inside bend away, graze the surface at the critical angle, and beyond it are
//! totally reflected (`refract` gives `None`, and `stage5_mirror::reflect` the ray
//! that goes on).

use common::glam::{DVec2, DVec3};
use stage5_mirror::reflect;
use stage6_refraction::{IOR, refract};

use super::style::{GLASS_FILL, INK, LABEL, NOTE, OUTLINE, RAY, RED, THIN, WIDTH};
use super::svg::{Anchor, Font, Pen, Svg};

/// The caption.
pub const CAPTION: &str = "Snell's law, n₁ sin θ₁ = n₂ sin θ₂, with glass of index 1.3: into the glass a ray bends towards the normal; out of it, away from it, until the critical angle of 50.3°, beyond which it is totally reflected";

/// The angle of the ray entering the glass, degrees.
pub const ENTERING: f64 = 45.0;

/// The angles of the rays leaving the glass from a point inside, degrees: below the
/// critical angle, and beyond it.
pub const LEAVING: [f64; 2] = [30.0, 65.0];

/// The unit direction, in the plane (y up), that crosses the horizontal surface
/// going right at `degrees` from the normal, downwards (`down`) or upwards.
fn heading(degrees: f64, down: bool) -> DVec3 {
    let (sin, cos) = libm::sincos(degrees.to_radians());
    DVec3::new(sin, if down { -cos } else { cos }, 0.0)
}

/// The critical angle of the glass, degrees: `asin(1 / 1.3)`.
pub fn critical_degrees() -> f64 {
    libm::asin(1.0 / IOR).to_degrees()
}

/// The direction that goes on from the surface (normal `n`, facing the ray), for a
/// ray of direction `i` going from index `n1` to `n2`: refracted, or reflected when
/// `refract` has no answer.
pub fn goes_on(i: DVec3, n: DVec3, n1: f64, n2: f64) -> (DVec3, bool) {
    match refract(i, n, n1 / n2) {
        Some(t) => (t, true),
        None => (reflect(i, n), false),
    }
}

/// A direction of the plane on the page (y down).
fn page(v: DVec3) -> DVec2 {
    DVec2::new(v.x, -v.y)
}

/// The angle of a page direction, counter-clockwise as seen on the page.
fn angle(v: DVec2) -> f64 {
    libm::atan2(-v.y, v.x)
}

/// Marks the angle between two page directions from `p` with an arc, and a label at
/// `label_at` from `p`, ending there when `end` (else starting there).
fn mark(
    svg: &mut Svg,
    p: DVec2,
    (a, b): (DVec2, DVec2),
    radius: f64,
    label: &str,
    label_at: DVec2,
    end: bool,
) {
    let (from, to) = (angle(a), angle(b));
    svg.arc(p, radius, from.min(to), from.max(to), &Pen::solid(INK, 1.6));
    let font = if end {
        LABEL.anchor(Anchor::End)
    } else {
        LABEL
    };
    svg.text(p + label_at, label, &font);
}

/// The diagram.
pub fn draw() -> String {
    let height = 560.0;
    let mut svg = Svg::new(WIDTH, height, CAPTION);
    let up = DVec3::Y;
    let length = 150.0;

    // Top: a ray entering the glass.
    let surface = 150.0;
    svg.rect(
        DVec2::new(0.0, surface),
        DVec2::new(WIDTH, 120.0),
        GLASS_FILL,
        None,
    );
    svg.line(
        DVec2::new(0.0, surface),
        DVec2::new(WIDTH, surface),
        &OUTLINE,
    );
    svg.text(DVec2::new(16.0, 32.0), "air, n_1 = 1", &LABEL);
    svg.text(
        DVec2::new(16.0, surface + 100.0),
        &format!("glass, n_2 = {IOR}"),
        &LABEL,
    );
    let p = DVec2::new(WIDTH / 2.0 - 40.0, surface);
    svg.line(
        p - DVec2::new(0.0, 120.0),
        p + DVec2::new(0.0, 110.0),
        &THIN.dashed(),
    );
    let i = heading(ENTERING, true);
    let (t, refracted) = goes_on(i, up, 1.0, IOR);
    debug_assert!(refracted, "a ray entering glass is always refracted");
    let theta2 = libm::asin(t.x).to_degrees();
    svg.id("incident").arrow(p - length * page(i), p, &RAY);
    svg.id("refracted")
        .arrow(p, p + 0.75 * length * page(t), &RAY);
    let (normal_up, normal_down) = (DVec2::new(0.0, -1.0), DVec2::new(0.0, 1.0));
    mark(
        &mut svg,
        p,
        (normal_up, -page(i)),
        56.0,
        &format!("θ_1 = {ENTERING}°"),
        DVec2::new(-64.0, -14.0),
        true,
    );
    mark(
        &mut svg,
        p,
        (normal_down, page(t)),
        56.0,
        &format!("θ_2 = {theta2:.1}°"),
        DVec2::new(48.0, 52.0),
        false,
    );
    svg.text(
        DVec2::new(WIDTH - 16.0, 32.0),
        "n_1 sin θ_1 = n_2 sin θ_2",
        &LABEL.anchor(Anchor::End),
    );
    svg.text(
        DVec2::new(WIDTH - 16.0, 60.0),
        &format!("sin θ_2 = sin {ENTERING}° / {IOR}"),
        &NOTE.anchor(Anchor::End),
    );

    // Bottom: three rays leaving the glass, at 30°, at the critical angle and at
    // 65°.
    let surface = 400.0;
    svg.rect(
        DVec2::new(0.0, surface),
        DVec2::new(WIDTH, height - surface),
        GLASS_FILL,
        None,
    );
    svg.line(
        DVec2::new(0.0, surface),
        DVec2::new(WIDTH, surface),
        &OUTLINE,
    );
    svg.text(DVec2::new(16.0, 318.0), "air", &LABEL);
    svg.text(DVec2::new(16.0, height - 20.0), "glass", &LABEL);
    let down = -up; // the normal on the glass side, facing the rays from inside
    let critical = critical_degrees();
    let rays = [
        (LEAVING[0], "leave", 110.0),
        (critical, "critical", 300.0),
        (LEAVING[1], "tir", 520.0),
    ];
    let length = 110.0;
    for (degrees, name, x) in rays {
        let i = heading(degrees, false);
        let q = DVec2::new(x, surface);
        svg.line(
            q - DVec2::new(0.0, 80.0),
            q + DVec2::new(0.0, 80.0),
            &THIN.dashed(),
        );
        svg.id(&format!("{name}-in"))
            .arrow(q - length * page(i), q, &RAY);
        let (next, refracted) = goes_on(i, down, IOR, 1.0);
        let pen = if refracted { RAY } else { Pen::solid(RED, 2.6) };
        svg.id(&format!("{name}-out"))
            .arrow(q, q + length * page(next), &pen);
        let out_degrees = libm::atan2(next.x, next.y.abs()).to_degrees();
        let arcs = (normal_down, -page(i));
        match name {
            "leave" => {
                let label = format!("{degrees}°");
                mark(
                    &mut svg,
                    q,
                    arcs,
                    40.0,
                    &label,
                    DVec2::new(-12.0, 70.0),
                    true,
                );
                let label = format!("{out_degrees:.1}°");
                let arcs = (normal_up, page(next));
                mark(
                    &mut svg,
                    q,
                    arcs,
                    40.0,
                    &label,
                    DVec2::new(46.0, -20.0),
                    false,
                );
            }
            "critical" => {
                let label = format!("θ_c = {critical:.1}°");
                mark(
                    &mut svg,
                    q,
                    arcs,
                    40.0,
                    &label,
                    DVec2::new(10.0, 68.0),
                    false,
                );
                svg.text(q + DVec2::new(8.0, -12.0), "grazes the surface", &NOTE);
            }
            _ => {
                let label = format!("{degrees}°");
                mark(
                    &mut svg,
                    q,
                    arcs,
                    40.0,
                    &label,
                    DVec2::new(-34.0, 72.0),
                    true,
                );
                let arcs = (normal_down, page(next));
                mark(
                    &mut svg,
                    q,
                    arcs,
                    40.0,
                    &label,
                    DVec2::new(34.0, 72.0),
                    false,
                );
                let red = Font::new(LABEL.size, RED).anchor(Anchor::Middle);
                svg.text(q + DVec2::new(0.0, -46.0), "totally", &red);
                svg.text(q + DVec2::new(0.0, -20.0), "reflected", &red);
            }
        }
    }
    svg.finish()
}
