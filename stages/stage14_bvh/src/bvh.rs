//! A bounding volume hierarchy over the triangles of a mesh (chapter 14).
//!
//! A box around the whole mesh, split into two boxes around two halves of its
//! triangles, each split again, down to boxes of a few triangles: the leaves. A ray
//! that misses a box misses everything in it, so it skips the whole branch; a ray
//! crossing the mesh tests a few dozen boxes and a handful of triangles instead of
//! all of them. The tree gives exactly the hits of [`TriangleMesh::closest`]: the
//! same triangle, the same distance, the same barycentric coordinates, since each
//! triangle is tested by the same function and ties go to the lower triangle
//! number, as in the brute-force loop.

use common::{DVec3, Ray};
use stage13_meshes::Accelerator;
use stage13_meshes::TriangleMesh;
use stage13_meshes::triangle::{self, TriangleHit};

use crate::aabb::{self, Aabb};

/// Triangles in a leaf at most, unless they cannot be told apart.
const MAX_LEAF: usize = 4;

/// The deepest a tree may grow; the traversal's stack has room for it.
const MAX_DEPTH: usize = 64;

/// Buckets along an axis for the surface area heuristic.
const BUCKETS: usize = 12;

// ANCHOR: node
/// A box of the tree. A leaf holds `count` triangles, those listed in `Bvh::order`
/// from `first`; an inner node (`count` 0) has two children, the first just after
/// it in the list of nodes and the second at `first`, split along `axis`: the first
/// child holds the triangles with the smaller coordinates along it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Node {
    bounds: Aabb,
    first: u32,
    count: u32,
    axis: u8,
}
// ANCHOR_END: node

/// A bounding volume hierarchy over one mesh's triangles, its nodes in depth-first
/// order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Bvh {
    nodes: Vec<Node>,
    /// Triangle numbers, grouped so that each leaf's are together.
    order: Vec<u32>,
    /// The corners of those triangles, in the same order: a leaf's lie side by side
    /// in memory, where the traversal reads them.
    corners: Vec<[DVec3; 3]>,
}

/// What a node's box is drawn around.
#[derive(Clone, Copy)]
enum Boxes {
    /// Every corner of its triangles: the box holds them.
    AroundTriangles,
    /// Only their centres (the mistake).
    AroundCentres,
}

/// A triangle as the build sees it: its box and the centre of that box.
#[derive(Clone, Copy)]
struct Item {
    index: u32,
    bounds: Aabb,
    centre: DVec3,
}

impl Bvh {
    // ANCHOR: build
    /// The tree over the mesh's triangles. The build is deterministic: the same
    /// mesh always gives the same tree. Each box is padded a little
    /// ([`Aabb::padded`]), so that rounding never lets a box turn away a ray that
    /// hits a triangle inside it.
    pub fn build(mesh: &TriangleMesh) -> Bvh {
        Bvh::build_with(mesh, Boxes::AroundTriangles)
    }

    fn build_with(mesh: &TriangleMesh, boxes: Boxes) -> Bvh {
        let mut items: Vec<Item> = (0..mesh.triangles.len())
            .map(|index| {
                let bounds = Aabb::around(mesh.corners(index));
                let centre = bounds.center();
                let index = index as u32;
                Item {
                    index,
                    bounds,
                    centre,
                }
            })
            .collect();
        let mut bvh = Bvh::default();
        if !items.is_empty() {
            bvh.grow(&mut items, 0, boxes);
        }
        bvh.corners = bvh
            .order
            .iter()
            .map(|&i| mesh.corners(i as usize))
            .collect();
        bvh
    }

    /// Adds the node over `items` and, below it, its children; returns its number.
    /// Leaves are made left to right, so each one's triangles go on at the end of
    /// `order`.
    fn grow(&mut self, items: &mut [Item], depth: usize, boxes: Boxes) -> usize {
        let offset = self.order.len();
        let bounds = items
            .iter()
            .fold(Aabb::EMPTY, |b, item| b.union(item.bounds));
        let drawn = match boxes {
            Boxes::AroundTriangles => bounds.padded(),
            Boxes::AroundCentres => Aabb::around(items.iter().map(|i| i.centre)),
        };
        let node = self.nodes.len();
        self.nodes.push(Node {
            bounds: drawn,
            first: offset as u32,
            count: items.len() as u32,
            axis: 0,
        });
        let split = if items.len() <= MAX_LEAF || depth + 1 >= MAX_DEPTH {
            None
        } else {
            split(items, &bounds)
        };
        let Some((axis, middle)) = split else {
            self.order.extend(items.iter().map(|item| item.index)); // a leaf
            return node;
        };
        let (low, high) = items.split_at_mut(middle);
        self.grow(low, depth + 1, boxes); // the first child, at node + 1
        let second = self.grow(high, depth + 1, boxes);
        self.nodes[node] = Node {
            bounds: drawn,
            first: second as u32,
            count: 0,
            axis: axis as u8,
        };
        node
    }
    // ANCHOR_END: build

    /// The tree built with its boxes drawn around the triangles' centres, not their
    /// corners: chapter 14's classic mistake (`--mistake centre-boxes`), drawn on
    /// purpose. A triangle reaches out of such a box, and a ray through the part
    /// that reaches out never tests it.
    pub fn build_around_centres(mesh: &TriangleMesh) -> Bvh {
        Bvh::build_with(mesh, Boxes::AroundCentres)
    }

    /// The boxes of the tree down to `deepest` levels below the root, each with its
    /// level (0 for the root), in depth-first order: for the book's diagram.
    pub fn boxes(&self, deepest: usize) -> Vec<(usize, Aabb)> {
        fn visit(
            bvh: &Bvh,
            node: usize,
            level: usize,
            deepest: usize,
            out: &mut Vec<(usize, Aabb)>,
        ) {
            let n = bvh.nodes[node];
            out.push((level, n.bounds));
            if n.count == 0 && level < deepest {
                visit(bvh, node + 1, level + 1, deepest, out);
                visit(bvh, n.first as usize, level + 1, deepest, out);
            }
        }
        let mut out = Vec::new();
        if !self.nodes.is_empty() {
            visit(self, 0, 0, deepest, &mut out);
        }
        out
    }

    /// Number of boxes in the tree.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Number of levels below the root, at the deepest leaf.
    pub fn depth(&self) -> usize {
        fn below(nodes: &[Node], node: usize) -> usize {
            let n = nodes[node];
            if n.count > 0 {
                0
            } else {
                1 + below(nodes, node + 1).max(below(nodes, n.first as usize))
            }
        }
        if self.nodes.is_empty() {
            0
        } else {
            below(&self.nodes, 0)
        }
    }

    // ANCHOR: closest
    /// The triangle that the ray meets first, closer than `t_max`: the answer of
    /// [`TriangleMesh::closest`] on the mesh the tree was built over, found by
    /// visiting only the boxes the ray crosses before the nearest hit so far, the
    /// nearer child first.
    pub fn closest(&self, ray: &Ray, t_max: f64) -> Option<(usize, TriangleHit)> {
        let inverse = aabb::inverse(ray.direction); // for every box the ray meets
        let mut closest: Option<(usize, TriangleHit)> = None;
        let mut nearest = t_max;
        let mut stack = [0u32; MAX_DEPTH]; // nodes still to visit
        let mut waiting = 0;
        let mut node = 0;
        while !self.nodes.is_empty() {
            let n = &self.nodes[node];
            if n.bounds.entry(ray, inverse, nearest).is_some() {
                if n.count == 0 {
                    // Visit the child on the ray's side of the split first; the
                    // other waits.
                    let (near, far) = if ray.direction[usize::from(n.axis)] < 0.0 {
                        (n.first as usize, node + 1)
                    } else {
                        (node + 1, n.first as usize)
                    };
                    stack[waiting] = far as u32;
                    waiting += 1;
                    node = near;
                    continue;
                }
                for i in n.first as usize..(n.first + n.count) as usize {
                    let Some(hit) = triangle::intersect(ray, self.corners[i])
                    else {
                        continue;
                    };
                    // Nearer, or as near and first in the mesh: the brute-force
                    // loop's winner.
                    let index = self.order[i] as usize;
                    let wins = hit.t < nearest
                        || closest.is_some_and(|(best, _)| {
                            hit.t == nearest && index < best
                        });
                    if wins {
                        nearest = hit.t;
                        closest = Some((index, hit));
                    }
                }
            }
            if waiting == 0 {
                break;
            }
            waiting -= 1;
            node = stack[waiting] as usize;
        }
        closest
    }
    // ANCHOR_END: closest

    // ANCHOR: any_closer
    /// Whether the ray meets a triangle closer than `t_max`: the shadow ray's
    /// question, answered at the first such triangle found (any-hit).
    pub fn any_closer(&self, ray: &Ray, t_max: f64) -> bool {
        let inverse = aabb::inverse(ray.direction);
        let mut stack = [0u32; MAX_DEPTH];
        let mut waiting = 0;
        let mut node = 0;
        while !self.nodes.is_empty() {
            let n = &self.nodes[node];
            if n.bounds.entry(ray, inverse, t_max).is_some() {
                if n.count == 0 {
                    stack[waiting] = n.first;
                    waiting += 1;
                    node += 1;
                    continue;
                }
                let leaf = n.first as usize..(n.first + n.count) as usize;
                if self.corners[leaf].iter().any(|&corners| {
                    triangle::intersect(ray, corners)
                        .is_some_and(|hit| hit.t < t_max)
                }) {
                    return true;
                }
            }
            if waiting == 0 {
                return false;
            }
            waiting -= 1;
            node = stack[waiting] as usize;
        }
        false
    }
    // ANCHOR_END: any_closer
}

// ANCHOR: split
/// Where to split `items` (whose boxes fill `bounds`): the axis, and how many items
/// go to the first child, the items reordered so that those come first. `None` when
/// a leaf is better.
///
/// The surface area heuristic: a ray that crosses a box crosses a child box with a
/// chance proportional to the child's surface area, so a split costs about
/// `(area(low) count(low) + area(high) count(high)) / area(box)` triangle tests,
/// plus the test of the boxes, against `count` for a leaf. The triangles' centres
/// are sorted into buckets along each axis, and each boundary between buckets is
/// tried.
fn split(items: &mut [Item], bounds: &Aabb) -> Option<(usize, usize)> {
    let centres = items
        .iter()
        .fold(Aabb::EMPTY, |b, item| b.with_point(item.centre));
    let bucket = |item: &Item, axis: usize| {
        let (low, extent) = (centres.min[axis], centres.size()[axis]);
        let b = (BUCKETS as f64 * (item.centre[axis] - low) / extent) as usize;
        b.min(BUCKETS - 1)
    };
    // Cost, axis, buckets in the first child.
    let mut best: Option<(f64, usize, usize)> = None;
    for axis in 0..3 {
        if centres.size()[axis] <= 0.0 {
            // Every centre in one plane across this axis: nothing to split.
            continue;
        }
        let mut counts = [0usize; BUCKETS];
        let mut boxes = [Aabb::EMPTY; BUCKETS];
        for item in items.iter() {
            let b = bucket(item, axis);
            counts[b] += 1;
            boxes[b] = boxes[b].union(item.bounds);
        }
        for cut in 1..BUCKETS {
            let (below, above) = (&boxes[..cut], &boxes[cut..]);
            let n_below: usize = counts[..cut].iter().sum();
            let n_above = items.len() - n_below;
            if n_below == 0 || n_above == 0 {
                continue;
            }
            let area =
                |boxes: &[Aabb]| boxes.iter().fold(Aabb::EMPTY, |a, b| a.union(*b));
            let cost = area(below).surface_area() * n_below as f64
                + area(above).surface_area() * n_above as f64;
            if best.is_none_or(|(lowest, _, _)| cost < lowest) {
                best = Some((cost, axis, cut));
            }
        }
    }
    let (cost, axis, cut) = best?;
    // Testing a box costs about half as much as testing a triangle.
    let split_cost = 0.5 + cost / bounds.surface_area().max(f64::MIN_POSITIVE);
    if split_cost >= items.len() as f64 && items.len() <= 4 * MAX_LEAF {
        return None;
    }
    // A stable partition: the items keep their order on each side.
    let (mut first, second): (Vec<Item>, Vec<Item>) =
        items.iter().partition(|item| bucket(item, axis) < cut);
    let middle = first.len();
    first.extend(second);
    items.copy_from_slice(&first);
    Some((axis, middle))
}
// ANCHOR_END: split

// ANCHOR: accelerator
/// The tree answers a mesh's questions in place of testing every triangle, once a
/// stage installs it (`Stage14::with_bvhs`).
impl Accelerator for Bvh {
    fn closest(&self, ray: &Ray, t_max: f64) -> Option<(usize, TriangleHit)> {
        Bvh::closest(self, ray, t_max)
    }

    fn any_closer(&self, ray: &Ray, t_max: f64) -> bool {
        Bvh::any_closer(self, ray, t_max)
    }
}
// ANCHOR_END: accelerator

#[cfg(test)]
mod tests {
    use super::*;
    use stage13_meshes::icosphere::icosphere;

    #[test]
    fn every_triangle_is_in_exactly_one_leaf_inside_its_box() {
        let mesh = icosphere(3);
        let bvh = Bvh::build(&mesh);
        let mut seen = vec![0; mesh.triangles.len()];
        for node in &bvh.nodes {
            if node.count > 0 {
                for &index in &bvh.order
                    [node.first as usize..(node.first + node.count) as usize]
                {
                    seen[index as usize] += 1;
                    for corner in mesh.corners(index as usize) {
                        assert!(corner.cmpge(node.bounds.min).all());
                        assert!(corner.cmple(node.bounds.max).all());
                    }
                }
            }
        }
        assert!(seen.iter().all(|&n| n == 1));
        assert!(bvh.depth() < 20, "depth {}", bvh.depth());
    }

    #[test]
    fn the_build_is_the_same_every_time() {
        let mesh = icosphere(2);
        assert_eq!(Bvh::build(&mesh), Bvh::build(&mesh));
    }

    #[test]
    fn an_empty_mesh_has_an_empty_tree_that_nothing_hits() {
        let mesh = TriangleMesh::default();
        let bvh = Bvh::build(&mesh);
        let ray = Ray::new(DVec3::ZERO, DVec3::X);
        assert_eq!(bvh.closest(&ray, f64::INFINITY), None);
        assert!(!bvh.any_closer(&ray, f64::INFINITY));
    }
}
