//! The fast engine of chapters 14 and 15 (Appendix A, part two): the same paths as
//! chapter 13's loop ([`stage13_meshes::path`]) and chapter 15's, with the scene's
//! spheres asked four at a time (chapter 8's packed spheres,
//! [`Packed`](stage8_indirect::packed::Packed)), and the meshes through their trees.
//!
//! Every operation that decides a pixel is the chapters' own, in the same order:
//! the same camera and lens points, the same random numbers drawn in the same
//! order, the same hit for every ray (the packed spheres give chapter 2's closest
//! hit and chapter 1's shadow answer, to the bit), the same light. So the two give
//! the same pixels; `tests/engines.rs` renders every figure of both stages both
//! ways and compares them. `--plain` runs the chapters' code.

use std::f64::consts::PI;

use common::random::PixelRng;
use common::{CameraRays, DVec3, Material, Ray, rays};
use stage5_mirror::reflect;
use stage8_indirect::packed::Packed;
use stage8_indirect::{cosine_direction, survives};
use stage9_antialiasing::pixel_point;
use stage10_area_light::{Cone, Lamp};
use stage11_depth_of_field::{Lens, Stage11, through_lens};
use stage13_meshes::{Hit, Scene, above, glass, leaves};

/// What the fast engine needs of a scene beyond chapter 13's: how a diffuse
/// surface reflects at a hit (chapter 15's textures answer it their way).
pub trait Surfaces: Sync {
    /// Chapter 13's scene: spheres, meshes with their trees, light, camera.
    fn meshes(&self) -> &Scene;

    /// The albedo of the surface at `hit` if it is diffuse (`None` for a mirror,
    /// glass, or a material the stage does not shade).
    fn diffuse_albedo(&self, hit: &Hit) -> Option<DVec3>;
}

/// Chapter 13's scene shades its diffuse materials with their albedo.
impl Surfaces for Scene {
    fn meshes(&self) -> &Scene {
        self
    }

    fn diffuse_albedo(&self, hit: &Hit) -> Option<DVec3> {
        match *hit.material {
            Material::Diffuse { albedo } => Some(albedo),
            _ => None,
        }
    }
}

/// The scene's two questions, answered with the spheres packed.
struct Queries<'a> {
    scene: &'a Scene,
    packed: Packed,
}

impl<'a> Queries<'a> {
    fn of(scene: &'a Scene) -> Self {
        Queries {
            scene,
            packed: Packed::of(&scene.spheres),
        }
    }

    /// Chapter 13's `Scene::hit`: the closest sphere, then a closer triangle.
    fn hit(&self, ray: &Ray) -> Option<Hit<'a>> {
        rays::count();
        let sphere = self.packed.closest(ray).map(|(index, t)| {
            let on =
                common::Hit::on_sphere(ray, t, index, &self.scene.spheres[index]);
            Hit::of_sphere(on)
        });
        if self.scene.meshes.is_empty() {
            return sphere;
        }
        self.scene.closer_mesh_hit(ray, sphere)
    }

    /// Chapter 13's `Scene::blocked`.
    fn blocked(&self, ray: &Ray, distance: f64) -> bool {
        rays::count();
        self.packed.any_closer_than(ray, distance)
            || self
                .scene
                .meshes
                .iter()
                .any(|mesh| mesh.any_closer(ray, distance))
    }
}

/// The mean of the pixel's paths, as chapter 11's `Stage11::mean_of` takes it:
/// each through its point of the pixel and of the lens, followed by [`path`].
pub fn mean_radiance<S: Surfaces>(
    chapter11: &Stage11,
    surfaces: &S,
    camera: &CameraRays,
    x: u32,
    y: u32,
) -> DVec3 {
    let scene = surfaces.meshes();
    let queries = Queries::of(scene);
    let paths = chapter11.paths;
    let lens = Lens::of(&scene.camera);
    paths.mean(x, y, |camera_rng, rng| {
        let (u, v) = pixel_point(&scene.filter, x, y, camera_rng);
        let ray = match &lens {
            Some(lens) => through_lens(camera, lens, u, v, camera_rng),
            None => camera.through(u, v),
        };
        path(&queries, surfaces, ray, rng, paths.epsilon, paths.roulette)
    })
}

/// Chapter 15's loop (chapter 13's, where a surface is diffuse when `surfaces` gives
/// it an albedo), asking `queries`.
fn path<S: Surfaces>(
    queries: &Queries,
    surfaces: &S,
    ray: Ray,
    rng: &mut PixelRng,
    epsilon: f64,
    roulette: bool,
) -> DVec3 {
    let scene = queries.scene;
    let lamp = Lamp::of(&scene.light);
    let mut radiance = DVec3::ZERO;
    let mut weight = DVec3::ONE;
    let mut ray = ray;
    let mut bounces_left = scene.bounces;
    let mut lamp_counts = true;
    loop {
        let hit = queries.hit(&ray);
        if let Some(lamp) = &lamp
            && lamp.met_first(&ray, hit.map(|hit| hit.t))
        {
            if lamp_counts {
                radiance += weight * lamp.radiance;
            }
            return radiance;
        }
        let Some(hit) = hit else {
            return radiance;
        };
        let (normal, lift) = (hit.normal, above(&hit, epsilon));
        ray = match (surfaces.diffuse_albedo(&hit), *hit.material) {
            (Some(albedo), _) => {
                let direct = match &lamp {
                    None => Some(direct_light(queries, &hit, albedo, epsilon)),
                    Some(lamp) => {
                        direct_from_lamp(queries, &hit, albedo, lamp, epsilon, rng)
                    }
                };
                if let Some(direct) = direct {
                    radiance += weight * direct;
                }
                lamp_counts = direct.is_none();
                if bounces_left == 0 {
                    return radiance;
                }
                weight *= albedo;
                if roulette && !survives(&mut weight, albedo, rng) {
                    return radiance;
                }
                let direction = cosine_direction(normal, rng);
                if !leaves(&hit, direction, true) {
                    return radiance;
                }
                Ray::new(lift, direction)
            }
            _ if bounces_left == 0 => return radiance,
            (None, Material::Mirror) => {
                lamp_counts = true;
                let direction = reflect(ray.direction, normal);
                if !leaves(&hit, direction, true) {
                    return radiance;
                }
                Ray::new(lift, direction)
            }
            (None, Material::Glass { ior }) => {
                lamp_counts = true;
                let Some(next) = glass(&ray, &hit, ior, epsilon, rng) else {
                    return radiance;
                };
                next
            }
            _ => return radiance,
        };
        bounces_left -= 1;
    }
}

/// Chapter 13's `direct_light`, asking `queries`.
fn direct_light(
    queries: &Queries,
    hit: &Hit,
    albedo: DVec3,
    epsilon: f64,
) -> DVec3 {
    let light = &queries.scene.light;
    let to_light = light.position - hit.point;
    let d2 = to_light.length_squared();
    let cos = to_light.dot(hit.normal) / d2.sqrt();
    if cos <= 0.0 {
        return DVec3::ZERO;
    }
    let origin = above(hit, epsilon);
    let to_light = light.position - origin;
    let distance = to_light.length();
    if queries.blocked(&Ray::new(origin, to_light / distance), distance) {
        return DVec3::ZERO;
    }
    albedo * (light.power * cos / (4.0 * PI * PI * d2))
}

/// Chapter 13's `direct_from_lamp`, asking `queries`.
fn direct_from_lamp(
    queries: &Queries,
    hit: &Hit,
    albedo: DVec3,
    lamp: &Lamp,
    epsilon: f64,
    rng: &mut PixelRng,
) -> Option<DVec3> {
    let cone = Cone::towards(lamp, hit.point)?;
    let (direction, distance) = cone.sample(rng);
    let cos = direction.dot(hit.normal);
    if cos <= 0.0 {
        return Some(DVec3::ZERO);
    }
    if queries.blocked(&Ray::new(above(hit, epsilon), direction), distance) {
        return Some(DVec3::ZERO);
    }
    Some(albedo * (lamp.radiance * cos * cone.solid_angle() / PI))
}
