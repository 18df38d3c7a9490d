//! Reading a `.fis` system: its sections and keys, its membership functions, its rules in index
//! form (Octave's hedges as a rule index's fractional part).

use super::{
    FUZZYLITE_SHAPES, MATLAB_POINTS, MAX_BYTES, MAX_COUNT, SHAPES, method_name, snorm, tnorm,
};
use crate::activation::Activation;
use crate::defuzz::{Defuzzifier, Integration, Method};
use crate::error::Result;
use crate::hedge::Hedge;
use crate::io::{located, shape_arity, shape_from};
use crate::membership::MembershipFunction as M;
use crate::membership::shapes::{Discrete, Function, Linear};
use crate::norm::{SNorm, TNorm};
use crate::rule::RuleName;
use crate::spec::{
    EngineSpec, Inference, InputSpec, OutOfRange, OutputSpec, RuleBaseSpec, TermSpec,
};
use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use core::fmt::Write as _;

struct Var {
    line: usize,
    name: Option<String>,
    range: Option<[f64; 2]>,
    mfs: Vec<(usize, usize, String, String, Params)>,
    /// fuzzylite's dialect: `Enabled=`, `Default=`, `LockPrevious=`, `LockRange=`.
    enabled: Option<bool>,
    default: Option<f64>,
    lock_previous: Option<bool>,
    lock_range: Option<bool>,
}

/// A membership function's parameters: numbers, or (fuzzylite's `function`) a formula.
enum Params {
    Numbers(Vec<f64>),
    Formula(String),
}

/// A number of fuzzylite's dialect (`nan`, `inf` too).
fn scalar(s: &str, line: usize, col: usize) -> Result<f64> {
    let t = unquote(s);
    match t.to_ascii_lowercase().as_str() {
        "nan" => Ok(f64::NAN),
        "inf" => Ok(f64::INFINITY),
        "-inf" => Ok(f64::NEG_INFINITY),
        _ => t
            .parse::<f64>()
            .map_err(|_| located(line, col, format!("`{t}` is not a number"))),
    }
}

/// A flag of fuzzylite's dialect: 1 is true (fuzzylite compares with 1 to within 1e-6).
fn flag(s: &str, line: usize, col: usize) -> Result<bool> {
    Ok((scalar(s, line, col)? - 1.0).abs() < 1e-6)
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

fn mf(kind: &str, params: &Params, line: usize, col: usize, n_inputs: usize) -> Result<M> {
    let p = match params {
        Params::Formula(expression) if kind == "function" => {
            return Ok(M::Function(Function {
                expression: expression.clone(),
            }));
        }
        Params::Formula(_) => {
            return Err(located(line, col, format!("{kind} takes numbers")));
        }
        Params::Numbers(p) => p.as_slice(),
    };
    if kind == "discretemf" {
        // fuzzylite's `[x1 y1 x2 y2 ...]`.
        if p.len() < 2 || p.len() % 2 != 0 {
            return Err(located(line, col, "discretemf takes pairs `x y`"));
        }
        return Ok(M::Discrete(Discrete {
            points: p.chunks(2).map(|c| [c[0], c[1]]).collect(),
        }));
    }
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
    match shape_from(SHAPES, kind, p).or_else(|| shape_from(FUZZYLITE_SHAPES, kind, p)) {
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
    // The fractions that Octave and fuzzylite both write: Octave reads them as powers (.05 is
    // mu^0.5, .2 mu^2, .3 mu^3, .4 mu^4, .01 mu^0.1), fuzzylite as its hedges (somewhat, very,
    // extremely, very very, seldom, and .99 any); the words carry the meaning of the engine's
    // semantics (`Hedge::meaning`).
    let hedges = match frac {
        0 => Vec::new(),
        1 => alloc::vec![Hedge::Seldom],
        5 => alloc::vec![Hedge::Somewhat],
        20 => alloc::vec![Hedge::Very],
        30 => alloc::vec![Hedge::Extremely],
        40 => alloc::vec![Hedge::Very, Hedge::Very],
        99 => alloc::vec![Hedge::Any],
        _ => {
            return Err(located(
                line,
                col,
                format!("`{x}`: the fractional part is not a hedge (.01, .05, .2, .3, .4, .99)"),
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
    let text = crate::io::document(text, MAX_BYTES)?;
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
    // Whether the file uses fuzzylite's `Enabled`, `Default`, `LockPrevious` or `LockRange`.
    let mut dialect = false;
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
                enabled: None,
                default: None,
                lock_previous: None,
                lock_range: None,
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
                } else if key == "Enabled" {
                    dialect = true;
                    v.enabled = Some(flag(value, line, vcol)?);
                } else if key == "Default" && sec == Sec::Output {
                    dialect = true;
                    v.default = Some(scalar(value, line, vcol)?);
                } else if key == "LockPrevious" && sec == Sec::Output {
                    dialect = true;
                    v.lock_previous = Some(flag(value, line, vcol)?);
                } else if key == "LockRange" {
                    dialect = true;
                    v.lock_range = Some(flag(value, line, vcol)?);
                } else if let Some(k) = key.strip_prefix("MF") {
                    // Terms are taken in the file's order, whatever their numbers say (as
                    // fuzzylite reads a file with a repeated `MF5=` and no `MF4=`).
                    if k.parse::<usize>().is_err() {
                        return Err(located(line, col, format!("unknown key `{key}`")));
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
                    let params = if kind == "function" {
                        // fuzzylite's formula consequent: `'f':'function',[sin(x)/x]`.
                        let text = rest[comma + 1..].trim();
                        let text = text
                            .strip_prefix('[')
                            .and_then(|t| t.strip_suffix(']'))
                            .unwrap_or(text);
                        Params::Formula(text.trim().to_string())
                    } else {
                        Params::Numbers(vector(&rest[comma + 1..], line, vcol)?)
                    };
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
    // fuzzylite writes `hybrid` (Mamdani and Takagi-Sugeno outputs) and `tsukamoto` systems;
    // like fuzzylite's reader, this one then gives every output `DefuzzMethod`.
    let (sugeno, mixed) = match text_of("Type", "mamdani").as_str() {
        "mamdani" => (false, false),
        "sugeno" => (true, false),
        "hybrid" | "tsukamoto" => (false, true),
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
    // Kept for Sugeno systems too: MATLAB and fuzzylite add the activations of a term up
    // whatever it says, Octave merges equal outputs with it (see `Semantics`).
    let aggregation = s_op("AggMethod", if sugeno { "sum" } else { "max" })?;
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
    if !mixed && sugeno != method.is_weighted() {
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
    let uses_fuzzylite_shapes = inputs.iter().chain(&outputs).any(|v| {
        v.mfs.iter().any(|(_, _, _, kind, _)| {
            kind == "discretemf"
                || kind == "function"
                || shape_arity(FUZZYLITE_SHAPES, kind).is_some()
        })
    });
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
    // MATLAB reads as many sections as the header counts: a count that contradicts the
    // sections is an error (fuzzylite, which ignores the counts, writes them right).
    for (key, found) in [
        ("NumInputs", inputs.len()),
        ("NumOutputs", outputs.len()),
        ("NumRules", rule_lines.len()),
    ] {
        if let Some((_, v, line, col)) = get(key) {
            let said = count(v, *line, *col)?;
            if said != found && !(key == "NumRules" && mixed) {
                return Err(located(
                    *line,
                    *col,
                    format!("{key}={said}, but the file has {found}"),
                ));
            }
        }
    }
    let mut spec = EngineSpec {
        // A file in fuzzylite's dialect (its keys, shapes or system types) is fuzzylite's.
        semantics: if dialect || mixed || uses_fuzzylite_shapes {
            crate::spec::Semantics::Fuzzylite
        } else {
            crate::spec::Semantics::Matlab
        },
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
            out_of_range: if v.lock_range == Some(true) {
                OutOfRange::Clamp
            } else {
                OutOfRange::AsGiven
            },
            enabled: v.enabled.unwrap_or(true),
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
            inference: Inference::Automatic,
            // None: the semantics' own (MATLAB's middle of the range, fuzzylite's NaN).
            default: v.default,
            lock_previous: v.lock_previous.unwrap_or(false),
            lock_range: v.lock_range.unwrap_or(false),
            enabled: v.enabled.unwrap_or(true),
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
            let v = &spec.inputs[k];
            if index == 0 && hedges == [Hedge::Any] {
                // fuzzylite's `.99`: `X is any`, always true.
                props.push(format!("{} is any", RuleName(&v.name)));
                continue;
            }
            if index == 0 {
                continue;
            }
            let term = v
                .terms
                .get(index - 1)
                .ok_or_else(|| bad(format!("input {} has no term {index}", k + 1)))?;
            let mut p = format!("{} is ", RuleName(&v.name));
            if not {
                p.push_str("not ");
            }
            for h in hedges {
                p.push_str(h.word());
                p.push(' ');
            }
            let _ = write!(p, "{}", RuleName(&term.name));
            props.push(p);
        }
        if props.is_empty() {
            // fuzzylite writes a rule it cannot express in .fis (a condition on an output) with
            // every input "don't care", and reading it back keeps a rule that never fires: in
            // its dialect the rule is left out, and the description says so.
            if spec.semantics.is_fuzzylite() {
                if !spec.description.is_empty() {
                    spec.description.push(' ');
                }
                let _ = write!(
                    spec.description,
                    "Line {line}: rule `{}` has no condition and is left out, as fuzzylite leaves it out.",
                    r.trim()
                );
                continue;
            }
            return Err(bad("every input is \"don't care\"".into()));
        }
        let mut cons = Vec::new();
        for (k, &x) in os.iter().enumerate() {
            if x == 0.0 {
                continue;
            }
            let (index, not, hedges) = hedges_of(x, line, col)?;
            let v = &spec.outputs[k];
            let term = index
                .checked_sub(1)
                .and_then(|i| v.terms.get(i))
                .ok_or_else(|| bad(format!("output {} has no term {x}", k + 1)))?;
            let mut c = format!("{} is ", RuleName(&v.name));
            if not {
                c.push_str("not ");
            }
            for h in hedges {
                c.push_str(h.word());
                c.push(' ');
            }
            let _ = write!(c, "{}", RuleName(&term.name));
            cons.push(c);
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
