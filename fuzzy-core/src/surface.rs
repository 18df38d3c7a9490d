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
        // One batch, row after row (x fastest), as the points were evaluated one by one.
        let columns: Vec<Vec<f64>> = (0..n_in)
            .map(|i| {
                if i == x {
                    ys.iter().flat_map(|_| xs.iter().copied()).collect()
                } else if i == y {
                    ys.iter().flat_map(|&v| xs.iter().map(move |_| v)).collect()
                } else {
                    vec![held[i]; points]
                }
            })
            .collect();
        let inputs: Vec<&[f64]> = columns.iter().map(Vec::as_slice).collect();
        let mut results = vec![vec![0.0; points]; self.output_count()];
        let mut outputs: Vec<&mut [f64]> = results.iter_mut().map(Vec::as_mut_slice).collect();
        #[cfg(feature = "std")]
        let done = self.evaluate_batch_parallel(
            &inputs,
            &mut outputs,
            std::thread::available_parallelism().map_or(1, |n| n.get()),
        );
        #[cfg(not(feature = "std"))]
        let done = self.evaluate_batch(&inputs, &mut outputs, &mut self.scratch());
        done.map_err(|e| match e {
            // The point's own error, as a point-by-point surface gave it.
            Error::AtPoint { error, .. } => *error,
            other => other,
        })?;
        let values = results.swap_remove(output);
        Ok(Surface { xs, ys, values })
    }
}
