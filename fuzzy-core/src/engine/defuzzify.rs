//! The last step of an evaluation: each output's number, read off its aggregated set or
//! weighted from its terms, then the output's options (default, lock-previous, lock-range).
//!
//! A set is read the fastest way its shapes allow: by the equal-width walk (Gaussians of one
//! width), by the general envelope walk (Gaussian or piecewise-linear terms), and otherwise by
//! quadrature (exact) or by summing the tabulated grid (grid integrations).

use super::output::{Output, Reader, SetReader};
use super::{Engine, Scratch};
use crate::aggregate::cells::lane_sums;
use crate::aggregate::envelope::{Envelope, MomentSum, Piece, PieceSink};
use crate::aggregate::equal_width::{LOG_TINY, Levels};
use crate::aggregate::grid::GridSum;
use crate::aggregate::{Activated, AggregatedSet};
use crate::defuzz::weighted::TermValue;
use crate::defuzz::{Integration, Maxima, SetReading, Weighting, maxima, weighted};
use crate::error::{Error, Result};
use crate::math::{fmax, fmin};
use alloc::vec::Vec;

/// Samples per output range with which the quadrature looks for changes of formula.
pub(super) const SAMPLES: usize = 64;

impl Engine {
    /// Writes every output's value (and remembers it in the scratch for formulas and
    /// lock-previous).
    #[inline]
    pub(super) fn defuzzify(&self, outputs: &mut [f64], s: &mut Scratch) -> Result<()> {
        self.defuzzify_from(outputs, s, |o, s| self.fired(o, s), |o, s| self.read(o, s))
    }

    /// `defuzzify` with each output's reading from `read` (`None` when no rule fired or the
    /// set has no value) and, under fuzzylite 6.0, whether a rule fired into it from `fired`:
    /// the options (default, lock-previous, lock-range) and what the scratch remembers are the
    /// same whatever reads the numbers (one point's scratch, or a block's columns).
    #[inline(always)]
    pub(super) fn defuzzify_from(
        &self,
        outputs: &mut [f64],
        s: &mut Scratch,
        fired: impl Fn(usize, &Scratch) -> bool,
        mut read: impl FnMut(usize, &mut Scratch) -> Option<f64>,
    ) -> Result<()> {
        for (o, y) in outputs.iter_mut().enumerate() {
            *y = self.output_value(o, s, |s| fired(o, s), |s| read(o, s))?;
        }
        Ok(())
    }

    /// Output `o`'s value at one point, from its reading (`read`) and, under fuzzylite 6.0,
    /// whether a rule fired into it (`fired`), by its options (default, lock-previous,
    /// lock-range), and remembered in the scratch: what `defuzzify_from` does for each output
    /// in turn, and a block read output by output for each point in turn
    /// (`engine::weighted_columns`). The error names the output that has no value.
    #[inline(always)]
    pub(super) fn output_value(
        &self,
        o: usize,
        s: &mut Scratch,
        fired: impl FnOnce(&Scratch) -> bool,
        read: impl FnOnce(&mut Scratch) -> Option<f64>,
    ) -> Result<f64> {
        let out = &self.outputs[o];
        if !out.enabled {
            s.values[o] = f64::NAN;
            return Ok(f64::NAN);
        }
        if self.fuzzylite6 {
            let reading = if fired(s) {
                Some(read(s).unwrap_or(f64::NAN))
            } else {
                None
            };
            return Ok(self.fuzzylite6_value(o, reading, s));
        }
        let reading = read(s);
        if self.fuzzylite {
            return Ok(self.fuzzylite_value(o, reading, s));
        }
        let mut v = match reading {
            Some(v) => v,
            None => {
                let prev = s.previous[o];
                if out.lock_previous && !prev.is_nan() {
                    prev
                } else {
                    match out.default {
                        Some(d) => d,
                        None => {
                            return Err(Error::NoRuleFired {
                                variable: out.name.clone(),
                            });
                        }
                    }
                }
            }
        };
        if out.lock_range && !v.is_nan() {
            v = fmin(fmax(v, out.lo), out.hi);
        }
        s.values[o] = v;
        if v.is_finite() {
            s.previous[o] = v;
        }
        Ok(v)
    }

    /// Output `o`'s value as fuzzylite 7's `OutputVariable::defuzzify` makes it from its
    /// `reading`: the defuzzifier's number (NaN for an empty set; the maxima of an empty set
    /// read off a flat zero); if NaN, the previous value with lock-previous, which is the value
    /// *before* the last one, as fuzzylite 7 keeps it; if still NaN, the default; bounded with
    /// lock-range.
    fn fuzzylite_value(&self, o: usize, reading: Option<f64>, s: &mut Scratch) -> f64 {
        let out = &self.outputs[o];
        let mut v = match reading {
            Some(v) => v,
            None => self.empty_maxima(o).unwrap_or(f64::NAN),
        };
        if out.lock_previous && v.is_nan() {
            v = s.previous[o];
        }
        if v.is_nan() {
            v = out.default.unwrap_or(f64::NAN);
        }
        s.previous[o] = s.values[o];
        if out.lock_range && !v.is_nan() {
            v = fmin(fmax(v, out.lo), out.hi);
        }
        s.values[o] = v;
        v
    }

    /// Output `o`'s value as fuzzylite 6.0's `OutputVariable::defuzzify` makes it from its
    /// `reading` (`None` when no rule fired into it, the defuzzifier's number or NaN when one
    /// did): if none fired, the previous finite value with lock-previous, else the default;
    /// else the defuzzifier's number, NaN kept; bounded with lock-range.
    fn fuzzylite6_value(&self, o: usize, reading: Option<f64>, s: &mut Scratch) -> f64 {
        let out = &self.outputs[o];
        if s.values[o].is_finite() {
            s.previous[o] = s.values[o];
        }
        let mut v = match reading {
            Some(v) => v,
            None if out.lock_previous && !s.previous[o].is_nan() => s.previous[o],
            None => out.default.unwrap_or(f64::NAN),
        };
        if out.lock_range && !v.is_nan() {
            v = fmin(fmax(v, out.lo), out.hi);
        }
        s.values[o] = v;
        v
    }

    /// Whether any rule fired into output `o` (fuzzylite's non-empty fuzzy output).
    pub(super) fn fired(&self, o: usize, s: &Scratch) -> bool {
        let out = &self.outputs[o];
        let cut_range = out.cut_offset..out.cut_offset + out.terms.len();
        if let Reader::Set(r) = &out.reader {
            if r.lazy_cuts && self.plan.log_cuts {
                return s.lcuts[cut_range].iter().any(|&lc| lc >= LOG_TINY);
            }
        }
        if !out.per_term && s.acts.iter().any(|&(p, ..)| p as usize == o) {
            return true;
        }
        s.cuts[cut_range].iter().any(|&c| c > 0.0)
    }

    /// What fuzzylite 7's maxima read off an empty set on their grid: every point is a
    /// maximum (of 0), so the smallest is the first midpoint, the largest the last and the
    /// mean their mean. `None` for the other readings.
    fn empty_maxima(&self, o: usize) -> Option<f64> {
        let Reader::Set(r) = &self.outputs[o].reader else {
            return None;
        };
        let (SetReading::Maxima(which), Some(g)) = (r.reading, r.grid.as_ref()) else {
            return None;
        };
        let xs = &g.xs[..g.n];
        Some(match which {
            Maxima::Smallest => *xs.first()?,
            Maxima::Largest => *xs.last()?,
            Maxima::Mean => xs.iter().sum::<f64>() / xs.len() as f64,
        })
    }

    /// A weighted output's reading as `read` gives it: outside fuzzylite's semantics an
    /// infinite sum reads as no value (to the default, or an error).
    #[inline]
    pub(super) fn weighted_reading(&self, v: Option<f64>) -> Option<f64> {
        if self.fuzzylite6 {
            v
        } else {
            v.filter(|v| self.fuzzylite || !v.is_infinite())
        }
    }

    /// A weighted output's reading: under fuzzylite 6.0 from every activation listed,
    /// `(term, w)`, apart; else from its terms' `cuts`. `inputs` and `outputs` are the values a
    /// formula reads.
    #[inline]
    pub(super) fn weighted_value(
        &self,
        out: &Output,
        (weighting, values): (Weighting, &[TermValue]),
        activations: impl Iterator<Item = (u32, f64)>,
        cuts: &[f64],
        (inputs, outputs): (&[f64], &[f64]),
    ) -> Option<f64> {
        if self.fuzzylite6 {
            weighted::value_per_rule(
                weighting,
                &out.terms,
                values,
                activations,
                (inputs, outputs),
                (out.lo, out.hi),
                self.tolerance,
            )
        } else {
            self.weighted_reading(weighted::value(
                weighting,
                &out.terms,
                values,
                cuts,
                inputs,
                outputs,
                self.tolerance,
            ))
        }
    }

    /// Output `o`'s value, `None` when no rule fired or the set has no value (an empty set).
    pub(super) fn read(&self, o: usize, s: &mut Scratch) -> Option<f64> {
        let out = &self.outputs[o];
        let cut_range = out.cut_offset..out.cut_offset + out.terms.len();
        let r = match &out.reader {
            Reader::Weighted { weighting, values } => {
                return self.weighted_value(
                    out,
                    (*weighting, values),
                    s.acts
                        .iter()
                        .filter(|a| a.0 as usize == o)
                        .map(|a| (a.1, a.2)),
                    &s.cuts[cut_range],
                    (&s.xs, &s.values),
                );
            }
            Reader::Set(r) => r,
        };
        let Scratch {
            cuts,
            lcuts,
            acts,
            env,
            buf,
            kinks,
            quad,
            pieces,
            ..
        } = s;
        let cuts = &cuts[cut_range.clone()];
        let lcuts = if self.plan.log_cuts {
            Some(&lcuts[cut_range])
        } else {
            None
        };
        let set = AggregatedSet {
            tolerance: self.tolerance,
            terms: &out.terms,
            implication: self.implication,
            activated: if out.per_term {
                Activated::PerTerm(cuts)
            } else {
                Activated::Each {
                    output: o as u32,
                    acts,
                    aggregation: out.aggregation,
                }
            },
        };
        let fired = if r.lazy_cuts {
            lcuts.is_some_and(|l| l.iter().any(|&lc| lc >= LOG_TINY))
        } else {
            set.fired()
        };
        if !fired {
            return None;
        }
        let range = (out.lo, out.hi);
        let value = match (r.reading, r.integration) {
            (SetReading::Centroid, Integration::Exact) => {
                let (m0, m1) = match walk(out, r, env, cuts, lcuts, MomentSum::default()) {
                    Some(sum) => (sum.m0, sum.m1),
                    None => set.quadrature(range, kinks, quad, SAMPLES),
                };
                ratio(m1, m0)
            }
            (
                SetReading::Centroid,
                integration @ (Integration::Midpoint { .. }
                | Integration::Trapezoid { .. }
                | Integration::Samples { .. }),
            ) => {
                let g = r.grid.as_ref()?;
                let (mut m0, mut m1);
                let sum = GridSum::new(g, out.lo, out.hi);
                // Cell by cell where that costs less (`SetReader::cells`); else walk the
                // envelope when the shapes allow it (constant cost in the grid size); else sum
                // the tabulated grid.
                if let Some(cells) = &r.cells {
                    (m0, m1) = cells.point(cuts, &g.xs, buf);
                } else if let Some(ew) = &r.equal_width {
                    let mut sum = sum;
                    let levels = levels(r, cuts, lcuts);
                    ew.visible_terms(env, levels, range, |v| sum.term(v));
                    (m0, m1) = (sum.m0, sum.m1);
                } else if let Some(sum) = walk(out, r, env, cuts, lcuts, sum) {
                    (m0, m1) = (sum.m0, sum.m1);
                } else {
                    let e = &mut buf[..g.n];
                    set.fill_grid(g, e);
                    (m0, m1) = lane_sums(e, &g.xs);
                }
                if integration.halves_the_ends() {
                    let n = g.n;
                    let (e0, e1) = (set.grid_value(g, 0), set.grid_value(g, n - 1));
                    m0 -= 0.5 * (e0 + e1);
                    m1 -= 0.5 * (e0 * g.xs[0] + e1 * g.xs[n - 1]);
                }
                ratio(m1, m0)
            }
            (SetReading::Bisector, Integration::Exact) => {
                maxima::exact_bisector(walked(out, r, env, cuts, lcuts, pieces)?)
            }
            (SetReading::Maxima(which), Integration::Exact) => {
                maxima::exact_maxima(which, walked(out, r, env, cuts, lcuts, pieces)?)
            }
            (
                SetReading::Bisector,
                Integration::Midpoint { .. }
                | Integration::Trapezoid { .. }
                | Integration::Samples { .. },
            ) => {
                let g = r.grid.as_ref()?;
                let e = &mut buf[..g.n];
                set.fill_grid(g, e);
                match r.integration {
                    Integration::Midpoint { .. } if self.fuzzylite6 => {
                        maxima::fuzzylite6_bisector(e, &g.xs, out.lo, out.hi, self.tolerance)
                    }
                    Integration::Midpoint { .. } => maxima::fuzzylite_bisector(e, &g.xs),
                    Integration::Exact
                    | Integration::Trapezoid { .. }
                    | Integration::Samples { .. } => {
                        maxima::grid_bisector(e, &g.xs, out.lo, out.hi)
                    }
                }
            }
            (
                SetReading::Maxima(which),
                Integration::Midpoint { .. }
                | Integration::Trapezoid { .. }
                | Integration::Samples { .. },
            ) => {
                let g = r.grid.as_ref()?;
                let e = &mut buf[..g.n];
                set.fill_grid(g, e);
                if self.fuzzylite6 && matches!(r.integration, Integration::Midpoint { .. }) {
                    Some(maxima::fuzzylite6_maxima(
                        which,
                        e,
                        &g.xs,
                        (out.lo, out.hi),
                        self.tolerance,
                    ))
                } else {
                    maxima::grid_maxima(which, e, &g.xs)
                }
            }
        };
        self.set_reading(value)
    }

    /// A set's reading as `read` gives it: outside fuzzylite's semantics an infinite number
    /// reads as no value.
    #[inline]
    fn set_reading(&self, v: Option<f64>) -> Option<f64> {
        v.filter(|v| v.is_finite() || (self.fuzzylite && !v.is_nan()))
    }
}

impl Engine {
    /// The pieces of output `o`'s aggregated set as the exact walk makes them from the cuts in
    /// `s` (an evaluation has just filled them); `None` when the output is not read from a set
    /// or its shapes are not walked.
    pub(super) fn walked_pieces<'s>(&self, o: usize, s: &'s mut Scratch) -> Option<&'s [Piece]> {
        let out = self.outputs.get(o)?;
        let Reader::Set(r) = &out.reader else {
            return None;
        };
        let cut_range = out.cut_offset..out.cut_offset + out.terms.len();
        let Scratch {
            cuts,
            lcuts,
            env,
            pieces,
            ..
        } = s;
        let lcuts = if self.plan.log_cuts {
            Some(&lcuts[cut_range.clone()])
        } else {
            None
        };
        walked(out, r, env, &cuts[cut_range], lcuts, pieces)
    }
}

/// Walks the envelope of the output's activated terms into `sink` and returns it, if their
/// shapes allow it. `lcuts` are read instead of `cuts` for outputs with lazy cuts.
#[inline]
fn walk<S: PieceSink>(
    out: &Output,
    r: &SetReader,
    env: &mut Envelope,
    cuts: &[f64],
    lcuts: Option<&[f64]>,
    mut sink: S,
) -> Option<S> {
    if let Some(ew) = &r.equal_width {
        return Some(ew.walk(env, levels(r, cuts, lcuts), (out.lo, out.hi), sink));
    }
    let (segs, how) = (r.segments.as_ref()?, r.implication?);
    if !env.build(segs, cuts, how, out.lo, out.hi) {
        return None;
    }
    for p in &env.pieces {
        sink.piece(p);
    }
    Some(sink)
}

/// The pieces of the walked envelope, into `pieces`, if the shapes allow a walk.
fn walked<'p>(
    out: &Output,
    r: &SetReader,
    env: &mut Envelope,
    cuts: &[f64],
    lcuts: Option<&[f64]>,
    pieces: &'p mut Vec<Piece>,
) -> Option<&'p [Piece]> {
    pieces.clear();
    walk(out, r, env, cuts, lcuts, &mut *pieces)?;
    Some(pieces)
}

/// The levels an equal-width walk reads: the cuts, their logs, or both.
fn levels<'a>(r: &SetReader, cuts: &'a [f64], lcuts: Option<&'a [f64]>) -> Levels<'a> {
    match lcuts {
        Some(l) if r.lazy_cuts => Levels::Logs(l),
        Some(logs) => Levels::Both { cuts, logs },
        None => Levels::Cuts(cuts),
    }
}

/// The centroid from the moments, `None` for an empty set.
pub(super) fn ratio(m1: f64, m0: f64) -> Option<f64> {
    if m0 > 0.0 { Some(m1 / m0) } else { None }
}
