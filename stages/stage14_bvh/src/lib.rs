//! # Chapter 14: a bounding volume hierarchy
//!
//! Chapter 13 tests every triangle for every ray: the bunny's 3674 triangles make
//! each ray thousands of times dearer than in a room of spheres. A bounding volume
//! hierarchy (BVH) puts the triangles in boxes, two boxes in a bigger box, up to one
//! box around the whole mesh. A ray that misses a box skips everything in it, so a
//! ray tests a few dozen boxes and a few triangles. The tree is built once per mesh
//! before rendering ([`Stage14::with_bvhs`]), by the surface area heuristic, the same way
//! every time; it is walked near child first for the closest hit, and shadow rays
//! stop at the first triangle in the way. It finds exactly the hits that testing
//! every triangle finds (a property test checks it), so the stage renders chapter
//! 13's pixels, bit for bit, only sooner.

pub mod aabb;
pub mod bvh;
pub mod chapter;
pub mod fast;
pub mod function_check;
mod mistakes;
mod options;
pub mod tree_check;

pub use aabb::Aabb;
pub use bvh::Bvh;
pub use mistakes::Mistake;
pub use options::Options;
/// The flags every later stage keeps: stage13_meshes's, since chapter 14 adds none.
pub use stage13_meshes::Flags;

use std::sync::Arc;
use std::time::Duration;

use common::{CameraRays, DVec3, Material, Stage};
use stage13_meshes::{Centre, Scene, Stage13, in_room};

/// The stage: the chapter's figure, the bunny, or another model.
#[derive(Clone, Copy, Debug)]
pub struct Stage14 {
    /// Chapter 13's paths, filter, lamp, lens and model.
    pub chapter13: Stage13,
    /// Draw the chapter's classic mistake instead.
    pub mistake: Option<Mistake>,
    /// Run the chapters' own code (the book's listings) instead of the fast engine
    /// of Appendix A, part two: the same pixels, later.
    pub plain: bool,
}

impl Default for Stage14 {
    fn default() -> Self {
        Stage14 {
            chapter13: Stage13 {
                centre: Centre::Bunny,
                ..Stage13::default()
            },
            mistake: None,
            plain: false,
        }
    }
}

impl Stage14 {
    // ANCHOR: prepare
    /// Chapter 13's scene with a BVH built over each of its meshes that has none;
    /// the mesh's queries use it from then on
    /// ([`Mesh::closest`](stage13_meshes::Mesh::closest)). Chapter 14's scene is
    /// chapter 13's, its meshes with their trees.
    pub fn with_bvhs(&self, scene: &Scene) -> Scene {
        let mut scene = scene.clone();
        for mesh in scene.meshes.iter_mut() {
            if mesh.accelerator.is_none() {
                let bvh = match self.mistake {
                    Some(mistake) => mistake.build(&mesh.triangles),
                    None => Bvh::build(&mesh.triangles),
                };
                mesh.accelerator = Some(Arc::new(bvh));
            }
        }
        scene
    }
    // ANCHOR_END: prepare
}

impl Stage for Stage14 {
    const NAME: &'static str = "stage14_bvh";
    type Scene = Scene;

    fn scene(&self) -> Scene {
        let chapter13 = &self.chapter13;
        self.with_bvhs(&in_room(
            chapter13.chapter12.scene(),
            chapter13.centre,
            chapter13.detail,
        ))
    }

    fn shades(&self, material: &Material) -> bool {
        self.chapter13.shades(material)
    }

    /// Chapter 13's pixel: its loop asks the scene, whose meshes now answer through
    /// their BVH; by the fast engine unless `--plain` asks for the chapter's code.
    fn pixel(&self, scene: &Scene, camera: &CameraRays, x: u32, y: u32) -> DVec3 {
        if self.plain {
            self.chapter13.pixel(scene, camera, x, y)
        } else {
            let chapter11 = &self.chapter13.chapter12.chapter11;
            fast::mean_radiance(chapter11, scene, camera, x, y)
        }
    }

    fn summary(
        &self,
        scene: &Scene,
        width: u32,
        height: u32,
        elapsed: Duration,
    ) -> String {
        self.chapter13.summary(scene, width, height, elapsed)
    }

    fn channel(&self) -> common::encode::Channel {
        stage7_gamma::channel
    }
}
