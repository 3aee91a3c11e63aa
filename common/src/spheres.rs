//! The spheres of a scene, and the two questions the renderer asks of them: which one does a ray
//! meet first, and does anything lie on a ray before a given distance.

use std::ops::Deref;

use serde::{Deserialize, Serialize};

use crate::ray::Ray;
use crate::sphere::Sphere;

/// The spheres of a scene, in the order they were given.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(from = "Vec<Sphere>", into = "Vec<Sphere>")]
pub struct Spheres {
    list: Vec<Sphere>,
}

impl Spheres {
    /// Index and distance of the sphere the ray meets first, if any.
    pub fn closest(&self, ray: &Ray) -> Option<(usize, f64)> {
        let mut closest: Option<(usize, f64)> = None;
        for (index, sphere) in self.list.iter().enumerate() {
            if let Some(t) = sphere.intersect(ray) {
                if closest.is_none_or(|(_, best)| t < best) {
                    closest = Some((index, t));
                }
            }
        }
        closest
    }

    /// Whether some sphere meets the ray at a distance less than `distance`.
    pub fn any_closer_than(&self, ray: &Ray, distance: f64) -> bool {
        self.list
            .iter()
            .any(|sphere| sphere.intersect(ray).is_some_and(|t| t < distance))
    }
}

impl From<Vec<Sphere>> for Spheres {
    fn from(list: Vec<Sphere>) -> Self {
        Spheres { list }
    }
}

impl From<Spheres> for Vec<Sphere> {
    fn from(spheres: Spheres) -> Self {
        spheres.list
    }
}

impl Deref for Spheres {
    type Target = [Sphere];

    fn deref(&self) -> &[Sphere] {
        &self.list
    }
}
