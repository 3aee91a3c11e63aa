//! Chapter 9's row of the course: its title and page, the functions a learner
//! writes and how `cargo learn check` checks them, and the chapter's figures. The
//! course's one list of chapters (`figures::stages::STAGES`) points here.

use common::course::{
    Called, Causes, Chapter, Check, Figure, Sampled, Variant, function,
};

/// Chapter 9, "Anti-aliasing", as the book, the figures and `cargo learn` see it.
pub const CHAPTER: Chapter = Chapter {
    number: 9,
    title: "Anti-aliasing",
    stage: STAGE,
    page: "chapter9-antialiasing.md",
    functions: &[
        function(
            "stages/stage9_antialiasing/src/filter.rs",
            "box_offset",
            "Drawing the points",
        ),
        function(
            "stages/stage9_antialiasing/src/filter.rs",
            "gaussian_offset",
            "Drawing the points",
        ),
        function(
            "stages/stage9_antialiasing/src/filter.rs",
            "filter_offset",
            "Drawing the points",
        ),
        function(
            "stages/stage9_antialiasing/src/camera_stream.rs",
            "camera_stream",
            "Two streams of random numbers",
        ),
        function(
            "stages/stage9_antialiasing/src/pixel.rs",
            "Paths::mean",
            "A pixel",
        ),
        function(
            "stages/stage9_antialiasing/src/pixel.rs",
            "pixel_point",
            "A pixel",
        ),
        function(
            "stages/stage9_antialiasing/src/lib.rs",
            "Stage9::mean_radiance",
            "A pixel",
        ),
        function(
            "stages/stage9_antialiasing/src/scene.rs",
            "scene",
            "A pixel",
        ),
    ],
    by_what_they_do: &[
        "filter_offset",
        "Paths::mean",
        "pixel_point",
        "Stage9::mean_radiance",
    ],
    checks: &[
        Check::Functions(Called {
            name: "the chapter's deterministic functions against the book's, 2000 cases",
            functions: &[
                (
                    "camera_stream",
                    "the camera's stream is another stream than the path's: the path's seed mixed with the CAMERA constant, PixelRng::seeded(mix(path_seed(seed, x, y, sample) ^ CAMERA))",
                ),
                (
                    "scene",
                    "chapter 8's scene with the Gaussian filter of sigma 0.5",
                ),
            ],
            count: 2000,
            reference: crate::function_check::cases,
        }),
        Check::Sampler(Sampled {
            name: "box_offset against the book's, 100 000 offsets of a box 1.5 pixels wide",
            function: "box_offset",
            draws: 100_000,
            reference: crate::sampler_check::box_counts,
            place: common::histogram::grid_place,
            causes: "a box filter's offsets spread evenly over the square of its width, centred on the pixel: (u - 0.5) times the width, each way",
        }),
        Check::Sampler(Sampled {
            name: "gaussian_offset against the book's, 100 000 offsets of a Gaussian of sigma 0.8",
            function: "gaussian_offset",
            draws: 100_000,
            reference: crate::sampler_check::gaussian_counts,
            place: common::histogram::grid_place,
            causes: "a Gaussian's offsets are sigma times a pair of standard normal numbers (Box-Muller: sqrt(-2 ln u1) times the cosine and sine of 2 pi u2)",
        }),
        Check::Converged {
            name: "the chapter's figure: paths through the Gaussian filter",
            arguments: "",
            variant: None,
            causes: &FILTER,
        },
        Check::Converged {
            name: "the Gaussian filter's points, direct light only (no bounce)",
            arguments: "",
            variant: Some(Variant {
                bounces: Some(0),
                close_up: None,
            }),
            causes: &FILTER,
        },
        Check::Converged {
            name: "the box filter's points, direct light only (--filter box, no bounce)",
            arguments: "--filter box",
            variant: Some(Variant {
                bounces: Some(0),
                close_up: None,
            }),
            causes: &FILTER,
        },
    ],
    figures: FIGURES,
    behind: &[],
};

/// The crate that renders the chapter's figures: this one.
const STAGE: &str = env!("CARGO_PKG_NAME");

/// The chapter's figures, in the book's order: the file in `book/src/figures/`, the
/// report's number for the report's figures, the caption, the arguments after
/// `cargo run --release -p stage9_antialiasing --`, and whether it is quick to render.
const FIGURES: &[Figure] = &[
    Figure::extra(
        "ch9-antialiasing.png",
        "Each path through its own point of the pixel, Gaussian filter",
        STAGE,
        "",
        false,
    ),
    Figure::extra(
        "ch9-magnified-centre.png",
        "Every path through the pixel's centre, magnified 8 times",
        STAGE,
        "--filter centre --magnify 8 --magnify-at 0.29,0.39",
        false,
    ),
    Figure::extra(
        "ch9-magnified-box.png",
        "The box filter, magnified 8 times",
        STAGE,
        "--filter box --magnify 8 --magnify-at 0.29,0.39",
        false,
    ),
    Figure::extra(
        "ch9-magnified-gaussian.png",
        "The Gaussian filter, magnified 8 times",
        STAGE,
        "--magnify 8 --magnify-at 0.29,0.39",
        false,
    ),
    Figure::extra(
        "mistakes/ch9-weighted-twice.png",
        "The filter's weight on top of its sampling",
        STAGE,
        "--mistake weighted-twice",
        false,
    ),
];

/// Chapter 9's causes: the filter and the points it draws.
pub const FILTER: Causes = Causes {
    brighter: "a pixel is the plain mean of its paths: the points are drawn with the filter's density, so no path is weighted again",
    darker: "the filter counted twice: points drawn in proportion to the filter and each path's light multiplied by its weight too (the Gaussian's mean weight is 1/2); or fewer paths summed than divided by",
    drift: "a pixel's paths follow chapter 8's path, its weight multiplied by the albedo at each diffuse bounce, once",
    noisier: "the points of the pixel are not the filter's: all at the centre (every edge a staircase), moved off the centre (an offset from 0 to 1 rather than centred on 0: the image shifts by half a pixel), or spread too narrow or too wide (the Gaussian's distance is sigma sqrt(-2 ln(1 - u1)))",
    places: "the edges are not where the filter puts them: is the offset centred on the pixel's centre, x + 0.5 + dx?",
};
