//! Drawing the point of a pixel that a path goes through, in proportion to the
//! filter.

use common::Filter;
use common::random::PixelRng;
use common::turns::sin_cos_turns;

// ANCHOR: box_offset
/// An offset from the pixel's centre spread evenly over a square of side `width`:
/// each coordinate uniform in `[-width / 2, width / 2)`.
pub fn box_offset(width: f64, rng: &mut PixelRng) -> (f64, f64) {
    let (u1, u2) = (rng.uniform(), rng.uniform());
    (width * (u1 - 0.5), width * (u2 - 0.5))
}
// ANCHOR_END: box_offset

// ANCHOR: gaussian_offset
/// An offset from the pixel's centre with a normal distribution of standard
/// deviation `sigma` along each axis, by the Box-Muller transform: with `u1`, `u2`
/// uniform, the distance `sigma sqrt(-2 ln(1 - u1))` in the direction of angle `2
/// pi u2` gives two independent normal coordinates. (`1 - u1` lies in (0, 1], so
/// the logarithm is always finite.)
pub fn gaussian_offset(sigma: f64, rng: &mut PixelRng) -> (f64, f64) {
    let (u1, u2) = (rng.uniform(), rng.uniform());
    let distance = sigma * (-2.0 * libm::log(1.0 - u1)).sqrt();
    let (sin, cos) = sin_cos_turns(u2);
    (distance * cos, distance * sin)
}
// ANCHOR_END: gaussian_offset

// ANCHOR: filter_offset
/// Where, relative to the pixel's centre and in pixels, a path goes through: drawn
/// with the filter's own density, so that every path counts the same in the pixel's
/// mean. The centre draws nothing.
pub fn filter_offset(filter: &Filter, rng: &mut PixelRng) -> (f64, f64) {
    match *filter {
        Filter::Box { width } => box_offset(width, rng),
        Filter::Gaussian { sigma } => gaussian_offset(sigma, rng),
        // The centre (and nothing else: `validate` knows every filter).
        _ => (0.0, 0.0),
    }
}
// ANCHOR_END: filter_offset

/// The filter's weight at an offset, relative to its centre: what a renderer that
/// drew points evenly would multiply each path's light by. 1 in the box, `exp(-r^2
/// / (2 sigma^2))` for the Gaussian.
pub fn filter_weight(filter: &Filter, (dx, dy): (f64, f64)) -> f64 {
    match *filter {
        Filter::Box { width } => {
            let inside = dx.abs() <= width / 2.0 && dy.abs() <= width / 2.0;
            if inside { 1.0 } else { 0.0 }
        }
        Filter::Gaussian { sigma } => {
            libm::exp(-(dx * dx + dy * dy) / (2.0 * sigma * sigma))
        }
        _ => 1.0,
    }
}
