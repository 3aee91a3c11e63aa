//! The manifest of the figures: what each is, the command that makes it, the hash
//! of its pixels and its render time. Written by `cargo run --release -p figures -- --book`,
//! read by the tests.

use serde::{Deserialize, Serialize};

/// The manifest file, `book/src/figures/manifest.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Where the times were measured.
    pub machine: String,
    /// One entry per figure.
    pub figures: Vec<Entry>,
}

/// One figure of the manifest.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Entry {
    /// File name in `book/src/figures/`.
    pub file: String,
    /// The report's figure number, for the figures the report has.
    pub report: Option<u32>,
    /// The report's caption.
    pub caption: String,
    /// The stage that renders it.
    pub stage: String,
    /// Its arguments.
    pub arguments: String,
    /// The whole command.
    pub command: String,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Hash of the 8-bit pixels.
    pub pixels: String,
    /// Render time in seconds.
    pub seconds: f64,
    /// Rays traced.
    pub rays: u64,
    /// Where its time was measured, when not where the manifest's others were (a
    /// figure made again alone, with `--only`, on another machine).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub machine: Option<String>,
    /// How the figure job rendered it, when not by its stage's own code: a later
    /// chapter's, which gives the same pixels (`figures/src/sooner.rs`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub by: Option<String>,
}

impl Manifest {
    /// The manifest as Markdown: a table for the book.
    pub fn to_markdown(&self) -> String {
        let mut text = String::from(
            "| report's figure | file | command | render time | rays | pixel hash |\n|---|---|---|---|---|---|\n",
        );
        for e in &self.figures {
            let elsewhere = e
                .machine
                .as_ref()
                .map_or_else(String::new, |machine| format!(" (on {machine})"));
            let by =
                e.by.as_ref()
                    .map_or_else(String::new, |by| format!(" by {by}"));
            text.push_str(&format!(
                "| {} | `{}` | `{}` | {:.3} s{by}{elsewhere} | {:.1} M | `{}` |\n",
                e.report.map_or_else(|| "-".to_string(), |n| n.to_string()),
                e.file,
                e.command,
                e.seconds,
                e.rays as f64 / 1e6,
                e.pixels
            ));
        }
        text.push_str(&format!(
            "\nMeasured on {}, but where a row says otherwise.\n",
            self.machine
        ));
        text
    }
}
