//! Membership degrees as fuzzylite 7 computes them (`src/term/*.cpp`): the same formulas as
//! [`MembershipFunction::degree`], but every comparison of `x` with a breakpoint made to within
//! fuzzylite's tolerance (`Op::isLt`, `isLE`, `isEq`, `isGE`, `isGt`, with `macheps` = 1e-6),
//! so that a point closer than that to a breakpoint is on it. A shape without comparisons
//! (Gaussian, bell, sigmoids, spike, constants) has its usual degree.

use super::MembershipFunction as M;
use crate::math::{cos, fmin};
use core::f64::consts::PI;

/// fuzzylite's comparisons to within `eps`.
#[derive(Clone, Copy)]
struct Within(f64);

impl Within {
    fn eq(self, a: f64, b: f64) -> bool {
        a == b || (a - b).abs() < self.0
    }
    fn lt(self, a: f64, b: f64) -> bool {
        !self.eq(a, b) && a < b
    }
    fn gt(self, a: f64, b: f64) -> bool {
        !self.eq(a, b) && a > b
    }
    fn le(self, a: f64, b: f64) -> bool {
        self.eq(a, b) || a < b
    }
    fn ge(self, a: f64, b: f64) -> bool {
        self.eq(a, b) || a > b
    }
}

/// `f`'s degree at `x` with fuzzylite's comparisons to within `eps` (its `macheps`).
pub(crate) fn degree(f: &M, x: f64, eps: f64) -> f64 {
    let w = Within(eps);
    if x.is_nan() && !matches!(f, M::Constant(_)) {
        return f64::NAN;
    }
    match f {
        M::Triangle(t) => {
            let (a, b, c) = (t.a, t.b, t.c);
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
        M::Trapezoid(t) => {
            let (a, b, c, d) = (t.a, t.b, t.c, t.d);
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
        M::Rectangle(r) => {
            if w.ge(x, r.start) && w.le(x, r.end) {
                1.0
            } else {
                0.0
            }
        }
        M::Gaussian2(g) => {
            let gauss = |m: f64, s: f64| libm::exp((-(x - m) * (x - m)) / (2.0 * s * s));
            let a = if w.lt(x, g.mean1) {
                gauss(g.mean1, g.sigma1)
            } else {
                1.0
            };
            let b = if w.gt(x, g.mean2) {
                gauss(g.mean2, g.sigma2)
            } else {
                1.0
            };
            a * b
        }
        M::SShape(s) => s_shape(w, x, s.start, s.end),
        M::ZShape(z) => z_shape(w, x, z.start, z.end),
        M::PiShape(p) => s_shape(w, x, p.a, p.b) * z_shape(w, x, p.c, p.d),
        M::Ramp(r) => {
            let (s, e) = (r.start, r.end);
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
        M::Cosine(c) => {
            if w.lt(x, c.center - 0.5 * c.width) || w.gt(x, c.center + 0.5 * c.width) {
                0.0
            } else {
                0.5 * (1.0 + cos(2.0 / c.width * PI * (x - c.center)))
            }
        }
        M::Concave(c) => {
            let (i, e) = (c.inflection, c.end);
            if w.le(i, e) {
                if w.lt(x, e) {
                    return (e - i) / (2.0 * e - i - x);
                }
            } else if w.gt(x, e) {
                return (i - e) / (i - 2.0 * e + x);
            }
            1.0
        }
        M::Discrete(d) => {
            let p = &d.points[..];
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
        M::Scaled(s) => s.height * degree(&s.function, x, eps),
        M::Gaussian(_)
        | M::Bell(_)
        | M::Sigmoid(_)
        | M::DiffSigmoid(_)
        | M::ProdSigmoid(_)
        | M::Spike(_)
        | M::Constant(_)
        | M::Linear(_)
        | M::Function(_) => f.degree(x),
    }
}

fn s_shape(w: Within, x: f64, s: f64, e: f64) -> f64 {
    if w.le(x, s) {
        0.0
    } else if w.le(x, 0.5 * (s + e)) {
        let t = (x - s) / (e - s);
        2.0 * t * t
    } else if w.lt(x, e) {
        let t = (x - e) / (e - s);
        1.0 - 2.0 * t * t
    } else {
        1.0
    }
}

fn z_shape(w: Within, x: f64, s: f64, e: f64) -> f64 {
    if w.le(x, s) {
        1.0
    } else if w.le(x, 0.5 * (s + e)) {
        let t = (x - s) / (e - s);
        1.0 - 2.0 * t * t
    } else if w.lt(x, e) {
        let t = (x - e) / (e - s);
        2.0 * t * t
    } else {
        0.0
    }
}
