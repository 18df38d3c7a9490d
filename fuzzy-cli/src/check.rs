//! `fuzzy check`: validate an engine and describe it, with the terms no rule uses and the rules
//! that can never fire.

use crate::error::Result;
use crate::load::Load;
use fuzzy_core::Antecedent;
use fuzzy_core::{Engine, EngineSpec, MembershipFunction};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `fuzzy check`.
#[derive(clap::Args)]
pub struct Args {
    /// The rule base (.yaml, .fll, .fis or .fcl).
    engine: PathBuf,
    #[command(flatten)]
    load: Load,
}

/// Runs the command: prints the report.
pub fn run(args: &Args) -> Result {
    let engine = args.load.engine(&args.engine)?;
    print!("{}", report(&engine));
    Ok(())
}

/// How many points per variable the never-fires analysis samples (plus each term's knots).
const SAMPLES: usize = 2001;

/// The lowest and highest degree of a term over a range, sampled finely, its kinks included.
fn degree_bounds(f: &MembershipFunction, lo: f64, hi: f64) -> (f64, f64) {
    let mut xs: Vec<f64> = (0..SAMPLES)
        .map(|k| lo + (hi - lo) * k as f64 / (SAMPLES - 1) as f64)
        .collect();
    xs.extend(f.kinks().into_iter().filter(|x| *x >= lo && *x <= hi));
    xs.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            let d = f.degree(x);
            (a.min(d), b.max(d))
        })
}

/// Lower and upper bounds of an antecedent's degree over the variables' ranges: each
/// proposition is bounded by its term's lowest and highest degree over the range, and hedges and
/// operators are monotone, so the bounds carry through (`not` swaps them). An upper bound of 0
/// means the rule can never fire.
fn bounds(a: &Antecedent, spec: &EngineSpec) -> (f64, f64) {
    match a {
        Antecedent::Is {
            variable,
            hedges,
            term,
        } => {
            let (lo, hi) = match spec.variable(variable) {
                // `X is any`.
                _ if term.is_empty() => (1.0, 1.0),
                // An output's activation so far can be anything in [0, 1].
                Some(v) if !v.is_output => v
                    .terms
                    .iter()
                    .find(|t| &t.name == term)
                    .map_or((0.0, 1.0), |t| {
                        degree_bounds(&t.function, v.range[0], v.range[1])
                    }),
                _ => (0.0, 1.0),
            };
            hedges
                .iter()
                .rev()
                .fold((lo, hi), |bounds, hedge| hedge.apply_to_bounds(bounds))
        }
        // min <= any t-norm <= min, and max <= any s-norm: the min/max bounds are sound for
        // "never fires" (upper bound of a conjunction <= the smaller upper bound).
        Antecedent::And(x, y) => {
            let (a, b) = (bounds(x, spec), bounds(y, spec));
            (0.0, a.1.min(b.1))
        }
        Antecedent::Or(x, y) => {
            let (a, b) = (bounds(x, spec), bounds(y, spec));
            (a.0.max(b.0), 1.0)
        }
        Antecedent::Not(x) => {
            let (l, h) = bounds(x, spec);
            (1.0 - h, 1.0 - l)
        }
    }
}

fn used_terms(a: &Antecedent, out: &mut Vec<(String, String)>) {
    match a {
        Antecedent::Is { variable, term, .. } => out.push((variable.clone(), term.clone())),
        Antecedent::And(x, y) | Antecedent::Or(x, y) => {
            used_terms(x, out);
            used_terms(y, out);
        }
        Antecedent::Not(x) => used_terms(x, out),
    }
}

/// The report of a valid engine.
pub fn report(engine: &Engine) -> String {
    let spec = engine.spec();
    let mut s = String::new();
    let _ = writeln!(s, "engine `{}`: valid", spec.name);
    if !spec.description.is_empty() {
        let _ = writeln!(s, "  {}", spec.description);
    }
    let r = &spec.rules;
    let _ = writeln!(
        s,
        "operators: and {:?}, or {:?}, implication {:?}, activation {:?}, firing threshold {}",
        r.conjunction, r.disjunction, r.implication, r.activation, r.firing_threshold
    );
    for v in &spec.inputs {
        let names: Vec<&str> = v.terms.iter().map(|t| t.name.as_str()).collect();
        let _ = writeln!(
            s,
            "input  {}{} [{}, {}], {:?}: {} terms: {}",
            v.name,
            if v.enabled { "" } else { " (disabled)" },
            v.range[0],
            v.range[1],
            v.out_of_range,
            v.terms.len(),
            names.join(" ")
        );
    }
    for v in &spec.outputs {
        let names: Vec<&str> = v.terms.iter().map(|t| t.name.as_str()).collect();
        let default = v
            .default
            .map_or("none (an error)".to_string(), |d| d.to_string());
        let _ = writeln!(
            s,
            "output {}{} [{}, {}], {}, aggregation {:?}, default {default}: {} terms: {}",
            v.name,
            if v.enabled { "" } else { " (disabled)" },
            v.range[0],
            v.range[1],
            v.defuzzifier,
            v.aggregation,
            v.terms.len(),
            names.join(" ")
        );
    }
    let _ = writeln!(s, "rules: {}", engine.rule_count());
    if spec.outputs.is_empty() {
        let _ = writeln!(s, "warning: the engine has no outputs: it computes nothing");
    } else if engine.rule_count() == 0 {
        let _ = writeln!(
            s,
            "warning: the engine has no rules: every output is its default"
        );
    }
    let mut used: Vec<(String, String)> = Vec::new();
    let mut never = Vec::new();
    for (i, (t, rule)) in (1..).zip(engine.rules()) {
        used_terms(&rule.antecedent, &mut used);
        used.extend(rule.consequents.iter().cloned());
        let (_, hi) = bounds(&rule.antecedent, spec);
        let a = hi * rule.weight;
        if !(a > 0.0) || a < r.firing_threshold {
            never.push(format!(
                "  rule {i}: `{t}` (its activation is at most {a:.3e} over the ranges)"
            ));
        }
    }
    let mut unused = Vec::new();
    for v in spec.variables() {
        for t in v.terms {
            if !used.iter().any(|(n, u)| n == v.name && u == &t.name) {
                unused.push(format!("{}.{}", v.name, t.name));
            }
        }
    }
    if unused.is_empty() {
        let _ = writeln!(s, "unused terms: none");
    } else {
        let _ = writeln!(s, "unused terms ({}): {}", unused.len(), unused.join(" "));
    }
    if never.is_empty() {
        let _ = writeln!(s, "rules that can never fire: none");
    } else {
        let _ = writeln!(s, "rules that can never fire ({}):", never.len());
        for n in never {
            let _ = writeln!(s, "{n}");
        }
    }
    s
}
