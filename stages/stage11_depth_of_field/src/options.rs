//! The command line of `stage11_depth_of_field`: the options every stage shares,
//! the chapter's [`Flags`] (chapter 10's and the lens, which every later stage
//! keeps), and this chapter's own.

use clap::{Args, Parser};
use common::cli::{self, CommonArgs, StageCommand};
use stage9_antialiasing::SAMPLES;

use crate::{Mistake, Stage11};

/// Chapter 11, depth of field: a thin lens, focused on the front of the centre
/// sphere.
///
/// Run with no options to render the chapter's figure (aperture radius 1.5, focus
/// distance 45) to renders/stage11_depth_of_field.png; --aperture 0 gives chapter
/// 10's figure, bit for bit. This chapter runs its own code (no fast engine).
#[derive(Parser)]
#[command(name = "stage11_depth_of_field", version)]
#[command(mut_arg("output", |a| a.help(cli::output_help("stage11_depth_of_field"))))]
#[command(mut_arg("epsilon", |a| {
    a.help("How far from the surface, along its normal, the rays that leave it start (shadow rays, bounces, reflected and refracted rays)")
}))]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// The chapter's flags, which every later stage keeps.
    #[command(flatten)]
    pub flags: Flags,

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME")]
    pub mistake: Option<Mistake>,

    /// Instead of rendering, draw N samples with the chapter's samplers and print how
    /// many fall in each bin (`cargo learn check` uses it)
    #[arg(long, value_name = "N", hide = true,
          value_parser = clap::value_parser!(u32).range(1..=10_000_000))]
    pub check_sampler: Option<u32>,
}

impl StageCommand for Options {
    type Stage = Stage11;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage11 {
        Stage11 {
            mistake: self.mistake,
            ..self.flags.stage11(SAMPLES)
        }
    }

    fn cases(count: u32) -> Vec<common::cases::Case> {
        crate::function_check::cases(count)
    }
}

/// Chapter 11's flags, which every later stage keeps: chapter 10's (the offset, the
/// paths, the filter, the lamp) and the lens.
#[derive(Args, Clone, Copy, Debug)]
#[group(skip)]
pub struct Flags {
    /// The flags of the chapters before.
    #[command(flatten)]
    pub earlier: stage10_area_light::Flags,

    /// The radius of the chapter's lens aperture; 0 makes it chapter 10's pinhole
    /// [default: 1.5]. A --scene file gives its own
    #[arg(long, value_name = "R", allow_negative_numbers = true,
          value_parser = cli::length, conflicts_with = "scene")]
    pub aperture: Option<f64>,

    /// The distance from the lens to the plane in focus, along the view direction
    /// [default: 45, the front of the centre sphere]
    #[arg(long, value_name = "D", allow_negative_numbers = true, value_parser = cli::distance,
          conflicts_with = "scene")]
    pub focus: Option<f64>,
}

impl Flags {
    /// Chapter 11's stage as these flags set it up, `samples` paths per pixel unless
    /// `--samples` says otherwise, without a mistake.
    pub fn stage11(&self, samples: u32) -> Stage11 {
        Stage11 {
            paths: self.paths(samples),
            filter: self.filter(),
            aperture_radius: self.aperture,
            focus_distance: self.focus,
            lamp_radius: self.lamp_radius,
            mistake: None,
        }
    }
}

/// Chapter 11's flags read as the earlier chapters' too (`flags.epsilon`, chapter 4's).
impl std::ops::Deref for Flags {
    type Target = stage10_area_light::Flags;

    fn deref(&self) -> &Self::Target {
        &self.earlier
    }
}
