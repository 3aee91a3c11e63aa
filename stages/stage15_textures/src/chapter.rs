//! Chapter 15's row of the course: its title and page, the functions a learner
//! writes and how `cargo learn check` checks them, and the chapter's figures. The
//! course's one list of chapters (`figures::stages::STAGES`) points here.

use common::course::{Called, Causes, Chapter, Check, Figure, Variant, function};

/// Chapter 15, "Textures", as the book, the figures and `cargo learn` see it.
pub const CHAPTER: Chapter = Chapter {
    number: 15,
    title: "Textures",
    stage: STAGE,
    page: "chapter15-textures.md",
    functions: &[
        function(
            "stages/stage15_textures/src/uv.rs",
            "sphere_uv",
            "Texture coordinates",
        ),
        function(
            "stages/stage15_textures/src/uv.rs",
            "uv",
            "Texture coordinates",
        ),
        function(
            "stages/stage15_textures/src/texture.rs",
            "Texture::albedo",
            "Two textures",
        ),
        function(
            "stages/stage15_textures/src/picture.rs",
            "Picture::bilinear",
            "Two textures",
        ),
        function(
            "stages/stage15_textures/src/picture.rs",
            "Picture::decode",
            "A picture's values are not albedos",
        ),
        function(
            "stages/stage15_textures/src/path.rs",
            "path",
            "The textured surface",
        ),
    ],
    by_what_they_do: &["path"],
    checks: &[
        Check::Functions(Called {
            name: "the chapter's deterministic functions against the book's, 2000 cases",
            functions: &[
                (
                    "sphere_uv",
                    "u = 0.5 + atan2(n.x, n.z) / (2 pi), v = 1 - acos(n.y) / pi, n the unit normal",
                ),
                (
                    "uv",
                    "a sphere's hit: sphere_uv of its point; a triangle's: its corners' uvs blended by (1 - b1 - b2, b1, b2)",
                ),
                (
                    "Texture::albedo",
                    "a checker: even where floor(u squares_u) + floor(v squares_v) is even; a picture: bilinear at (u width, (1 - v) height)",
                ),
                (
                    "Picture::bilinear",
                    "the four texels around (x - 0.5, y - 0.5) blended by how far past their centres, columns wrapping, rows stopping at the edges",
                ),
                (
                    "Picture::decode",
                    "the PNG's 8-bit channels c as (c / 255)^2.2, rows from the top; an error for what is not a PNG",
                ),
            ],
            count: 2000,
            reference: crate::function_check::cases,
        }),
        Check::Exact {
            name: "the test card on the centre sphere, lit by a point light through a pinhole, no bounce (--lamp-radius 0 --aperture 0 --filter centre)",
            arguments: "--lamp-radius 0 --aperture 0 --filter centre",
            variant: Some(Variant {
                bounces: Some(0),
                close_up: None,
            }),
        },
        Check::Exact {
            name: "a checker on the teapot, no bounce (--model teapot --detail 16 --texture checker --lamp-radius 0 --aperture 0 --filter centre)",
            arguments: "--model teapot --detail 16 --texture checker --lamp-radius 0 --aperture 0 --filter centre",
            variant: Some(Variant {
                bounces: Some(0),
                close_up: None,
            }),
        },
        Check::Converged {
            name: "the chapter's figure: the test card in the room's light",
            arguments: "",
            variant: None,
            causes: &TEXTURES,
        },
    ],
    figures: FIGURES,
    behind: &["fast.rs"],
};

/// The crate that renders the chapter's figures: this one.
const STAGE: &str = env!("CARGO_PKG_NAME");

/// The chapter's figures, in the book's order: the file in `book/src/figures/`, the
/// report's number for the report's figures, the caption, the arguments after
/// `cargo run --release -p stage15_textures --`, and whether it is quick to render.
const FIGURES: &[Figure] = &[
    Figure::extra(
        "ch15-test-card.png",
        "The centre sphere wearing the test card",
        STAGE,
        "",
        false,
    ),
    Figure::extra(
        "ch15-checker-teapot.png",
        "The teapot wearing a checker, 4 x 4 squares on each patch",
        STAGE,
        "--model teapot --detail 16 --texture checker",
        false,
    ),
    Figure::extra(
        "mistakes/ch15-upside-down.png",
        "The picture's rows read from the top",
        STAGE,
        "--mistake upside-down",
        false,
    ),
    Figure::extra(
        "mistakes/ch15-not-decoded.png",
        "The picture's values used without decoding",
        STAGE,
        "--mistake not-decoded",
        false,
    ),
];

/// Chapter 15's causes: a textured surface in the chapter's loop.
pub const TEXTURES: Causes = Causes {
    brighter: "the textured surface reflects more than its texture says: its albedo is the texture's at the hit, and the weight is multiplied by it once at a bounce, as by a diffuse albedo",
    darker: "the textured surface reflects less than its texture says: is it shaded as diffuse, with direct light and a bounce, the weight multiplied by the texture's albedo?",
    drift: "the texture's colours are not the ones that reach the image: the albedo looked up at the hit's (u, v), the same for the direct light and the bounce",
    noisier: "the paths are not chapter 13's: a textured surface is diffuse, its bounce drawn about the smooth normal, as chapter 13's loop does",
    places: "the texture is not where the picture shows: the hit's coordinates (uv) on the sphere it hit, and the picture looked up at them",
};
