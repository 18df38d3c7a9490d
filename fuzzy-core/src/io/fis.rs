//! MATLAB's and Octave's `.fis`: [`parse`] a fuzzy inference system into an [`EngineSpec`],
//! [`write()`] one back.
//!
//! Read: `[System]`, `[Input N]`, `[Output N]`, `[Rules]`, version 2.0 and older files, and
//! Octave's dialect (`#` and `%` comments, spaces around `=`, hedges as the fractional part of a
//! rule index: `.05` somewhat, `.2` very, `.4` very very). Membership functions: trimf, trapmf,
//! gaussmf, gauss2mf, gbellmf, sigmf, dsigmf, psigmf, smf, zmf, pimf, and Sugeno's constant and
//! linear. Rules in index form, `1 2, 3 (1) : 1`, with 0 for "don't care", a negative index for
//! NOT, and 1/2 for AND/OR. Mamdani and Sugeno systems with every method name the two toolboxes
//! write.
//!
//! What `.fis` leaves to the tool, a reader must decide; this one follows MATLAB: the centroid and
//! the other integral defuzzifiers sample `linspace(lo, hi, 101)` (`centroid-samples:101`; Octave
//! integrates by the trapezoid rule instead: evaluate with `centroid-trapezoid:101` to match it),
//! and an output with no rule fired is the middle of its range. `dsigmf` is read as
//! `|sig1 - sig2|` (fuzzylite's `SigmoidDifference`), which is MATLAB's `sig1 - sig2` wherever
//! that is not negative, as in every usual use.
//!
//! Written with errors for what `.fis` cannot say: shapes it lacks (ramp, concave, cosine,
//! spike, discrete, formulas), rules that are not a flat `and` or `or` of one proposition per
//! input (parentheses, an input named twice, outputs in conditions, hedges other than very and
//! somewhat), activation methods other than `general`, an aggregation or operator it has no
//! name for. [`notes`] lists what it says differently (the integration, the firing threshold,
//! clamped inputs, defaults, lock-previous).

use super::{ShapeName, located, shape_from, shape_to};
use crate::activation::Activation;
use crate::defuzz::{Defuzzifier, Integration, Method};
use crate::error::{Error, Result};
use crate::hedge::Hedge;
use crate::membership::MembershipFunction as M;
use crate::membership::shapes::{Linear, Rectangle};
use crate::norm::{SNorm, TNorm};
use crate::rule::Antecedent;
use crate::spec::{EngineSpec, InputSpec, OutOfRange, OutputSpec, RuleBaseSpec, TermSpec};
use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use core::fmt::Write as _;

/// MATLAB's number of points for the integral defuzzifiers.
pub const MATLAB_POINTS: usize = 101;

/// The largest document accepted.
pub const MAX_BYTES: usize = super::yaml::MAX_BYTES;

/// The most variables, terms per variable and rules a `.fis` may declare (bounds memory).
const MAX_COUNT: usize = 100_000;

struct Var {
    line: usize,
    name: Option<String>,
    range: Option<[f64; 2]>,
    mfs: Vec<(usize, usize, String, String, Vec<f64>)>,
}

/// MATLAB's and Octave's names of a t-norm: the one written, then the others read.
fn tnorm_names(t: TNorm) -> &'static [&'static str] {
    match t {
        TNorm::Minimum => &["min", "minimum"],
        TNorm::Product => &["prod", "product", "algebraic_product"],
        TNorm::BoundedDifference => &["bounded_difference"],
        TNorm::DrasticProduct => &["drastic_product"],
        TNorm::EinsteinProduct => &["einstein_product"],
        TNorm::HamacherProduct => &["hamacher_product"],
        TNorm::NilpotentMinimum => &["nilpotent_minimum"],
    }
}

/// MATLAB's and Octave's names of an s-norm: the one written, then the others read.
fn snorm_names(s: SNorm) -> &'static [&'static str] {
    match s {
        SNorm::Maximum => &["max", "maximum"],
        SNorm::ProbabilisticSum => &["probor", "algebraic_sum"],
        SNorm::Sum => &["sum"],
        SNorm::BoundedSum => &["bounded_sum"],
        SNorm::DrasticSum => &["drastic_sum"],
        SNorm::EinsteinSum => &["einstein_sum"],
        SNorm::HamacherSum => &["hamacher_sum"],
        SNorm::NilpotentMaximum => &["nilpotent_maximum"],
    }
}

/// MATLAB's name of a defuzzification method.
fn method_name(m: Method) -> &'static str {
    match m {
        Method::Centroid => "centroid",
        Method::Bisector => "bisector",
        Method::MeanOfMaximum => "mom",
        Method::SmallestOfMaximum => "som",
        Method::LargestOfMaximum => "lom",
        Method::WeightedAverage => "wtaver",
        Method::WeightedSum => "wtsum",
    }
}

fn tnorm(name: &str) -> Option<TNorm> {
    TNorm::ALL
        .into_iter()
        .find(|t| tnorm_names(*t).contains(&name))
}

fn snorm(name: &str) -> Option<SNorm> {
    SNorm::ALL
        .into_iter()
        .find(|t| snorm_names(*t).contains(&name))
}

fn tnorm_name(t: TNorm) -> &'static str {
    tnorm_names(t)[0]
}

fn snorm_name(s: SNorm) -> &'static str {
    snorm_names(s)[0]
}

/// `'text'` or `text`.
fn unquote(s: &str) -> &str {
    let s = s.trim();
    s.strip_prefix('\'')
        .and_then(|t| t.strip_suffix('\''))
        .unwrap_or(s)
}

/// `[1 2 3]` (commas or spaces).
fn vector(s: &str, line: usize, col: usize) -> Result<Vec<f64>> {
    let t = s.trim();
    let inner = t
        .strip_prefix('[')
        .and_then(|t| t.strip_suffix(']'))
        .ok_or_else(|| located(line, col, format!("expected `[numbers]`, got `{t}`")))?;
    inner
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|w| !w.is_empty())
        .map(|w| {
            w.parse::<f64>()
                .map_err(|_| located(line, col, format!("`{w}` is not a number")))
        })
        .collect()
}

fn count(s: &str, line: usize, col: usize) -> Result<usize> {
    match unquote(s).parse::<usize>() {
        Ok(n) if n <= MAX_COUNT => Ok(n),
        _ => Err(located(
            line,
            col,
            format!("`{s}` is not a count (0 to {MAX_COUNT})"),
        )),
    }
}

/// MATLAB's names and parameter orders of the shapes (`gaussmf [sigma c]`, `gauss2mf
/// [sig1 c1 sig2 c2]`; the rest in our field order).
const SHAPES: &[ShapeName] = &[
    ("trimf", "triangle", &[0, 1, 2]),
    ("trapmf", "trapezoid", &[0, 1, 2, 3]),
    ("gaussmf", "gaussian", &[1, 0]),
    ("gauss2mf", "gaussian2", &[1, 0, 3, 2]),
    ("gbellmf", "bell", &[0, 1, 2]),
    ("sigmf", "sigmoid", &[0, 1]),
    ("dsigmf", "diff_sigmoid", &[0, 1, 2, 3]),
    ("psigmf", "prod_sigmoid", &[0, 1, 2, 3]),
    ("smf", "s_shape", &[0, 1]),
    ("zmf", "z_shape", &[0, 1]),
    ("pimf", "pi_shape", &[0, 1, 2, 3]),
    ("constant", "constant", &[0]),
];

/// The shapes without a row in [`SHAPES`]: written by their own code (`mf_text`), or with no
/// `.fis` form at all (writing one is an error that names it).
#[cfg(test)]
const WRITTEN_OTHERWISE: &[&str] = &["rectangle", "linear"];
#[cfg(test)]
const NO_FORM: &[&str] = &[
    "ramp", "concave", "cosine", "spike", "discrete", "function", "scaled",
];

fn mf(kind: &str, p: &[f64], line: usize, col: usize, n_inputs: usize) -> Result<M> {
    let count = |n: usize| {
        located(
            line,
            col,
            format!("{kind} takes {n} parameters, got {}", p.len()),
        )
    };
    if kind == "linear" {
        if p.len() != n_inputs + 1 {
            return Err(count(n_inputs + 1));
        }
        return Ok(M::Linear(Linear {
            coefficients: p.to_vec(),
        }));
    }
    match shape_from(SHAPES, kind, p) {
        Some(Ok(f)) => Ok(f),
        Some(Err(n)) => Err(count(n)),
        None => Err(located(
            line,
            col,
            format!("unknown membership function type `{kind}`"),
        )),
    }
}

/// A rule index's hedges, from its fractional part (Octave's dialect).
fn hedges_of(x: f64, line: usize, col: usize) -> Result<(usize, bool, Vec<Hedge>)> {
    if !x.is_finite() {
        return Err(located(line, col, format!("`{x}` is not a term index")));
    }
    let not = x < 0.0;
    let a = x.abs();
    let whole = a.trunc();
    let frac = ((a - whole) * 100.0).round() as i64;
    let hedges = match frac {
        0 => Vec::new(),
        5 => alloc::vec![Hedge::Somewhat],
        20 => alloc::vec![Hedge::Very],
        40 => alloc::vec![Hedge::Very, Hedge::Very],
        30 => {
            return Err(located(
                line,
                col,
                "Octave's hedge .3 (mu^3, \"extremely\") has no equivalent here",
            ));
        }
        _ => {
            return Err(located(
                line,
                col,
                format!("`{x}`: the fractional part is not a hedge (.05, .2, .4)"),
            ));
        }
    };
    if whole > MAX_COUNT as f64 {
        return Err(located(line, col, format!("`{x}` is not a term index")));
    }
    Ok((whole as usize, not, hedges))
}

/// Parses a `.fis` system. Errors carry the line and column.
pub fn parse(text: &str) -> Result<EngineSpec> {
    if text.len() > MAX_BYTES {
        return Err(Error::Parse {
            line: None,
            column: None,
            message: format!("document is larger than {MAX_BYTES} bytes"),
        });
    }
    #[derive(PartialEq)]
    enum Sec {
        None,
        System,
        Input,
        Output,
        Rules,
    }
    let mut sec = Sec::None;
    let mut system: Vec<(String, String, usize, usize)> = Vec::new();
    let mut inputs: Vec<Var> = Vec::new();
    let mut outputs: Vec<Var> = Vec::new();
    let mut rule_lines: Vec<(usize, usize, String)> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        // Comments: `#` or `%` outside quotes.
        let mut content = raw;
        let mut quoted = false;
        for (k, c) in raw.char_indices() {
            match c {
                '\'' => quoted = !quoted,
                '#' | '%' if !quoted => {
                    content = &raw[..k];
                    break;
                }
                _ => {}
            }
        }
        let indent = content.len() - content.trim_start().len();
        let col = indent + 1;
        let t = content.trim();
        if t.is_empty() {
            continue;
        }
        if t.starts_with('[') && t.ends_with(']') && !t.contains('=') {
            let name: String = t[1..t.len() - 1]
                .chars()
                .filter(|c| !c.is_whitespace())
                .collect();
            let lower = name.to_ascii_lowercase();
            let var = || Var {
                line,
                name: None,
                range: None,
                mfs: Vec::new(),
            };
            sec = if lower == "system" {
                Sec::System
            } else if lower == "rules" {
                Sec::Rules
            } else if let Some(n) = lower.strip_prefix("input") {
                if n.parse::<usize>().ok() != Some(inputs.len() + 1) {
                    return Err(located(
                        line,
                        col,
                        format!("expected [Input{}], got {t}", inputs.len() + 1),
                    ));
                }
                inputs.push(var());
                Sec::Input
            } else if let Some(n) = lower.strip_prefix("output") {
                if n.parse::<usize>().ok() != Some(outputs.len() + 1) {
                    return Err(located(
                        line,
                        col,
                        format!("expected [Output{}], got {t}", outputs.len() + 1),
                    ));
                }
                outputs.push(var());
                Sec::Output
            } else {
                return Err(located(line, col, format!("unknown section {t}")));
            };
            continue;
        }
        if sec == Sec::Rules {
            rule_lines.push((line, col, t.to_string()));
            continue;
        }
        let Some(eq) = t.find('=') else {
            return Err(located(
                line,
                col,
                format!("expected `Key=value`, got `{t}`"),
            ));
        };
        let key = t[..eq].trim();
        let value = t[eq + 1..].trim();
        let vcol = col + eq + 1;
        match sec {
            Sec::None | Sec::Rules => {
                return Err(located(line, col, "expected a [Section] first"));
            }
            Sec::System => system.push((key.to_string(), value.to_string(), line, vcol)),
            Sec::Input | Sec::Output => {
                let v = if sec == Sec::Input {
                    inputs.last_mut()
                } else {
                    outputs.last_mut()
                };
                let Some(v) = v else { continue };
                if key == "Name" {
                    v.name = Some(unquote(value).to_string());
                } else if key == "Range" {
                    let r = vector(value, line, vcol)?;
                    if r.len() != 2 {
                        return Err(located(line, vcol, "a range is two numbers"));
                    }
                    v.range = Some([r[0], r[1]]);
                } else if key == "NumMFs" {
                    count(value, line, vcol)?;
                } else if let Some(k) = key.strip_prefix("MF") {
                    if k.parse::<usize>().ok() != Some(v.mfs.len() + 1) {
                        return Err(located(
                            line,
                            col,
                            format!("expected MF{}, got {key}", v.mfs.len() + 1),
                        ));
                    }
                    // 'name':'type',[params]
                    let parts: Vec<&str> = value.splitn(2, ':').collect();
                    let (name, rest) = match parts.as_slice() {
                        [n, r] => (unquote(n), *r),
                        _ => {
                            return Err(located(line, vcol, "expected 'name':'type',[parameters]"));
                        }
                    };
                    let Some(comma) = rest.find(',') else {
                        return Err(located(line, vcol, "expected 'name':'type',[parameters]"));
                    };
                    let kind = unquote(&rest[..comma]).to_string();
                    let params = vector(&rest[comma + 1..], line, vcol)?;
                    v.mfs.push((line, vcol, name.to_string(), kind, params));
                } else {
                    return Err(located(line, col, format!("unknown key `{key}`")));
                }
            }
        }
    }
    let get = |k: &str| system.iter().find(|(key, ..)| key == k);
    let text_of = |k: &str, default: &str| -> String {
        get(k).map_or(default.to_string(), |(_, v, ..)| {
            unquote(v).to_ascii_lowercase()
        })
    };
    let sugeno = match text_of("Type", "mamdani").as_str() {
        "mamdani" => false,
        "sugeno" => true,
        other => {
            let (line, col) = get("Type").map_or((1, 1), |(_, _, l, c)| (*l, *c));
            return Err(located(line, col, format!("unknown system type `{other}`")));
        }
    };
    let op = |k: &str, default: &str| -> (String, usize, usize) {
        let (line, col) = get(k).map_or((1, 1), |(_, _, l, c)| (*l, *c));
        (text_of(k, default), line, col)
    };
    let t_op = |k: &str, default: &str| -> Result<TNorm> {
        let (name, line, col) = op(k, default);
        tnorm(&name).ok_or_else(|| located(line, col, format!("{k}: unknown method `{name}`")))
    };
    let s_op = |k: &str, default: &str| -> Result<SNorm> {
        let (name, line, col) = op(k, default);
        snorm(&name).ok_or_else(|| located(line, col, format!("{k}: unknown method `{name}`")))
    };
    let conjunction = t_op("AndMethod", "min")?;
    let disjunction = s_op("OrMethod", "max")?;
    let implication = t_op("ImpMethod", if sugeno { "prod" } else { "min" })?;
    let aggregation = if sugeno {
        // Sugeno systems weigh every rule: the activations of a term add up.
        SNorm::Sum
    } else {
        s_op("AggMethod", "max")?
    };
    let (dname, dline, dcol) = op("DefuzzMethod", if sugeno { "wtaver" } else { "centroid" });
    let Some(method) = Method::ALL.into_iter().find(|m| method_name(*m) == dname) else {
        return Err(located(
            dline,
            dcol,
            format!("DefuzzMethod: unknown method `{dname}`"),
        ));
    };
    // MATLAB samples the integral defuzzifiers' set at 101 points.
    let integration = if method.is_weighted() {
        Integration::Exact
    } else {
        Integration::Samples {
            points: MATLAB_POINTS,
        }
    };
    if sugeno != method.is_weighted() {
        return Err(located(
            dline,
            dcol,
            format!(
                "a {} system cannot defuzzify by `{dname}`",
                if sugeno { "sugeno" } else { "mamdani" }
            ),
        ));
    }
    let n_inputs = inputs.len();
    let finish = |v: &Var, what: &str, k: usize| -> Result<(String, [f64; 2], Vec<TermSpec>)> {
        let name = v
            .name
            .clone()
            .ok_or_else(|| located(v.line, 1, format!("[{what}{k}] has no Name")))?;
        let range = v
            .range
            .ok_or_else(|| located(v.line, 1, format!("[{what}{k}] has no Range")))?;
        let terms = v
            .mfs
            .iter()
            .map(|(line, col, name, kind, p)| {
                Ok(TermSpec {
                    name: name.clone(),
                    function: mf(kind, p, *line, *col, n_inputs)?,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok((name, range, terms))
    };
    let mut spec = EngineSpec {
        name: get("Name").map_or(String::new(), |(_, v, ..)| unquote(v).to_string()),
        description: String::new(),
        inputs: Vec::new(),
        outputs: Vec::new(),
        rules: RuleBaseSpec {
            conjunction,
            disjunction,
            implication,
            firing_threshold: 0.0,
            activation: Activation::General,
            text: Vec::new(),
            tables: Vec::new(),
        },
    };
    for (k, v) in inputs.iter().enumerate() {
        let (name, range, terms) = finish(v, "Input", k + 1)?;
        spec.inputs.push(InputSpec {
            name,
            range,
            out_of_range: OutOfRange::AsGiven,
            enabled: true,
            terms,
        });
    }
    for (k, v) in outputs.iter().enumerate() {
        let (name, range, terms) = finish(v, "Output", k + 1)?;
        spec.outputs.push(OutputSpec {
            name,
            range,
            aggregation,
            defuzzifier: Defuzzifier {
                method,
                integration,
            },
            default: Some(0.5 * (range[0] + range[1])),
            lock_previous: false,
            lock_range: false,
            enabled: true,
            terms,
        });
    }
    // Rules: `in_1 ... in_n, out_1 ... out_m (weight) : connection`.
    for (line, col, r) in rule_lines {
        let bad = |m: String| located(line, col, format!("rule `{r}`: {m}"));
        let (lhs, rest) = r
            .split_once(',')
            .ok_or_else(|| bad("expected `inputs, outputs (weight) : connection`".into()))?;
        let (outs, rest) = rest
            .split_once('(')
            .ok_or_else(|| bad("expected `(weight)`".into()))?;
        let (weight, conn) = rest
            .split_once(')')
            .ok_or_else(|| bad("expected `)`".into()))?;
        let conn = conn.trim().trim_start_matches(':').trim();
        let nums = |s: &str| -> Result<Vec<f64>> {
            s.split_whitespace()
                .map(|w| {
                    w.parse::<f64>()
                        .map_err(|_| bad(format!("`{w}` is not a number")))
                })
                .collect()
        };
        let ins = nums(lhs)?;
        let os = nums(outs)?;
        if ins.len() != spec.inputs.len() || os.len() != spec.outputs.len() {
            return Err(bad(format!(
                "expected {} input and {} output indices",
                spec.inputs.len(),
                spec.outputs.len()
            )));
        }
        let weight: f64 = weight
            .trim()
            .parse()
            .map_err(|_| bad(format!("`{}` is not a weight", weight.trim())))?;
        let joiner = match conn {
            "1" => " and ",
            "2" => " or ",
            other => {
                return Err(bad(format!(
                    "connection `{other}` is not 1 (and) or 2 (or)"
                )));
            }
        };
        let mut props = Vec::new();
        for (k, &x) in ins.iter().enumerate() {
            let (index, not, hedges) = hedges_of(x, line, col)?;
            if index == 0 {
                continue;
            }
            let v = &spec.inputs[k];
            let term = v
                .terms
                .get(index - 1)
                .ok_or_else(|| bad(format!("input {} has no term {index}", k + 1)))?;
            let mut p = format!("{} is ", v.name);
            if not {
                p.push_str("not ");
            }
            for h in hedges {
                p.push_str(h.word());
                p.push(' ');
            }
            p.push_str(&term.name);
            props.push(p);
        }
        if props.is_empty() {
            return Err(bad("every input is \"don't care\"".into()));
        }
        let mut cons = Vec::new();
        for (k, &x) in os.iter().enumerate() {
            if x == 0.0 {
                continue;
            }
            if !x.is_finite() || x < 0.0 || x.fract() != 0.0 {
                return Err(bad(format!(
                    "output index `{x}`: negated or hedged consequents are not supported"
                )));
            }
            let v = &spec.outputs[k];
            let term = v
                .terms
                .get(x as usize - 1)
                .ok_or_else(|| bad(format!("output {} has no term {x}", k + 1)))?;
            cons.push(format!("{} is {}", v.name, term.name));
        }
        if cons.is_empty() {
            return Err(bad("the rule sets no output".into()));
        }
        let mut text = format!("if {} then {}", props.join(joiner), cons.join(" and "));
        if weight != 1.0 {
            let _ = write!(text, " with {weight}");
        }
        spec.rules.text.push(text);
    }
    Ok(spec)
}

fn num(x: f64) -> String {
    super::fll::num(x)
}

fn mf_text(f: &M) -> Option<(&'static str, Vec<f64>)> {
    match f {
        // trapmf with vertical sides is the same function.
        M::Rectangle(Rectangle { start, end }) => {
            Some(("trapmf", alloc::vec![*start, *start, *end, *end]))
        }
        M::Linear(Linear { coefficients }) => Some(("linear", coefficients.clone())),
        _ => shape_to(SHAPES, f),
    }
}

/// A rule as index lists: `(inputs, outputs, weight, connection)`.
fn rule_indices(spec: &EngineSpec, text: &str) -> Result<(Vec<String>, Vec<String>, f64, u8)> {
    let unsupported = |m: &str| Error::Unsupported(format!("rule `{text}`: {m} in .fis"));
    let rule = crate::rule::parse_rule(text).map_err(|e| Error::RuleSyntax {
        index: 0,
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
        let _ = writeln!(s, "NumMFs={}", terms.len());
        for (i, t) in terms.iter().enumerate() {
            let Some((kind, p)) = mf_text(&t.function) else {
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
            if kind == "linear" && p.len() != spec.inputs.len() + 1 {
                return Err(Error::Unsupported(format!(
                    "output `{name}`, term `{}`: a .fis linear term has one coefficient per input and a constant",
                    t.name
                )));
            }
            let ps: Vec<String> = p.iter().map(|x| num(*x)).collect();
            let _ = writeln!(s, "MF{}='{}':'{kind}',[{}]", i + 1, t.name, ps.join(" "));
        }
    }
    let _ = writeln!(s, "\n[Rules]");
    for text in &rules {
        let (ins, outs, weight, conn) = rule_indices(spec, text)?;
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
        if o.default.is_none_or(|v| v != mid) {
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

/// Reads a `.fis` system from a file.
pub fn read_file(path: impl AsRef<std::path::Path>) -> Result<EngineSpec> {
    parse(&super::read_text(path.as_ref(), MAX_BYTES)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every shape has a `.fis` name, its own code, or is known to have no `.fis` form: a new
    /// shape fails here until it is one of the three.
    #[test]
    fn every_shape_has_a_fis_decision() {
        for kind in M::KINDS {
            let places = [
                SHAPES.iter().any(|s| s.1 == *kind),
                WRITTEN_OTHERWISE.contains(kind),
                NO_FORM.contains(kind),
            ];
            assert_eq!(
                places.iter().filter(|p| **p).count(),
                1,
                "`{kind}`: give it a row in fis::SHAPES, or list it in WRITTEN_OTHERWISE or NO_FORM"
            );
        }
    }

    /// Every norm and method is read back by the name it is written with.
    #[test]
    fn names_round_trip() {
        for t in TNorm::ALL {
            assert_eq!(tnorm(tnorm_name(t)), Some(t));
        }
        for s in SNorm::ALL {
            assert_eq!(snorm(snorm_name(s)), Some(s));
        }
        for m in Method::ALL {
            assert!(
                Method::ALL
                    .iter()
                    .filter(|n| method_name(**n) == method_name(m))
                    .count()
                    == 1
            );
        }
    }
}
