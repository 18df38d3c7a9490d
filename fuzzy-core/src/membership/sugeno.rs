//! Takagi-Sugeno consequents: a constant (also a Mamdani term), a linear function of the
//! inputs, and a formula (fuzzylite's `Function`).

use super::shape::{Shape, finite, fuzzylite_items, params};
use crate::aggregate::segment::{Elementary, Segment, Segments};
use crate::error::ParameterError;
use crate::expression::Expression;
use alloc::format;
use alloc::string::String;
#[cfg(test)]
use alloc::vec;
use alloc::vec::Vec;
use serde::{Deserialize, Serialize};

/// The same value everywhere (a Mamdani term, and a Takagi-Sugeno consequent).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Constant {
    /// The value.
    pub value: f64,
}

impl Shape for Constant {
    params!(Constant: value);
    const CONSEQUENT: bool = false;
    fuzzylite_items!(takagi_sugeno);

    #[inline]
    fn degree(&self, _: f64) -> f64 {
        self.value
    }

    fn degree_bound(&self) -> f64 {
        self.value.abs().max(1.0)
    }

    fn validate(&self) -> Result<(), ParameterError> {
        finite("value", self.value)
    }

    fn kinks(&self, _: &mut dyn FnMut(f64)) {}

    fn segments(&self, out: &mut Segments) -> bool {
        out.push(Segment {
            lo: f64::NEG_INFINITY,
            hi: f64::INFINITY,
            shape: Elementary::Const(self.value),
        });
        true
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![Constant { value: 0.4 }, Constant { value: 1.0 }]
    }
}

/// A Takagi-Sugeno consequent `c_1 v_1 + ... + c_n v_n (+ c_0)` over the engine's inputs `v_i`
/// in order, with an optional constant last (fuzzylite `Linear`, MATLAB `linear`). Only in the
/// outputs of a weighted defuzzifier.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Linear {
    /// One coefficient per input, then optionally the constant.
    pub coefficients: Vec<f64>,
}

impl Shape for Linear {
    params!(not numbers: "coefficients");
    const CONSEQUENT: bool = true;
    fuzzylite_items!(takagi_sugeno);

    /// No degree: a consequent's value depends on the inputs (NaN).
    #[inline]
    fn degree(&self, _: f64) -> f64 {
        f64::NAN
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        for (i, c) in self.coefficients.iter().enumerate() {
            finite(&format!("coefficients[{i}]"), *c)?;
        }
        Ok(())
    }

    fn kinks(&self, _: &mut dyn FnMut(f64)) {}

    fn segments(&self, _: &mut Segments) -> bool {
        false
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![Linear {
            coefficients: vec![2.0, -0.5, 1.0],
        }]
    }
}

/// A Takagi-Sugeno consequent given as a formula of the variables' values (fuzzylite
/// `Function`), e.g. `sin(inputX) / inputX`: `+ - * / % ^`, comparisons, `pi`, `e`, and the C
/// maths functions. `x` is the rule's activation (even if a variable is called `x`). Only in
/// the outputs of a weighted defuzzifier.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Function {
    /// The formula.
    pub expression: String,
}

impl Shape for Function {
    params!(not numbers: "expression");
    const CONSEQUENT: bool = true;
    fuzzylite_items!(takagi_sugeno);

    /// No degree: a consequent's value depends on the variables (NaN).
    #[inline]
    fn degree(&self, _: f64) -> f64 {
        f64::NAN
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        let expression = &self.expression;
        Expression::parse(expression).map(|_| ()).map_err(|e| {
            ParameterError::new(format!(
                "expression `{expression}`, column {}: {}",
                e.position + 1,
                e.message
            ))
        })
    }

    fn kinks(&self, _: &mut dyn FnMut(f64)) {}

    fn segments(&self, _: &mut Segments) -> bool {
        false
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![Function {
            expression: "sin(x) / (1 + x)".into(),
        }]
    }
}
