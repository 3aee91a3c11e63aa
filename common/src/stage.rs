//! What a stage is to the rest of the course: a scene, the materials it can shade,
//! and the radiance of a pixel.

use std::time::Duration;

use glam::DVec3;

use crate::camera::CameraRays;
use crate::course_scene::CourseScene;
use crate::encode::{self, Channel};
use crate::material::Material;

// ANCHOR: stage
/// One chapter's renderer. Each stage crate implements it once; `common::run` turns
/// it into a command-line tool, and the tests render it directly. (`Sync`: the
/// render loop calls `pixel` from every core at once.)
pub trait Stage: Sync {
    /// The stage's crate name, which is also the default output file's
    /// (`<NAME>.png`).
    const NAME: &'static str;

    /// What the chapter renders: Part I's [`Scene`](crate::Scene) of spheres, or a
    /// later chapter's scene built around it. The tool reads it from a scene file
    /// and prints it (`CourseScene`).
    type Scene: CourseScene;

    /// The chapter's own scene: what a run without `--scene` renders.
    fn scene(&self) -> Self::Scene;

    /// Whether this chapter's shading knows the material. A scene with a material
    /// it does not know is refused before rendering, rather than drawn wrong.
    fn shades(&self, material: &Material) -> bool;

    /// The linear radiance of pixel (x, y), row 0 at the top.
    fn pixel(
        &self,
        scene: &Self::Scene,
        camera: &CameraRays,
        x: u32,
        y: u32,
    ) -> DVec3;

    /// Words to add to the line printed after a render of `scene` at `width` x
    /// `height` that took `elapsed` (stage 8: the time per sample). Empty by
    /// default.
    fn summary(
        &self,
        _scene: &Self::Scene,
        _width: u32,
        _height: u32,
        _elapsed: Duration,
    ) -> String {
        String::new()
    }

    /// How the stage writes each channel of its images: chapter 1's linear values,
    /// clamped and quantised ([`encode::linear`]), until chapter 7 encodes them for
    /// the display with its own function.
    fn channel(&self) -> Channel {
        encode::linear
    }
}
// ANCHOR_END: stage
