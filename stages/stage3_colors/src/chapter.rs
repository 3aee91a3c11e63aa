//! Chapter 3's row of the course: its title and page, the functions a learner
//! writes and how `cargo learn check` checks them, and the chapter's figures. The
//! course's one list of chapters (`figures::stages::STAGES`) points here.

use common::course::{Called, Chapter, Check, Figure, function};

/// Chapter 3, "Colours", as the book, the figures and `cargo learn` see it.
pub const CHAPTER: Chapter = Chapter {
    number: 3,
    title: "Colours",
    stage: STAGE,
    page: "chapter3-colors.md",
    functions: &[
        function(
            "stages/stage3_colors/src/shading.rs",
            "radiance",
            "Chapter 3: Colours",
        ),
        function(
            "stages/stage3_colors/src/scene.rs",
            "albedo_of",
            "Chapter 3: Colours",
        ),
        function(
            "stages/stage3_colors/src/scene.rs",
            "scene",
            "Chapter 3: Colours",
        ),
    ],
    by_what_they_do: &[],
    checks: &[
        Check::Functions(Called {
            name: "the chapter's functions against the book's, 2000 rays",
            functions: &[
                (
                    "radiance",
                    "the surface's albedo / pi times the irradiance, channel by channel; black where nothing is hit",
                ),
                (
                    "albedo_of",
                    "each wall's colour by its name, and light grey (0.8) for any other name",
                ),
                (
                    "scene",
                    "chapter 2's scene with every sphere's material diffuse of albedo_of(its name), the light's power POWER",
                ),
            ],
            count: 2000,
            reference: crate::function_check::cases,
        }),
        Check::Figure("fig03-colors.png"),
    ],
    figures: FIGURES,
    behind: &[],
};

/// The crate that renders the chapter's figures: this one.
const STAGE: &str = env!("CARGO_PKG_NAME");

/// The chapter's figures, in the book's order: the file in `book/src/figures/`, the
/// report's number for the report's figures, the caption, the arguments after
/// `cargo run --release -p stage3_colors --`, and whether it is quick to render.
const FIGURES: &[Figure] = &[
    Figure::report(
        "fig03-colors.png",
        3,
        "Light with multiple spheres with different colors",
        STAGE,
        "",
        true,
    ),
    Figure::extra(
        "mistakes/ch3-albedo255.png",
        "Colours from 0 to 255",
        STAGE,
        "--mistake albedo255",
        true,
    ),
];
