//! Writing FCL in fuzzylite's dialect (as its `FclExporter` does), and the notes on what it
//! leaves to the reader.

use super::{method_name, snorm_names, tnorm_names};
use crate::activation::Activation;
use crate::defuzz::Integration;
use crate::error::{Error, Result};
use crate::io::fll;
use crate::membership::MembershipFunction as M;
use crate::membership::shapes::{Constant, Discrete};
use crate::spec::{EngineSpec, FUZZYLITE_RESOLUTION, FUZZYLITE_THRESHOLD, OutOfRange, TermSpec};
use alloc::format;
use alloc::string::String;
use alloc::vec::Vec;
use core::fmt::Write as _;

/// A term's FCL body: a bare number for a constant, points for a discrete term, else
/// fuzzylite's class and parameters (a height last).
fn body(t: &TermSpec) -> Result<String> {
    Ok(match &t.function {
        M::Constant(Constant { value }) => fll::num(*value),
        M::Discrete(Discrete { points }) => points
            .iter()
            .map(|p| format!("({}, {})", fll::num(p[0]), fll::num(p[1])))
            .collect::<Vec<_>>()
            .join(" "),
        f => fll::term_body(f).ok_or_else(|| {
            Error::Unsupported(format!(
                "term `{}`: a `{}` term has no FCL form",
                t.name,
                f.kind()
            ))
        })?,
    })
}

/// A name FCL (and fuzzylite's reader, which keeps only these characters) holds as it is.
fn check_name(what: &str, name: &str) -> Result<()> {
    if fll::fuzzylite_name(name) {
        Ok(())
    } else {
        Err(Error::Unsupported(format!(
            "{what} `{name}`: FCL names are letters, digits, `_` and `.` (fuzzylite drops the other characters)"
        )))
    }
}

/// What a FUZZIFY and a DEFUZZIFY block share: ENABLED (when false), RANGE, the terms.
fn variable_lines(
    s: &mut String,
    enabled: bool,
    range: [f64; 2],
    terms: &[TermSpec],
) -> Result<()> {
    if !enabled {
        let _ = writeln!(s, "  ENABLED : FALSE;");
    }
    let _ = writeln!(
        s,
        "  RANGE := ({} .. {});",
        fll::num(range[0]),
        fll::num(range[1])
    );
    for t in terms {
        check_name("term", &t.name)?;
        let _ = writeln!(s, "  TERM {} := {};", t.name, body(t)?);
    }
    Ok(())
}

/// Writes an engine as FCL (fuzzylite's dialect). Errors for what FCL cannot say: an
/// integration other than fuzzylite's midpoint rule on 100 cells, a weighted output's
/// inference other than automatic, activation methods other than general, clamped inputs,
/// names that are not words, shapes without a fuzzylite class.
pub fn write(spec: &EngineSpec) -> Result<String> {
    let rules = crate::rule::expanded_rules(spec)?;
    let r = &spec.rules;
    if r.activation != Activation::General {
        return Err(Error::Unsupported(format!(
            "the activation `{}`: FCL has none but general",
            r.activation
        )));
    }
    let mut s = String::new();
    let _ = writeln!(s, "FUNCTION_BLOCK {}\n", spec.name);
    let _ = writeln!(s, "VAR_INPUT");
    for v in &spec.inputs {
        check_name("input", &v.name)?;
        let _ = writeln!(s, "  {}: REAL;", v.name);
    }
    let _ = writeln!(s, "END_VAR\n\nVAR_OUTPUT");
    for v in &spec.outputs {
        check_name("output", &v.name)?;
        let _ = writeln!(s, "  {}: REAL;", v.name);
    }
    let _ = writeln!(s, "END_VAR\n");
    for v in &spec.inputs {
        if v.out_of_range == OutOfRange::Clamp {
            return Err(Error::Unsupported(format!(
                "input `{}`: FCL cannot clamp an input to its range",
                v.name
            )));
        }
        let _ = writeln!(s, "FUZZIFY {}", v.name);
        variable_lines(&mut s, v.enabled, v.range, &v.terms)?;
        let _ = writeln!(s, "END_FUZZIFY\n");
    }
    for v in &spec.outputs {
        let d = v.defuzzifier;
        let weighted = d.method.is_weighted();
        match d.integration {
            Integration::Midpoint { cells } if cells == FUZZYLITE_RESOLUTION => {}
            Integration::Exact if weighted => {}
            Integration::Exact
            | Integration::Midpoint { .. }
            | Integration::Trapezoid { .. }
            | Integration::Samples { .. } => {
                return Err(Error::Unsupported(format!(
                    "output `{}`: FCL integrates by fuzzylite's midpoint rule on 100 cells only, `{d}` cannot be written (convert with `-midpoint:100`)",
                    v.name
                )));
            }
        }
        if weighted && !crate::defuzz::weighted::reads_as_automatic(v.inference, &v.terms) {
            return Err(Error::Unsupported(format!(
                "output `{}`: FCL cannot say a weighted output's inference (`{:?}`); it reads as automatic",
                v.name, v.inference
            )));
        }
        let _ = writeln!(s, "DEFUZZIFY {}", v.name);
        variable_lines(&mut s, v.enabled, v.range, &v.terms)?;
        let _ = writeln!(s, "  METHOD : {};", method_name(d.method));
        let _ = writeln!(s, "  ACCU : {};", snorm_names(v.aggregation)[0]);
        let default = spec.no_rule_value(v).unwrap_or(f64::NAN);
        let _ = writeln!(
            s,
            "  DEFAULT := {}{};",
            fll::num(default),
            if v.lock_previous { " | NC" } else { "" }
        );
        if v.lock_range {
            let _ = writeln!(s, "  LOCK : RANGE;");
        }
        let _ = writeln!(s, "END_DEFUZZIFY\n");
    }
    let _ = writeln!(s, "RULEBLOCK rules");
    let _ = writeln!(s, "  AND : {};", tnorm_names(r.conjunction)[0]);
    let _ = writeln!(s, "  OR : {};", snorm_names(r.disjunction)[0]);
    let _ = writeln!(s, "  ACT : {};", tnorm_names(r.implication)[0]);
    for (i, text) in rules.iter().enumerate() {
        let _ = writeln!(s, "  RULE {} : {text};", i + 1);
    }
    let _ = writeln!(s, "END_RULEBLOCK\n\nEND_FUNCTION_BLOCK");
    Ok(s)
}

/// What writing `spec` as FCL says differently from the engine (each a sentence): the firing
/// threshold and the semantics, which the reader gives as fuzzylite's.
pub fn notes(spec: &EngineSpec) -> Vec<String> {
    let mut n = Vec::new();
    if spec.rules.firing_threshold != FUZZYLITE_THRESHOLD {
        n.push(format!(
            "the firing threshold {} is not written: fuzzylite fires a rule only from 1e-6",
            spec.rules.firing_threshold
        ));
    }
    if !spec.semantics.is_fuzzylite() {
        n.push(format!(
            "the semantics `{}` is not written: an FCL engine is read with fuzzylite's",
            spec.semantics.name()
        ));
    }
    if !spec.description.is_empty() {
        n.push("the description is not written: FCL has no place for it".into());
    }
    n
}
