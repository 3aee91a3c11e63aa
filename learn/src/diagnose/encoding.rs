//! An 8-bit image that is not the display's encoding of the learner's linear one.

use super::Evidence;
use crate::compare::{LEVELS, difference};

/// An 8-bit encoding of a linear value.
type Encoding = Box<dyn Fn(f32) -> u8>;

/// 8-bit encodings a learner may write instead of the display's.
fn candidates(gamma: f64) -> Vec<(&'static str, Encoding)> {
    let clamp = |v: f32| f64::from(v).clamp(0.0, 1.0);
    let to_u8 = |v: f64| (v * 255.0).round() as u8;
    vec![
        (
            "the values are written linear, without the power 1/gamma",
            Box::new(move |v| to_u8(clamp(v))),
        ),
        (
            "gamma is applied twice (the power 1/gamma taken twice)",
            Box::new(move |v| {
                to_u8(libm::pow(libm::pow(clamp(v), 1.0 / gamma), 1.0 / gamma))
            }),
        ),
        (
            "the power is gamma instead of 1/gamma",
            Box::new(move |v| to_u8(libm::pow(clamp(v), gamma))),
        ),
        (
            "the value is truncated (`as u8`) instead of rounded (`.round()` first)",
            Box::new(move |v| (libm::pow(clamp(v), 1.0 / gamma) * 255.0) as u8),
        ),
    ]
}

pub(super) fn encoding(e: &Evidence) -> Option<String> {
    let linear = e.yours_linear?;
    let encode = |f: &dyn Fn(f32) -> u8| -> f64 {
        let mut differing = 0usize;
        for (p, q) in linear.pixels().iter().zip(e.yours.pixels()) {
            let encoded = p.map(f);
            // Exactly: a truncation is never more than a level off.
            if encoded != q.0 {
                differing += 1;
            }
        }
        differing as f64 / linear.pixels().len().max(1) as f64
    };
    let display = encode(&|v| stage7_gamma::channel(v, e.gamma));
    if display < 0.01 {
        return None; // the 8-bit image is the display's encoding of the linear one
    }
    let linear_right = linear
        .to_rgb8(common::encode::Display::new(stage7_gamma::channel, e.gamma))
        .chunks(3)
        .zip(e.reference.pixels())
        .filter(|(p, q)| difference(p, &q.0) > LEVELS)
        .count()
        < linear.pixels().len() / 1000 + 1;
    let prefix = if linear_right {
        "your linear image (the EXR) is right, but not its 8-bit encoding"
    } else {
        "your 8-bit image is not the display's encoding of your linear one (the EXR)"
    };
    let found = candidates(e.gamma)
        .into_iter()
        .find(|(_, f)| encode(f.as_ref()) < 0.01)
        .map(|(what, _)| what);
    Some(match found {
        Some(what) => format!(
            "{prefix}: {what} (stages/stage7_gamma/src/channel.rs, channel)"
        ),
        None => format!("{prefix} (stages/stage7_gamma/src/channel.rs, channel)"),
    })
}
