//! Sampling a control surface on a grid: two inputs swept, the others held, one output read
//! (the data of the paper's Fig. 5, MATLAB's `gensurf`).

use crate::engine::Engine;
use crate::error::{Error, Result};
use alloc::format;
use alloc::vec;
use alloc::vec::Vec;

/// The most points [`Engine::surface`] evaluates (2^24, a 4096 x 4096 grid).
pub const MAX_SURFACE_POINTS: usize = 1 << 24;

/// One output sampled over a rectangular grid of two inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    /// Values of the first swept input (columns).
    pub xs: Vec<f64>,
    /// Values of the second swept input (rows).
    pub ys: Vec<f64>,
    /// `values[j * xs.len() + i]` is the output at `(xs[i], ys[j])`.
    pub values: Vec<f64>,
}

impl Surface {
    /// The output at grid point `(i, j)`.
    pub fn at(&self, i: usize, j: usize) -> Option<f64> {
        if i < self.xs.len() && j < self.ys.len() {
            self.values.get(j * self.xs.len() + i).copied()
        } else {
            None
        }
    }
}

/// `n` evenly spaced points on `[lo, hi]`, both ends included.
pub(crate) fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![lo],
        _ => (0..n)
            .map(|i| {
                if i + 1 == n {
                    hi
                } else {
                    lo + (hi - lo) * i as f64 / (n - 1) as f64
                }
            })
            .collect(),
    }
}

impl Engine {
    /// Samples output `output` over inputs `x` and `y` on `nx` by `ny` points spanning their
    /// ranges; any other inputs take their value from `held` (indexed by input, ignored for x, y).
    /// The points are evaluated row after row (x fastest) through the batch path, in blocks of
    /// 65 536 points; with `std`, a [stateless](Engine::is_stateless) engine's blocks are split
    /// over every core (`Engine::evaluate_batch_parallel`), with the same numbers.
    ///
    /// ```
    /// # let engine = fuzzy_core::Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1).unwrap();
    /// let s = engine.surface(0, 1, 0, 13, 13, &[0.0, 0.0]).unwrap();
    /// assert_eq!(s.values.len(), 169);
    /// assert!(s.at(6, 6).unwrap().abs() < 1e-12); // U(0, 0) = 0
    /// ```
    pub fn surface(
        &self,
        x: usize,
        y: usize,
        output: usize,
        nx: usize,
        ny: usize,
        held: &[f64],
    ) -> Result<Surface> {
        let n_in = self.input_count();
        if x >= n_in || y >= n_in || x == y || output >= self.output_count() {
            return Err(Error::Unsupported(format!(
                "surface needs two different inputs (< {n_in}) and an output (< {}), got x = {x}, y = {y}, output = {output}",
                self.output_count()
            )));
        }
        if held.len() != n_in {
            return Err(Error::Arity {
                what: "held inputs",
                expected: n_in,
                got: held.len(),
            });
        }
        let points = nx.checked_mul(ny).filter(|&n| n <= MAX_SURFACE_POINTS);
        let Some(points) = points else {
            return Err(Error::Unsupported(format!(
                "a surface of {nx} x {ny} points: at most {MAX_SURFACE_POINTS} points"
            )));
        };
        let (rx, ry) = (
            self.input_range(x).unwrap_or([0.0, 1.0]),
            self.input_range(y).unwrap_or([0.0, 1.0]),
        );
        let xs = linspace(rx[0], rx[1], nx);
        let ys = linspace(ry[0], ry[1], ny);
        // Row after row (x fastest), as the points were evaluated one by one, in blocks of
        // rows so that memory stays within a few blocks whatever the engine's size; an engine
        // that remembers runs on one scratch throughout, a stateless one on every core.
        const BLOCK_POINTS: usize = 1 << 16;
        let rows_per_block = (BLOCK_POINTS / nx.max(1)).max(1);
        let mut values = Vec::with_capacity(points);
        let mut scratch = self.scratch();
        let mut results = vec![Vec::new(); self.output_count()];
        let mut columns: Vec<Vec<f64>> = vec![Vec::new(); n_in];
        for rows in ys.chunks(rows_per_block) {
            let m = rows.len() * nx;
            for (i, c) in columns.iter_mut().enumerate() {
                c.clear();
                if i == x {
                    c.extend(rows.iter().flat_map(|_| xs.iter().copied()));
                } else if i == y {
                    c.extend(rows.iter().flat_map(|&v| xs.iter().map(move |_| v)));
                } else {
                    c.resize(m, held[i]);
                }
            }
            for r in &mut results {
                r.clear();
                r.resize(m, 0.0);
            }
            let inputs: Vec<&[f64]> = columns.iter().map(Vec::as_slice).collect();
            let mut outputs: Vec<&mut [f64]> = results.iter_mut().map(Vec::as_mut_slice).collect();
            #[cfg(feature = "std")]
            let done = if self.is_stateless() {
                self.evaluate_batch_on_all_cores(&inputs, &mut outputs)
            } else {
                self.evaluate_batch(&inputs, &mut outputs, &mut scratch)
            };
            #[cfg(not(feature = "std"))]
            let done = self.evaluate_batch(&inputs, &mut outputs, &mut scratch);
            done.map_err(|e| match e {
                // The point's own error, as a point-by-point surface gave it.
                Error::AtPoint { error, .. } => *error,
                other => other,
            })?;
            values.extend_from_slice(&results[output]);
        }
        Ok(Surface { xs, ys, values })
    }
}
