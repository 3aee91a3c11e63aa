//! Looks of an image: black, flipped, speckled, shadows elsewhere.

use super::places::{surfaces_of, thousands};
use super::{Evidence, dark, lit};
use crate::compare::{LEVELS, difference};

/// The chapter of shadow rays: from it on, a black pixel may be a shadow.
const SHADOWS: u32 = 4;

/// Where a pixel of an image flipped one way comes from: (x, y, width, height) to (x, y).
type Flip = fn(u32, u32, u32, u32) -> (u32, u32);

pub(super) fn black(e: &Evidence) -> Option<String> {
    let all_black = e.yours.pixels().all(|p| p.0.iter().all(|&c| c <= LEVELS));
    let reference_lit = e.reference.pixels().filter(|p| lit(&p.0)).count();
    let shadowed = if e.chapter >= SHADOWS {
        "; or every shadow ray finds something in its way (it goes towards the light, along \
         L - P, and only what lies before the light blocks it)"
    } else {
        ""
    };
    (all_black && reference_lit > 0).then(|| {
        format!(
            "your image is black everywhere: no camera ray hits anything, or no light arrives \
             (the camera ray's direction, Sphere::intersect never finding a hit, or a radiance \
             of zero){shadowed}"
        )
    })
}

pub(super) fn orientation(e: &Evidence) -> Option<String> {
    let (width, height) = e.reference.dimensions();
    let flips: [(&str, Flip); 3] = [
        (
            "upside down: row 0 is the top of the image, so the camera ray's vertical part is H/2 - y, not y - H/2",
            |x, y, _, h| (x, h - 1 - y),
        ),
        (
            "mirrored left to right: the camera ray's horizontal part is x - W/2 along the camera's right",
            |x, y, w, _| (w - 1 - x, y),
        ),
        (
            "turned half a turn (upside down and mirrored): both parts of the camera ray have the wrong sign",
            |x, y, w, h| (w - 1 - x, h - 1 - y),
        ),
    ];
    let here = e.comparison.fraction();
    flips.iter().find_map(|(what, flip)| {
        let mut differing = 0usize;
        for y in 0..height {
            for x in 0..width {
                let (fx, fy) = flip(x, y, width, height);
                let r = e.reference.get_pixel(fx, fy).0;
                if difference(&r, &e.yours.get_pixel(x, y).0) > LEVELS {
                    differing += 1;
                }
            }
        }
        let fraction = differing as f64 / f64::from(width * height);
        (fraction < 0.02 && fraction < here / 4.0)
            .then(|| format!("your image is {what}"))
    })
}

/// Pixels that are black in yours and lit in the reference, and how many of them are
/// isolated (at least two of their four neighbours are not black in yours).
fn dark_where_lit(e: &Evidence) -> (usize, usize, usize) {
    let (width, height) = e.reference.dimensions();
    let (mut count, mut isolated, mut lit_pixels) = (0, 0, 0);
    for y in 0..height {
        for x in 0..width {
            if !lit(&e.reference.get_pixel(x, y).0) {
                continue;
            }
            lit_pixels += 1;
            if !dark(&e.yours.get_pixel(x, y).0) {
                continue;
            }
            count += 1;
            let neighbours = [(0, -1), (0, 1), (-1, 0), (1, 0)];
            let bright = neighbours
                .iter()
                .filter(|(dx, dy)| {
                    let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                    nx >= 0
                        && ny >= 0
                        && nx < i64::from(width)
                        && ny < i64::from(height)
                        && !dark(&e.yours.get_pixel(nx as u32, ny as u32).0)
                })
                .count();
            if bright >= 2 {
                isolated += 1;
            }
        }
    }
    (count, isolated, lit_pixels)
}

pub(super) fn speckle(e: &Evidence) -> Option<String> {
    let (count, isolated, lit_pixels) = dark_where_lit(e);
    let enough = count >= 20 && count * 500 >= lit_pixels;
    (enough && isolated * 2 >= count).then(|| {
        let on = surfaces_of(e, |x, y| {
            lit(&e.reference.get_pixel(x, y).0) && dark(&e.yours.get_pixel(x, y).0)
        });
        format!(
            "black speckle on lit surfaces ({} pixels, on: {on}): points that shadow \
             themselves. A ray that leaves a surface (the shadow ray, and from chapter 5 on the \
             reflected and refracted rays) must start a little off it, at P + epsilon N, not at \
             the hit point itself",
            thousands(count)
        )
    })
}

pub(super) fn shadows(e: &Evidence) -> Option<String> {
    let (count, isolated, _) = dark_where_lit(e);
    let solid = count - isolated;
    let (width, height) = e.reference.dimensions();
    let mut lit_where_dark = 0usize;
    for y in 0..height {
        for x in 0..width {
            if dark(&e.reference.get_pixel(x, y).0)
                && lit(&e.yours.get_pixel(x, y).0)
            {
                lit_where_dark += 1;
            }
        }
    }
    let pixels = (width * height) as usize;
    let many = |n: usize| n * 200 >= pixels; // half a percent
    let on_dark = || {
        surfaces_of(e, |x, y| {
            dark(&e.reference.get_pixel(x, y).0) && lit(&e.yours.get_pixel(x, y).0)
        })
    };
    let (black, lighter) = (thousands(solid), thousands(lit_where_dark));
    let elsewhere = if e.chapter >= SHADOWS {
        "shadows in other places? The shadow ray goes from the point towards the light, along \
         L - P, and only what lies before the light blocks it"
    } else {
        "other surfaces seen, or lit, than in the reference? The closest hit is the one of \
         smallest positive t, and a sphere's normal points out of it"
    };
    let missed = if e.chapter >= SHADOWS {
        "a shadow ray that misses what is in its way, or light on surfaces that face away from it"
    } else {
        "light on surfaces that face away from it (the max(0, cos)), or another surface seen"
    };
    match (many(solid), many(lit_where_dark)) {
        (true, true) => Some(format!(
            "yours is black where the reference is lit ({black} pixels) and lit where it is \
             black ({lighter} pixels, on: {}): {elsewhere}",
            on_dark()
        )),
        (false, true) => Some(format!(
            "yours is lit where the reference is black ({lighter} pixels, on: {}): {missed}",
            on_dark()
        )),
        (true, false) => Some(format!(
            "yours is black where the reference is lit ({black} pixels): something in the way \
             that should not be, a surface whose normal points the wrong way, or a ray that \
             goes the wrong way"
        )),
        (false, false) => None,
    }
}
