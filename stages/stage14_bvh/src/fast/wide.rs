//! Chapter 14's tree made four-wide for the fast engine: each node holds up to four
//! children's boxes, tested against a ray with one SIMD slab test (one box per
//! lane), so a ray visits about half as many nodes. It is made from the chapter's
//! own tree (the same padded boxes, the same leaves), and its answers are the
//! chapter's: each triangle is tested by chapter 13's `triangle::intersect`, a box
//! is entered where the chapter's `Aabb::entry` would enter it (the same operations
//! lane by lane), and of two triangles at the same distance the lower number wins.

use common::{DVec3, Ray};
use stage13_meshes::Accelerator;
use stage13_meshes::triangle::{self, TriangleHit};
use wide::f64x4;

use crate::aabb::{self, Aabb};
use crate::bvh::Bvh;

/// Room on the traversal's stack: a node taken off it puts back at most four, three
/// more than it took, per level of the tree, which is no deeper than the
/// chapter's (64 levels).
const STACK: usize = 3 * 64 + 4;

/// What a lane of a node leads to.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Child {
    /// Nothing: the lane is unused.
    None,
    /// Another node, by its number.
    Node(u32),
    /// A leaf: its triangles in the tree's order, from `first`, `count` of them.
    Leaf { first: u32, count: u32 },
}

/// Up to four children: their boxes, axis by axis, one per lane.
#[derive(Clone, Debug)]
struct Node {
    min: [f64x4; 3],
    max: [f64x4; 3],
    children: [Child; 4],
}

/// Chapter 14's tree, four children to a node.
#[derive(Clone, Debug)]
pub struct WideBvh {
    /// The chapter's root box: a ray that misses it misses the mesh, and is
    /// answered with one scalar box test, as the chapter's tree answers it.
    bounds: Aabb,
    nodes: Vec<Node>,
    order: Vec<u32>,
    corners: Vec<[DVec3; 3]>,
}

impl WideBvh {
    /// The tree `bvh`, four-wide: each node takes its two children, then the
    /// children of the largest inner ones among them, up to four.
    pub fn of(bvh: &Bvh) -> WideBvh {
        let (order, corners) = bvh.leaves();
        let mut wide = WideBvh {
            bounds: bvh.node_parts(0).map_or(Aabb::EMPTY, |(bounds, _)| bounds),
            nodes: Vec::new(),
            order: order.to_vec(),
            corners: corners.to_vec(),
        };
        if let Some((_, kind)) = bvh.node_parts(0) {
            match kind {
                Ok((first, count)) => {
                    // A tree of one leaf: one node whose one child is that leaf.
                    let bounds =
                        bvh.node_parts(0).map(|(b, _)| b).unwrap_or(Aabb::EMPTY);
                    wide.nodes
                        .push(node_of(&[(bounds, Child::Leaf { first, count })]));
                }
                Err(_) => {
                    wide.grow(bvh, 0);
                }
            }
        }
        wide
    }

    /// Adds the wide node over inner node `node` of `bvh`, and those below it;
    /// returns its number.
    fn grow(&mut self, bvh: &Bvh, node: usize) -> u32 {
        let mut children: Vec<(Aabb, Result<(u32, u32), (usize, usize)>, usize)> =
            Vec::with_capacity(4);
        if let Some((_, Err((a, b)))) = bvh.node_parts(node) {
            for child in [a, b] {
                if let Some((bounds, kind)) = bvh.node_parts(child) {
                    children.push((bounds, kind, child));
                }
            }
        }
        while children.len() < 4 {
            // Open the inner child of the largest box.
            let largest = children
                .iter()
                .enumerate()
                .filter(|(_, (_, kind, _))| kind.is_err())
                .max_by(|(_, a), (_, b)| {
                    a.0.surface_area().total_cmp(&b.0.surface_area())
                })
                .map(|(i, _)| i);
            let Some(i) = largest else { break };
            let (_, kind, _) = children.remove(i);
            if let Err((a, b)) = kind {
                for child in [a, b] {
                    if let Some((bounds, kind)) = bvh.node_parts(child) {
                        children.insert(i, (bounds, kind, child));
                    }
                }
            }
        }
        let number = self.nodes.len() as u32;
        self.nodes.push(node_of(&[]));
        let mut lanes = Vec::with_capacity(4);
        for (bounds, kind, child) in children {
            let lane = match kind {
                Ok((first, count)) => Child::Leaf { first, count },
                Err(_) => Child::Node(self.grow(bvh, child)),
            };
            lanes.push((bounds, lane));
        }
        self.nodes[number as usize] = node_of(&lanes);
        number
    }

    /// Where the ray enters each of the node's boxes, if it meets it before
    /// `t_max`: chapter 14's `Aabb::entry`, four boxes at once.
    fn entries(node: &Node, ray: &Lanes, t_max: f64) -> ([f64; 4], [bool; 4]) {
        let mut near = f64x4::splat(0.0);
        let mut far = f64x4::splat(t_max);
        for axis in 0..3 {
            let t0 = (node.min[axis] - ray.origin[axis]) * ray.inverse[axis];
            let t1 = (node.max[axis] - ray.origin[axis]) * ray.inverse[axis];
            near = near.max(t0.min(t1));
            far = far.min(t0.max(t1));
        }
        let meets = near.simd_le(far).to_array();
        let mut met = [false; 4];
        for lane in 0..4 {
            met[lane] = meets[lane] != 0.0 && node.children[lane] != Child::None;
        }
        (near.to_array(), met)
    }

    /// The lanes of the node the ray meets before `t_max`, nearest first, and how
    /// many there are.
    fn met_in_order(node: &Node, ray: &Lanes, t_max: f64) -> ([usize; 4], usize) {
        let (near, met) = WideBvh::entries(node, ray, t_max);
        let mut order = [0usize; 4];
        let mut count = 0;
        for lane in (0..4).filter(|&lane| met[lane]) {
            let mut at = count;
            while at > 0 && near[order[at - 1]] > near[lane] {
                order[at] = order[at - 1];
                at -= 1;
            }
            order[at] = lane;
            count += 1;
        }
        (order, count)
    }
}

/// A ray's origin and the inverse of its direction, axis by axis, in every lane.
struct Lanes {
    origin: [f64x4; 3],
    inverse: [f64x4; 3],
}

impl Lanes {
    fn of(ray: &Ray, inverse: DVec3) -> Lanes {
        Lanes {
            origin: ray.origin.to_array().map(f64x4::splat),
            inverse: inverse.to_array().map(f64x4::splat),
        }
    }
}

/// A node of up to four children; the lanes left over hold empty boxes.
fn node_of(children: &[(Aabb, Child)]) -> Node {
    let mut min = [[f64::INFINITY; 4]; 3];
    let mut max = [[f64::NEG_INFINITY; 4]; 3];
    let mut lanes = [Child::None; 4];
    for (lane, (bounds, child)) in children.iter().enumerate() {
        for axis in 0..3 {
            min[axis][lane] = bounds.min[axis];
            max[axis][lane] = bounds.max[axis];
        }
        lanes[lane] = *child;
    }
    Node {
        min: min.map(f64x4::from),
        max: max.map(f64x4::from),
        children: lanes,
    }
}

impl Accelerator for WideBvh {
    /// Chapter 14's `Bvh::closest`: the same triangle, the same hit. A node's boxes
    /// are tested when it comes off the stack, with the nearest hit found by then;
    /// its leaves are tested at once, nearest first, its inner children wait.
    fn closest(&self, ray: &Ray, t_max: f64) -> Option<(usize, TriangleHit)> {
        if self.nodes.is_empty() {
            return None;
        }
        let inverse = aabb::inverse(ray.direction);
        self.bounds.entry(ray, inverse, t_max)?;
        let lanes = Lanes::of(ray, inverse);
        let mut closest: Option<(usize, TriangleHit)> = None;
        let mut nearest = t_max;
        let mut stack = [0u32; STACK];
        let mut waiting = 1;
        while waiting > 0 {
            waiting -= 1;
            let node = &self.nodes[stack[waiting] as usize];
            let (order, count) = WideBvh::met_in_order(node, &lanes, nearest);
            for &lane in &order[..count] {
                let Child::Leaf { first, count } = node.children[lane] else {
                    continue;
                };
                for i in first as usize..(first + count) as usize {
                    let Some(hit) = triangle::intersect(ray, self.corners[i])
                    else {
                        continue;
                    };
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
            // The farthest first onto the stack, so the nearest comes off first.
            for &lane in order[..count].iter().rev() {
                if let Child::Node(child) = node.children[lane] {
                    stack[waiting] = child;
                    waiting += 1;
                }
            }
        }
        closest
    }

    /// Chapter 14's `Bvh::any_closer`.
    fn any_closer(&self, ray: &Ray, t_max: f64) -> bool {
        let inverse = aabb::inverse(ray.direction);
        if self.nodes.is_empty() || self.bounds.entry(ray, inverse, t_max).is_none()
        {
            return false;
        }
        let lanes = Lanes::of(ray, inverse);
        let mut stack = [0u32; STACK];
        let mut waiting = 1;
        while waiting > 0 {
            waiting -= 1;
            let node = &self.nodes[stack[waiting] as usize];
            let (_, met) = WideBvh::entries(node, &lanes, t_max);
            for lane in (0..4).filter(|&lane| met[lane]) {
                match node.children[lane] {
                    Child::None => {}
                    Child::Leaf { first, count } => {
                        let leaf = first as usize..(first + count) as usize;
                        if self.corners[leaf].iter().any(|&corners| {
                            triangle::intersect(ray, corners)
                                .is_some_and(|hit| hit.t < t_max)
                        }) {
                            return true;
                        }
                    }
                    Child::Node(child) => {
                        stack[waiting] = child;
                        waiting += 1;
                    }
                }
            }
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use common::random::PixelRng;
    use stage13_meshes::mesh::BUNNY_OBJ;
    use stage13_meshes::obj;

    #[test]
    fn the_wide_tree_answers_every_ray_as_the_chapters_tree() {
        let bunny = obj::read(BUNNY_OBJ, "bunny").expect("bunny");
        let bvh = Bvh::build(&bunny);
        let wide = WideBvh::of(&bvh);
        assert!(
            wide.nodes.len() < bvh.node_count() / 2,
            "{} nodes",
            wide.nodes.len()
        );
        let (low, high) = bunny.triangles.iter().flat_map(|&t| t.into_iter()).fold(
            (DVec3::INFINITY, DVec3::NEG_INFINITY),
            |(low, high), i| {
                let p = bunny.positions[i as usize];
                (low.min(p), high.max(p))
            },
        );
        let mut rng = PixelRng::new(7, 1, 2, 3);
        let mut met = 0;
        for _ in 0..20_000 {
            let point = |rng: &mut PixelRng| {
                let u = DVec3::new(rng.uniform(), rng.uniform(), rng.uniform());
                low + (high - low) * (1.4 * u - 0.2)
            };
            let origin = point(&mut rng);
            let direction = (point(&mut rng) - origin).normalize();
            let ray = Ray::new(origin, direction);
            let reach = 10.0 * rng.uniform();
            let plain = bvh.closest(&ray, f64::INFINITY);
            assert_eq!(Accelerator::closest(&wide, &ray, f64::INFINITY), plain);
            assert_eq!(
                Accelerator::closest(&wide, &ray, reach),
                bvh.closest(&ray, reach)
            );
            assert_eq!(
                Accelerator::any_closer(&wide, &ray, reach),
                bvh.any_closer(&ray, reach)
            );
            met += usize::from(plain.is_some());
        }
        assert!(met > 5000, "only {met} rays met the bunny");
    }
}
