//! Rules compiled against the engine's names, and their interpreter.
//!
//! A rule's antecedent becomes a short stack program over the flat index of every input term's
//! membership ([`Op::Load`]) and every output term's activation so far ([`Op::LoadCut`]); a
//! left chain of conjunctions (`A and B and C`, the usual rule) is kept as a plain list of
//! loads instead, folded by the conjunction without a stack. [`Program`] holds the rules that
//! run one by one, their code in shared tables.

use crate::error::{Error, Result};
use crate::hedge::{Hedge, Place};
use crate::math::fmin;
use crate::norm::{SNorm, TNorm};
use crate::spec::Semantics;
use alloc::string::String;
use alloc::vec::Vec;

use super::{Antecedent, Rule};

/// Names the engine resolves rule text against.
pub(crate) trait Names {
    fn input(&self, name: &str) -> Option<usize>;
    fn input_term(&self, input: usize, term: &str) -> Option<usize>;
    fn output(&self, name: &str) -> Option<usize>;
    fn output_term(&self, output: usize, term: &str) -> Option<usize>;
    /// Whether input `i` (or output `i`, with `output`) is enabled.
    fn enabled(&self, output: bool, i: usize) -> bool;
    /// Whose meaning the hedges have.
    fn semantics(&self) -> Semantics;
    /// The term that stands for output `output`'s term `term` under `hedges` (as the
    /// semantics mean them), if the engine made one (MATLAB's and Octave's hedged Mamdani
    /// consequents).
    fn hedged_term(&self, output: usize, term: usize, hedges: &[Hedge]) -> Option<usize>;
    /// Whether output `o` is weighted (Takagi-Sugeno or Tsukamoto), not a set.
    fn weighted(&self, output: usize) -> bool;
}

/// One step of a compiled antecedent, evaluated on a small stack.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Op {
    /// Push the membership degree with this flat index.
    Load(u32),
    /// Push the activation so far of the output term with this flat cut index (a proposition
    /// about an output, as fuzzylite chains rule blocks).
    LoadCut(u32),
    /// Push 0: a proposition about a disabled variable, whatever its hedges.
    Zero,
    /// Apply a hedge to the top.
    Hedge(Hedge),
    /// Conjunction of the top two.
    And,
    /// Disjunction of the top two.
    Or,
    /// Complement of the top.
    Not,
}

/// Where the flat indices of each variable's terms start.
pub(crate) struct Offsets<'a> {
    /// Into the memberships, per input.
    pub inputs: &'a [usize],
    /// Into the cuts, per output.
    pub outputs: &'a [usize],
}

/// A name a rule uses that the engine does not have.
enum Unresolved {
    /// No variable of that name.
    Variable(String),
    /// The variable has no term of that name.
    Term { variable: String, term: String },
    /// A hedge the semantics gives no meaning there.
    Hedge(&'static str),
}

impl Unresolved {
    fn into_error(self, index: usize, text: &str) -> Error {
        match self {
            Unresolved::Variable(name) => Error::UnknownVariable {
                index,
                rule: text.into(),
                name,
            },
            Unresolved::Term { variable, term } => Error::UnknownTerm {
                index,
                rule: text.into(),
                variable,
                term,
            },
            Unresolved::Hedge(why) => {
                Error::Unsupported(alloc::format!("rule {} `{text}`: {why}", index + 1))
            }
        }
    }
}

fn compile_expr(
    a: &Antecedent,
    names: &dyn Names,
    offsets: &Offsets<'_>,
    out: &mut Vec<Op>,
) -> core::result::Result<(), Unresolved> {
    match a {
        Antecedent::Is {
            variable,
            hedges,
            term,
        } => {
            // `X is any` (no term) loads any term: the `any` hedge ignores it.
            let any = term.is_empty();
            let unknown_term = || Unresolved::Term {
                variable: variable.clone(),
                term: term.clone(),
            };
            if let Some(v) = names.input(variable) {
                let t = if any {
                    Some(0)
                } else {
                    names.input_term(v, term)
                }
                .ok_or_else(unknown_term)?;
                if !names.enabled(false, v) {
                    out.push(Op::Zero);
                    return Ok(());
                }
                out.push(Op::Load((offsets.inputs[v] + t) as u32));
            } else {
                let v = names
                    .output(variable)
                    .ok_or_else(|| Unresolved::Variable(variable.clone()))?;
                let t = if any {
                    Some(0)
                } else {
                    names.output_term(v, term)
                }
                .ok_or_else(unknown_term)?;
                if !names.enabled(true, v) {
                    out.push(Op::Zero);
                    return Ok(());
                }
                out.push(Op::LoadCut((offsets.outputs[v] + t) as u32));
            }
            for h in hedges.iter().rev() {
                let h = h
                    .meaning(names.semantics(), Place::Antecedent)
                    .map_err(Unresolved::Hedge)?;
                out.push(Op::Hedge(h));
            }
        }
        Antecedent::And(x, y) => {
            compile_expr(x, names, offsets, out)?;
            compile_expr(y, names, offsets, out)?;
            out.push(Op::And);
        }
        Antecedent::Or(x, y) => {
            compile_expr(x, names, offsets, out)?;
            compile_expr(y, names, offsets, out)?;
            out.push(Op::Or);
        }
        Antecedent::Not(x) => {
            compile_expr(x, names, offsets, out)?;
            out.push(Op::Not);
        }
    }
    Ok(())
}

/// One rule compiled against the engine's names, not yet placed in a [`Program`].
#[derive(Clone)]
pub(crate) struct RuleCode {
    /// The antecedent's program.
    pub ops: Vec<Op>,
    /// `(output, term)` of each consequent into an enabled output.
    pub consequents: Vec<(u32, u32)>,
    /// The hedges of each consequent.
    pub hedges: Vec<Vec<Hedge>>,
    /// The rule's weight.
    pub weight: f64,
}

impl RuleCode {
    /// Compiles rule `index` (text `text`, parsed as `rule`) against the engine's names.
    pub fn new(
        index: usize,
        text: &str,
        rule: &Rule,
        names: &dyn Names,
        offsets: &Offsets<'_>,
    ) -> Result<RuleCode> {
        let mut ops = Vec::new();
        compile_expr(&rule.antecedent, names, offsets, &mut ops)
            .map_err(|u| u.into_error(index, text))?;
        let mut consequents = Vec::new();
        let mut hedges = Vec::new();
        for (k, (v, t)) in rule.consequents.iter().enumerate() {
            let o = names.output(v).ok_or_else(|| match names.input(v) {
                Some(_) => Error::NotAnOutput {
                    index,
                    rule: text.into(),
                    name: v.clone(),
                },
                None => Unresolved::Variable(v.clone()).into_error(index, text),
            })?;
            let term = names.output_term(o, t).ok_or_else(|| {
                Unresolved::Term {
                    variable: v.clone(),
                    term: t.clone(),
                }
                .into_error(index, text)
            })?;
            // A disabled output receives nothing.
            if names.enabled(true, o) {
                let place = if names.weighted(o) {
                    Place::WeightedConsequent
                } else {
                    Place::SetConsequent
                };
                let written = rule.consequent_hedges.get(k).map_or(&[][..], Vec::as_slice);
                // A hedged Mamdani consequent under MATLAB's or Octave's semantics is a term of
                // its own, which the engine made.
                let as_term = if place == Place::SetConsequent && !written.is_empty() {
                    written
                        .iter()
                        .map(|h| h.meaning(names.semantics(), Place::Antecedent))
                        .collect::<core::result::Result<Vec<Hedge>, _>>()
                        .ok()
                        .and_then(|meant| names.hedged_term(o, term, &meant))
                } else {
                    None
                };
                if let Some(t) = as_term {
                    consequents.push((o as u32, t as u32));
                    hedges.push(Vec::new());
                    continue;
                }
                let meant = written
                    .iter()
                    .map(|h| h.meaning(names.semantics(), place))
                    .collect::<core::result::Result<Vec<Hedge>, _>>()
                    .map_err(|why| Unresolved::Hedge(why).into_error(index, text))?;
                consequents.push((o as u32, term as u32));
                hedges.push(meant);
            }
        }
        Ok(RuleCode {
            ops,
            consequents,
            hedges,
            weight: rule.weight,
        })
    }

    /// Marks in `read` the degrees the antecedent reads (by flat index of the memberships).
    pub fn mark_degrees(&self, read: &mut [bool]) {
        for op in &self.ops {
            if let Op::Load(k) = *op {
                if let Some(r) = read.get_mut(k as usize) {
                    *r = true;
                }
            }
        }
    }

    /// Whether the antecedent reads an output's activation (the rules must then run in order).
    pub fn reads_outputs(&self) -> bool {
        self.ops.iter().any(|op| matches!(op, Op::LoadCut(_)))
    }

    /// Whether no consequent has a hedge.
    pub fn plain(&self) -> bool {
        self.hedges.iter().all(Vec::is_empty)
    }
}

/// A rule's antecedent as a [`Program`] holds it.
#[derive(Clone, Copy, Debug)]
pub(crate) enum RuleBody<'a> {
    /// The conjunction of these memberships (at least one), folded left to right.
    Conjunction(&'a [u32]),
    /// A program for the stack interpreter.
    Program(&'a [Op]),
}

#[derive(Clone, Copy, Debug)]
enum Body {
    /// A conjunction of plain propositions: `loads[start..start + len]`.
    Conjunction { start: u32, len: u32 },
    /// A general expression: `ops[start..start + len]`.
    Program { start: u32, len: u32 },
}

/// A rule placed in a [`Program`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct ProgramRule {
    body: Body,
    weight: f64,
    cons_start: u32,
    cons_len: u32,
}

/// The rules that run one by one, in order: their antecedents and consequents in shared tables.
#[derive(Clone, Debug)]
pub(crate) struct Program {
    /// The rules, in the rule base's order.
    pub rules: Vec<ProgramRule>,
    ops: Vec<Op>,
    loads: Vec<u32>,
    consequents: Vec<(u32, u32)>,
    /// The hedges of each consequent (parallel to `consequents`; mostly empty).
    consequent_hedges: Vec<Vec<Hedge>>,
    /// The deepest stack a rule needs.
    pub max_stack: usize,
}

impl Program {
    /// No rules.
    pub fn new() -> Program {
        Program {
            rules: Vec::new(),
            ops: Vec::new(),
            loads: Vec::new(),
            consequents: Vec::new(),
            consequent_hedges: Vec::new(),
            max_stack: 1,
        }
    }

    /// Appends a rule.
    pub fn push(&mut self, code: RuleCode) {
        // A chain `L L And L And ...` is a flat conjunction; anything else runs as a program.
        let body = if is_left_chain(&code.ops) {
            let start = self.loads.len() as u32;
            for op in &code.ops {
                if let Op::Load(i) = op {
                    self.loads.push(*i);
                }
            }
            Body::Conjunction {
                start,
                len: self.loads.len() as u32 - start,
            }
        } else {
            self.max_stack = self.max_stack.max(stack_depth(&code.ops));
            let start = self.ops.len() as u32;
            self.ops.extend_from_slice(&code.ops);
            Body::Program {
                start,
                len: code.ops.len() as u32,
            }
        };
        let cons_start = self.consequents.len() as u32;
        self.consequents.extend_from_slice(&code.consequents);
        self.consequent_hedges.extend(code.hedges);
        self.rules.push(ProgramRule {
            body,
            weight: code.weight,
            cons_start,
            cons_len: code.consequents.len() as u32,
        });
    }

    /// The number of consequents of all rules.
    pub fn consequent_count(&self) -> usize {
        self.consequents.len()
    }

    /// A rule's activation: its antecedent times its weight, `mu` the input memberships and
    /// `cuts` the output terms' activations so far.
    #[inline]
    pub fn activation(
        &self,
        r: &ProgramRule,
        mu: &[f64],
        cuts: &[f64],
        stack: &mut Vec<f64>,
        (and, or, eps): (TNorm, SNorm, f64),
    ) -> f64 {
        (match r.body {
            Body::Conjunction { start, len } => {
                let idx = &self.loads[start as usize..(start + len) as usize];
                let mut acc = mu[idx[0] as usize];
                match and {
                    TNorm::Minimum => {
                        for &i in &idx[1..] {
                            acc = fmin(acc, mu[i as usize]);
                        }
                    }
                    t => {
                        for &i in &idx[1..] {
                            acc = t.apply_within(acc, mu[i as usize], eps);
                        }
                    }
                }
                acc
            }
            Body::Program { start, len } => run(
                &self.ops[start as usize..(start + len) as usize],
                mu,
                cuts,
                stack,
                (and, or, eps),
            ),
        }) * r.weight
    }

    /// A rule's antecedent, as [`Program::activation`] runs it, and its weight.
    pub fn body(&self, r: &ProgramRule) -> (RuleBody<'_>, f64) {
        let body = match r.body {
            Body::Conjunction { start, len } => {
                RuleBody::Conjunction(&self.loads[start as usize..(start + len) as usize])
            }
            Body::Program { start, len } => {
                RuleBody::Program(&self.ops[start as usize..(start + len) as usize])
            }
        };
        (body, r.weight)
    }

    /// Every rule's consequents `(output, term)`, rule after rule.
    pub fn all_consequents(&self) -> &[(u32, u32)] {
        &self.consequents
    }

    /// A rule's consequents `(output, term)` with their hedges.
    #[inline]
    pub fn consequents(&self, r: &ProgramRule) -> impl Iterator<Item = (&(u32, u32), &Vec<Hedge>)> {
        let range = r.cons_start as usize..(r.cons_start + r.cons_len) as usize;
        self.consequents[range.clone()]
            .iter()
            .zip(&self.consequent_hedges[range])
    }
}

fn is_left_chain(prog: &[Op]) -> bool {
    // L (L And)*
    if prog.is_empty() || !matches!(prog[0], Op::Load(_)) {
        return false;
    }
    let rest = &prog[1..];
    rest.len() % 2 == 0
        && rest
            .chunks(2)
            .all(|c| matches!(c[0], Op::Load(_)) && matches!(c[1], Op::And))
}

fn stack_depth(prog: &[Op]) -> usize {
    let mut d: usize = 0;
    let mut max = 0;
    for op in prog {
        match op {
            Op::Load(_) | Op::LoadCut(_) | Op::Zero => d += 1,
            Op::And | Op::Or => d = d.saturating_sub(1),
            Op::Hedge(_) | Op::Not => {}
        }
        max = max.max(d);
    }
    max
}

/// The interpreter: runs `ops` on `stack` and returns the top.
#[inline]
fn run(
    ops: &[Op],
    mu: &[f64],
    cuts: &[f64],
    stack: &mut Vec<f64>,
    (and, or, eps): (TNorm, SNorm, f64),
) -> f64 {
    stack.clear();
    for op in ops {
        match *op {
            Op::Load(i) => stack.push(mu[i as usize]),
            Op::LoadCut(i) => stack.push(cuts[i as usize]),
            Op::Zero => stack.push(0.0),
            Op::Hedge(h) => {
                if let Some(t) = stack.last_mut() {
                    *t = h.apply(*t);
                }
            }
            Op::Not => {
                if let Some(t) = stack.last_mut() {
                    *t = 1.0 - *t;
                }
            }
            Op::And | Op::Or => {
                let b = stack.pop().unwrap_or(0.0);
                if let Some(a) = stack.last_mut() {
                    *a = if matches!(op, Op::And) {
                        and.apply_within(*a, b, eps)
                    } else {
                        or.apply_within(*a, b, eps)
                    };
                }
            }
        }
    }
    stack.last().copied().unwrap_or(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chains() {
        assert!(is_left_chain(&[Op::Load(0)]));
        assert!(is_left_chain(&[
            Op::Load(0),
            Op::Load(1),
            Op::And,
            Op::Load(2),
            Op::And
        ]));
        assert!(!is_left_chain(&[Op::Load(0), Op::Load(1), Op::Or]));
        assert!(!is_left_chain(&[Op::Load(0), Op::Hedge(Hedge::Very)]));
    }
}
