//! Writing a `.fis` system (version 2.0, hedges in Octave's dialect), and the notes on what it
//! says differently from the engine.

use super::{FUZZYLITE_SHAPES, MATLAB_POINTS, SHAPES, method_name, snorm_name, tnorm_name};
use crate::activation::Activation;
use crate::defuzz::{Integration, Method};
use crate::error::{Error, Result};
use crate::hedge::Hedge;
use crate::io::shape_to;
use crate::membership::MembershipFunction as M;
use crate::membership::shapes::{Linear, Rectangle};
use crate::norm::SNorm;
use crate::rule::Antecedent;
use crate::spec::{EngineSpec, OutOfRange};
use alloc::format;
use alloc::string::String;
use alloc::vec::Vec;
use core::fmt::Write as _;

fn num(x: f64) -> String {
    crate::io::fll::num(x)
}

/// A term's `.fis` type and parameters, in fuzzylite's dialect too when `fuzzylite`.
fn mf_text(f: &M, fuzzylite: bool) -> Option<(&'static str, String)> {
    let numbers = |p: &[f64]| {
        let ps: Vec<String> = p.iter().map(|x| num(*x)).collect();
        format!("[{}]", ps.join(" "))
    };
    let (kind, p) = match f {
        M::Rectangle(Rectangle { start, end }) if fuzzylite => {
            ("rectmf", alloc::vec![*start, *end])
        }
        // trapmf with vertical sides is the same function.
        M::Rectangle(Rectangle { start, end }) => {
            ("trapmf", alloc::vec![*start, *start, *end, *end])
        }
        M::Linear(Linear { coefficients }) => ("linear", coefficients.clone()),
        M::Discrete(d) if fuzzylite => (
            "discretemf",
            d.points.iter().flat_map(|p| [p[0], p[1]]).collect(),
        ),
        M::Function(g) if fuzzylite => return Some(("function", format!("[{}]", g.expression))),
        _ => shape_to(SHAPES, f).or_else(|| {
            if fuzzylite {
                shape_to(FUZZYLITE_SHAPES, f)
            } else {
                None
            }
        })?,
    };
    Some((kind, numbers(&p)))
}

/// Rule `index` as index lists: `(inputs, outputs, weight, connection)`.
fn rule_indices(
    spec: &EngineSpec,
    index: usize,
    text: &str,
) -> Result<(Vec<String>, Vec<String>, f64, u8)> {
    let unsupported = |m: &str| Error::Unsupported(format!("rule `{text}`: {m} in .fis"));
    let rule = crate::rule::parse_rule(text).map_err(|e| Error::RuleSyntax {
        index,
        rule: text.into(),
        position: e.position,
        message: e.message,
    })?;
    let mut props = Vec::new();
    let mut connection = 0u8;
    fn flatten<'a>(
        a: &'a Antecedent,
        conn: &mut u8,
        out: &mut Vec<(&'a Antecedent, bool)>,
    ) -> bool {
        match a {
            Antecedent::And(x, y) | Antecedent::Or(x, y) => {
                let c = if matches!(a, Antecedent::And(..)) {
                    1
                } else {
                    2
                };
                if *conn != 0 && *conn != c {
                    return false;
                }
                *conn = c;
                flatten(x, conn, out) && flatten(y, conn, out)
            }
            Antecedent::Not(x) => match **x {
                Antecedent::Is { .. } => {
                    out.push((x, true));
                    true
                }
                _ => false,
            },
            Antecedent::Is { .. } => {
                out.push((a, false));
                true
            }
        }
    }
    if !flatten(&rule.antecedent, &mut connection, &mut props) {
        return Err(unsupported(
            "only a flat `and` or `or` of propositions can be written",
        ));
    }
    let mut ins = alloc::vec![String::from("0"); spec.inputs.len()];
    for (p, negated) in props {
        let Antecedent::Is {
            variable,
            hedges,
            term,
        } = p
        else {
            continue;
        };
        let Some(k) = spec.inputs.iter().position(|v| &v.name == variable) else {
            return Err(unsupported("a condition on an output cannot be written"));
        };
        if ins[k] != "0" {
            return Err(unsupported("an input named twice cannot be written"));
        }
        // A leading `not` is the index's sign (applied after the power hedge, as Octave does).
        let (not, rest) = match hedges.split_first() {
            Some((Hedge::Not, rest)) => (!negated, rest),
            _ => (negated, hedges.as_slice()),
        };
        let mut frac = "";
        match rest {
            [] => {}
            [Hedge::Very] => frac = ".2",
            [Hedge::Somewhat] => frac = ".05",
            [Hedge::Very, Hedge::Very] => frac = ".4",
            _ => return Err(unsupported("hedges other than very and somewhat")),
        }
        let t = spec.inputs[k]
            .terms
            .iter()
            .position(|x| &x.name == term)
            .ok_or_else(|| unsupported("an unknown term"))?;
        ins[k] = format!("{}{}{frac}", if not { "-" } else { "" }, t + 1);
    }
    if rule.consequent_hedges.iter().any(|h| !h.is_empty()) {
        return Err(unsupported("hedges on a consequent cannot be written"));
    }
    let mut outs = alloc::vec![String::from("0"); spec.outputs.len()];
    for (v, t) in &rule.consequents {
        let k = spec
            .outputs
            .iter()
            .position(|o| &o.name == v)
            .ok_or_else(|| unsupported("an unknown output"))?;
        let i = spec.outputs[k]
            .terms
            .iter()
            .position(|x| &x.name == t)
            .ok_or_else(|| unsupported("an unknown term"))?;
        if outs[k] != "0" {
            return Err(unsupported("an output set twice cannot be written"));
        }
        outs[k] = format!("{}", i + 1);
    }
    Ok((ins, outs, rule.weight, connection.max(1)))
}

/// Writes an engine as `.fis` (version 2.0; hedges in Octave's dialect). Rule tables are
/// written as the rules they stand for. Errors for what `.fis` cannot express (see the module
/// documentation); [`notes`] lists what it expresses differently.
pub fn write(spec: &EngineSpec) -> Result<String> {
    let rules = crate::rule::expanded_rules(spec)?;
    let r = &spec.rules;
    if spec.inputs.iter().any(|v| !v.enabled) || spec.outputs.iter().any(|v| !v.enabled) {
        return Err(Error::Unsupported(
            "disabled variables cannot be written in .fis".into(),
        ));
    }
    if r.activation != Activation::General {
        return Err(Error::Unsupported(
            "activation methods other than `general` cannot be written in .fis".into(),
        ));
    }
    let methods: Vec<Method> = spec.outputs.iter().map(|o| o.defuzzifier.method).collect();
    let Some(&method) = methods.first() else {
        return Err(Error::Unsupported("an engine without outputs".into()));
    };
    if methods.iter().any(|m| *m != method) {
        return Err(Error::Unsupported(
            ".fis has one defuzzifier for all outputs, this engine has several".into(),
        ));
    }
    let sugeno = method.is_weighted();
    let aggregation = spec.outputs[0].aggregation;
    if !sugeno && spec.outputs.iter().any(|o| o.aggregation != aggregation) {
        return Err(Error::Unsupported(
            ".fis has one aggregation for all outputs, this engine has several".into(),
        ));
    }
    if sugeno && spec.outputs.iter().any(|o| o.aggregation != SNorm::Sum) {
        return Err(Error::Unsupported(
            "a Sugeno .fis weighs every rule (its activations add up): a Takagi-Sugeno output aggregating otherwise cannot be written".into(),
        ));
    }
    let defuzz = method_name(method);
    // An engine with fuzzylite's semantics is written in fuzzylite's dialect: its extra
    // membership functions and its `Enabled`, `Default`, `LockPrevious`, `LockRange` keys.
    let fuzzylite = spec.semantics.is_fuzzylite();
    let mut s = String::new();
    let _ = writeln!(s, "[System]");
    let _ = writeln!(s, "Name='{}'", spec.name);
    let _ = writeln!(s, "Type='{}'", if sugeno { "sugeno" } else { "mamdani" });
    let _ = writeln!(s, "Version=2.0");
    let _ = writeln!(s, "NumInputs={}", spec.inputs.len());
    let _ = writeln!(s, "NumOutputs={}", spec.outputs.len());
    let _ = writeln!(s, "NumRules={}", rules.len());
    let _ = writeln!(s, "AndMethod='{}'", tnorm_name(r.conjunction));
    let _ = writeln!(s, "OrMethod='{}'", snorm_name(r.disjunction));
    let _ = writeln!(s, "ImpMethod='{}'", tnorm_name(r.implication));
    let _ = writeln!(s, "AggMethod='{}'", snorm_name(aggregation));
    let _ = writeln!(s, "DefuzzMethod='{defuzz}'");
    for v in spec.variables() {
        let (what, name, range, terms) = (
            if v.is_output { "Output" } else { "Input" },
            v.name,
            v.range,
            v.terms,
        );
        let _ = writeln!(s, "\n[{what}{}]", v.index + 1);
        let _ = writeln!(s, "Name='{name}'");
        let _ = writeln!(s, "Range=[{} {}]", num(range[0]), num(range[1]));
        if fuzzylite {
            let (enabled, lock_range) = if v.is_output {
                let o = &spec.outputs[v.index];
                (o.enabled, o.lock_range)
            } else {
                let i = &spec.inputs[v.index];
                (i.enabled, i.out_of_range == OutOfRange::Clamp)
            };
            let _ = writeln!(s, "Enabled={}", u8::from(enabled));
            if v.is_output {
                let o = &spec.outputs[v.index];
                let d = spec.no_rule_value(o).unwrap_or(f64::NAN);
                let _ = writeln!(s, "Default={}", num(d));
                let _ = writeln!(s, "LockPrevious={}", u8::from(o.lock_previous));
            }
            let _ = writeln!(s, "LockRange={}", u8::from(lock_range));
        }
        let _ = writeln!(s, "NumMFs={}", terms.len());
        for (i, t) in terms.iter().enumerate() {
            let Some((kind, p)) = mf_text(&t.function, fuzzylite) else {
                return Err(Error::Unsupported(format!(
                    "{what} `{name}`, term `{}`: .fis has no `{}` membership function",
                    t.name,
                    t.function.kind()
                )));
            };
            if sugeno && what == "Output" && !matches!(kind, "constant" | "linear") {
                return Err(Error::Unsupported(format!(
                    "output `{name}`, term `{}`: a Sugeno .fis output is constant or linear",
                    t.name
                )));
            }
            if let M::Linear(Linear { coefficients }) = &t.function
                && coefficients.len() != spec.inputs.len() + 1
            {
                return Err(Error::Unsupported(format!(
                    "output `{name}`, term `{}`: a .fis linear term has one coefficient per input and a constant",
                    t.name
                )));
            }
            let _ = writeln!(s, "MF{}='{}':'{kind}',{p}", i + 1, t.name);
        }
    }
    let _ = writeln!(s, "\n[Rules]");
    for (index, text) in rules.iter().enumerate() {
        let (ins, outs, weight, conn) = rule_indices(spec, index, text)?;
        let _ = writeln!(
            s,
            "{}, {} ({}) : {conn}",
            ins.join(" "),
            outs.join(" "),
            num(weight)
        );
    }
    Ok(s)
}

/// What writing `spec` as `.fis` says differently from the engine (each a sentence): the
/// settings `.fis` leaves to the tool that reads it.
pub fn notes(spec: &EngineSpec) -> Vec<String> {
    let mut n = Vec::new();
    for o in &spec.outputs {
        let d = o.defuzzifier;
        if !d.method.is_weighted()
            && d.integration
                != (Integration::Samples {
                    points: MATLAB_POINTS,
                })
        {
            n.push(format!(
                "output `{}`: .fis has no integration setting; `{d}` becomes the reader's (MATLAB: samples:101)",
                o.name
            ));
        }
        let mid = 0.5 * (o.range[0] + o.range[1]);
        if spec.no_rule_value(o).is_none_or(|v| v != mid) {
            n.push(format!(
                "output `{}`: .fis has no default value; the reader's applies (MATLAB: the middle of the range)",
                o.name
            ));
        }
        if o.lock_previous || o.lock_range {
            n.push(format!(
                "output `{}`: lock-previous and lock-range are not written",
                o.name
            ));
        }
    }
    for v in &spec.inputs {
        if v.out_of_range == OutOfRange::Clamp {
            n.push(format!(
                "input `{}`: .fis does not clamp inputs to the range",
                v.name
            ));
        }
    }
    if spec.rules.firing_threshold != 0.0 {
        n.push(format!(
            "the firing threshold {} is not written (.fis tools fire every positive activation)",
            spec.rules.firing_threshold
        ));
    }
    n
}
