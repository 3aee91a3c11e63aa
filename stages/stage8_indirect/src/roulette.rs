//! Russian roulette: ending paths at random without changing what they gather on
//! average.

use common::DVec3;
use common::random::PixelRng;

// ANCHOR: survives
/// Whether a path goes on after a diffuse bounce off `albedo`. It goes on with the
/// probability `p`, the largest channel of the albedo, and then its `weight` is
/// divided by `p`: on average (`p` times `weight / p`, plus `1 - p` times nothing)
/// it carries the same light, for fewer rays. Paths through dark surfaces, which
/// would gather little, are the ones cut short.
pub fn survives(weight: &mut DVec3, albedo: DVec3, rng: &mut PixelRng) -> bool {
    let p = albedo.max_element();
    if rng.uniform() >= p {
        return false;
    }
    *weight /= p;
    true
}
// ANCHOR_END: survives
