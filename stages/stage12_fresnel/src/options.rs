//! The command line of `stage12_fresnel`: the options every stage shares, chapter
//! 11's flags, and this chapter's own.

use clap::Parser;
use common::cli::{self, CommonArgs, StageCommand};
use stage9_antialiasing::SAMPLES;

use crate::{Flags, Mistake, Stage12};

/// Chapter 12, Fresnel: glass that reflects as well as refracts.
///
/// Run with no options to render the chapter's figure to
/// renders/stage12_fresnel.png; a scene without glass gives chapter 11's image, bit
/// for bit. This chapter runs its own code (no fast engine).
#[derive(Parser)]
#[command(name = "stage12_fresnel", version)]
#[command(mut_arg("output", |a| a.help(cli::output_help("stage12_fresnel"))))]
#[command(mut_arg("epsilon", |a| {
    a.help("How far from the surface, along its normal, the rays that leave it start (shadow rays, bounces, reflected and refracted rays)")
}))]
pub struct Options {
    /// The options every stage shares.
    #[command(flatten)]
    pub common: CommonArgs,

    /// The flags of the chapters before (chapter 11's); this chapter adds none that
    /// later stages keep.
    #[command(flatten)]
    pub flags: Flags,

    /// Render a glass ball inside a furnace, a sphere glowing evenly all around it,
    /// instead of the chapter's scene: glass that loses or makes no light vanishes
    #[arg(long, conflicts_with_all = ["scene", "lamp_radius", "aperture", "focus"])]
    pub furnace: bool,

    /// Draw one of the chapter's classic mistakes (the book's "What goes wrong")
    #[arg(long, value_name = "NAME")]
    pub mistake: Option<Mistake>,
}

impl StageCommand for Options {
    type Stage = Stage12;

    fn common(&self) -> &CommonArgs {
        &self.common
    }

    fn stage(&self) -> Stage12 {
        Stage12 {
            chapter11: self.flags.stage11(SAMPLES),
            furnace: self.furnace,
            mistake: self.mistake,
        }
    }

    fn cases(count: u32) -> Vec<common::cases::Case> {
        crate::function_check::cases(count)
    }
}
