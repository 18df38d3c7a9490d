//! FCL, the Fuzzy Control Language of IEC 61131-7: [`parse`] a function block into an
//! [`EngineSpec`], [`write()`] one back.
//!
//! Read in two dialects, told apart by the file itself (`read::Dialect::of`):
//! - **fuzzylite's** (what its `FclExporter` writes, read as its `FclImporter` reads it):
//!   `//`, `#` and leading-`%` comments; `TERM name := Class parameters;` with fuzzylite's class
//!   names and parameter orders (those of `.fll`; one more number is the height), a bare number
//!   for a constant, `(x, y) (x, y)` points for a discrete term; `RANGE := (a .. b)`;
//!   `METHOD : COG | COA | LM | RM | MM | COGS | COGSS` (or fuzzylite's class names), integrals
//!   on 100 cells; `ACCU`, `AND`, `OR`, `ACT` with `MIN PROD BDIF DPROD EPROD HPROD NMIN` and
//!   `MAX ASUM BSUM NSUM DSUM ESUM HSUM NMAX` (or class names); `DEFAULT := v [| NC]`;
//!   `LOCK : PREVIOUS | RANGE`; `ENABLED : TRUE | FALSE`; `RULE n : if ... then ... with w`.
//! - **jFuzzyLogic's**: also `(* *)` and `/* */` comments, keywords in any case,
//!   `TRIAN TRAPE GAUSS GAUSS2 GBELL SIGM DSIGM COSINE` terms with jFuzzyLogic's parameters,
//!   `ACCU` in the rule block (it applies to every output that has none), the `OR` that is the
//!   De Morgan partner of the `AND` when only one is given, `ACT : MIN` by default, a comma
//!   between consequents, `RANGE` in `VAR_INPUT` or estimated, where a variable has none, from
//!   its terms as jFuzzyLogic estimates universes.
//!
//! Names are kept as written (fuzzylite strips them to letters, digits, `_` and `.`). A rule
//! that does not parse, a missing `METHOD`, or an operator a rule needs and the file does not
//! give, is an error (fuzzylite keeps such a rule and never fires it, or stops at evaluation).
//! An engine read from FCL has fuzzylite's semantics.
//!
//! Written in fuzzylite's dialect, with an error for what FCL cannot say (a resolution other
//! than 100, formulas of rules it cannot hold, shapes without a class, names that are not
//! words), and [`notes`] for what it leaves to the reader.

mod read;
mod write;

pub use read::parse;
pub use write::{notes, write};

use crate::defuzz::Method;
use crate::error::Result;
use crate::norm::{SNorm, TNorm};
use crate::spec::EngineSpec;

/// The largest document accepted.
pub const MAX_BYTES: usize = super::yaml::MAX_BYTES;

/// FCL's name of a t-norm (`AND`, `ACT`), then jFuzzyLogic's other names for it.
pub(super) fn tnorm_names(t: TNorm) -> &'static [&'static str] {
    match t {
        TNorm::Minimum => &["MIN"],
        TNorm::Product => &["PROD"],
        TNorm::BoundedDifference => &["BDIF"],
        TNorm::DrasticProduct => &["DPROD", "DMIN"],
        TNorm::EinsteinProduct => &["EPROD", "EINSTEIN"],
        TNorm::HamacherProduct => &["HPROD", "HAMACHER"],
        TNorm::NilpotentMinimum => &["NMIN", "NIPMIN"],
    }
}

/// FCL's name of an s-norm (`OR`, `ACCU`), then the other names read (fuzzylite writes the
/// unbounded sum by its class name).
pub(super) fn snorm_names(s: SNorm) -> &'static [&'static str] {
    match s {
        SNorm::Maximum => &["MAX"],
        SNorm::ProbabilisticSum => &["ASUM", "PROBOR"],
        // fuzzylite's NormalizedSum, (a + b) / max(1, a + b), is the bounded sum.
        SNorm::BoundedSum => &["BSUM", "NSUM"],
        SNorm::DrasticSum => &["DSUM", "DMAX"],
        SNorm::EinsteinSum => &["ESUM", "EINSTEIN"],
        SNorm::HamacherSum => &["HSUM", "HAMACHER"],
        SNorm::NilpotentMaximum => &["NMAX", "NIPMAX"],
        SNorm::Sum => &["UnboundedSum", "SUM"],
    }
}

/// FCL's name of a defuzzification method.
pub(super) fn method_name(m: Method) -> &'static str {
    match m {
        Method::Centroid => "COG",
        Method::Bisector => "COA",
        Method::SmallestOfMaximum => "LM",
        Method::LargestOfMaximum => "RM",
        Method::MeanOfMaximum => "MM",
        Method::WeightedAverage => "COGS",
        Method::WeightedSum => "COGSS",
    }
}

/// The De Morgan partner of a conjunction, as jFuzzyLogic takes it for a missing `OR`.
pub(super) fn partner(t: TNorm) -> SNorm {
    match t {
        TNorm::Minimum => SNorm::Maximum,
        TNorm::Product => SNorm::ProbabilisticSum,
        TNorm::BoundedDifference => SNorm::BoundedSum,
        TNorm::DrasticProduct => SNorm::DrasticSum,
        TNorm::NilpotentMinimum => SNorm::NilpotentMaximum,
        TNorm::HamacherProduct => SNorm::HamacherSum,
        TNorm::EinsteinProduct => SNorm::EinsteinSum,
    }
}

/// Reads an FCL function block from a file.
pub fn read_file(path: impl AsRef<std::path::Path>) -> Result<EngineSpec> {
    parse(&crate::io::read_text(path.as_ref(), MAX_BYTES)?)
}

#[cfg(test)]
mod tests;
