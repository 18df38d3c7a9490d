//! Smooth bumps and curves without a closed-form envelope: MATLAB's generalised bell and
//! fuzzylite's concave, cosine and spike.

use super::fuzzylite::Within;
use super::shape::Inverse;
use super::shape::{Shape, finite, fuzzylite_items, params, positive};
use crate::aggregate::segment::Segments;
use crate::error::ParameterError;
use crate::math::{cos, exp, powf};
use alloc::format;
#[cfg(test)]
use alloc::vec;
#[cfg(test)]
use alloc::vec::Vec;
use serde::{Deserialize, Serialize};

/// Generalised bell `1 / (1 + |(x - center)/width|^(2 slope))` (MATLAB `gbellmf [a b c]`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bell {
    /// Half width `a`, `> 0`.
    pub width: f64,
    /// Slope exponent `b`, `> 0`.
    pub slope: f64,
    /// Centre `c`.
    pub center: f64,
}

impl Shape for Bell {
    params!(Bell: width, slope, center);
    const CONSEQUENT: bool = false;
    fuzzylite_items!(plain);

    #[inline]
    fn degree(&self, x: f64) -> f64 {
        1.0 / (1.0 + powf(((x - self.center) / self.width).abs(), 2.0 * self.slope))
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        positive("width", self.width)?;
        positive("slope", self.slope)?;
        finite("center", self.center)
    }

    fn kinks(&self, kink: &mut dyn FnMut(f64)) {
        kink(self.center);
    }

    fn segments(&self, _: &mut Segments) -> bool {
        false
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![
            Bell {
                width: 1.0,
                slope: 2.0,
                center: 0.0,
            },
            // A slope below 1/2: a cusp at the centre.
            Bell {
                width: 0.5,
                slope: 0.3,
                center: 1.0,
            },
        ]
    }
}

/// fuzzylite `Concave`: rises (`inflection <= end`) as `(end - inflection) / (2 end -
/// inflection - x)` to 1 at `end` and stays 1; mirrored when `inflection > end`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Concave {
    /// Where the degree is 0.5.
    pub inflection: f64,
    /// Where it reaches 1.
    pub end: f64,
}

impl Shape for Concave {
    params!(Concave: inflection, end);
    const CONSEQUENT: bool = false;

    fn fuzzylite_degree(&self, x: f64, eps: f64) -> f64 {
        let (w, i, e) = (Within(eps), self.inflection, self.end);
        if w.le(i, e) {
            if w.lt(x, e) {
                return (e - i) / (2.0 * e - i - x);
            }
        } else if w.gt(x, e) {
            return (i - e) / (i - 2.0 * e + x);
        }
        1.0
    }

    fn inverse(&self, h: f64) -> Option<Inverse> {
        Some(Inverse::Concave {
            inflection: self.inflection,
            end: self.end,
            h,
        })
    }

    fn is_takagi_sugeno(&self) -> bool {
        false
    }

    #[inline]
    fn degree(&self, x: f64) -> f64 {
        let Concave { inflection, end } = *self;
        // Written so that NaN reaches a formula and gives NaN.
        if inflection <= end {
            if x >= end {
                1.0
            } else {
                (end - inflection) / (2.0 * end - inflection - x)
            }
        } else if x <= end {
            1.0
        } else {
            (inflection - end) / (inflection - 2.0 * end + x)
        }
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        let Concave { inflection, end } = *self;
        finite("inflection", inflection)?;
        finite("end", end)?;
        if inflection == end {
            Err(ParameterError::new(format!(
                "inflection = end = {end} leaves no shape"
            )))
        } else {
            Ok(())
        }
    }

    fn kinks(&self, kink: &mut dyn FnMut(f64)) {
        kink(self.end);
    }

    fn segments(&self, _: &mut Segments) -> bool {
        false
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![
            Concave {
                inflection: 0.0,
                end: 1.0,
            },
            // Mirrored: falls from 1 at `end`.
            Concave {
                inflection: 2.0,
                end: 0.5,
            },
        ]
    }
}

/// fuzzylite `Cosine`: `(1 + cos(2 pi (x - center) / width)) / 2` on `center +- width/2`, 0
/// outside. `width > 0`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cosine {
    /// Peak.
    pub center: f64,
    /// Support width, `> 0`.
    pub width: f64,
}

impl Shape for Cosine {
    params!(Cosine: center, width);
    const CONSEQUENT: bool = false;

    fn fuzzylite_degree(&self, x: f64, eps: f64) -> f64 {
        let (w, c, width) = (Within(eps), self.center, self.width);
        if w.lt(x, c - 0.5 * width) || w.gt(x, c + 0.5 * width) {
            0.0
        } else {
            0.5 * (1.0 + cos(2.0 / width * core::f64::consts::PI * (x - c)))
        }
    }

    fn inverse(&self, _: f64) -> Option<Inverse> {
        None
    }

    fn is_takagi_sugeno(&self) -> bool {
        false
    }

    #[inline]
    fn degree(&self, x: f64) -> f64 {
        let Cosine { center, width } = *self;
        if x < center - 0.5 * width || x > center + 0.5 * width {
            0.0
        } else {
            0.5 * (1.0 + cos(2.0 / width * core::f64::consts::PI * (x - center)))
        }
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        finite("center", self.center)?;
        positive("width", self.width)
    }

    fn kinks(&self, kink: &mut dyn FnMut(f64)) {
        kink(self.center - 0.5 * self.width);
        kink(self.center);
        kink(self.center + 0.5 * self.width);
    }

    fn segments(&self, _: &mut Segments) -> bool {
        false
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![Cosine {
            center: 0.25,
            width: 2.0,
        }]
    }
}

/// fuzzylite `Spike`: `exp(-|10 (x - center) / width|)`. `width > 0`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spike {
    /// Peak.
    pub center: f64,
    /// Width, `> 0`.
    pub width: f64,
}

impl Shape for Spike {
    params!(Spike: center, width);
    const CONSEQUENT: bool = false;
    fuzzylite_items!(plain);

    #[inline]
    fn degree(&self, x: f64) -> f64 {
        exp(-(10.0 / self.width * (x - self.center)).abs())
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        finite("center", self.center)?;
        positive("width", self.width)
    }

    fn kinks(&self, kink: &mut dyn FnMut(f64)) {
        kink(self.center);
    }

    fn segments(&self, _: &mut Segments) -> bool {
        false
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![Spike {
            center: -0.5,
            width: 3.0,
        }]
    }
}
