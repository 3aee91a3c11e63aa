//! The render loop: every pixel of the image, on every core.
//!
//! Rows are handed to rayon's worker threads, which steal work from each other, so
//! the cores stay busy even where some rows cost more than others. A pixel's value
//! depends only on the scene and its position (stages that need random numbers draw
//! them from the pixel's own stream), so the image is the same whatever the number
//! of threads.

use std::fmt;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use indicatif::ProgressBar;
use rayon::prelude::*;

use crate::course_scene::CourseScene;
use crate::image::{Image, to_f32};
use crate::rays;
use crate::stage::Stage;

/// Who watches a render: a flag that stops it (set by Ctrl-C) and a bar that shows
/// its rows.
#[derive(Default)]
pub struct Watch<'a> {
    /// Set to stop the render; it then returns [`RenderError::Cancelled`].
    pub cancel: Option<&'a AtomicBool>,
    /// Advanced by one for each finished row.
    pub progress: Option<&'a ProgressBar>,
}

impl Watch<'_> {
    fn cancelled(&self) -> bool {
        self.cancel.is_some_and(|flag| flag.load(Ordering::Relaxed))
    }
}

/// Why a render produced no image.
#[derive(Debug)]
pub enum RenderError {
    /// The cancel flag was set.
    Cancelled,
    /// The image buffer could not be allocated.
    OutOfMemory {
        /// Bytes asked for.
        bytes: usize,
    },
    /// The worker threads could not be started.
    Threads(String),
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderError::Cancelled => write!(f, "interrupted; no image written"),
            RenderError::OutOfMemory { bytes } => {
                write!(f, "not enough memory for the image ({bytes} bytes)")
            }
            RenderError::Threads(why) => {
                write!(f, "cannot start the worker threads: {why}")
            }
        }
    }
}

impl std::error::Error for RenderError {}

/// A finished render: the image and the number of rays traced for it.
#[derive(Debug)]
pub struct Rendered {
    /// The linear radiance of every pixel.
    pub image: Image,
    /// Rays traced: camera rays, bounces and shadow rays.
    pub rays: u64,
}

// ANCHOR: render
/// Renders the stage's view of `scene` at `width` x `height` pixels on `threads`
/// threads.
pub fn render<S: Stage>(
    stage: &S,
    scene: &S::Scene,
    width: u32,
    height: u32,
    threads: usize,
    watch: &Watch<'_>,
) -> Result<Rendered, RenderError> {
    let camera = scene.spheres_scene().camera.rays(width, height);
    let mut image = Image::try_new(width, height)
        .map_err(|bytes| RenderError::OutOfMemory { bytes })?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| RenderError::Threads(e.to_string()))?;
    let traced = AtomicU64::new(0);
    pool.install(|| {
        image
            .pixels_mut()
            .par_chunks_exact_mut(width as usize)
            .enumerate()
            .try_for_each(|(y, row)| {
                for (x, pixel) in row.iter_mut().enumerate() {
                    if watch.cancelled() {
                        return Err(RenderError::Cancelled);
                    }
                    *pixel =
                        to_f32(stage.pixel(scene, &camera, x as u32, y as u32));
                }
                traced.fetch_add(rays::take(), Ordering::Relaxed);
                if let Some(bar) = watch.progress {
                    bar.inc(1);
                }
                Ok(())
            })
    })?;
    Ok(Rendered {
        image,
        rays: traced.into_inner(),
    })
}
// ANCHOR_END: render
