//! Chapter 15's scene made of a scene file: chapter 14's, and the textures it
//! describes, their pictures read. Not part of the listings: the tool's.

use std::path::Path;

use common::scene_file::LoadError;
use common::{CourseScene, Material, SceneFile};

use crate::texture::Texture;
use crate::textured::Scene;

impl CourseScene for Scene {
    fn spheres_scene(&self) -> &common::Scene {
        self.earlier.spheres_scene()
    }

    fn from_file(mut file: SceneFile, folder: &Path) -> Result<Self, LoadError> {
        let described = std::mem::take(&mut file.textures);
        let earlier = stage13_meshes::Scene::from_file(file, folder)?;
        let mut textures = Vec::with_capacity(described.len());
        for (index, texture) in described.iter().enumerate() {
            let named = format!("textures[{index}]");
            textures.push(
                Texture::load(texture, folder).map_err(|e| e.within(&named))?,
            );
        }
        for (index, mesh) in earlier.meshes.iter().enumerate() {
            let textured = matches!(mesh.material, Material::Textured { .. });
            if textured && mesh.triangles.uvs.is_empty() {
                return Err(LoadError::Invalid(format!(
                    "meshes[{index}] is textured, but its model has no texture coordinates"
                )));
            }
        }
        Ok(Scene { earlier, textures })
    }

    fn to_file(&self) -> SceneFile {
        SceneFile {
            textures: self.textures.iter().map(Texture::file).collect(),
            ..self.earlier.to_file()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::glam::DVec3;
    use common::scene_file::{MeshFile, Model, TextureFile};

    #[test]
    fn a_textured_mesh_needs_texture_coordinates() {
        let mut file = SceneFile::of(&stage8_indirect::scene());
        let ball = |material| MeshFile {
            name: "ball".to_string(),
            model: Model::Icosphere { subdivisions: 1 },
            scale: 3.0,
            turn_degrees: 0.0,
            position: DVec3::Y,
            material,
        };
        file.meshes.push(ball(Material::Textured { texture: 0 }));
        file.textures.push(TextureFile::Checker {
            even: DVec3::ONE,
            odd: DVec3::ZERO,
            squares: [8, 4],
        });
        let error = Scene::from_file(file.clone(), Path::new("."))
            .unwrap_err()
            .to_string();
        assert_eq!(
            error,
            "meshes[0] is textured, but its model has no texture coordinates"
        );
        file.meshes[0] = ball(Material::Mirror);
        let scene = Scene::from_file(file.clone(), Path::new(".")).unwrap();
        assert_eq!(scene.to_file(), file);
    }
}
