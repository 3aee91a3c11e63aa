//! Chapter 10: the lamp counted once. At a diffuse point the shadow ray aimed at the
//! lamp brings its light; a bounce from there that meets the lamp adds nothing
//! (`lamp_counts` is false), or the lamp would be counted twice. A ray reflected by
//! the mirror that meets the lamp counts it: no shadow ray could have seen the lamp
//! that way. The mirror's ray is found with the code's own `Sphere::intersect` and
//! `reflect`, in the plane z = 0.

use common::glam::{DVec2, DVec3};
use common::{Material, Ray, Sphere};
use stage5_mirror::reflect;

use super::style::{
    BLUE, GREY, INK, LABEL, NOTE, ORANGE, OUTLINE, RAY, SPHERE_FILL, TO_LIGHT,
    WIDTH,
};
use super::svg::{Anchor, Font, Pen, Svg, View};

/// The caption.
pub const CAPTION: &str = "The lamp counted once: at a diffuse point P the shadow ray brings the lamp's light; P's bounce that meets the lamp adds nothing (the shadow ray counted it); a ray from the mirror that meets the lamp counts it, since no shadow ray sees the lamp in a mirror";

/// The drawn scene and its rays, in the plane z = 0.
#[derive(Clone, Debug)]
pub struct Setup {
    /// The lamp.
    pub lamp: Sphere,
    /// The mirror ball.
    pub mirror: Sphere,
    /// Where the camera is.
    pub camera: DVec3,
    /// The diffuse point on the floor, y = 0.
    pub point: DVec3,
    /// The point of the lamp its shadow ray is aimed at.
    pub aimed: DVec3,
    /// P's bounce, which happens to meet the lamp.
    pub bounce: Ray,
    /// The camera's ray that meets the mirror.
    pub to_mirror: Ray,
    /// The ray the mirror reflects, which meets the lamp.
    pub reflected: Ray,
}

/// The scene, and a camera ray whose reflection in the mirror meets the lamp's
/// centre most nearly (searched over a fan of directions).
pub fn setup() -> Setup {
    let white = Material::Diffuse { albedo: DVec3::ONE };
    let lamp = Sphere::new("lamp", DVec3::new(4.5, 6.0, 0.0), 1.2, white);
    let mirror =
        Sphere::new("mirror", DVec3::new(-5.0, 2.0, 0.0), 2.0, Material::Mirror);
    let camera = DVec3::new(-9.5, 7.5, 0.0);
    let point = DVec3::new(2.5, 0.0, 0.0);
    let aimed = lamp.center + DVec3::new(-0.6, -0.3, 0.0);
    let bounce_target = lamp.center + DVec3::new(0.5, -0.4, 0.0);
    let bounce = Ray::new(point, (bounce_target - point).normalize());
    let mut best: Option<(f64, Ray, Ray)> = None;
    for k in 0..=2000 {
        let angle = -1.2 + 1.0 * f64::from(k) / 2000.0; // radians below the horizontal
        let ray =
            Ray::new(camera, DVec3::new(libm::cos(angle), libm::sin(angle), 0.0));
        let Some(t) = mirror.intersect(&ray) else {
            continue;
        };
        let at = ray.at(t);
        let out = Ray::new(at, reflect(ray.direction, mirror.normal(at)));
        let miss = (lamp.center - out.origin).cross(out.direction).length();
        let ahead = (lamp.center - out.origin).dot(out.direction) > 0.0;
        if ahead && best.as_ref().is_none_or(|(m, _, _)| miss < *m) {
            best = Some((miss, ray, out));
        }
    }
    let (_, to_mirror, reflected) =
        best.expect("a ray that the mirror sends to the lamp");
    Setup {
        lamp,
        mirror,
        camera,
        point,
        aimed,
        bounce,
        to_mirror,
        reflected,
    }
}

/// The diagram.
pub fn draw() -> String {
    let s = setup();
    let plane = 360.0;
    let legend_line = 27.0;
    let height = plane + 3.0 * legend_line + 40.0;
    let view = View::fit(
        DVec2::new(-10.5, -0.8),
        DVec2::new(7.0, 8.0),
        DVec2::new(10.0, 10.0),
        DVec2::new(WIDTH - 20.0, plane - 20.0),
    );
    let at = |p: DVec3| view.at(DVec2::new(p.x, p.y));
    let mut svg = Svg::new(WIDTH, height, CAPTION);
    svg.line(
        at(DVec3::new(-10.5, 0.0, 0.0)),
        at(DVec3::new(7.0, 0.0, 0.0)),
        &OUTLINE,
    );
    svg.text(
        at(DVec3::new(6.8, 0.0, 0.0)) + DVec2::new(0.0, 22.0),
        "floor",
        &NOTE.anchor(Anchor::End),
    );
    svg.id("mirror").circle(
        at(s.mirror.center),
        view.len(s.mirror.radius),
        Some(&OUTLINE),
        SPHERE_FILL,
    );
    svg.text(
        at(s.mirror.center) + DVec2::new(0.0, 7.0),
        "mirror",
        &NOTE.anchor(Anchor::Middle),
    );
    svg.id("lamp").circle(
        at(s.lamp.center),
        view.len(s.lamp.radius),
        Some(&Pen::solid(ORANGE, 2.0)),
        "#ffe6b3",
    );
    svg.text(
        at(s.lamp.center) + DVec2::new(0.0, -view.len(s.lamp.radius) - 10.0),
        "lamp",
        &Font::new(LABEL.size, ORANGE).anchor(Anchor::Middle),
    );

    // The path to P, its shadow ray and its bounce.
    svg.arrow(at(s.camera), at(s.point), &RAY.width(2.2));
    svg.id("shadow")
        .line(at(s.point), at(s.aimed), &TO_LIGHT.width(2.0).dashed());
    let on_lamp = |ray: &Ray| {
        let t = s.lamp.intersect(ray).expect("the ray meets the lamp");
        ray.at(t)
    };
    let met = on_lamp(&s.bounce);
    svg.id("bounce")
        .arrow(at(s.point), at(met), &Pen::solid(BLUE, 2.2));
    svg.circle(at(met), 8.0, Some(&Pen::solid(GREY, 2.0)), "white");
    svg.dot(at(s.point), 6.0, INK);
    svg.text(
        at(s.point) + DVec2::new(0.0, 24.0),
        "P",
        &LABEL.bold().anchor(Anchor::Middle),
    );

    // The path by way of the mirror.
    let on_mirror = s.reflected.origin;
    svg.arrow(at(s.camera), at(on_mirror), &RAY.width(2.2));
    let seen = on_lamp(&s.reflected);
    svg.id("reflected")
        .arrow(at(on_mirror), at(seen), &RAY.width(2.2));
    svg.dot(at(seen), 7.0, ORANGE);
    svg.dot(at(s.camera), 6.0, INK);
    svg.text(at(s.camera) + DVec2::new(10.0, -10.0), "camera", &LABEL);

    // The key.
    let mut y = plane + 20.0;
    for (mark, words) in [
        (
            "dashed",
            "P's shadow ray brings the lamp's light: counted here",
        ),
        (
            "white",
            "P's bounce meets the lamp: adds nothing, or the lamp counts twice",
        ),
        (
            "orange",
            "the mirror's ray meets the lamp: counted, as no shadow ray could",
        ),
    ] {
        let p = DVec2::new(30.0, y - 6.0);
        match mark {
            "dashed" => {
                svg.line(
                    p - DVec2::new(14.0, 0.0),
                    p + DVec2::new(14.0, 0.0),
                    &TO_LIGHT.width(2.0).dashed(),
                );
            }
            "white" => {
                svg.circle(p, 8.0, Some(&Pen::solid(GREY, 2.0)), "white");
            }
            _ => {
                svg.dot(p, 7.0, ORANGE);
            }
        }
        svg.text(DVec2::new(56.0, y), words, &NOTE.colour(INK));
        y += legend_line;
    }
    svg.finish()
}
