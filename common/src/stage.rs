//! What a stage is to the rest of the course: a scene, the materials it can shade,
//! and the radiance of a pixel.

use std::borrow::Cow;
use std::time::Duration;

use glam::DVec3;

use crate::camera::CameraRays;
use crate::feature::Feature;
use crate::material::Material;
use crate::scene::Scene;

// ANCHOR: stage
/// One chapter's renderer. Each stage crate implements it once; `common::run` turns
/// it into a command-line tool, and the tests render it directly. (`Sync`: the
/// render loop calls `pixel` from every core at once.)
pub trait Stage: Sync {
    /// The stage's crate name, which is also the default output file's
    /// (`<NAME>.png`).
    const NAME: &'static str;

    /// The chapter's own scene: what a run without `--scene` renders.
    fn scene(&self) -> Scene;

    /// Whether this chapter's shading knows the material. A scene with a material
    /// it does not know is refused before rendering, rather than drawn wrong.
    fn shades(&self, material: &Material) -> bool;

    /// Whether this chapter renders the scene feature (a pixel filter, a spherical
    /// lamp, a lens). A scene that uses one it does not is refused before
    /// rendering, like a material it cannot shade. None, by default: chapters 1 to
    /// 8 render none of them.
    fn renders(&self, _feature: Feature) -> bool {
        false
    }

    /// The scene made ready to render, before the first pixel: chapter 14 builds
    /// a bounding volume hierarchy over each mesh here. By default, the scene as
    /// it is.
    fn prepare<'a>(&self, scene: &'a Scene) -> Cow<'a, Scene> {
        Cow::Borrowed(scene)
    }

    /// The linear radiance of pixel (x, y), row 0 at the top.
    fn pixel(&self, scene: &Scene, camera: &CameraRays, x: u32, y: u32) -> DVec3;

    /// Words to add to the line printed after a render of `scene` at `width` x
    /// `height` that took `elapsed` (stage 8: the time per sample). Empty by
    /// default.
    fn summary(
        &self,
        _scene: &Scene,
        _width: u32,
        _height: u32,
        _elapsed: Duration,
    ) -> String {
        String::new()
    }
}
// ANCHOR_END: stage
