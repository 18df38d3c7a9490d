//! The fuzzylite language (`.fll`): [`parse`] an engine into an [`EngineSpec`], [`write()`] one
//! back.
//!
//! Read: `Engine`, `InputVariable` and `OutputVariable` with every option (`enabled`, `range`,
//! `lock-range`, `aggregation`, `defuzzifier` with its resolution or Takagi-Sugeno type,
//! `default`, `lock-previous`, `description`), every term type of fuzzylite but `Binary`, and
//! `RuleBlock`s with `conjunction`, `disjunction`, `implication`, `activation` and text rules
//! with hedges and weights. An engine read from `.fll` fires a rule only above 1e-6, as
//! fuzzylite does (`firing_threshold`), and a defuzzifier without resolution takes fuzzylite's
//! default, 100.
//!
//! Not expressible, and so an error rather than a silent change: disabled rule blocks,
//! `Binary` terms, Tsukamoto defuzzification, several rule blocks with different
//! operators. (`NormalizedSum` is read as `BoundedSum`, which it equals in fuzzylite 6 and 7.)
//! Written: an exact, trapezoid or sampled integration (fuzzylite
//! integrates only by the midpoint rule). Written with a change of meaning, and so documented
//! here: an output without a default is written with `default: nan` (fuzzylite has no "error
//! when nothing fires"), and the firing threshold is fuzzylite's own whatever the engine's.

use super::{ShapeName, located, shape_arity, shape_from, shape_to};
use crate::activation::Activation;
use crate::defuzz::{Defuzzifier, Integration, Method};
use crate::error::{Error, Result};
use crate::membership::MembershipFunction as M;
use crate::membership::shapes::{Discrete, Function, Linear, Scaled};
use crate::norm::{SNorm, TNorm};
use crate::spec::{EngineSpec, InputSpec, OutOfRange, OutputSpec, RuleBaseSpec, TermSpec};
use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use core::fmt::Write as _;

/// fuzzylite's names and parameter orders of the shapes.
const SHAPES: &[ShapeName] = &[
    ("Triangle", "triangle", &[0, 1, 2]),
    ("Trapezoid", "trapezoid", &[0, 1, 2, 3]),
    ("Rectangle", "rectangle", &[0, 1]),
    ("Gaussian", "gaussian", &[0, 1]),
    ("GaussianProduct", "gaussian2", &[0, 1, 2, 3]),
    // Bell center width slope; Sigmoid inflection slope; Sigmoid* left rising falling right.
    ("Bell", "bell", &[1, 2, 0]),
    ("Sigmoid", "sigmoid", &[1, 0]),
    ("SigmoidDifference", "diff_sigmoid", &[1, 0, 2, 3]),
    ("SigmoidProduct", "prod_sigmoid", &[1, 0, 2, 3]),
    ("SShape", "s_shape", &[0, 1]),
    ("ZShape", "z_shape", &[0, 1]),
    ("PiShape", "pi_shape", &[0, 1, 2, 3]),
    ("Ramp", "ramp", &[0, 1]),
    ("Concave", "concave", &[0, 1]),
    ("Cosine", "cosine", &[0, 1]),
    ("Spike", "spike", &[0, 1]),
    ("Constant", "constant", &[0]),
];

/// The shapes without a row in [`SHAPES`], which `term` and `term_body` read and write by
/// their own code (a list of points or coefficients, a formula, a height).
#[cfg(test)]
const WRITTEN_OTHERWISE: &[&str] = &["discrete", "linear", "function", "scaled"];

/// fuzzylite's resolution when a `.fll` names an integral defuzzifier without one.
pub const DEFAULT_RESOLUTION: usize = 100;

/// The largest document accepted.
pub const MAX_BYTES: usize = super::yaml::MAX_BYTES;

#[derive(PartialEq)]
enum Section {
    None,
    Engine,
    Input,
    Output,
    Rules,
}

/// The operators of the rule blocks read so far, to merge several blocks into one rule base.
#[derive(Default)]
struct Block {
    conjunction: Option<TNorm>,
    disjunction: Option<SNorm>,
    implication: Option<TNorm>,
    activation: Option<Activation>,
}

/// fuzzylite's names of a t-norm: the one it writes, then any other it reads.
fn tnorm_names(t: TNorm) -> &'static [&'static str] {
    match t {
        TNorm::Minimum => &["Minimum"],
        TNorm::Product => &["AlgebraicProduct"],
        TNorm::BoundedDifference => &["BoundedDifference"],
        TNorm::DrasticProduct => &["DrasticProduct"],
        TNorm::EinsteinProduct => &["EinsteinProduct"],
        TNorm::HamacherProduct => &["HamacherProduct"],
        TNorm::NilpotentMinimum => &["NilpotentMinimum"],
    }
}

/// fuzzylite's names of an s-norm: the one it writes, then any other it reads.
fn snorm_names(s: SNorm) -> &'static [&'static str] {
    match s {
        SNorm::Maximum => &["Maximum"],
        SNorm::ProbabilisticSum => &["AlgebraicSum"],
        // fuzzylite 6 and 7 compute NormalizedSum as (a + b) / max(1, a + b): BoundedSum.
        SNorm::BoundedSum => &["BoundedSum", "NormalizedSum"],
        SNorm::DrasticSum => &["DrasticSum"],
        SNorm::EinsteinSum => &["EinsteinSum"],
        SNorm::HamacherSum => &["HamacherSum"],
        SNorm::NilpotentMaximum => &["NilpotentMaximum"],
        SNorm::Sum => &["UnboundedSum"],
    }
}

/// A norm by its fuzzylite name: `Some(None)` for none (`none` or empty), `None` if unknown.
fn norm<N: Copy>(
    all: &[N],
    names: fn(N) -> &'static [&'static str],
    name: &str,
) -> Option<Option<N>> {
    if name == "none" || name.is_empty() {
        return Some(None);
    }
    all.iter()
        .copied()
        .find(|n| names(*n).contains(&name))
        .map(Some)
}

fn tnorm(name: &str) -> Option<Option<TNorm>> {
    norm(&TNorm::ALL, tnorm_names, name)
}

fn snorm(name: &str) -> Option<Option<SNorm>> {
    norm(&SNorm::ALL, snorm_names, name)
}

/// fuzzylite's name of a t-norm.
fn tnorm_name(t: TNorm) -> &'static str {
    tnorm_names(t)[0]
}

/// fuzzylite's name of an s-norm.
fn snorm_name(s: SNorm) -> &'static str {
    snorm_names(s)[0]
}

/// fuzzylite's name of a defuzzifier.
fn method_name(m: Method) -> &'static str {
    match m {
        Method::Centroid => "Centroid",
        Method::Bisector => "Bisector",
        Method::SmallestOfMaximum => "SmallestOfMaximum",
        Method::MeanOfMaximum => "MeanOfMaximum",
        Method::LargestOfMaximum => "LargestOfMaximum",
        Method::WeightedAverage => "WeightedAverage",
        Method::WeightedSum => "WeightedSum",
    }
}

fn number(s: &str, line: usize, col: usize) -> Result<f64> {
    s.parse::<f64>()
        .map_err(|_| located(line, col, format!("`{s}` is not a number")))
}

fn boolean(s: &str, line: usize, col: usize) -> Result<bool> {
    match s {
        "true" => Ok(true),
        "false" => Ok(false),
        _ => Err(located(
            line,
            col,
            format!("expected true or false, got `{s}`"),
        )),
    }
}

/// A term line's value: `NAME TYPE PARAMETERS...`.
fn term(value: &str, line: usize, col: usize) -> Result<TermSpec> {
    let mut words = value.split_whitespace();
    let (Some(name), Some(kind)) = (words.next(), words.next()) else {
        return Err(located(line, col, "a term needs a name and a type"));
    };
    if kind == "Function" {
        // The formula is the rest of the line after the name and the type (it may hold spaces).
        let after_name = value.trim_start()[name.len()..].trim_start();
        let expression = after_name["Function".len()..].trim().to_string();
        if expression.is_empty() {
            return Err(located(line, col, "a Function term needs a formula"));
        }
        return Ok(TermSpec {
            name: name.into(),
            function: M::Function(Function { expression }),
        });
    }
    let mut p = Vec::new();
    for w in words {
        p.push(number(w, line, col)?);
    }
    // One parameter more than the shape takes is fuzzylite's term height (not for constants).
    let mut height = None;
    match shape_arity(SHAPES, kind) {
        Some(n) if kind != "Constant" && p.len() == n + 1 => height = p.pop(),
        _ => {}
    }
    let function = match kind {
        "Discrete" => {
            // An odd count ends with the height.
            if p.len() % 2 == 1 {
                height = p.pop();
            }
            M::Discrete(Discrete {
                points: p.chunks(2).map(|c| [c[0], c[1]]).collect(),
            })
        }
        "Linear" => M::Linear(Linear { coefficients: p }),
        _ => match shape_from(SHAPES, kind, &p) {
            Some(Ok(f)) => f,
            Some(Err(n)) => {
                return Err(located(
                    line,
                    col,
                    format!(
                        "term `{name}`: {kind} takes {n} parameters (and an optional height), got {}",
                        p.len()
                    ),
                ));
            }
            None => {
                return Err(located(
                    line,
                    col,
                    format!("term `{name}`: unknown or unsupported term type `{kind}`"),
                ));
            }
        },
    };
    let function = match height {
        Some(height) if height != 1.0 => M::Scaled(Scaled {
            height,
            function: alloc::boxed::Box::new(function),
        }),
        _ => function,
    };
    Ok(TermSpec {
        name: name.into(),
        function,
    })
}

fn defuzzifier(value: &str, line: usize, col: usize) -> Result<Option<Defuzzifier>> {
    let mut w = value.split_whitespace();
    let Some(name) = w.next() else {
        return Ok(None);
    };
    let arg = w.next();
    if name == "none" {
        return Ok(None);
    }
    let Some(method) = Method::ALL.into_iter().find(|m| method_name(*m) == name) else {
        return Err(located(
            line,
            col,
            format!("unknown or unsupported defuzzifier `{name}`"),
        ));
    };
    if method.is_weighted() {
        match arg {
            None | Some("TakagiSugeno") | Some("Automatic") => {}
            Some("Tsukamoto") => {
                return Err(located(
                    line,
                    col,
                    "Tsukamoto defuzzification is not supported",
                ));
            }
            Some(other) => {
                return Err(located(
                    line,
                    col,
                    format!("unknown weighted defuzzifier type `{other}`"),
                ));
            }
        }
        return Ok(Some(Defuzzifier {
            method,
            integration: Integration::Exact,
        }));
    }
    let cells = match arg {
        None => DEFAULT_RESOLUTION,
        Some(r) => match r.parse::<usize>() {
            Ok(n) if n >= 1 => n,
            _ => {
                return Err(located(
                    line,
                    col,
                    format!("resolution `{r}` is not a positive whole number"),
                ));
            }
        },
    };
    Ok(Some(Defuzzifier {
        method,
        integration: Integration::Midpoint { cells },
    }))
}

fn activation(value: &str, line: usize, col: usize) -> Result<Activation> {
    if value.is_empty() || value == "none" {
        return Ok(Activation::General);
    }
    value
        .parse()
        .map_err(|e: crate::error::SyntaxError| located(line, col, e.message))
}

/// Parses a `.fll` engine. Errors carry the line and column.
pub fn parse(text: &str) -> Result<EngineSpec> {
    if text.len() > MAX_BYTES {
        return Err(Error::Parse {
            line: None,
            column: None,
            message: format!("document is larger than {MAX_BYTES} bytes"),
        });
    }
    let mut spec = EngineSpec {
        name: String::new(),
        description: String::new(),
        inputs: Vec::new(),
        outputs: Vec::new(),
        rules: RuleBaseSpec {
            conjunction: TNorm::Minimum,
            disjunction: SNorm::Maximum,
            implication: TNorm::Minimum,
            firing_threshold: crate::spec::FUZZYLITE_THRESHOLD,
            activation: Activation::General,
            text: Vec::new(),
            tables: Vec::new(),
        },
    };
    let mut section = Section::None;
    let mut merged = Block::default();
    let mut block = Block::default();
    let mut seen_engine = false;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let content = raw.split('#').next().unwrap_or("");
        let indent = content.len() - content.trim_start().len();
        let content = content.trim();
        if content.is_empty() {
            continue;
        }
        let col = indent + 1;
        let Some(colon) = content.find(':') else {
            return Err(located(
                line,
                col,
                format!("expected `key: value`, got `{content}`"),
            ));
        };
        let key = content[..colon].trim();
        let value = content[colon + 1..].trim();
        let vcol = col
            + colon
            + 1
            + (content[colon + 1..].len() - content[colon + 1..].trim_start().len());
        match key {
            "Engine" => {
                if seen_engine {
                    return Err(located(
                        line,
                        col,
                        "a second `Engine:`: one engine per file",
                    ));
                }
                seen_engine = true;
                spec.name = value.to_string();
                section = Section::Engine;
                continue;
            }
            "InputVariable" | "OutputVariable" => {
                if value.is_empty() {
                    return Err(located(line, vcol, format!("{key} needs a name")));
                }
                if key == "InputVariable" {
                    section = Section::Input;
                    spec.inputs.push(InputSpec {
                        name: value.into(),
                        range: [f64::NAN, f64::NAN],
                        out_of_range: OutOfRange::AsGiven,
                        enabled: true,
                        terms: Vec::new(),
                    });
                } else {
                    section = Section::Output;
                    spec.outputs.push(OutputSpec {
                        name: value.into(),
                        range: [f64::NAN, f64::NAN],
                        aggregation: SNorm::Maximum,
                        defuzzifier: Defuzzifier {
                            method: Method::Centroid,
                            integration: Integration::Midpoint {
                                cells: DEFAULT_RESOLUTION,
                            },
                        },
                        default: Some(f64::NAN),
                        lock_previous: false,
                        lock_range: false,
                        enabled: true,
                        terms: Vec::new(),
                    });
                }
                continue;
            }
            "RuleBlock" => {
                if section == Section::Rules {
                    merge(&mut merged, &block, line, col)?;
                }
                block = Block::default();
                section = Section::Rules;
                continue;
            }
            _ => {}
        }
        match (&section, key) {
            (Section::None, _) => {
                return Err(located(line, col, "expected `Engine:` first"));
            }
            (_, "description") => {
                if section == Section::Engine {
                    spec.description = value.into();
                }
            }
            (_, "enabled") => {
                let on = boolean(value, line, vcol)?;
                match section {
                    Section::Input => {
                        if let Some(v) = spec.inputs.last_mut() {
                            v.enabled = on;
                        }
                    }
                    Section::Output => {
                        if let Some(v) = spec.outputs.last_mut() {
                            v.enabled = on;
                        }
                    }
                    _ if !on => {
                        return Err(located(
                            line,
                            vcol,
                            "disabled rule blocks (and engines) are not supported",
                        ));
                    }
                    _ => {}
                }
            }
            (Section::Input | Section::Output, "range") => {
                let w: Vec<&str> = value.split_whitespace().collect();
                if w.len() != 2 {
                    return Err(located(line, vcol, "a range is two numbers"));
                }
                let r = [number(w[0], line, vcol)?, number(w[1], line, vcol)?];
                match section {
                    Section::Input => {
                        if let Some(v) = spec.inputs.last_mut() {
                            v.range = r;
                        }
                    }
                    _ => {
                        if let Some(v) = spec.outputs.last_mut() {
                            v.range = r;
                        }
                    }
                }
            }
            (Section::Input, "lock-range") => {
                let b = boolean(value, line, vcol)?;
                if let Some(v) = spec.inputs.last_mut() {
                    v.out_of_range = if b {
                        OutOfRange::Clamp
                    } else {
                        OutOfRange::AsGiven
                    };
                }
            }
            (Section::Input | Section::Output, "term") => {
                let t = term(value, line, vcol)?;
                if section == Section::Input {
                    if let Some(v) = spec.inputs.last_mut() {
                        v.terms.push(t);
                    }
                } else if let Some(v) = spec.outputs.last_mut() {
                    v.terms.push(t);
                }
            }
            (Section::Output, _) => {
                let Some(v) = spec.outputs.last_mut() else {
                    continue;
                };
                match key {
                    "lock-range" => v.lock_range = boolean(value, line, vcol)?,
                    "lock-previous" | "lock-valid" => v.lock_previous = boolean(value, line, vcol)?,
                    "default" => v.default = Some(number(value, line, vcol)?),
                    "aggregation" => match snorm(value) {
                        Some(Some(s)) => v.aggregation = s,
                        // No aggregation: Takagi-Sugeno sums the activations of a term.
                        Some(None) => v.aggregation = SNorm::Sum,
                        None => {
                            return Err(located(
                                line,
                                vcol,
                                format!("unknown or unsupported s-norm `{value}`"),
                            ));
                        }
                    },
                    "defuzzifier" => match defuzzifier(value, line, vcol)? {
                        Some(d) => v.defuzzifier = d,
                        None => {
                            return Err(located(
                                line,
                                vcol,
                                format!("output `{}` needs a defuzzifier", v.name),
                            ));
                        }
                    },
                    _ => {
                        return Err(located(
                            line,
                            col,
                            format!("unknown key `{key}` in an OutputVariable"),
                        ));
                    }
                }
            }
            (Section::Rules, "conjunction" | "implication") => {
                let t = tnorm(value).ok_or_else(|| {
                    located(
                        line,
                        vcol,
                        format!("unknown or unsupported t-norm `{value}`"),
                    )
                })?;
                if key == "conjunction" {
                    block.conjunction = t;
                } else {
                    block.implication = t;
                }
            }
            (Section::Rules, "disjunction") => {
                block.disjunction = snorm(value).ok_or_else(|| {
                    located(
                        line,
                        vcol,
                        format!("unknown or unsupported s-norm `{value}`"),
                    )
                })?;
            }
            (Section::Rules, "activation") => {
                block.activation = Some(activation(value, line, vcol)?);
            }
            (Section::Rules, "rule") => spec.rules.text.push(value.to_string()),
            _ => {
                return Err(located(line, col, format!("unknown key `{key}` here")));
            }
        }
    }
    if section == Section::Rules {
        merge(&mut merged, &block, text.lines().count(), 1)?;
    }
    if let Some(t) = merged.conjunction {
        spec.rules.conjunction = t;
    }
    if let Some(s) = merged.disjunction {
        spec.rules.disjunction = s;
    }
    if let Some(t) = merged.implication {
        spec.rules.implication = t;
    }
    if let Some(a) = merged.activation {
        spec.rules.activation = a;
    }
    if let Some(v) = spec
        .variables()
        .find(|v| v.range.iter().any(|x| x.is_nan()))
    {
        return Err(Error::Parse {
            line: None,
            column: None,
            message: format!(
                "{} `{}` has no range",
                if v.is_output { "output" } else { "input" },
                v.name
            ),
        });
    }
    Ok(spec)
}

/// Folds a rule block's operators into the rule base's: blocks may leave an operator unset
/// (`none`), but two blocks may not disagree.
fn merge(into: &mut Block, b: &Block, line: usize, col: usize) -> Result<()> {
    fn one<T: PartialEq + Copy>(a: &mut Option<T>, b: Option<T>) -> bool {
        match (*a, b) {
            (_, None) => true,
            (None, Some(v)) => {
                *a = Some(v);
                true
            }
            (Some(x), Some(y)) => x == y,
        }
    }
    let ok = one(&mut into.conjunction, b.conjunction)
        & one(&mut into.disjunction, b.disjunction)
        & one(&mut into.implication, b.implication)
        & one(&mut into.activation, b.activation);
    if ok {
        Ok(())
    } else {
        Err(located(
            line,
            col,
            "rule blocks with different operators are not supported (one rule base per engine)",
        ))
    }
}

/// A number as fuzzylite reads it back exactly: shortest round-trip digits, `nan`, `inf`.
pub(crate) fn num(x: f64) -> String {
    if x.is_nan() {
        "nan".into()
    } else if x.is_infinite() {
        if x > 0.0 { "inf".into() } else { "-inf".into() }
    } else {
        format!("{x}")
    }
}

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
fn term_body(f: &M) -> Option<String> {
    let p = |v: &[f64]| v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(" ");
    Some(match f {
        M::Discrete(Discrete { points }) => {
            let flat: Vec<f64> = points.iter().flatten().copied().collect();
            format!("Discrete {}", p(&flat))
        }
        M::Linear(Linear { coefficients }) => format!("Linear {}", p(coefficients)),
        M::Function(Function { expression }) => format!("Function {expression}"),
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
            format!("{} TakagiSugeno", method_name(d.method))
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
        let _ = writeln!(s, "  default: {}", num(v.default.unwrap_or(f64::NAN)));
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

/// Reads a `.fll` engine from a file.
pub fn read_file(path: impl AsRef<std::path::Path>) -> Result<EngineSpec> {
    parse(&super::read_text(path.as_ref(), MAX_BYTES)?)
}

/// What writing `spec` as `.fll` says differently from the engine (each a sentence).
pub fn notes(spec: &EngineSpec) -> Vec<String> {
    let mut n = Vec::new();
    if spec.rules.firing_threshold != crate::spec::FUZZYLITE_THRESHOLD {
        n.push(format!(
            "the firing threshold {} is not written: fuzzylite fires a rule only above 1e-6",
            spec.rules.firing_threshold
        ));
    }
    for o in &spec.outputs {
        if o.default.is_none() {
            n.push(format!(
                "output `{}` has no default (an error when no rule fires): written as `default: nan`",
                o.name
            ));
        }
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every shape has a fuzzylite name, or its own code: a new shape fails here until it
    /// has one of the two.
    #[test]
    fn every_shape_has_a_fll_form() {
        for kind in M::KINDS {
            let named = SHAPES.iter().any(|s| s.1 == *kind);
            assert!(
                named != WRITTEN_OTHERWISE.contains(kind),
                "`{kind}`: give it a row in fll::SHAPES or list it in WRITTEN_OTHERWISE"
            );
        }
    }

    /// Every norm and defuzzifier is read back by the name it is written with.
    #[test]
    fn names_round_trip() {
        for t in TNorm::ALL {
            assert_eq!(tnorm(tnorm_name(t)), Some(Some(t)));
        }
        for s in SNorm::ALL {
            assert_eq!(snorm(snorm_name(s)), Some(Some(s)));
        }
        for m in Method::ALL {
            let d = defuzzifier(method_name(m), 1, 1).unwrap().unwrap();
            assert_eq!(d.method, m);
        }
    }
}
