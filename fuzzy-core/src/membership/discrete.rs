//! fuzzylite's `Discrete`: a membership function given by its points.

use super::fuzzylite::Within;
use super::shape::Inverse;
use super::shape::{Shape, finite, params};
use crate::aggregate::segment::{Elementary, Segment, Segments};
use crate::error::ParameterError;
use alloc::format;
use alloc::vec::Vec;
use serde::{Deserialize, Serialize};

/// fuzzylite `Discrete`: straight lines through the points `[x, y]` (x not decreasing), the
/// first point's `y` to the left of it and the last one's to the right.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Discrete {
    /// The points `[x, y]`.
    pub points: Vec<[f64; 2]>,
}

impl Shape for Discrete {
    params!(not numbers: "points");
    const CONSEQUENT: bool = false;

    fn fuzzylite_degree(&self, x: f64, eps: f64) -> f64 {
        let (w, p) = (Within(eps), &self.points[..]);
        let (Some(first), Some(last)) = (p.first(), p.last()) else {
            return f64::NAN;
        };
        if w.le(x, first[0]) {
            return first[1];
        }
        if w.ge(x, last[0]) {
            return last[1];
        }
        let k = p.partition_point(|q| q[0] < x);
        let ([x0, y0], [x1, y1]) = (p[k - 1], p[k]);
        if w.eq(x, x1) {
            return y1;
        }
        // fuzzylite's `Op::scale(x, x0, x1, y0, y1)`.
        (y1 - y0) / (x1 - x0) * (x - x0) + y0
    }

    fn inverse(&self, _: f64) -> Option<Inverse> {
        None
    }

    fn is_takagi_sugeno(&self) -> bool {
        false
    }

    /// Linear interpolation through the sorted points, flat beyond the ends. (Out of line: its
    /// search would cost every other shape's degree two saved registers.)
    #[inline(never)]
    fn degree(&self, x: f64) -> f64 {
        let points = &self.points[..];
        let (Some(first), Some(last)) = (points.first(), points.last()) else {
            return f64::NAN;
        };
        if x.is_nan() {
            return x;
        }
        if x <= first[0] {
            return first[1];
        }
        if x >= last[0] {
            return last[1];
        }
        // The first point with x_i >= x: it exists and is not the first one.
        let i = points.partition_point(|p| p[0] < x);
        let ([x0, y0], [x1, y1]) = (points[i - 1], points[i]);
        if x == x1 {
            // On a point: its own degree (the first of equal abscissas, as fuzzylite).
            return y1;
        }
        y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    }

    fn degree_bound(&self) -> f64 {
        self.points.iter().fold(1.0, |m, p| p[1].abs().max(m))
    }

    fn validate(&self) -> Result<(), ParameterError> {
        let points = &self.points;
        if points.is_empty() {
            return Err(ParameterError::new("needs at least one point"));
        }
        for (i, p) in points.iter().enumerate() {
            finite(&format!("points[{i}].x"), p[0])?;
            finite(&format!("points[{i}].y"), p[1])?;
            if i > 0 && points[i - 1][0] > p[0] {
                return Err(ParameterError::new(format!(
                    "points must be sorted by x, but points[{}].x = {} > points[{i}].x = {}",
                    i - 1,
                    points[i - 1][0],
                    p[0]
                )));
            }
        }
        Ok(())
    }

    fn kinks(&self, kink: &mut dyn FnMut(f64)) {
        for p in &self.points {
            kink(p[0]);
        }
    }

    fn segments(&self, out: &mut Segments) -> bool {
        let (Some(first), Some(last)) = (self.points.first(), self.points.last()) else {
            return false;
        };
        out.push(Segment {
            lo: f64::NEG_INFINITY,
            hi: first[0],
            shape: Elementary::Const(first[1]),
        });
        for w in self.points.windows(2) {
            let ([x0, y0], [x1, y1]) = (w[0], w[1]);
            if x1 > x0 {
                out.push(Segment {
                    lo: x0,
                    hi: x1,
                    shape: if y0 == y1 {
                        Elementary::Const(y0)
                    } else {
                        Elementary::line(x0, y0, x1, y1)
                    },
                });
            }
        }
        out.push(Segment {
            lo: last[0],
            hi: f64::INFINITY,
            shape: Elementary::Const(last[1]),
        });
        !out.overflowed()
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![
            Discrete {
                points: vec![[-1.0, 0.0], [0.0, 1.0], [0.5, 0.5], [2.0, 0.0]],
            },
            // A step (two points at one abscissa) and flat ends above 0.
            Discrete {
                points: vec![[0.0, 0.25], [1.0, 0.25], [1.0, 0.75], [3.0, 0.5]],
            },
            Discrete {
                points: vec![[0.5, 0.5]],
            },
        ]
    }
}
