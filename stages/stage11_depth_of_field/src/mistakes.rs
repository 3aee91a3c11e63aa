//! Chapter 11's classic mistakes, drawn on purpose with `--mistake` for the book's "What goes
//! wrong": the chapter's lens ray ([`through_lens`](crate::through_lens)) with one thing wrong.

use clap::ValueEnum;
use common::random::PixelRng;
use common::{CameraRays, Ray};

use crate::lens::{Lens, disc_point};

/// A mistake of chapter 11.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mistake {
    /// The ray starts from a point of the lens but keeps the pinhole's direction: the image is
    /// only shifted a little, sample by sample, and everything is equally blurred, nothing in
    /// focus
    PinholeDirection,
    /// The focus distance measured along each ray instead of along the view direction: what is
    /// in focus is a sphere around the camera, not a plane, and the edges of the image lose it
    FocusSphere,
}

impl Mistake {
    /// The ray through the point `(u, v)` of the image from a random point of the lens, with
    /// this mistake made.
    pub fn through_lens(
        self,
        camera: &CameraRays,
        lens: &Lens,
        u: f64,
        v: f64,
        rng: &mut PixelRng,
    ) -> Ray {
        let towards = camera.towards(u, v);
        let (a, b) = disc_point(rng);
        let on_lens = camera.origin()
            + lens.aperture_radius * (a * camera.right() + b * camera.up());
        match self {
            Mistake::PinholeDirection => Ray::new(on_lens, towards.normalize()),
            Mistake::FocusSphere => {
                let in_focus =
                    camera.origin() + lens.focus_distance * towards.normalize();
                Ray::new(on_lens, (in_focus - on_lens).normalize())
            }
        }
    }
}
