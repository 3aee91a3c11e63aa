//! Chapter 8's row of the course: its title and page, the functions a learner
//! writes and how `cargo learn check` checks them, and the chapter's figures. The
//! course's one list of chapters (`figures::stages::STAGES`) points here.

use common::course::{Causes, Chapter, Check, Figure, Sampled, function};

/// Chapter 8, "Indirect light", as the book, the figures and `cargo learn` see it.
pub const CHAPTER: Chapter = Chapter {
    number: 8,
    title: "Indirect light",
    stage: STAGE,
    page: "chapter8-indirect.md",
    functions: &[
        function(
            "stages/stage8_indirect/src/sampling.rs",
            "cosine_direction",
            "Drawing a direction",
        ),
        function(
            "stages/stage8_indirect/src/path.rs",
            "radiance",
            "A path of light",
        ),
        function(
            "stages/stage8_indirect/src/path.rs",
            "Stage8::mean_radiance",
            "A path of light",
        ),
        function(
            "stages/stage8_indirect/src/roulette.rs",
            "survives",
            "A path of light",
        ),
    ],
    by_what_they_do: &["radiance", "Stage8::mean_radiance", "survives"],
    checks: &[
        Check::Sampler(Sampled {
            name: "cosine_direction against the book's, 100 000 directions about each of 3 normals",
            function: "cosine_direction",
            draws: 100_000,
            reference: crate::sampler_check::counts,
            place: common::histogram::cosine_place,
            causes: "the density must be cos(theta) / pi: cos(theta) = sqrt(r2), the angle around the normal 2 pi r1, each from its own uniform number, turned to the normal by the tangent frame",
        }),
        Check::Converged {
            name: "Figures 9 to 12: the paths",
            arguments: "",
            variant: None,
            causes: &INDIRECT,
        },
        Check::Converged {
            name: "the paths with Russian roulette (--roulette)",
            arguments: "--roulette",
            variant: None,
            causes: &INDIRECT,
        },
    ],
    figures: FIGURES,
    behind: &["fast.rs", "packed.rs", "packed_scene.rs", "side_by_side.rs"],
};

/// The crate that renders the chapter's figures: this one.
const STAGE: &str = env!("CARGO_PKG_NAME");

/// The chapter's figures, in the book's order: the file in `book/src/figures/`, the
/// report's number for the report's figures, the caption, the arguments after
/// `cargo run --release -p stage8_indirect --`, and whether it is quick to render.
const FIGURES: &[Figure] = &[
    Figure::report(
        "fig09-indirect-1.png",
        9,
        "Indirect lighting, n = 1",
        STAGE,
        "--samples 1",
        false,
    ),
    Figure::report(
        "fig10-indirect-10.png",
        10,
        "Indirect lighting, n = 10",
        STAGE,
        "--samples 10",
        false,
    ),
    Figure::report(
        "fig11-indirect-100.png",
        11,
        "Indirect lighting, n = 100",
        STAGE,
        "--samples 100",
        false,
    ),
    Figure::report(
        "fig12-indirect-1000.png",
        12,
        "Indirect lighting, n = 1000",
        STAGE,
        "--samples 1000",
        false,
    ),
    Figure::extra(
        "mistakes/ch8-uniform-density.png",
        "Cosine-distributed directions divided by the uniform density",
        STAGE,
        "--samples 100 --mistake uniform-density",
        false,
    ),
    Figure::extra(
        "mistakes/ch8-no-albedo-weight.png",
        "The path's weight without the albedo",
        STAGE,
        "--samples 100 --mistake no-albedo-weight",
        false,
    ),
];

/// Chapter 8's causes: the weight of a bounce, the density, the streams.
pub const INDIRECT: Causes = Causes {
    brighter: "at a diffuse bounce the next ray's light is weighed by the albedo alone (f cos / p = albedo for the density p = cos / pi). A direction drawn with the density cos / pi but divided by the uniform one, 1 / (2 pi), weighs light by cos^2; a weight without the albedo, or a missing 1/pi, make it brighter too",
    darker: "a 1/pi too many in a bounce's weight (the BRDF's 1/pi cancels the pi of the density cos / pi), paths that stop early, or, with Russian roulette, a weight not divided by the probability of going on",
    drift: "the weight is multiplied by the albedo at each diffuse bounce, once",
    noisier: "are the paths of a pixel the same path? Each draws from its own stream, PixelRng::new(seed, x, y, sample)",
    places: "the picture shows where",
};
