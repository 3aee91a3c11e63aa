//! Chapter 12's row of the course: its title and page, the functions a learner
//! writes and how `cargo learn check` checks them, and the chapter's figures. The
//! course's one list of chapters (`figures::stages::STAGES`) points here.

use common::course::{Called, Causes, Chapter, Check, Figure, Variant, function};

/// Chapter 12, "Fresnel", as the book, the figures and `cargo learn` see it.
pub const CHAPTER: Chapter = Chapter {
    number: 12,
    title: "Fresnel",
    stage: STAGE,
    page: "chapter12-fresnel.md",
    functions: &[
        function(
            "stages/stage12_fresnel/src/fresnel.rs",
            "fresnel",
            "The Fresnel equations",
        ),
        function(
            "stages/stage12_fresnel/src/glass.rs",
            "fresnel_glass",
            "Reflect or refract",
        ),
        function(
            "stages/stage12_fresnel/src/glass.rs",
            "unit",
            "Reflect or refract",
        ),
        function(
            "stages/stage12_fresnel/src/path.rs",
            "radiance",
            "Reflect or refract",
        ),
        function(
            "stages/stage12_fresnel/src/lib.rs",
            "Stage12::mean_radiance",
            "Reflect or refract",
        ),
        function(
            "stages/stage12_fresnel/src/scene.rs",
            "furnace",
            "The furnace",
        ),
    ],
    by_what_they_do: &["fresnel_glass", "radiance", "Stage12::mean_radiance"],
    checks: &[
        Check::Functions(Called {
            name: "the chapter's deterministic functions against the book's, 2000 cases",
            functions: &[
                (
                    "fresnel",
                    "r_s = (eta cos_i - cos_t) / (eta cos_i + cos_t), r_p = (cos_i - eta cos_t) / (cos_i + eta cos_t), squared, cos_t from Snell; both 1 past the critical angle",
                ),
                ("unit", "the direction divided by its length"),
                (
                    "furnace",
                    "a glass ball inside a lamp of radius FURNACE_RADIUS whose surface has the radiance FURNACE_RADIANCE, the camera inside too",
                ),
            ],
            count: 2000,
            reference: crate::function_check::cases,
        }),
        Check::Converged {
            name: "the chapter's figure: Fresnel glass",
            arguments: "",
            variant: None,
            causes: &FRESNEL,
        },
        Check::Converged {
            name: "the glass ball close up, without the lens (--aperture 0)",
            arguments: "--aperture 0",
            variant: Some(Variant {
                bounces: None,
                close_up: Some("glass"),
            }),
            causes: &FRESNEL,
        },
        Check::Converged {
            name: "the furnace (--furnace)",
            arguments: "--furnace",
            variant: None,
            causes: &FRESNEL,
        },
    ],
    figures: FIGURES,
    behind: &[],
};

/// The crate that renders the chapter's figures: this one.
const STAGE: &str = env!("CARGO_PKG_NAME");

/// The chapter's figures, in the book's order: the file in `book/src/figures/`, the
/// report's number for the report's figures, the caption, the arguments after
/// `cargo run --release -p stage12_fresnel --`, and whether it is quick to render.
const FIGURES: &[Figure] = &[
    Figure::extra(
        "ch12-fresnel.png",
        "Glass that reflects and refracts by the Fresnel equations",
        STAGE,
        "",
        false,
    ),
    Figure::extra(
        "ch12-furnace.png",
        "A glass ball inside a furnace: it vanishes",
        STAGE,
        "--furnace",
        false,
    ),
    Figure::extra(
        "mistakes/ch12-swapped-indices.png",
        "Fresnel with the indices swapped",
        STAGE,
        "--mistake swapped-indices",
        false,
    ),
    Figure::extra(
        "mistakes/ch12-both-unweighted.png",
        "Both rays followed at glass, each with the whole weight, in the furnace",
        STAGE,
        "--furnace --samples 4 --mistake both-unweighted",
        false,
    ),
];

/// Chapter 12's causes: Fresnel glass.
pub const FRESNEL: Causes = Causes {
    brighter: "glass that makes light: a path follows one of the two rays, the reflected one with probability R, its weight unchanged, not both with the whole weight",
    darker: "glass that loses light: a path that stops at glass, or a weight multiplied by R or 1 - R as well as the ray drawn with that probability",
    drift: "the glass shows the coloured walls where it should not: it reflects where it should refract, or the other way",
    noisier: "the glass reflects in other proportions: R from the Fresnel equations with eta = n1 / n2 (1 / ior arriving from outside), the reflected ray when the random number is below R",
    places: "the glass reflects where it should refract, or the other way: swapped indices (a mirror ring at the rim), or the choice of reflect and refract inverted",
};
