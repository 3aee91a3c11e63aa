//! Chapter 14: the slab test (`stage14_bvh::Aabb::entry`), in the plane of two of
//! its axes. A box is where the x slab and the y slab overlap; a ray is inside each
//! slab over an interval of `t`, and inside the box where the two intervals
//! overlap, from the later entry to the earlier exit. One ray meets the box; the
//! other leaves the y slab before it enters the x slab, and misses.

use common::Ray;
use common::glam::{DVec2, DVec3};
use stage14_bvh::Aabb;
use stage14_bvh::aabb::inverse;

use super::style::{BLUE, GREEN, GREY, INK, LABEL, NOTE, OUTLINE, RAY, WIDTH};
use super::svg::{Anchor, Font, Pen, Svg, View};

/// The caption.
pub const CAPTION: &str = "The slab test: the box is where the x slab (blue) and the y slab (green) overlap; a ray is inside each slab for an interval of t, and inside the box where both intervals overlap, from the later entry to the earlier exit. The second ray leaves the y slab before it enters the x slab: the intervals do not overlap, and it misses";

/// The box and the two rays, in the scene's units (z is left out: every point has
/// z = 0, and the box is deep in z).
pub fn setup() -> (Aabb, [Ray; 2]) {
    let bounds = Aabb {
        min: DVec3::new(3.0, 1.5, -1.0),
        max: DVec3::new(7.0, 4.0, 1.0),
    };
    let hit = Ray::new(
        DVec3::new(0.5, 0.5, 0.0),
        DVec3::new(1.0, 0.55, 0.0).normalize(),
    );
    let miss = Ray::new(
        DVec3::new(0.5, 0.2, 0.0),
        DVec3::new(1.0, 2.0, 0.0).normalize(),
    );
    (bounds, [hit, miss])
}

/// The ray's interval of `t` inside the slab of `axis`, entry first.
pub fn interval(bounds: &Aabb, ray: &Ray, axis: usize) -> (f64, f64) {
    let inv = inverse(ray.direction)[axis];
    let t0 = (bounds.min[axis] - ray.origin[axis]) * inv;
    let t1 = (bounds.max[axis] - ray.origin[axis]) * inv;
    (t0.min(t1), t0.max(t1))
}

/// The diagram.
pub fn draw() -> String {
    let (bounds, rays) = setup();
    let plane = 330.0;
    let line_height = 46.0;
    let height = plane + 2.0 * (line_height + 30.0) + 40.0;
    let view = View::fit(
        DVec2::new(0.0, 0.0),
        DVec2::new(10.0, 5.5),
        DVec2::new(10.0, 10.0),
        DVec2::new(WIDTH - 20.0, plane - 20.0),
    );
    let at = |p: DVec3| view.at(DVec2::new(p.x, p.y));
    let mut svg = Svg::new(WIDTH, height, CAPTION);
    // The slabs, drawn across the plane, and the box where they overlap.
    let (low, high) = (DVec2::new(0.0, 0.0), DVec2::new(10.0, 5.5));
    let band = |svg: &mut Svg, a: DVec2, b: DVec2, fill: &str| {
        let (p, q) = (view.at(a), view.at(b));
        svg.rect(p.min(q), (q - p).abs(), fill, None);
    };
    band(
        &mut svg,
        DVec2::new(bounds.min.x, low.y),
        DVec2::new(bounds.max.x, high.y),
        "#1c57a51f",
    );
    band(
        &mut svg,
        DVec2::new(low.x, bounds.min.y),
        DVec2::new(high.x, bounds.max.y),
        "#26733b1f",
    );
    let (p, q) = (at(bounds.min), at(bounds.max));
    svg.id("box")
        .rect(p.min(q), (q - p).abs(), "none", Some(&OUTLINE));
    svg.text(
        view.at(DVec2::new(0.5 * (bounds.min.x + bounds.max.x), high.y))
            + DVec2::new(0.0, 20.0),
        "x slab",
        &Font::new(NOTE.size, BLUE).anchor(Anchor::Middle),
    );
    svg.text(
        view.at(DVec2::new(high.x, 0.5 * (bounds.min.y + bounds.max.y)))
            + DVec2::new(-6.0, 6.0),
        "y slab",
        &Font::new(NOTE.size, GREEN).anchor(Anchor::End),
    );
    // Each ray, its slab intervals marked on it, and below the plane, on a line of t.
    for (k, ray) in rays.iter().enumerate() {
        let x = interval(&bounds, ray, 0);
        let y = interval(&bounds, ray, 1);
        // Up to where it leaves the drawing.
        let far = [
            (10.0 - ray.origin.x) / ray.direction.x,
            (5.4 - ray.origin.y) / ray.direction.y,
        ]
        .into_iter()
        .fold(f64::INFINITY, f64::min);
        svg.id(&format!("ray-{k}")).arrow(
            at(ray.origin),
            at(ray.at(far)),
            &RAY.width(2.2),
        );
        svg.text(
            at(ray.at(far)) + DVec2::new(-10.0, 8.0),
            &format!("{}", k + 1),
            &LABEL.bold().anchor(Anchor::End),
        );
        for (t, colour) in [(x.0, BLUE), (x.1, BLUE), (y.0, GREEN), (y.1, GREEN)] {
            svg.dot(at(ray.at(t)), 5.0, colour);
        }
        let entry = bounds.entry(ray, inverse(ray.direction), f64::INFINITY);
        let top = plane + 30.0 + k as f64 * (line_height + 30.0);
        let scale = |t: f64| 110.0 + t * (WIDTH - 160.0) / 10.0;
        svg.line(
            DVec2::new(scale(0.0), top + 30.0),
            DVec2::new(scale(10.0), top + 30.0),
            &Pen::solid(GREY, 1.2),
        );
        svg.text(
            DVec2::new(20.0, top + 36.0),
            &format!("ray {}", k + 1),
            &LABEL.bold(),
        );
        svg.text(DVec2::new(scale(10.0) + 6.0, top + 36.0), "t", &NOTE);
        for (interval, colour, lift) in [(x, BLUE, 8.0), (y, GREEN, 18.0)] {
            // Only what lies ahead of the origin, t > 0, is drawn.
            svg.line(
                DVec2::new(scale(interval.0.max(0.0)), top + 30.0 - lift),
                DVec2::new(scale(interval.1.min(10.0)), top + 30.0 - lift),
                &Pen::solid(colour, 5.0),
            );
        }
        let words = match entry {
            Some(t) => {
                let exit = x.1.min(y.1);
                svg.id(&format!("inside-{k}")).line(
                    DVec2::new(scale(t), top + 30.0),
                    DVec2::new(scale(exit), top + 30.0),
                    &Pen::solid(INK, 5.0),
                );
                svg.id(&format!("entry-{k}")).dot(at(ray.at(t)), 7.0, INK);
                format!(
                    "inside from t = {t:.2}, the later entry, to {exit:.2}, the earlier exit"
                )
            }
            None => "the y slab ends before the x slab begins: no overlap, a miss"
                .to_string(),
        };
        svg.text(DVec2::new(scale(0.0), top + 52.0), &words, &NOTE);
    }
    svg.finish()
}
