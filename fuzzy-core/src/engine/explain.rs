//! What an evaluation is made of, for those who explain it or differentiate it: an output's
//! aggregated set as the pieces the exact centroid integrates (the rules as the engine runs
//! them are [`Engine::rules`]).

use super::{Engine, Scratch};
use crate::aggregate::segment::Elementary;
use crate::error::{Error, Result};
use alloc::format;
use alloc::vec;
use alloc::vec::Vec;

/// The function of a [`SetPiece`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PieceShape {
    /// A constant: a cut (the term's activation under min implication), a plateau of the
    /// term, or zero.
    Constant(f64),
    /// `scale * exp(-(x - mean)^2 / (2 sigma^2))`.
    Gaussian {
        /// Centre.
        mean: f64,
        /// Width.
        sigma: f64,
        /// Height.
        scale: f64,
    },
    /// `y0 + slope * (x - x0)`.
    Linear {
        /// Slope.
        slope: f64,
        /// An abscissa of the line.
        x0: f64,
        /// The value there.
        y0: f64,
    },
}

impl PieceShape {
    /// The value at `x`.
    pub fn value(&self, x: f64) -> f64 {
        self.elementary().value(x)
    }

    fn elementary(&self) -> Elementary {
        match *self {
            PieceShape::Constant(c) => Elementary::Const(c),
            PieceShape::Gaussian { mean, sigma, scale } => Elementary::Gauss { mean, sigma, scale },
            PieceShape::Linear { slope, x0, y0 } => Elementary::Linear { slope, x0, y0 },
        }
    }
}

/// One piece of an output's aggregated set: `shape` on `[lo, hi]`, coming from output term
/// `term`; unless the shape is constant, it is `factor` times that term's membership (1 under
/// min implication, the term's activation under the product).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SetPiece {
    /// Left end.
    pub lo: f64,
    /// Right end.
    pub hi: f64,
    /// The output term (its index in the output's terms).
    pub term: usize,
    /// The function on the piece.
    pub shape: PieceShape,
    /// `shape = factor * mu_term` (non-constant shapes).
    pub factor: f64,
}

impl SetPiece {
    /// `(integral of mu, integral of x mu)` over the piece, closed form (the exact centroid is
    /// the ratio of their sums over the pieces).
    pub fn moments(&self) -> (f64, f64) {
        self.shape.elementary().moments(self.lo, self.hi)
    }
}

impl Engine {
    /// Evaluates `inputs` and writes output `output`'s aggregated set into `pieces`, left to
    /// right, as the exact centroid integrates it. `Ok(false)` (and no pieces) when that set
    /// is not walked in pieces: an output read by weights (Takagi-Sugeno, Tsukamoto), an
    /// aggregation other than the maximum, an implication other than the minimum or the
    /// product, or terms without elementary pieces. Allocates (one output buffer): this is
    /// for explaining and differentiating, not for the hot path.
    ///
    /// ```
    /// let engine = fuzzy_core::Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1).unwrap();
    /// let (mut scratch, mut pieces) = (engine.scratch(), Vec::new());
    /// assert!(engine.aggregated_pieces(&[1.0, -0.5], 0, &mut scratch, &mut pieces).unwrap());
    /// let (m0, m1) = pieces.iter().map(|p| p.moments()).fold((0.0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1));
    /// let u = engine.eval(&[1.0, -0.5]).unwrap()[0];
    /// assert!((m1 / m0 - u).abs() < 1e-12);
    /// ```
    pub fn aggregated_pieces(
        &self,
        inputs: &[f64],
        output: usize,
        scratch: &mut Scratch,
        pieces: &mut Vec<SetPiece>,
    ) -> Result<bool> {
        pieces.clear();
        if output >= self.outputs.len() {
            return Err(Error::Unsupported(format!(
                "output {output}: the engine has {} outputs",
                self.outputs.len()
            )));
        }
        let mut values = vec![0.0; self.outputs.len()];
        self.evaluate(inputs, &mut values, scratch)?;
        let Some(walked) = self.walked_pieces(output, scratch) else {
            return Ok(false);
        };
        pieces.extend(walked.iter().map(|p| SetPiece {
            lo: p.lo,
            hi: p.hi,
            term: p.term as usize,
            shape: match p.shape {
                Elementary::Const(c) => PieceShape::Constant(c),
                Elementary::Gauss { mean, sigma, scale } => {
                    PieceShape::Gaussian { mean, sigma, scale }
                }
                Elementary::Linear { slope, x0, y0 } => PieceShape::Linear { slope, x0, y0 },
            },
            factor: p.factor,
        }));
        Ok(true)
    }
}

impl Engine {
    /// The firing strength of every rule at `inputs`, in the rule base's order (text rules,
    /// then tables' cells, as [`Engine::rules`] lists them): its antecedent's degree times its
    /// weight, with the engine's own memberships, hedges and norms. It is the activation
    /// before the rule base's activation method picks which rules fire (all of them for
    /// `general`) and before the firing threshold. An engine with a rule that reads an
    /// output's activation is refused: that rule's strength depends on the rules before it.
    ///
    /// ```
    /// let engine = fuzzy_core::Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1)?;
    /// let mut w = vec![0.0; engine.rule_count()];
    /// engine.firing_strengths(&[-6.0, -6.0], &mut w, &mut engine.scratch())?;
    /// assert_eq!(w[0], 1.0); // if EC is NB and E is NB: both degrees 1
    /// # Ok::<(), fuzzy_core::Error>(())
    /// ```
    pub fn firing_strengths(
        &self,
        inputs: &[f64],
        strengths: &mut [f64],
        scratch: &mut Scratch,
    ) -> Result<()> {
        super::arity("inputs", self.inputs.len(), inputs.len())?;
        let Some(program) = &self.explain else {
            return Err(Error::Unsupported(
                "firing strengths: a rule reads an output's activation, so its strength depends on \
                 the rules before it"
                    .into(),
            ));
        };
        super::arity("rules", program.rules.len(), strengths.len())?;
        if !self.fits(scratch) {
            *scratch = self.scratch();
        }
        self.fuzzify_degrees(inputs, scratch)?;
        let norms = (self.conjunction, self.disjunction, self.tolerance);
        for (w, r) in strengths.iter_mut().zip(&program.rules) {
            *w = program.activation(r, &scratch.mu, &scratch.cuts, &mut scratch.stack, norms);
        }
        Ok(())
    }
}
