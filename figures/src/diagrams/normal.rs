//! Chapter 1: the normal at a hit, `N = (P - C) / r` (`Sphere::normal`), and the
//! angle θ between it and the direction `l` to the light, whose cosine the
//! irradiance takes; in the plane of the eye, the sphere's centre and the light of
//! chapter 1's scene.

use common::glam::{DVec2, DVec3};
use common::{Ray, Sphere};

use super::style::{
    INK, LABEL, NORMAL, NOTE, ORANGE, OUTLINE, RAY, SPHERE_FILL, THIN, TO_LIGHT,
    WIDTH,
};
use super::svg::{Anchor, Pen, Svg, View, on_page};

/// The caption.
pub const CAPTION: &str = "The normal at the hit P is N = (P − C) / r, of length 1; the light arrives at the angle θ from it, and cos θ = ⟨l, N⟩";

/// Where the drawn camera ray meets the sphere: at this angle around the centre, in
/// the drawing's plane, from the direction of the eye.
const AROUND_DEGREES: f64 = 62.0;

/// The drawn geometry, in the scene's coordinates.
#[derive(Clone, Debug)]
pub struct Geometry {
    /// The sphere.
    pub sphere: Sphere,
    /// The camera ray.
    pub ray: Ray,
    /// The hit point, `ray.at(sphere.intersect(&ray))`.
    pub point: DVec3,
    /// `sphere.normal(point)`.
    pub normal: DVec3,
    /// The light's position.
    pub light: DVec3,
}

/// The plane's two axes: from the centre towards the eye, and the light's direction
/// across.
fn axes(sphere: &Sphere, eye: DVec3, light: DVec3) -> (DVec3, DVec3) {
    let towards_eye = (eye - sphere.center).normalize();
    let l = light - sphere.center;
    let across = (l - l.dot(towards_eye) * towards_eye).normalize();
    (towards_eye, across)
}

/// Chapter 1's sphere and light, and a ray from the eye, in the plane of the three,
/// that meets the sphere on the side of the light.
pub fn geometry() -> Geometry {
    let scene = stage1_light::scene();
    let sphere = scene.spheres[0].clone();
    let eye = scene.camera.position;
    let light = scene.light.position;
    let (towards_eye, across) = axes(&sphere, eye, light);
    let (sin, cos) = libm::sincos(AROUND_DEGREES.to_radians());
    let aim = sphere.center + sphere.radius * (cos * towards_eye + sin * across);
    let ray = Ray::new(eye, (aim - eye).normalize());
    let t = sphere
        .intersect(&ray)
        .expect("the ray is aimed at the sphere");
    let point = ray.at(t);
    Geometry {
        normal: sphere.normal(point),
        sphere,
        ray,
        point,
        light,
    }
}

/// The diagram.
pub fn draw() -> String {
    let g = geometry();
    let (towards_eye, across) = axes(&g.sphere, g.ray.origin, g.light);
    // The eye to the left, the light above.
    let flat = |p: DVec3| {
        let v = p - g.sphere.center;
        DVec2::new(-v.dot(towards_eye), v.dot(across))
    };
    let height = 400.0;
    let view = View::fit(
        DVec2::new(-57.0, -12.0),
        DVec2::new(13.0, 26.0),
        DVec2::new(10.0, 10.0),
        DVec2::new(WIDTH - 20.0, height - 20.0),
    );
    let at = |p: DVec3| view.at(flat(p));
    let mut svg = Svg::new(WIDTH, height, CAPTION);

    let centre = at(g.sphere.center);
    svg.id("sphere").circle(
        centre,
        view.len(g.sphere.radius),
        Some(&OUTLINE),
        SPHERE_FILL,
    );
    svg.dot(centre, 3.5, INK);
    svg.text(centre + DVec2::new(10.0, 22.0), "C", &LABEL);
    let p = at(g.point);
    svg.line(centre, p, &THIN.dashed());
    svg.text(
        centre + 0.4 * (p - centre) + DVec2::new(14.0, 8.0),
        "P − C",
        &NOTE,
    );

    // The tangent plane at P.
    let n2 = (flat(g.point + g.normal) - flat(g.point)).normalize();
    let tangent = DVec2::new(-n2.y, n2.x);
    let reach = 9.0;
    svg.line(
        view.at(flat(g.point) - reach * tangent),
        view.at(flat(g.point) + reach * tangent),
        &Pen::solid(INK, 1.4),
    );

    // The camera ray, the light and the direction to it.
    svg.arrow(at(g.ray.origin), p, &RAY);
    svg.dot(at(g.ray.origin), 6.0, INK);
    svg.text(
        at(g.ray.origin) + DVec2::new(0.0, 30.0),
        "eye",
        &LABEL.anchor(Anchor::Middle),
    );
    let light = at(g.light);
    svg.line(p, light, &Pen::solid(ORANGE, 1.3).dotted());
    let l = (g.light - g.point).normalize();
    let length = 8.0;
    svg.id("l").arrow(p, at(g.point + length * l), &TO_LIGHT);
    svg.text(
        at(g.point + length * l) + DVec2::new(-2.0, 28.0),
        "l",
        &LABEL.anchor(Anchor::Middle),
    );
    svg.dot(light, 9.0, ORANGE);
    svg.text(light + DVec2::new(16.0, 7.0), "light", &LABEL);

    // The normal, and the angle between it and l.
    svg.id("normal")
        .arrow(p, at(g.point + length * g.normal), &NORMAL);
    svg.text(
        at(g.point + length * g.normal) + DVec2::new(8.0, -6.0),
        "N",
        &LABEL,
    );
    let angle_of = |v: DVec3| {
        let d = flat(g.point + v) - flat(g.point);
        libm::atan2(d.y, d.x)
    };
    let (a_n, a_l) = (angle_of(g.normal), angle_of(l));
    let radius = view.len(4.0);
    svg.arc(p, radius, a_n.min(a_l), a_n.max(a_l), &Pen::solid(INK, 1.6));
    svg.text(
        p + (radius + 16.0) * on_page((a_n + a_l) / 2.0) + DVec2::new(-6.0, 6.0),
        "θ",
        &LABEL,
    );
    svg.dot(p, 5.0, INK);
    svg.text(p + DVec2::new(10.0, 26.0), "P", &LABEL);

    svg.text(
        DVec2::new(20.0, height - 50.0),
        "N = (P − C) / r,  |N| = 1",
        &LABEL,
    );
    svg.text(DVec2::new(20.0, height - 22.0), "cos θ = ⟨l, N⟩", &LABEL);
    svg.text(
        DVec2::new(WIDTH - 20.0, height - 22.0),
        "l: the unit vector to the light",
        &NOTE.anchor(Anchor::End),
    );
    svg.finish()
}
