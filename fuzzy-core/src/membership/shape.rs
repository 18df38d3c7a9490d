//! What every family of membership functions provides: the [`Shape`] trait, whose items have no
//! defaults, so that a new shape states each of them (the compiler asks), and the checks its
//! `validate` is made of.

use crate::aggregate::segment::Segments;
pub(crate) use crate::defuzz::weighted::Inverse;
use crate::error::ParameterError;
use alloc::format;
use alloc::vec::Vec;

/// A family of membership functions, one struct per shape. [`super::MembershipFunction`]
/// dispatches to it; adding a shape is a file with a struct that implements this trait and one
/// line in the registry of `membership/mod.rs` (see `ARCHITECTURE.md`).
pub(crate) trait Shape: Sized {
    /// The parameters' names in the order of the struct's fields (the order of
    /// [`Shape::params`]).
    const PARAMS: &'static [&'static str];

    /// Whether this is a Takagi-Sugeno consequent (a linear function or a formula), which has
    /// no membership degree of its own and stands only in a weighted output.
    const CONSEQUENT: bool;

    /// The degree of membership of `x`. Defined for every finite `x`; NaN gives NaN (but for
    /// a constant, which gives its value).
    fn degree(&self, x: f64) -> f64;

    /// The degree of `x` as fuzzylite 7 computes it: the same formula, every comparison with a
    /// breakpoint made to within `eps` (fuzzylite's `macheps`; see `membership/fuzzylite.rs`).
    /// A shape without comparisons gives its degree.
    fn fuzzylite_degree(&self, x: f64, eps: f64) -> f64;

    /// The shape as a monotonic curve (at height `h`) whose inverse Tsukamoto inference reads,
    /// or `None` for a shape that is not one (fuzzylite's monotonic terms: ramp, sigmoid,
    /// s-shape, z-shape, concave).
    fn inverse(&self, h: f64) -> Option<Inverse>;

    /// Whether fuzzylite takes it for a Takagi-Sugeno term (constant, linear, function).
    fn is_takagi_sugeno(&self) -> bool;

    /// An upper bound of the degree over all `x` (1, or more for a constant or a discrete
    /// point above 1).
    fn degree_bound(&self) -> f64;

    /// Checks the parameters: all finite, widths positive, breakpoints in order. The message
    /// names the parameter and says why.
    fn validate(&self) -> Result<(), ParameterError>;

    /// Calls `kink` at each point where the shape changes its formula (kinks, plateau edges),
    /// in order: quadrature must not straddle them. Smooth shapes call it for none.
    fn kinks(&self, kink: &mut dyn FnMut(f64));

    /// Splits the shape into elementary segments (constant, Gaussian, linear) covering the real
    /// line, or returns `false` when it has no such form (bells, sigmoids, splines): the exact
    /// centroid and the constant-time grid sums work on these.
    fn segments(&self, out: &mut Segments) -> bool;

    /// The parameters in field order, for the shapes that are a fixed list of numbers (`None`
    /// for discrete points, coefficients, formulas and scaled shapes).
    fn params(&self) -> Option<Vec<f64>>;

    /// The shape from its parameters in field order, `None` for a wrong count (or a shape that
    /// is not a fixed list of numbers).
    fn from_params(p: &[f64]) -> Option<Self>;

    /// A few valid instances, for the checks every shape must pass (`membership/tests.rs`).
    #[cfg(test)]
    fn examples() -> Vec<Self>;
}

/// The fuzzylite items of a [`Shape`] impl (`fuzzylite_degree`, `inverse`,
/// `is_takagi_sugeno`) for a shape with nothing of its own there: no comparison with a
/// breakpoint (its fuzzylite degree is its degree) and no inverse; `plain` is no Takagi-Sugeno
/// term, `takagi_sugeno` is one (constant, linear, function).
macro_rules! fuzzylite_items {
    (plain) => {
        fuzzylite_items!(@ false);
    };
    (takagi_sugeno) => {
        fuzzylite_items!(@ true);
    };
    (@ $ts:literal) => {
        fn fuzzylite_degree(&self, x: f64, _: f64) -> f64 {
            self.degree(x)
        }

        fn inverse(&self, _: f64) -> Option<super::shape::Inverse> {
            None
        }

        fn is_takagi_sugeno(&self) -> bool {
            $ts
        }
    };
}

pub(crate) use fuzzylite_items;

/// The parameter items of a [`Shape`] impl ([`Shape::PARAMS`], [`Shape::params`],
/// [`Shape::from_params`]), written once:
/// - `params!(Bell: width, slope, center)` for a shape whose fields are its numbers: the
///   parameters are the fields, named and ordered as listed (a field left out does not compile);
/// - `params!(not numbers: "points")` for a shape that is not a fixed list of numbers (discrete
///   points, coefficients, a formula, a scaled shape): only the names.
macro_rules! params {
    (not numbers: $($name:literal),+) => {
        const PARAMS: &'static [&'static str] = &[$($name),+];

        fn params(&self) -> Option<alloc::vec::Vec<f64>> {
            None
        }

        fn from_params(_: &[f64]) -> Option<Self> {
            None
        }
    };
    ($shape:ident: $($field:ident),+ $(,)?) => {
        const PARAMS: &'static [&'static str] = &[$(stringify!($field)),+];

        fn params(&self) -> Option<alloc::vec::Vec<f64>> {
            Some(alloc::vec![$(self.$field),+])
        }

        fn from_params(p: &[f64]) -> Option<Self> {
            match *p {
                [$($field),+] => Some($shape { $($field),+ }),
                _ => None,
            }
        }
    };
}
pub(crate) use params;

/// `name` is finite.
pub(crate) fn finite(name: &str, v: f64) -> Result<(), ParameterError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(ParameterError::new(format!(
            "{name} must be finite, got {v}"
        )))
    }
}

/// `name` is finite and positive.
pub(crate) fn positive(name: &str, v: f64) -> Result<(), ParameterError> {
    finite(name, v)?;
    if v > 0.0 {
        Ok(())
    } else {
        Err(ParameterError::new(format!("{name} must be > 0, got {v}")))
    }
}

/// The parameters `names` are finite and in order, `vals[0] <= vals[1] <= ...`.
pub(crate) fn ordered(names: &[&str], vals: &[f64]) -> Result<(), ParameterError> {
    for (n, v) in names.iter().zip(vals) {
        finite(n, *v)?;
    }
    for i in 1..vals.len() {
        if vals[i - 1] > vals[i] {
            return Err(ParameterError::new(format!(
                "parameters must satisfy {}, but {} = {} > {} = {}",
                names.join(" <= "),
                names[i - 1],
                vals[i - 1],
                names[i],
                vals[i]
            )));
        }
    }
    Ok(())
}

/// The shape a wrapper (a height, hedges) holds: valid, and not a Takagi-Sugeno consequent
/// (nor refused for another reason, `refused`: a scaled shape scaled again).
pub(super) fn valid_inner(
    function: &super::MembershipFunction,
    what: &str,
    refused: bool,
) -> Result<(), ParameterError> {
    if function.is_consequent() || refused {
        return Err(ParameterError::new(format!(
            "a `{}` term cannot be {what}",
            function.kind()
        )));
    }
    function
        .validate()
        .map_err(|e| ParameterError::new(format!("{} {}", function.kind(), e.message)))
}
