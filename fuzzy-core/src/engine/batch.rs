//! Evaluation over many points at once: [`Engine::evaluate_batch`] (columns in, columns out, one
//! scratch, the points in order) and, with `std`, [`Engine::evaluate_batch_parallel`], which
//! splits a batch over threads where the engine remembers nothing between evaluations.

use super::columns::BLOCK;
use super::{Engine, Scratch, arity};
use crate::error::{Error, Result};
use crate::membership::MembershipFunction;

impl Engine {
    /// Evaluates the engine at many points: `inputs[i]` holds input `i`'s value at every point
    /// (one column per input, all of one length `n`) and `outputs[o]` receives output `o`'s
    /// (one column per output, each of length `n`). The points are evaluated in order, with
    /// what an engine remembers (lock-previous, formulas reading the last outputs) carried from
    /// one to the next, so the numbers are bit for bit those of [`Engine::evaluate`] called on
    /// each point in turn. Allocates nothing (but the error, if any). On an error the batch
    /// stops at the point whose evaluation fails and names it: the outputs of the points before
    /// it are written, those from it on are not (NaN, or as they were).
    ///
    /// ```
    /// let engine = fuzzy_core::Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1)?;
    /// let (e, ec) = ([-6.0, 0.0, 2.5], [-6.0, 0.0, -1.0]);
    /// let mut u = [0.0; 3];
    /// let mut scratch = engine.scratch();
    /// engine.evaluate_batch(&[&e, &ec], &mut [&mut u], &mut scratch)?;
    /// assert_eq!(u[0], engine.eval(&[-6.0, -6.0])?[0]);
    /// # Ok::<(), fuzzy_core::Error>(())
    /// ```
    pub fn evaluate_batch(
        &self,
        inputs: &[&[f64]],
        outputs: &mut [&mut [f64]],
        scratch: &mut Scratch,
    ) -> Result<()> {
        arity("input columns", self.inputs.len(), inputs.len())?;
        arity("output columns", self.outputs.len(), outputs.len())?;
        let n = inputs
            .first()
            .map(|c| c.len())
            .or_else(|| outputs.first().map(|c| c.len()))
            .unwrap_or(0);
        for c in inputs
            .iter()
            .map(|c| c.len())
            .chain(outputs.iter().map(|c| c.len()))
        {
            if c != n {
                return Err(Error::Arity {
                    what: "points in a column",
                    expected: n,
                    got: c,
                });
            }
        }
        if !self.fits(scratch) {
            *scratch = self.scratch();
        }
        // The point and its outputs, in the scratch's own rows (taken out and put back, so
        // nothing is allocated).
        let mut point = core::mem::take(&mut scratch.point);
        let mut values = core::mem::take(&mut scratch.point_out);
        let result = if let Some(method) = self.plan.blocks {
            let mut result = Ok(());
            for start in (0..n).step_by(BLOCK) {
                let m = BLOCK.min(n - start);
                result = match self.evaluate_block(
                    method,
                    inputs,
                    outputs,
                    (start, m),
                    &mut values,
                    scratch,
                ) {
                    Ok(true) => Ok(()),
                    // A non-finite input: point by point, to name it.
                    Ok(false) => self.evaluate_points(
                        (inputs, outputs),
                        start..start + m,
                        (&mut point, &mut values),
                        scratch,
                    ),
                    Err(e) => Err(e),
                };
                if result.is_err() {
                    break;
                }
            }
            result
        } else {
            self.evaluate_points((inputs, outputs), 0..n, (&mut point, &mut values), scratch)
        };
        scratch.point = point;
        scratch.point_out = values;
        result
    }

    /// The batch's points `range`, one [`Engine::evaluate`] step after another each, `point`
    /// and `values` the point's inputs and outputs.
    fn evaluate_points(
        &self,
        (inputs, outputs): (&[&[f64]], &mut [&mut [f64]]),
        range: core::ops::Range<usize>,
        (point, values): (&mut [f64], &mut [f64]),
        scratch: &mut Scratch,
    ) -> Result<()> {
        for k in range {
            for (x, c) in point.iter_mut().zip(inputs) {
                *x = c[k];
            }
            let step = self.fuzzify(point, scratch).and_then(|()| {
                self.activate(scratch);
                self.defuzzify(values, scratch)
            });
            write_point(step, k, values, outputs)?;
        }
        Ok(())
    }

    /// Whether [`Engine::evaluate_batch`] runs this engine a block of points at a time (each
    /// step over a whole block before the next: the inputs, the degrees, the rules, then each
    /// point's outputs), which pays the checks and dispatch of each step once per block: every
    /// rule base but one under `last` activation with a rule that reads an output (`highest`,
    /// `lowest` and `last` have every activation computed over the block, then pick and fire
    /// the rules at each point). Either way the numbers are the same, bit for bit.
    pub fn batch_runs_by_blocks(&self) -> bool {
        self.plan.blocks.is_some()
    }

    /// Whether [`Engine::evaluate_batch`], running this engine by blocks, also reads its
    /// outputs from the block's columns: every enabled output weighted (Takagi-Sugeno or
    /// Tsukamoto), its sums taken over the whole block term by term (an output with a formula
    /// term, point by point from the columns). Either way the numbers are the same, bit for
    /// bit.
    pub fn batch_weighs_by_columns(&self) -> bool {
        self.plan.weighs_by_columns
    }

    /// Whether [`Engine::evaluate_batch`], weighing this engine's outputs by columns, reads
    /// them one after the other, each over a whole block: its options at each point in turn,
    /// its formulas (which may read the outputs before their own) over the block's columns.
    /// Not where a formula reads an output not read before its own (its last value); and a
    /// block where an output is left without a value (outside fuzzylite's semantics, without
    /// a default) is read again point by point, for the error to name the first such point.
    /// Either way the numbers are the same, bit for bit.
    pub fn batch_reads_by_outputs(&self) -> bool {
        self.plan.reads_by_outputs
    }

    /// Whether [`Engine::evaluate_batch`], running this engine by blocks, reads some of its
    /// outputs from the block's columns and the others point by point: a hybrid engine, its
    /// weighted outputs without a formula term summed over the whole block. The same
    /// numbers, bit for bit.
    pub fn batch_weighs_some_by_columns(&self) -> bool {
        self.plan.weighs_some_by_columns
    }

    /// Whether output `o`'s centroid is summed cell by cell over its grid rather than by
    /// walking the envelope of its terms (chosen when the engine is built, by what each would
    /// cost; the same either way but for rounding, and the same in `evaluate` and a batch).
    pub fn sums_cells(&self, o: usize) -> bool {
        self.outputs
            .get(o)
            .and_then(|out| out.set_reader())
            .is_some_and(|r| r.cells.is_some())
    }

    /// Whether every evaluation's numbers are independent of the evaluations before it: no
    /// output with lock-previous, and no formula term (which may name an output's last value).
    /// Then a batch may be split anywhere and give the same numbers.
    pub fn is_stateless(&self) -> bool {
        let spec = self.spec();
        !spec.outputs.iter().any(|o| o.lock_previous)
            && !spec
                .variables()
                .flat_map(|v| v.terms)
                .any(|t| matches!(t.function, MembershipFunction::Function(_)))
    }

    /// [`Engine::evaluate_batch_parallel`] on as many threads as the machine runs at once
    /// ([`available_threads`]).
    #[cfg(feature = "std")]
    pub fn evaluate_batch_on_all_cores(
        &self,
        inputs: &[&[f64]],
        outputs: &mut [&mut [f64]],
    ) -> Result<()> {
        self.evaluate_batch_parallel(inputs, outputs, available_threads())
    }

    /// [`Engine::evaluate_batch`] on up to `threads` threads (at most 256, and one per 4096
    /// points), one scratch each, for a [stateless](Engine::is_stateless) engine; else (an
    /// engine that remembers, fewer than 8192 points, one thread) the sequential batch. Either way the
    /// numbers are those of the sequential batch, bit for bit. On an error, the smallest
    /// failing point is named and the outputs at other points are unspecified.
    #[cfg(feature = "std")]
    pub fn evaluate_batch_parallel(
        &self,
        inputs: &[&[f64]],
        outputs: &mut [&mut [f64]],
        threads: usize,
    ) -> Result<()> {
        const MIN_PER_THREAD: usize = 4096;
        /// More threads than this are not started, whatever is asked.
        const MAX_THREADS: usize = 256;
        let n = inputs.first().map_or(0, |c| c.len());
        let threads = threads.min(n / MIN_PER_THREAD).clamp(1, MAX_THREADS);
        if threads == 1 || !self.is_stateless() {
            return self.evaluate_batch(inputs, outputs, &mut self.scratch());
        }
        // Columns of other lengths (or counts): the sequential batch says what is wrong.
        if inputs.len() != self.input_count()
            || outputs.len() != self.output_count()
            || inputs.iter().any(|c| c.len() != n)
            || outputs.iter().any(|c| c.len() != n)
        {
            return self.evaluate_batch(inputs, outputs, &mut self.scratch());
        }
        let chunk = n.div_ceil(threads);
        // As many chunks as the points fill (the last one may be short, none is empty).
        let threads = n.div_ceil(chunk);
        // Each output column cut into the chunks' pieces, then regrouped by chunk.
        let mut pieces: alloc::vec::Vec<alloc::vec::Vec<&mut [f64]>> =
            (0..threads).map(|_| alloc::vec::Vec::new()).collect();
        for column in outputs.iter_mut() {
            for (k, piece) in column.chunks_mut(chunk).enumerate() {
                pieces[k].push(piece);
            }
        }
        let results: alloc::vec::Vec<Result<()>> = std::thread::scope(|scope| {
            let handles: alloc::vec::Vec<_> = pieces
                .into_iter()
                .enumerate()
                .map(|(k, mut outs)| {
                    let start = k * chunk;
                    let end = (start + chunk).min(n);
                    let ins: alloc::vec::Vec<&[f64]> =
                        inputs.iter().map(|c| &c[start..end]).collect();
                    scope.spawn(move || {
                        self.evaluate_batch(&ins, &mut outs, &mut self.scratch())
                            .map_err(|e| match e {
                                Error::AtPoint { point, error } => Error::AtPoint {
                                    point: start + point,
                                    error,
                                },
                                other => other,
                            })
                    })
                })
                .collect();
            handles
                .into_iter()
                .map(|h| {
                    h.join().unwrap_or_else(|_| {
                        Err(Error::Unsupported("a batch thread panicked".into()))
                    })
                })
                .collect()
        });
        // Chunks are in point order: the first error is the smallest failing point.
        results.into_iter().collect()
    }
}

/// How many threads the machine runs at once, as `std::thread::available_parallelism` says (1
/// when it cannot tell), asked once per process: on Linux that call reads the cgroup files each
/// time, 54 us here, a quarter of a 1000-point batch of the paper engine.
#[cfg(feature = "std")]
pub fn available_threads() -> usize {
    static THREADS: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *THREADS.get_or_init(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

/// Point `k`'s outputs `values` into the batch's output columns, or its evaluation's error
/// with the point named.
#[inline(always)]
pub(super) fn write_point(
    evaluated: Result<()>,
    k: usize,
    values: &[f64],
    outputs: &mut [&mut [f64]],
) -> Result<()> {
    evaluated.map_err(|e| Error::AtPoint {
        point: k,
        error: alloc::boxed::Box::new(e),
    })?;
    for (c, &y) in outputs.iter_mut().zip(values) {
        c[k] = y;
    }
    Ok(())
}
