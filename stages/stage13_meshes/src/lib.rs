//! # Chapter 13: triangle meshes
//!
//! Spheres only go so far: a teapot or a rabbit is a surface of any shape, and the
//! way to give a renderer any shape is a mesh of triangles, read from a file. Here
//! meshes come from OBJ files (read by the `tobj` crate), or are built in: the Utah
//! teapot, cut from its Bezier patches, and the Stanford bunny. A ray meets a
//! triangle by the Moller-Trumbore test; every triangle of every mesh is tested for
//! every ray, after the spheres. A mesh is a faceted approximation of a smooth
//! surface: each hit is shaded with the normal blended from its vertices' normals
//! (computed, weighted by area, when the file has none), so the facets disappear;
//! but rays leaving the surface start along the normal of the triangle's plane, or
//! they could start below it. Without meshes the stage renders chapter 12's pixels,
//! bit for bit.

pub mod chapter;
mod file;
pub mod function_check;
mod glass;
mod hit;
pub mod icosphere;
mod light;
pub mod mesh;
mod meshes;
mod mistakes;
pub mod obj;
mod options;
mod path;
mod scene;
mod side;
pub mod teapot;
pub mod triangle;
pub mod triangle_mesh;

pub use glass::{below, glass};
pub use hit::{Hit, Surface};
pub use light::{above, direct_at, direct_from_lamp, direct_light};
pub use mesh::{Accelerator, Mesh};
pub use meshes::Scene;
pub use mistakes::{Mistake, path_through_the_plane};
pub use options::{Flags, Options};
pub use path::{Seen, path, radiance};
pub use scene::{Centre, ICOSPHERE_SUBDIVISIONS, TEAPOT_STEPS, in_room, scene};
pub use side::leaves;
pub use triangle_mesh::TriangleMesh;

use std::time::Duration;

use common::{CameraRays, DVec3, Material, Stage};
use stage12_fresnel::Stage12;

/// The stage: the chapter's figure, with the teapot or another model.
#[derive(Clone, Copy, Debug, Default)]
pub struct Stage13 {
    /// Chapter 12's paths, filter, lamp and lens.
    pub chapter12: Stage12,
    /// What stands in the middle of the chapter's room.
    pub centre: Centre,
    /// How finely it is cut, if not as the chapter cuts it.
    pub detail: Option<u32>,
    /// Draw one of the chapter's classic mistakes instead.
    pub mistake: Option<Mistake>,
}

impl Stage13 {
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
        self.chapter12
            .chapter11
            .mean_of(scene, camera, x, y, radiance)
    }
    // ANCHOR_END: mean_radiance
}

impl Stage for Stage13 {
    const NAME: &'static str = "stage13_meshes";
    type Scene = Scene;

    fn scene(&self) -> Scene {
        // Chapter 12's room, as the options of chapters 9 to 11 set it up.
        in_room(self.chapter12.scene(), self.centre, self.detail)
    }

    fn shades(&self, material: &Material) -> bool {
        matches!(
            material,
            Material::Diffuse { .. } | Material::Mirror | Material::Glass { .. }
        )
    }

    fn pixel(&self, scene: &Scene, camera: &CameraRays, x: u32, y: u32) -> DVec3 {
        match self.mistake {
            Some(Mistake::ThroughThePlane) => self.chapter12.chapter11.mean_of(
                scene,
                camera,
                x,
                y,
                path_through_the_plane,
            ),
            Some(mistake) => {
                let seen = mistake.seen();
                self.chapter12.chapter11.mean_of(
                    scene,
                    camera,
                    x,
                    y,
                    |s, r, rng, e, ro| path(s, r, rng, e, ro, seen),
                )
            }
            None => self.mean_radiance(scene, camera, x, y),
        }
    }

    fn summary(
        &self,
        _scene: &Scene,
        _width: u32,
        _height: u32,
        elapsed: Duration,
    ) -> String {
        self.chapter12.chapter11.paths.summary(elapsed)
    }

    fn channel(&self) -> common::encode::Channel {
        stage7_gamma::channel
    }
}
