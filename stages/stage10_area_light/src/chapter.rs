//! Chapter 10's row of the course: its title and page, the functions a learner
//! writes and how `cargo learn check` checks them, and the chapter's figures. The
//! course's one list of chapters (`figures::stages::STAGES`) points here.

use common::course::{
    Called, Causes, Chapter, Check, Figure, Sampled, Variant, function,
};

/// Chapter 10, "A spherical lamp", as the book, the figures and `cargo learn` see it.
pub const CHAPTER: Chapter = Chapter {
    number: 10,
    title: "A spherical lamp",
    stage: STAGE,
    page: "chapter10-area-light.md",
    functions: &[
        function(
            "stages/stage10_area_light/src/lamp.rs",
            "Lamp::of",
            "A glowing ball",
        ),
        function(
            "stages/stage10_area_light/src/lamp.rs",
            "Lamp::met_first",
            "A glowing ball",
        ),
        function(
            "stages/stage10_area_light/src/cone.rs",
            "Cone::towards",
            "Drawing a direction in the cone",
        ),
        function(
            "stages/stage10_area_light/src/cone.rs",
            "Cone::solid_angle",
            "Drawing a direction in the cone",
        ),
        function(
            "stages/stage10_area_light/src/cone.rs",
            "Cone::sample",
            "Drawing a direction in the cone",
        ),
        function(
            "stages/stage10_area_light/src/direct.rs",
            "direct_from_lamp",
            "Drawing a direction in the cone",
        ),
        function(
            "stages/stage10_area_light/src/path.rs",
            "radiance",
            "Counting the lamp once",
        ),
        function(
            "stages/stage10_area_light/src/lib.rs",
            "Stage10::mean_radiance",
            "Counting the lamp once",
        ),
        function(
            "stages/stage10_area_light/src/lib.rs",
            "Stage10::mean_of",
            "Counting the lamp once",
        ),
        function(
            "stages/stage10_area_light/src/scene.rs",
            "scene",
            "Counting the lamp once",
        ),
        function(
            "stages/stage10_area_light/src/chance.rs",
            "radiance_by_chance",
            "The figures",
        ),
    ],
    by_what_they_do: &[
        "direct_from_lamp",
        "radiance",
        "Stage10::mean_radiance",
        "Stage10::mean_of",
        "radiance_by_chance",
    ],
    checks: &[
        Check::Functions(Called {
            name: "the chapter's deterministic functions against the book's, 2000 lamps and points",
            functions: &[
                (
                    "Lamp::of",
                    "None for a point light (radius 0); else a black ball at the light's position and radius, its radiance P / (4 pi^2 r^2)",
                ),
                (
                    "Lamp::met_first",
                    "whether the ray meets the lamp's ball (intersect) before the surface at `surface`, or at all when there is none",
                ),
                (
                    "Cone::towards",
                    "None from inside the lamp; else the unit axis to its centre, the distance, the radius and 1 - cos theta_max computed as sin^2 / (1 + cos), sin^2 = r^2 / d^2",
                ),
                ("Cone::solid_angle", "2 pi (1 - cos theta_max)"),
                (
                    "scene",
                    "chapter 9's scene with the light a lamp of radius LAMP_RADIUS",
                ),
            ],
            count: 2000,
            reference: crate::function_check::cases,
        }),
        Check::Sampler(Sampled {
            name: "Cone::sample against the book's, 100 000 directions from each of 3 points",
            function: "Cone::sample",
            draws: 100_000,
            reference: crate::sampler_check::counts,
            place: common::histogram::cone_place,
            causes: "directions must spread evenly over the cone's solid angle: 1 - cos(theta) uniform between 0 and 1 - cos(theta_max), not theta itself, and the angle around the axis 2 pi u2",
        }),
        Check::Converged {
            name: "the chapter's figure: soft shadows, the lamp counted once",
            arguments: "",
            variant: None,
            causes: &LAMP,
        },
        Check::Converged {
            name: "the lamp found by chance (--by-chance)",
            arguments: "--by-chance",
            variant: None,
            causes: &LAMP,
        },
        Check::Converged {
            name: "a lamp of radius 1e-7, direct light only (--lamp-radius 1e-7, no bounce)",
            arguments: "--lamp-radius 1e-7",
            variant: Some(Variant {
                bounces: Some(0),
                close_up: None,
            }),
            causes: &LAMP,
        },
    ],
    figures: FIGURES,
    behind: &[],
};

/// The crate that renders the chapter's figures: this one.
const STAGE: &str = env!("CARGO_PKG_NAME");

/// The chapter's figures, in the book's order: the file in `book/src/figures/`, the
/// report's number for the report's figures, the caption, the arguments after
/// `cargo run --release -p stage10_area_light --`, and whether it is quick to render.
const FIGURES: &[Figure] = &[
    Figure::extra(
        "ch10-area-light.png",
        "A spherical lamp: soft shadows",
        STAGE,
        "",
        false,
    ),
    Figure::extra(
        "ch10-by-chance.png",
        "The lamp's light found only by chance, without shadow rays",
        STAGE,
        "--by-chance",
        false,
    ),
    Figure::extra(
        "ch10-tiny-lamp.png",
        "A lamp of radius 1e-7: the point light again",
        STAGE,
        "--lamp-radius 1e-7",
        false,
    ),
    Figure::extra(
        "ch10-shadows-point.png",
        "A point light behind three diffuse spheres: hard shadows in front of them",
        STAGE,
        "--scene stages/stage10_area_light/scenes/point-behind.json",
        false,
    ),
    Figure::extra(
        "ch10-shadows-lamp.png",
        "A lamp of radius 4 at the same place: soft shadows",
        STAGE,
        "--scene stages/stage10_area_light/scenes/lamp-behind.json",
        false,
    ),
    Figure::extra(
        "mistakes/ch10-counted-twice.png",
        "The lamp counted twice",
        STAGE,
        "--mistake counted-twice",
        false,
    ),
    Figure::extra(
        "mistakes/ch10-one-minus-cos.png",
        "1 - cos(theta_max) for a lamp of radius 1e-7",
        STAGE,
        "--lamp-radius 1e-7 --mistake one-minus-cos",
        false,
    ),
];

/// Chapter 10's causes: the lamp, its cone and counting it once.
pub const LAMP: Causes = Causes {
    brighter: "the lamp counted twice: a diffuse bounce that meets it adds its radiance, although the shadow ray at that bounce counted it already (lamp_counts false after a diffuse hit); or the cone's solid angle too large, 2 pi (1 - cos theta_max) being its size",
    darker: "the lamp's light lost: its radiance P / (4 pi^2 r^2), the estimate (albedo / pi) L cos * solid_angle (multiplied by the cone's size, not divided), a lamp seen by the camera, a mirror or glass not counted, or 1 - cos theta_max computed as written, which a small lamp far away rounds to 0",
    drift: "the lamp's light is white, and the surfaces colour it by their albedo: (albedo / pi) L cos * solid_angle",
    noisier: "the directions are not spread evenly over the cone: cos theta uniform between cos theta_max and 1, the angle around the axis uniform",
    places: "shadows in other places: the shadow ray stops only at what lies before the lamp's surface (blocker.t < distance), from P + epsilon N",
};
