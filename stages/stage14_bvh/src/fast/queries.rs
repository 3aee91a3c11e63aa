//! The scene's two questions for the fast engine: chapter 13's `Scene::hit` and
//! `Scene::blocked`, with the spheres packed (chapter 8's
//! [`Packed`](stage8_indirect::packed::Packed)), four rays at a time for the hits.

use common::{Ray, rays};
use stage8_indirect::packed::Packed;
use stage13_meshes::{Hit, Scene};

/// Chapter 13's scene, its spheres packed.
pub struct Queries<'a> {
    /// The scene.
    pub scene: &'a Scene,
    packed: Packed,
}

impl<'a> Queries<'a> {
    /// The scene's queries, its spheres packed once.
    pub fn of(scene: &'a Scene) -> Self {
        Queries {
            scene,
            packed: Packed::of(&scene.spheres),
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
    /// first: that sphere's hit, or a triangle's that is closer.
    pub fn with_meshes(
        &self,
        ray: &Ray,
        sphere: Option<(usize, f64)>,
    ) -> Option<Hit<'a>> {
        let hit = sphere.map(|(index, t)| {
            let sphere = &self.scene.spheres[index];
            Hit::of_sphere(common::Hit::on_sphere(ray, t, index, sphere))
        });
        if self.scene.meshes.is_empty() {
            return hit;
        }
        self.scene.closer_mesh_hit(ray, hit)
    }
    // ANCHOR_END: with_meshes

    /// Chapter 13's `Scene::blocked`: whether anything lies on the ray closer than
    /// `distance`. Counted as a ray.
    pub fn blocked(&self, ray: &Ray, distance: f64) -> bool {
        rays::count();
        self.packed.any_closer_than(ray, distance)
            || self
                .scene
                .meshes
                .iter()
                .any(|mesh| mesh.any_closer(ray, distance))
    }
}
