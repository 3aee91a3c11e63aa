//! `stage10_area_light --check-functions N`: the course's check of the chapter's
//! deterministic functions, run by the stage's own binary (so that `cargo learn
//! check` calls the learner's): N seeded lamps, points and rays, from lamps of radius
//! 1e-7 far away to points just outside a lamp, and the scene line by line. The
//! cone's sampler has its own check (`sampler_check`). Not part of the listings: the
//! tool's.

use common::cases::{self, Case, number, optional, point, shown, stream, unit};
use common::{DVec3, PointLight, Ray};

use crate::{Cone, Lamp, scene};

/// A light of the cases: a point (radius 0) one time in eight, else a lamp whose
/// radius runs from 1e-7 to 20.
fn light(k: u32) -> PointLight {
    let mut rng = stream(1001, k);
    let position = point(&mut rng, DVec3::ZERO, 50.0);
    let radius = if k.is_multiple_of(8) {
        0.0
    } else {
        libm::pow(10.0, -7.0 + 8.3 * rng.uniform())
    };
    PointLight {
        position,
        power: 1e3 + 1e5 * rng.uniform(),
        radius,
    }
}

fn lamp_words(lamp: &Lamp) -> String {
    // The ball's name is the lamp's own affair.
    format!(
        "centre {} radius {} material {} radiance {}",
        cases::vector(lamp.ball.center),
        number(lamp.ball.radius),
        cases::material(&lamp.ball.material),
        number(lamp.radiance)
    )
}

fn cone_words(cone: &Cone) -> String {
    format!(
        "axis {} distance {} radius {} one_minus_cos_max {}",
        cases::vector(cone.axis),
        number(cone.distance),
        number(cone.radius),
        number(cone.one_minus_cos_max)
    )
}

/// The chapter's cases.
pub fn cases(count: u32) -> Vec<Case> {
    let mut all = Vec::new();
    for k in 0..count {
        let light = light(k);
        let words = format!(
            "a light of power {} at {} and radius {}",
            light.power,
            shown(light.position),
            light.radius
        );
        all.push(Case::of("Lamp::of", words.clone(), || {
            optional(Lamp::of(&light), |lamp| lamp_words(&lamp))
        }));
        if light.radius == 0.0 {
            continue;
        }
        // The book's lamp, made here, so that the cases below check their own
        // function alone.
        let lamp = Lamp {
            ball: common::Sphere::new(
                "lamp",
                light.position,
                light.radius,
                common::Material::Diffuse {
                    albedo: DVec3::ZERO,
                },
            ),
            radiance: light.power
                / (4.0
                    * std::f64::consts::PI
                    * std::f64::consts::PI
                    * light.radius
                    * light.radius),
        };
        let mut rng = stream(1002, k);
        // A point: inside the lamp, just outside it, or far away.
        let at = match k % 4 {
            0 => {
                light.position + unit(&mut rng) * light.radius * 0.9 * rng.uniform()
            }
            1 => {
                light.position
                    + unit(&mut rng) * light.radius * (1.0 + 1e-6 + rng.uniform())
            }
            _ => point(&mut rng, DVec3::ZERO, 60.0),
        };
        all.push(Case::of(
            "Cone::towards",
            format!("{words}, the point {}", shown(at)),
            || optional(Cone::towards(&lamp, at), |cone| cone_words(&cone)),
        ));
        if let Some(cone) = book_cone(&lamp, at) {
            all.push(Case::of(
                "Cone::solid_angle",
                format!("the cone {}", cone_words(&cone)),
                || number(cone.solid_angle()),
            ));
        }
        // A ray from the point, towards the lamp or anywhere, and a surface before
        // or beyond it, or none.
        let target = if k.is_multiple_of(2) {
            light.position + unit(&mut rng) * light.radius * 1.2 * rng.uniform()
        } else {
            point(&mut rng, DVec3::ZERO, 60.0)
        };
        if (target - at).length() < 1e-9 {
            continue;
        }
        let ray = Ray::new(at, (target - at).normalize());
        let surface = match k % 3 {
            0 => None,
            _ => Some(100.0 * rng.uniform()),
        };
        all.push(Case::of(
            "Lamp::met_first",
            format!(
                "{words}, {} and a surface at {surface:?}",
                cases::ray_inputs(&ray)
            ),
            || lamp.met_first(&ray, surface).to_string(),
        ));
    }
    all.extend(cases::scene_cases("scene", 12, scene));
    all
}

/// The book's cone, made here (its `solid_angle` is checked on its own).
fn book_cone(lamp: &Lamp, point: DVec3) -> Option<Cone> {
    let to_centre = lamp.ball.center - point;
    let d2 = to_centre.length_squared();
    let r = lamp.ball.radius;
    if d2 <= r * r {
        return None;
    }
    let sin2_max = r * r / d2;
    let cos_max = (1.0 - sin2_max).sqrt();
    let distance = d2.sqrt();
    Some(Cone {
        axis: to_centre / distance,
        distance,
        radius: r,
        one_minus_cos_max: sin2_max / (1.0 + cos_max),
    })
}
