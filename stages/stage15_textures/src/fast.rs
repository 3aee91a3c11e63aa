//! Chapter 15's textures for the fast engine of chapters 14 and 15
//! ([`stage14_bvh::fast`]): a textured surface is diffuse, its albedo the
//! texture's at the hit, read as the chapter's loop reads it.

use common::{DVec3, Material};
use stage13_meshes::Hit;
use stage14_bvh::fast::Surfaces;

use crate::Scene;
use crate::path::LookUp;
use crate::uv::uv;

/// The scene with how its textures are read (`Texture::albedo`, or a mistake's
/// way).
pub struct Textured<'a> {
    /// The scene.
    pub scene: &'a Scene,
    /// How a texture's albedo is read at texture coordinates.
    pub look_up: LookUp,
}

impl Surfaces for Textured<'_> {
    fn meshes(&self) -> &stage13_meshes::Scene {
        &self.scene.earlier
    }

    fn diffuse_albedo(&self, hit: &Hit) -> Option<DVec3> {
        match *hit.material {
            Material::Diffuse { albedo } => Some(albedo),
            Material::Textured { texture } => Some((self.look_up)(
                &self.scene.textures[texture],
                uv(self.scene, hit),
            )),
            _ => None,
        }
    }
}
