//! Chapter 4: shadow acne, magnified. A real hit point of Figure 4 on the centre
//! sphere, found by tracing the figure's rays: computed a rounding error below the
//! surface, its shadow ray (from `P`) meets its own sphere at once; the one from
//! `P + ε N` reaches the light.

use common::Ray;
use common::glam::{DVec2, DVec3};
use stage2_spheres::Scene;
use stage4_shadows::{EPSILON, light_visible};

use super::style::{
    GREEN, GREY, INK, LABEL, NORMAL, NOTE, OUTLINE, RED, SPHERE_FILL, TO_LIGHT,
    WIDTH,
};
use super::svg::{Anchor, Font, Pen, Svg};

/// The caption.
pub const CAPTION: &str = "Shadow acne, magnified: the computed P lies a rounding error below the surface, and its shadow ray meets its own sphere; from P + εN it reaches the light";

/// The image size of Figure 4.
pub const IMAGE: u32 = 512;

/// A point of Figure 4 that shadows itself without the offset.
#[derive(Clone, Copy, Debug)]
pub struct Acne {
    /// The pixel, column and row.
    pub pixel: (u32, u32),
    /// The hit point as computed, `o + t d`.
    pub point: DVec3,
    /// The sphere's normal there.
    pub normal: DVec3,
    /// How far below the surface the computed point is: `r - |P - C|`.
    pub depth: f64,
    /// Where the shadow ray from `P` meets the sphere again.
    pub self_hit: f64,
    /// The unit direction from `P` to the light.
    pub to_light: DVec3,
}

/// The first pixel of Figure 4, row by row, whose ray meets the centre sphere
/// facing the light at a point that the shadow ray from `P` finds in shadow and the
/// one from `P + ε N` lit.
pub fn acne() -> Acne {
    let scene: Scene = stage4_shadows::scene();
    let rays = scene.camera.rays(IMAGE, IMAGE);
    let centre = &scene.spheres[0];
    for y in 0..IMAGE {
        for x in 0..IMAGE {
            let Some(hit) = scene.closest_hit(&rays.through_pixel(x, y)) else {
                continue;
            };
            let to_light = (scene.light.position - hit.point).normalize();
            if hit.name != centre.name || to_light.dot(hit.normal) <= 0.0 {
                continue;
            }
            if light_visible(&scene, &hit, 0.0)
                || !light_visible(&scene, &hit, EPSILON)
            {
                continue;
            }
            let shadow = Ray::new(hit.point, to_light);
            let self_hit = centre.intersect(&shadow).expect("it shadows itself");
            return Acne {
                pixel: (x, y),
                point: hit.point,
                normal: hit.normal,
                depth: centre.radius - (hit.point - centre.center).length(),
                self_hit,
                to_light,
            };
        }
    }
    unreachable!("Figure 4 has acne on the centre sphere")
}

/// A number as `1.8 × 10^{-15}`, in the labels' markup.
fn scientific(x: f64) -> String {
    let text = format!("{x:.1e}");
    let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
    format!("{mantissa} × 10^{{{}}}", exponent.replace('-', "−"))
}

/// The diagram.
pub fn draw() -> String {
    let acne = acne();
    let height = 430.0;
    let mut svg = Svg::new(WIDTH, height, CAPTION);
    let panel = WIDTH / 2.0;
    let surface = 250.0;
    // The light's direction, at its true angle from the normal; the rest is
    // magnified.
    let cos = acne.to_light.dot(acne.normal);
    let sin = (1.0 - cos * cos).sqrt();
    let towards_light = DVec2::new(sin, -cos);
    let below = 44.0; // the rounding error, drawn
    let offset = 88.0; // epsilon, drawn (not to scale)
    for (k, title) in ["ε = 0", "ε = 10^{−4}"].iter().enumerate() {
        let left = panel * k as f64;
        svg.text(
            DVec2::new(left + panel / 2.0, 30.0),
            title,
            &LABEL.anchor(Anchor::Middle).bold(),
        );
        // The sphere's surface, locally flat at this magnification, its inside
        // below.
        svg.rect(
            DVec2::new(left + 14.0, surface),
            DVec2::new(panel - 28.0, 110.0),
            SPHERE_FILL,
            None,
        );
        svg.id(&format!("surface-{k}")).line(
            DVec2::new(left + 14.0, surface),
            DVec2::new(left + panel - 14.0, surface),
            &OUTLINE,
        );
        let p = DVec2::new(left + 100.0, surface + below);
        svg.id(&format!("p-{k}")).dot(p, 6.0, INK);
        svg.text(p + DVec2::new(-12.0, 8.0), "P", &LABEL.anchor(Anchor::End));
        // The true point, straight above P on the surface.
        svg.line(p, DVec2::new(p.x, surface), &Pen::solid(GREY, 1.4).dotted());
        svg.text(
            DVec2::new(left + 24.0, surface + 96.0),
            "inside the sphere",
            &NOTE,
        );
        svg.text(
            DVec2::new(left + panel - 24.0, surface + 26.0),
            "surface",
            &NOTE.anchor(Anchor::End),
        );
        if k == 0 {
            let cross = p + (below / cos) * towards_light;
            let end = p + 190.0 * towards_light;
            svg.id("shadow-0").line(p, cross, &TO_LIGHT).line(
                cross,
                end,
                &Pen::solid(GREY, 1.6).dashed(),
            );
            let size = 9.0;
            let red = Pen::solid(RED, 3.4);
            svg.line(cross - DVec2::splat(size), cross + DVec2::splat(size), &red);
            svg.line(
                cross + DVec2::new(-size, size),
                cross + DVec2::new(size, -size),
                &red,
            );
            svg.text(
                DVec2::new(left + panel / 2.0, 74.0),
                "meets its own surface",
                &Font::new(LABEL.size, RED).anchor(Anchor::Middle),
            );
            svg.text(
                DVec2::new(left + panel / 2.0, 98.0),
                &format!("at t = {}: in shadow", scientific(acne.self_hit)),
                &NOTE.anchor(Anchor::Middle),
            );
        } else {
            let origin = DVec2::new(p.x, surface - (offset - below));
            svg.id("normal-1").arrow(p, origin, &NORMAL);
            svg.text(DVec2::new(p.x + 12.0, surface + 26.0), "εN", &LABEL);
            svg.id("origin-1").dot(origin, 6.0, INK);
            svg.text(
                origin + DVec2::new(-12.0, -6.0),
                "P + εN",
                &LABEL.anchor(Anchor::End),
            );
            svg.id("shadow-1").arrow(
                origin,
                origin + 190.0 * towards_light,
                &TO_LIGHT,
            );
            svg.text(
                DVec2::new(left + panel / 2.0, 74.0),
                "reaches the light: lit",
                &Font::new(LABEL.size, GREEN).anchor(Anchor::Middle),
            );
        }
    }
    svg.text(
        DVec2::new(WIDTH / 2.0, height - 42.0),
        &format!(
            "pixel ({}, {}) of Figure 4: P is {} below the surface",
            acne.pixel.0,
            acne.pixel.1,
            scientific(acne.depth)
        ),
        &NOTE.anchor(Anchor::Middle),
    );
    svg.text(
        DVec2::new(WIDTH / 2.0, height - 16.0),
        &format!(
            "not to scale: ε = 10^{{−4}} is {} times that",
            scientific(EPSILON / acne.depth)
        ),
        &NOTE.anchor(Anchor::Middle),
    );
    svg.finish()
}
