//! Chapter 9's classic mistake, drawn on purpose with `--mistake` for the book's
//! "What goes wrong".

use clap::ValueEnum;
use common::{CameraRays, DVec3};
use stage8_indirect::radiance;

use crate::filter::{filter_offset, filter_weight};
use crate::{Scene, Stage9};

/// A mistake of chapter 9.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// Points drawn in proportion to the filter, and each path's light multiplied
    /// by the filter's weight as well: the filter counted twice. With the Gaussian,
    /// the mean weight is 1/2, and the image is half as bright
    WeightedTwice,
}

impl Mistake {
    /// The estimate of pixel (x, y) with this mistake made.
    pub fn mean_radiance(
        self,
        stage: &Stage9,
        scene: &Scene,
        camera: &CameraRays,
        x: u32,
        y: u32,
    ) -> DVec3 {
        let paths = stage.paths;
        match self {
            Mistake::WeightedTwice => paths.mean(x, y, |camera_rng, rng| {
                let (dx, dy) = filter_offset(&scene.filter, camera_rng);
                let weight = filter_weight(&scene.filter, (dx, dy));
                let ray = camera
                    .through(f64::from(x) + 0.5 + dx, f64::from(y) + 0.5 + dy);
                weight * radiance(scene, ray, rng, paths.epsilon, paths.roulette)
            }),
        }
    }
}
