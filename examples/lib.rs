//! Runnable examples (`cargo run -p examples --example NAME`) and the shipped rule bases in
//! `rule-bases/`.

#![forbid(unsafe_code)]

/// The paper's Table 1 rule base, as shipped in `examples/rule-bases/paper_table1.yaml`.
pub const PAPER_TABLE1_YAML: &str = include_str!("rule-bases/paper_table1.yaml");
