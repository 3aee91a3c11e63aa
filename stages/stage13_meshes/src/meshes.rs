//! Chapter 13's scene: chapter 12's spheres, and meshes of triangles met after
//! them.

use std::ops::{Deref, DerefMut};

use common::{Ray, rays};

use crate::mesh::Mesh;

use crate::hit::Hit;

// ANCHOR: scene
/// What chapter 13 renders: chapter 12's scene and meshes of triangles. The rest
/// reads as before (`scene.light`, `scene.filter`), through `Deref`.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Chapter 12's scene: the spheres, the light, the camera with its lens, the
    /// filter.
    pub earlier: stage9_antialiasing::Scene,
    /// Meshes of triangles, met by rays after the spheres.
    pub meshes: Vec<Mesh>,
}
// ANCHOR_END: scene

impl Deref for Scene {
    type Target = stage9_antialiasing::Scene;

    fn deref(&self) -> &stage9_antialiasing::Scene {
        &self.earlier
    }
}

impl DerefMut for Scene {
    fn deref_mut(&mut self) -> &mut stage9_antialiasing::Scene {
        &mut self.earlier
    }
}

impl AsRef<stage9_antialiasing::Scene> for Scene {
    fn as_ref(&self) -> &stage9_antialiasing::Scene {
        &self.earlier
    }
}

impl Scene {
    // ANCHOR: hit
    /// The first surface the ray meets, sphere or triangle: chapter 2's closest
    /// sphere, then a closer triangle if there is one. Counted as a ray.
    pub fn hit(&self, ray: &Ray) -> Option<Hit<'_>> {
        rays::count();
        let hit = self.earlier.closest_hit(ray).map(Hit::of_sphere);
        if self.meshes.is_empty() {
            return hit;
        }
        self.closer_mesh_hit(ray, hit)
    }
    // ANCHOR_END: hit

    // ANCHOR: closer_mesh_hit
    /// The first surface the ray meets, given `hit`, the spheres' answer: a
    /// triangle of a mesh if one is strictly closer, `hit` otherwise. Of two meshes
    /// hit at the same distance, the first in the list wins.
    pub fn closer_mesh_hit<'a>(
        &'a self,
        ray: &Ray,
        hit: Option<Hit<'a>>,
    ) -> Option<Hit<'a>> {
        let mut nearest = hit.map_or(f64::INFINITY, |hit| hit.t);
        let mut closest = None;
        for (index, mesh) in self.meshes.iter().enumerate() {
            if let Some((triangle, at)) = mesh.closest(ray, nearest) {
                nearest = at.t;
                closest = Some((index, triangle, at));
            }
        }
        match closest {
            Some((index, triangle, at)) => Some(Hit::on_triangle(
                ray,
                at,
                index,
                triangle,
                &self.meshes[index],
            )),
            None => hit,
        }
    }
    // ANCHOR_END: closer_mesh_hit

    // ANCHOR: blocked
    /// Whether anything lies on the ray closer than `distance`: a sphere, or a
    /// triangle of a mesh. Counted as a ray.
    pub fn blocked(&self, ray: &Ray, distance: f64) -> bool {
        rays::count();
        self.earlier.any_closer(ray, distance)
            || self.meshes.iter().any(|m| m.any_closer(ray, distance))
    }
    // ANCHOR_END: blocked
}
