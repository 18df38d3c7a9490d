//! An output variable, compiled: its options and what its defuzzifier reads, a set (Mamdani:
//! the terms as elementary segments when the envelope can be walked exactly, the equal-width
//! walk's tables, the sampled grid) or weighted term values (Takagi-Sugeno).

use super::validate::{param, refuse_consequents};
use crate::aggregate::cells::Cells;
use crate::aggregate::envelope::Implication;
use crate::aggregate::equal_width::EqualWidth;
use crate::aggregate::grid::Grid;
use crate::aggregate::segment::Segments;
use crate::defuzz::weighted::{TermValue, term_value};
use crate::defuzz::{Integration, Reading, SetReading, Weighting};
use crate::error::{Error, Result};
use crate::membership::MembershipFunction;
use crate::norm::{SNorm, TNorm};
use crate::spec::{EngineSpec, Inference, OutputSpec};
use alloc::format;
use alloc::sync::Arc;
use alloc::vec::Vec;

/// The largest grid (points times output terms, over all the engine's outputs) an engine may
/// tabulate: about 200 MB of tables at the most.
pub(super) const MAX_TABLE: usize = 1 << 22;

/// An output variable, compiled.
#[derive(Clone, Debug)]
pub(super) struct Output {
    pub name: Arc<str>,
    pub lo: f64,
    pub hi: f64,
    pub default: Option<f64>,
    pub aggregation: SNorm,
    pub terms: Vec<MembershipFunction>,
    /// Where its terms' cuts start in `Scratch::cuts`.
    pub cut_offset: usize,
    /// Max aggregation: every rule reduces to a cut level per term.
    pub per_term: bool,
    /// The least activation a consequent into it needs (the rule base's firing threshold).
    pub threshold: f64,
    pub lock_previous: bool,
    pub lock_range: bool,
    pub enabled: bool,
    /// How a number is read off it.
    pub reader: Reader,
    /// A weighted output with a formula term, which may read the point's other outputs: a
    /// batch's block reads it at each point in turn (`engine::weighted_columns`).
    pub weighs_a_formula: bool,
}

/// How an output's number is read. (The set reader's tables are inline: an engine has few
/// outputs, built once, and a box would cost a pointer chase in every evaluation.)
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub(super) enum Reader {
    /// Takagi-Sugeno: each term's value, weighted by its activation.
    Weighted {
        weighting: Weighting,
        values: Vec<TermValue>,
    },
    /// Mamdani: a number read off the aggregated set.
    Set(SetReader),
}

/// What a Mamdani output's defuzzifier reads.
#[derive(Clone, Debug)]
pub(super) struct SetReader {
    pub reading: SetReading,
    pub integration: Integration,
    /// How the implication shapes a term, when the envelope can be walked.
    pub implication: Option<Implication>,
    /// The terms as elementary segments, when the envelope can be walked exactly.
    pub segments: Option<Vec<Segments>>,
    /// Gaussian terms of one width under min implication: the linear-time walk.
    pub equal_width: Option<EqualWidth>,
    /// The cuts stay logs until the walk needs one (all-Gaussian pair rules into an
    /// equal-width output whose centroid is walked): `Scratch::cuts` is not written. Set by
    /// the plan.
    pub lazy_cuts: bool,
    /// The terms sampled on the integration grid.
    pub grid: Option<Grid>,
    /// A centroid on a grid under max aggregation and min or product implication, which no
    /// equal-width walk reads, where summing it cell by cell costs less than walking the
    /// envelope (or the envelope cannot be walked): `aggregate::cells`.
    pub cells: Option<Cells>,
}

impl Output {
    /// Output `v` (at `path` in the specification), its cuts from `cut_offset` on.
    /// `extra` are terms the engine adds after the output's own (hedged consequents under
    /// MATLAB's and Octave's semantics).
    pub fn new(
        path: &str,
        v: &OutputSpec,
        spec: &EngineSpec,
        cut_offset: usize,
        extra: &[MembershipFunction],
    ) -> Result<Output> {
        let terms: Vec<MembershipFunction> = v
            .terms
            .iter()
            .map(|t| t.function.clone())
            .chain(extra.iter().cloned())
            .collect();
        let aggregation = spec.semantics.aggregation_of(v);
        let per_term = aggregation == SNorm::Maximum;
        let reader = match v.defuzzifier.method.reading() {
            Reading::Weighted(weighting) => {
                let values = v
                    .terms
                    .iter()
                    .enumerate()
                    .map(|(k, t)| {
                        term_value(
                            &format!("{path}.terms[{k}] ({})", t.name),
                            &t.function,
                            spec,
                            v.inference,
                        )
                    })
                    .collect::<Result<Vec<TermValue>>>()?;
                let inverses = values
                    .iter()
                    .filter(|t| matches!(t, TermValue::Inverse(_)))
                    .count();
                if v.inference == Inference::Automatic && inverses > 0 && inverses < values.len() {
                    return Err(Error::Parameter {
                        path: path.into(),
                        message: "mixes Takagi-Sugeno and monotonic (Tsukamoto) terms: fuzzylite 7 cannot infer its type; say `inference: takagi_sugeno` or `tsukamoto`".into(),
                    });
                }
                Reader::Weighted { weighting, values }
            }
            Reading::Set(reading) => {
                refuse_consequents(
                    path,
                    &v.terms,
                    "use `defuzzifier: weighted_average` (or weighted_sum)",
                )?;
                Reader::Set(SetReader::new(
                    path,
                    v,
                    reading,
                    &terms,
                    per_term,
                    (spec.rules.implication, spec.semantics.tolerance()),
                )?)
            }
        };
        let weighs_a_formula = match &reader {
            Reader::Weighted { values, .. } => values
                .iter()
                .any(|v| matches!(v, TermValue::Function { .. })),
            Reader::Set(_) => false,
        };
        Ok(Output {
            name: Arc::from(v.name.as_str()),
            lo: v.range[0],
            hi: v.range[1],
            default: spec.no_rule_value(v),
            aggregation,
            terms,
            cut_offset,
            per_term,
            threshold: spec.rules.firing_threshold,
            lock_previous: v.lock_previous,
            lock_range: v.lock_range,
            enabled: v.enabled,
            reader,
            weighs_a_formula,
        })
    }

    /// The most work columns a formula term of it needs to be read over a block
    /// (`Expression::work_columns`), 0 without one.
    pub fn formula_work(&self) -> usize {
        match &self.reader {
            Reader::Weighted { values, .. } => values
                .iter()
                .map(TermValue::work_columns)
                .max()
                .unwrap_or(0),
            Reader::Set(_) => 0,
        }
    }

    /// The set reader, for a Mamdani output.
    pub fn set_reader(&self) -> Option<&SetReader> {
        match &self.reader {
            Reader::Set(r) => Some(r),
            Reader::Weighted { .. } => None,
        }
    }
}

impl SetReader {
    /// The tables `reading` needs on output `v`'s `terms`.
    fn new(
        path: &str,
        v: &OutputSpec,
        reading: SetReading,
        terms: &[MembershipFunction],
        per_term: bool,
        (implication, tolerance): (TNorm, f64),
    ) -> Result<SetReader> {
        let walk = Implication::of(implication).filter(|_| per_term);
        let mut segments = None;
        if walk.is_some() {
            let mut segs = Vec::with_capacity(terms.len());
            let (mut any_gauss, mut any_linear, mut all) = (false, false, true);
            for t in terms {
                let mut s = Segments::default();
                if !t.segments(&mut s) {
                    all = false;
                    break;
                }
                let (g, l) = s.families();
                any_gauss |= g;
                any_linear |= l;
                segs.push(s);
            }
            if all && !(any_gauss && any_linear) {
                segments = Some(segs);
            }
        }
        let d = v.defuzzifier;
        if reading != SetReading::Centroid
            && d.integration == Integration::Exact
            && segments.is_none()
        {
            return Err(param(
                format!("{path}.defuzzifier"),
                format!(
                    "`{d}` needs a grid for these terms and operators (exact form only for Gaussian or piecewise-linear terms with max aggregation and min/product implication): use e.g. `{d}-midpoint:1000`"
                ),
            ));
        }
        if let Some(message) = d.integration.too_few_points() {
            return Err(param(
                format!("{path}.defuzzifier"),
                format!("`{d}`: {message}"),
            ));
        }
        let grid = match d.integration.points() {
            None => None,
            Some(n) => {
                if n.saturating_mul(terms.len()) > MAX_TABLE {
                    return Err(param(
                        format!("{path}.defuzzifier"),
                        format!(
                            "{n} points x {} terms is more than an engine tabulates ({MAX_TABLE} points x terms over all outputs)",
                            terms.len()
                        ),
                    ));
                }
                Some(Grid::new(
                    d.integration,
                    v.range[0],
                    v.range[1],
                    n,
                    terms,
                    tolerance,
                ))
            }
        };
        let equal_width = if segments.is_some() && walk == Some(Implication::Clip) {
            terms
                .iter()
                .map(MembershipFunction::as_gaussian)
                .collect::<Option<Vec<(f64, f64)>>>()
                .and_then(|g| EqualWidth::new(&g, v.range[0], v.range[1]))
        } else {
            None
        };
        let cells = match (reading, d.integration, &grid) {
            (
                SetReading::Centroid,
                Integration::Midpoint { .. }
                | Integration::Trapezoid { .. }
                | Integration::Samples { .. },
                Some(g),
            ) if per_term && equal_width.is_none() => {
                let walked = segments
                    .as_ref()
                    .map(|s| s.iter().map(|t| t.len).sum::<usize>());
                Cells::new(g, terms.len(), implication, walked)
            }
            _ => None,
        };
        Ok(SetReader {
            reading,
            integration: d.integration,
            implication: walk,
            segments,
            equal_width,
            lazy_cuts: false,
            grid,
            cells,
        })
    }
}
