//! Chapter 5: reflection on the mirror sphere, `r = i - 2 <i, N> N`
//! (`stage5_mirror::reflect`), for a camera ray of chapter 5's image, drawn in its
//! plane of incidence.

use common::Ray;
use common::glam::{DVec2, DVec3};
use stage2_spheres::Scene;
use stage5_mirror::reflect;

use super::style::{
    BLUE, GREY, INK, LABEL, NORMAL, NOTE, OUTLINE, RAY, SPHERE_FILL, THIN, WIDTH,
};
use super::svg::{Anchor, Pen, Svg, View, on_page};

/// The caption.
pub const CAPTION: &str = "Reflection on the mirror sphere: r = i − 2⟨i, N⟩N; the part of i along N changes sign, the rest is kept, so r leaves at the angle θ at which i came in";

/// The image size of Figure 6.
pub const IMAGE: u32 = 512;

/// The pixel whose camera ray meets the mirror.
pub const PIXEL: (u32, u32) = (149, 257);

/// The drawn geometry, in the scene's coordinates.
#[derive(Clone, Copy, Debug)]
pub struct Geometry {
    /// The hit point on the mirror.
    pub point: DVec3,
    /// The incoming direction `i`.
    pub incoming: DVec3,
    /// The normal `N` there.
    pub normal: DVec3,
    /// `reflect(i, N)`.
    pub reflected: DVec3,
}

/// The camera ray through [`PIXEL`] of Figure 6, its hit on the mirror and its
/// reflection.
pub fn geometry() -> Geometry {
    let scene: Scene = stage5_mirror::scene();
    let ray: Ray = scene
        .camera
        .rays(IMAGE, IMAGE)
        .through_pixel(PIXEL.0, PIXEL.1);
    let hit = scene.closest_hit(&ray).expect("the ray meets the mirror");
    assert_eq!(hit.name, "mirror", "pixel {PIXEL:?} shows the mirror");
    Geometry {
        point: hit.point,
        incoming: ray.direction,
        normal: hit.normal,
        reflected: reflect(ray.direction, hit.normal),
    }
}

/// The diagram.
pub fn draw() -> String {
    let g = geometry();
    // The plane of incidence: along the surface in the ray's direction, and N up.
    let along = (g.incoming - g.incoming.dot(g.normal) * g.normal).normalize();
    let flat = |v: DVec3| DVec2::new(v.dot(along), v.dot(g.normal));
    let (i, n, r) = (flat(g.incoming), flat(g.normal), flat(g.reflected));
    let theta = libm::acos(-g.incoming.dot(g.normal));

    let height = 440.0;
    let length = 9.0;
    let view = View::fit(
        DVec2::new(-14.0, -8.0),
        DVec2::new(14.0, 9.0),
        DVec2::new(0.0, 10.0),
        DVec2::new(WIDTH, height - 80.0),
    );
    let p = view.at(DVec2::ZERO);
    let mut svg = Svg::new(WIDTH, height, CAPTION);

    // The mirror sphere's section: its centre is r below P along N.
    let radius = 10.0;
    svg.circle(
        view.at(-radius * n),
        view.len(radius),
        Some(&OUTLINE),
        SPHERE_FILL,
    );
    svg.line(
        view.at(DVec2::new(-13.0, 0.0)),
        view.at(DVec2::new(13.0, 0.0)),
        &Pen::solid(INK, 1.2),
    );
    svg.text(
        view.at(DVec2::new(13.0, 0.0)) + DVec2::new(0.0, -10.0),
        "tangent plane",
        &NOTE.anchor(Anchor::End),
    );
    svg.text(
        view.at(DVec2::new(0.0, -5.5)),
        "mirror sphere",
        &NOTE.anchor(Anchor::Middle),
    );

    // The construction: i carried on through the surface, then -2 <i, N> N up to
    // r's tip.
    let through = view.at(length * i);
    svg.line(p, through, &THIN.dashed());
    svg.arrow(
        through,
        view.at(length * r),
        &Pen::solid(GREY, 1.8).dashed(),
    );
    svg.text(
        through + 0.25 * (view.at(length * r) - through) + DVec2::new(12.0, 6.0),
        "−2⟨i, N⟩N",
        &NOTE,
    );

    // i, N and r.
    svg.id("incident").arrow(view.at(-length * i), p, &RAY);
    svg.id("normal")
        .arrow(p, view.at(0.75 * length * n), &NORMAL);
    svg.id("reflected")
        .arrow(p, view.at(length * r), &Pen::solid(BLUE, 2.6));
    svg.text(
        view.at(-length * i) + DVec2::new(-10.0, 0.0),
        "i",
        &LABEL.anchor(Anchor::End),
    );
    svg.text(view.at(length * r) + DVec2::new(10.0, 0.0), "r", &LABEL);
    svg.text(
        view.at(0.75 * length * n) + DVec2::new(0.0, -10.0),
        "N",
        &LABEL.anchor(Anchor::Middle),
    );
    svg.dot(p, 5.0, INK);
    svg.text(p + DVec2::new(8.0, 24.0), "P", &LABEL);

    // The two equal angles.
    let angle_of = |v: DVec2| libm::atan2(v.y, v.x);
    let up = angle_of(n);
    let arc = view.len(3.2);
    svg.arc(p, arc, up, angle_of(-i), &Pen::solid(INK, 1.6));
    svg.arc(p, arc, angle_of(r), up, &Pen::solid(INK, 1.6));
    let label = format!("θ = {:.1}°", theta.to_degrees());
    svg.text(
        p + (arc + 18.0) * on_page((up + angle_of(-i)) / 2.0),
        &label,
        &LABEL.anchor(Anchor::End),
    );
    svg.text(
        p + (arc + 18.0) * on_page((up + angle_of(r)) / 2.0),
        "θ",
        &LABEL,
    );

    // A white band under the sphere's section, for the legend.
    svg.rect(
        DVec2::new(0.0, height - 74.0),
        DVec2::new(WIDTH, 74.0),
        "white",
        None,
    );
    svg.text(
        DVec2::new(WIDTH / 2.0, height - 44.0),
        "r = i − 2⟨i, N⟩N",
        &LABEL.anchor(Anchor::Middle),
    );
    svg.text(
        DVec2::new(WIDTH / 2.0, height - 16.0),
        &format!(
            "the camera ray of pixel ({}, {}) of Figure 6, in its plane of incidence",
            PIXEL.0, PIXEL.1
        ),
        &NOTE.anchor(Anchor::Middle),
    );
    svg.finish()
}
