//! The scene's two questions for the fast engine: chapter 13's `Scene::hit` and
//! `Scene::blocked`, with the spheres packed (chapter 8's
//! [`Packed`](stage8_indirect::packed::Packed)), four rays at a time for the hits.

use std::rc::Rc;

use common::{Ray, rays};
use stage8_indirect::packed::Packed;
use stage13_meshes::{Hit, Scene};

use super::behind_spheres::{MeshSphere, around_meshes, may_meet};

/// Chapter 13's scene, its spheres packed, and a sphere around each mesh.
pub struct Queries<'a> {
    /// The scene.
    pub scene: &'a Scene,
    packed: Packed,
    around: Rc<[Option<MeshSphere>]>,
}

impl<'a> Queries<'a> {
    /// The scene's queries, its spheres packed once.
    pub fn of(scene: &'a Scene) -> Self {
        Queries {
            scene,
            packed: Packed::of(&scene.spheres),
            around: around_meshes(scene),
        }
    }

    /// The first half of chapter 13's `Scene::hit` for four rays: the sphere each
    /// meets first (index and distance), one ray per SIMD lane. Counts no ray: the
    /// caller counts the rays it asks about.
    pub fn spheres_of_four(&self, rays: &[Ray; 4]) -> [Option<(usize, f64)>; 4] {
        self.packed.closest_of_four(rays)
    }

    // ANCHOR: with_meshes
    /// The second half: the first surface the ray meets, given the sphere it meets
    /// first: that sphere's hit, or a triangle's that is closer. Chapter 13's
    /// `Scene::closer_mesh_hit`, but a mesh whose sphere the ray passes by is not
    /// asked.
    pub fn with_meshes(
        &self,
        ray: &Ray,
        sphere: Option<(usize, f64)>,
    ) -> Option<Hit<'a>> {
        let hit = sphere.map(|(index, t)| {
            let sphere = &self.scene.spheres[index];
            Hit::of_sphere(common::Hit::on_sphere(ray, t, index, sphere))
        });
        let mut nearest = hit.as_ref().map_or(f64::INFINITY, |hit| hit.t);
        let mut closest = None;
        for (index, mesh) in self.scene.meshes.iter().enumerate() {
            if may_meet(&self.around[index], ray)
                && let Some((triangle, at)) = mesh.closest(ray, nearest)
            {
                nearest = at.t;
                closest = Some((index, triangle, at));
            }
        }
        match closest {
            Some((index, triangle, at)) => {
                let mesh = &self.scene.meshes[index];
                Some(Hit::on_triangle(ray, at, index, triangle, mesh))
            }
            None => hit,
        }
    }
    // ANCHOR_END: with_meshes

    /// Chapter 13's `Scene::blocked`: whether anything lies on the ray closer than
    /// `distance`, a mesh asked only if the ray may meet its sphere. Counted as a
    /// ray.
    pub fn blocked(&self, ray: &Ray, distance: f64) -> bool {
        rays::count();
        self.packed.any_closer_than(ray, distance)
            || self.scene.meshes.iter().zip(self.around.iter()).any(
                |(mesh, around)| {
                    may_meet(around, ray) && mesh.any_closer(ray, distance)
                },
            )
    }
}
