//! The command line of `stage10_area_light`: the options every stage shares, the
//! chapter's [`Flags`] (chapter 9's and the lamp's size, which every later stage
//! keeps), and this chapter's own.

use clap::{Args, Parser};
use common::cli::{self, CommonArgs, StageCommand};
use stage9_antialiasing::SAMPLES;

use crate::{Mistake, Stage10};

/// Chapter 10, a spherical lamp: soft shadows by next-event estimation.
///
/// Run with no options to render the chapter's figure (a lamp of radius 8, 100
/// paths per pixel) to renders/stage10_area_light.png; --lamp-radius 0 gives
/// chapter 9's figure, bit for bit. This chapter runs its own code (no fast
/// engine).
#[derive(Parser)]
#[command(name = "stage10_area_light", version)]
#[command(mut_arg("output", |a| a.help(cli::output_help("stage10_area_light"))))]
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

    /// Gather the lamp's light only when a bounce happens to meet it, without
    /// shadow rays: the same image on average, far noisier
    #[arg(long)]
    pub by_chance: bool,

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME", conflicts_with = "by_chance")]
    pub mistake: Option<Mistake>,

    /// Instead of rendering, draw N directions with the chapter's cone sampler from a
    /// few points and print how many fall in each bin (`cargo learn check` uses it)
    #[arg(long, value_name = "N", hide = true,
          value_parser = clap::value_parser!(u32).range(1..=10_000_000))]
    pub check_sampler: Option<u32>,
}

impl StageCommand for Options {
    type Stage = Stage10;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage10 {
        Stage10 {
            paths: self.flags.paths(SAMPLES),
            filter: self.flags.filter(),
            lamp_radius: self.flags.lamp_radius,
            by_chance: self.by_chance,
            mistake: self.mistake,
        }
    }

    fn cases(count: u32) -> Vec<common::cases::Case> {
        crate::function_check::cases(count)
    }
}

/// Chapter 10's flags, which every later stage keeps: chapter 9's (the offset, the
/// paths, the filter) and the size of the lamp.
#[derive(Args, Clone, Copy, Debug)]
#[group(skip)]
pub struct Flags {
    /// The flags of the chapters before.
    #[command(flatten)]
    pub earlier: stage9_antialiasing::Flags,

    /// The radius of the chapter's lamp; 0 makes it chapter 9's point light
    /// [default: 5]. A --scene file gives its own
    #[arg(long, value_name = "R", allow_negative_numbers = true,
          value_parser = cli::length, conflicts_with = "scene")]
    pub lamp_radius: Option<f64>,
}

/// Chapter 10's flags read as the earlier chapters' too (`flags.epsilon`, chapter 4's).
impl std::ops::Deref for Flags {
    type Target = stage9_antialiasing::Flags;

    fn deref(&self) -> &Self::Target {
        &self.earlier
    }
}
