//! Chapter 1's row of the course: its title and page, the functions a learner
//! writes and how `cargo learn check` checks them, and the chapter's figures. The
//! course's one list of chapters (`figures::stages::STAGES`) points here.

use common::course::{Called, Chapter, Check, Figure, function};

/// Chapter 1, "Light", as the book, the figures and `cargo learn` see it.
pub const CHAPTER: Chapter = Chapter {
    number: 1,
    title: "Light",
    stage: STAGE,
    page: "chapter1-light.md",
    functions: &[
        function(
            "common/src/camera.rs",
            "CameraRays::through",
            "A ray through each pixel",
        ),
        function(
            "common/src/camera.rs",
            "CameraRays::through_pixel",
            "A ray through each pixel",
        ),
        function(
            "common/src/sphere.rs",
            "Sphere::intersect",
            "Where a ray meets a sphere",
        ),
        function(
            "common/src/sphere.rs",
            "Sphere::normal",
            "The normal, and the hit",
        ),
        function(
            "common/src/hit.rs",
            "Hit::on_sphere",
            "The normal, and the hit",
        ),
        function(
            "stages/stage1_light/src/shading.rs",
            "flat",
            "The normal, and the hit",
        ),
        function(
            "stages/stage1_light/src/shading.rs",
            "irradiance",
            "Light from a point",
        ),
        function(
            "stages/stage1_light/src/shading.rs",
            "radiance",
            "Light from a point",
        ),
    ],
    by_what_they_do: &[],
    checks: &[
        Check::Functions(Called {
            name: "the chapter's functions against the book's, 2000 cases each",
            functions: &[
                (
                    "CameraRays::through_pixel",
                    "the ray through the pixel's centre: through(x + 0.5, y + 0.5)",
                ),
                (
                    "CameraRays::through",
                    "the ray from the camera's position through (u, v) of the image plane: the direction (u - w/2) right + (h/2 - v) up + depth forward, made unit (rows go down)",
                ),
                (
                    "Sphere::intersect",
                    "t = -b -+ sqrt(b^2 - k) with b = <d, O - C>, k = |O - C|^2 - r^2: the nearer root if it is ahead (t > 0), else the farther (from inside), else none",
                ),
                (
                    "Sphere::normal",
                    "the unit normal (P - C) / r, pointing away from the centre",
                ),
                (
                    "Hit::on_sphere",
                    "the hit at ray.at(t), its normal the sphere's turned to face the ray, outside when the ray goes against the outward normal",
                ),
                (
                    "flat",
                    "white where the ray meets something (scene.hit), black elsewhere",
                ),
                (
                    "irradiance",
                    "I / (4 pi d^2) times max(0, <l, N>), l the unit vector to the light",
                ),
                (
                    "radiance",
                    "the irradiance at the hit divided by pi, the same in every channel; black where nothing is hit",
                ),
            ],
            count: 2000,
            reference: crate::function_check::cases,
        }),
        Check::Figure("fig00-flat.png"),
        Check::Figure("fig01-light.png"),
    ],
    figures: FIGURES,
    behind: &[],
};

/// The crate that renders the chapter's figures: this one.
const STAGE: &str = env!("CARGO_PKG_NAME");

/// The chapter's figures, in the book's order: the file in `book/src/figures/`, the
/// report's number for the report's figures, the caption, the arguments after
/// `cargo run --release -p stage1_light --`, and whether it is quick to render.
const FIGURES: &[Figure] = &[
    Figure::extra(
        "fig00-flat.png",
        "The step before lighting: a flat disc",
        STAGE,
        "--flat",
        true,
    ),
    Figure::report("fig01-light.png", 1, "Light", STAGE, "", true),
    Figure::extra(
        "mistakes/ch1-no-cosine.png",
        "Irradiance without the cosine",
        STAGE,
        "--mistake no-cosine",
        true,
    ),
    Figure::extra(
        "mistakes/ch1-no-pi.png",
        "The pixel without the BRDF's 1/pi",
        STAGE,
        "--mistake no-pi",
        true,
    ),
    Figure::extra(
        "mistakes/ch1-unnormalised-ray.png",
        "A camera ray 443 units long",
        STAGE,
        "--mistake unnormalised-ray",
        true,
    ),
];
