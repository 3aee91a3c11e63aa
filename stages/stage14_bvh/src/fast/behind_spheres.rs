//! Each mesh's tree behind a sphere around the mesh, for the fast engine: a ray
//! that passes the sphere by, or leaves it behind, cannot meet a triangle, so it is
//! answered without the tree (no division for the ray's inverse, no box test).
//! Every other ray asks the tree as before, so the answers are the tree's.
//!
//! The sphere is a little larger than the one around the mesh's box, by a millionth
//! of its radius and a millionth of a unit: far more than the rounding of the two
//! tests below and of the triangle test (about 1e-10 at the course's largest
//! coordinates, a million), so a ray the sphere turns away is one that no
//! triangle's test would accept.

use std::sync::Arc;

use common::{DVec3, Ray};
use stage13_meshes::triangle::TriangleHit;
use stage13_meshes::{Accelerator, Mesh, Scene};

/// A tree, and a sphere around the triangles it holds.
#[derive(Debug)]
struct BehindSphere {
    tree: Arc<dyn Accelerator>,
    centre: DVec3,
    radius2: f64,
}

// ANCHOR: passed_by
impl BehindSphere {
    /// Whether the ray cannot meet the sphere: its line passes farther from the
    /// centre than the radius, or it starts outside and goes away from the centre.
    fn passed_by(&self, ray: &Ray) -> bool {
        let oc = ray.origin - self.centre;
        let along = ray.direction.dot(oc);
        // From the centre to the line, at right angles to it.
        let beside = oc - along * ray.direction;
        beside.length_squared() > self.radius2
            || (along > 0.0 && oc.length_squared() > self.radius2)
    }
}
// ANCHOR_END: passed_by

impl Accelerator for BehindSphere {
    fn closest(&self, ray: &Ray, t_max: f64) -> Option<(usize, TriangleHit)> {
        if self.passed_by(ray) {
            return None;
        }
        self.tree.closest(ray, t_max)
    }

    fn any_closer(&self, ray: &Ray, t_max: f64) -> bool {
        !self.passed_by(ray) && self.tree.any_closer(ray, t_max)
    }
}

/// The scene with each mesh's tree behind a sphere around the mesh (a mesh without
/// triangles or without a tree is left as it is).
pub fn behind_spheres(mut scene: Scene) -> Scene {
    for mesh in scene.meshes.iter_mut() {
        if let Some(behind) = behind_sphere(mesh) {
            mesh.accelerator = Some(Arc::new(behind));
        }
    }
    scene
}

/// The mesh's tree behind a sphere around its triangles.
fn behind_sphere(mesh: &Mesh) -> Option<BehindSphere> {
    let tree = mesh.accelerator.clone()?;
    let (min, max) = mesh.triangles.bounds();
    if !(min.is_finite() && max.is_finite()) {
        return None;
    }
    let radius = 0.5 * (max - min).length() * (1.0 + 1e-6) + 1e-6;
    Some(BehindSphere {
        tree,
        centre: 0.5 * (min + max),
        radius2: radius * radius,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::random::PixelRng;
    use stage13_meshes::{Centre, in_room};

    use crate::Stage14;

    #[test]
    fn the_sphere_turns_away_only_rays_that_meet_no_triangle() {
        let room = in_room(stage12_fresnel::scene(), Centre::Icosphere, Some(2));
        let trees = Stage14::default().with_bvhs(&room);
        let mesh = &trees.meshes[0];
        let behind = behind_sphere(mesh).expect("a tree and triangles");
        let (min, max) = mesh.triangles.bounds();
        let (centre, size) = (0.5 * (min + max), (max - min).length());
        let mut rng = PixelRng::new(7, 0, 0, 0);
        let mut point = |spread: f64| {
            let mut u = || spread * (rng.uniform() - 0.5);
            centre + DVec3::new(u(), u(), u())
        };
        let mut turned_away = 0;
        for i in 0..20_000 {
            // From inside the sphere, near it and far from it, towards points in and
            // around the mesh: grazing rays among them.
            let origin = point([0.5, 1.5, 20.0][i % 3] * size);
            let towards = point(1.2 * size);
            let ray = Ray::new(origin, (towards - origin).normalize());
            let t_max = [f64::INFINITY, 0.3 * size][i % 2];
            assert_eq!(behind.closest(&ray, t_max), mesh.closest(&ray, t_max));
            assert_eq!(
                behind.any_closer(&ray, t_max),
                mesh.any_closer(&ray, t_max)
            );
            turned_away += usize::from(behind.passed_by(&ray));
        }
        assert!(turned_away > 2000, "only {turned_away} rays turned away");
    }
}
