//! Defuzzifiers: which number is read off an output ([`Method`]) and how the set is integrated
//! or sampled ([`Integration`]), and the algorithms that read it: [`maxima`] (the bisector and
//! the maxima, exactly or on a grid) and [`weighted`] (Takagi-Sugeno); the centroid is the
//! aggregated set's moments (`crate::aggregate`).
//!
//! A defuzzifier is written the same way in YAML and on the command line:
//! `METHOD[-INTEGRATION[:N]]`, e.g. `centroid` (exact), `centroid-midpoint:100` (fuzzylite),
//! `centroid-trapezoid:1001` (Octave), `centroid-samples:101` (MATLAB), `bisector-midpoint:1000`,
//! `mom-midpoint:1000`.

pub(crate) mod maxima;
pub(crate) mod weighted;

use crate::error::{SyntaxError, alternatives};
use alloc::format;
use alloc::string::String;
use alloc::vec::Vec;
use core::fmt;
use core::str::FromStr;
use serde::{Deserialize, Serialize};

/// How the integrals of the aggregated set are taken.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Integration {
    /// No grid: closed form on every smooth piece of the aggregated set (Gaussian and
    /// piecewise-linear terms with min/product implication and max aggregation), else adaptive
    /// Gauss-Kronrod quadrature between the terms' kinks.
    #[default]
    Exact,
    /// fuzzylite's midpoint rule: `cells` cells, `x_i = lo + (i + 0.5) dx`. (fuzzylite's other
    /// habit, that an activation below 1e-6 does not fire, is the rule base's
    /// `firing_threshold`.)
    Midpoint {
        /// Number of cells (fuzzylite's `resolution`).
        cells: usize,
    },
    /// Octave's `trapz` on `linspace(lo, hi, points)`.
    Trapezoid {
        /// Number of points, at least 2.
        points: usize,
    },
    /// MATLAB's `sum(x mu) / sum(mu)` on `linspace(lo, hi, points)`.
    Samples {
        /// Number of points, at least 2.
        points: usize,
    },
}

impl Integration {
    /// The number of grid points, `None` for `Exact`.
    pub fn points(&self) -> Option<usize> {
        match *self {
            Integration::Exact => None,
            Integration::Midpoint { cells } => Some(cells),
            Integration::Trapezoid { points } | Integration::Samples { points } => Some(points),
        }
    }

    /// The fewest grid points it takes: one cell for the midpoint rule, two points (the ends)
    /// for the others.
    pub fn min_points(&self) -> usize {
        match self {
            Integration::Exact => 0,
            Integration::Midpoint { .. } => 1,
            Integration::Trapezoid { .. } | Integration::Samples { .. } => 2,
        }
    }

    /// What is wrong with its number of points, if it has fewer than [`Self::min_points`].
    pub fn too_few_points(&self) -> Option<String> {
        let (n, min) = (self.points()?, self.min_points());
        (n < min).then(|| format!("{n} points is too few (at least {min})"))
    }

    /// Whether the sum over the grid weighs the two end points by one half (the trapezoid
    /// rule); the midpoint rule and MATLAB's samples weigh every point alike.
    pub fn halves_the_ends(&self) -> bool {
        match self {
            Integration::Trapezoid { .. } => true,
            Integration::Exact | Integration::Midpoint { .. } | Integration::Samples { .. } => {
                false
            }
        }
    }

    /// The grid abscissa `i` on `[lo, hi]`.
    #[inline]
    pub fn abscissa(&self, lo: f64, hi: f64, i: usize) -> f64 {
        match *self {
            Integration::Exact => lo,
            Integration::Midpoint { cells } => lo + (i as f64 + 0.5) * ((hi - lo) / cells as f64),
            Integration::Trapezoid { points } | Integration::Samples { points } => {
                if i + 1 == points {
                    hi
                } else {
                    lo + i as f64 * ((hi - lo) / (points - 1) as f64)
                }
            }
        }
    }
}

/// Makes [`Method`], `Method::ALL`, `Method::names` and `Method::reading` from one table, a line
/// per method, so that a method cannot be half-added.
macro_rules! methods {
    ($($(#[$attr:meta])* $variant:ident: [$($name:literal),+] => $reading:expr,)+) => {
        /// Which number is read off the aggregated set.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
        pub enum Method {
            $($(#[$attr])* $variant,)+
        }

        impl Method {
            /// Every method, in the order of the declaration.
            pub const ALL: [Method; [$(Method::$variant),+].len()] = [$(Method::$variant),+];

            /// How the method reads an output: the one place that sorts the methods, so that
            /// every algorithm matches on the reading.
            pub(crate) fn reading(self) -> Reading {
                match self {
                    $(Method::$variant => $reading,)+
                }
            }

            /// The name the method is written with (YAML, the command line), then the other
            /// names it is read by.
            fn names(self) -> &'static [&'static str] {
                match self {
                    $(Method::$variant => &[$($name),+],)+
                }
            }
        }
    };
}

methods! {
    /// Centre of gravity `integral x mu / integral mu`.
    #[default]
    Centroid: ["centroid", "cog"] => Reading::Set(SetReading::Centroid),
    /// The point that splits the area in two halves.
    Bisector: ["bisector"] => Reading::Set(SetReading::Bisector),
    /// The smallest point where the set is maximal.
    SmallestOfMaximum: ["som", "smallest_of_maximum"]
        => Reading::Set(SetReading::Maxima(Maxima::Smallest)),
    /// The mean of the points where the set is maximal.
    MeanOfMaximum: ["mom", "mean_of_maximum"] => Reading::Set(SetReading::Maxima(Maxima::Mean)),
    /// The largest point where the set is maximal.
    LargestOfMaximum: ["lom", "largest_of_maximum"]
        => Reading::Set(SetReading::Maxima(Maxima::Largest)),
    /// Takagi-Sugeno: `sum(w z) / sum(w)` over the fired consequent terms, `w` a term's
    /// activation (the rules into one term aggregated), `z` its value (a constant, a linear
    /// function of the inputs, a formula, or another shape's degree at `w`).
    WeightedAverage: ["weighted_average", "wtaver"] => Reading::Weighted(Weighting::Average),
    /// Takagi-Sugeno: `sum(w z)`.
    WeightedSum: ["weighted_sum", "wtsum"] => Reading::Weighted(Weighting::Sum),
}

impl Method {
    /// Whether this is a Takagi-Sugeno (weighted) method, which reads no set and needs no grid.
    pub fn is_weighted(self) -> bool {
        matches!(self.reading(), Reading::Weighted(_))
    }

    /// The name the method is written with.
    pub fn name(self) -> &'static str {
        self.names()[0]
    }
}

/// How a [`Method`] reads an output.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Reading {
    /// Mamdani: a number read off the aggregated set.
    Set(SetReading),
    /// Takagi-Sugeno: the fired terms' values weighted by their activations.
    Weighted(Weighting),
}

/// Which number is read off the aggregated set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum SetReading {
    /// The centre of gravity.
    Centroid,
    /// The point that halves the area.
    Bisector,
    /// A point where the set is maximal.
    Maxima(Maxima),
}

/// Which point where the set is maximal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Maxima {
    /// The smallest.
    Smallest,
    /// The mean.
    Mean,
    /// The largest.
    Largest,
}

/// How the Takagi-Sugeno terms' values are weighted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Weighting {
    /// `sum(w z) / sum(w)`.
    Average,
    /// `sum(w z)`.
    Sum,
}

/// A defuzzifier: a [`Method`] and its [`Integration`].
///
/// ```
/// use fuzzy_core::{Defuzzifier, Integration, Method};
/// let d: Defuzzifier = "centroid-midpoint:100".parse().unwrap();
/// assert_eq!(d, Defuzzifier { method: Method::Centroid, integration: Integration::Midpoint { cells: 100 } });
/// assert_eq!(d.to_string(), "centroid-midpoint:100");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Defuzzifier {
    /// What is computed.
    pub method: Method,
    /// How the set is integrated or sampled.
    pub integration: Integration,
}

impl Defuzzifier {
    /// The exact centroid.
    pub const EXACT_CENTROID: Defuzzifier = Defuzzifier {
        method: Method::Centroid,
        integration: Integration::Exact,
    };
}

impl FromStr for Defuzzifier {
    type Err = SyntaxError;

    /// Parses `METHOD[-INTEGRATION[:N]]`; the error's position is where in the trimmed text
    /// the problem starts.
    fn from_str(s: &str) -> Result<Self, SyntaxError> {
        let s = s.trim();
        let (method_s, rest) = match s.find('-') {
            Some(i) => (&s[..i], Some(&s[i + 1..])),
            None => (s, None),
        };
        let lower = method_s.to_ascii_lowercase();
        let Some(method) = Method::ALL
            .into_iter()
            .find(|m| m.names().contains(&lower.as_str()))
        else {
            let known: Vec<String> = Method::ALL.iter().map(|m| m.name().into()).collect();
            return Err(SyntaxError::new(
                0,
                format!(
                    "unknown defuzzifier `{lower}` in `{s}`: expected {} (the set readings with an integration: `-midpoint:N` fuzzylite's, `-trapezoid:N` Octave's, `-samples:N` MATLAB's, e.g. `centroid-midpoint:100`)",
                    alternatives(&known)
                ),
            ));
        };
        let Some(r) = rest else {
            return Ok(Defuzzifier {
                method,
                integration: Integration::Exact,
            });
        };
        let at = method_s.len() + 1;
        if method.is_weighted() {
            return Err(SyntaxError::new(
                at,
                format!(
                    "`{s}`: a weighted defuzzifier integrates nothing, so it takes no integration"
                ),
            ));
        }
        let (kind, n) = match r.find(':') {
            Some(i) => (&r[..i], Some(&r[i + 1..])),
            None => (r, None),
        };
        let n_at = at + kind.len() + 1;
        let n = match n {
            None => None,
            Some(t) => Some(t.trim().parse::<usize>().map_err(|_| {
                SyntaxError::new(
                    n_at,
                    format!("`{t}` in `{s}` is not a whole number of points"),
                )
            })?),
        };
        let given = || {
            n.ok_or_else(|| {
                SyntaxError::new(
                    at,
                    format!("`{s}`: give the number of points, e.g. `{method_s}-{kind}:1000`"),
                )
            })
        };
        let integration = match kind.to_ascii_lowercase().as_str() {
            "exact" if n.is_none() => Integration::Exact,
            "midpoint" => Integration::Midpoint { cells: given()? },
            "trapezoid" => Integration::Trapezoid { points: given()? },
            "samples" => Integration::Samples { points: given()? },
            other => {
                return Err(SyntaxError::new(
                    at,
                    format!(
                        "unknown integration `{other}` in `{s}`: expected exact, midpoint:N, trapezoid:N or samples:N"
                    ),
                ));
            }
        };
        if let Some(message) = integration.too_few_points() {
            return Err(SyntaxError::new(n_at, format!("`{s}`: {message}")));
        }
        Ok(Defuzzifier {
            method,
            integration,
        })
    }
}

impl TryFrom<String> for Defuzzifier {
    type Error = SyntaxError;
    fn try_from(s: String) -> Result<Self, SyntaxError> {
        s.parse()
    }
}

impl From<Defuzzifier> for String {
    fn from(d: Defuzzifier) -> String {
        format!("{d}")
    }
}

impl fmt::Display for Defuzzifier {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let m = self.method.name();
        match self.integration {
            Integration::Exact => write!(f, "{m}"),
            Integration::Midpoint { cells } => write!(f, "{m}-midpoint:{cells}"),
            Integration::Trapezoid { points } => write!(f, "{m}-trapezoid:{points}"),
            Integration::Samples { points } => write!(f, "{m}-samples:{points}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_and_print_round_trip() {
        for s in [
            "centroid",
            "centroid-midpoint:100",
            "centroid-trapezoid:1001",
            "centroid-samples:101",
            "bisector-midpoint:1000",
            "mom",
            "lom-samples:11",
            "som-trapezoid:5",
            "weighted_average",
            "weighted_sum",
        ] {
            let d: Defuzzifier = s.parse().unwrap();
            assert_eq!(d.to_string(), s);
        }
        assert_eq!(
            "centroid-exact".parse::<Defuzzifier>().unwrap(),
            Defuzzifier::EXACT_CENTROID
        );
    }

    /// Every method is read by each of its names and written by the first, and no two share
    /// a name.
    #[test]
    fn every_method_is_named() {
        let mut seen = Vec::new();
        for m in Method::ALL {
            for name in m.names() {
                assert!(!seen.contains(name), "`{name}` names two methods");
                seen.push(*name);
                let d: Defuzzifier = name.parse().unwrap();
                assert_eq!(d.method, m);
                assert_eq!(d.to_string(), m.name());
            }
        }
    }

    #[test]
    fn bad_specs_say_why() {
        assert!(
            "median"
                .parse::<Defuzzifier>()
                .unwrap_err()
                .message
                .contains("unknown defuzzifier")
        );
        assert!(
            "centroid-midpoint"
                .parse::<Defuzzifier>()
                .unwrap_err()
                .message
                .contains("give the number")
        );
        assert!(
            "centroid-trapezoid:1"
                .parse::<Defuzzifier>()
                .unwrap_err()
                .message
                .contains("too few")
        );
        assert!(
            "centroid-simpson:3"
                .parse::<Defuzzifier>()
                .unwrap_err()
                .message
                .contains("unknown integration")
        );
        assert!(
            "centroid-midpoint:x"
                .parse::<Defuzzifier>()
                .unwrap_err()
                .message
                .contains("whole number")
        );
    }

    #[test]
    fn grid_abscissae() {
        let m = Integration::Midpoint { cells: 10 };
        assert_eq!(m.abscissa(0.0, 10.0, 0), 0.5);
        let t = Integration::Trapezoid { points: 11 };
        assert_eq!(t.abscissa(0.0, 10.0, 10), 10.0);
        assert_eq!(t.abscissa(0.0, 10.0, 3), 3.0);
    }
}
