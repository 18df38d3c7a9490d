//! MATLAB's and Octave's `.fis`: [`parse`] a fuzzy inference system into an [`EngineSpec`],
//! [`write()`] one back.
//!
//! Read: `[System]`, `[Input N]`, `[Output N]`, `[Rules]`, version 2.0 and older files, and
//! Octave's dialect (`#` and `%` comments, spaces around `=`, hedges as the fractional part of a
//! rule index: `.05` somewhat, `.2` very, `.4` very very). Membership functions: trimf, trapmf,
//! gaussmf, gauss2mf, gbellmf, sigmf, dsigmf, psigmf, smf, zmf, pimf, and Sugeno's constant and
//! linear. Rules in index form, `1 2, 3 (1) : 1`, with 0 for "don't care", a negative index for
//! NOT, and 1/2 for AND/OR. Mamdani and Sugeno systems with every method name the two toolboxes
//! write.
//!
//! What `.fis` leaves to the tool, a reader must decide; this one follows MATLAB: the centroid and
//! the other integral defuzzifiers sample `linspace(lo, hi, 101)` (`centroid-samples:101`; Octave
//! integrates by the trapezoid rule instead: evaluate with `centroid-trapezoid:101` to match it),
//! and an output with no rule fired is the middle of its range. `dsigmf` is read as
//! `|sig1 - sig2|` (fuzzylite's `SigmoidDifference`), which is MATLAB's `sig1 - sig2` wherever
//! that is not negative, as in every usual use.
//!
//! Written with errors for what `.fis` cannot say: shapes it lacks (ramp, concave, cosine,
//! spike, discrete, formulas), rules that are not a flat `and` or `or` of one proposition per
//! input (parentheses, an input named twice, outputs in conditions, hedges other than very and
//! somewhat), activation methods other than `general`, an aggregation or operator it has no
//! name for. [`notes`] lists what it says differently (the integration, the firing threshold,
//! clamped inputs, defaults, lock-previous).

mod read;
mod write;

pub use read::parse;
pub use write::{notes, write};

use super::ShapeName;
use crate::defuzz::Method;
use crate::error::Result;
use crate::norm::{SNorm, TNorm};
use crate::spec::EngineSpec;

/// MATLAB's number of points for the integral defuzzifiers.
pub const MATLAB_POINTS: usize = crate::spec::TOOLBOX_POINTS;

/// The largest document accepted.
pub const MAX_BYTES: usize = super::yaml::MAX_BYTES;

/// The most variables, terms per variable and rules a `.fis` may declare (bounds memory).
pub(super) const MAX_COUNT: usize = 100_000;

/// MATLAB's and Octave's names of a t-norm: the one written, then the others read.
pub(super) fn tnorm_names(t: TNorm) -> &'static [&'static str] {
    match t {
        TNorm::Minimum => &["min", "minimum"],
        TNorm::Product => &["prod", "product", "algebraic_product"],
        TNorm::BoundedDifference => &["bounded_difference"],
        TNorm::DrasticProduct => &["drastic_product"],
        TNorm::EinsteinProduct => &["einstein_product"],
        TNorm::HamacherProduct => &["hamacher_product"],
        TNorm::NilpotentMinimum => &["nilpotent_minimum"],
    }
}

/// MATLAB's and Octave's names of an s-norm: the one written, then the others read.
pub(super) fn snorm_names(s: SNorm) -> &'static [&'static str] {
    match s {
        SNorm::Maximum => &["max", "maximum"],
        SNorm::ProbabilisticSum => &["probor", "algebraic_sum"],
        SNorm::Sum => &["sum"],
        SNorm::BoundedSum => &["bounded_sum"],
        SNorm::DrasticSum => &["drastic_sum"],
        SNorm::EinsteinSum => &["einstein_sum"],
        SNorm::HamacherSum => &["hamacher_sum"],
        SNorm::NilpotentMaximum => &["nilpotent_maximum"],
    }
}

/// MATLAB's name of a defuzzification method.
pub(super) fn method_name(m: Method) -> &'static str {
    match m {
        Method::Centroid => "centroid",
        Method::Bisector => "bisector",
        Method::MeanOfMaximum => "mom",
        Method::SmallestOfMaximum => "som",
        Method::LargestOfMaximum => "lom",
        Method::WeightedAverage => "wtaver",
        Method::WeightedSum => "wtsum",
    }
}

pub(super) fn tnorm(name: &str) -> Option<TNorm> {
    TNorm::ALL
        .into_iter()
        .find(|t| tnorm_names(*t).contains(&name))
}

pub(super) fn snorm(name: &str) -> Option<SNorm> {
    SNorm::ALL
        .into_iter()
        .find(|t| snorm_names(*t).contains(&name))
}

pub(super) fn tnorm_name(t: TNorm) -> &'static str {
    tnorm_names(t)[0]
}

pub(super) fn snorm_name(s: SNorm) -> &'static str {
    snorm_names(s)[0]
}

/// MATLAB's names and parameter orders of the shapes (`gaussmf [sigma c]`, `gauss2mf
/// [sig1 c1 sig2 c2]`; the rest in our field order).
pub(super) const SHAPES: &[ShapeName] = &[
    ("trimf", "triangle", &[0, 1, 2]),
    ("trapmf", "trapezoid", &[0, 1, 2, 3]),
    ("gaussmf", "gaussian", &[1, 0]),
    ("gauss2mf", "gaussian2", &[1, 0, 3, 2]),
    ("gbellmf", "bell", &[0, 1, 2]),
    ("sigmf", "sigmoid", &[0, 1]),
    ("dsigmf", "diff_sigmoid", &[0, 1, 2, 3]),
    ("psigmf", "prod_sigmoid", &[0, 1, 2, 3]),
    ("smf", "s_shape", &[0, 1]),
    ("zmf", "z_shape", &[0, 1]),
    ("pimf", "pi_shape", &[0, 1, 2, 3]),
    ("constant", "constant", &[0]),
];

/// The shapes fuzzylite's `.fis` dialect adds (its FisExporter's names, its parameter order):
/// read always, written for an engine with fuzzylite's semantics (MATLAB has none of them).
pub(super) const FUZZYLITE_SHAPES: &[ShapeName] = &[
    ("rampmf", "ramp", &[0, 1]),
    ("concavemf", "concave", &[0, 1]),
    ("cosinemf", "cosine", &[0, 1]),
    ("spikemf", "spike", &[0, 1]),
    ("rectmf", "rectangle", &[0, 1]),
];

/// The shapes without a row in [`SHAPES`]: written by their own code (`mf_text`: rectangle as
/// a trapmf, linear, and in fuzzylite's dialect discretemf and function), or with no `.fis`
/// form at all (writing one is an error that names it).
#[cfg(test)]
const WRITTEN_OTHERWISE: &[&str] = &["rectangle", "linear", "discrete", "function"];
#[cfg(test)]
const NO_FORM: &[&str] = &["scaled", "hedged"];

/// Reads a `.fis` system from a file.
pub fn read_file(path: impl AsRef<std::path::Path>) -> Result<EngineSpec> {
    parse(&crate::io::read_text(path.as_ref(), MAX_BYTES)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::membership::MembershipFunction as M;

    /// Every shape has a `.fis` name, its own code, or is known to have no `.fis` form: a new
    /// shape fails here until it is one of the three.
    #[test]
    fn every_shape_has_a_fis_decision() {
        for kind in M::KINDS {
            let places = [
                SHAPES.iter().chain(FUZZYLITE_SHAPES).any(|s| s.1 == *kind) && *kind != "rectangle",
                WRITTEN_OTHERWISE.contains(kind),
                NO_FORM.contains(kind),
            ];
            assert_eq!(
                places.iter().filter(|p| **p).count(),
                1,
                "`{kind}`: give it a row in fis::SHAPES, or list it in WRITTEN_OTHERWISE or NO_FORM"
            );
        }
    }

    /// Every norm and method is read back by the name it is written with.
    #[test]
    fn names_round_trip() {
        for t in TNorm::ALL {
            assert_eq!(tnorm(tnorm_name(t)), Some(t));
        }
        for s in SNorm::ALL {
            assert_eq!(snorm(snorm_name(s)), Some(s));
        }
        for m in Method::ALL {
            assert!(
                Method::ALL
                    .iter()
                    .filter(|n| method_name(**n) == method_name(m))
                    .count()
                    == 1
            );
        }
    }
}
