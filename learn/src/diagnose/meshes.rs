//! Chapters 13 to 15: differences that lie on the meshes alone, or on the textured
//! surfaces alone, and a mesh that is not where it should be.

use super::Evidence;

/// The share of the differing pixels that must lie on the meshes (or on the textured
/// surfaces) for the difference to be theirs.
const ALMOST_ALL: f64 = 0.95;

/// The chapters of meshes, of their trees, and of textures.
const MESHES: u32 = 13;
const TREES: u32 = 14;
const TEXTURES: u32 = 15;

/// When (almost) every pixel that differs is on a textured surface, or on a mesh: the
/// texture's look-up, or the mesh's shading normal.
pub(super) fn only_on(e: &Evidence) -> Option<String> {
    let (width, _) = e.reference.dimensions();
    let differing: Vec<usize> = e
        .comparison
        .mask
        .iter()
        .enumerate()
        .filter(|&(_, &d)| d)
        .map(|(p, _)| e.surfaces.at(p as u32 % width, p as u32 / width))
        .collect();
    let share = |on: &dyn Fn(usize) -> bool| {
        let count = differing.iter().filter(|&&s| on(s)).count();
        count as f64 / differing.len().max(1) as f64
    };
    if differing.is_empty() {
        return None;
    }
    if e.chapter >= TEXTURES && share(&|s| e.surfaces.is_textured(s)) >= ALMOST_ALL
    {
        return Some(
            "only the textured surface differs: its texture is looked up wrong. The sphere's \
             (u, v) is its longitude and latitude (u = 1/2 + atan2(n_x, n_z) / 2 pi, v = 1 - \
             acos(n_y) / pi), a triangle's its corners' blended by the barycentric weights; a \
             picture's texel is in column u width and row (1 - v) height (v runs up, rows run \
             down), blended bilinearly between texel centres; its values decoded to albedo, \
             (c / 255)^2.2"
                .to_string(),
        );
    }
    let on_meshes = share(&|s| e.surfaces.is_mesh(s)) >= ALMOST_ALL;
    if e.chapter == TREES && on_meshes {
        return Some(
            "only the mesh differs: the tree finds other hits than testing every \
             triangle does. A box holds every corner of its triangles (padded); a ray \
             is in a box from the latest of its three slab entries to the earliest \
             exit, with 1 / d for each component of its direction (the largest finite \
             number for 0); every box it enters before the nearest hit so far is \
             visited, the far child too; and of two hits at the same distance the \
             lower triangle number wins"
                .to_string(),
        );
    }
    if e.chapter >= MESHES && on_meshes {
        return Some(
            "only the mesh differs: it is shaded with another normal. A hit on a triangle is \
             shaded with the vertices' normals blended by the barycentric weights \
             (1 - b1 - b2, b1, b2) and made unit length again (normal_at), turned to the side \
             the ray came from (on_triangle); a model without normals gives each vertex the \
             sum of its triangles' area normals, made unit (smooth_normals)"
                .to_string(),
        );
    }
    None
}

/// With meshes in the scene, shadows and surfaces in other places may be a mesh in another
/// place: a triangle hit where it is not, or missed where it is.
pub(super) fn moved(e: &Evidence) -> Option<String> {
    let any_mesh = (0..e.surfaces.count()).any(|s| e.surfaces.is_mesh(s));
    (e.chapter >= MESHES && any_mesh).then(|| {
        "or, with a mesh in the scene, triangles where there are none or none where there \
         are: a point is inside a triangle when b1 >= 0, b2 >= 0 and b1 + b2 <= 1, at t > 0; \
         the closest of every triangle wins, after the spheres; and from chapter 14 on, a box \
         of the tree holds every corner of its triangles, a ray is in it from the latest of \
         its slab entries to the earliest exit (with 1 / d), and a ray that enters it before \
         the nearest hit so far visits it"
            .to_string()
    })
}
