//! Takagi-Sugeno outputs: every fired term's value (a constant, a linear function of the
//! inputs, a formula, or another shape's degree at the activation) weighted by its activation.

use super::Weighting;
use crate::error::{Error, Result};
use crate::expression::Expression;
use crate::membership::MembershipFunction;
use crate::membership::shapes::{Function, Linear};
use crate::spec::EngineSpec;
use alloc::format;
use alloc::vec::Vec;

/// What a Takagi-Sugeno consequent term is worth.
#[derive(Clone, Debug)]
pub(crate) enum TermValue {
    /// The term's degree at the activation (a constant's value).
    Degree,
    /// `coefficients . inputs + constant`.
    Linear {
        coefficients: Vec<f64>,
        constant: f64,
    },
    /// A formula and where each of its names takes its value from.
    Function {
        expression: Expression,
        slots: Vec<Slot>,
    },
}

/// Where a formula's name reads its value.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Slot {
    Input(u32),
    Output(u32),
    /// The rule's activation.
    Activation,
    Constant(f64),
}

fn param(path: &str, message: impl Into<alloc::string::String>) -> Error {
    Error::Parameter {
        path: path.into(),
        message: message.into(),
    }
}

/// The value a Takagi-Sugeno output's term contributes, its names resolved.
pub(crate) fn term_value(
    path: &str,
    f: &MembershipFunction,
    spec: &EngineSpec,
) -> Result<TermValue> {
    let n = spec.inputs.len();
    Ok(match f {
        MembershipFunction::Linear(Linear { coefficients }) => {
            if coefficients.len() != n && coefficients.len() != n + 1 {
                return Err(param(
                    path,
                    format!(
                        "a linear term needs one coefficient per input ({n}), optionally then a constant, got {}",
                        coefficients.len()
                    ),
                ));
            }
            TermValue::Linear {
                coefficients: coefficients[..n].to_vec(),
                constant: coefficients.get(n).copied().unwrap_or(0.0),
            }
        }
        MembershipFunction::Function(Function { expression }) => {
            let e = Expression::parse(expression)
                .map_err(|e| param(path, format!("column {}: {}", e.position + 1, e.message)))?;
            let slots = e
                .variables()
                .iter()
                .map(|name| {
                    // `x` is the rule's activation even when a variable is called `x`, as in
                    // fuzzylite.
                    if name == "x" {
                        Ok(Slot::Activation)
                    } else if let Some(i) = spec.inputs.iter().position(|v| &v.name == name) {
                        Ok(Slot::Input(i as u32))
                    } else if let Some(i) = spec.outputs.iter().position(|v| &v.name == name) {
                        Ok(Slot::Output(i as u32))
                    } else {
                        match name.as_str() {
                            "pi" => Ok(Slot::Constant(core::f64::consts::PI)),
                            "e" => Ok(Slot::Constant(core::f64::consts::E)),
                            _ => Err(param(
                                path,
                                format!("`{name}` in `{expression}` names no variable"),
                            )),
                        }
                    }
                })
                .collect::<Result<Vec<Slot>>>()?;
            TermValue::Function {
                expression: e,
                slots,
            }
        }
        f if !f.is_consequent() => TermValue::Degree,
        other => {
            return Err(param(
                path,
                format!("a `{}` term has no Takagi-Sugeno value", other.kind()),
            ));
        }
    })
}

/// `sum(w z) / sum(w)` (or `sum(w z)`) over the fired terms (`cuts[k] > 0`), `None` when none
/// fired; `inputs` and `outputs` are the values a formula reads.
#[inline]
pub(crate) fn value(
    weighting: Weighting,
    terms: &[MembershipFunction],
    values: &[TermValue],
    cuts: &[f64],
    inputs: &[f64],
    outputs: &[f64],
) -> Option<f64> {
    let (mut sw, mut swz, mut any) = (0.0, 0.0, false);
    for (k, &w) in cuts.iter().enumerate() {
        if !(w > 0.0) {
            continue;
        }
        any = true;
        let z = match &values[k] {
            TermValue::Degree => terms[k].degree(w),
            TermValue::Linear {
                coefficients,
                constant,
            } => {
                coefficients
                    .iter()
                    .zip(inputs)
                    .map(|(c, x)| c * x)
                    .sum::<f64>()
                    + constant
            }
            TermValue::Function { expression, slots } => expression.eval(&|i| match slots[i] {
                Slot::Input(j) => inputs[j as usize],
                Slot::Output(j) => outputs[j as usize],
                Slot::Activation => w,
                Slot::Constant(c) => c,
            }),
        };
        sw += w;
        swz += w * z;
    }
    if !any {
        return None;
    }
    Some(match weighting {
        Weighting::Sum => swz,
        Weighting::Average => swz / sw,
    })
}
