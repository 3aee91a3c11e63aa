//! Chapter 9's mistake, measured: weighting each path by the Gaussian on top of
//! drawing its point from the Gaussian halves the image's light, since the mean
//! weight is 1/2.

use course_tests::render;
use stage9_antialiasing::{Mistake, Stage9};

#[test]
fn weighting_twice_halves_the_light_of_the_image() {
    let right = render(&Stage9::default(), 48, 48, 2).mean();
    let wrong = Stage9 {
        mistake: Some(Mistake::WeightedTwice),
        ..Stage9::default()
    };
    let wrong = render(&wrong, 48, 48, 2).mean();
    for channel in 0..3 {
        let ratio = wrong[channel] / right[channel];
        assert!((ratio - 0.5).abs() < 0.01, "channel {channel}: {ratio}");
    }
}
