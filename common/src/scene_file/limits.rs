//! What JSON cannot say is wrong: the ranges a scene's numbers must lie in.
//!
//! The limits keep every accepted scene within what the arithmetic of the stages
//! handles, so that every pixel is finite and every camera ray distinct (the
//! property test of `tests/scenes.rs` checks it on mutated scenes). Coordinates of
//! at most `1e6` keep squares and products far from the range of `f64`; a radius of
//! at least `1e-3` keeps `1 / r` and the normal `(P - C) / r` meaningful; a light
//! at least `1e-6` from every surface, with a power of at most `1e12`, bounds its
//! `power / d^2` by `1e24`.

use std::f64::consts::PI;
use std::fmt;

use glam::DVec3;

use super::SceneError;
use super::SceneFile;
use super::mesh_file::{MeshFile, Model};
use super::texture_file::TextureFile;
use crate::camera::Camera;
use crate::filter::Filter;
use crate::light::PointLight;
use crate::material::Material;

/// The largest coordinate of a position (camera, light, sphere centre), in either
/// direction.
pub const MAX_COORDINATE: f64 = 1e6;
/// The smallest sphere radius.
pub const MIN_RADIUS: f64 = 1e-3;
/// The smallest sphere radius as a fraction of the scene's size (the diagonal of
/// the box that holds the camera and every sphere). A normal `(P - C) / r` computed
/// for a ray from as far as `D` is a unit vector only to within about
/// `(D / r)^2 * 1e-16`: 1e-8 at this limit.
pub const MIN_RADIUS_FRACTION: f64 = 1e-4;
/// The largest sphere radius.
pub const MAX_RADIUS: f64 = 1e6;
/// The largest light power.
pub const MAX_POWER: f64 = 1e12;
/// The narrowest horizontal field of view, in degrees.
pub const MIN_FOV_DEGREES: f64 = 1e-3;
/// The widest horizontal field of view, in degrees.
pub const MAX_FOV_DEGREES: f64 = 179.0;
/// The smallest refractive index.
pub const MIN_IOR: f64 = 0.01;
/// The largest refractive index.
pub const MAX_IOR: f64 = 100.0;
/// The shortest distance from the camera to the point it looks at, and the shortest
/// `up`.
pub const MIN_CAMERA_LENGTH: f64 = 1e-6;
/// How close the light may come to a sphere's surface: this fraction of the radius,
/// and never less than this distance. On the surface the light's `1 / d^2` has no
/// value.
pub const LIGHT_CLEARANCE: f64 = 1e-6;
/// The most bounces a scene may ask for; each one is a level of recursion.
pub const MAX_BOUNCES: u32 = 64;
/// The most squares along a side of a teapot patch: 128 gives a million triangles.
pub const MAX_TEAPOT_STEPS: u32 = 128;
/// The most times an icosphere's triangles may be cut into four: 7 gives 327 680.
pub const MAX_SUBDIVISIONS: u32 = 7;
/// The most squares of a checker texture across `u` or `v`.
pub const MAX_SQUARES: u32 = 10_000;
/// The widest pixel filter a scene may ask for (a box's side, a Gaussian's sigma),
/// in pixels.
pub const MAX_FILTER_SIZE: f64 = 100.0;
/// The brightest a spherical lamp may be: its radiance `power / (4 pi^2 r^2)` stays
/// far inside what a 32-bit pixel holds (3.4e38).
pub const MAX_LAMP_RADIANCE: f64 = 1e30;

/// Checks the scene's numbers against the limits above, naming the first field out
/// of them.
pub fn validate(scene: &SceneFile) -> Result<(), SceneError> {
    camera(scene)?;
    let light = &scene.light;
    position("light.position", light.position)?;
    within("light.power", light.power, 0.0, MAX_POWER, "1e12")?;
    lamp(light)?;
    for (index, sphere) in scene.spheres.iter().enumerate() {
        let field = |name: &str| format!("spheres[{index}].{name}");
        position(&field("center"), sphere.center)?;
        within(
            &field("radius"),
            sphere.radius,
            MIN_RADIUS,
            MAX_RADIUS,
            "1e6",
        )?;
        material(scene, &field("material"), &sphere.material)?;
    }
    for (index, mesh) in scene.meshes.iter().enumerate() {
        self::mesh(scene, index, mesh)?;
    }
    for (index, texture) in scene.textures.iter().enumerate() {
        if let TextureFile::Checker { even, odd, squares } = texture {
            let field = |name: &str| format!("textures[{index}].{name}");
            albedo(&field("even"), *even)?;
            albedo(&field("odd"), *odd)?;
            if squares.iter().any(|n| !(1..=MAX_SQUARES).contains(n)) {
                let rule = format!("must each be from 1 to {MAX_SQUARES}");
                return fail(&field("squares"), &rule, squares);
            }
        }
    }
    let size = size(scene);
    let least = MIN_RADIUS_FRACTION * size;
    for (index, sphere) in scene.spheres.iter().enumerate() {
        if sphere.radius < least {
            return fail(
                &format!("spheres[{index}].radius"),
                &format!(
                    "must be at least 1e-4 of the scene's size (the diagonal of the box around the camera and the spheres, {size:.4e}), so at least {least:.4e}"
                ),
                sphere.radius,
            );
        }
        let clearance = LIGHT_CLEARANCE * sphere.radius.max(1.0);
        let gap = ((light.position - sphere.center).length() - sphere.radius).abs();
        if gap < clearance {
            return fail(
                "light.position",
                &format!(
                    "must not lie on the surface of spheres[{index}] (it is {gap:.3e} from it; the least is {clearance:.3e})"
                ),
                light.position.to_array(),
            );
        }
    }
    if scene.bounces > MAX_BOUNCES {
        return fail(
            "bounces",
            &format!("must be from 0 to {MAX_BOUNCES}"),
            scene.bounces,
        );
    }
    if !(scene.gamma > 0.0 && scene.gamma < 10.0) {
        return fail("gamma", "must be between 0 and 10 (exclusive)", scene.gamma);
    }
    filter(&scene.filter)
}

/// The lamp's radius (chapter 10): 0 for a point, or small enough to stay in range
/// and large enough that its radiance fits in a pixel.
fn lamp(light: &PointLight) -> Result<(), SceneError> {
    within("light.radius", light.radius, 0.0, MAX_RADIUS, "1e6")?;
    if light.is_lamp() {
        let r = light.radius;
        let radiance = light.power / (4.0 * PI * PI * r * r);
        if radiance.is_nan() || radiance > MAX_LAMP_RADIANCE {
            return fail(
                "light.radius",
                &format!(
                    "must be 0 (a point) or large enough that the lamp's radiance, power / (4 pi^2 radius^2), is at most 1e30 (it is {radiance:.3e})"
                ),
                r,
            );
        }
    }
    Ok(())
}

/// The pixel filter's size (chapter 9).
fn filter(filter: &Filter) -> Result<(), SceneError> {
    let (field, size) = match *filter {
        Filter::Box { width } => ("filter.width", width),
        Filter::Gaussian { sigma } => ("filter.sigma", sigma),
        _ => return Ok(()),
    };
    if size > 0.0 && size <= MAX_FILTER_SIZE {
        Ok(())
    } else {
        fail(field, "must be > 0 and at most 100 pixels", size)
    }
}

/// The lens (chapter 11): an aperture from 0 (a pinhole), a focus distance in
/// range.
fn lens(camera: &Camera) -> Result<(), SceneError> {
    within(
        "camera.aperture_radius",
        camera.aperture_radius,
        0.0,
        MAX_COORDINATE,
        "1e6",
    )?;
    if let Some(focus) = camera.focus_distance
        && !(MIN_CAMERA_LENGTH..=MAX_COORDINATE).contains(&focus)
    {
        return fail("camera.focus_distance", "must be from 1e-6 to 1e6", focus);
    }
    Ok(())
}

/// A mesh's model and placement (its triangles, once made, are checked by chapter
/// 13's crate).
fn mesh(
    scene: &SceneFile,
    index: usize,
    mesh: &MeshFile,
) -> Result<(), SceneError> {
    let field = |name: &str| format!("meshes[{index}].{name}");
    match mesh.model {
        Model::Teapot { steps } if !(1..=MAX_TEAPOT_STEPS).contains(&steps) => {
            let rule = format!("must be from 1 to {MAX_TEAPOT_STEPS}");
            return fail(&field("model.steps"), &rule, steps);
        }
        Model::Icosphere { subdivisions } if subdivisions > MAX_SUBDIVISIONS => {
            let rule = format!("must be from 0 to {MAX_SUBDIVISIONS}");
            return fail(&field("model.subdivisions"), &rule, subdivisions);
        }
        _ => {}
    }
    within(&field("scale"), mesh.scale, MIN_RADIUS, MAX_RADIUS, "1e6")?;
    within(
        &field("turn_degrees"),
        mesh.turn_degrees,
        -360.0,
        360.0,
        "360",
    )?;
    position(&field("position"), mesh.position)?;
    material(scene, &field("material"), &mesh.material)
}

/// A material's own numbers, and the texture it names.
fn material(
    scene: &SceneFile,
    field: &str,
    material: &Material,
) -> Result<(), SceneError> {
    match *material {
        Material::Diffuse { albedo: value } => {
            albedo(&format!("{field}.albedo"), value)
        }
        Material::Mirror => Ok(()),
        Material::Glass { ior } => {
            within(&format!("{field}.ior"), ior, MIN_IOR, MAX_IOR, "100")
        }
        Material::Textured { texture } if texture >= scene.textures.len() => fail(
            &format!("{field}.texture"),
            &format!(
                "must name one of the scene's {} textures, counted from 0",
                scene.textures.len()
            ),
            texture,
        ),
        Material::Textured { .. } => Ok(()),
    }
}

/// An albedo: every channel from 0 to 1.
fn albedo(field: &str, albedo: DVec3) -> Result<(), SceneError> {
    for (channel, value) in ["r", "g", "b"].iter().zip(albedo.to_array()) {
        if !(0.0..=1.0).contains(&value) {
            return fail(
                field,
                &format!(
                    "must have every channel from 0 to 1 ({channel} is {value})"
                ),
                albedo.to_array(),
            );
        }
    }
    Ok(())
}

/// The diagonal of the box that holds the camera's position and every sphere: no
/// ray starts farther than that from a sphere's centre.
fn size(scene: &SceneFile) -> f64 {
    let eye = scene.camera.position;
    let (low, high) =
        scene
            .spheres
            .iter()
            .fold((eye, eye), |(low, high), sphere| {
                let reach = DVec3::splat(sphere.radius);
                (
                    low.min(sphere.center - reach),
                    high.max(sphere.center + reach),
                )
            });
    (high - low).length()
}

/// The camera: positions in range, a view direction, an `up` not along it, a field
/// of view.
fn camera(scene: &SceneFile) -> Result<(), SceneError> {
    let camera = &scene.camera;
    position("camera.position", camera.position)?;
    position("camera.look_at", camera.look_at)?;
    position("camera.up", camera.up)?;
    let view = camera.look_at - camera.position;
    if view.length() < MIN_CAMERA_LENGTH {
        return fail(
            "camera.look_at",
            "must be at least 1e-6 away from camera.position",
            camera.look_at.to_array(),
        );
    }
    if camera.up.length() < MIN_CAMERA_LENGTH {
        return fail(
            "camera.up",
            "must have a length of at least 1e-6",
            camera.up.to_array(),
        );
    }
    if view.normalize().cross(camera.up.normalize()).length() <= 1e-12 {
        return fail(
            "camera.up",
            "must not be parallel to the view direction (camera.look_at - camera.position)",
            camera.up.to_array(),
        );
    }
    within(
        "camera.fov_degrees",
        camera.fov_degrees,
        MIN_FOV_DEGREES,
        MAX_FOV_DEGREES,
        "179",
    )?;
    lens(camera)
}

fn fail<T: fmt::Debug>(
    field: &str,
    rule: &str,
    value: T,
) -> Result<(), SceneError> {
    Err(SceneError(format!("{field} {rule}, got {value:?}")))
}

fn position(field: &str, value: DVec3) -> Result<(), SceneError> {
    if value.is_finite() && value.abs().max_element() <= MAX_COORDINATE {
        Ok(())
    } else {
        fail(
            field,
            "must have every coordinate from -1e6 to 1e6",
            value.to_array(),
        )
    }
}

/// `low <= value <= high`, where `high` reads `high_text` in the message.
fn within(
    field: &str,
    value: f64,
    low: f64,
    high: f64,
    high_text: &str,
) -> Result<(), SceneError> {
    if (low..=high).contains(&value) {
        Ok(())
    } else {
        fail(field, &format!("must be from {low} to {high_text}"), value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sphere::Sphere;

    fn scene() -> SceneFile {
        SceneFile {
            camera: Camera::course(),
            light: PointLight::new(DVec3::new(-10.0, 20.0, 40.0), 1e5),
            spheres: vec![Sphere::new(
                "ball",
                DVec3::ZERO,
                10.0,
                Material::Glass { ior: 1.3 },
            )]
            .into(),
            bounces: 5,
            gamma: 2.2,
            filter: Filter::Centre,
            meshes: Vec::new(),
            textures: Vec::new(),
        }
    }

    fn error(edit: impl FnOnce(&mut SceneFile)) -> String {
        let mut scene = scene();
        edit(&mut scene);
        validate(&scene).unwrap_err().0
    }

    #[test]
    fn the_scene_of_the_course_is_within_the_limits_and_so_are_the_limits() {
        assert_eq!(validate(&scene()), Ok(()));
        let mut edge = scene();
        edge.camera.fov_degrees = MAX_FOV_DEGREES;
        edge.light.power = MAX_POWER;
        edge.light.position = DVec3::splat(-MAX_COORDINATE);
        edge.spheres = vec![Sphere::new(
            "big",
            DVec3::ZERO,
            MAX_RADIUS,
            Material::Glass { ior: MIN_IOR },
        )]
        .into();
        assert_eq!(validate(&edge), Ok(()));
        let mut small = scene();
        small.camera.position = DVec3::new(0.0, 0.0, 2.0);
        small.camera.fov_degrees = MIN_FOV_DEGREES;
        small.spheres = vec![Sphere::new(
            "small",
            DVec3::ZERO,
            MIN_RADIUS,
            Material::Mirror,
        )]
        .into();
        assert_eq!(validate(&small), Ok(()));
    }

    #[test]
    fn the_lamp_the_lens_and_the_filter_are_checked_by_field() {
        type Edit = fn(&mut SceneFile);
        let cases: [(Edit, &str); 7] = [
            (
                |s| s.light.radius = -1.0,
                "light.radius must be from 0 to 1e6",
            ),
            (
                |s| s.light.radius = f64::NAN,
                "light.radius must be from 0 to 1e6",
            ),
            (|s| s.light.radius = 1e-20, "the lamp's radiance"),
            (
                |s| s.camera.aperture_radius = -0.5,
                "camera.aperture_radius must be from 0 to 1e6",
            ),
            (
                |s| s.camera.focus_distance = Some(0.0),
                "camera.focus_distance must be from 1e-6 to 1e6",
            ),
            (
                |s| s.filter = Filter::Box { width: 0.0 },
                "filter.width must be > 0 and at most 100 pixels",
            ),
            (
                |s| s.filter = Filter::Gaussian { sigma: 1e9 },
                "filter.sigma must be > 0",
            ),
        ];
        for (edit, says) in cases {
            let message = error(edit);
            assert!(message.contains(says), "expected {says:?} in {message:?}");
        }
        let mut later = scene();
        later.light.radius = 8.0;
        later.camera.aperture_radius = 2.0;
        later.camera.focus_distance = Some(55.0);
        later.filter = Filter::Gaussian { sigma: 0.5 };
        assert_eq!(validate(&later), Ok(()));
    }

    #[test]
    fn a_sphere_too_small_for_the_size_of_its_scene_is_refused() {
        let mut scene = scene();
        let wall = Material::Diffuse { albedo: DVec3::ONE };
        scene.spheres = vec![
            Sphere::new("wall", DVec3::new(-1000.0, 0.0, 0.0), 940.0, wall),
            Sphere::new("marble", DVec3::ZERO, 0.15, Material::Mirror),
        ]
        .into();
        // The box runs from -1940 to 0.15 in x and from -940 to 940 in y and z:
        // 3291 across.
        let message = validate(&scene).unwrap_err().0;
        assert!(
            message.starts_with(
                "spheres[1].radius must be at least 1e-4 of the scene's size"
            ),
            "{message}"
        );
        let mut spheres = scene.spheres.to_vec();
        spheres[1].radius = 0.33;
        scene.spheres = spheres.into();
        assert_eq!(validate(&scene), Ok(()));
    }

    #[test]
    fn numbers_the_arithmetic_cannot_handle_are_refused_by_field() {
        type Edit = fn(&mut SceneFile);
        let cases: [(Edit, &str); 11] = [
            (
                |s| s.camera.fov_degrees = 5e-324,
                "camera.fov_degrees must be from 0.001 to 179",
            ),
            (|s| s.camera.fov_degrees = 179.5, "camera.fov_degrees"),
            (
                |s| s.camera.position.z = 1.7e308,
                "camera.position must have every coordinate",
            ),
            (
                |s| s.camera.look_at.x = 1e200,
                "camera.look_at must have every coordinate",
            ),
            (
                |s| s.camera.up = DVec3::new(0.0, 1e-300, 0.0),
                "camera.up must have a length",
            ),
            (
                |s| s.camera.up = DVec3::new(0.0, 0.0, -3.0),
                "camera.up must not be parallel",
            ),
            (
                |s| s.camera.look_at = s.camera.position + 1e-9,
                "camera.look_at must be at least",
            ),
            (
                |s| s.light.power = 1e308,
                "light.power must be from 0 to 1e12",
            ),
            (
                |s| s.light.position.y = f64::MAX,
                "light.position must have every coordinate",
            ),
            (|s| s.gamma = 10.0, "gamma"),
            (|s| s.bounces = 65, "bounces"),
        ];
        for (edit, says) in cases {
            let message = error(edit);
            assert!(message.contains(says), "expected {says:?} in {message:?}");
        }
        let radius = |r: f64| {
            let mut scene = scene();
            scene.spheres =
                vec![Sphere::new("", DVec3::ZERO, r, Material::Mirror)].into();
            validate(&scene).map_err(|e| e.0)
        };
        for r in [1e-310, 0.0, 9.9e-4, 1.1e6] {
            assert!(
                radius(r)
                    .unwrap_err()
                    .contains("spheres[0].radius must be from 0.001 to 1e6")
            );
        }
        let ior = |ior: f64| {
            let mut scene = scene();
            scene.spheres =
                vec![Sphere::new("", DVec3::ZERO, 1.0, Material::Glass { ior })]
                    .into();
            validate(&scene).map_err(|e| e.0)
        };
        assert!(
            ior(1e-300)
                .unwrap_err()
                .contains("spheres[0].material.ior must be from 0.01 to 100")
        );
        assert!(ior(1e300).is_err());
    }

    #[test]
    fn a_light_on_a_surface_is_refused_and_one_just_off_it_is_not() {
        let on = |position: DVec3| {
            let mut scene = scene();
            scene.light.position = position;
            validate(&scene).map_err(|e| e.0)
        };
        // The point of the ball the camera sees at the centre of the image, and
        // nearly there.
        let message = on(DVec3::new(0.0, 0.0, 10.0)).unwrap_err();
        assert!(
            message.starts_with(
                "light.position must not lie on the surface of spheres[0]"
            ),
            "{message}"
        );
        assert!(on(DVec3::new(0.0, 0.0, 10.0 + 5e-6)).is_err());
        assert!(on(DVec3::new(0.0, 0.0, 10.0 - 5e-6)).is_err());
        assert_eq!(on(DVec3::new(0.0, 0.0, 10.0 + 2e-5)), Ok(()));
        assert_eq!(
            on(DVec3::ZERO),
            Ok(()),
            "the centre is far from the surface"
        );
    }
}
