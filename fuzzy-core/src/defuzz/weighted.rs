//! Takagi-Sugeno outputs: every fired term's value (a constant, a linear function of the
//! inputs, a formula, or another shape's degree at the activation) weighted by its activation.

use super::Weighting;
use crate::error::{Error, Result};
use crate::expression::Expression;
use crate::membership::shapes::{Function, Linear};
use crate::membership::{MembershipFunction, Shape, WithShape, fuzzylite_degree_of};
use crate::spec::{EngineSpec, Inference};
use alloc::format;
use alloc::vec::Vec;

/// What a Takagi-Sugeno consequent term is worth.
#[derive(Clone, Debug)]
pub(crate) enum TermValue {
    /// A constant's value (its degree anywhere, so what `Degree` would give, read without a
    /// call).
    Constant(f64),
    /// The term's degree at the activation.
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
    /// A monotonic term's inverse (Tsukamoto): the point where it reaches the activation.
    Inverse(Inverse),
}

impl TermValue {
    /// The work columns its value needs over a block of points: a formula's
    /// (`Expression::work_columns`), else none.
    pub(crate) fn work_columns(&self) -> usize {
        match self {
            TermValue::Function { expression, .. } => expression.work_columns(),
            TermValue::Constant(_)
            | TermValue::Degree
            | TermValue::Linear { .. }
            | TermValue::Inverse(_) => 0,
        }
    }
}

/// A monotonic shape's inverse at height `h`, as fuzzylite 7's `Term::tsukamoto(y)`: exact, no
/// clamping (a sigmoid reaches its height only at infinity).
#[derive(Clone, Copy, Debug)]
pub(crate) enum Inverse {
    Ramp { start: f64, end: f64, h: f64 },
    Sigmoid { center: f64, slope: f64, h: f64 },
    SShape { start: f64, end: f64, h: f64 },
    ZShape { start: f64, end: f64, h: f64 },
    Concave { inflection: f64, end: f64, h: f64 },
}

impl Inverse {
    /// The shape's inverse, scaled by `h`, if it is monotonic.
    fn of(f: &MembershipFunction, h: f64) -> Option<Inverse> {
        f.inverse(h)
    }

    /// fuzzylite 6.0's `tsukamoto(w, minimum, maximum)` of the shape `term` (whose inverse this
    /// is) over the output's range: a ramp scaled without its height, a sigmoid's ends at the
    /// range's ends for `w` within 1e-6 of 0 or 1, the s- and z-shapes' two candidates (with
    /// 6.0's sign), the concave shape's membership at `w`.
    pub(crate) fn at_fuzzylite6(
        self,
        w: f64,
        range: (f64, f64),
        term: &MembershipFunction,
        tolerance: f64,
    ) -> f64 {
        self.at_fuzzylite6_by(w, range, |x| term.fuzzylite_degree(x, tolerance), tolerance)
    }

    /// `at_fuzzylite6` with the term's fuzzylite degree `mu` (the shape chosen once for many
    /// points: `MembershipFunction::with_shape`).
    #[inline(always)]
    pub(crate) fn at_fuzzylite6_by(
        self,
        w: f64,
        (lo, hi): (f64, f64),
        mu: impl Fn(f64) -> f64,
        tolerance: f64,
    ) -> f64 {
        use crate::math::{ln, sqrt};
        let eq = |a: f64, b: f64| a == b || (a - b).abs() < tolerance;
        let closer = |a: f64, b: f64| {
            if (w - mu(a)).abs() < (w - mu(b)).abs() {
                a
            } else {
                b
            }
        };
        match self {
            Inverse::Ramp { start, end, .. } => (end - start) * w + start,
            Inverse::Sigmoid { center, slope, .. } => {
                let rising = eq(slope, 0.0) || slope > 0.0;
                if eq(w, 1.0) {
                    if rising { hi } else { lo }
                } else if eq(w, 0.0) {
                    if rising { lo } else { hi }
                } else {
                    center + ln(1.0 / w - 1.0) / -slope
                }
            }
            Inverse::SShape { start, end, .. } => {
                let d = end - start;
                let a = start + sqrt(0.5 * w * d * d);
                let b = end + sqrt(-0.5 * (w - 1.0) * d * d);
                closer(a, b)
            }
            Inverse::ZShape { start, end, .. } => {
                let d = end - start;
                let a = start + sqrt(-0.5 * (w - 1.0) * d * d);
                let b = end + sqrt(0.5 * w * d * d);
                closer(a, b)
            }
            Inverse::Concave {
                inflection, end, ..
            } => (inflection - end) / mu(w) + 2.0 * end - inflection,
        }
    }

    /// The point where the shape reaches `y`.
    pub(crate) fn at(self, y: f64) -> f64 {
        use crate::math::{ln, sqrt};
        match self {
            Inverse::Ramp { start, end, h } => start + (end - start) * y / h,
            Inverse::Sigmoid { center, slope, h } => center + ln(h / y - 1.0) / -slope,
            Inverse::SShape { start, end, h } => {
                if y <= h / 2.0 {
                    start + (end - start) * sqrt(y / (2.0 * h))
                } else {
                    end - (end - start) * sqrt((h - y) / (2.0 * h))
                }
            }
            Inverse::ZShape { start, end, h } => {
                if y <= h / 2.0 {
                    end - (end - start) * sqrt(y / (2.0 * h))
                } else {
                    start + (end - start) * sqrt((h - y) / (2.0 * h))
                }
            }
            Inverse::Concave { inflection, end, h } => {
                h * (inflection - end) / y + 2.0 * end - inflection
            }
        }
    }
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

/// Whether a weighted output with `inference` over `terms` reads as it would with
/// `Inference::Automatic` (every term Takagi-Sugeno for `TakagiSugeno`, every term monotonic
/// for `Tsukamoto`): what a format without the setting can still say.
#[cfg_attr(not(feature = "std"), allow(dead_code))]
pub(crate) fn reads_as_automatic(inference: Inference, terms: &[crate::spec::TermSpec]) -> bool {
    match inference {
        Inference::Automatic => true,
        Inference::TakagiSugeno => terms.iter().all(|t| is_takagi_sugeno(&t.function)),
        Inference::Tsukamoto => terms
            .iter()
            .all(|t| Inverse::of(&t.function, 1.0).is_some()),
    }
}

/// Whether fuzzylite 7 infers a Takagi-Sugeno term: a constant, linear or function term (with
/// a height or not).
fn is_takagi_sugeno(f: &MembershipFunction) -> bool {
    f.is_takagi_sugeno()
}

/// The value a Takagi-Sugeno output's term contributes, its names resolved.
pub(crate) fn term_value(
    path: &str,
    f: &MembershipFunction,
    spec: &EngineSpec,
    inference: Inference,
) -> Result<TermValue> {
    let n = spec.inputs.len();
    let inverse = Inverse::of(f, 1.0);
    // fuzzylite 6.0's `Automatic` is always Tsukamoto, whose inverse of any other shape is its
    // membership at the activation.
    let inference = match (inference, spec.semantics) {
        (Inference::Automatic, crate::spec::Semantics::Fuzzylite6) if inverse.is_none() => {
            Inference::TakagiSugeno
        }
        (i, _) => i,
    };
    match (inference, inverse) {
        (Inference::Automatic | Inference::Tsukamoto, Some(inv)) => {
            return Ok(TermValue::Inverse(inv));
        }
        (Inference::Tsukamoto, None) => {
            return Err(param(
                path,
                format!(
                    "a `{}` term is not monotonic: Tsukamoto inference needs ramp, sigmoid, s_shape, z_shape or concave terms",
                    f.kind()
                ),
            ));
        }
        (Inference::Automatic, None) if !is_takagi_sugeno(f) => {
            return Err(param(
                path,
                format!(
                    "a `{}` term is neither a Takagi-Sugeno term nor monotonic (fuzzylite 7 cannot infer its type): say `inference: takagi_sugeno` to weigh its degree at the activation",
                    f.kind()
                ),
            ));
        }
        (Inference::Automatic | Inference::TakagiSugeno, _) => {}
    }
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
        MembershipFunction::Constant(c) => TermValue::Constant(c.value),
        f if !f.is_consequent() => TermValue::Degree,
        other => {
            return Err(param(
                path,
                format!("a `{}` term has no Takagi-Sugeno value", other.kind()),
            ));
        }
    })
}

/// fuzzylite 6.0's weighted value: `sum(w z) / sum(w)` (or `sum(w z)`) over every rule's
/// activation `(term, w)` apart (no grouping by term), the monotonic terms by 6.0's inverses
/// (which read the output's `range`); `None` when no rule fired.
pub(crate) fn value_per_rule(
    weighting: Weighting,
    terms: &[MembershipFunction],
    values: &[TermValue],
    activations: impl Iterator<Item = (u32, f64)>,
    (inputs, outputs): (&[f64], &[f64]),
    range: (f64, f64),
    tolerance: f64,
) -> Option<f64> {
    weigh(
        weighting,
        activations.map(|(t, w)| {
            let k = t as usize;
            let z = match &values[k] {
                TermValue::Inverse(inverse) => {
                    inverse.at_fuzzylite6(w, range, &terms[k], tolerance)
                }
                other => one_value(other, &terms[k], w, inputs, outputs, tolerance),
            };
            (w, z)
        }),
    )
}

/// `sum(w z) / sum(w)` (or `sum(w z)`) over `(w, z)` pairs, `None` when there are none.
#[inline]
fn weigh(weighting: Weighting, pairs: impl Iterator<Item = (f64, f64)>) -> Option<f64> {
    let (mut sw, mut swz, mut any) = (0.0, 0.0, false);
    for (w, z) in pairs {
        any = true;
        sw += w;
        swz += w * z;
    }
    weighted_from_sums(weighting, any, sw, swz)
}

/// A term's value at activation `w`, all but the Tsukamoto inverse.
fn one_value(
    value: &TermValue,
    term: &MembershipFunction,
    w: f64,
    inputs: &[f64],
    outputs: &[f64],
    tolerance: f64,
) -> f64 {
    match value {
        TermValue::Constant(c) => *c,
        TermValue::Degree => degree_value(term, w, tolerance),
        TermValue::Linear {
            coefficients,
            constant,
        } => linear_value(coefficients, *constant, inputs.iter().copied()),
        TermValue::Function { expression, slots } => expression.eval(&|i| match slots[i] {
            Slot::Input(j) => inputs[j as usize],
            Slot::Output(j) => outputs[j as usize],
            Slot::Activation => w,
            Slot::Constant(c) => c,
        }),
        TermValue::Inverse(inverse) => inverse.at(w),
    }
}

/// A term's degree at activation `w` (fuzzylite's comparisons with a `tolerance`).
#[inline]
pub(crate) fn degree_value(term: &MembershipFunction, w: f64, tolerance: f64) -> f64 {
    struct At(f64, f64);
    impl WithShape<f64> for At {
        #[inline(always)]
        fn with<S: Shape>(self, s: &S, constant: bool) -> f64 {
            shape_degree_value(s, constant, self.0, self.1)
        }
    }
    term.with_shape(At(w, tolerance))
}

/// `degree_value` of the shape `s` itself (`constant` when it is a constant term).
#[inline(always)]
pub(crate) fn shape_degree_value<S: Shape>(s: &S, constant: bool, w: f64, tolerance: f64) -> f64 {
    if tolerance > 0.0 {
        fuzzylite_degree_of(s, constant, w, tolerance)
    } else {
        s.degree(w)
    }
}

/// `coefficients . inputs + constant`, summed in the inputs' order.
#[inline]
pub(crate) fn linear_value(
    coefficients: &[f64],
    constant: f64,
    inputs: impl Iterator<Item = f64>,
) -> f64 {
    coefficients
        .iter()
        .zip(inputs)
        .map(|(c, x)| c * x)
        .sum::<f64>()
        + constant
}

/// A term's value as a block of points reads it (`engine::weighted_columns`): a formula's
/// names read the block's columns, where it may read only outputs already read at each point
/// (`Plan::reads_by_outputs`).
#[derive(Clone, Copy, Debug)]
pub(crate) enum ColumnValue<'a> {
    Constant(f64),
    Linear(&'a [f64], f64),
    Degree,
    Inverse(Inverse),
    Formula(&'a Expression, &'a [Slot]),
}

impl<'a> ColumnValue<'a> {
    /// The value as a block reads it.
    pub(crate) fn of(value: &'a TermValue) -> ColumnValue<'a> {
        match value {
            TermValue::Constant(c) => ColumnValue::Constant(*c),
            TermValue::Linear {
                coefficients,
                constant,
            } => ColumnValue::Linear(coefficients, *constant),
            TermValue::Degree => ColumnValue::Degree,
            TermValue::Inverse(inverse) => ColumnValue::Inverse(*inverse),
            TermValue::Function { expression, slots } => ColumnValue::Formula(expression, slots),
        }
    }
}

/// `sum(w z) / sum(w)` (or `sum(w z)`) from the sums, `None` when no term fired.
#[inline]
pub(crate) fn weighted_from_sums(
    weighting: Weighting,
    any: bool,
    sw: f64,
    swz: f64,
) -> Option<f64> {
    if !any {
        return None;
    }
    Some(match weighting {
        Weighting::Sum => swz,
        Weighting::Average => swz / sw,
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
    tolerance: f64,
) -> Option<f64> {
    weigh(
        weighting,
        cuts.iter()
            .enumerate()
            .filter(|(_, w)| **w > 0.0)
            .map(|(k, &w)| {
                (
                    w,
                    one_value(&values[k], &terms[k], w, inputs, outputs, tolerance),
                )
            }),
    )
}
