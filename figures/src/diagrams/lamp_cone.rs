//! Chapter 10: the cone of directions in which a spherical lamp is seen from a
//! point, and directions drawn evenly over it by
//! `stage10_area_light::Cone::sample`, from one seeded stream; a ball between the
//! point and part of the lamp stops some of the shadow rays (tested with
//! `Sphere::intersect`, as `direct_from_lamp` tests them with the scene): the point
//! is in the penumbra. Drawn in the plane of the point, its normal and the lamp's
//! centre; each direction is shown by its shadow as it would be seen in that plane.

use common::glam::{DVec2, DVec3};
use common::random::PixelRng;
use common::{Material, PointLight, Ray, Sphere};
use stage10_area_light::{Cone, Lamp};

use super::style::{
    GREY, INK, LABEL, NORMAL, NOTE, ORANGE, OUTLINE, RED, SPHERE_FILL, WIDTH,
};
use super::svg::{Anchor, Font, Pen, Svg, View};

/// The caption.
pub const CAPTION: &str = "From P the lamp fills a cone of half-angle θmax, sin θmax = r / d; shadow rays are drawn evenly over it, and those a ball stops leave P in the penumbra";

/// How many directions are drawn.
pub const COUNT: usize = 40;

/// The lamp: radius 2, at distance 6 from P, 35 degrees from the normal.
pub fn lamp() -> Lamp {
    let (sin, cos) = libm::sincos(35f64.to_radians());
    let light = PointLight {
        position: 6.0 * DVec3::new(sin, cos, 0.0),
        power: 1.0,
        radius: 2.0,
    };
    Lamp::of(&light).expect("a lamp of radius 2")
}

/// The ball that hides part of the lamp from P.
pub fn blocker() -> Sphere {
    let grey = Material::Diffuse {
        albedo: DVec3::splat(0.5),
    };
    Sphere::new("ball", DVec3::new(2.6, 2.0, 0.0), 0.6, grey)
}

/// One direction drawn from P: where it ends, and whether the ball stops it.
#[derive(Clone, Copy, Debug)]
pub struct ShadowRay {
    /// The unit direction.
    pub direction: DVec3,
    /// Where the ray ends: on the lamp, or on the ball.
    pub end: DVec3,
    /// Whether the ball is in the way.
    pub blocked: bool,
}

/// The directions, from the stream of seed 0, pixel (0, 0), sample 0.
pub fn shadow_rays() -> Vec<ShadowRay> {
    let lamp = lamp();
    let ball = blocker();
    let cone = Cone::towards(&lamp, DVec3::ZERO).expect("P is outside the lamp");
    let mut rng = PixelRng::new(0, 0, 0, 0);
    (0..COUNT)
        .map(|_| {
            let (direction, distance) = cone.sample(&mut rng);
            let ray = Ray::new(DVec3::ZERO, direction);
            match ball.intersect(&ray) {
                Some(t) if t < distance => ShadowRay {
                    direction,
                    end: ray.at(t),
                    blocked: true,
                },
                _ => ShadowRay {
                    direction,
                    end: ray.at(distance),
                    blocked: false,
                },
            }
        })
        .collect()
}

fn flat(p: DVec3) -> DVec2 {
    DVec2::new(p.x, p.y)
}

/// The diagram.
pub fn draw() -> String {
    let height = 480.0;
    let mut svg = Svg::new(WIDTH, height, CAPTION);
    let view = View::fit(
        DVec2::new(-3.2, -0.8),
        DVec2::new(8.0, 8.4),
        DVec2::new(10.0, 10.0),
        DVec2::new(WIDTH - 20.0, height - 70.0),
    );
    let lamp = lamp();
    let ball = blocker();
    let (c, r) = (flat(lamp.ball.center), lamp.ball.radius);
    let d = c.length();
    let p = view.at(DVec2::ZERO);

    // The surface and the normal.
    svg.line(
        view.at(DVec2::new(-3.0, 0.0)),
        view.at(DVec2::new(7.5, 0.0)),
        &OUTLINE,
    );
    svg.arrow(p, view.at(DVec2::new(0.0, 2.4)), &NORMAL);
    svg.text(view.at(DVec2::new(-0.45, 2.3)), "N", &LABEL);
    svg.text(view.at(DVec2::new(-0.5, -0.55)), "P", &LABEL);

    // The shadow rays.
    let rays = shadow_rays();
    for (k, ray) in rays.iter().enumerate() {
        let pen = if ray.blocked {
            Pen::solid(RED, 1.4).dashed()
        } else {
            Pen::solid(ORANGE, 1.2)
        };
        svg.id(&format!("ray-{k}"))
            .line(p, view.at(flat(ray.end)), &pen);
    }

    // The lamp, the ball, and the cone's edges: tangent from P to the lamp.
    svg.id("lamp").circle(
        view.at(c),
        view.len(r),
        Some(&Pen::solid(ORANGE, 2.4)),
        "#fff4d6",
    );
    svg.id("ball").circle(
        view.at(flat(ball.center)),
        view.len(ball.radius),
        Some(&OUTLINE),
        SPHERE_FILL,
    );
    let theta_max = libm::asin(r / d);
    let axis = libm::atan2(c.y, c.x);
    let tangent = (d * d - r * r).sqrt();
    for (side, angle) in [
        ("edge-left", axis + theta_max),
        ("edge-right", axis - theta_max),
    ] {
        let (sin, cos) = libm::sincos(angle);
        let end = view.at(tangent * DVec2::new(cos, sin));
        svg.id(side).line(p, end, &Pen::solid(INK, 1.6));
    }
    svg.id("axis")
        .line(p, view.at(c), &Pen::solid(GREY, 1.2).dashed());
    svg.dot(view.at(c), 3.5, INK);
    // theta_max, between the axis and the left edge.
    let radius = view.len(1.7);
    svg.arc(p, radius, axis, axis + theta_max, &Pen::solid(INK, 1.6));
    let (sin, cos) = libm::sincos(axis + theta_max + 0.12);
    svg.text(
        p + (radius - 20.0) * DVec2::new(cos, -sin),
        "θ_{max}",
        &LABEL,
    );
    let font = Font::new(LABEL.size, ORANGE);
    svg.text(
        view.at(c + DVec2::new(0.3, r + 0.35)),
        "lamp, radius r",
        &font,
    );
    svg.text(view.at(c * 0.62 + DVec2::new(-0.55, 0.2)), "d", &LABEL);
    svg.text(
        view.at(flat(ball.center) + DVec2::new(0.75, -0.25)),
        "a ball",
        &LABEL,
    );

    let blocked = rays.iter().filter(|ray| ray.blocked).count();
    svg.text(
        DVec2::new(WIDTH - 16.0, height - 44.0),
        "sin θ_{max} = r / d",
        &LABEL.anchor(Anchor::End),
    );
    svg.text(
        DVec2::new(WIDTH - 16.0, height - 16.0),
        &format!("{COUNT} shadow rays drawn evenly over the cone, {blocked} stopped by the ball"),
        &NOTE.anchor(Anchor::End),
    );
    svg.finish()
}
