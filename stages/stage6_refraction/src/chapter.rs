//! Chapter 6's row of the course: its title and page, the functions a learner
//! writes and how `cargo learn check` checks them, and the chapter's figures. The
//! course's one list of chapters (`figures::stages::STAGES`) points here.

use common::course::{Called, Chapter, Check, Figure, function};

/// Chapter 6, "Glass", as the book, the figures and `cargo learn` see it.
pub const CHAPTER: Chapter = Chapter {
    number: 6,
    title: "Glass",
    stage: STAGE,
    page: "chapter6-refraction.md",
    functions: &[
        function(
            "stages/stage6_refraction/src/refract.rs",
            "refract",
            "The refracted direction",
        ),
        function(
            "stages/stage6_refraction/src/shading.rs",
            "through_glass",
            "Total internal reflection",
        ),
        function(
            "stages/stage6_refraction/src/shading.rs",
            "radiance",
            "Total internal reflection",
        ),
    ],
    by_what_they_do: &[],
    checks: &[
        Check::Functions(Called {
            name: "refract, through_glass and radiance against the book's, 3000 cases each",
            functions: &[
                (
                    "refract",
                    "the refracted direction is eta (i - <i, n> n) - sqrt(1 - eta^2 (1 - <i, n>^2)) n, and there is none (total internal reflection) when the square root's argument is negative",
                ),
                (
                    "through_glass",
                    "the ray that leaves the glass's surface: refracted with eta = 1 / ior from outside and ior from inside, starting epsilon below the surface (P - epsilon N), or reflected, from P + epsilon N, past the critical angle",
                ),
                (
                    "radiance",
                    "glass follows the ray through_glass gives while bounces are left; a mirror reflects as in chapter 5; a diffuse surface is lit directly, with shadows",
                ),
            ],
            count: 3000,
            reference: crate::function_check::cases,
        }),
        Check::Figure("fig07-refraction.png"),
        Check::Figure("ch6-bubble.png"),
    ],
    figures: FIGURES,
    behind: &[],
};

/// The crate that renders the chapter's figures: this one.
const STAGE: &str = env!("CARGO_PKG_NAME");

/// The chapter's figures, in the book's order: the file in `book/src/figures/`, the
/// report's number for the report's figures, the caption, the arguments after
/// `cargo run --release -p stage6_refraction --`, and whether it is quick to render.
const FIGURES: &[Figure] = &[
    Figure::report(
        "fig07-refraction.png",
        7,
        "Transparent surface",
        STAGE,
        "",
        true,
    ),
    Figure::extra(
        "ch6-bubble.png",
        "An air bubble in the glass: total internal reflection",
        STAGE,
        "--bubble",
        true,
    ),
    Figure::extra(
        "mistakes/ch6-offset-wrong-side.png",
        "The refracted ray started outside the glass",
        STAGE,
        "--mistake offset-wrong-side",
        true,
    ),
    Figure::extra(
        "mistakes/ch6-no-total-reflection.png",
        "Refraction without total internal reflection: NaN, drawn magenta",
        STAGE,
        "--bubble --mistake no-total-reflection",
        true,
    ),
];
