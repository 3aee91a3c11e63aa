//! The learner's tool: a copy of the course in which a chapter's functions are `todo!()`, and
//! a check of the learner's answers against the chapter's figures.
//!
//! `cargo learn new N` makes the copy, `cargo learn check` builds the learner's stage, renders
//! each figure with it and compares it with the reference, within a tolerance that accepts a
//! correct answer computed in another order ([`compare`], [`speckle`], [`montecarlo`]), and
//! says how it differs ([`diagnose`], [`estimate`]). `hint` and `solution` show one function of
//! the reference at a time; `next` adds the next chapter, keeping the learner's answers. What
//! a learner writes, chapter by chapter, is the table of [`chapters`].

pub mod blank;
pub mod chapters;
pub mod check;
pub mod compare;
pub mod copy;
pub mod diagnose;
pub mod diff;
pub mod error;
pub mod estimate;
pub mod interrupt;
pub mod label;
pub mod learner;
pub mod listing;
pub mod lookup;
pub mod manifest;
pub mod montecarlo;
pub mod picture;
pub mod reference;
pub mod repository;
pub mod sampler;
pub mod shown;
pub mod source;
pub mod speckle;
pub mod surfaces;
pub mod variant;
pub mod watch;
