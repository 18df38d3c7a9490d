//! A term under hedges (MATLAB's and Octave's `NOT` and powers on a Mamdani consequent, which
//! change the output term itself): another shape's degree, the hedges applied to it.

use super::MembershipFunction;
use super::shape::Inverse;
use super::shape::{Shape, params, valid_inner};
use crate::aggregate::segment::Segments;
use crate::error::ParameterError;
use crate::hedge::Hedge;
use alloc::boxed::Box;
use alloc::vec::Vec;
use serde::{Deserialize, Serialize};

/// Another shape's degree with `hedges` applied to it, the last first:
/// `{ type: hedged, hedges: [not], function: { type: triangle, a: 0, b: 1, c: 2 } }` is
/// `1 - mu(x)`. The engine makes one for a Mamdani consequent hedged under MATLAB's or
/// Octave's semantics (`then speed is not fast`), which complement or raise the term.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Hedged {
    /// The hedges, in the order a rule writes them.
    pub hedges: Vec<Hedge>,
    /// The shape hedged (not a Takagi-Sugeno consequent).
    pub function: Box<MembershipFunction>,
}

impl Hedged {
    fn apply(&self, mu: f64) -> f64 {
        self.hedges.iter().rev().fold(mu, |v, h| h.apply(v))
    }
}

impl Shape for Hedged {
    params!(not numbers: "hedges", "function");
    const CONSEQUENT: bool = false;

    fn fuzzylite_degree(&self, x: f64, eps: f64) -> f64 {
        self.apply(self.function.fuzzylite_degree(x, eps))
    }

    fn inverse(&self, _: f64) -> Option<Inverse> {
        None
    }

    fn is_takagi_sugeno(&self) -> bool {
        false
    }

    #[inline(never)]
    fn degree(&self, x: f64) -> f64 {
        self.apply(self.function.degree(x))
    }

    fn degree_bound(&self) -> f64 {
        self.function.degree_bound().max(1.0)
    }

    fn validate(&self) -> Result<(), ParameterError> {
        let function = &self.function;
        if self.hedges.is_empty() {
            return Err(ParameterError::new("needs at least one hedge"));
        }
        valid_inner(function, "hedged", false)
    }

    fn kinks(&self, kink: &mut dyn FnMut(f64)) {
        self.function.each_kink(kink);
    }

    fn segments(&self, _: &mut Segments) -> bool {
        false
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        alloc::vec![
            Hedged {
                hedges: alloc::vec![Hedge::Not],
                function: Box::new(MembershipFunction::Triangle(super::Triangle {
                    a: 0.0,
                    b: 1.0,
                    c: 2.0,
                })),
            },
            Hedged {
                hedges: alloc::vec![Hedge::Not, Hedge::Very],
                function: Box::new(MembershipFunction::Gaussian(super::Gaussian {
                    mean: 1.0,
                    sigma: 0.5,
                })),
            },
        ]
    }
}
