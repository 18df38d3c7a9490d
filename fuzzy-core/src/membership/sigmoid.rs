//! Sigmoids (MATLAB `sigmf`, `dsigmf`, `psigmf`): smooth, without a closed-form envelope, so
//! their centroids are integrated by quadrature or on a grid.

use super::shape::Inverse;
use super::shape::{Shape, finite, fuzzylite_items, params};
use crate::aggregate::segment::Segments;
use crate::error::ParameterError;
use crate::math::exp;
#[cfg(test)]
use alloc::vec;
#[cfg(test)]
use alloc::vec::Vec;
use serde::{Deserialize, Serialize};

#[inline]
fn sigmoid(slope: f64, center: f64, x: f64) -> f64 {
    1.0 / (1.0 + exp(-slope * (x - center)))
}

fn validate_pair(s: &[f64; 4]) -> Result<(), ParameterError> {
    finite("slope1", s[0])?;
    finite("center1", s[1])?;
    finite("slope2", s[2])?;
    finite("center2", s[3])
}

/// Sigmoid `1 / (1 + exp(-slope (x - center)))` (MATLAB `sigmf [a c]`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sigmoid {
    /// Slope `a` (negative opens to the left).
    pub slope: f64,
    /// Inflection point `c`.
    pub center: f64,
}

impl Shape for Sigmoid {
    params!(Sigmoid: slope, center);
    const CONSEQUENT: bool = false;

    fn fuzzylite_degree(&self, x: f64, _: f64) -> f64 {
        self.degree(x)
    }

    fn inverse(&self, h: f64) -> Option<Inverse> {
        Some(Inverse::Sigmoid {
            center: self.center,
            slope: self.slope,
            h,
        })
    }

    fn is_takagi_sugeno(&self) -> bool {
        false
    }

    #[inline]
    fn degree(&self, x: f64) -> f64 {
        sigmoid(self.slope, self.center, x)
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        finite("slope", self.slope)?;
        finite("center", self.center)
    }

    fn kinks(&self, _: &mut dyn FnMut(f64)) {}

    fn segments(&self, _: &mut Segments) -> bool {
        false
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![
            Sigmoid {
                slope: 3.0,
                center: 0.5,
            },
            Sigmoid {
                slope: -1.5,
                center: -1.0,
            },
        ]
    }
}

/// `|sig1(x) - sig2(x)|` (MATLAB `dsigmf [a1 c1 a2 c2]`, fuzzylite `SigmoidDifference`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DiffSigmoid {
    /// Slope of the first sigmoid.
    pub slope1: f64,
    /// Centre of the first sigmoid.
    pub center1: f64,
    /// Slope of the second sigmoid.
    pub slope2: f64,
    /// Centre of the second sigmoid.
    pub center2: f64,
}

impl Shape for DiffSigmoid {
    params!(DiffSigmoid: slope1, center1, slope2, center2);
    const CONSEQUENT: bool = false;
    fuzzylite_items!(plain);

    #[inline]
    fn degree(&self, x: f64) -> f64 {
        (sigmoid(self.slope1, self.center1, x) - sigmoid(self.slope2, self.center2, x)).abs()
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        validate_pair(&[self.slope1, self.center1, self.slope2, self.center2])
    }

    // |s1 - s2| has a kink where the two sigmoids cross; no closed form in general (the
    // quadrature's search for changes of formula finds it).
    fn kinks(&self, _: &mut dyn FnMut(f64)) {}

    fn segments(&self, _: &mut Segments) -> bool {
        false
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![DiffSigmoid {
            slope1: 5.0,
            center1: -1.0,
            slope2: 5.0,
            center2: 1.0,
        }]
    }
}

/// `sig1(x) * sig2(x)` (MATLAB `psigmf [a1 c1 a2 c2]`, fuzzylite `SigmoidProduct`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProdSigmoid {
    /// Slope of the first sigmoid.
    pub slope1: f64,
    /// Centre of the first sigmoid.
    pub center1: f64,
    /// Slope of the second sigmoid.
    pub slope2: f64,
    /// Centre of the second sigmoid.
    pub center2: f64,
}

impl Shape for ProdSigmoid {
    params!(ProdSigmoid: slope1, center1, slope2, center2);
    const CONSEQUENT: bool = false;
    fuzzylite_items!(plain);

    #[inline]
    fn degree(&self, x: f64) -> f64 {
        sigmoid(self.slope1, self.center1, x) * sigmoid(self.slope2, self.center2, x)
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        validate_pair(&[self.slope1, self.center1, self.slope2, self.center2])
    }

    fn kinks(&self, _: &mut dyn FnMut(f64)) {}

    fn segments(&self, _: &mut Segments) -> bool {
        false
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![ProdSigmoid {
            slope1: 4.0,
            center1: -1.0,
            slope2: -4.0,
            center2: 1.0,
        }]
    }
}
