//! Chapter 1: a camera ray meeting the centre sphere, with both roots of the
//! quadratic, from `Sphere::intersect` and the same `b` and `k`; and a ray that
//! misses.

use common::glam::{DVec2, DVec3};
use common::{Camera, Ray, Sphere};

use super::style::{
    BLUE, GREY, INK, LABEL, NOTE, OUTLINE, RAY, RED, SPHERE_FILL, THIN, WIDTH,
};
use super::svg::{Anchor, Pen, Svg, View};

/// The caption.
pub const CAPTION: &str = "A camera ray meets the sphere where t² + 2bt + k = 0: at t₁ = −b − √(b² − k), where it enters, and t₂ = −b + √(b² − k), where it leaves";

/// The image size whose pixels give the rays.
pub const IMAGE: u32 = 512;

/// The pixel whose ray hits the sphere, and one whose ray misses it (row 256, the
/// middle).
pub const PIXELS: [(u32, u32); 2] = [(304, 256), (380, 256)];

/// Both roots of a ray's quadratic with a sphere, computed as `Sphere::intersect`
/// computes them, or `None` when `b^2 - k < 0`.
pub fn roots(sphere: &Sphere, ray: &Ray) -> Option<(f64, f64)> {
    let oc = ray.origin - sphere.center;
    let b = ray.direction.dot(oc);
    let k = oc.length_squared() - sphere.radius * sphere.radius;
    let discriminant = b * b - k;
    (discriminant >= 0.0).then(|| {
        let root = discriminant.sqrt();
        (-b - root, -b + root)
    })
}

/// The centre sphere of the course and the two camera rays.
pub fn setup() -> (Sphere, [Ray; 2]) {
    let scene = stage1_light::scene();
    let sphere = scene.spheres[0].clone();
    let rays = Camera::course().rays(IMAGE, IMAGE);
    let [hit, miss] = PIXELS.map(|(x, y)| rays.through_pixel(x, y));
    (sphere, [hit, miss])
}

/// The diagram.
pub fn draw() -> String {
    let (sphere, [ray, miss]) = setup();
    let Some((t1, t2)) = roots(&sphere, &ray) else {
        unreachable!("the first ray hits the sphere")
    };
    // The plane of the eye, the centre and the ray: the eye-to-centre axis to the
    // right, the ray's sideways direction up.
    let o = ray.origin;
    let forward = (sphere.center - o).normalize();
    let side = (ray.direction - ray.direction.dot(forward) * forward).normalize();
    let flat = |p: DVec3| DVec2::new((p - o).dot(forward), (p - o).dot(side));

    let height = 400.0;
    let view = View::fit(
        DVec2::new(-3.0, -14.0),
        DVec2::new(80.0, 26.0),
        DVec2::new(10.0, 10.0),
        DVec2::new(WIDTH - 20.0, height - 20.0),
    );
    let at = |p: DVec3| view.at(flat(p));
    let mut svg = Svg::new(WIDTH, height, CAPTION);

    let centre = at(sphere.center);
    svg.id("sphere").circle(
        centre,
        view.len(sphere.radius),
        Some(&OUTLINE),
        SPHERE_FILL,
    );
    svg.dot(centre, 3.5, INK);
    svg.text(
        centre + DVec2::new(-10.0, 8.0),
        "c",
        &LABEL.anchor(Anchor::End),
    );
    let rim = sphere.center - sphere.radius * side;
    svg.line(centre, at(rim), &THIN);
    svg.text((centre + at(rim)) / 2.0 + DVec2::new(8.0, 6.0), "r", &LABEL);

    // The ray that misses.
    let end = |r: &Ray, t: f64| at(r.at(t));
    svg.arrow(at(o), end(&miss, 78.0), &Pen::solid(GREY, 2.0).dashed());
    svg.text(
        end(&miss, 78.0) + DVec2::new(-6.0, -14.0),
        "b² − k < 0: no hit",
        &NOTE.anchor(Anchor::End),
    );

    // Where the ray passes closest to the centre, t = -b, and the two roots either
    // side of it.
    let middle = ray.at((t1 + t2) / 2.0);
    svg.line(at(middle), centre, &THIN.dotted().width(2.0));
    svg.id("ray").arrow(at(o), end(&ray, 78.0), &RAY);
    svg.dot(at(middle), 4.0, GREY);
    svg.text(
        at(middle) + DVec2::new(-2.0, -16.0),
        "−b",
        &NOTE.anchor(Anchor::Middle),
    );
    let (p1, p2) = (at(ray.at(t1)), at(ray.at(t2)));
    svg.id("t1").dot(p1, 6.0, RED);
    svg.id("t2").dot(p2, 6.0, BLUE);
    svg.text(
        p1 + DVec2::new(-16.0, 30.0),
        &format!("t_1 = {t1:.2}"),
        &LABEL.anchor(Anchor::End),
    );
    svg.text(
        p1 + DVec2::new(-16.0, 54.0),
        "the hit",
        &NOTE.anchor(Anchor::End),
    );
    svg.text(
        p2 + DVec2::new(24.0, 30.0),
        &format!("t_2 = {t2:.2}"),
        &LABEL,
    );

    // The eye.
    svg.dot(at(o), 6.0, INK);
    svg.text(at(o) + DVec2::new(-4.0, 30.0), "o, the eye", &LABEL);
    svg.text(
        at(ray.at(24.0)) + DVec2::new(0.0, 30.0),
        "o + t d",
        &LABEL.anchor(Anchor::Middle),
    );
    svg.text(
        DVec2::new(20.0, height - 56.0),
        "t² + 2bt + k = 0,   t = −b ∓ √(b² − k)",
        &LABEL,
    );
    svg.text(
        DVec2::new(20.0, height - 26.0),
        "b = ⟨d, o − c⟩,  k = |o − c|² − r²",
        &NOTE,
    );
    svg.finish()
}
