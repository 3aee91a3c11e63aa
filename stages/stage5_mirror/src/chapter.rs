//! Chapter 5's row of the course: its title and page, the functions a learner
//! writes and how `cargo learn check` checks them, and the chapter's figures. The
//! course's one list of chapters (`figures::stages::STAGES`) points here.

use common::course::{Called, Chapter, Check, Figure, function};

/// Chapter 5, "A mirror", as the book, the figures and `cargo learn` see it.
pub const CHAPTER: Chapter = Chapter {
    number: 5,
    title: "A mirror",
    stage: STAGE,
    page: "chapter5-mirror.md",
    functions: &[
        function(
            "stages/stage5_mirror/src/reflect.rs",
            "reflect",
            "Chapter 5: A mirror",
        ),
        function(
            "stages/stage5_mirror/src/shading.rs",
            "radiance",
            "Chapter 5: A mirror",
        ),
    ],
    by_what_they_do: &[],
    checks: &[
        Check::Functions(Called {
            name: "the chapter's functions against the book's, 2000 cases each",
            functions: &[
                ("reflect", "r = i - 2 <i, N> N"),
                (
                    "radiance",
                    "a mirror sends on what its reflected ray (from P + epsilon N) brings, while bounces are left, black after; a diffuse surface is lit directly",
                ),
            ],
            count: 2000,
            reference: crate::function_check::cases,
        }),
        Check::Figure("fig06-mirror.png"),
    ],
    figures: FIGURES,
    behind: &[],
};

/// The crate that renders the chapter's figures: this one.
const STAGE: &str = env!("CARGO_PKG_NAME");

/// The chapter's figures, in the book's order: the file in `book/src/figures/`, the
/// report's number for the report's figures, the caption, the arguments after
/// `cargo run --release -p stage5_mirror --`, and whether it is quick to render.
const FIGURES: &[Figure] = &[
    Figure::report("fig06-mirror.png", 6, "Specular surface", STAGE, "", true),
    Figure::extra(
        "mistakes/ch5-mirror-no-offset.png",
        "The reflected ray without the offset",
        STAGE,
        "--mistake mirror-no-offset",
        true,
    ),
];
