//! The chapters a learner writes, as the course's one list of chapters
//! (`figures::stages::STAGES`) gives them: each stage crate's `chapter.rs` says its
//! chapter's functions and checks ([`common::course`]).
//!
//! A new chapter is its crate, with its `chapter.rs`, and its row in that list.
//! `tests/table.rs` checks every chapter against the code and the book: each function is
//! in its file, each section is a heading of the chapter's page, each figure is one the
//! figures render.

use std::sync::LazyLock;

pub use common::course::{
    Called, Causes, Chapter, Check, Function, Sampled, Variant,
};

/// Every chapter a learner can write, in order.
pub static CHAPTERS: LazyLock<Vec<Chapter>> = LazyLock::new(|| {
    figures::stages::STAGES
        .iter()
        .map(|stage| *stage.chapter)
        .collect()
});
