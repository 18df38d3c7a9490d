//! Writing a `.fll` engine; rule tables are written as the text rules they stand for.

use super::{SHAPES, method_name, num, snorm_name, tnorm_name};
use crate::activation::Activation;
use crate::defuzz::Integration;
use crate::error::{Error, Result};
use crate::io::shape_to;
use crate::membership::MembershipFunction as M;
use crate::membership::shapes::{Discrete, Function, Linear, Scaled};
use crate::norm::SNorm;
use crate::spec::{EngineSpec, Inference, OutOfRange, TermSpec};
use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use core::fmt::Write as _;

fn term_line(t: &TermSpec) -> Result<String> {
    let body = term_body(&t.function).ok_or_else(|| {
        Error::Unsupported(format!(
            "term `{}`: a `{}` term has no .fll form",
            t.name,
            t.function.kind()
        ))
    })?;
    Ok(format!("  term: {} {body}\n", t.name))
}

/// `TYPE PARAMETERS` of a term, its height last.
pub(crate) fn term_body(f: &M) -> Option<String> {
    let p = |v: &[f64]| v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(" ");
    Some(match f {
        M::Discrete(Discrete { points }) => {
            let flat: Vec<f64> = points.iter().flatten().copied().collect();
            format!("Discrete {}", p(&flat))
        }
        M::Linear(Linear { coefficients }) => format!("Linear {}", p(coefficients)),
        M::Function(Function { expression }) => format!("Function {expression}"),
        // fuzzylite hedges activations, not terms: no form (a refusal that names it).
        M::Hedged(_) => return None,
        M::Scaled(Scaled { height, function }) => {
            format!("{} {}", term_body(function)?, num(*height))
        }
        // Every other shape has its fuzzylite name.
        _ => {
            let (name, params) = shape_to(SHAPES, f)?;
            format!("{name} {}", p(&params))
        }
    })
}

fn activation_text(a: Activation) -> String {
    let t = a.to_string();
    let mut c = t.chars();
    c.next().map_or(String::new(), |f| {
        f.to_ascii_uppercase().to_string() + c.as_str()
    })
}

/// Writes an engine as `.fll`. Rule tables are written as the text rules they stand for.
/// Errors for what fuzzylite cannot express (see the module documentation).
pub fn write(spec: &EngineSpec) -> Result<String> {
    let rules = crate::rule::expanded_rules(spec)?;
    for v in spec.variables() {
        let names = core::iter::once(v.name).chain(v.terms.iter().map(|t| t.name.as_str()));
        for name in names {
            if !super::fuzzylite_name(name) {
                return Err(Error::Unsupported(format!(
                    "`{name}` of `{}`: .fll names are letters, digits, `_` and `.` (fuzzylite drops the other characters)",
                    v.name
                )));
            }
        }
    }
    let mut s = String::new();
    let _ = writeln!(s, "Engine: {}", spec.name);
    if !spec.description.is_empty() {
        let _ = writeln!(s, "description: {}", spec.description.replace('\n', " "));
    }
    for v in &spec.inputs {
        let _ = writeln!(s, "InputVariable: {}", v.name);
        let _ = writeln!(s, "  enabled: {}", v.enabled);
        let _ = writeln!(s, "  range: {} {}", num(v.range[0]), num(v.range[1]));
        let _ = writeln!(s, "  lock-range: {}", v.out_of_range == OutOfRange::Clamp);
        for t in &v.terms {
            s.push_str(&term_line(t)?);
        }
    }
    for v in &spec.outputs {
        let d = v.defuzzifier;
        let defuzz = if d.method.is_weighted() {
            let inference = match v.inference {
                Inference::Automatic => "Automatic",
                Inference::TakagiSugeno => "TakagiSugeno",
                Inference::Tsukamoto => "Tsukamoto",
            };
            format!("{} {inference}", method_name(d.method))
        } else {
            let Integration::Midpoint { cells } = d.integration else {
                return Err(Error::Unsupported(format!(
                    "output `{}`: fuzzylite integrates by the midpoint rule only, `{d}` cannot be written as .fll (convert with a `-midpoint:N` defuzzifier)",
                    v.name
                )));
            };
            format!("{} {cells}", method_name(d.method))
        };
        let aggregation = if d.method.is_weighted() && v.aggregation == SNorm::Sum {
            "none"
        } else {
            snorm_name(v.aggregation)
        };
        let _ = writeln!(s, "OutputVariable: {}", v.name);
        let _ = writeln!(s, "  enabled: {}", v.enabled);
        let _ = writeln!(s, "  range: {} {}", num(v.range[0]), num(v.range[1]));
        let _ = writeln!(s, "  lock-range: {}", v.lock_range);
        let _ = writeln!(s, "  aggregation: {aggregation}");
        let _ = writeln!(s, "  defuzzifier: {defuzz}");
        let _ = writeln!(
            s,
            "  default: {}",
            num(spec.no_rule_value(v).unwrap_or(f64::NAN))
        );
        let _ = writeln!(s, "  lock-previous: {}", v.lock_previous);
        for t in &v.terms {
            s.push_str(&term_line(t)?);
        }
    }
    let r = &spec.rules;
    let _ = writeln!(s, "RuleBlock: rules");
    let _ = writeln!(s, "  enabled: true");
    let _ = writeln!(s, "  conjunction: {}", tnorm_name(r.conjunction));
    let _ = writeln!(s, "  disjunction: {}", snorm_name(r.disjunction));
    let _ = writeln!(s, "  implication: {}", tnorm_name(r.implication));
    let _ = writeln!(s, "  activation: {}", activation_text(r.activation));
    for rule in rules {
        if rule.contains('\n') || rule.contains('#') {
            return Err(Error::Unsupported(format!(
                "rule `{rule}` holds a line break or `#`, which .fll cannot carry"
            )));
        }
        let _ = writeln!(s, "  rule: {rule}");
    }
    Ok(s)
}
