//! A sphere around each mesh, asked by the fast engine before the mesh: a ray that
//! passes the sphere by, or leaves it behind, cannot meet a triangle, so it is
//! answered without the mesh and its tree (no call through the mesh's accelerator,
//! no division for the ray's inverse, no box test). Every other ray asks the mesh
//! as before, so the answers are the tree's.
//!
//! The sphere is a little larger than the one around the mesh's box, by a millionth
//! of its radius and a millionth of a unit: far more than the rounding of the two
//! tests below and of the triangle test (about 1e-10 at the course's largest
//! coordinates, a million), so a ray the sphere turns away is one that no
//! triangle's test would accept.

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::{Arc, Weak};

use common::{DVec3, Ray};
use stage13_meshes::{Scene, TriangleMesh};

/// A sphere around the triangles of a mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshSphere {
    centre: DVec3,
    radius2: f64,
}

// ANCHOR: passed_by
impl MeshSphere {
    /// Whether the ray cannot meet the sphere: its line passes farther from the
    /// centre than the radius, or it starts outside and goes away from the centre.
    #[inline]
    pub fn passed_by(&self, ray: &Ray) -> bool {
        let oc = ray.origin - self.centre;
        let along = ray.direction.dot(oc);
        // From the centre to the line, at right angles to it.
        let beside = oc - along * ray.direction;
        beside.length_squared() > self.radius2
            || (along > 0.0 && oc.length_squared() > self.radius2)
    }
}
// ANCHOR_END: passed_by

impl MeshSphere {
    /// The sphere around the triangles, or `None` for a mesh without triangles or
    /// with a corner at infinity (whose rays are then all asked of it).
    pub fn around(triangles: &TriangleMesh) -> Option<MeshSphere> {
        let (min, max) = triangles.bounds();
        if !(min.is_finite() && max.is_finite()) {
            return None;
        }
        let radius = 0.5 * (max - min).length() * (1.0 + 1e-6) + 1e-6;
        Some(MeshSphere {
            centre: 0.5 * (min + max),
            radius2: radius * radius,
        })
    }
}

/// Whether a ray may meet the mesh behind `sphere` (a mesh without one may always).
#[inline]
pub fn may_meet(sphere: &Option<MeshSphere>, ray: &Ray) -> bool {
    sphere.is_none_or(|sphere| !sphere.passed_by(ray))
}

/// The meshes a thread's last spheres were made for, and those spheres.
type Made = (Vec<Weak<TriangleMesh>>, Rc<[Option<MeshSphere>]>);

thread_local! {
    static LAST: RefCell<Option<Made>> = const { RefCell::new(None) };
}

/// The sphere around each of the scene's meshes, in their order. The engine asks
/// for them at every pixel, and making them reads every corner, so each thread
/// keeps the last ones it made, with the meshes they were made for: weak
/// references, which free no mesh's triangles yet keep their place in memory from
/// being taken by another mesh while they are kept.
pub fn around_meshes(scene: &Scene) -> Rc<[Option<MeshSphere>]> {
    LAST.with_borrow_mut(|last| {
        if let Some((meshes, spheres)) = last.as_ref()
            && meshes.len() == scene.meshes.len()
            && meshes.iter().zip(&scene.meshes).all(|(kept, mesh)| {
                std::ptr::eq(kept.as_ptr(), Arc::as_ptr(&mesh.triangles))
            })
        {
            return Rc::clone(spheres);
        }
        let spheres: Rc<[Option<MeshSphere>]> = scene
            .meshes
            .iter()
            .map(|mesh| MeshSphere::around(&mesh.triangles))
            .collect();
        let meshes = scene.meshes.iter().map(|m| Arc::downgrade(&m.triangles));
        *last = Some((meshes.collect(), Rc::clone(&spheres)));
        spheres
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
        let sphere = MeshSphere::around(&mesh.triangles).expect("triangles");
        let (min, max) = mesh.triangles.bounds();
        let (centre, size) = (0.5 * (min + max), (max - min).length());
        let mut rng = PixelRng::new(7, 0, 0, 0);
        let mut point = |spread: f64| {
            let mut u = || spread * (rng.uniform() - 0.5);
            centre + DVec3::new(u(), u(), u())
        };
        let (mut turned_away, mut hits) = (0, 0);
        for i in 0..20_000 {
            // From inside the sphere, near it and far from it, towards points in and
            // around the mesh: grazing rays among them.
            let origin = point([0.5, 1.5, 20.0][i % 3] * size);
            let towards = point(1.2 * size);
            let ray = Ray::new(origin, (towards - origin).normalize());
            let t_max = [f64::INFINITY, 0.3 * size][i % 2];
            let closest = mesh.closest(&ray, t_max);
            let any = mesh.any_closer(&ray, t_max);
            hits += usize::from(closest.is_some());
            if sphere.passed_by(&ray) {
                turned_away += 1;
                assert_eq!((closest, any), (None, false), "{ray:?}");
            }
        }
        assert!(turned_away > 2000, "only {turned_away} rays turned away");
        assert!(hits > 2000, "only {hits} rays hit the mesh");
    }

    #[test]
    fn a_thread_makes_the_spheres_again_for_other_meshes() {
        let bunny = in_room(stage12_fresnel::scene(), Centre::Bunny, None);
        let ball = in_room(stage12_fresnel::scene(), Centre::Icosphere, Some(1));
        let none = in_room(stage12_fresnel::scene(), Centre::Sphere, None);
        let made = |scene: &Scene| -> Vec<Option<MeshSphere>> {
            scene
                .meshes
                .iter()
                .map(|m| MeshSphere::around(&m.triangles))
                .collect()
        };
        for scene in [&bunny, &ball, &bunny, &none, &ball] {
            assert_eq!(around_meshes(scene).to_vec(), made(scene));
        }
        // The same triangles under another scene: the kept spheres are theirs.
        let again = Stage14::default().with_bvhs(&bunny);
        assert_eq!(around_meshes(&again).to_vec(), made(&bunny));
        assert_ne!(made(&bunny), made(&ball));
    }
}
