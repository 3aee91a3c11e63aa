//! Chapter 14's row of the course: its title and page, the functions a learner
//! writes and how `cargo learn check` checks them, and the chapter's figures. The
//! course's one list of chapters (`figures::stages::STAGES`) points here.

use common::course::{Called, Chapter, Check, Figure, Variant, function};

/// Chapter 14, "A bounding volume hierarchy", as the book, the figures and `cargo learn` see it.
pub const CHAPTER: Chapter = Chapter {
    number: 14,
    title: "A bounding volume hierarchy",
    stage: STAGE,
    page: "chapter14-bvh.md",
    functions: &[
        function(
            "stages/stage14_bvh/src/aabb.rs",
            "inverse",
            "Boxes inside boxes",
        ),
        function(
            "stages/stage14_bvh/src/aabb.rs",
            "Aabb::entry",
            "Boxes inside boxes",
        ),
        function(
            "stages/stage14_bvh/src/bvh.rs",
            "split",
            "Building the tree",
        ),
        function(
            "stages/stage14_bvh/src/bvh.rs",
            "Bvh::build_with",
            "Building the tree",
        ),
        function(
            "stages/stage14_bvh/src/bvh.rs",
            "Bvh::grow",
            "Building the tree",
        ),
        function(
            "stages/stage14_bvh/src/lib.rs",
            "Stage14::with_bvhs",
            "Building the tree",
        ),
        function(
            "stages/stage14_bvh/src/bvh.rs",
            "Bvh::closest",
            "Walking the tree",
        ),
        function(
            "stages/stage14_bvh/src/bvh.rs",
            "Bvh::any_closer",
            "Walking the tree",
        ),
        function(
            "stages/stage13_meshes/src/mesh.rs",
            "Mesh::closest",
            "Walking the tree",
        ),
        function(
            "stages/stage13_meshes/src/mesh.rs",
            "Mesh::any_closer",
            "Walking the tree",
        ),
    ],
    by_what_they_do: &[
        "split",
        "Bvh::build_with",
        "Bvh::grow",
        "Stage14::with_bvhs",
        "Bvh::closest",
        "Bvh::any_closer",
        "Mesh::closest",
        "Mesh::any_closer",
    ],
    checks: &[
        Check::Functions(Called {
            name: "the chapter's box functions against the book's, 2000 cases",
            functions: &[
                (
                    "inverse",
                    "1 / d on each axis, clamped to +-f64::MAX so that a zero component gives a huge number, not an infinity",
                ),
                (
                    "Aabb::entry",
                    "the slab test: t0 = (min - o) / d, t1 = (max - o) / d, near = the largest of the smaller ones and 0, far = the smallest of the larger ones and t_max; a hit when near <= far",
                ),
            ],
            count: 2000,
            reference: crate::function_check::cases,
        }),
        Check::Tree {
            name: "the bunny's tree against every triangle, 2000 random rays",
            arguments: "",
            rays: 2000,
        },
        Check::Tree {
            name: "a fine teapot's tree against every triangle, 1000 random rays (--model teapot --detail 16)",
            arguments: "--model teapot --detail 16",
            rays: 1000,
        },
        Check::Exact {
            name: "the bunny through its tree, lit by a point light through a pinhole, no bounce (--lamp-radius 0 --aperture 0 --filter centre)",
            arguments: "--lamp-radius 0 --aperture 0 --filter centre",
            variant: Some(Variant {
                bounces: Some(0),
                close_up: None,
            }),
        },
        Check::Exact {
            name: "a fine teapot through its tree, no bounce (--model teapot --detail 16 --lamp-radius 0 --aperture 0 --filter centre)",
            arguments: "--model teapot --detail 16 --lamp-radius 0 --aperture 0 --filter centre",
            variant: Some(Variant {
                bounces: Some(0),
                close_up: None,
            }),
        },
    ],
    figures: FIGURES,
    behind: &[
        "fast/behind_spheres.rs",
        "fast/light_path.rs",
        "fast/mod.rs",
        "fast/queries.rs",
    ],
};

/// The crate that renders the chapter's figures: this one.
const STAGE: &str = env!("CARGO_PKG_NAME");

/// The chapter's figures, in the book's order: the file in `book/src/figures/`, the
/// report's number for the report's figures, the caption, the arguments after
/// `cargo run --release -p stage14_bvh --`, and whether it is quick to render.
const FIGURES: &[Figure] = &[
    Figure::extra(
        "ch14-bunny.png",
        "The Stanford bunny in the room, through its BVH",
        STAGE,
        "",
        false,
    ),
    Figure::extra(
        "ch14-fine-teapot.png",
        "The teapot cut into 260 000 triangles, through its BVH",
        STAGE,
        "--model teapot --detail 64",
        false,
    ),
    Figure::extra(
        "mistakes/ch14-centre-boxes.png",
        "A BVH whose boxes hold only the triangles' centres",
        STAGE,
        "--mistake centre-boxes",
        false,
    ),
];
