//! The fuzzylite language (`.fll`): [`parse`] an engine into an [`EngineSpec`], [`write()`] one
//! back.
//!
//! Read: `Engine`, `InputVariable` and `OutputVariable` with every option (`enabled`, `range`,
//! `lock-range`, `aggregation`, `defuzzifier` with its resolution or Takagi-Sugeno type,
//! `default`, `lock-previous`, `description`), every term type of fuzzylite but `Binary`, and
//! `RuleBlock`s with `conjunction`, `disjunction`, `implication`, `activation` and text rules
//! with hedges and weights. An engine read from `.fll` fires a rule only above 1e-6, as
//! fuzzylite does (`firing_threshold`), and a defuzzifier without resolution takes fuzzylite's
//! default, 100.
//!
//! Not expressible, and so an error rather than a silent change: disabled rule blocks,
//! `Binary` terms, Tsukamoto defuzzification, several rule blocks with different
//! operators. (`NormalizedSum` is read as `BoundedSum`, which it equals in fuzzylite 6 and 7.)
//! Written: an exact, trapezoid or sampled integration (fuzzylite
//! integrates only by the midpoint rule). Written with a change of meaning, and so documented
//! here: an output without a default is written with `default: nan` (fuzzylite has no "error
//! when nothing fires"), and the firing threshold is fuzzylite's own whatever the engine's.

mod read;
mod write;

pub use read::parse;
pub(super) use read::term;
pub(super) use write::term_body;
pub use write::write;

use super::ShapeName;
use crate::defuzz::Method;
use crate::error::Result;
use crate::norm::{SNorm, TNorm};
use crate::spec::EngineSpec;
use alloc::format;
use alloc::string::String;
use alloc::vec::Vec;

/// fuzzylite's names and parameter orders of the shapes.
pub(super) const SHAPES: &[ShapeName] = &[
    ("Triangle", "triangle", &[0, 1, 2]),
    ("Trapezoid", "trapezoid", &[0, 1, 2, 3]),
    ("Rectangle", "rectangle", &[0, 1]),
    ("Gaussian", "gaussian", &[0, 1]),
    ("GaussianProduct", "gaussian2", &[0, 1, 2, 3]),
    // Bell center width slope; Sigmoid inflection slope; Sigmoid* left rising falling right.
    ("Bell", "bell", &[1, 2, 0]),
    ("Sigmoid", "sigmoid", &[1, 0]),
    ("SigmoidDifference", "diff_sigmoid", &[1, 0, 2, 3]),
    ("SigmoidProduct", "prod_sigmoid", &[1, 0, 2, 3]),
    ("SShape", "s_shape", &[0, 1]),
    ("ZShape", "z_shape", &[0, 1]),
    ("PiShape", "pi_shape", &[0, 1, 2, 3]),
    ("Ramp", "ramp", &[0, 1]),
    ("Concave", "concave", &[0, 1]),
    ("Cosine", "cosine", &[0, 1]),
    ("Spike", "spike", &[0, 1]),
    ("Constant", "constant", &[0]),
];

/// The shapes without a row in [`SHAPES`], which `term` and `term_body` read and write by
/// their own code (a list of points or coefficients, a formula, a height).
#[cfg(test)]
pub(super) const WRITTEN_OTHERWISE: &[&str] =
    &["discrete", "linear", "function", "scaled", "hedged"];

/// fuzzylite's resolution when a `.fll` names an integral defuzzifier without one.
pub const DEFAULT_RESOLUTION: usize = crate::spec::FUZZYLITE_RESOLUTION;

/// The largest document accepted.
pub const MAX_BYTES: usize = super::yaml::MAX_BYTES;

/// fuzzylite's names of a t-norm: the one it writes, then any other it reads.
pub(super) fn tnorm_names(t: TNorm) -> &'static [&'static str] {
    match t {
        TNorm::Minimum => &["Minimum"],
        TNorm::Product => &["AlgebraicProduct"],
        TNorm::BoundedDifference => &["BoundedDifference"],
        TNorm::DrasticProduct => &["DrasticProduct"],
        TNorm::EinsteinProduct => &["EinsteinProduct"],
        TNorm::HamacherProduct => &["HamacherProduct"],
        TNorm::NilpotentMinimum => &["NilpotentMinimum"],
    }
}

/// fuzzylite's names of an s-norm: the one it writes, then any other it reads.
pub(super) fn snorm_names(s: SNorm) -> &'static [&'static str] {
    match s {
        SNorm::Maximum => &["Maximum"],
        SNorm::ProbabilisticSum => &["AlgebraicSum"],
        // fuzzylite 6 and 7 compute NormalizedSum as (a + b) / max(1, a + b): BoundedSum.
        SNorm::BoundedSum => &["BoundedSum", "NormalizedSum"],
        SNorm::DrasticSum => &["DrasticSum"],
        SNorm::EinsteinSum => &["EinsteinSum"],
        SNorm::HamacherSum => &["HamacherSum"],
        SNorm::NilpotentMaximum => &["NilpotentMaximum"],
        SNorm::Sum => &["UnboundedSum"],
    }
}

/// A norm by its fuzzylite name: `Some(None)` for none (`none` or empty), `None` if unknown.
pub(super) fn norm<N: Copy>(
    all: &[N],
    names: fn(N) -> &'static [&'static str],
    name: &str,
) -> Option<Option<N>> {
    if name == "none" || name.is_empty() {
        return Some(None);
    }
    all.iter()
        .copied()
        .find(|n| names(*n).contains(&name))
        .map(Some)
}

pub(super) fn tnorm(name: &str) -> Option<Option<TNorm>> {
    norm(&TNorm::ALL, tnorm_names, name)
}

pub(super) fn snorm(name: &str) -> Option<Option<SNorm>> {
    norm(&SNorm::ALL, snorm_names, name)
}

/// Whether fuzzylite keeps `name` as it is: letters, digits, `_` and `.` (its `Op::validName`
/// drops every other character from the names it reads).
pub(crate) fn fuzzylite_name(name: &str) -> bool {
    !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '.')
}

/// fuzzylite's name of a t-norm.
pub(super) fn tnorm_name(t: TNorm) -> &'static str {
    tnorm_names(t)[0]
}

/// fuzzylite's name of an s-norm.
pub(super) fn snorm_name(s: SNorm) -> &'static str {
    snorm_names(s)[0]
}

/// fuzzylite's name of a defuzzifier.
pub(super) fn method_name(m: Method) -> &'static str {
    match m {
        Method::Centroid => "Centroid",
        Method::Bisector => "Bisector",
        Method::SmallestOfMaximum => "SmallestOfMaximum",
        Method::MeanOfMaximum => "MeanOfMaximum",
        Method::LargestOfMaximum => "LargestOfMaximum",
        Method::WeightedAverage => "WeightedAverage",
        Method::WeightedSum => "WeightedSum",
    }
}

/// A number as fuzzylite reads it back exactly: shortest round-trip digits, `nan`, `inf`.
pub(crate) fn num(x: f64) -> String {
    if x.is_nan() {
        "nan".into()
    } else if x.is_infinite() {
        if x > 0.0 { "inf".into() } else { "-inf".into() }
    } else {
        format!("{x}")
    }
}

/// Reads a `.fll` engine from a file.
pub fn read_file(path: impl AsRef<std::path::Path>) -> Result<EngineSpec> {
    parse(&crate::io::read_text(path.as_ref(), MAX_BYTES)?)
}

/// What writing `spec` as `.fll` says differently from the engine (each a sentence).
pub fn notes(spec: &EngineSpec) -> Vec<String> {
    let mut n = Vec::new();
    if spec.rules.firing_threshold != crate::spec::FUZZYLITE_THRESHOLD {
        n.push(format!(
            "the firing threshold {} is not written: fuzzylite fires a rule only above 1e-6",
            spec.rules.firing_threshold
        ));
    }
    for o in &spec.outputs {
        if o.default.is_none() {
            n.push(format!(
                "output `{}` has no default (an error when no rule fires): written as `default: nan`",
                o.name
            ));
        }
    }
    n
}

#[cfg(test)]
mod tests {
    use super::read::defuzzifier;
    use super::*;
    use crate::membership::MembershipFunction as M;

    /// Every shape has a fuzzylite name, or its own code: a new shape fails here until it
    /// has one of the two.
    #[test]
    fn every_shape_has_a_fll_form() {
        for kind in M::KINDS {
            let named = SHAPES.iter().any(|s| s.1 == *kind);
            assert!(
                named != WRITTEN_OTHERWISE.contains(kind),
                "`{kind}`: give it a row in fll::SHAPES or list it in WRITTEN_OTHERWISE"
            );
        }
    }

    /// Every norm and defuzzifier is read back by the name it is written with.
    #[test]
    fn names_round_trip() {
        for t in TNorm::ALL {
            assert_eq!(tnorm(tnorm_name(t)), Some(Some(t)));
        }
        for s in SNorm::ALL {
            assert_eq!(snorm(snorm_name(s)), Some(Some(s)));
        }
        for m in Method::ALL {
            let (d, _) = defuzzifier(method_name(m), 1, 1).unwrap().unwrap();
            assert_eq!(d.method, m);
        }
    }
}
