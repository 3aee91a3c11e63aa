//! Counting total internal reflections: which camera rays, followed through glass
//! and mirrors as the chapter follows them, meet a glass surface beyond the
//! critical angle.

use common::{CameraRays, Material, Ray};
use stage2_spheres::Scene;
use stage5_mirror::reflect;

use crate::refract::refract;
use crate::shading::through_glass;

/// What the camera rays of an image meet in the glass.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Reflections {
    /// Camera rays whose path reaches glass.
    pub into_glass: u64,
    /// Camera rays whose path is totally reflected inside glass at least once.
    pub totally_reflected: u64,
    /// Total internal reflections along all the paths.
    pub reflections: u64,
}

/// Follows the camera ray of every pixel of a `width` x `height` image through
/// glass and mirrors, as [`radiance`](crate::radiance) does, and counts what it
/// meets.
pub fn count_reflections(
    scene: &Scene,
    width: u32,
    height: u32,
    epsilon: f64,
) -> Reflections {
    let camera: CameraRays = scene.camera.rays(width, height);
    let mut counts = Reflections::default();
    for y in 0..height {
        for x in 0..width {
            let reflections = along(scene, camera.through_pixel(x, y), epsilon);
            counts.into_glass += u64::from(reflections.is_some());
            let reflections = reflections.unwrap_or(0);
            counts.totally_reflected += u64::from(reflections > 0);
            counts.reflections += reflections;
        }
    }
    counts
}

/// The total internal reflections along one path, or `None` if it never reaches
/// glass.
fn along(scene: &Scene, mut ray: Ray, epsilon: f64) -> Option<u64> {
    let (mut glass, mut reflections) = (false, 0);
    for _ in 0..scene.bounces {
        let Some(hit) = scene.hit(&ray) else { break };
        ray = match *hit.material {
            Material::Mirror => Ray::new(
                hit.point + epsilon * hit.normal,
                reflect(ray.direction, hit.normal),
            ),
            Material::Glass { ior } => {
                glass = true;
                let eta = if hit.outside { 1.0 / ior } else { ior };
                reflections +=
                    u64::from(refract(ray.direction, hit.normal, eta).is_none());
                through_glass(&ray, &hit, ior, epsilon)
            }
            _ => break,
        };
    }
    glass.then_some(reflections)
}
