//! Membership functions: the closed family of shapes a linguistic term can take, one family per
//! file, each shape a struct that implements [`Shape`] (degree, validation, kinks, segments,
//! parameters), all listed once in the registry below.
//!
//! Gaussian comes first (the seed paper's choice); the rest are the shapes MATLAB's Fuzzy Logic
//! Toolbox, Octave's fuzzy-logic-toolkit and fuzzylite share, fuzzylite's own, and the
//! Takagi-Sugeno consequents. In YAML a term is written with its shape's name as `type`:
//! `{ name: NB, type: gaussian, mean: -6, sigma: 0.85 }`.
//!
//! To add a shape: write its struct and `impl Shape` in the file of its family (or a new file,
//! with its `mod` line), add its line to [`shapes!`]'s list here, then follow the tests that fail
//! (each file format's table of names, the YAML reference page).

mod curve;
mod discrete;
pub(crate) mod fuzzylite;
mod gaussian;
mod hedged;
mod linear;
mod scaled;
mod shape;
mod sigmoid;
mod spline;
mod sugeno;
#[cfg(test)]
mod tests;

pub(crate) use shape::Shape;

use crate::aggregate::segment::Segments;
use crate::error::ParameterError;
use alloc::vec::Vec;
use serde::{Deserialize, Serialize};
use shape::Inverse;

/// Something done with a term's shape itself (`MembershipFunction::with_shape`).
pub(crate) trait WithShape<R> {
    /// With the shape `s`; `constant` when it is a constant term.
    fn with<S: Shape>(self, s: &S, constant: bool) -> R;
}

/// The degree of `x` by shape `s` as fuzzylite 7 computes it
/// (`MembershipFunction::fuzzylite_degree`): NaN gives NaN, but for a constant (`constant`),
/// its value.
#[inline(always)]
pub(crate) fn fuzzylite_degree_of<S: Shape>(s: &S, constant: bool, x: f64, eps: f64) -> f64 {
    if x.is_nan() && !constant {
        return f64::NAN;
    }
    s.fuzzylite_degree(x, eps)
}

/// Declares the registry of shapes: the enum [`MembershipFunction`] with one variant per shape,
/// its dispatch to [`Shape`], the list of names, and the public module `shapes`.
macro_rules! shapes {
    ($( $name:literal => $variant:ident($($module:ident)::+), )*) => {
        /// A membership function `mu(x)` with values in `[0, 1]` (a `constant`, a discrete
        /// point or a scaled shape may reach beyond 1), or a Takagi-Sugeno consequent.
        ///
        /// One variant per shape of [`crate::shapes`], named in YAML by its `type`.
        ///
        /// ```
        /// use fuzzy_core::MembershipFunction;
        /// use fuzzy_core::shapes::Gaussian;
        /// let z = MembershipFunction::Gaussian(Gaussian { mean: 0.0, sigma: 1.0 });
        /// assert_eq!(z.degree(0.0), 1.0);
        /// assert!((z.degree(1.0) - (-0.5f64).exp()).abs() < 1e-15);
        /// assert_eq!(z.kind(), "gaussian");
        /// ```
        #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
        #[serde(tag = "type")]
        pub enum MembershipFunction {
            $(
                #[doc = concat!("`", $name, "`: see [`shapes::", stringify!($variant), "`].")]
                #[serde(rename = $name)]
                $variant(shapes::$variant),
            )*
        }

        /// The shapes of [`MembershipFunction`], one struct each.
        pub mod shapes {
            $( pub use super::$($module)::+; )*
        }

        $(
            impl From<shapes::$variant> for MembershipFunction {
                fn from(s: shapes::$variant) -> MembershipFunction {
                    MembershipFunction::$variant(s)
                }
            }
        )*

        impl MembershipFunction {
            /// Every shape's name (its YAML `type`), in the registry's order.
            pub const KINDS: &'static [&'static str] = &[$($name),*];

            /// The shape's name, as YAML writes its `type` (`gaussian`, `triangle`, ...).
            pub fn kind(&self) -> &'static str {
                match self {
                    $(Self::$variant(_) => $name,)*
                }
            }

            /// The degree of membership of `x`. Defined for every finite `x`; NaN gives NaN.
            #[inline]
            pub fn degree(&self, x: f64) -> f64 {
                match self {
                    $(Self::$variant(s) => s.degree(x),)*
                }
            }

            /// The degree of `x` as fuzzylite 7 computes it: its comparisons with the
            /// breakpoints to within `eps` (its `macheps`, 1e-6); NaN gives NaN (a constant its
            /// value).
            pub(crate) fn fuzzylite_degree(&self, x: f64, eps: f64) -> f64 {
                let constant = matches!(self, Self::Constant(_));
                match self {
                    $(Self::$variant(s) => fuzzylite_degree_of(s, constant, x, eps),)*
                }
            }

            /// `f` with the shape itself, its type known to the compiler (and whether it is a
            /// constant, for [`fuzzylite_degree_of`]): for a loop that evaluates one term at
            /// many points, the shape chosen once.
            #[inline]
            pub(crate) fn with_shape<R>(&self, f: impl WithShape<R>) -> R {
                let constant = matches!(self, Self::Constant(_));
                match self {
                    $(Self::$variant(s) => f.with(s, constant),)*
                }
            }

            /// The degrees of every `x` of `xs` into `out` (as many as both hold): each one
            /// [`MembershipFunction::fuzzylite_degree`]'s when `eps > 0`, else
            /// [`MembershipFunction::degree`]'s, bit for bit, with the shape chosen once for
            /// the whole column (so that the loop is the shape's own, and can vectorise).
            #[inline]
            pub(crate) fn degrees_into(&self, xs: &[f64], out: &mut [f64], eps: f64) {
                match self {
                    $(Self::$variant(s) => {
                        if eps > 0.0 {
                            let constant = matches!(self, Self::Constant(_));
                            for (o, &x) in out.iter_mut().zip(xs) {
                                *o = if x.is_nan() && !constant {
                                    f64::NAN
                                } else {
                                    s.fuzzylite_degree(x, eps)
                                };
                            }
                        } else {
                            for (o, &x) in out.iter_mut().zip(xs) {
                                *o = s.degree(x);
                            }
                        }
                    })*
                }
            }

            /// The shape as a monotonic curve Tsukamoto inverts, at height `h`.
            pub(crate) fn inverse(&self, h: f64) -> Option<Inverse> {
                match self {
                    $(Self::$variant(s) => s.inverse(h),)*
                }
            }

            /// Whether fuzzylite takes it for a Takagi-Sugeno term.
            pub(crate) fn is_takagi_sugeno(&self) -> bool {
                match self {
                    $(Self::$variant(s) => s.is_takagi_sugeno(),)*
                }
            }

            /// An upper bound of the degree over all `x` (1, or the value of a constant).
            pub fn degree_bound(&self) -> f64 {
                match self {
                    $(Self::$variant(s) => s.degree_bound(),)*
                }
            }

            /// Checks the parameters: all finite, widths positive, breakpoints in order. The
            /// message says which parameter and why.
            pub fn validate(&self) -> Result<(), ParameterError> {
                match self {
                    $(Self::$variant(s) => s.validate(),)*
                }
            }

            /// Whether this is a Takagi-Sugeno consequent (linear or formula), which has no
            /// membership degree of its own.
            pub fn is_consequent(&self) -> bool {
                match self {
                    $(Self::$variant(_) => <shapes::$variant as Shape>::CONSEQUENT,)*
                }
            }

            /// The names of the shape's parameters, in the order of [`Self::params`].
            pub fn param_names(&self) -> &'static [&'static str] {
                match self {
                    $(Self::$variant(_) => <shapes::$variant as Shape>::PARAMS,)*
                }
            }

            /// The parameters in field order, or `None` for the shapes that are not a fixed
            /// list of numbers (discrete, linear, function, scaled).
            pub fn params(&self) -> Option<Vec<f64>> {
                match self {
                    $(Self::$variant(s) => s.params(),)*
                }
            }

            /// The shape named `kind` (its YAML `type`) from its parameters in the order its
            /// fields are declared, e.g. `("gaussian", [mean, sigma])`; `None` for an unknown
            /// name, a wrong count, or a shape that is not a fixed list of numbers. The file
            /// formats map their own names and parameter orders onto this one form.
            pub fn from_params(kind: &str, p: &[f64]) -> Option<MembershipFunction> {
                match kind {
                    $($name => <shapes::$variant as Shape>::from_params(p).map(Self::$variant),)*
                    _ => None,
                }
            }

            /// Calls `kink` at each point where the shape changes its formula.
            pub(crate) fn each_kink(&self, kink: &mut dyn FnMut(f64)) {
                match self {
                    $(Self::$variant(s) => s.kinks(kink),)*
                }
            }

            /// The shape's elementary segments into `out` (cleared first), or `false` when it has
            /// no such form.
            pub(crate) fn segments(&self, out: &mut Segments) -> bool {
                out.clear();
                let split = match self {
                    $(Self::$variant(s) => s.segments(out),)*
                };
                if split {
                    out.drop_empty();
                }
                split
            }

            /// A few valid instances of every shape, for the checks all shapes must pass.
            #[cfg(test)]
            pub(crate) fn examples() -> Vec<MembershipFunction> {
                let mut all = Vec::new();
                $(all.extend(<shapes::$variant as Shape>::examples().into_iter().map(Self::$variant));)*
                all
            }
        }
    };
}

// The registry: one line per shape, its YAML name, its variant and where its struct lives.
shapes! {
    "gaussian" => Gaussian(gaussian::Gaussian),
    "gaussian2" => Gaussian2(gaussian::Gaussian2),
    "triangle" => Triangle(linear::Triangle),
    "trapezoid" => Trapezoid(linear::Trapezoid),
    "bell" => Bell(curve::Bell),
    "sigmoid" => Sigmoid(sigmoid::Sigmoid),
    "diff_sigmoid" => DiffSigmoid(sigmoid::DiffSigmoid),
    "prod_sigmoid" => ProdSigmoid(sigmoid::ProdSigmoid),
    "s_shape" => SShape(spline::SShape),
    "z_shape" => ZShape(spline::ZShape),
    "pi_shape" => PiShape(spline::PiShape),
    "rectangle" => Rectangle(linear::Rectangle),
    "constant" => Constant(sugeno::Constant),
    "ramp" => Ramp(linear::Ramp),
    "concave" => Concave(curve::Concave),
    "cosine" => Cosine(curve::Cosine),
    "spike" => Spike(curve::Spike),
    "discrete" => Discrete(discrete::Discrete),
    "linear" => Linear(sugeno::Linear),
    "function" => Function(sugeno::Function),
    "scaled" => Scaled(scaled::Scaled),
    "hedged" => Hedged(hedged::Hedged),
}

use shapes::*;

impl MembershipFunction {
    /// The points where the shape changes its formula (kinks, plateau edges), in order.
    ///
    /// ```
    /// use fuzzy_core::{MembershipFunction, shapes::Triangle};
    /// let t = MembershipFunction::from(Triangle { a: 0.0, b: 1.0, c: 3.0 });
    /// assert_eq!(t.kinks(), [0.0, 1.0, 3.0]);
    /// ```
    pub fn kinks(&self) -> Vec<f64> {
        let mut out = Vec::new();
        self.each_kink(&mut |x| out.push(x));
        out
    }

    /// `(mean, sigma)` of a Gaussian term, for the engine's Gaussian fast paths.
    pub(crate) fn as_gaussian(&self) -> Option<(f64, f64)> {
        match *self {
            Self::Gaussian(Gaussian { mean, sigma }) => Some((mean, sigma)),
            _ => None,
        }
    }
}
