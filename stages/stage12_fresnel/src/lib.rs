//! # Chapter 12: Fresnel
//!
//! Since chapter 6, glass has refracted every ray that could be refracted. Real
//! glass also reflects: a little head-on (1.7 % for an index of 1.3), more and more
//! at grazing angles, all of it past the critical angle. The Fresnel equations give
//! the fraction; a path at glass follows the reflected ray with that probability
//! and the refracted one otherwise, so that on average it carries both, with the
//! right weights. Total internal reflection is the case where the fraction is 1.
//! Without glass in the scene the stage draws no new random number and renders
//! chapter 11's pixels, bit for bit. Schlick's approximation of the Fresnel
//! equations is in [`schlick`], for the book's comparison.

pub mod chapter;
mod fresnel;
pub mod function_check;
mod glass;
mod mistakes;
mod options;
mod path;
mod scene;

pub use fresnel::{Reflectance, fresnel, schlick};
pub use glass::{fresnel_glass, unit};
pub use mistakes::Mistake;
pub use options::Options;
pub use path::radiance;
pub use scene::{FURNACE_RADIANCE, FURNACE_RADIUS, furnace, scene};
/// The flags every later stage keeps: stage11_depth_of_field's, since chapter 12 adds none.
pub use stage11_depth_of_field::Flags;

use std::time::Duration;

use common::{CameraRays, DVec3, Material, Stage};
use stage9_antialiasing::Scene;
use stage11_depth_of_field::Stage11;

/// The stage: the chapter's figure, or the furnace.
#[derive(Clone, Copy, Debug, Default)]
pub struct Stage12 {
    /// Chapter 11's paths, filter, lamp and lens.
    pub chapter11: Stage11,
    /// Render the furnace instead of the chapter's scene.
    pub furnace: bool,
    /// Draw one of the chapter's classic mistakes instead.
    pub mistake: Option<Mistake>,
}

impl Stage12 {
    // ANCHOR: mean_radiance
    /// The estimate of pixel (x, y): chapter 11's paths through points of the pixel
    /// and of the lens, each followed by this chapter's loop.
    pub fn mean_radiance(
        &self,
        scene: &Scene,
        camera: &CameraRays,
        x: u32,
        y: u32,
    ) -> DVec3 {
        self.chapter11.mean_of(scene, camera, x, y, radiance)
    }
    // ANCHOR_END: mean_radiance
}

impl Stage for Stage12 {
    const NAME: &'static str = "stage12_fresnel";
    type Scene = Scene;

    fn scene(&self) -> Scene {
        if self.furnace {
            let mut furnace = furnace();
            furnace.filter = self.chapter11.filter.unwrap_or(scene().filter);
            return furnace;
        }
        self.chapter11.scene() // chapter 11's scene, which is this chapter's
    }

    fn shades(&self, material: &Material) -> bool {
        matches!(
            material,
            Material::Diffuse { .. } | Material::Mirror | Material::Glass { .. }
        )
    }

    fn pixel(&self, scene: &Scene, camera: &CameraRays, x: u32, y: u32) -> DVec3 {
        match self.mistake {
            Some(mistake) => {
                self.chapter11
                    .mean_of(scene, camera, x, y, |s, r, rng, e, ro| {
                        mistake.radiance(s, r, rng, e, ro)
                    })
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
        self.chapter11.paths.summary(elapsed)
    }

    fn channel(&self) -> common::encode::Channel {
        stage7_gamma::channel
    }
}
