//! Chapter 7's row of the course: its title and page, the functions a learner
//! writes and how `cargo learn check` checks them, and the chapter's figures. The
//! course's one list of chapters (`figures::stages::STAGES`) points here.

use common::course::{Called, Chapter, Check, Figure, function};

/// Chapter 7, "Gamma", as the book, the figures and `cargo learn` see it.
pub const CHAPTER: Chapter = Chapter {
    number: 7,
    title: "Gamma",
    stage: STAGE,
    page: "chapter7-gamma.md",
    functions: &[function(
        "stages/stage7_gamma/src/channel.rs",
        "channel",
        "Chapter 7: Gamma",
    )],
    by_what_they_do: &[],
    checks: &[
        Check::Functions(Called {
            name: "channel against the book's, 2000 values and the ends, with and without gamma",
            functions: &[(
                "channel",
                "clamp to [0, 1] (NaN to 0), raise to 1 / gamma, times 255, rounded to the nearest",
            )],
            count: 2000,
            reference: crate::function_check::cases,
        }),
        Check::Figure("ch7-gamma-alone.png"),
        Check::Figure("fig08-gamma.png"),
    ],
    figures: FIGURES,
    behind: &[],
};

/// The crate that renders the chapter's figures: this one.
const STAGE: &str = env!("CARGO_PKG_NAME");

/// The chapter's figures, in the book's order: the file in `book/src/figures/`, the
/// report's number for the report's figures, the caption, the arguments after
/// `cargo run --release -p stage7_gamma --`, and whether it is quick to render.
const FIGURES: &[Figure] = &[
    Figure::extra(
        "ch7-gamma-alone.png",
        "Gamma correction alone, with chapter 6's light",
        STAGE,
        "--power 5e4",
        true,
    ),
    Figure::report(
        "fig08-gamma.png",
        8,
        "Transparent surface with gamma correction",
        STAGE,
        "",
        true,
    ),
    Figure::extra(
        "mistakes/ch7-gamma-twice.png",
        "Gamma encoding applied twice",
        STAGE,
        "--mistake gamma-twice",
        true,
    ),
];
