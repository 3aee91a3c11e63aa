//! The image is a function of the arguments alone: the same pixels on 1, 2 or 3
//! threads, for every figure of every stage.

use figures::{FIGURES, stages};

#[test]
fn every_figure_is_the_same_on_any_number_of_threads() {
    for figure in FIGURES.iter() {
        // An odd size, so that rows do not split evenly between threads.
        let mut arguments: Vec<&str> =
            figure.arguments.split_whitespace().collect();
        arguments.extend(["--width", "37", "--height", "29"]);
        let render = |threads| {
            stages::render(figure.stage, &arguments, threads)
                .expect("render")
                .image
        };
        let one = render(1);
        for threads in [2, 3] {
            assert!(
                render(threads) == one,
                "{} differs on {threads} threads",
                figure.command()
            );
        }
    }
}

#[test]
fn the_figure_jobs_faster_ways_are_the_same_on_any_number_of_threads() {
    let mut compared = 0;
    for figure in FIGURES.iter() {
        let Some(sooner) = stages::find(figure.stage).expect("stage").sooner else {
            continue;
        };
        let mut arguments: Vec<&str> =
            figure.arguments.split_whitespace().collect();
        arguments.extend(["--width", "37", "--height", "29"]);
        let render =
            |threads| sooner(&arguments, threads).map(|r| r.expect("render").image);
        let Some(one) = render(1) else { continue };
        for threads in [2, 3] {
            assert!(
                render(threads) == Some(one.clone()),
                "{} differs on {threads} threads by the figure job's way",
                figure.command()
            );
        }
        compared += 1;
    }
    assert_eq!(compared, 16, "figures compared");
}

#[test]
fn russian_roulette_is_the_same_on_any_number_of_threads() {
    let arguments = [
        "--samples",
        "6",
        "--roulette",
        "--width",
        "37",
        "--height",
        "29",
    ];
    let render = |threads| {
        stages::render("stage8_indirect", &arguments, threads)
            .expect("render")
            .image
    };
    let one = render(1);
    assert!(render(2) == one && render(3) == one);
}
