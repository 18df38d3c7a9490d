//! The aggregated output set: every activated consequent term, shaped by the implication and
//! combined by the aggregation, `S_k T(a_k, mu_k(x))`.
//!
//! [`AggregatedSet`] is the set of one output in one evaluation, read point by point (the
//! quadrature, the grid sums of shapes without a closed form). The faster readings live beside
//! it: [`envelope`] walks the set exactly as pieces of elementary functions ([`segment`]) when
//! the aggregation is the maximum and the terms are Gaussian or piecewise linear,
//! [`equal_width`] does so in linear time for Gaussians of one width, [`grid`] sums a walked set
//! on an integration grid from running sums, and [`quadrature`] integrates any other set.

pub(crate) mod cells;
pub(crate) mod envelope;
pub(crate) mod equal_width;
pub(crate) mod grid;
pub(crate) mod quadrature;
pub(crate) mod segment;

use crate::math::{fmax, fmin};
use crate::membership::MembershipFunction;
use crate::norm::{SNorm, TNorm};
use grid::Grid;

/// Which terms an evaluation activated, and how strongly.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Activated<'a> {
    /// Max aggregation: the rules into one term reduce to one cut per term (`<= 0`: inactive).
    PerTerm(&'a [f64]),
    /// Any other aggregation: every `(output, term, activation)` fired in the evaluation, in
    /// order; those of `output` are combined by `aggregation`.
    Each {
        /// The output's index.
        output: u32,
        /// The activations of every output.
        acts: &'a [(u32, u32, f64)],
        /// How they combine.
        aggregation: SNorm,
    },
}

/// The aggregated set of one output in one evaluation.
#[derive(Clone, Copy, Debug)]
pub(crate) struct AggregatedSet<'a> {
    /// The output's terms.
    pub terms: &'a [MembershipFunction],
    /// How an activation shapes its term.
    pub implication: TNorm,
    /// What fired.
    pub activated: Activated<'a>,
    /// The norms' comparisons' tolerance (fuzzylite's 1e-6, else 0).
    pub tolerance: f64,
}

impl AggregatedSet<'_> {
    /// Calls `f(term, activation)` for every activation that enters the set, in order.
    #[inline]
    pub fn for_each_activation(&self, mut f: impl FnMut(usize, f64)) {
        match self.activated {
            Activated::PerTerm(cuts) => {
                for (k, &c) in cuts.iter().enumerate() {
                    if c > 0.0 {
                        f(k, c);
                    }
                }
            }
            Activated::Each { output, acts, .. } => {
                for &(o, t, a) in acts {
                    if o == output {
                        f(t as usize, a);
                    }
                }
            }
        }
    }

    /// Whether anything fired into the set.
    pub fn fired(&self) -> bool {
        let mut any = false;
        self.for_each_activation(|_, _| any = true);
        any
    }

    /// Whether term `k` is activated.
    pub fn is_active(&self, k: usize) -> bool {
        let mut active = false;
        self.for_each_activation(|t, _| active |= t == k);
        active
    }

    /// The largest activation (0 when none).
    pub fn largest_activation(&self) -> f64 {
        let mut largest = 0.0;
        self.for_each_activation(|_, a| largest = fmax(largest, a));
        largest
    }

    /// The set at `x`, the degree of each term given by `degree(k)`. (The two kinds of
    /// activation each have their loop: with per-term cuts the aggregation is max, known here.)
    #[inline(always)]
    fn value_with(&self, degree: impl Fn(usize) -> f64) -> f64 {
        let implication = self.implication;
        let mut v = 0.0;
        match self.activated {
            Activated::PerTerm(cuts) => {
                for (k, &c) in cuts.iter().enumerate() {
                    if c > 0.0 {
                        v = fmax(v, implication.apply_within(c, degree(k), self.tolerance));
                    }
                }
            }
            Activated::Each {
                output,
                acts,
                aggregation,
            } => {
                for &(o, t, a) in acts {
                    if o == output {
                        let m = implication.apply_within(a, degree(t as usize), self.tolerance);
                        v = aggregation.apply_within(v, m, self.tolerance);
                    }
                }
            }
        }
        v
    }

    /// The set at any `x`.
    #[inline]
    pub fn value(&self, x: f64) -> f64 {
        self.value_with(|k| self.terms[k].degree(x))
    }

    /// The set at point `i` of the grid on which the terms were sampled.
    #[inline]
    pub fn grid_value(&self, g: &Grid, i: usize) -> f64 {
        self.value_with(|k| g.tab[k * g.n + i])
    }

    /// The set on the whole grid, into `e` (one pass over the grid per activation).
    pub fn fill_grid(&self, g: &Grid, e: &mut [f64]) {
        let n = g.n;
        let row = |k: usize| &g.tab[k * n..(k + 1) * n];
        match self.activated {
            Activated::PerTerm(cuts) => {
                // The first active term writes the set (max with 0), the others fold into it.
                let mut empty = true;
                for (k, &c) in cuts.iter().enumerate() {
                    if c > 0.0 {
                        if empty {
                            max_of_shaped::<true>(e, row(k), c, self.implication, self.tolerance);
                        } else {
                            max_of_shaped::<false>(e, row(k), c, self.implication, self.tolerance);
                        }
                        empty = false;
                    }
                }
                if empty {
                    e.fill(0.0);
                }
            }
            Activated::Each {
                output,
                acts,
                aggregation,
            } => {
                e.fill(0.0);
                // The implication and the aggregation in one pass, both norms chosen once.
                for &(o, t, a) in acts {
                    if o == output {
                        let row = row(t as usize);
                        aggregation.accumulate_implied(self.implication, a, e, row, self.tolerance);
                    }
                }
            }
        }
    }

    /// Which formula the set follows at `x`: the term on top and whether it is clipped (max
    /// aggregation), or which activated terms are clipped (other aggregations). Where it
    /// changes, the set has a kink.
    pub fn state(&self, x: f64) -> u64 {
        match self.activated {
            Activated::PerTerm(cuts) => {
                let (mut best, mut arg, mut clipped) = (f64::NEG_INFINITY, 0u64, false);
                for (k, &c) in cuts.iter().enumerate() {
                    if c > 0.0 {
                        let mu = self.terms[k].degree(x);
                        let v = self.implication.apply_within(c, mu, self.tolerance);
                        if v > best {
                            (best, arg, clipped) = (v, k as u64, mu > c);
                        }
                    }
                }
                arg << 1 | clipped as u64
            }
            Activated::Each { output, acts, .. } => {
                let mut state = 0u64;
                for (i, &(o, t, a)) in acts.iter().enumerate() {
                    if o == output && self.terms[t as usize].degree(x) > a {
                        state ^= 1 << (i % 64);
                    }
                }
                state
            }
        }
    }
}

/// `e = max(e, T(c, row))`, point by point, with the usual t-norms' loops written out; with
/// `FIRST`, `e = max(0, T(c, row))` (the set so far is empty: `e` is not read).
#[inline]
pub(super) fn max_of_shaped<const FIRST: bool>(
    e: &mut [f64],
    row: &[f64],
    c: f64,
    implication: TNorm,
    tolerance: f64,
) {
    let before = |v: f64| if FIRST { 0.0 } else { v };
    match implication {
        TNorm::Minimum => {
            for (v, &m) in e.iter_mut().zip(row) {
                *v = fmax(before(*v), fmin(c, m));
            }
        }
        TNorm::Product => {
            for (v, &m) in e.iter_mut().zip(row) {
                *v = fmax(before(*v), c * m);
            }
        }
        t => {
            for (v, &m) in e.iter_mut().zip(row) {
                *v = fmax(before(*v), t.apply_within(c, m, tolerance));
            }
        }
    }
}
