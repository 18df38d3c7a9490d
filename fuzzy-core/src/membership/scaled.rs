//! A term's height (fuzzylite's optional last parameter): another shape times a factor.

use super::MembershipFunction;
use super::shape::Inverse;
use super::shape::{Shape, finite, params, valid_inner};
use crate::aggregate::segment::Segments;
use crate::error::ParameterError;
use alloc::boxed::Box;
use alloc::format;
#[cfg(test)]
use alloc::vec::Vec;
use serde::{Deserialize, Serialize};

/// Another shape times `height` (fuzzylite's term height, its optional last parameter):
/// `{ type: scaled, height: 0.5, function: { type: triangle, a: 0, b: 1, c: 2 } }`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scaled {
    /// The factor, finite and `>= 0`.
    pub height: f64,
    /// The shape scaled (not a Takagi-Sugeno consequent, not itself scaled).
    pub function: Box<MembershipFunction>,
}

impl Shape for Scaled {
    params!(not numbers: "height", "function");
    const CONSEQUENT: bool = false;

    fn fuzzylite_degree(&self, x: f64, eps: f64) -> f64 {
        self.height * self.function.fuzzylite_degree(x, eps)
    }

    fn inverse(&self, h: f64) -> Option<Inverse> {
        self.function.inverse(h * self.height)
    }

    fn is_takagi_sugeno(&self) -> bool {
        self.function.is_takagi_sugeno()
    }

    // Out of line: the recursion would cost every other shape's degree a saved register.
    #[inline(never)]
    fn degree(&self, x: f64) -> f64 {
        self.height * self.function.degree(x)
    }

    fn degree_bound(&self) -> f64 {
        self.height * self.function.degree_bound()
    }

    fn validate(&self) -> Result<(), ParameterError> {
        let (height, function) = (self.height, &self.function);
        finite("height", height)?;
        if height < 0.0 {
            return Err(ParameterError::new(format!(
                "height must be >= 0, got {height}"
            )));
        }
        valid_inner(
            function,
            "scaled",
            matches!(**function, MembershipFunction::Scaled(_)),
        )
    }

    fn kinks(&self, kink: &mut dyn FnMut(f64)) {
        self.function.each_kink(kink);
    }

    fn segments(&self, out: &mut Segments) -> bool {
        if !self.function.segments(out) {
            return false;
        }
        out.scale(self.height);
        true
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![
            Scaled {
                height: 0.5,
                function: Box::new(MembershipFunction::Triangle(super::Triangle {
                    a: 0.0,
                    b: 1.0,
                    c: 2.0,
                })),
            },
            Scaled {
                height: 0.8,
                function: Box::new(MembershipFunction::Gaussian(super::Gaussian {
                    mean: 1.0,
                    sigma: 0.5,
                })),
            },
        ]
    }
}
