//! The scene of chapter 15: chapter 14's room, its centre wearing a texture.

use crate::Scene;
use clap::ValueEnum;
use common::scene_file::TextureFile;
use common::{DVec3, Material};

use crate::texture::Texture;
use stage13_meshes::{Centre, in_room};

/// The texture the centre of the room wears.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum Pattern {
    /// The built-in picture, a card marked TL, TR, BL, BR in its corners
    #[default]
    TestCard,
    /// A checkerboard of light grey and dark red
    Checker,
}

impl Pattern {
    /// The texture; a checker of 16 x 8 squares on a sphere, 4 x 4 on each of a
    /// teapot's patches.
    pub fn texture(self, on_mesh: bool) -> Texture {
        match self {
            Pattern::TestCard => Texture::load(
                &TextureFile::TestCard {},
                std::path::Path::new("."),
            )
            .expect("the built-in picture decodes (the texture's tests check it)"),
            Pattern::Checker => Texture::Checker {
                even: DVec3::splat(0.8),
                odd: DVec3::new(0.6, 0.1, 0.1),
                squares: if on_mesh { [4, 4] } else { [16, 8] },
            },
        }
    }
}

/// The chapter's scene: chapter 12's room, its centre sphere wearing the test card.
pub fn scene() -> Scene {
    dressed(
        stage12_fresnel::scene(),
        Centre::Sphere,
        None,
        Pattern::TestCard,
    )
}

// ANCHOR: dressed
/// Chapter 13's room with `centre` in the middle (see [`in_room`]), wearing
/// `pattern`: the centre sphere, or a mesh that has texture coordinates (the
/// teapot; the bunny and the icosphere have none, and stay plain).
pub fn dressed(
    room: stage9_antialiasing::Scene,
    centre: Centre,
    detail: Option<u32>,
    pattern: Pattern,
) -> Scene {
    let mut scene = Scene {
        earlier: in_room(room, centre, detail),
        textures: Vec::new(),
    };
    let on_mesh = !scene.meshes.is_empty();
    scene.textures.push(pattern.texture(on_mesh));
    let textured = Material::Textured { texture: 0 };
    if on_mesh {
        for mesh in &mut scene.meshes {
            if !mesh.triangles.uvs.is_empty() {
                mesh.material = textured;
            }
        }
    } else {
        let mut spheres = scene.spheres.to_vec();
        spheres[0].material = textured; // the centre sphere
        scene.spheres = spheres.into();
    }
    scene
}
// ANCHOR_END: dressed
