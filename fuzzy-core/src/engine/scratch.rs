//! The work space of an evaluation, sized once for an engine so that evaluating allocates
//! nothing; it also keeps what fuzzylite engines remember between evaluations.

use super::Engine;
use super::columns::Columns;
use super::defuzzify::SAMPLES;
use super::fuzzify::GAUSS_BLOCK;
use crate::aggregate::envelope::{Envelope, Piece};
use alloc::boxed::Box;
use alloc::vec;
use alloc::vec::Vec;

/// The sizes a scratch needs for an engine.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) struct ScratchShape {
    pub n_mu: usize,
    pub n_cuts: usize,
    pub max_terms: usize,
    pub max_grid: usize,
    pub max_stack: usize,
    /// The most work columns a formula term needs (`Expression::work_columns`).
    pub formula_work: usize,
    pub n_consequents: usize,
    pub n_inputs: usize,
    pub n_outputs: usize,
    pub n_rules: usize,
    /// Whether it holds a block's columns (`Plan::blocks`).
    pub by_blocks: bool,
    /// The rules whose activations a block keeps (all, under `proportional`, `highest`,
    /// `lowest` and `last`: `BlockActivation::keeps_activations`).
    pub block_rules: usize,
}

/// Reusable work space for [`Engine::evaluate`]; make one per thread with [`Engine::scratch`].
/// A clone is a new work space of the same sizes that remembers what this one does (the last
/// outputs, for lock-previous and formulas).
#[derive(Debug)]
pub struct Scratch {
    shape: ScratchShape,
    pub(super) mu: Vec<f64>,
    /// `ln mu`, kept for Gaussian inputs when `Plan::log_cuts` (at most 256 terms, so that a
    /// `u8` index needs no bounds check in the rule loop; then room for a block's padding).
    pub(super) lmu: Box<[f64; 256 + GAUSS_BLOCK]>,
    pub(super) stack: Vec<f64>,
    pub(super) cuts: Vec<f64>,
    /// `ln cuts`, when `Plan::log_cuts`.
    pub(super) lcuts: Vec<f64>,
    pub(super) acts: Vec<(u32, u32, f64)>,
    pub(super) env: Envelope,
    pub(super) buf: Vec<f64>,
    pub(super) kinks: Vec<f64>,
    pub(super) quad: Vec<(f64, f64)>,
    pub(super) pieces: Vec<Piece>,
    /// The inputs as evaluated (clamped where the input says so).
    pub(super) xs: Vec<f64>,
    /// The outputs of the last evaluation (NaN before the first), which formulas read.
    pub(super) values: Vec<f64>,
    /// Each output's last finite value, for `lock_previous`.
    pub(super) previous: Vec<f64>,
    /// Rule activations, for the activation methods that look at all rules first.
    pub(super) rule_acts: Vec<f64>,
    /// The heap of rule indices the highest and lowest activation methods pick from.
    pub(super) rule_heap: Vec<u32>,
    /// One point of a batch, and its outputs ([`Engine::evaluate_batch`]).
    pub(super) point: Vec<f64>,
    pub(super) point_out: Vec<f64>,
    /// A block of points' columns, when the batch runs by blocks (`Plan::blocks`).
    pub(super) cols: Columns,
}

impl Clone for Scratch {
    /// Built anew at its full sizes (a derived clone would keep only the buffers' lengths, and
    /// the lists that must never grow, their capacity, would be too short), then what it
    /// remembers copied.
    fn clone(&self) -> Scratch {
        let mut s = Scratch::new(self.shape);
        s.values.clone_from(&self.values);
        s.previous.clone_from(&self.previous);
        s
    }
}

impl Engine {
    /// Work space sized for this engine.
    pub fn scratch(&self) -> Scratch {
        Scratch::new(self.shape)
    }

    /// Whether a scratch was made for an engine of this shape (its buffers cannot grow).
    #[inline]
    pub(super) fn fits(&self, s: &Scratch) -> bool {
        s.shape == self.shape
    }
}

impl Scratch {
    /// Work space of the sizes `shape` says, remembering nothing yet.
    fn new(shape: ScratchShape) -> Scratch {
        let ScratchShape {
            n_mu,
            n_cuts,
            max_terms,
            max_grid,
            max_stack,
            formula_work,
            n_consequents,
            n_inputs,
            n_outputs,
            n_rules,
            by_blocks,
            block_rules,
        } = shape;
        Scratch {
            shape,
            mu: vec![0.0; n_mu],
            lmu: Box::new([0.0; 256 + GAUSS_BLOCK]),
            lcuts: vec![0.0; n_cuts],
            stack: Vec::with_capacity(max_stack + 1),
            cuts: vec![0.0; n_cuts],
            acts: Vec::with_capacity(n_consequents),
            env: Envelope::with_capacity(max_terms),
            buf: vec![0.0; max_grid],
            kinks: Vec::with_capacity(2 * (4 * max_terms + SAMPLES + 2)),
            quad: Vec::with_capacity(128),
            pieces: Vec::with_capacity(8 * max_terms * max_terms + 16),
            xs: vec![0.0; n_inputs],
            values: vec![f64::NAN; n_outputs],
            previous: vec![f64::NAN; n_outputs],
            rule_acts: vec![0.0; n_rules],
            rule_heap: vec![0; n_rules],
            point: vec![0.0; n_inputs],
            point_out: vec![0.0; n_outputs],
            cols: if by_blocks {
                Columns::new(
                    (n_inputs, n_mu, n_cuts, n_outputs),
                    (n_consequents, block_rules),
                    (max_stack, formula_work),
                )
            } else {
                Columns::default()
            },
        }
    }
}
