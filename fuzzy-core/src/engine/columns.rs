//! The batch a block of points at a time: each step of an evaluation runs over a whole block
//! (a column per input value, term degree, cut and consequent) before the next step, so that
//! the checks and the dispatch of every step are paid once per block instead of once per
//! point, and the loops over the points are plain enough to vectorise.
//!
//! The numbers are [`Engine::evaluate`]'s, bit for bit: every point goes through the same
//! operations in the same order (the degrees by the same shape functions, each rule's fold and
//! each consequent's update in the rule base's order), only interleaved with other points. The
//! outputs are then read point by point by the same defuzzification, from the point's cuts and
//! activated terms gathered out of the columns; or, when every output is weighted, from sums
//! taken over the columns (`engine::weighted_columns`), as a hybrid engine's weighted outputs
//! are too, its others read point by point.
//!
//! A rule base whose activation method fires in the rule base's order (`general`,
//! `proportional`, `threshold`, `first`) fires by blocks, the all-Gaussian path
//! (`Plan::log_cuts`) on the logs of the degrees. Under `highest`, `lowest` and `last`, which
//! fire in another order, the block computes every rule's activation and each point picks and
//! fires its rules (under `last` unless a rule reads an output: `Plan::blocks`). (No input term is a
//! formula, which would read the last outputs before the point before is read: the engine
//! refuses those.) Any other engine, and any block that holds a non-finite input (whose error
//! must name its point), runs point by point.

use super::batch::write_point;
use super::weighted_columns::weighs_by_columns_alone;
use super::{Engine, Scratch};
use crate::activation::BlockActivation;
use crate::error::Result;
use crate::math::{fmax, fmin};
use crate::norm::TNorm;
use crate::rule::program::{Op, ProgramRule, RuleBody};
use alloc::vec;
use alloc::vec::Vec;

/// Points per block: a column is 256 bytes, so a block of a few hundred terms stays in L1/L2.
pub(super) const BLOCK: usize = 32;

/// A block's columns, `[index * BLOCK + point]`.
#[derive(Clone, Debug, Default)]
pub(super) struct Columns {
    /// Each input's value as evaluated (checked, clamped).
    pub(super) xs: Vec<f64>,
    /// Each input term's degree.
    pub(super) mu: Vec<f64>,
    /// Each input term's degree's log (the all-Gaussian path).
    pub(super) lmu: Vec<f64>,
    /// Each output term's cut.
    pub(super) cuts: Vec<f64>,
    /// Each output term's cut's log (the all-Gaussian path).
    pub(super) lcuts: Vec<f64>,
    /// Each consequent's activation as it enters the list of activated terms, NaN where it
    /// does not.
    pub(super) acts: Vec<f64>,
    /// The rule being folded (and a pair group's second running maximum).
    pub(super) rule: Vec<f64>,
    pub(super) rule2: Vec<f64>,
    /// The activation a rule's consequent hands on to the next (fuzzylite's hedges).
    pub(super) carried: Vec<f64>,
    /// The activation a rule fires with under the activation method (0 where it does not).
    pub(super) picked: Vec<f64>,
    /// Per point, what the method counts over the rules: the sum of their activations
    /// (`proportional`), or how many have fired (`first`).
    pub(super) tally: Vec<f64>,
    /// Each rule's activation (`proportional`, which looks at all of them first, and the
    /// methods that pick at each point: `BlockActivation::keeps_activations`).
    pub(super) memo: Vec<f64>,
    /// The stack interpreter's columns.
    pub(super) stack: Vec<f64>,
    /// Each weighted output's reading (not written for an output read at each point), and
    /// whether a rule fired into it as fuzzylite 6.0 counts it (an activation listed; under
    /// the other semantics a cut raised, which is all `weighted_columns::fired` then asks)
    /// (`engine::weighted_columns`).
    pub(super) readings: Vec<Option<f64>>,
    pub(super) listed: Vec<bool>,
    /// Per output, whether its `readings` are the block's (`Plan::weighs_some_by_columns`).
    pub(super) weighed: Vec<bool>,
    /// A formula's values over the block, and the work space of its evaluation
    /// (`Expression::eval_columns`), when outputs are read by columns.
    pub(super) zs: Vec<f64>,
    pub(super) work: Vec<f64>,
    /// What the scratch remembers (`values`, then `previous`) before a block read output by
    /// output.
    pub(super) remembered: Vec<f64>,
}

impl Columns {
    /// Columns for `n_inputs` inputs, `n_mu` input terms, `n_cuts` output terms,
    /// `n_outputs` outputs and `n_consequents` consequents, the activations of `memo_rules`
    /// rules, a stack of `max_stack` and `formula_work` columns for the formulas.
    pub fn new(
        (n_inputs, n_mu, n_cuts, n_outputs): (usize, usize, usize, usize),
        (n_consequents, memo_rules): (usize, usize),
        (max_stack, formula_work): (usize, usize),
    ) -> Columns {
        Columns {
            xs: vec![0.0; n_inputs * BLOCK],
            mu: vec![0.0; n_mu * BLOCK],
            lmu: vec![0.0; n_mu * BLOCK],
            cuts: vec![0.0; n_cuts * BLOCK],
            lcuts: vec![0.0; n_cuts * BLOCK],
            acts: vec![f64::NAN; n_consequents * BLOCK],
            rule: vec![0.0; BLOCK],
            rule2: vec![0.0; BLOCK],
            carried: vec![0.0; BLOCK],
            picked: vec![0.0; BLOCK],
            tally: vec![0.0; BLOCK],
            memo: vec![0.0; memo_rules * BLOCK],
            stack: vec![0.0; (max_stack + 1) * BLOCK],
            readings: vec![None; n_outputs * BLOCK],
            listed: vec![false; n_outputs * BLOCK],
            weighed: vec![false; n_outputs],
            zs: vec![0.0; BLOCK],
            work: vec![0.0; formula_work * BLOCK],
            remembered: Vec::with_capacity(2 * n_outputs),
        }
    }
}

impl Engine {
    /// Evaluates points `start..start + m` (`m <= BLOCK`) of a batch a block at a time, the
    /// rules under `method` (`Plan::blocks`), into `outputs` (`values` the point's outputs as
    /// the scratch holds them). `Ok(false)`, with
    /// nothing evaluated, when an input of the block is not finite: the caller then evaluates
    /// the block point by point, which names the point.
    pub(super) fn evaluate_block(
        &self,
        method: BlockActivation,
        inputs: &[&[f64]],
        outputs: &mut [&mut [f64]],
        (start, m): (usize, usize),
        values: &mut [f64],
        s: &mut Scratch,
    ) -> Result<bool> {
        let range = start..start + m;
        if inputs
            .iter()
            .any(|c| c[range.clone()].iter().any(|x| !x.is_finite()))
        {
            return Ok(false);
        }
        let mut cols = core::mem::take(&mut s.cols);
        self.fuzzify_block(inputs, range, &mut cols, s);
        self.activate_block(method, &mut cols, m);
        let result = self.read_block(method, outputs, (start, m), values, &mut cols, s);
        s.cols = cols;
        result.map(|()| true)
    }

    /// The inputs (clamped where the input says so) and every term's degree that a rule reads,
    /// for the block.
    fn fuzzify_block(
        &self,
        inputs: &[&[f64]],
        range: core::ops::Range<usize>,
        cols: &mut Columns,
        s: &mut Scratch,
    ) {
        let m = range.len();
        for (i, (v, c)) in self.inputs.iter().zip(inputs).enumerate() {
            let xs = &mut cols.xs[i * BLOCK..i * BLOCK + m];
            if v.clamp {
                for (x, &x0) in xs.iter_mut().zip(&c[range.clone()]) {
                    *x = fmin(fmax(x0, v.lo), v.hi);
                }
            } else {
                xs.copy_from_slice(&c[range.clone()]);
            }
            let terms = v.offset * BLOCK..(v.offset + v.terms.len()) * BLOCK;
            let xs = &cols.xs[i * BLOCK..i * BLOCK + m];
            if self.plan.log_cuts {
                self.log_columns(i, xs, &mut cols.lmu[terms], BLOCK);
            } else {
                self.degree_columns(i, xs, &mut cols.mu[terms], BLOCK, s);
            }
        }
    }

    /// Every cut and activated term of the block, as `Engine::activate` computes them for
    /// each point: the pair rules first, then the program's rules in order under the
    /// activation `method` (so that a rule reading an output's activation reads, at each
    /// point, what the rules before it left; `Activation::run` for one point). Under
    /// `BlockActivation::AtEachPoint`, only every rule's activation (`Columns::memo`): each
    /// point then fires its own (`Engine::activate_kept`).
    fn activate_block(&self, method: BlockActivation, cols: &mut Columns, m: usize) {
        let Columns {
            mu,
            lmu,
            cuts,
            lcuts,
            acts,
            rule,
            rule2,
            carried,
            picked,
            tally,
            memo,
            stack,
            ..
        } = cols;
        let col = |k: usize| k * BLOCK..k * BLOCK + m;
        if self.plan.log_cuts {
            // Only pair rules (`Plan::log_cuts`).
            return self.activate_logs_block(lmu, (cuts, lcuts), (rule, rule2), m);
        }
        if !self.plan.sets_every_cut {
            cuts.fill(0.0);
        }
        for g in &self.plan.pair_groups {
            let best = &mut rule[..m];
            best.fill(0.0);
            for r in &self.plan.pair_rules[g.start as usize..g.end as usize] {
                let (a, b) = (&mu[col(r.a as usize)], &mu[col(r.b as usize)]);
                for ((best, &a), &b) in best.iter_mut().zip(a).zip(b) {
                    let v = fmin(a, b);
                    if v >= g.threshold {
                        *best = fmax(*best, v);
                    }
                }
            }
            cuts[col(g.cut as usize)].copy_from_slice(best);
        }
        let rules = &self.program.rules;
        // The consequents' columns of activations, in the rule base's order.
        let mut k = 0;
        let mut fire = |r: &ProgramRule, a: &[f64], cuts: &mut [f64], k: &mut usize| {
            self.fire_rule_columns(r, a, (cuts, acts, carried), k, m);
        };
        let (picked, tally) = (&mut picked[..m], &mut tally[..m]);
        match method {
            BlockActivation::General => {
                for r in rules {
                    let a = self.rule_columns(r, (mu, cuts), stack, rule, m);
                    fire(r, a, cuts, &mut k);
                }
            }
            BlockActivation::Threshold { comparison, value } => {
                for r in rules {
                    let a = self.rule_columns(r, (mu, cuts), stack, rule, m);
                    for (p, &a) in picked.iter_mut().zip(a) {
                        *p = if comparison.holds(a, value) { a } else { 0.0 };
                    }
                    fire(r, picked, cuts, &mut k);
                }
            }
            BlockActivation::First {
                rules: most,
                threshold,
            } => {
                tally.fill(0.0);
                for r in rules {
                    let a = self.rule_columns(r, (mu, cuts), stack, rule, m);
                    for ((p, fired), &a) in picked.iter_mut().zip(tally.iter_mut()).zip(a) {
                        let picks =
                            *fired < most && self.reaches_firing_threshold(a) && a >= threshold;
                        *fired += if picks { 1.0 } else { 0.0 };
                        *p = if picks { a } else { 0.0 };
                    }
                    fire(r, picked, cuts, &mut k);
                }
            }
            BlockActivation::AtEachPoint => {
                // Fired at each point (`Engine::activate_kept`).
                for (i, r) in rules.iter().enumerate() {
                    let a = self.rule_columns(r, (mu, cuts), stack, rule, m);
                    memo[col(i)].copy_from_slice(a);
                }
            }
            BlockActivation::Proportional => {
                // Every activation first (the rules read the cuts before any fires), summed in
                // the rule base's order; then each rule with its share, where the sum is
                // positive (else none fires).
                tally.fill(0.0);
                for (i, r) in rules.iter().enumerate() {
                    let a = self.rule_columns(r, (mu, cuts), stack, rule, m);
                    let kept = &mut memo[col(i)];
                    kept.copy_from_slice(a);
                    for (sum, &a) in tally.iter_mut().zip(&*kept) {
                        *sum += a;
                    }
                }
                for (i, r) in rules.iter().enumerate() {
                    for ((p, &a), &sum) in picked.iter_mut().zip(&memo[col(i)]).zip(&*tally) {
                        *p = if sum > 0.0 { a / sum } else { 0.0 };
                    }
                    fire(r, picked, cuts, &mut k);
                }
            }
        }
    }

    /// Rule `r`'s activation at each of the block's `m` points, as `Program::activation`
    /// computes it: its antecedent over the degrees (and the cuts so far), times its weight;
    /// into `rule`, or the degree's own column for one antecedent of weight 1.
    #[inline(always)]
    fn rule_columns<'c>(
        &self,
        r: &ProgramRule,
        (mu, cuts): (&'c [f64], &[f64]),
        stack: &mut [f64],
        rule: &'c mut [f64],
        m: usize,
    ) -> &'c [f64] {
        let col = |k: usize| k * BLOCK..k * BLOCK + m;
        let (body, weight) = self.program.body(r);
        match body {
            // One antecedent, weight 1: the activation is the degree itself.
            RuleBody::Conjunction(&[only]) if weight == 1.0 => &mu[col(only as usize)],
            body => {
                let a = &mut rule[..m];
                match body {
                    RuleBody::Conjunction(loads) => {
                        a.copy_from_slice(&mu[col(loads[0] as usize)]);
                        for &l in &loads[1..] {
                            let b = &mu[col(l as usize)];
                            match self.conjunction {
                                TNorm::Minimum => {
                                    for (a, &b) in a.iter_mut().zip(b) {
                                        *a = fmin(*a, b);
                                    }
                                }
                                t => t.accumulate_slice(a, b, self.tolerance),
                            }
                        }
                    }
                    RuleBody::Program(ops) => self.run_columns(ops, (mu, cuts), stack, a),
                }
                // Times 1, every activation is itself (a NaN stays NaN, which never fires).
                if weight != 1.0 {
                    for a in a.iter_mut() {
                        *a *= weight;
                    }
                }
                a
            }
        }
    }

    /// `Engine::trigger` at each point: rule `r`'s consequents fired with activation `a`
    /// (each one's hedges on it, fuzzylite handing the hedged one on to the next), into their
    /// cuts and their columns of `acts` from `k` on; without hedges, every consequent
    /// receives `a`. (Not inlined: one copy for every activation method, in which the
    /// consequents' loops inline their firing, where in each method's loop they would not.)
    #[inline(never)]
    fn fire_rule_columns(
        &self,
        r: &ProgramRule,
        a: &[f64],
        (cuts, acts, carried): (&mut [f64], &mut [f64], &mut [f64]),
        k: &mut usize,
        m: usize,
    ) {
        let col = |k: usize| k * BLOCK..k * BLOCK + m;
        if self.program.consequents(r).all(|(_, h)| h.is_empty()) {
            for (&(o, t), _) in self.program.consequents(r) {
                let out = &self.outputs[o as usize];
                let cut = &mut cuts[col(out.cut_offset + t as usize)];
                let listed = &mut acts[col(*k)];
                *k += 1;
                self.fire_columns::<false>(out, (a, &mut [], &[]), cut, listed);
            }
            return;
        }
        carried[..m].copy_from_slice(a);
        for (&(o, t), hedges) in self.program.consequents(r) {
            let out = &self.outputs[o as usize];
            let cut = &mut cuts[col(out.cut_offset + t as usize)];
            let listed = &mut acts[col(*k)];
            *k += 1;
            self.fire_columns::<true>(out, (a, &mut carried[..m], hedges), cut, listed);
        }
    }

    /// One consequent of a rule into `out` at each point, as `Engine::trigger` fires it: from
    /// the rule's activation `a` (`carried` the one fuzzylite hands on, when `HEDGED`, with
    /// the consequent's `hedges`; else, without hedges, every consequent's is `a`), into its
    /// term's `cut` and the list (`listed`, NaN where it does not enter).
    #[inline(always)]
    fn fire_columns<const HEDGED: bool>(
        &self,
        out: &super::output::Output,
        (a, carried, hedges): (&[f64], &mut [f64], &[crate::hedge::Hedge]),
        cut: &mut [f64],
        listed: &mut [f64],
    ) {
        let hedges = if HEDGED { hedges } else { &[] };
        let fire = |a: f64, carried: &mut f64, c: &mut f64, listed: &mut f64| {
            *listed = f64::NAN;
            if !self.rule_fires(a) {
                return;
            }
            let Some(a) = self.consequent_activation(a, carried, hedges, out) else {
                return;
            };
            if self.fire_into(out, c, a) {
                *listed = a;
            }
        };
        if HEDGED {
            for (((&a, carried), c), listed) in a
                .iter()
                .zip(carried.iter_mut())
                .zip(cut.iter_mut())
                .zip(listed.iter_mut())
            {
                fire(a, carried, c, listed);
            }
        } else {
            // No hedges: what fuzzylite hands on is the rule's activation.
            for ((&a, c), listed) in a.iter().zip(cut.iter_mut()).zip(listed.iter_mut()) {
                let mut carried = a;
                fire(a, &mut carried, c, listed);
            }
        }
    }

    /// The all-Gaussian pair rules on the logs of the degrees, as `Engine::activate` runs them
    /// for each point: per group, two running maxima over its `[a0, b0, a1, b1]` entries, then
    /// their maximum, in that order (`fmax` keeps one of two equal zeros by order); then the
    /// cut and its log, lazily or not, against the threshold.
    fn activate_logs_block(
        &self,
        lmu: &[f64],
        (cuts, lcuts): (&mut [f64], &mut [f64]),
        (l0, l1): (&mut [f64], &mut [f64]),
        m: usize,
    ) {
        let col = |k: usize| k * BLOCK..k * BLOCK + m;
        if !self.plan.sets_every_cut {
            cuts.fill(0.0);
            lcuts.fill(f64::NEG_INFINITY);
        }
        let mut rest = &self.plan.pair_index[..];
        for g in &self.plan.pair_groups {
            let Some((pairs, tail)) = rest.split_at_checked(g.twos as usize) else {
                break;
            };
            rest = tail;
            let (l0, l1) = (&mut l0[..m], &mut l1[..m]);
            l0.fill(f64::NEG_INFINITY);
            l1.fill(f64::NEG_INFINITY);
            for &[a0, b0, a1, b1] in pairs {
                let (a0, b0) = (&lmu[col(a0 as usize)], &lmu[col(b0 as usize)]);
                let (a1, b1) = (&lmu[col(a1 as usize)], &lmu[col(b1 as usize)]);
                for (l, (&a, &b)) in l0.iter_mut().zip(a0.iter().zip(b0)) {
                    *l = fmax(*l, fmin(a, b));
                }
                for (l, (&a, &b)) in l1.iter_mut().zip(a1.iter().zip(b1)) {
                    *l = fmax(*l, fmin(a, b));
                }
            }
            let cut = g.cut as usize;
            let (cut_col, lcut_col) = (&mut cuts[col(cut)], &mut lcuts[col(cut)]);
            for (((c, lc), &l0), &l1) in cut_col
                .iter_mut()
                .zip(lcut_col.iter_mut())
                .zip(&*l0)
                .zip(&*l1)
            {
                (*c, *lc) = g.cut_and_log(fmax(l0, l1));
            }
        }
    }

    /// The stack interpreter (`rule::program`'s `run`) on columns: `ops` over the block's
    /// degrees and cuts so far, the top of the stack into `out`. The stack's depth at each
    /// step is the program's, whatever the numbers, so every point takes the same steps.
    fn run_columns(
        &self,
        ops: &[Op],
        (mu, cuts): (&[f64], &[f64]),
        stack: &mut [f64],
        out: &mut [f64],
    ) {
        let m = out.len();
        let (and, or, eps) = (self.conjunction, self.disjunction, self.tolerance);
        let mut depth = 0;
        for op in ops {
            match *op {
                Op::Load(i) | Op::LoadCut(i) => {
                    let from = if matches!(op, Op::Load(_)) { mu } else { cuts };
                    let i = i as usize * BLOCK;
                    stack[depth * BLOCK..depth * BLOCK + m].copy_from_slice(&from[i..i + m]);
                    depth += 1;
                }
                Op::Zero => {
                    stack[depth * BLOCK..depth * BLOCK + m].fill(0.0);
                    depth += 1;
                }
                Op::Hedge(h) => {
                    if let Some(d) = depth.checked_sub(1) {
                        for v in &mut stack[d * BLOCK..d * BLOCK + m] {
                            *v = h.apply(*v);
                        }
                    }
                }
                Op::Not => {
                    if let Some(d) = depth.checked_sub(1) {
                        for v in &mut stack[d * BLOCK..d * BLOCK + m] {
                            *v = 1.0 - *v;
                        }
                    }
                }
                Op::And | Op::Or => {
                    // `b` popped (0 from an empty stack), folded into the new top if any.
                    let Some(d) = depth.checked_sub(1) else {
                        continue;
                    };
                    depth = d;
                    let Some(top) = d.checked_sub(1) else {
                        continue;
                    };
                    let (lower, upper) = stack.split_at_mut(d * BLOCK);
                    let (a, b) = (&mut lower[top * BLOCK..top * BLOCK + m], &upper[..m]);
                    if matches!(op, Op::And) {
                        and.accumulate_slice(a, b, eps);
                    } else {
                        or.accumulate_slice(a, b, eps);
                    }
                }
            }
        }
        match depth.checked_sub(1) {
            Some(d) => out.copy_from_slice(&stack[d * BLOCK..d * BLOCK + m]),
            None => out.fill(0.0),
        }
    }

    /// Each point's outputs: read output after output over the block where the outputs allow
    /// it (`Plan::reads_by_outputs`), else weighted by columns where they allow that
    /// (`Plan::weighs_by_columns`), else read by `Engine::defuzzify` from the point's inputs,
    /// cuts and activated terms gathered out of the columns, a hybrid engine's weighted outputs
    /// from the block's columns all the same (`Plan::weighs_some_by_columns`).
    fn read_block(
        &self,
        method: BlockActivation,
        outputs: &mut [&mut [f64]],
        (start, m): (usize, usize),
        values: &mut [f64],
        cols: &mut Columns,
        s: &mut Scratch,
    ) -> Result<()> {
        if self.plan.reads_by_outputs {
            // What the engine remembers, kept: if an output has no value at a point, the block
            // is read again point by point from here, for the error to name that point.
            cols.remembered.clear();
            cols.remembered.extend_from_slice(&s.values);
            cols.remembered.extend_from_slice(&s.previous);
            if self
                .read_by_outputs(outputs, (start, m), values, cols, s)
                .is_ok()
            {
                return Ok(());
            }
            let (v, p) = cols.remembered.split_at(s.values.len());
            s.values.copy_from_slice(v);
            s.previous.copy_from_slice(p);
            // No number of the abandoned reading stays where the points from the failing one
            // on are not written.
            for column in outputs.iter_mut() {
                if let Some(c) = column.get_mut(start..start + m) {
                    c.fill(f64::NAN);
                }
            }
        }
        if self.plan.weighs_by_columns && self.weigh_block(cols, m) {
            return if self.plan.weighs_formulas {
                self.read_weighed_block::<true>(outputs, (start, m), values, cols, s)
            } else {
                self.read_weighed_block::<false>(outputs, (start, m), values, cols, s)
            };
        }
        if self.plan.weighs_some_by_columns {
            for (o, out) in self.outputs.iter().enumerate() {
                cols.weighed[o] =
                    weighs_by_columns_alone(out) && self.weigh_output(o, cols, m, None);
            }
        }
        let consequents = self.program.all_consequents();
        let fired_by_columns = method.fires_by_columns();
        for p in 0..m {
            for (i, x) in s.xs.iter_mut().enumerate() {
                *x = cols.xs[i * BLOCK + p];
            }
            if !fired_by_columns {
                // The point's rules picked and fired from their activations.
                for (i, a) in s.rule_acts.iter_mut().enumerate() {
                    *a = cols.memo[i * BLOCK + p];
                }
                self.activate_kept(s);
                let evaluated = self.defuzzify(values, s);
                write_point(evaluated, start + p, values, outputs)?;
                continue;
            }
            for (c, v) in s.cuts.iter_mut().enumerate() {
                *v = cols.cuts[c * BLOCK + p];
            }
            if self.plan.log_cuts {
                for (c, v) in s.lcuts.iter_mut().enumerate() {
                    *v = cols.lcuts[c * BLOCK + p];
                }
            }
            s.acts.clear();
            for (k, &(o, t)) in consequents.iter().enumerate() {
                let a = cols.acts[k * BLOCK + p];
                // One place per consequent (`Engine::scratch`): the guard keeps it so.
                if !a.is_nan() && s.acts.len() < s.acts.capacity() {
                    s.acts.push((o, t, a));
                }
            }
            let evaluated = if self.plan.weighs_some_by_columns {
                // A hybrid engine: its weighted outputs read what `weigh_output` left.
                self.defuzzify_from(
                    values,
                    s,
                    |o, s| self.fired(o, s),
                    |o, s| {
                        if cols.weighed[o] {
                            cols.readings[o * BLOCK + p]
                        } else {
                            self.read(o, s)
                        }
                    },
                )
            } else {
                self.defuzzify(values, s)
            };
            write_point(evaluated, start + p, values, outputs)?;
        }
        Ok(())
    }
}
