//! Which side of the triangle a ray leaving it goes to.

use crate::Hit;
use common::DVec3;

// ANCHOR: leaves
/// Whether `direction`, leaving the surface at `hit`, goes out to the side of the
/// triangle's plane it should: back towards where the ray came from (`back`, for
/// a bounce or a reflection), or through the surface (a refraction). The smooth
/// normal leans away from the plane, so a direction drawn about it, or reflected
/// or refracted by it, can point through the plane on the wrong side; such a ray
/// would meet the triangle it leaves at once, at `t = epsilon / |<d, N_g>|`, and
/// scatter twice at one point. It carries no light: the path ends there. For a
/// sphere the two normals are one, and every direction the earlier chapters draw
/// passes.
pub fn leaves(hit: &Hit, direction: DVec3, back: bool) -> bool {
    let across = direction.dot(hit.geometric_normal); // > 0: the ray's own side
    if back { across > 0.0 } else { across < 0.0 }
}
// ANCHOR_END: leaves
