//! Runnable examples (`cargo run -p examples --example NAME`) and the shipped rule bases in
//! `rule-bases/`.

#![forbid(unsafe_code)]

/// The workspace README's examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct WorkspaceReadmeDoctest;

/// The paper's Table 1 rule base, as fuzzy-core ships it.
pub const PAPER_TABLE1_YAML: &str = fuzzy_core::io::yaml::PAPER_TABLE1;
