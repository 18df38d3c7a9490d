//! T-norms (fuzzy AND, implication) and s-norms (fuzzy OR, aggregation) as closed enums.
//!
//! Names follow the literature; the aliases accepted in YAML are fuzzylite's
//! (`AlgebraicProduct`, `AlgebraicSum`, ...) and MATLAB's (`prod`, `probor`, ...).

use crate::math::{fmax, fmin};
use serde::{Deserialize, Serialize};

/// Runs `$body` with `$n` bound to the norm `$value` as a constant of its variant (one arm per
/// variant, the list exhaustive: a new variant is a compile error here), so that the norm's
/// `match` inside `$body` folds away and each arm's loop is straight-line arithmetic.
macro_rules! each_norm {
    ($value:expr, $ty:ident, [$($v:ident),* $(,)?], |$n:ident| $body:block) => {
        match $value {
            $($ty::$v => {
                let $n = $ty::$v;
                $body
            })*
        }
    };
}

/// `each_norm!` over every t-norm (a missing one is a compile error: the match is exhaustive).
macro_rules! each_tnorm {
    ($value:expr, |$n:ident| $body:block) => {
        each_norm!(
            $value,
            TNorm,
            [
                Minimum,
                Product,
                BoundedDifference,
                DrasticProduct,
                EinsteinProduct,
                HamacherProduct,
                NilpotentMinimum
            ],
            |$n| $body
        )
    };
}

/// `each_norm!` over every s-norm.
macro_rules! each_snorm {
    ($value:expr, |$n:ident| $body:block) => {
        each_norm!(
            $value,
            SNorm,
            [
                Maximum,
                ProbabilisticSum,
                BoundedSum,
                DrasticSum,
                EinsteinSum,
                HamacherSum,
                NilpotentMaximum,
                Sum
            ],
            |$n| $body
        )
    };
}

/// A t-norm: commutative, associative, monotone, with 1 as identity.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TNorm {
    /// `min(a, b)`.
    #[default]
    #[serde(alias = "min", alias = "Minimum")]
    Minimum,
    /// `a b` (algebraic product).
    #[serde(
        alias = "prod",
        alias = "algebraic_product",
        alias = "AlgebraicProduct"
    )]
    Product,
    /// `max(0, a + b - 1)` (Lukasiewicz).
    #[serde(alias = "BoundedDifference")]
    BoundedDifference,
    /// `b` if `a = 1`, `a` if `b = 1`, else 0.
    #[serde(alias = "DrasticProduct", alias = "drastic")]
    DrasticProduct,
    /// `a b / (2 - (a + b - a b))`.
    #[serde(alias = "EinsteinProduct", alias = "einstein")]
    EinsteinProduct,
    /// `a b / (a + b - a b)` (0 when both are 0).
    #[serde(alias = "HamacherProduct", alias = "hamacher")]
    HamacherProduct,
    /// `min(a, b)` if `a + b > 1`, else 0.
    #[serde(alias = "NilpotentMinimum")]
    NilpotentMinimum,
}

impl TNorm {
    /// `T(a, b)`.
    #[inline]
    pub fn apply(self, a: f64, b: f64) -> f64 {
        self.apply_within(a, b, 0.0)
    }

    /// `out[j] = self(a, xs[j])` ([`Self::apply_within`] at every `j`, bit for bit), with the
    /// norm chosen once for the whole slice so that the loop can be vectorised.
    pub fn apply_slice(self, a: f64, xs: &[f64], out: &mut [f64], eps: f64) {
        each_tnorm!(self, |n| {
            for (o, &b) in out.iter_mut().zip(xs) {
                *o = n.apply_within(a, b, eps);
            }
        });
    }

    /// `acc[i] = T(acc[i], xs[i])` within `eps` ([`TNorm::apply_within`]) for every `i`, the
    /// norm chosen once for the slice: a rule's conjunction folded over a block of points.
    #[inline]
    pub fn accumulate_slice(self, acc: &mut [f64], xs: &[f64], eps: f64) {
        each_tnorm!(self, |n| {
            for (a, &b) in acc.iter_mut().zip(xs) {
                *a = n.apply_within(*a, b, eps);
            }
        });
    }

    /// `T(a, b)` with fuzzylite's comparisons: two numbers closer than `eps` are equal
    /// (`Op::isEq`, `isGt`; fuzzylite's `macheps` is 1e-6). With `eps = 0`, [`TNorm::apply`].
    #[inline]
    pub fn apply_within(self, a: f64, b: f64, eps: f64) -> f64 {
        let eq = |x: f64, y: f64| x == y || (x - y).abs() < eps;
        match self {
            TNorm::Minimum => fmin(a, b),
            TNorm::Product => a * b,
            TNorm::BoundedDifference => fmax(0.0, a + b - 1.0),
            TNorm::DrasticProduct => {
                if eq(fmax(a, b), 1.0) {
                    fmin(a, b)
                } else {
                    0.0
                }
            }
            TNorm::EinsteinProduct => a * b / (2.0 - (a + b - a * b)),
            TNorm::HamacherProduct => {
                if eq(a + b, 0.0) {
                    0.0
                } else {
                    a * b / (a + b - a * b)
                }
            }
            TNorm::NilpotentMinimum => {
                if a + b > 1.0 && !eq(a + b, 1.0) {
                    fmin(a, b)
                } else {
                    0.0
                }
            }
        }
    }

    /// Every t-norm: the table the file formats' readers look names up in, and the tests.
    pub const ALL: [TNorm; 7] = [
        TNorm::Minimum,
        TNorm::Product,
        TNorm::BoundedDifference,
        TNorm::DrasticProduct,
        TNorm::EinsteinProduct,
        TNorm::HamacherProduct,
        TNorm::NilpotentMinimum,
    ];
}

/// An s-norm (t-conorm): commutative, associative, monotone, with 0 as identity. `Sum` is the
/// unbounded sum MATLAB offers as an aggregation method; it is not an s-norm (it exceeds 1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SNorm {
    /// `max(a, b)`.
    #[default]
    #[serde(alias = "max", alias = "Maximum")]
    Maximum,
    /// `a + b - a b`.
    #[serde(alias = "probor", alias = "algebraic_sum", alias = "AlgebraicSum")]
    ProbabilisticSum,
    /// `min(1, a + b)`.
    #[serde(alias = "BoundedSum")]
    BoundedSum,
    /// `b` if `a = 0`, `a` if `b = 0`, else 1.
    #[serde(alias = "DrasticSum", alias = "drastic")]
    DrasticSum,
    /// `(a + b) / (1 + a b)`.
    #[serde(alias = "EinsteinSum", alias = "einstein")]
    EinsteinSum,
    /// `(a + b - 2 a b) / (1 - a b)` (1 when both are 1).
    #[serde(alias = "HamacherSum", alias = "hamacher")]
    HamacherSum,
    /// `max(a, b)` if `a + b < 1`, else 1.
    #[serde(alias = "NilpotentMaximum")]
    NilpotentMaximum,
    /// `a + b`, unbounded (MATLAB's `sum` aggregation, fuzzylite's `UnboundedSum`).
    #[serde(alias = "UnboundedSum", alias = "unbounded_sum")]
    Sum,
}

impl SNorm {
    /// `S(a, b)`.
    #[inline]
    pub fn apply(self, a: f64, b: f64) -> f64 {
        self.apply_within(a, b, 0.0)
    }

    /// `acc[j] = self(acc[j], xs[j])` ([`Self::apply_within`] at every `j`, bit for bit), with
    /// the norm chosen once for the whole slice so that the loop can be vectorised.
    pub fn accumulate_slice(self, acc: &mut [f64], xs: &[f64], eps: f64) {
        each_snorm!(self, |n| {
            for (v, &b) in acc.iter_mut().zip(xs) {
                *v = n.apply_within(*v, b, eps);
            }
        });
    }

    /// `acc[i] = S(acc[i], T(a, xs[i]))` within `eps` for every `i`, both norms chosen once
    /// for the slice: an activated term (`a` its activation, `xs` the term on a grid, `T` the
    /// implication) aggregated into a set in one pass, the same operations as
    /// [`TNorm::apply_slice`] then [`SNorm::accumulate_slice`].
    #[inline]
    pub fn accumulate_implied(self, t: TNorm, a: f64, acc: &mut [f64], xs: &[f64], eps: f64) {
        each_snorm!(self, |s| {
            each_tnorm!(t, |t| {
                for (v, &b) in acc.iter_mut().zip(xs) {
                    *v = s.apply_within(*v, t.apply_within(a, b, eps), eps);
                }
            })
        });
    }

    /// `S(a, b)` with fuzzylite's comparisons (see [`TNorm::apply_within`]).
    #[inline]
    pub fn apply_within(self, a: f64, b: f64, eps: f64) -> f64 {
        let eq = |x: f64, y: f64| x == y || (x - y).abs() < eps;
        match self {
            SNorm::Maximum => fmax(a, b),
            SNorm::ProbabilisticSum => a + b - a * b,
            SNorm::BoundedSum => fmin(1.0, a + b),
            SNorm::DrasticSum => {
                if eq(fmin(a, b), 0.0) {
                    fmax(a, b)
                } else {
                    1.0
                }
            }
            SNorm::EinsteinSum => (a + b) / (1.0 + a * b),
            SNorm::HamacherSum => {
                let p = a * b;
                if eq(p, 1.0) {
                    1.0
                } else {
                    (a + b - 2.0 * p) / (1.0 - p)
                }
            }
            SNorm::NilpotentMaximum => {
                if a + b < 1.0 && !eq(a + b, 1.0) {
                    fmax(a, b)
                } else {
                    1.0
                }
            }
            SNorm::Sum => a + b,
        }
    }

    /// Every s-norm (and the unbounded sum): the table the file formats' readers look names up
    /// in, and the tests.
    pub const ALL: [SNorm; 8] = [
        SNorm::Maximum,
        SNorm::ProbabilisticSum,
        SNorm::BoundedSum,
        SNorm::DrasticSum,
        SNorm::EinsteinSum,
        SNorm::HamacherSum,
        SNorm::NilpotentMaximum,
        SNorm::Sum,
    ];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identities_and_commutativity() {
        let xs = [0.0, 0.1, 0.35, 0.5, 0.8, 1.0];
        for t in TNorm::ALL {
            for &a in &xs {
                assert!((t.apply(a, 1.0) - a).abs() < 1e-15, "{t:?} identity at {a}");
                for &b in &xs {
                    assert!((t.apply(a, b) - t.apply(b, a)).abs() < 1e-15, "{t:?}");
                    assert!(t.apply(a, b) <= fmin(a, b) + 1e-15, "{t:?} above min");
                }
            }
        }
        for s in SNorm::ALL {
            for &a in &xs {
                assert!((s.apply(a, 0.0) - a).abs() < 1e-15, "{s:?} identity at {a}");
                for &b in &xs {
                    assert!((s.apply(a, b) - s.apply(b, a)).abs() < 1e-15, "{s:?}");
                    assert!(s.apply(a, b) >= fmax(a, b) - 1e-15, "{s:?} below max");
                }
            }
        }
    }

    #[test]
    fn known_values() {
        assert_eq!(TNorm::BoundedDifference.apply(0.7, 0.6), 0.7 + 0.6 - 1.0);
        assert_eq!(TNorm::DrasticProduct.apply(0.7, 0.6), 0.0);
        assert!((TNorm::EinsteinProduct.apply(0.5, 0.5) - 0.25 / 1.25).abs() < 1e-15);
        assert!((TNorm::HamacherProduct.apply(0.5, 0.5) - 0.25 / 0.75).abs() < 1e-15);
        assert_eq!(SNorm::ProbabilisticSum.apply(0.5, 0.5), 0.75);
        assert_eq!(SNorm::BoundedSum.apply(0.7, 0.6), 1.0);
        assert_eq!(SNorm::DrasticSum.apply(0.7, 0.6), 1.0);
        assert!((SNorm::EinsteinSum.apply(0.5, 0.5) - 0.8).abs() < 1e-15);
        assert!((SNorm::HamacherSum.apply(0.5, 0.5) - 0.5 / 0.75).abs() < 1e-15);
    }
}
