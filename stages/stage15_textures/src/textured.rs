//! Chapter 15's scene: chapter 14's, and the textures its materials name.

use std::ops::{Deref, DerefMut};

use crate::texture::Texture;

// ANCHOR: scene
/// What chapter 15 renders: chapter 14's scene (spheres, meshes with their trees)
/// and the textures that textured materials name by their place in the list. The
/// rest reads as before, through `Deref`.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Chapter 14's scene.
    pub earlier: stage13_meshes::Scene,
    /// The textures, named by `Material::Textured { texture }`.
    pub textures: Vec<Texture>,
}
// ANCHOR_END: scene

impl Deref for Scene {
    type Target = stage13_meshes::Scene;

    fn deref(&self) -> &stage13_meshes::Scene {
        &self.earlier
    }
}

impl DerefMut for Scene {
    fn deref_mut(&mut self) -> &mut stage13_meshes::Scene {
        &mut self.earlier
    }
}

impl AsRef<stage9_antialiasing::Scene> for Scene {
    fn as_ref(&self) -> &stage9_antialiasing::Scene {
        &self.earlier.earlier
    }
}
