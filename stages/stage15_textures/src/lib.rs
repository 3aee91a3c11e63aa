//! # Chapter 15: textures
//!
//! Until now a surface had one albedo. A texture gives it one at each point: the
//! point's texture coordinates `(u, v)` say where on the texture it is, and the
//! texture says what albedo is there. A sphere's coordinates are its longitude and
//! latitude; a mesh's come from its vertices (an OBJ file's `vt` lines, the
//! teapot's patches), blended across each triangle like the normals. A texture is
//! a checkerboard, worked out from `(u, v)`, or a picture from a PNG file, whose
//! texels are decoded from the display encoding to linear albedo with chapter 7's
//! gamma, and blended between their centres (bilinear). Without textures the stage
//! renders chapter 14's pixels, bit for bit.

pub mod chapter;
mod fast;
mod file;
pub mod function_check;
mod mistakes;
mod options;
mod path;
pub mod picture;
mod scene;
pub mod texture;
mod textured;
mod uv;

pub use mistakes::Mistake;
pub use options::{Flags, Options};
pub use path::{LookUp, path, radiance};
pub use picture::Picture;
pub use scene::{Pattern, dressed, scene};
pub use texture::Texture;
pub use textured::Scene;
pub use uv::{sphere_uv, uv};

use std::time::Duration;

use common::{CameraRays, DVec3, Material, Stage};
use stage13_meshes::Centre;
use stage14_bvh::Stage14;

/// The stage: the chapter's figure, with the test card or the checker.
#[derive(Clone, Copy, Debug)]
pub struct Stage15 {
    /// Chapter 14's paths, filter, lamp, lens, model and BVH.
    pub chapter14: Stage14,
    /// What the centre of the room wears.
    pub pattern: Pattern,
    /// Draw one of the chapter's classic mistakes instead.
    pub mistake: Option<Mistake>,
}

impl Default for Stage15 {
    fn default() -> Self {
        let mut chapter14 = Stage14::default();
        chapter14.chapter13.centre = Centre::Sphere;
        Stage15 {
            chapter14,
            pattern: Pattern::TestCard,
            mistake: None,
        }
    }
}

impl Stage15 {
    // ANCHOR: mean_radiance
    /// The estimate of pixel (x, y): chapter 12's paths through points of the pixel
    /// and of the lens, each followed by this chapter's loop.
    pub fn mean_radiance(
        &self,
        scene: &Scene,
        camera: &CameraRays,
        x: u32,
        y: u32,
    ) -> DVec3 {
        let chapter11 = &self.chapter14.chapter13.chapter12.chapter11;
        chapter11.mean_of(scene, camera, x, y, radiance)
    }
    // ANCHOR_END: mean_radiance
}

impl Stage15 {
    /// The scene with chapter 14's tree over each of its meshes
    /// ([`Stage14::with_bvhs`]).
    pub fn with_bvhs(&self, scene: &Scene) -> Scene {
        Scene {
            earlier: self.chapter14.with_bvhs(&scene.earlier),
            textures: scene.textures.clone(),
        }
    }
}

impl Stage for Stage15 {
    const NAME: &'static str = "stage15_textures";
    type Scene = Scene;

    fn scene(&self) -> Scene {
        let chapter13 = &self.chapter14.chapter13;
        let room = chapter13.chapter12.scene();
        let dressed =
            dressed(room, chapter13.centre, chapter13.detail, self.pattern);
        self.with_bvhs(&dressed)
    }

    fn shades(&self, material: &Material) -> bool {
        matches!(material, Material::Textured { .. })
            || self.chapter14.shades(material)
    }

    fn pixel(&self, scene: &Scene, camera: &CameraRays, x: u32, y: u32) -> DVec3 {
        let chapter11 = &self.chapter14.chapter13.chapter12.chapter11;
        if !self.chapter14.plain {
            // Appendix A's fast engine: the same paths, the same pixels.
            let look_up = self
                .mistake
                .map_or(Texture::albedo as LookUp, Mistake::look_up);
            let surfaces = fast::Textured { scene, look_up };
            return stage14_bvh::fast::mean_radiance(
                chapter11, &surfaces, camera, x, y,
            );
        }
        match self.mistake {
            Some(mistake) => {
                let look_up = mistake.look_up();
                chapter11.mean_of(scene, camera, x, y, |s, r, rng, e, ro| {
                    path(s, r, rng, e, ro, look_up)
                })
            }
            None => self.mean_radiance(scene, camera, x, y),
        }
    }

    fn summary(
        &self,
        scene: &Scene,
        width: u32,
        height: u32,
        elapsed: Duration,
    ) -> String {
        self.chapter14.summary(scene, width, height, elapsed)
    }

    fn channel(&self) -> common::encode::Channel {
        stage7_gamma::channel
    }
}
