//! Chapter 8: one path of chapter 8's estimate, traced through its scene
//! (`stage8_indirect::scene()`, `Scene::hit`, `direct_light`, `cosine_direction`)
//! exactly as `stage8_indirect::radiance` traces it, seen from above: at each
//! diffuse hit the shadow ray to the light and the path's weight so far, the
//! product of the albedos met before.

use common::glam::{DVec2, DVec3};
use common::random::PixelRng;
use common::{Material, Ray};
use stage2_spheres::Scene;
use stage4_shadows::{EPSILON, direct_light, light_visible};
use stage5_mirror::reflect;
use stage6_refraction::through_glass;
use stage8_indirect::cosine_direction;

use super::style::{
    GLASS_FILL, GREY, INK, LABEL, NOTE, ORANGE, OUTLINE, RAY, SPHERE_FILL,
    TO_LIGHT, WIDTH,
};
use super::svg::{Anchor, Font, Pen, Svg, View};

/// The caption.
pub const CAPTION: &str = "One path of chapter 8, seen from above: at each diffuse hit, the shadow ray to the light, and the weight so far, the product of the albedos met before";

/// The image size of Figures 9 to 12.
pub const IMAGE: u32 = 512;

/// The pixel and the sample whose path is drawn (seed 0, as the figures).
pub const PATH: (u32, u32, u32) = (150, 400, 0);

/// One hit of the path.
#[derive(Clone, Debug)]
pub struct Step {
    /// Where the path meets a surface.
    pub point: DVec3,
    /// The surface's name in the scene.
    pub name: String,
    /// Its albedo, for a diffuse surface; `None` for the mirror or glass.
    pub albedo: Option<DVec3>,
    /// The path's weight on arriving: the product of the albedos before.
    pub weight: DVec3,
    /// Whether the light is in sight (diffuse hits only).
    pub lit: bool,
    /// The direct light gathered here, before the weight.
    pub direct: DVec3,
}

/// A traced path: its camera ray, its hits and the radiance it brings back.
#[derive(Clone, Debug)]
pub struct Path {
    /// The camera ray.
    pub ray: Ray,
    /// Every hit, in order.
    pub steps: Vec<Step>,
    /// The sum of `weight * direct` over the hits: what `stage8_indirect::radiance`
    /// returns.
    pub radiance: DVec3,
}

/// Traces the path of sample `sample` of pixel (x, y) as
/// `stage8_indirect::radiance` does (without Russian roulette), recording each hit.
pub fn trace(scene: &Scene, x: u32, y: u32, sample: u32) -> Path {
    let camera_ray = scene.camera.rays(IMAGE, IMAGE).through_pixel(x, y);
    let mut rng = PixelRng::new(0, x, y, sample);
    let mut radiance = DVec3::ZERO;
    let mut weight = DVec3::ONE;
    let mut ray = camera_ray;
    let mut bounces_left = scene.bounces;
    let mut steps = Vec::new();
    while let Some(hit) = scene.hit(&ray) {
        let (point, normal) = (hit.point, hit.normal);
        let mut step = Step {
            point,
            name: hit.name.to_string(),
            albedo: None,
            weight,
            lit: false,
            direct: DVec3::ZERO,
        };
        let next = match *hit.material {
            Material::Diffuse { albedo } => {
                step.albedo = Some(albedo);
                step.direct = direct_light(scene, &hit, albedo, EPSILON);
                step.lit = light_visible(scene, &hit, EPSILON)
                    && (scene.light.position - point).dot(normal) > 0.0;
                radiance += weight * step.direct;
                if bounces_left == 0 {
                    None
                } else {
                    weight *= albedo;
                    Some(Ray::new(
                        point + EPSILON * normal,
                        cosine_direction(normal, &mut rng),
                    ))
                }
            }
            _ if bounces_left == 0 => None,
            Material::Mirror => Some(Ray::new(
                point + EPSILON * normal,
                reflect(ray.direction, normal),
            )),
            Material::Glass { ior } => {
                Some(through_glass(&ray, &hit, ior, EPSILON))
            }
            _ => None,
        };
        steps.push(step);
        let Some(next) = next else { break };
        ray = next;
        bounces_left -= 1;
    }
    Path {
        ray: camera_ray,
        steps,
        radiance,
    }
}

/// The path drawn.
pub fn path() -> Path {
    trace(&stage8_indirect::scene(), PATH.0, PATH.1, PATH.2)
}

/// From above: x to the right, -z up the page.
fn top(p: DVec3) -> DVec2 {
    DVec2::new(p.x, -p.z)
}

/// A weight as `(0.48, 0.4, 0.56)`.
fn triple(v: DVec3) -> String {
    let short = |x: f64| {
        let text = format!("{x:.2}");
        let text = text.trim_end_matches('0').trim_end_matches('.');
        text.to_string()
    };
    format!("({}, {}, {})", short(v.x), short(v.y), short(v.z))
}

/// The diagram.
pub fn draw() -> String {
    let scene = stage8_indirect::scene();
    let path = path();
    let room = 600.0;
    let legend_line = 27.0;
    let crossings = seeming_crossings(&scene, &path);
    let notes = crossings.len() as f64;
    let height =
        room + 30.0 + legend_line * (path.steps.len() as f64 + notes) + 20.0;
    let view = View::fit(
        DVec2::new(-68.0, -68.0),
        DVec2::new(68.0, 68.0),
        DVec2::new(0.0, 0.0),
        DVec2::new(WIDTH, room),
    );
    let at = |p: DVec3| view.at(top(p));
    let mut svg = Svg::new(WIDTH, height, CAPTION);

    // The room: the sections of its four walls at the camera's height; the spheres
    // on the floor.
    for wall in scene
        .spheres
        .iter()
        .filter(|s| s.radius > 100.0 && s.center.y == 0.0)
    {
        let centre = top(wall.center);
        let towards_room = (-centre).normalize();
        let a0 = libm::atan2(towards_room.y, towards_room.x);
        let span = libm::asin(62.0 / wall.radius);
        let arc: Vec<DVec2> = (0..=24)
            .map(|k| a0 - span + 2.0 * span * f64::from(k) / 24.0)
            .map(|a| {
                view.at(
                    centre + wall.radius * DVec2::new(libm::cos(a), libm::sin(a))
                )
            })
            .collect();
        svg.polyline(&arc, &OUTLINE);
        let label = view.at(centre + (wall.radius - 4.5) * towards_room);
        let turn = match wall.name.as_str() {
            "left" => std::f64::consts::FRAC_PI_2,
            "right" => -std::f64::consts::FRAC_PI_2,
            _ => 0.0,
        };
        svg.text_turned(
            label + DVec2::new(0.0, 6.0),
            turn,
            &wall.name,
            &NOTE.anchor(Anchor::Middle),
        );
    }
    for sphere in scene.spheres.iter().filter(|s| s.radius < 100.0) {
        let fill = match sphere.material {
            Material::Glass { .. } => GLASS_FILL,
            _ => SPHERE_FILL,
        };
        svg.circle(
            at(sphere.center),
            view.len(sphere.radius),
            Some(&OUTLINE),
            fill,
        );
        svg.text(
            at(sphere.center) + DVec2::new(0.0, 7.0),
            &sphere.name,
            &NOTE.anchor(Anchor::Middle),
        );
    }

    // The light, and the shadow ray from each diffuse hit.
    let light = at(scene.light.position);
    for step in path.steps.iter().filter(|s| s.albedo.is_some()) {
        let pen = if step.lit {
            TO_LIGHT.width(1.8).dashed()
        } else {
            Pen::solid(GREY, 1.6).dashed()
        };
        svg.line(at(step.point), light, &pen);
    }
    svg.dot(light, 10.0, ORANGE);
    svg.text(
        light + DVec2::new(-14.0, -12.0),
        "light",
        &Font::new(LABEL.size, ORANGE).anchor(Anchor::End),
    );

    // The camera ray and the bounces.
    let camera = scene.camera.position;
    let mut from = at(camera);
    for (k, step) in path.steps.iter().enumerate() {
        let to = at(step.point);
        svg.id(&format!("segment-{k}"))
            .arrow(from, to, &RAY.width(2.2));
        from = to;
    }
    for (k, step) in path.steps.iter().enumerate() {
        let p = at(step.point);
        svg.id(&format!("hit-{k}")).circle(
            p,
            13.0,
            Some(&Pen::solid(INK, 1.6)),
            "white",
        );
        svg.text(
            p + DVec2::new(0.0, 6.0),
            &format!("{}", k + 1),
            &NOTE.anchor(Anchor::Middle).bold().colour(INK),
        );
    }
    svg.dot(at(camera), 6.0, INK);
    svg.text(at(camera) + DVec2::new(12.0, -8.0), "camera", &LABEL);

    // The legend: each hit, its weight on arrival, and whether it sees the light.
    let mut y = room + 24.0;
    let mut symbols = String::new();
    for (k, step) in path.steps.iter().enumerate() {
        let weight = if symbols.is_empty() {
            "1".to_string()
        } else {
            format!("{symbols} = {}", triple(step.weight))
        };
        let what = match (step.albedo, step.lit) {
            (None, _) => format!("{}: reflects, weight kept", step.name),
            (Some(_), lit) => format!(
                "{}: weight {weight}, {}",
                step.name,
                if lit { "light in sight" } else { "in shadow" }
            ),
        };
        svg.text(DVec2::new(16.0, y), &format!("P_{}", k + 1), &LABEL.bold());
        svg.text(DVec2::new(58.0, y), &what, &LABEL);
        if step.albedo.is_some() {
            symbols.push_str(&format!("a_{}", k + 1));
        }
        y += legend_line;
    }
    svg.text(
        DVec2::new(16.0, y + 6.0),
        &format!(
            "the path brings back the sum of weight × direct light: {}",
            triple(path.radiance)
        ),
        &NOTE,
    );
    for note in &crossings {
        y += legend_line;
        svg.text(DVec2::new(16.0, y + 6.0), note, &NOTE);
    }
    svg.finish()
}

/// For each ball that a shadow ray in sight of the light seems to cross, seen from
/// above, a note that says which rays, and that they pass above or below it: the
/// plan hides heights, and glass stops shadow rays.
fn seeming_crossings(scene: &Scene, path: &Path) -> Vec<String> {
    let light = scene.light.position;
    let mut notes = Vec::new();
    for ball in scene.spheres.iter().filter(|s| s.radius < 100.0) {
        let (mut which, mut above) = (Vec::new(), true);
        let lit_elsewhere = path
            .steps
            .iter()
            .enumerate()
            .filter(|(_, s)| s.lit && s.name != ball.name);
        for (k, step) in lit_elsewhere {
            // The point of the segment nearest the ball's centre, seen from above.
            let (a, b, c) = (top(step.point), top(light), top(ball.center));
            let along = (b - a).dot(c - a) / (b - a).length_squared();
            let s = along.clamp(0.0, 1.0);
            if (a + s * (b - a) - c).length() < ball.radius {
                which.push(format!("P{}", k + 1));
                above &= (step.point + s * (light - step.point)).y > ball.center.y;
            }
        }
        if let Some(last) = which.pop() {
            let rays = match which.is_empty() {
                true => format!("the shadow ray of {last} seems"),
                false => format!(
                    "the shadow rays of {} and {last} seem",
                    which.join(", ")
                ),
            };
            let side = if above { "above" } else { "below" };
            notes.push(format!(
                "seen from above, {rays} to cross the {} ball: they pass {side} it",
                ball.name
            ));
        }
    }
    notes
}
