//! Chapter 11's row of the course: its title and page, the functions a learner
//! writes and how `cargo learn check` checks them, and the chapter's figures. The
//! course's one list of chapters (`figures::stages::STAGES`) points here.

use common::course::{
    Called, Causes, Chapter, Check, Figure, Sampled, Variant, function,
};

/// Chapter 11, "Depth of field", as the book, the figures and `cargo learn` see it.
pub const CHAPTER: Chapter = Chapter {
    number: 11,
    title: "Depth of field",
    stage: STAGE,
    page: "chapter11-depth-of-field.md",
    functions: &[
        function(
            "stages/stage11_depth_of_field/src/lens.rs",
            "disc_point",
            "A thin lens",
        ),
        function(
            "stages/stage11_depth_of_field/src/lens.rs",
            "through_lens",
            "A thin lens",
        ),
        function(
            "stages/stage11_depth_of_field/src/lib.rs",
            "Stage11::mean_radiance",
            "A pixel",
        ),
        function(
            "stages/stage11_depth_of_field/src/lib.rs",
            "Stage11::mean_of",
            "A pixel",
        ),
        function(
            "stages/stage11_depth_of_field/src/scene.rs",
            "scene",
            "A pixel",
        ),
    ],
    by_what_they_do: &[
        "through_lens",
        "Stage11::mean_radiance",
        "Stage11::mean_of",
    ],
    checks: &[
        Check::Functions(Called {
            name: "the chapter's scene against the book's",
            functions: &[(
                "scene",
                "chapter 10's scene through a lens: the camera's aperture_radius APERTURE_RADIUS and focus_distance FOCUS_DISTANCE",
            )],
            count: 2000,
            reference: crate::function_check::cases,
        }),
        Check::Sampler(Sampled {
            name: "disc_point against the book's, 100 000 points of the lens",
            function: "disc_point",
            draws: 100_000,
            reference: crate::sampler_check::counts,
            place: common::histogram::grid_place,
            causes: "points must spread evenly over the disc: a distance of sqrt(u1) from the centre (the area within s grows as s^2) and a uniform angle",
        }),
        Check::Converged {
            name: "the chapter's figure: the lens",
            arguments: "",
            variant: None,
            causes: &LENS,
        },
        Check::Converged {
            name: "a wide lens, direct light only (--aperture 6 --filter centre, no bounce)",
            arguments: "--aperture 6 --filter centre",
            variant: Some(Variant {
                bounces: Some(0),
                close_up: None,
            }),
            causes: &LENS,
        },
    ],
    figures: FIGURES,
    behind: &[],
};

/// The crate that renders the chapter's figures: this one.
const STAGE: &str = env!("CARGO_PKG_NAME");

/// The chapter's figures, in the book's order: the file in `book/src/figures/`, the
/// report's number for the report's figures, the caption, the arguments after
/// `cargo run --release -p stage11_depth_of_field --`, and whether it is quick to render.
const FIGURES: &[Figure] = &[
    Figure::extra(
        "ch11-depth-of-field.png",
        "A thin lens focused on the spheres",
        STAGE,
        "",
        false,
    ),
    Figure::extra(
        "ch11-focus-far.png",
        "The same lens focused on the back wall",
        STAGE,
        "--focus 115",
        false,
    ),
    Figure::extra(
        "ch11-small-aperture.png",
        "A lens of radius 0.25",
        STAGE,
        "--aperture 0.25",
        false,
    ),
    Figure::extra(
        "mistakes/ch11-pinhole-direction.png",
        "Rays from the lens in the pinhole's direction",
        STAGE,
        "--mistake pinhole-direction",
        false,
    ),
    Figure::extra(
        "mistakes/ch11-unscaled-lens.png",
        "A lens of radius 0.25 drawn as one of radius 1",
        STAGE,
        "--aperture 0.25 --mistake unscaled-lens",
        false,
    ),
];

/// Chapter 11's causes: the lens.
pub const LENS: Causes = Causes {
    brighter: "more of the scene's bright parts blurred into view than the lens sees: is every ray aimed at the focus point, e + t focus / depth, from its point of the lens?",
    darker: "less blur than the lens gives, or light lost: the lens point is the unit disc's point scaled by the aperture radius, along the camera's right and up",
    drift: "the coloured walls blurred into the view or out of it: is the lens the scene's, its rays aimed at the plane in focus?",
    noisier: "the lens is not the scene's: its point not scaled by the aperture, rays that keep the pinhole's direction (aimed at infinity), or points crowded at the lens's centre (the distance is sqrt(u1))",
    places: "the blur is not the lens's where the picture shows: what lies on the plane in focus must be sharp, the rest spread over the circle of confusion",
};
