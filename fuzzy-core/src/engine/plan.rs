//! The fast paths a rule base allows, chosen once when the engine is built.
//!
//! - **Pair rules**: `if A is a and B is b then O is o` with weight 1, min conjunction and max
//!   aggregation (every cell of a rule table) is two loads and a min; such rules are grouped by
//!   the cut they raise, so that each cut is a running max in a register.
//! - **Log cuts**: when every input is Gaussian and every rule a pair rule, the logs of the
//!   degrees are exact and free, the rules work on them, and only the cuts are exponentiated.
//! - **Lazy cuts**: an equal-width output whose centroid is walked can read the logs of its
//!   cuts directly, exponentiating only those a piece needs.
//!
//! Every other rule runs through the general [`Program`], in order.

use super::fuzzify::Input;
use super::output::{Output, Reader, SetReader};
use crate::activation::BlockActivation;
use crate::defuzz::{Integration, SetReading};
use crate::math::{exp, ln};
use crate::norm::TNorm;
use crate::rule::program::{Op, Program, RuleCode};
use crate::spec::RuleBaseSpec;
use alloc::vec::Vec;

/// A pair rule: two membership indices and the flat index of the cut it raises.
#[derive(Clone, Copy, Debug)]
pub(super) struct PairRule {
    pub a: u32,
    pub b: u32,
    pub cut: u32,
    pub threshold: f64,
}

/// The pair rules `start..end` all raise cut `cut`.
#[derive(Clone, Copy, Debug)]
pub(super) struct PairGroup {
    pub start: u32,
    pub end: u32,
    /// Its entries of `Plan::pair_index`, `ceil((end - start) / 2)`.
    pub twos: u32,
    pub cut: u32,
    pub threshold: f64,
    /// `ln threshold` (`-inf` for 0), for outputs with lazy cuts.
    pub ln_threshold: f64,
    /// The output's `lazy_cuts`.
    pub lazy: bool,
}

impl PairGroup {
    /// The cut and its log from `lbest`, the largest log of the group's rules' activations
    /// (all-Gaussian pair rules): lazily (the log alone, the cut NaN until a piece needs it)
    /// or not, against the threshold, compared in the log domain except within rounding of
    /// it. (A rule below the threshold never decides the max unless every rule is below it.)
    #[inline(always)]
    pub fn cut_and_log(&self, lbest: f64) -> (f64, f64) {
        if self.lazy {
            let fires = if (lbest - self.ln_threshold).abs() > 1e-9 {
                lbest > self.ln_threshold
            } else {
                exp(lbest) >= self.threshold
            };
            (f64::NAN, if fires { lbest } else { f64::NEG_INFINITY })
        } else {
            let best = exp(lbest);
            if best >= self.threshold {
                (best, lbest)
            } else {
                (0.0, f64::NEG_INFINITY)
            }
        }
    }
}

/// The fast paths of an engine.
#[derive(Clone, Debug)]
pub(super) struct Plan {
    /// The pair rules, sorted by the cut they raise.
    pub pair_rules: Vec<PairRule>,
    pub pair_groups: Vec<PairGroup>,
    /// `[a0, b0, a1, b1]`: two pair rules of a group as `u8` (when `log_cuts`), compact and
    /// check-free, group after group; a group of odd size repeats its last rule (max is
    /// idempotent), so that its two running maxima need no remainder.
    pub pair_index: Vec<[u8; 4]>,
    /// Every input is Gaussian and every rule a pair rule: the logs of the cuts come free from
    /// the logs of the memberships, and the envelope walk needs no `ln`.
    pub log_cuts: bool,
    /// Every rule is a pair rule and every output term has one: activation writes every cut
    /// (and, with `log_cuts`, its log), so nothing needs clearing first.
    pub sets_every_cut: bool,
    /// The batch runs a block of points at a time (`engine::columns`), the rules under this
    /// method (`Activation::by_blocks`): every rule base but one under `last` with a rule that
    /// reads an output.
    pub blocks: Option<BlockActivation>,
    /// By blocks, every enabled output is weighted (`engine::weighted_columns`): the block's
    /// outputs are read from its columns.
    pub weighs_by_columns: bool,
    /// And an enabled output among them weighs a formula (`Output::weighs_a_formula`).
    pub weighs_formulas: bool,
    /// And they are read one after the other, each over the whole block, a formula's from
    /// the outputs before it (`weighted_columns::reads_by_outputs`).
    pub reads_by_outputs: bool,
    /// By blocks, not every enabled output is weighted, but some are, without a formula
    /// (a hybrid engine): those are read from the block's columns, the others point by point.
    pub weighs_some_by_columns: bool,
}

impl SetReader {
    /// Whether the reader can take the logs of its cuts instead of the cuts.
    fn reads_logs(&self) -> bool {
        let integration_reads_logs = match self.integration {
            Integration::Exact | Integration::Midpoint { .. } | Integration::Samples { .. } => true,
            // The trapezoid rule's end correction reads the set at the range ends.
            Integration::Trapezoid { .. } => false,
        };
        self.equal_width.is_some() && self.reading == SetReading::Centroid && integration_reads_logs
    }
}

impl Plan {
    /// Sorts the compiled rules into pair rules and the general program, and decides the
    /// fast paths (marking the outputs that read lazy cuts). `n_mu` and `n_cuts` count the
    /// input and output terms.
    pub fn new(
        codes: Vec<RuleCode>,
        rules: &RuleBaseSpec,
        inputs: &[Input],
        outputs: &mut [Output],
        (n_mu, n_cuts): (usize, usize),
    ) -> (Plan, Program) {
        // Rules that read outputs, and activation methods other than `general`, need the rules
        // evaluated one by one in their order.
        let reads_outputs = codes.iter().any(RuleCode::reads_outputs);
        let ordered = rules.activation.is_ordered() || reads_outputs;
        let mut program = Program::new();
        let mut pair_rules = Vec::new();
        for code in codes {
            // `L L And` into a per-term output: the pair fast path.
            if let ([Op::Load(a), Op::Load(b), Op::And], [(o, t)], false, true) = (
                code.ops.as_slice(),
                code.consequents.as_slice(),
                ordered,
                code.plain(),
            ) {
                let out = &outputs[*o as usize];
                if code.weight == 1.0 && out.per_term && rules.conjunction == TNorm::Minimum {
                    pair_rules.push(PairRule {
                        a: *a,
                        b: *b,
                        cut: (out.cut_offset + *t as usize) as u32,
                        threshold: out.threshold,
                    });
                    continue;
                }
            }
            program.push(code);
        }
        let log_cuts =
            program.rules.is_empty() && n_mu <= 256 && inputs.iter().all(|i| i.gaussian.is_some());
        for out in outputs.iter_mut() {
            if let Reader::Set(r) = &mut out.reader {
                r.lazy_cuts = log_cuts && r.reads_logs();
            }
        }
        let lazy_cut = |cut: u32| {
            outputs.iter().any(|o| {
                o.set_reader().is_some_and(|r| r.lazy_cuts)
                    && (o.cut_offset..o.cut_offset + o.terms.len()).contains(&(cut as usize))
            })
        };
        pair_rules.sort_by_key(|r| r.cut);
        let mut pair_groups: Vec<PairGroup> = Vec::new();
        for (i, r) in pair_rules.iter().enumerate() {
            match pair_groups.last_mut() {
                Some(g) if g.cut == r.cut => g.end = i as u32 + 1,
                _ => pair_groups.push(PairGroup {
                    start: i as u32,
                    end: i as u32 + 1,
                    twos: 0,
                    cut: r.cut,
                    threshold: r.threshold,
                    ln_threshold: if r.threshold > 0.0 {
                        ln(r.threshold)
                    } else {
                        f64::NEG_INFINITY
                    },
                    lazy: lazy_cut(r.cut),
                }),
            }
        }
        let mut pair_index = Vec::new();
        for g in &mut pair_groups {
            let rules = &pair_rules[g.start as usize..g.end as usize];
            let ab = |r: &PairRule| [r.a.min(255) as u8, r.b.min(255) as u8];
            for two in rules.chunks(2) {
                let ([a0, b0], [a1, b1]) = (ab(&two[0]), ab(&two[two.len() - 1]));
                pair_index.push([a0, b0, a1, b1]);
            }
            g.twos = rules.len().div_ceil(2) as u32;
        }
        let sets_every_cut = program.rules.is_empty() && pair_groups.len() == n_cuts;
        let blocks = rules.activation.by_blocks(reads_outputs);
        // The weighted outputs read by columns read the block's cuts and activated terms.
        let fires_by_columns = blocks.is_some_and(BlockActivation::fires_by_columns);
        (
            Plan {
                pair_rules,
                pair_groups,
                pair_index,
                log_cuts,
                sets_every_cut,
                blocks,
                weighs_by_columns: fires_by_columns
                    && super::weighted_columns::weighs_by_columns(outputs),
                weighs_formulas: outputs.iter().any(|o| o.enabled && o.weighs_a_formula),
                reads_by_outputs: fires_by_columns
                    && super::weighted_columns::reads_by_outputs(outputs),
                weighs_some_by_columns: fires_by_columns
                    && !super::weighted_columns::weighs_by_columns(outputs)
                    && outputs
                        .iter()
                        .any(super::weighted_columns::weighs_by_columns_alone),
            },
            program,
        )
    }
}
