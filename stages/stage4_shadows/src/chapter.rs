//! Chapter 4's row of the course: its title and page, the functions a learner
//! writes and how `cargo learn check` checks them, and the chapter's figures. The
//! course's one list of chapters (`figures::stages::STAGES`) points here.

use common::course::{Called, Chapter, Check, Figure, function};

/// Chapter 4, "Shadows", as the book, the figures and `cargo learn` see it.
pub const CHAPTER: Chapter = Chapter {
    number: 4,
    title: "Shadows",
    stage: STAGE,
    page: "chapter4-shadows.md",
    functions: &[
        function(
            "stages/stage4_shadows/src/shading.rs",
            "light_visible",
            "Chapter 4: Shadows",
        ),
        function(
            "stages/stage4_shadows/src/shading.rs",
            "direct_light",
            "Chapter 4: Shadows",
        ),
        function(
            "stages/stage4_shadows/src/shading.rs",
            "radiance",
            "Chapter 4: Shadows",
        ),
    ],
    by_what_they_do: &[],
    checks: &[
        Check::Functions(Called {
            name: "the chapter's functions against the book's, 2000 rays",
            functions: &[
                (
                    "radiance",
                    "a diffuse surface's direct_light with the scene's epsilon; black where nothing is hit",
                ),
                (
                    "light_visible",
                    "a shadow ray from P + epsilon N towards the light, unit; the light is in sight unless what it meets lies before the light (blocker.t < distance)",
                ),
                (
                    "direct_light",
                    "albedo / pi times I / (4 pi d^2) <l, N>, black when the light is behind the surface or not in sight",
                ),
            ],
            count: 2000,
            reference: crate::function_check::cases,
        }),
        Check::Figure("fig05-shadows.png"),
        Check::Speckle {
            noisy: "fig04-shadow-acne.png",
            clean: "fig05-shadows.png",
        },
    ],
    figures: FIGURES,
    behind: &[],
};

/// The crate that renders the chapter's figures: this one.
const STAGE: &str = env!("CARGO_PKG_NAME");

/// The chapter's figures, in the book's order: the file in `book/src/figures/`, the
/// report's number for the report's figures, the caption, the arguments after
/// `cargo run --release -p stage4_shadows --`, and whether it is quick to render.
const FIGURES: &[Figure] = &[
    Figure::report(
        "fig04-shadow-acne.png",
        4,
        "Cast shadows (the noisy one)",
        STAGE,
        "--epsilon 0",
        true,
    ),
    Figure::report(
        "fig05-shadows.png",
        5,
        "Cast shadows without noise",
        STAGE,
        "",
        true,
    ),
    Figure::extra(
        "mistakes/ch4-reversed-shadow-ray.png",
        "The shadow ray along P - L",
        STAGE,
        "--mistake reversed-shadow-ray",
        true,
    ),
];
