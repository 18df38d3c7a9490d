//! Piecewise-linear shapes: triangle, trapezoid, rectangle and fuzzylite's ramp.

use super::fuzzylite::Within;
use super::shape::Inverse;
use super::shape::{Shape, finite, ordered, params};
use crate::aggregate::segment::{Elementary, Segment, Segments};
use crate::error::ParameterError;
use crate::math::fmin;
use alloc::format;
#[cfg(test)]
use alloc::vec;
#[cfg(test)]
use alloc::vec::Vec;
use serde::{Deserialize, Serialize};

const NINF: f64 = f64::NEG_INFINITY;
const INF: f64 = f64::INFINITY;

/// A constant segment.
fn flat(lo: f64, hi: f64, v: f64) -> Segment {
    Segment {
        lo,
        hi,
        shape: Elementary::Const(v),
    }
}

/// The line from `(lo, y0)` to `(hi, y1)` on `[lo, hi]`.
fn ramp(lo: f64, y0: f64, hi: f64, y1: f64) -> Segment {
    Segment {
        lo,
        hi,
        shape: Elementary::line(lo, y0, hi, y1),
    }
}

/// Triangle with feet `a`, `c` and peak `b`, `a <= b <= c`, `a < c` (MATLAB `trimf`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Triangle {
    /// Left foot.
    pub a: f64,
    /// Peak.
    pub b: f64,
    /// Right foot.
    pub c: f64,
}

impl Shape for Triangle {
    params!(Triangle: a, b, c);
    const CONSEQUENT: bool = false;

    fn fuzzylite_degree(&self, x: f64, eps: f64) -> f64 {
        let (w, Triangle { a, b, c }) = (Within(eps), *self);
        if w.lt(x, a) || w.gt(x, c) {
            0.0
        } else if w.eq(x, b) {
            1.0
        } else if w.lt(x, b) {
            if a == f64::NEG_INFINITY {
                1.0
            } else {
                (x - a) / (b - a)
            }
        } else if c == f64::INFINITY {
            1.0
        } else {
            (c - x) / (c - b)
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
        let Triangle { a, b, c } = *self;
        if x < a || x > c {
            0.0
        } else if x == b {
            1.0
        } else if x < b {
            (x - a) / (b - a)
        } else {
            (c - x) / (c - b)
        }
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        let Triangle { a, b, c } = *self;
        ordered(&["a", "b", "c"], &[a, b, c])?;
        if a == c {
            Err(ParameterError::new(format!(
                "triangle has zero width (a = c = {a})"
            )))
        } else {
            Ok(())
        }
    }

    fn kinks(&self, kink: &mut dyn FnMut(f64)) {
        kink(self.a);
        kink(self.b);
        kink(self.c);
    }

    fn segments(&self, out: &mut Segments) -> bool {
        let Triangle { a, b, c } = *self;
        out.push(flat(NINF, a, 0.0));
        if a < b {
            out.push(ramp(a, 0.0, b, 1.0));
        }
        if b < c {
            out.push(ramp(b, 1.0, c, 0.0));
        }
        out.push(flat(c, INF, 0.0));
        true
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![
            Triangle {
                a: -1.0,
                b: 0.0,
                c: 2.0,
            },
            // A shoulder: the peak on a foot.
            Triangle {
                a: 0.0,
                b: 0.0,
                c: 1.5,
            },
        ]
    }
}

/// Trapezoid with feet `a`, `d` and shoulders `b`, `c`, `a <= b <= c <= d` (MATLAB `trapmf`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Trapezoid {
    /// Left foot.
    pub a: f64,
    /// Left shoulder.
    pub b: f64,
    /// Right shoulder.
    pub c: f64,
    /// Right foot.
    pub d: f64,
}

impl Shape for Trapezoid {
    params!(Trapezoid: a, b, c, d);
    const CONSEQUENT: bool = false;

    fn fuzzylite_degree(&self, x: f64, eps: f64) -> f64 {
        let (w, Trapezoid { a, b, c, d }) = (Within(eps), *self);
        if w.lt(x, a) || w.gt(x, d) {
            0.0
        } else if w.lt(x, b) {
            if a == f64::NEG_INFINITY {
                1.0
            } else {
                fmin(1.0, (x - a) / (b - a))
            }
        } else if w.le(x, c) {
            1.0
        } else if w.lt(x, d) {
            if d == f64::INFINITY {
                1.0
            } else {
                (d - x) / (d - c)
            }
        } else if d == f64::INFINITY {
            1.0
        } else {
            0.0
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
        let Trapezoid { a, b, c, d } = *self;
        if x < a || x > d {
            0.0
        } else if x < b {
            (x - a) / (b - a)
        } else if x <= c {
            1.0
        } else {
            (d - x) / (d - c)
        }
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        let Trapezoid { a, b, c, d } = *self;
        ordered(&["a", "b", "c", "d"], &[a, b, c, d])
    }

    fn kinks(&self, kink: &mut dyn FnMut(f64)) {
        kink(self.a);
        kink(self.b);
        kink(self.c);
        kink(self.d);
    }

    fn segments(&self, out: &mut Segments) -> bool {
        let Trapezoid { a, b, c, d } = *self;
        out.push(flat(NINF, a, 0.0));
        if a < b {
            out.push(ramp(a, 0.0, b, 1.0));
        }
        out.push(flat(b, c, 1.0));
        if c < d {
            out.push(ramp(c, 1.0, d, 0.0));
        }
        out.push(flat(d, INF, 0.0));
        true
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![
            Trapezoid {
                a: -2.0,
                b: -1.0,
                c: 0.5,
                d: 2.0,
            },
            // Vertical sides.
            Trapezoid {
                a: 0.0,
                b: 0.0,
                c: 1.0,
                d: 1.0,
            },
        ]
    }
}

/// 1 on `[start, end]`, 0 elsewhere, `start <= end`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rectangle {
    /// Left edge.
    pub start: f64,
    /// Right edge.
    pub end: f64,
}

impl Shape for Rectangle {
    params!(Rectangle: start, end);
    const CONSEQUENT: bool = false;

    fn fuzzylite_degree(&self, x: f64, eps: f64) -> f64 {
        let w = Within(eps);
        if w.ge(x, self.start) && w.le(x, self.end) {
            1.0
        } else {
            0.0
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
        if x >= self.start && x <= self.end {
            1.0
        } else if x.is_nan() {
            x
        } else {
            0.0
        }
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        ordered(&["start", "end"], &[self.start, self.end])
    }

    fn kinks(&self, kink: &mut dyn FnMut(f64)) {
        kink(self.start);
        kink(self.end);
    }

    fn segments(&self, out: &mut Segments) -> bool {
        let Rectangle { start, end } = *self;
        out.push(flat(NINF, start, 0.0));
        out.push(flat(start, end, 1.0));
        out.push(flat(end, INF, 0.0));
        true
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![Rectangle {
            start: -0.5,
            end: 1.25,
        }]
    }
}

/// fuzzylite `Ramp`: 0 up to `start`, 1 from `end` on, linear between; it falls when
/// `end < start`. `start != end`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ramp {
    /// Where the ramp leaves 0.
    pub start: f64,
    /// Where it reaches 1.
    pub end: f64,
}

impl Shape for Ramp {
    params!(Ramp: start, end);
    const CONSEQUENT: bool = false;

    fn fuzzylite_degree(&self, x: f64, eps: f64) -> f64 {
        let (w, s, e) = (Within(eps), self.start, self.end);
        if w.eq(s, e) {
            f64::NAN
        } else if w.lt(s, e) {
            if w.le(x, s) {
                0.0
            } else if w.ge(x, e) {
                1.0
            } else {
                (x - s) / (e - s)
            }
        } else if w.ge(x, s) {
            0.0
        } else if w.le(x, e) {
            1.0
        } else {
            (s - x) / (s - e)
        }
    }

    fn inverse(&self, h: f64) -> Option<Inverse> {
        Some(Inverse::Ramp {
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
        let Ramp { start, end } = *self;
        if start < end {
            if x <= start {
                0.0
            } else if x >= end {
                1.0
            } else {
                (x - start) / (end - start)
            }
        } else if start > end {
            if x >= start {
                0.0
            } else if x <= end {
                1.0
            } else {
                (start - x) / (start - end)
            }
        } else {
            0.0
        }
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        let Ramp { start, end } = *self;
        finite("start", start)?;
        finite("end", end)?;
        if start == end {
            Err(ParameterError::new(format!(
                "zero width (start = end = {start})"
            )))
        } else {
            Ok(())
        }
    }

    fn kinks(&self, kink: &mut dyn FnMut(f64)) {
        kink(self.start.min(self.end));
        kink(self.start.max(self.end));
    }

    fn segments(&self, out: &mut Segments) -> bool {
        let Ramp { start, end } = *self;
        let (a, b) = if start < end {
            (start, end)
        } else {
            (end, start)
        };
        let (ya, yb) = if start < end { (0.0, 1.0) } else { (1.0, 0.0) };
        out.push(flat(NINF, a, ya));
        out.push(ramp(a, ya, b, yb));
        out.push(flat(b, INF, yb));
        true
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![
            Ramp {
                start: -1.0,
                end: 1.0,
            },
            // Falling.
            Ramp {
                start: 2.0,
                end: 0.5,
            },
        ]
    }
}
