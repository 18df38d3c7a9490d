//! The second step of an evaluation: the rules' activations, fired into the output terms' cuts
//! (max aggregation: one cut per term) or into the list of activated terms (any other
//! aggregation). Pair rules go first, grouped by cut; the general program then runs under the
//! rule base's activation method.

use super::fuzzify::GAUSS_BLOCK;
use super::output::Reader;
use super::{Engine, Scratch};
use crate::activation::Rules;
use crate::math::{fmax, fmin};
use crate::rule::program::ProgramRule;

impl Engine {
    /// Computes every cut (and activated term) from the memberships.
    #[inline]
    pub(super) fn activate(&self, s: &mut Scratch) {
        let plan = &self.plan;
        self.clear_activation(s);
        let mu: &[f64] = &s.mu;
        // Pair rules are sorted by the cut they raise: each cut is a running max in a register.
        let (lmu, cuts, lcuts): (&[f64; 256 + GAUSS_BLOCK], &mut [f64], &mut [f64]) =
            (&s.lmu, &mut s.cuts, &mut s.lcuts);
        if plan.log_cuts {
            let mut rest = &plan.pair_index[..];
            for g in &plan.pair_groups {
                // exp is monotone: the max of the mins of the logs is the log of the cut. A
                // rule below the threshold never decides the max unless every rule is below it.
                let Some((pairs, tail)) = rest.split_at_checked(g.twos as usize) else {
                    break;
                };
                rest = tail;
                // Two running maxima, to halve the chain of dependent max instructions.
                let (mut l0, mut l1) = (f64::NEG_INFINITY, f64::NEG_INFINITY);
                for &[a0, b0, a1, b1] in pairs {
                    l0 = fmax(l0, fmin(lmu[a0 as usize], lmu[b0 as usize]));
                    l1 = fmax(l1, fmin(lmu[a1 as usize], lmu[b1 as usize]));
                }
                let cut = g.cut as usize;
                (cuts[cut], lcuts[cut]) = g.cut_and_log(fmax(l0, l1));
            }
        } else {
            for g in &plan.pair_groups {
                let mut best = 0.0;
                for r in &plan.pair_rules[g.start as usize..g.end as usize] {
                    let v = fmin(mu[r.a as usize], mu[r.b as usize]);
                    if v >= g.threshold {
                        best = fmax(best, v);
                    }
                }
                cuts[g.cut as usize] = best;
            }
        }
        self.run_rules::<false>(s);
    }

    /// No cut raised and no term activated yet (the cuts need no clearing when the pair rules
    /// write every one).
    #[inline(always)]
    fn clear_activation(&self, s: &mut Scratch) {
        if !self.plan.sets_every_cut {
            s.cuts.fill(0.0);
            s.lcuts.fill(f64::NEG_INFINITY);
        }
        s.acts.clear();
    }

    /// The activation method over the rules, their activations computed or (`KEPT`) kept.
    #[inline(always)]
    fn run_rules<const KEPT: bool>(&self, s: &mut Scratch) {
        self.activation
            .run(&mut EngineRules::<KEPT> { engine: self, s }, |a| {
                self.reaches_firing_threshold(a)
            });
    }

    /// Whether activation `a` counts for the methods that pick rules by it (`first`, `last`,
    /// `highest`, `lowest`): positive and at least the firing threshold.
    #[inline(always)]
    pub(super) fn reaches_firing_threshold(&self, a: f64) -> bool {
        a > 0.0 && a >= self.firing_threshold
    }

    /// [`Engine::activate`] from the rules' activations in `s.rule_acts`, which a block of
    /// points computed (`BlockActivation::AtEachPoint`: no pair rules, and the activations
    /// read no cut the rules fire before them): the activation method picks the rules and
    /// fires them, as it does from activations it computes.
    pub(super) fn activate_kept(&self, s: &mut Scratch) {
        self.clear_activation(s);
        self.run_rules::<true>(s);
    }

    /// A rule's activation: its antecedent times its weight.
    #[inline]
    fn rule_activation(&self, r: &ProgramRule, s: &mut Scratch) -> f64 {
        self.program.activation(
            r,
            &s.mu,
            &s.cuts,
            &mut s.stack,
            (self.conjunction, self.disjunction, self.tolerance),
        )
    }

    /// Fires a rule with activation `a` into its consequents' cuts (and, for aggregations other
    /// than max, into the list of activated terms).
    #[inline]
    fn trigger(&self, r: &ProgramRule, a: f64, s: &mut Scratch) {
        if !self.rule_fires(a) {
            return;
        }
        let mut carried = a;
        for (&(o, t), hedges) in self.program.consequents(r) {
            let out = &self.outputs[o as usize];
            let Some(a) = self.consequent_activation(a, &mut carried, hedges, out) else {
                continue;
            };
            let listed = self.fire_into(out, &mut s.cuts[out.cut_offset + t as usize], a);
            // The scratch holds one place per consequent (`Engine::scratch`), so the guard
            // only keeps the push from allocating.
            debug_assert!(!listed || s.acts.len() < s.acts.capacity());
            if listed && s.acts.len() < s.acts.capacity() {
                s.acts.push((o, t, a));
            }
        }
    }

    /// Whether a rule of activation `a` fires at all (fuzzylite: from its firing threshold on).
    #[inline(always)]
    pub(super) fn rule_fires(&self, a: f64) -> bool {
        a > 0.0 && !(self.fuzzylite && a < self.firing_threshold)
    }

    /// The activation a consequent with `hedges` into `out` receives from a rule of activation
    /// `a`, `None` when it does not enter: consequent hedges change the activation the term
    /// receives (as fuzzylite), and fuzzylite hands the hedged activation on to the next
    /// conclusion (`Consequent::modify`), through `carried` (the rule's activation at first).
    #[inline(always)]
    pub(super) fn consequent_activation(
        &self,
        a: f64,
        carried: &mut f64,
        hedges: &[crate::hedge::Hedge],
        out: &super::output::Output,
    ) -> Option<f64> {
        let start = if self.fuzzylite { *carried } else { a };
        let a = hedges.iter().rev().fold(start, |v, h| h.apply(v));
        *carried = a;
        // fuzzylite checks the rule's activation only: a hedged one below its threshold still
        // enters the set.
        if !(a > 0.0) || (a < out.threshold && !self.fuzzylite) {
            return None;
        }
        Some(a)
    }

    /// Raises `out`'s term cut `c` by activation `a` (its max, or its aggregation); `true` when
    /// the activation also goes into the list of activated terms (a set read from every
    /// activation apart, and fuzzylite 6.0's weighted outputs, which weigh each rule apart).
    #[inline(always)]
    pub(super) fn fire_into(&self, out: &super::output::Output, c: &mut f64, a: f64) -> bool {
        if out.per_term {
            *c = fmax(*c, a);
            return false;
        }
        *c = out.aggregation.apply_within(*c, a, self.tolerance);
        matches!(out.reader, Reader::Set(_)) || self.fuzzylite6
    }
}

/// The engine's rules over one evaluation's scratch, as the activation methods run them:
/// each activation computed, or (`KEPT`) read from `Scratch::rule_acts`, where a block of
/// points left them.
struct EngineRules<'a, const KEPT: bool> {
    engine: &'a Engine,
    s: &'a mut Scratch,
}

impl<const KEPT: bool> Rules for EngineRules<'_, KEPT> {
    #[inline(always)]
    fn len(&self) -> usize {
        self.engine.program.rules.len()
    }
    #[inline(always)]
    fn activation(&mut self, i: usize) -> f64 {
        if KEPT {
            self.s.rule_acts.get(i).copied().unwrap_or(f64::NAN)
        } else {
            self.engine
                .rule_activation(&self.engine.program.rules[i], self.s)
        }
    }
    #[inline(always)]
    fn fire(&mut self, i: usize, a: f64) {
        self.engine
            .trigger(&self.engine.program.rules[i], a, self.s)
    }
    #[inline(always)]
    fn memo(&mut self) -> &mut [f64] {
        &mut self.s.rule_acts
    }
    #[inline(always)]
    fn memo_and_heap(&mut self) -> (&mut [f64], &mut [u32]) {
        (&mut self.s.rule_acts, &mut self.s.rule_heap)
    }
}
