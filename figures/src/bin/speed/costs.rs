//! Where a pass of chapter 14's figure scene goes: Part II's fast engine on
//! Figure 12's room, then with the features of Part II turned on one at a time
//! (the lamp, the lens and the pixel filter, the bunny), beside chapter 8's fast
//! engine on Figure 12 itself, all measured in turn in the same rounds.

use figures::stages::STAGES;

use crate::{Measured, measure_in_turn, median};

/// The renders measured: a stage, its arguments, and what the row says of them.
const STEPS: &[(&str, &[&str], &str)] = &[
    (
        "stage8_indirect",
        &[],
        "Figure 12's room, chapter 8's engine",
    ),
    (
        "stage14_bvh",
        &[
            "--model",
            "sphere",
            "--filter",
            "centre",
            "--aperture",
            "0",
            "--lamp-radius",
            "0",
        ],
        "the same room, Part II's engine",
    ),
    (
        "stage14_bvh",
        &["--model", "sphere", "--filter", "centre", "--aperture", "0"],
        "+ the lamp",
    ),
    (
        "stage14_bvh",
        &["--model", "sphere"],
        "+ the lens and the filter",
    ),
    ("stage14_bvh", &[], "+ the bunny: chapter 14's figure"),
];

/// The table: each step's time per pass, what it adds, and its ratio to chapter
/// 8's fast engine.
pub fn table(
    repeat: u32,
    samples: u32,
) -> Result<String, Box<dyn std::error::Error>> {
    let samples_text = samples.to_string();
    let mut all = Vec::new();
    for &(name, arguments, _) in STEPS {
        let stage = STAGES
            .iter()
            .find(|stage| stage.name == name)
            .ok_or_else(|| format!("no stage {name}"))?;
        let mut arguments = arguments.to_vec();
        arguments.extend(["--samples", samples_text.as_str()]);
        all.push(Measured {
            stage,
            arguments,
            engines: &[&[]],
            per_pass: samples,
            times: vec![Vec::new()],
        });
    }
    measure_in_turn(&mut all, repeat)?;
    // Each row's median, and its fastest and slowest round: the shared machine's
    // noise, for the reader to weigh the differences by.
    let rounds: Vec<(f64, f64, f64)> = all
        .into_iter()
        .map(|measured| {
            let times: Vec<f64> = measured.times.into_iter().flatten().collect();
            let fastest = times.iter().copied().fold(f64::INFINITY, f64::min);
            let slowest = times.iter().copied().fold(0.0, f64::max);
            (median(times), fastest, slowest)
        })
        .collect();
    let mut table = String::from(
        "| rendered | per pass | its rounds | added | times the first |\n|---|---|---|---|---|\n",
    );
    let first = rounds[0].0;
    for (i, (&(_, _, said), &(pass, fastest, slowest))) in
        STEPS.iter().zip(&rounds).enumerate()
    {
        let added = match i {
            0 | 1 => String::new(),
            _ => format!("{:+.4}", pass - rounds[i - 1].0),
        };
        let row = format!(
            "| {said} | {pass:.4} | {fastest:.4} to {slowest:.4} | {added} | {:.2} |\n",
            pass / first
        );
        eprint!("{row}");
        table.push_str(&row);
    }
    table.push_str(&format!(
        "\nSeconds per pass at 512 x 512 (a render of {samples} samples divided by {samples}), \
         median of {repeat} rounds in which every row is rendered in turn, and the fastest and \
         slowest round; {}. The rows: `stage8_indirect`; then `stage14_bvh --model sphere \
         --filter centre --aperture 0 --lamp-radius 0` (a point light, a pinhole, the pixels' \
         centres, no mesh; Fresnel glass); without `--lamp-radius 0`; without `--filter centre \
         --aperture 0` either; and `stage14_bvh` itself.\n",
        figures::machine()
    ));
    Ok(table)
}
