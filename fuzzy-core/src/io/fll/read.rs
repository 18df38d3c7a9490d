//! Reading a `.fll` engine: its sections and keys, line by line, its terms (a term's height
//! as its last parameter), and its rule blocks merged into one rule base.

use super::{DEFAULT_RESOLUTION, MAX_BYTES, SHAPES, method_name, snorm, tnorm};
use crate::activation::Activation;
use crate::defuzz::{Defuzzifier, Integration, Method};
use crate::error::{Error, Result};
use crate::io::{located, shape_arity, shape_from};
use crate::membership::MembershipFunction as M;
use crate::membership::shapes::{Discrete, Function, Linear, Scaled};
use crate::norm::{SNorm, TNorm};
use crate::spec::{
    EngineSpec, Inference, InputSpec, OutOfRange, OutputSpec, RuleBaseSpec, TermSpec,
};
use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;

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
pub(crate) fn term(value: &str, line: usize, col: usize) -> Result<TermSpec> {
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

/// A `defuzzifier:` value: the defuzzifier, and a weighted one's type (`TakagiSugeno`,
/// `Tsukamoto`, `Automatic`, the default).
pub(super) fn defuzzifier(
    value: &str,
    line: usize,
    col: usize,
) -> Result<Option<(Defuzzifier, Inference)>> {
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
        let inference = match arg {
            None | Some("Automatic") => Inference::Automatic,
            Some("TakagiSugeno") => Inference::TakagiSugeno,
            Some("Tsukamoto") => Inference::Tsukamoto,
            Some(other) => {
                return Err(located(
                    line,
                    col,
                    format!("unknown weighted defuzzifier type `{other}`"),
                ));
            }
        };
        return Ok(Some((
            Defuzzifier {
                method,
                integration: Integration::Exact,
            },
            inference,
        )));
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
    Ok(Some((
        Defuzzifier {
            method,
            integration: Integration::Midpoint { cells },
        },
        Inference::Automatic,
    )))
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
    let text = crate::io::document(text, MAX_BYTES)?;
    let mut spec = EngineSpec {
        semantics: crate::spec::Semantics::Fuzzylite,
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
                        inference: Inference::Automatic,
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
                    "aggregation" | "accumulation" => match snorm(value) {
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
                        Some((d, inference)) => {
                            v.defuzzifier = d;
                            v.inference = inference;
                        }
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
            (Section::Rules, "activation") => match tnorm(value) {
                // fuzzylite 5 named the implication `activation` (its t-norms and the
                // activation methods have no name in common).
                Some(t) => block.implication = t,
                None => block.activation = Some(activation(value, line, vcol)?),
            },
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
