//! MATLAB's spline-based shapes: S, Z and Pi (`smf`, `zmf`, `pimf`).

use super::fuzzylite::{Within, fuzzylite_s_shape, fuzzylite_z_shape};
use super::shape::Inverse;
use super::shape::{Shape, ordered, params};
use crate::aggregate::segment::Segments;
use crate::error::ParameterError;
use alloc::format;
#[cfg(test)]
use alloc::vec;
#[cfg(test)]
use alloc::vec::Vec;
use serde::{Deserialize, Serialize};

/// MATLAB's S-shaped spline from 0 at `start` to 1 at `end`.
#[inline]
fn s_shape(start: f64, end: f64, x: f64) -> f64 {
    if x <= start {
        0.0
    } else if x >= end {
        1.0
    } else if x <= 0.5 * (start + end) {
        let t = (x - start) / (end - start);
        2.0 * t * t
    } else {
        let t = (x - end) / (end - start);
        1.0 - 2.0 * t * t
    }
}

/// `start < end`, both finite.
fn validate_span(start: f64, end: f64) -> Result<(), ParameterError> {
    ordered(&["start", "end"], &[start, end])?;
    if start == end {
        Err(ParameterError::new(format!(
            "zero width (start = end = {start})"
        )))
    } else {
        Ok(())
    }
}

/// S-shaped spline from 0 at `start` to 1 at `end`, `start < end` (MATLAB `smf`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SShape {
    /// Foot.
    pub start: f64,
    /// Shoulder.
    pub end: f64,
}

impl Shape for SShape {
    params!(SShape: start, end);
    const CONSEQUENT: bool = false;

    fn fuzzylite_degree(&self, x: f64, eps: f64) -> f64 {
        fuzzylite_s_shape(Within(eps), x, self.start, self.end)
    }

    fn inverse(&self, h: f64) -> Option<Inverse> {
        Some(Inverse::SShape {
            start: self.start,
            end: self.end,
            h,
        })
    }

    fn is_takagi_sugeno(&self) -> bool {
        false
    }

    #[inline]
    fn degree(&self, x: f64) -> f64 {
        s_shape(self.start, self.end, x)
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        validate_span(self.start, self.end)
    }

    fn kinks(&self, kink: &mut dyn FnMut(f64)) {
        kink(self.start);
        kink(0.5 * (self.start + self.end));
        kink(self.end);
    }

    fn segments(&self, _: &mut Segments) -> bool {
        false
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![SShape {
            start: -1.0,
            end: 2.0,
        }]
    }
}

/// Z-shaped spline from 1 at `start` to 0 at `end`, `start < end` (MATLAB `zmf`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ZShape {
    /// Shoulder.
    pub start: f64,
    /// Foot.
    pub end: f64,
}

impl Shape for ZShape {
    params!(ZShape: start, end);
    const CONSEQUENT: bool = false;

    fn fuzzylite_degree(&self, x: f64, eps: f64) -> f64 {
        fuzzylite_z_shape(Within(eps), x, self.start, self.end)
    }

    fn inverse(&self, h: f64) -> Option<Inverse> {
        Some(Inverse::ZShape {
            start: self.start,
            end: self.end,
            h,
        })
    }

    fn is_takagi_sugeno(&self) -> bool {
        false
    }

    #[inline]
    fn degree(&self, x: f64) -> f64 {
        1.0 - s_shape(self.start, self.end, x)
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        validate_span(self.start, self.end)
    }

    fn kinks(&self, kink: &mut dyn FnMut(f64)) {
        kink(self.start);
        kink(0.5 * (self.start + self.end));
        kink(self.end);
    }

    fn segments(&self, _: &mut Segments) -> bool {
        false
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![ZShape {
            start: 0.0,
            end: 0.5,
        }]
    }
}

/// Pi shape: S rising over `[a, b]`, Z falling over `[c, d]`, `a < b <= c < d` (MATLAB
/// `pimf`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PiShape {
    /// Left foot.
    pub a: f64,
    /// Left shoulder.
    pub b: f64,
    /// Right shoulder.
    pub c: f64,
    /// Right foot.
    pub d: f64,
}

impl Shape for PiShape {
    params!(PiShape: a, b, c, d);
    const CONSEQUENT: bool = false;

    fn fuzzylite_degree(&self, x: f64, eps: f64) -> f64 {
        let w = Within(eps);
        fuzzylite_s_shape(w, x, self.a, self.b) * fuzzylite_z_shape(w, x, self.c, self.d)
    }

    fn inverse(&self, _: f64) -> Option<Inverse> {
        None
    }

    fn is_takagi_sugeno(&self) -> bool {
        false
    }

    #[inline]
    fn degree(&self, x: f64) -> f64 {
        s_shape(self.a, self.b, x) * (1.0 - s_shape(self.c, self.d, x))
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        let PiShape { a, b, c, d } = *self;
        ordered(&["a", "b", "c", "d"], &[a, b, c, d])?;
        if a == b || c == d {
            Err(ParameterError::new("pi_shape needs a < b and c < d"))
        } else {
            Ok(())
        }
    }

    fn kinks(&self, kink: &mut dyn FnMut(f64)) {
        kink(self.a);
        kink(self.b);
        kink(self.c);
        kink(self.d);
    }

    fn segments(&self, _: &mut Segments) -> bool {
        false
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![PiShape {
            a: -2.0,
            b: -1.0,
            c: 1.0,
            d: 3.0,
        }]
    }
}
