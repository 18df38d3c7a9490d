//! The engine: validated once from an [`EngineSpec`], then evaluated any number of times without
//! allocating.
//!
//! Building ([`build`]) validates the specification ([`validate`]), compiles each variable
//! ([`fuzzify::Input`], [`output::Output`]) and the rules, and plans the fast paths
//! ([`plan`]). Evaluation runs in three steps over a [`Scratch`]: the input memberships
//! ([`fuzzify`]), the rule activations ([`activate`]: one t-norm fold per rule; with max
//! aggregation they reduce at once to one cut level per output term), and each output's number
//! ([`defuzzify`]).

mod activate;
mod batch;
mod build;
mod columns;
mod defuzzify;
mod explain;
mod fuzzify;
mod output;
mod plan;
mod scratch;
#[cfg(test)]
mod tests;
mod validate;
mod weighted_columns;

#[cfg(feature = "std")]
pub use batch::available_threads;
pub use explain::{PieceShape, SetPiece};
pub use scratch::Scratch;

use crate::activation::Activation;
use crate::defuzz::Defuzzifier;
use crate::error::{Error, Result};
use crate::norm::{SNorm, TNorm};
use crate::rule::Rule;
use crate::rule::program::Program;
use crate::spec::EngineSpec;
use alloc::string::String;
use alloc::vec;
use alloc::vec::Vec;
use fuzzify::Input;
use output::Output;
use plan::Plan;
use scratch::ScratchShape;

/// A validated, compiled fuzzy inference engine. Immutable, `Send + Sync`, cheap to share.
///
/// ```
/// use fuzzy_core::{Engine, EngineSpec};
/// let yaml = r#"
/// name: tiny
/// inputs:
///   - name: E
///     range: [-1, 1]
///     terms:
///       - { name: N, type: triangle, a: -2, b: -1, c: 1 }
///       - { name: P, type: triangle, a: -1, b: 1, c: 2 }
/// outputs:
///   - name: U
///     range: [-1, 1]
///     terms:
///       - { name: N, type: triangle, a: -2, b: -1, c: 1 }
///       - { name: P, type: triangle, a: -1, b: 1, c: 2 }
/// rules:
///   text:
///     - if E is N then U is P
///     - if E is P then U is N
/// "#;
/// let engine = Engine::from_yaml_str(yaml).unwrap();
/// let mut scratch = engine.scratch();
/// let mut u = [0.0];
/// engine.evaluate(&[0.0], &mut u, &mut scratch).unwrap();
/// assert!(u[0].abs() < 1e-15);
/// ```
#[derive(Clone, Debug)]
pub struct Engine {
    spec: EngineSpec,
    inputs: Vec<Input>,
    outputs: Vec<Output>,
    /// Every rule as written (table cells as the text rules they stand for) and as parsed.
    rules: Vec<(String, Rule)>,
    /// The rules that run one by one (all but the pair rules).
    program: Program,
    /// Every rule in order, for the firing strengths (none when a rule reads an output).
    explain: Option<Program>,
    /// The fast paths.
    plan: Plan,
    conjunction: TNorm,
    disjunction: SNorm,
    implication: TNorm,
    activation: Activation,
    firing_threshold: f64,
    /// Whether the engine follows fuzzylite 7 (`Semantics::Fuzzylite`): its output flow and its
    /// consequent hedges, which carry over from one conclusion to the next.
    fuzzylite: bool,
    /// Whether it follows fuzzylite 6.0 where 6 and 7 differ (`Semantics::Fuzzylite6`).
    fuzzylite6: bool,
    /// Closer than this, two numbers are equal in the norms' comparisons (fuzzylite's 1e-6;
    /// 0, exact, otherwise).
    tolerance: f64,
    shape: ScratchShape,
}

/// `Error::Arity` unless `got == expected`: how many `what` a call gave.
pub(super) fn arity(what: &'static str, expected: usize, got: usize) -> Result<()> {
    if got == expected {
        Ok(())
    } else {
        Err(Error::Arity {
            what,
            expected,
            got,
        })
    }
}

impl Engine {
    /// The specification the engine was built from (write it back with `io::yaml`).
    pub fn spec(&self) -> &EngineSpec {
        &self.spec
    }

    /// The engine's name.
    pub fn name(&self) -> &str {
        &self.spec.name
    }

    /// The input names, in evaluation order.
    pub fn input_names(&self) -> impl Iterator<Item = &str> {
        self.inputs.iter().map(|i| &*i.name)
    }

    /// The output names, in evaluation order.
    pub fn output_names(&self) -> impl Iterator<Item = &str> {
        self.outputs.iter().map(|o| &*o.name)
    }

    /// The number of inputs.
    pub fn input_count(&self) -> usize {
        self.inputs.len()
    }

    /// The number of outputs.
    pub fn output_count(&self) -> usize {
        self.outputs.len()
    }

    /// The number of rules, table cells included.
    pub fn rule_count(&self) -> usize {
        self.rules.len()
    }

    /// Every rule in the rule base's order, table cells included (as the text rules they stand
    /// for, row by row after the text rules): its text and its parsed form.
    pub fn rules(&self) -> impl ExactSizeIterator<Item = (&str, &Rule)> {
        self.rules.iter().map(|(t, r)| (t.as_str(), r))
    }

    /// The range `[lo, hi]` of input `i`.
    pub fn input_range(&self, i: usize) -> Option<[f64; 2]> {
        self.inputs.get(i).map(|v| [v.lo, v.hi])
    }

    /// The range `[lo, hi]` of output `i`.
    pub fn output_range(&self, i: usize) -> Option<[f64; 2]> {
        self.outputs.get(i).map(|v| [v.lo, v.hi])
    }

    /// The index of the input named `name`.
    pub fn input_index(&self, name: &str) -> Option<usize> {
        self.inputs.iter().position(|v| &*v.name == name)
    }

    /// The index of the output named `name`.
    pub fn output_index(&self, name: &str) -> Option<usize> {
        self.outputs.iter().position(|v| &*v.name == name)
    }

    /// The same engine with every output's defuzzifier replaced.
    pub fn with_defuzzifier(&self, defuzzifier: Defuzzifier) -> Result<Engine> {
        let mut spec = self.spec.clone();
        for o in &mut spec.outputs {
            o.defuzzifier = defuzzifier;
        }
        Engine::new(spec)
    }

    /// The same engine with another firing threshold (1e-6 reproduces fuzzylite).
    pub fn with_firing_threshold(&self, threshold: f64) -> Result<Engine> {
        let mut spec = self.spec.clone();
        spec.rules.firing_threshold = threshold;
        Engine::new(spec)
    }

    /// The same engine evaluated as fuzzylite does: the midpoint rule on `cells` cells for every
    /// output, and activations below 1e-6 not firing.
    pub fn fuzzylite_compatible(&self, cells: usize) -> Result<Engine> {
        let mut spec = self.spec.clone();
        spec.use_fuzzylite_integration(cells);
        Engine::new(spec)
    }

    /// Evaluates the engine: `inputs` in input order, `outputs` written in output order.
    ///
    /// Allocates nothing when `scratch` came from [`Engine::scratch`] (any other scratch is
    /// resized first). Errors: wrong lengths, a NaN or infinite input, or an output for which no
    /// rule fired and which has no default.
    ///
    /// The scratch also keeps what fuzzylite engines remember between evaluations: each output's
    /// last value (read by Takagi-Sugeno formulas that name an output computed later) and its
    /// last finite value (for `lock_previous`). Engines without those features evaluate the
    /// same whatever the scratch saw before.
    pub fn evaluate(
        &self,
        inputs: &[f64],
        outputs: &mut [f64],
        scratch: &mut Scratch,
    ) -> Result<()> {
        arity("inputs", self.inputs.len(), inputs.len())?;
        arity("outputs", self.outputs.len(), outputs.len())?;
        if !self.fits(scratch) {
            *scratch = self.scratch();
        }
        let s = scratch;
        self.fuzzify(inputs, s)?;
        self.activate(s);
        self.defuzzify(outputs, s)
    }

    /// Evaluates and returns the outputs in a new vector (allocates; for scripts and tests).
    pub fn eval(&self, inputs: &[f64]) -> Result<Vec<f64>> {
        let mut out = vec![0.0; self.outputs.len()];
        let mut s = self.scratch();
        self.evaluate(inputs, &mut out, &mut s)?;
        Ok(out)
    }
}
