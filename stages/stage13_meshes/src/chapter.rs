//! Chapter 13's row of the course: its title and page, the functions a learner
//! writes and how `cargo learn check` checks them, and the chapter's figures. The
//! course's one list of chapters (`figures::stages::STAGES`) points here.

use common::course::{Called, Causes, Chapter, Check, Figure, Variant, function};

/// Chapter 13, "Triangle meshes", as the book, the figures and `cargo learn` see it.
pub const CHAPTER: Chapter = Chapter {
    number: 13,
    title: "Triangle meshes",
    stage: STAGE,
    page: "chapter13-meshes.md",
    functions: &[
        function(
            "stages/stage13_meshes/src/obj.rs",
            "read",
            "A mesh, and where it comes from",
        ),
        function(
            "stages/stage13_meshes/src/triangle.rs",
            "intersect",
            "Where a ray meets a triangle",
        ),
        function(
            "stages/stage13_meshes/src/triangle_mesh.rs",
            "TriangleMesh::closest",
            "Every triangle, after the spheres",
        ),
        function(
            "stages/stage13_meshes/src/meshes.rs",
            "Scene::closer_mesh_hit",
            "Every triangle, after the spheres",
        ),
        function(
            "stages/stage13_meshes/src/triangle_mesh.rs",
            "TriangleMesh::normal_at",
            "Smooth normals",
        ),
        function(
            "stages/stage13_meshes/src/teapot.rs",
            "patch_point",
            "Smooth normals",
        ),
        function(
            "stages/stage13_meshes/src/teapot.rs",
            "tessellate",
            "Smooth normals",
        ),
        function(
            "stages/stage13_meshes/src/triangle_mesh.rs",
            "smooth_normals",
            "Smooth normals",
        ),
        function(
            "stages/stage13_meshes/src/hit.rs",
            "Hit::on_triangle",
            "Smooth normals",
        ),
        function(
            "stages/stage13_meshes/src/light.rs",
            "above",
            "Leaving the surface along the geometric normal",
        ),
        function(
            "stages/stage13_meshes/src/side.rs",
            "leaves",
            "A ray through the plane carries no light",
        ),
        function(
            "stages/stage13_meshes/src/path.rs",
            "path",
            "A ray through the plane carries no light",
        ),
    ],
    by_what_they_do: &["path"],
    checks: &[
        Check::Functions(Called {
            name: "the chapter's deterministic functions against the book's, 2000 cases",
            functions: &[
                (
                    "read",
                    "each face a fan of triangles from its first corner, indices from 1 (negative ones from the end), normals made unit, an error for a bad line",
                ),
                (
                    "intersect",
                    "Moller-Trumbore: b1 and b2 by Cramer's rule, the point inside when b1 >= 0, b2 >= 0, b1 + b2 <= 1, and t > 0",
                ),
                (
                    "TriangleMesh::closest",
                    "every triangle tested, the nearest closer than t_max kept, the first on a tie",
                ),
                (
                    "Scene::closer_mesh_hit",
                    "a triangle of a mesh if one is strictly closer than the spheres' hit, that hit otherwise",
                ),
                (
                    "TriangleMesh::normal_at",
                    "(1 - b1 - b2) n0 + b1 n1 + b2 n2, made unit",
                ),
                (
                    "patch_point",
                    "the Bernstein polynomials of u and v weigh the 16 control points, their derivatives give dP/du and dP/dv",
                ),
                (
                    "tessellate",
                    "each patch cut into steps x steps squares of two triangles facing outwards, triangles of no area left out, its vertices at patch_point with their (u, v), their normals dP/du x dP/dv made unit",
                ),
                (
                    "smooth_normals",
                    "each vertex gets the sum of its triangles' area normals (e1 x e2), made unit",
                ),
                (
                    "Hit::on_triangle",
                    "the smooth normal from normal_at and the plane's, both turned to face the ray, outside on the side the vertices' normals face",
                ),
                (
                    "above",
                    "P + epsilon times the geometric normal (the plane's), not the smooth one",
                ),
                (
                    "leaves",
                    "a bounce leaves to the side the ray came from (<d, geometric normal> > 0), a refraction to the other",
                ),
            ],
            count: 2000,
            reference: crate::function_check::cases,
        }),
        Check::Exact {
            name: "the teapot, lit by a point light through a pinhole, no bounce (--lamp-radius 0 --aperture 0 --filter centre)",
            arguments: "--lamp-radius 0 --aperture 0 --filter centre",
            variant: Some(Variant {
                bounces: Some(0),
                close_up: None,
            }),
        },
        Check::Exact {
            name: "the bunny, its normals computed, no bounce (--model bunny --lamp-radius 0 --aperture 0 --filter centre)",
            arguments: "--model bunny --lamp-radius 0 --aperture 0 --filter centre",
            variant: Some(Variant {
                bounces: Some(0),
                close_up: None,
            }),
        },
        Check::Converged {
            name: "the chapter's loop: a ball of 20 triangles in the room (--model icosphere --detail 0)",
            arguments: "--model icosphere --detail 0",
            variant: None,
            causes: &MESHES,
        },
    ],
    figures: FIGURES,
    behind: &[],
};

/// The crate that renders the chapter's figures: this one.
const STAGE: &str = env!("CARGO_PKG_NAME");

/// The chapter's figures, in the book's order: the file in `book/src/figures/`, the
/// report's number for the report's figures, the caption, the arguments after
/// `cargo run --release -p stage13_meshes --`, and whether it is quick to render.
const FIGURES: &[Figure] = &[
    Figure::extra(
        "ch13-teapot.png",
        "The teapot in the room, 992 triangles, every one tested for every ray",
        STAGE,
        "--samples 16",
        false,
    ),
    Figure::extra(
        "ch13-smooth.png",
        "The teapot shaded with smooth normals, under a point light",
        STAGE,
        "--lamp-radius 0 --aperture 0 --samples 8",
        false,
    ),
    Figure::extra(
        "mistakes/ch13-flat-normals.png",
        "The teapot shaded with each triangle's own normal",
        STAGE,
        "--lamp-radius 0 --aperture 0 --samples 8 --mistake flat-normals",
        false,
    ),
    Figure::extra(
        "mistakes/ch13-no-offset.png",
        "The teapot with no offset: shadow acne on triangles",
        STAGE,
        "--lamp-radius 0 --aperture 0 --samples 8 --epsilon 0",
        false,
    ),
];

/// Chapter 13's causes: the chapter's loop with meshes.
pub const MESHES: Causes = Causes {
    brighter: "the chapter's loop is chapter 12's: at a diffuse bounce the weight is multiplied by the albedo once, the lamp counted once (lamp_counts false after a shadow ray), glass reflecting or refracting with the whole weight",
    darker: "light lost in the chapter's loop: a bounce that stops early, a shadow ray that starts below the surface (above(hit, epsilon) lifts it along the geometric normal), or a direction worked out with a normal that is not unit",
    drift: "a pixel's paths follow chapter 12's loop, the weight multiplied by the albedo at each diffuse bounce, once",
    noisier: "the paths are not chapter 12's: a diffuse bounce drawn about the smooth normal (cosine_direction(hit.normal, rng)), the lamp's cone and the glass's choice as chapter 12 made them",
    places: "the mesh is shaded wrong where the picture shows: directions are worked out with the smooth normal, rays leave from above(hit, epsilon)",
};
