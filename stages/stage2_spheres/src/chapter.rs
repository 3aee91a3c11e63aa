//! Chapter 2's row of the course: its title and page, the functions a learner
//! writes and how `cargo learn check` checks them, and the chapter's figures. The
//! course's one list of chapters (`figures::stages::STAGES`) points here.

use common::course::{Called, Chapter, Check, Figure, function};

/// Chapter 2, "Several spheres", as the book, the figures and `cargo learn` see it.
pub const CHAPTER: Chapter = Chapter {
    number: 2,
    title: "Several spheres",
    stage: STAGE,
    page: "chapter2-spheres.md",
    functions: &[
        function(
            "stages/stage2_spheres/src/closest.rs",
            "Scene::closest_hit",
            "The closest hit wins",
        ),
        function(
            "stages/stage2_spheres/src/scene.rs",
            "room",
            "Chapter 2: Several spheres",
        ),
        function(
            "stages/stage2_spheres/src/scene.rs",
            "scene",
            "Chapter 2: Several spheres",
        ),
    ],
    by_what_they_do: &[],
    checks: &[
        Check::Functions(Called {
            name: "the chapter's functions against the book's, 2000 rays",
            functions: &[
                (
                    "Scene::closest_hit",
                    "of all the spheres a ray meets (intersect gives Some(t)), the smallest t wins, the first in the list on a tie; its hit is Hit::on_sphere",
                ),
                (
                    "room",
                    "six white walls, spheres of radius 940 (990 for the floor) whose centres lie 1000 from the middle of the room",
                ),
                (
                    "scene",
                    "chapter 1's sphere and light, the room around them, the light's power POWER",
                ),
            ],
            count: 2000,
            reference: crate::function_check::cases,
        }),
        Check::Figure("fig02-spheres.png"),
    ],
    figures: FIGURES,
    behind: &[],
};

/// The crate that renders the chapter's figures: this one.
const STAGE: &str = env!("CARGO_PKG_NAME");

/// The chapter's figures, in the book's order: the file in `book/src/figures/`, the
/// report's number for the report's figures, the caption, the arguments after
/// `cargo run --release -p stage2_spheres --`, and whether it is quick to render.
const FIGURES: &[Figure] = &[
    Figure::report(
        "fig02-spheres.png",
        2,
        "Light with multiple spheres",
        STAGE,
        "",
        true,
    ),
    Figure::extra(
        "mistakes/ch2-first-hit.png",
        "The first sphere of the list, not the closest",
        STAGE,
        "--mistake first-hit",
        true,
    ),
];
