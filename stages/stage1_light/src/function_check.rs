//! `stage1_light --check-functions N`: the course's check of the chapter's functions,
//! run by the stage's own binary (so that `cargo learn check` calls the learner's):
//! N seeded cases of each, printed by `common::cases`. Not part of the listings: the
//! tool's.

use common::cases::{
    self, Case, number, optional, point, shown, stream, unit, vector,
};
use common::{Camera, DVec3, Hit, Material, PointLight, Ray, Sphere};

use crate::{flat, irradiance, radiance, scene};

/// A camera: the course's for the first cases, then turned and widened at random.
fn camera(k: u32) -> Camera {
    let mut rng = stream(101, k);
    if k.is_multiple_of(4) {
        return Camera::course();
    }
    let position = point(&mut rng, DVec3::ZERO, 60.0);
    let look_at = point(&mut rng, DVec3::ZERO, 20.0);
    Camera {
        position,
        look_at,
        up: DVec3::Y,
        fov_degrees: 10.0 + 150.0 * rng.uniform(),
        ..Camera::course()
    }
}

/// A sphere and a ray towards it: aimed at a point within 1.5 radii of its centre
/// (so that about half miss), from outside, from inside, or pointing away, with a
/// few grazing by a millionth of the radius.
pub fn sphere_and_ray(k: u32) -> (Sphere, Ray) {
    let mut rng = stream(102, k);
    let centre = point(&mut rng, DVec3::ZERO, 50.0);
    let radius = 0.5 + 19.5 * rng.uniform();
    let white = Material::Diffuse { albedo: DVec3::ONE };
    let sphere = Sphere::new("ball", centre, radius, white);
    let ray = match k % 8 {
        // From inside.
        0 | 1 => {
            let origin = centre + unit(&mut rng) * radius * 0.9 * rng.uniform();
            Ray::new(origin, unit(&mut rng))
        }
        // Grazing, just inside or just outside the rim.
        2 => {
            let origin =
                centre + unit(&mut rng) * radius * (2.0 + 3.0 * rng.uniform());
            let towards = (centre - origin).normalize();
            let side = towards.cross(unit(&mut rng)).normalize();
            let miss = if rng.uniform() < 0.5 {
                1.0 + 1e-6
            } else {
                1.0 - 1e-6
            };
            let d = (centre - origin).length();
            // The tangent's angle, widened or narrowed by a millionth.
            let sin = (radius / d * miss).min(1.0);
            let cos = (1.0 - sin * sin).sqrt();
            Ray::new(origin, (cos * towards + sin * side).normalize())
        }
        // Pointing away from a sphere in front of the origin: behind the ray.
        3 => {
            let origin =
                centre + unit(&mut rng) * radius * (1.5 + 3.0 * rng.uniform());
            Ray::new(origin, (origin - centre).normalize())
        }
        _ => {
            let origin =
                centre + unit(&mut rng) * radius * (1.2 + 10.0 * rng.uniform());
            let target = centre + unit(&mut rng) * radius * 1.5 * rng.uniform();
            Ray::new(origin, (target - origin).normalize())
        }
    };
    (sphere, ray)
}

/// A ray from the camera or from around the scene, towards its sphere: within 1.3
/// radii of its centre, so that about half of them hit it.
pub fn scene_ray(k: u32, centre: DVec3, radius: f64) -> Ray {
    let mut rng = stream(103, k);
    let origin = if k.is_multiple_of(2) {
        Camera::course().position
    } else {
        point(&mut rng, DVec3::new(0.0, 20.0, 40.0), 30.0)
    };
    let target = centre + unit(&mut rng) * radius * 1.3 * rng.uniform();
    Ray::new(origin, (target - origin).normalize())
}

/// The chapter's cases, `count` of each function.
pub fn cases(count: u32) -> Vec<Case> {
    let mut all = Vec::new();
    for k in 0..count {
        let camera = camera(k);
        let mut rng = stream(104, k);
        let (width, height) = (
            1 + (rng.uniform() * 999.0) as u32,
            1 + (rng.uniform() * 999.0) as u32,
        );
        let rays = camera.rays(width, height);
        let (x, y) = (
            (rng.uniform() * f64::from(width)) as u32,
            (rng.uniform() * f64::from(height)) as u32,
        );
        let (u, v) = (
            rng.uniform() * f64::from(width),
            rng.uniform() * f64::from(height),
        );
        let image = format!(
            "a camera at {} looking at {} with a field of {:.2} degrees, an image of {width} x {height}",
            shown(camera.position),
            shown(camera.look_at),
            camera.fov_degrees
        );
        all.push(Case::of(
            "CameraRays::through_pixel",
            format!("pixel ({x}, {y}) of {image}"),
            || cases::ray(&rays.through_pixel(x, y)),
        ));
        all.push(Case::of(
            "CameraRays::through",
            format!("the point ({u}, {v}) of {image}"),
            || cases::ray(&rays.through(u, v)),
        ));
    }
    for k in 0..count {
        let (sphere, ray) = sphere_and_ray(k);
        let inputs = format!(
            "a ray from {} along {} and a sphere of centre {} and radius {}",
            shown(ray.origin),
            shown(ray.direction),
            shown(sphere.center),
            sphere.radius
        );
        all.push(Case::of("Sphere::intersect", inputs.clone(), || {
            optional(sphere.intersect(&ray), number)
        }));
        let on = sphere.center + unit(&mut stream(105, k)) * sphere.radius;
        all.push(Case::of(
            "Sphere::normal",
            format!(
                "the point {} of the sphere of centre {} and radius {}",
                shown(on),
                shown(sphere.center),
                sphere.radius
            ),
            || vector(sphere.normal(on)),
        ));
        // Where the ray meets the sphere's surface (or, when it misses, at distance
        // 10): the hit the book's `Hit::on_sphere` makes of it.
        let t = cases::sphere_distance(sphere.center, sphere.radius, &ray)
            .unwrap_or(10.0);
        all.push(Case::of(
            "Hit::on_sphere",
            format!("{inputs}, at t = {t}"),
            || cases::hit(&Hit::on_sphere(&ray, t, 0, &sphere)),
        ));
    }
    let room = scene();
    for k in 0..count {
        let ray = scene_ray(k, room.spheres[0].center, room.spheres[0].radius);
        let inputs = format!(
            "chapter 1's scene and the ray from {} along {}",
            shown(ray.origin),
            shown(ray.direction)
        );
        all.push(Case::of("flat", inputs.clone(), || {
            vector(flat(&room, &ray))
        }));
        all.push(Case::of("radiance", inputs, || {
            vector(radiance(&room, &ray))
        }));
        let mut rng = stream(106, k);
        let light = PointLight::new(
            point(&mut rng, DVec3::ZERO, 50.0),
            1e3 + 1e5 * rng.uniform(),
        );
        let at = point(&mut rng, DVec3::ZERO, 50.0);
        let normal = unit(&mut rng);
        all.push(Case::of(
            "irradiance",
            format!(
                "a light of power {} at {}, the point {} with the normal {}",
                light.power,
                shown(light.position),
                shown(at),
                shown(normal)
            ),
            || number(irradiance(&light, at, normal)),
        ));
    }
    all
}
