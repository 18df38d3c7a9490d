//! Building an engine: the specification validated variable by variable (every problem reported
//! with its place), each variable compiled, the rules parsed and compiled against the names,
//! then the fast paths planned.

use super::Engine;
use super::fuzzify::Input;
use super::output::{MAX_TABLE, Output};
use super::plan::Plan;
use super::scratch::ScratchShape;
use super::validate::{check_budget, check_toolbox, check_variable, param, refuse_consequents};
use crate::activation::BlockActivation;
use crate::error::{Error, Result};
use crate::hedge::{Hedge, Place};
use crate::membership::MembershipFunction;
use crate::membership::shapes::Hedged;
use crate::rule::program::{Names, Offsets, RuleCode};
use crate::rule::{self, expanded_rules};
use crate::spec::EngineSpec;
use crate::spec::Semantics;
use alloc::format;
use alloc::vec::Vec;

/// The engine's variable and term names, as rules resolve them.
struct NameTable<'a> {
    spec: &'a EngineSpec,
    /// Where each input and output stands (a look-up in logarithmic time: an engine may have
    /// very many variables).
    inputs: alloc::collections::BTreeMap<&'a str, usize>,
    outputs: alloc::collections::BTreeMap<&'a str, usize>,
    /// Per output, the hedged consequents that are terms of their own (see [`hedged_terms`]).
    hedged: &'a [Vec<(usize, Vec<Hedge>)>],
}

/// Under MATLAB's and Octave's semantics a hedge on a Mamdani consequent (`then y is not t`,
/// Octave's `.2`) changes the output term: per output, each `(term, hedges)` a rule concludes
/// on, the hedges as those semantics mean them. Each becomes a term after the output's own.
fn hedged_terms(spec: &EngineSpec) -> Vec<Vec<(usize, Vec<Hedge>)>> {
    let mut out = alloc::vec![Vec::new(); spec.outputs.len()];
    if !matches!(spec.semantics, Semantics::Matlab | Semantics::Octave) {
        return out;
    }
    let Ok(texts) = expanded_rules(spec) else {
        return out;
    };
    for text in texts {
        let Ok(rule) = rule::parse_rule(&text) else {
            continue;
        };
        for ((v, t), hedges) in rule.consequents.iter().zip(&rule.consequent_hedges) {
            let Some(o) = spec.outputs.iter().position(|x| &x.name == v) else {
                continue;
            };
            let output = &spec.outputs[o];
            let Some(k) = output.terms.iter().position(|x| &x.name == t) else {
                continue;
            };
            if hedges.is_empty() || output.defuzzifier.method.is_weighted() {
                continue;
            }
            let Ok(meant) = hedges
                .iter()
                .map(|h| h.meaning(spec.semantics, Place::Antecedent))
                .collect::<core::result::Result<Vec<Hedge>, _>>()
            else {
                continue;
            };
            if !out[o].contains(&(k, meant.clone())) {
                out[o].push((k, meant));
            }
        }
    }
    out
}

impl Names for NameTable<'_> {
    fn input(&self, name: &str) -> Option<usize> {
        self.inputs.get(name).copied()
    }
    fn input_term(&self, input: usize, term: &str) -> Option<usize> {
        self.spec.inputs[input]
            .terms
            .iter()
            .position(|t| t.name == term)
    }
    fn output(&self, name: &str) -> Option<usize> {
        self.outputs.get(name).copied()
    }
    fn output_term(&self, output: usize, term: &str) -> Option<usize> {
        self.spec.outputs[output]
            .terms
            .iter()
            .position(|t| t.name == term)
    }
    fn semantics(&self) -> crate::spec::Semantics {
        self.spec.semantics
    }
    fn hedged_term(&self, output: usize, term: usize, hedges: &[Hedge]) -> Option<usize> {
        let own = self.spec.outputs.get(output)?.terms.len();
        self.hedged
            .get(output)?
            .iter()
            .position(|(k, h)| *k == term && h == hedges)
            .map(|p| own + p)
    }
    fn weighted(&self, output: usize) -> bool {
        self.spec
            .outputs
            .get(output)
            .is_some_and(|v| v.defuzzifier.method.is_weighted())
    }
    fn enabled(&self, output: bool, i: usize) -> bool {
        if output {
            self.spec.outputs.get(i).is_none_or(|v| v.enabled)
        } else {
            self.spec.inputs.get(i).is_none_or(|v| v.enabled)
        }
    }
}

impl Engine {
    /// Validates and compiles a specification. Every problem is reported with its place.
    pub fn new(spec: EngineSpec) -> Result<Engine> {
        // An engine without outputs computes nothing and one without rules gives every output
        // its default: fuzzylite and MATLAB accept both (`fuzzy check` warns of them).
        if spec.inputs.is_empty() {
            return Err(param("engine".into(), "needs at least one input"));
        }
        check_budget(&spec)?;
        // Variables.
        let mut all_names = alloc::collections::BTreeSet::new();
        let mut inputs = Vec::new();
        let mut n_mu = 0;
        for (i, v) in spec.inputs.iter().enumerate() {
            let path = format!("inputs[{i}] ({})", v.name);
            check_variable(&path, &v.name, v.range, &v.terms, &mut all_names)?;
            match spec.semantics {
                Semantics::Octave => check_toolbox(&path, &v.terms, true)?,
                Semantics::Matlab => check_toolbox(&path, &v.terms, false)?,
                Semantics::Exact | Semantics::Fuzzylite | Semantics::Fuzzylite6 => {}
            }
            refuse_consequents(&path, &v.terms, "inputs need membership functions")?;
            inputs.push(Input::new(v, n_mu));
            n_mu += v.terms.len();
        }
        let ft = spec.rules.firing_threshold;
        if !(0.0..1.0).contains(&ft) {
            return Err(param(
                "rules.firing_threshold".into(),
                format!("must be in [0, 1), got {ft}"),
            ));
        }
        let mut outputs = Vec::new();
        let mut n_cuts = 0;
        let hedged = hedged_terms(&spec);
        let mut tabulated = 0usize;
        for (i, v) in spec.outputs.iter().enumerate() {
            let path = format!("outputs[{i}] ({})", v.name);
            check_variable(&path, &v.name, v.range, &v.terms, &mut all_names)?;
            match spec.semantics {
                Semantics::Octave => check_toolbox(&path, &v.terms, true)?,
                Semantics::Matlab => check_toolbox(&path, &v.terms, false)?,
                Semantics::Exact | Semantics::Fuzzylite | Semantics::Fuzzylite6 => {}
            }
            if let Some(d) = v.default {
                if d.is_infinite() {
                    return Err(param(format!("{path}.default"), "must be finite or NaN"));
                }
            }
            let extra: Vec<MembershipFunction> = hedged[i]
                .iter()
                .map(|(k, h)| {
                    MembershipFunction::Hedged(Hedged {
                        hedges: h.clone(),
                        function: alloc::boxed::Box::new(v.terms[*k].function.clone()),
                    })
                })
                .collect();
            let output = Output::new(&path, v, &spec, n_cuts, &extra)?;
            n_cuts += output.terms.len();
            // The grids' budget is the engine's, not each output's.
            tabulated += output
                .set_reader()
                .and_then(|r| r.grid.as_ref())
                .map_or(0, |g| g.n * output.terms.len());
            if tabulated > MAX_TABLE {
                return Err(param(
                    format!("{path}.defuzzifier"),
                    format!(
                        "the outputs' grids hold {tabulated} points x terms, more than an engine tabulates ({MAX_TABLE})"
                    ),
                ));
            }
            outputs.push(output);
        }
        spec.rules.activation.validate()?;
        // Rules.
        let texts = expanded_rules(&spec)?;
        let names = NameTable {
            spec: &spec,
            inputs: spec
                .inputs
                .iter()
                .enumerate()
                .map(|(i, v)| (v.name.as_str(), i))
                .collect(),
            outputs: spec
                .outputs
                .iter()
                .enumerate()
                .map(|(i, v)| (v.name.as_str(), i))
                .collect(),
            hedged: &hedged,
        };
        let input_offsets: Vec<usize> = inputs.iter().map(|i| i.offset).collect();
        let output_offsets: Vec<usize> = outputs.iter().map(|o| o.cut_offset).collect();
        let offsets = Offsets {
            inputs: &input_offsets,
            outputs: &output_offsets,
        };
        let mut codes = Vec::with_capacity(texts.len());
        let mut rules = Vec::with_capacity(texts.len());
        for (index, text) in texts.into_iter().enumerate() {
            let parsed = rule::parse_rule(&text).map_err(|e| Error::RuleSyntax {
                index,
                rule: text.clone(),
                position: e.position,
                message: e.message,
            })?;
            codes.push(RuleCode::new(index, &text, &parsed, &names, &offsets)?);
            rules.push((text, parsed));
        }
        // The degrees the rules read; no other is computed.
        let mut read = alloc::vec![false; n_mu];
        for code in &codes {
            code.mark_degrees(&mut read);
        }
        for input in &mut inputs {
            input.mark_read(|k| read.get(k).copied().unwrap_or(true));
        }
        // Every rule in order, for the firing strengths (`Engine::firing_strengths`); `None`
        // when a rule reads an output, whose strength depends on the rules before it.
        let explain = if codes.iter().any(RuleCode::reads_outputs) {
            None
        } else {
            let mut all = crate::rule::program::Program::new();
            for code in codes.iter().cloned() {
                all.push(code);
            }
            Some(all)
        };
        // Fast paths.
        let (plan, program) = Plan::new(codes, &spec.rules, &inputs, &mut outputs, (n_mu, n_cuts));
        let shape = ScratchShape {
            n_mu,
            n_cuts,
            max_terms: outputs.iter().map(|o| o.terms.len()).max().unwrap_or(0),
            max_grid: outputs
                .iter()
                .filter_map(|o| o.set_reader().and_then(|r| r.grid.as_ref()).map(|g| g.n))
                .max()
                .unwrap_or(0),
            max_stack: program
                .max_stack
                .max(explain.as_ref().map_or(0, |e| e.max_stack)),
            formula_work: outputs.iter().map(Output::formula_work).max().unwrap_or(0),
            n_consequents: program.consequent_count(),
            n_inputs: inputs.len(),
            n_outputs: outputs.len(),
            n_rules: program.rules.len(),
            by_blocks: plan.blocks.is_some(),
            block_rules: if plan.blocks.is_some_and(BlockActivation::keeps_activations) {
                program.rules.len()
            } else {
                0
            },
        };
        let engine = Engine {
            activation: spec.rules.activation,
            firing_threshold: spec.rules.firing_threshold,
            fuzzylite: spec.semantics.is_fuzzylite(),
            fuzzylite6: spec.semantics == crate::spec::Semantics::Fuzzylite6,
            tolerance: spec.semantics.tolerance(),
            conjunction: spec.rules.conjunction,
            disjunction: spec.rules.disjunction,
            implication: spec.rules.implication,
            spec,
            inputs,
            outputs,
            rules,
            program,
            explain,
            plan,
            shape,
        };
        Ok(engine)
    }
}
