//! The spheres of a scene, in the order they were given.

use std::ops::Deref;

use serde::{Deserialize, Serialize};

use crate::sphere::Sphere;

/// The spheres of a scene, in order. It reads as a slice of spheres, `&[Sphere]`;
/// a scene file holds it as a list.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(from = "Vec<Sphere>", into = "Vec<Sphere>")]
pub struct Spheres {
    list: Vec<Sphere>,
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
