//! A pixel of chapter 9: the mean of paths through points of the pixel drawn from
//! the filter.

use common::random::PixelRng;
use common::{DVec3, Filter};

use crate::camera_stream::camera_stream;
use crate::filter::filter_offset;

/// How the paths of a pixel are traced: chapter 8's settings, which chapters 9 to
/// 12 share.
#[derive(Clone, Copy, Debug)]
pub struct Paths {
    /// Paths traced per pixel and averaged.
    pub samples: u32,
    /// Seed of the random numbers; each path draws from streams derived from it.
    pub seed: u64,
    /// How far from a surface the rays that leave it start.
    pub epsilon: f64,
    /// End paths at random at diffuse bounces (Russian roulette).
    pub roulette: bool,
}

impl Paths {
    // ANCHOR: mean
    /// The mean of `samples` paths of pixel (x, y). Path number `sample` draws the
    /// camera's choices (where in the pixel it starts) from one stream and its
    /// bounces from another, and `trace(camera, path)` gives its light. The
    /// bounces' stream is chapter 8's: a stage that draws nothing from the camera's
    /// stream traces exactly chapter 8's paths.
    pub fn mean(
        &self,
        x: u32,
        y: u32,
        mut trace: impl FnMut(&mut PixelRng, &mut PixelRng) -> DVec3,
    ) -> DVec3 {
        let mut sum = DVec3::ZERO;
        for sample in 0..self.samples {
            let mut camera = camera_stream(self.seed, x, y, sample);
            let mut path = PixelRng::new(self.seed, x, y, sample);
            sum += trace(&mut camera, &mut path);
        }
        sum / f64::from(self.samples)
    }
    // ANCHOR_END: mean
}

// ANCHOR: pixel_point
/// The point of the image that a path of pixel (x, y) goes through, in pixels from
/// the image's top-left corner: the pixel's centre, moved by an offset drawn from
/// the filter.
pub fn pixel_point(
    filter: &Filter,
    x: u32,
    y: u32,
    rng: &mut PixelRng,
) -> (f64, f64) {
    let (dx, dy) = filter_offset(filter, rng);
    (f64::from(x) + 0.5 + dx, f64::from(y) + 0.5 + dy)
}
// ANCHOR_END: pixel_point

impl Paths {
    /// What a stage adds to its last line: the paths per pixel and the time per
    /// pass over the image.
    pub fn summary(&self, elapsed: std::time::Duration) -> String {
        let per_sample = elapsed.as_secs_f64() / f64::from(self.samples);
        let plural = if self.samples == 1 { "" } else { "s" };
        let samples = self.samples;
        format!(
            " ({samples} sample{plural} per pixel, {per_sample:.4} s per sample)"
        )
    }
}
