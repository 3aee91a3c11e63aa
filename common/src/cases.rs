//! The tool's function checks (not a chapter's code): a stage's binary, given
//! `--check-functions N`, calls its chapter's functions on N seeded cases each and
//! prints one line per case, `FUNCTION K ANSWER`, which `cargo learn check` compares
//! with the book's answers to the same cases. Run in a learner's copy, the binary
//! calls the learner's functions; linked into `learn`, the book's.
//!
//! A case that panics (a `todo!()` not yet written, a failed assertion) answers
//! `panicked: MESSAGE` instead of stopping the others.

use std::panic::{AssertUnwindSafe, catch_unwind};

use glam::{DVec2, DVec3};

use crate::course_scene::CourseScene;
use crate::random::PixelRng;
use crate::scene::Scene;
use crate::scene_file::SceneFile;
use crate::sphere::Sphere;

/// One call of a function and what it returned.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    /// The function's name, as in learn's table (`Sphere::intersect`).
    pub function: &'static str,
    /// Its inputs, in words, for the report.
    pub inputs: String,
    /// What it returned, as words and numbers.
    pub answer: String,
}

impl Case {
    /// Calls `answer`; a panic is answered `panicked: MESSAGE`.
    pub fn of(
        function: &'static str,
        inputs: String,
        answer: impl FnOnce() -> String,
    ) -> Self {
        let answer = match catch_unwind(AssertUnwindSafe(answer)) {
            Ok(answer) => answer,
            Err(payload) => {
                let message = payload
                    .downcast_ref::<&str>()
                    .map(|s| (*s).to_string())
                    .or_else(|| payload.downcast_ref::<String>().cloned())
                    .unwrap_or_else(|| "a panic".to_string());
                format!("panicked: {}", message.replace('\n', " "))
            }
        };
        Case {
            function,
            inputs,
            answer,
        }
    }

    /// The line the binary prints for case number `k`.
    pub fn line(&self, k: usize) -> String {
        format!("{} {k} {}", self.function, self.answer)
    }
}

/// What the binary does with `--check-functions N`: prints each case's line, the
/// panics of the learner's code kept off the terminal.
pub fn print(cases: &[Case]) -> std::process::ExitCode {
    for (k, case) in cases.iter().enumerate() {
        println!("{}", case.line(k));
    }
    std::process::ExitCode::SUCCESS
}

/// Runs `make` with panics silenced (their messages are in the answers) and prints
/// what it returns: the body of a stage's `--check-functions`.
pub fn main(make: impl FnOnce() -> Vec<Case>) -> std::process::ExitCode {
    std::panic::set_hook(Box::new(|_| {}));
    let cases = make();
    let _ = std::panic::take_hook();
    print(&cases)
}

/// A vector as three numbers, each written so that it reads back the same.
pub fn vector(v: DVec3) -> String {
    format!("{:?} {:?} {:?}", v.x, v.y, v.z)
}

/// A 2-vector as two numbers.
pub fn pair(v: DVec2) -> String {
    format!("{:?} {:?}", v.x, v.y)
}

/// A number that reads back the same.
pub fn number(x: f64) -> String {
    format!("{x:?}")
}

/// `Some(x)` as `f(x)`, `None` as `none`.
pub fn optional<T>(value: Option<T>, f: impl FnOnce(T) -> String) -> String {
    value.map_or_else(|| "none".to_string(), f)
}

/// A material as its kind and its numbers.
pub fn material(material: &crate::Material) -> String {
    match *material {
        crate::Material::Diffuse { albedo } => {
            format!("diffuse {}", vector(albedo))
        }
        crate::Material::Mirror => "mirror".to_string(),
        crate::Material::Glass { ior } => format!("glass {ior:?}"),
        crate::Material::Textured { texture } => format!("textured {texture}"),
    }
}

/// A sphere as its name, centre, radius and material.
pub fn sphere(sphere: &Sphere) -> String {
    format!(
        "{} {} {:?} {}",
        sphere.name,
        vector(sphere.center),
        sphere.radius,
        material(&sphere.material)
    )
}

/// A pixel filter as its kind and its numbers.
pub fn filter(filter: &crate::filter::Filter) -> String {
    match *filter {
        crate::filter::Filter::Centre => "centre".to_string(),
        crate::filter::Filter::Box { width } => format!("box {width:?}"),
        crate::filter::Filter::Gaussian { sigma } => format!("gaussian {sigma:?}"),
    }
}

/// A scene as lines: the camera, the light, each sphere (by name), the bounces, the
/// gamma and the filter (meshes and textures are checked by their own functions).
pub fn scene(scene: &SceneFile) -> Vec<String> {
    let camera = &scene.camera;
    let mut lines = vec![
        format!(
            "camera {} {} {} {:?} {:?} focus {}",
            vector(camera.position),
            vector(camera.look_at),
            vector(camera.up),
            camera.fov_degrees,
            camera.aperture_radius,
            optional(camera.focus_distance, number)
        ),
        format!(
            "light {} {:?} {:?}",
            vector(scene.light.position),
            scene.light.power,
            scene.light.radius
        ),
    ];
    // In order of their names: the order of a scene's list changes no picture.
    let mut spheres: Vec<&Sphere> = scene.spheres.iter().collect();
    spheres.sort_by(|a, b| a.name.cmp(&b.name));
    lines.extend(spheres.into_iter().map(sphere));
    lines.push(format!(
        "bounces {} gamma {:?} filter {}",
        scene.bounces,
        scene.gamma,
        filter(&scene.filter)
    ));
    lines
}

/// The seeded inputs of a check: stream `k` of the check numbered `check`.
pub fn stream(check: u32, k: u32) -> PixelRng {
    PixelRng::new(u64::from(check), k, 0, 0)
}

/// A unit vector evenly over the sphere of directions.
pub fn unit(rng: &mut PixelRng) -> DVec3 {
    loop {
        let v = DVec3::new(rng.uniform(), rng.uniform(), rng.uniform()) * 2.0 - 1.0;
        let length = v.length();
        if length > 0.1 && length <= 1.0 {
            return v / length;
        }
    }
}

/// A point of the cube of half-side `half` about `centre`.
pub fn point(rng: &mut PixelRng, centre: DVec3, half: f64) -> DVec3 {
    centre
        + (DVec3::new(rng.uniform(), rng.uniform(), rng.uniform()) * 2.0 - 1.0)
            * half
}

/// A ray through the course's room: from the camera (even `k`) or from a point
/// inside the room, towards a point of its front half, made unit.
pub fn room_ray(check: u32, k: u32) -> crate::Ray {
    let mut rng = stream(check, k);
    let origin = if k.is_multiple_of(2) {
        DVec3::new(0.0, 0.0, 55.0)
    } else {
        point(&mut rng, DVec3::new(0.0, 20.0, 0.0), 30.0)
    };
    let target = point(&mut rng, DVec3::new(0.0, 0.0, -10.0), 40.0);
    crate::Ray::new(origin, (target - origin).normalize())
}

/// A ray as its origin and direction.
pub fn ray(ray: &crate::Ray) -> String {
    format!("{} {}", vector(ray.origin), vector(ray.direction))
}

/// A ray in words, for a case's inputs.
pub fn ray_inputs(ray: &crate::Ray) -> String {
    format!(
        "the ray from {} along {}",
        shown(ray.origin),
        shown(ray.direction)
    )
}

/// A hit as its distance, point, normal, side and surface's name.
pub fn hit(hit: &crate::Hit) -> String {
    format!(
        "t {} point {} normal {} outside {} name {}",
        number(hit.t),
        vector(hit.point),
        vector(hit.normal),
        hit.outside,
        hit.name
    )
}

/// The course's painted room with its centre sphere and light (chapter 3's scene),
/// written out here, so that a check of a function that takes a scene does not
/// depend on the learner's own scene.
pub fn painted_room() -> Scene {
    let diffuse = |r: f64, g: f64, b: f64| crate::Material::Diffuse {
        albedo: DVec3::new(r, g, b),
    };
    let spheres = vec![
        Sphere::new("centre", DVec3::ZERO, 10.0, diffuse(0.8, 0.8, 0.8)),
        Sphere::new(
            "left",
            DVec3::new(-1000.0, 0.0, 0.0),
            940.0,
            diffuse(0.5, 0.8, 0.1),
        ),
        Sphere::new(
            "right",
            DVec3::new(1000.0, 0.0, 0.0),
            940.0,
            diffuse(0.9, 0.2, 0.3),
        ),
        Sphere::new(
            "back",
            DVec3::new(0.0, 0.0, -1000.0),
            940.0,
            diffuse(0.1, 0.6, 0.7),
        ),
        Sphere::new(
            "behind",
            DVec3::new(0.0, 0.0, 1000.0),
            940.0,
            diffuse(0.8, 0.2, 0.9),
        ),
        Sphere::new(
            "ceiling",
            DVec3::new(0.0, 1000.0, 0.0),
            940.0,
            diffuse(0.3, 0.5, 0.3),
        ),
        Sphere::new(
            "floor",
            DVec3::new(0.0, -1000.0, 0.0),
            990.0,
            diffuse(0.6, 0.5, 0.7),
        ),
    ];
    Scene::new(
        crate::Camera::course(),
        crate::PointLight::new(DVec3::new(-10.0, 20.0, 40.0), 5.0e4),
        spheres,
    )
}

/// A vector as a reader writes it, `(x, y, z)`, for a case's inputs.
pub fn shown(v: DVec3) -> String {
    format!("({:?}, {:?}, {:?})", v.x, v.y, v.z)
}

/// The cases of a function that builds a scene: its first `lines` lines as
/// [`scene`] writes them, one case each (`none` past its end), the function called
/// anew for each, so that a panic is one case's answer.
pub fn scene_cases<S: CourseScene + 'static>(
    function: &'static str,
    lines: usize,
    make: fn() -> S,
) -> Vec<Case> {
    (0..lines)
        .map(|k| {
            Case::of(
                function,
                format!(
                    "line {k} of {function}(), as common::cases::scene writes it"
                ),
                move || {
                    scene(&make().to_file())
                        .get(k)
                        .cloned()
                        .unwrap_or_else(|| "none".to_string())
                },
            )
        })
        .collect()
}

/// The distance along `ray` to the sphere of centre `centre` and radius `radius`, by
/// the book's formula, for the checks that need a hit without the learner's
/// `intersect`.
pub fn sphere_distance(
    centre: DVec3,
    radius: f64,
    ray: &crate::Ray,
) -> Option<f64> {
    let oc = ray.origin - centre;
    let b = ray.direction.dot(oc);
    let discriminant = b * b - (oc.length_squared() - radius * radius);
    if discriminant < 0.0 {
        return None;
    }
    let root = discriminant.sqrt();
    [-b - root, -b + root].into_iter().find(|&t| t > 0.0)
}
