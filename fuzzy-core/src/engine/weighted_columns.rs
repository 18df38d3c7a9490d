//! Takagi-Sugeno and Tsukamoto outputs read a block of points at a time: each output's sums
//! `sum(w)` and `sum(w z)` over the block's columns of activations, term by term, then each
//! point's options (default, lock-previous, lock-range) by the same `output_value` as a single
//! evaluation, without gathering the point out of the columns.
//!
//! The numbers are `weighted::value`'s and `weighted::value_per_rule`'s, bit for bit: each
//! point adds the same terms' `w` and `w z` in the same order (the output's terms in order, or
//! under fuzzylite 6.0 every rule's activation in the rule base's order), each `z` by the same
//! function.
//!
//! Where it can (`reads_by_outputs`), the block is read output after output, each over all the
//! points: an output's options remember only its own last value, and a formula term that reads
//! only outputs before its own reads their final columns, evaluated over the block at once
//! (`Expression::eval_columns`: the same bits, but for a NaN's sign where two NaNs meet).
//! Else (a formula that reads a later output's last value), and for a block where an output is
//! left without a value (whose error must name the first such point, with what the engine
//! remembers as it was there), the sums are taken first and the points read in turn, a formula
//! output at each point from its activations in the columns (`Engine::weighted_at`).

use super::batch::write_point;
use super::columns::{BLOCK, Columns};
use super::output::{Output, Reader};
use super::{Engine, Scratch};
use crate::defuzz::weighted::{
    ColumnValue, Inverse, Slot, TermValue, linear_value, shape_degree_value, weighted_from_sums,
};
use crate::error::{Error, Result};
use crate::expression::{Column, Expression};
use crate::membership::{MembershipFunction, Shape, WithShape, fuzzylite_degree_of};

/// Whether every enabled output is weighted (the block's outputs can be read from its
/// columns).
pub(super) fn weighs_by_columns(outputs: &[Output]) -> bool {
    outputs
        .iter()
        .filter(|o| o.enabled)
        .all(|o| match &o.reader {
            Reader::Weighted { .. } => true,
            Reader::Set(_) => false,
        })
}

/// Whether a block's outputs are read one after the other, each over all the block's points
/// (`Plan::reads_by_outputs`): every enabled output weighted, and no formula that reads an
/// output not read before its own at each point (its own, or one after it, whose last point's
/// value it would read).
pub(super) fn reads_by_outputs(outputs: &[Output]) -> bool {
    let reads_only_before = |o: usize, v: &TermValue| match v {
        TermValue::Function { slots, .. } => slots
            .iter()
            .all(|s| !matches!(s, Slot::Output(j) if *j as usize >= o)),
        TermValue::Constant(_)
        | TermValue::Linear { .. }
        | TermValue::Degree
        | TermValue::Inverse(_) => true,
    };
    weighs_by_columns(outputs)
        && outputs
            .iter()
            .enumerate()
            .filter(|(_, out)| out.enabled)
            .all(|(o, out)| match &out.reader {
                Reader::Weighted { values, .. } => values.iter().all(|v| reads_only_before(o, v)),
                Reader::Set(_) => false,
            })
}

/// Whether an output is read from a block's columns whatever the other outputs are: enabled,
/// weighted, and without a formula term (which may read them).
pub(super) fn weighs_by_columns_alone(out: &Output) -> bool {
    out.enabled && matches!(out.reader, Reader::Weighted { .. }) && !out.weighs_a_formula
}

/// Whether a rule fired into output `o` at point `p` of the block (`Engine::fired`, which
/// fuzzylite 6.0's options read): an activation of it listed, or a cut raised.
pub(super) fn fired(out: &Output, o: usize, p: usize, cols: &Columns) -> bool {
    (!out.per_term && cols.listed[o * BLOCK + p])
        || (0..out.terms.len()).any(|t| cols.cuts[(out.cut_offset + t) * BLOCK + p] > 0.0)
}

/// One output's running sums over a block.
struct Sums<'a> {
    sw: &'a mut [f64],
    swz: &'a mut [f64],
    any: &'a mut [bool],
}

impl Engine {
    /// Every enabled output's reading (`Columns::readings`) and whether a rule fired into it
    /// (`Columns::listed`), for the block's `m` points; of an output that weighs a formula
    /// (read at each point instead), only the latter. `false` if an output is not weighted
    /// (then the block is read point by point).
    pub(super) fn weigh_block(&self, cols: &mut Columns, m: usize) -> bool {
        self.outputs
            .iter()
            .enumerate()
            .filter(|(_, out)| out.enabled)
            .all(|(o, _)| self.weigh_output(o, cols, m, None))
    }

    /// Output `o`'s reading and whether a rule fired into it at each of the block's `m` points,
    /// as `weigh_block` takes them: `false` if it is not weighted (nothing is written). An
    /// output with a formula term is read by columns when `before` holds the batch's output
    /// columns with the block's final values of the outputs before it (from point `start`),
    /// which its formulas may read (`Plan::reads_by_outputs`); else only whether a rule fired
    /// into it is written (it is read at each point).
    pub(super) fn weigh_output(
        &self,
        o: usize,
        cols: &mut Columns,
        m: usize,
        before: Option<(&[&mut [f64]], usize)>,
    ) -> bool {
        let col = |k: usize| k * BLOCK..k * BLOCK + m;
        let consequents = self.program.all_consequents();
        let Columns {
            xs,
            cuts,
            acts,
            rule,
            rule2,
            listed,
            readings,
            zs,
            work,
            ..
        } = cols;
        let out = &self.outputs[o];
        let Reader::Weighted { weighting, values } = &out.reader else {
            return false;
        };
        let by_columns = !out.weighs_a_formula || before.is_some();
        let mut sums = Sums {
            sw: &mut rule[..m],
            swz: &mut rule2[..m],
            any: &mut listed[col(o)],
        };
        sums.sw.fill(0.0);
        sums.swz.fill(0.0);
        sums.any.fill(false);
        let mut reads = Reads {
            range: (out.lo, out.hi),
            xs,
            before: before.unwrap_or((&[], 0)),
            zs: &mut zs[..m],
            work,
        };
        if self.fuzzylite6 {
            // `weighted::value_per_rule`: every activation listed, in the rule base's order.
            for (k, &(to, t)) in consequents.iter().enumerate() {
                if to as usize != o {
                    continue;
                }
                if !by_columns {
                    // Read at each point: here only whether it is listed (`fired`).
                    for (f, &w) in sums.any.iter_mut().zip(&acts[col(k)]) {
                        *f |= !w.is_nan();
                    }
                    continue;
                }
                let t = t as usize;
                let (Some(v), Some(term)) = (values.get(t), out.terms.get(t)) else {
                    return false;
                };
                let in_list = |w: f64| !w.is_nan();
                let v = ColumnValue::of(v);
                self.add_term(v, term, (&acts[col(k)], in_list), &mut reads, &mut sums);
            }
        } else if by_columns {
            // `weighted::value`: the output's terms with a positive cut, in order.
            for (t, term) in out.terms.iter().enumerate() {
                let Some(v) = values.get(t).map(ColumnValue::of) else {
                    return false;
                };
                let ws = &cuts[col(out.cut_offset + t)];
                self.add_term(v, term, (ws, |w: f64| w > 0.0), &mut reads, &mut sums);
            }
        }
        if !by_columns {
            return true;
        }
        for (r, ((&a, &sw), &swz)) in readings[col(o)]
            .iter_mut()
            .zip(sums.any.iter().zip(sums.sw.iter()).zip(sums.swz.iter()))
        {
            *r = self.weighted_reading(weighted_from_sums(*weighting, a, sw, swz));
        }
        true
    }

    /// Each output of the block in turn, over all its points (`Plan::reads_by_outputs`): its
    /// reading by `weigh_output` (a formula's from the outputs before it, final in `outputs`
    /// already), then its options at each point in order by the same `Engine::output_value`
    /// as a single evaluation, into `outputs`. An output's options remember only its own
    /// last values, so the numbers are those of reading the block point by point, output
    /// after output, bit for bit. `values` is left with the last point's outputs. An error
    /// when an output has no value at a point (outside fuzzylite's semantics): the caller then
    /// reads the block again point by point, from what the engine remembered before it, for
    /// the error to name the first such point.
    pub(super) fn read_by_outputs(
        &self,
        outputs: &mut [&mut [f64]],
        (start, m): (usize, usize),
        values: &mut [f64],
        cols: &mut Columns,
        s: &mut Scratch,
    ) -> Result<()> {
        for (o, out) in self.outputs.iter().enumerate() {
            if out.enabled && !self.weigh_output(o, cols, m, Some((&*outputs, start))) {
                return Err(Error::Unsupported(alloc::format!(
                    "output `{}` is read by columns but is not weighted (a bug of fuzzy-core)",
                    out.name
                )));
            }
            let Some(column) = outputs.get_mut(o).and_then(|c| c.get_mut(start..start + m)) else {
                return Ok(());
            };
            for (p, y) in column.iter_mut().enumerate() {
                *y = self.output_value(
                    o,
                    s,
                    |_| fired(out, o, p, cols),
                    |_| cols.readings[o * BLOCK + p],
                )?;
            }
            if let (Some(v), Some(&y)) = (values.get_mut(o), column.last()) {
                *v = y;
            }
        }
        Ok(())
    }

    /// Each point's outputs from the readings `weigh_block` left, by the same
    /// `defuzzify_from` as a single evaluation; with `PER_POINT`, the outputs with a formula
    /// term read at the point (`weighted_at`, the point's inputs gathered first).
    #[inline(always)]
    pub(super) fn read_weighed_block<const PER_POINT: bool>(
        &self,
        outputs: &mut [&mut [f64]],
        (start, m): (usize, usize),
        values: &mut [f64],
        cols: &Columns,
        s: &mut Scratch,
    ) -> Result<()> {
        for p in 0..m {
            if PER_POINT {
                for (i, x) in s.xs.iter_mut().enumerate() {
                    *x = cols.xs[i * BLOCK + p];
                }
            }
            let evaluated = self.defuzzify_from(
                values,
                s,
                |o, _| fired(&self.outputs[o], o, p, cols),
                |o, s| {
                    if PER_POINT && self.outputs[o].weighs_a_formula {
                        self.weighted_at(o, p, cols, s)
                    } else {
                        cols.readings[o * BLOCK + p]
                    }
                },
            );
            write_point(evaluated, start + p, values, outputs)?;
        }
        Ok(())
    }

    /// Output `o`'s reading at point `p` of the block, read from its activations (fuzzylite
    /// 6.0) or cuts in the columns, as `Engine::read` reads them from a point's scratch; the
    /// point's inputs are `s.xs`, and the outputs a formula reads `s.values`. (Not inlined:
    /// the reading of the other outputs stays small.)
    #[inline(never)]
    pub(super) fn weighted_at(
        &self,
        o: usize,
        p: usize,
        cols: &Columns,
        s: &mut Scratch,
    ) -> Option<f64> {
        let out = &self.outputs[o];
        // `weigh_block` refuses a block with an output that is not weighted.
        let Reader::Weighted { weighting, values } = &out.reader else {
            debug_assert!(false, "output {o} is read by columns but is not weighted");
            return None;
        };
        let cut_range = out.cut_offset..out.cut_offset + out.terms.len();
        for (c, v) in s.cuts[cut_range.clone()].iter_mut().zip(cut_range.clone()) {
            *c = cols.cuts[v * BLOCK + p];
        }
        let activations = self
            .program
            .all_consequents()
            .iter()
            .enumerate()
            .filter(|(_, c)| c.0 as usize == o)
            .map(|(k, c)| (c.1, cols.acts[k * BLOCK + p]))
            .filter(|(_, a)| !a.is_nan());
        self.weighted_value(
            out,
            (*weighting, values),
            activations,
            &s.cuts[cut_range],
            (&s.xs, &s.values),
        )
    }

    /// Adds one term's `w` and `w z` to the sums at every point where `fires(w)`.
    #[inline(always)]
    fn add_term(
        &self,
        v: ColumnValue,
        term: &MembershipFunction,
        (ws, fires): (&[f64], impl Fn(f64) -> bool),
        reads: &mut Reads,
        sums: &mut Sums,
    ) {
        let tolerance = self.tolerance;
        let n = self.inputs.len();
        let (xs, range) = (reads.xs, reads.range);
        match v {
            ColumnValue::Constant(c) => add(ws, fires, sums, |_, _| c),
            ColumnValue::Linear(coefficients, constant) => add(ws, fires, sums, |p, _| {
                linear_value(coefficients, constant, (0..n).map(|i| xs[i * BLOCK + p]))
            }),
            ColumnValue::Degree => term.with_shape(ShapeColumn {
                value: ShapeValue::Degree,
                range,
                tolerance,
                ws: (ws, fires),
                sums,
            }),
            ColumnValue::Inverse(inverse) if self.fuzzylite6 => term.with_shape(ShapeColumn {
                value: ShapeValue::Fuzzylite6Inverse(inverse),
                range,
                tolerance,
                ws: (ws, fires),
                sums,
            }),
            ColumnValue::Inverse(inverse) => add(ws, fires, sums, |_, w| inverse.at(w)),
            ColumnValue::Formula(expression, slots) => {
                reads.formula(expression, slots, ws);
                let zs = &*reads.zs;
                add(ws, fires, sums, |p, _| zs[p]);
            }
        }
    }
}

/// A term's value that reads its shape's degree.
#[derive(Clone, Copy)]
enum ShapeValue {
    /// Its degree at the activation (`weighted::degree_value`).
    Degree,
    /// fuzzylite 6.0's inverse at the activation (`Inverse::at_fuzzylite6`).
    Fuzzylite6Inverse(Inverse),
}

/// A term's value over a block (`add`), its shape chosen once for the column
/// (`MembershipFunction::with_shape`) rather than at each point's degree.
struct ShapeColumn<'s, 'a, F> {
    value: ShapeValue,
    range: (f64, f64),
    tolerance: f64,
    ws: (&'s [f64], F),
    sums: &'s mut Sums<'a>,
}

impl<F: Fn(f64) -> bool> WithShape<()> for ShapeColumn<'_, '_, F> {
    #[inline(always)]
    fn with<S: Shape>(self, s: &S, constant: bool) {
        let ShapeColumn {
            value,
            range,
            tolerance,
            ws: (ws, fires),
            sums,
        } = self;
        let fuzzylite = |x: f64| fuzzylite_degree_of(s, constant, x, tolerance);
        match value {
            ShapeValue::Degree => add(ws, fires, sums, |_, w| {
                shape_degree_value(s, constant, w, tolerance)
            }),
            ShapeValue::Fuzzylite6Inverse(inverse) => add(ws, fires, sums, |_, w| {
                inverse.at_fuzzylite6_by(w, range, fuzzylite, tolerance)
            }),
        }
    }
}

/// What a block's terms read besides their activations: the output's range, the inputs'
/// columns, and for a formula the outputs read before (the batch's output columns, the
/// block from `before.1` on), with a column for its values and work space.
struct Reads<'a> {
    range: (f64, f64),
    xs: &'a [f64],
    before: (&'a [&'a mut [f64]], usize),
    zs: &'a mut [f64],
    work: &'a mut [f64],
}

impl Reads<'_> {
    /// A formula's value at each point into `zs` (as long as `ws`), its rule's activation
    /// `ws`. Its names read the columns (`Slot`); an output it reads is one read before it
    /// at every point (`Plan::reads_by_outputs`).
    fn formula(&mut self, expression: &Expression, slots: &[Slot], ws: &[f64]) {
        let m = ws.len();
        let (xs, (before, start)) = (self.xs, self.before);
        let column = |i: usize| match slots.get(i) {
            Some(Slot::Input(j)) => {
                let j = *j as usize;
                xs.get(j * BLOCK..j * BLOCK + m)
                    .map_or(Column::Constant(f64::NAN), Column::Values)
            }
            Some(Slot::Output(j)) => before
                .get(*j as usize)
                .and_then(|c| c.get(start..start + m))
                .map_or(Column::Constant(f64::NAN), Column::Values),
            Some(Slot::Activation) => Column::Values(ws),
            Some(Slot::Constant(c)) => Column::Constant(*c),
            None => Column::Constant(f64::NAN),
        };
        expression.eval_columns(&column, &mut self.zs[..m], self.work);
    }
}

/// `sw += w; swz += w z(p, w)` at every point `p` where `fires(w)`, as `weighted::weigh` adds.
#[inline(always)]
fn add(ws: &[f64], fires: impl Fn(f64) -> bool, sums: &mut Sums, z: impl Fn(usize, f64) -> f64) {
    for (p, ((&w, sw), (swz, any))) in ws
        .iter()
        .zip(sums.sw.iter_mut())
        .zip(sums.swz.iter_mut().zip(sums.any.iter_mut()))
        .enumerate()
    {
        if fires(w) {
            *any = true;
            *sw += w;
            *swz += w * z(p, w);
        }
    }
}
