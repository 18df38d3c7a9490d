//! The specification of an engine as a file states it: names, numbers and rule text, nothing
//! resolved. [`EngineSpec`] mirrors the YAML schema one to one (its reference page is
//! [`crate::io::yaml`]'s documentation); [`crate::Engine::new`] validates it once and compiles
//! it.

use crate::activation::Activation;
use crate::defuzz::{Defuzzifier, Integration};
use crate::membership::MembershipFunction;
use crate::norm::{SNorm, TNorm};
use alloc::string::String;
use alloc::vec::Vec;
use serde::{Deserialize, Serialize};

/// A whole rule base: variables, terms and rules.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EngineSpec {
    /// The engine's name.
    pub name: String,
    /// Free text.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
    /// Input variables, in the order `evaluate` takes them.
    pub inputs: Vec<InputSpec>,
    /// Output variables, in the order `evaluate` writes them.
    pub outputs: Vec<OutputSpec>,
    /// Whose evaluation the engine follows where the tools differ (default `exact`; the
    /// `.fll` reader gives `fuzzylite`, the `.fis` reader `matlab`): see [`Semantics`].
    #[serde(default, skip_serializing_if = "Semantics::is_exact")]
    pub semantics: Semantics,
    /// The rules and the operators that combine them.
    pub rules: RuleBaseSpec,
}

/// Whose evaluation an engine follows where fuzzy tools differ. Set with
/// [`EngineSpec::use_semantics`], which also gives every output that tool's integration.
///
/// | | exact | fuzzylite | matlab | octave |
/// |---|---|---|---|---|
/// | set outputs integrated | exactly | midpoint rule, `resolution` cells (100) | 101 samples, `sum(x mu)/sum(mu)` | trapezoid rule on 101 points |
/// | a rule fires from | any activation > 0 | 1e-6 | any > 0 | any > 0 |
/// | comparisons | exact | within 1e-6 (`fuzzylite::macheps`), as fuzzylite 7 | exact | exact |
/// | `not` on a consequent | the activation's complement | the activation's complement | the term's complement `1 - mu(x)` | the term's complement |
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Semantics {
    /// Our own: exact integration, exact comparisons.
    #[default]
    Exact,
    /// fuzzylite 7's.
    Fuzzylite,
    /// fuzzylite 6.0's (Debian's `fuzzylite` package), where it differs from 7: the maxima and
    /// the bisector compare to within 1e-6 (the first plateau of the maximum), an output no rule
    /// fired into is its previous or default value, weighted outputs weigh every rule's
    /// activation apart, and Tsukamoto uses 6.0's inverses.
    Fuzzylite6,
    /// MATLAB's Fuzzy Logic Toolbox's.
    Matlab,
    /// GNU Octave's fuzzy-logic-toolkit 0.4.6's.
    Octave,
}

impl Semantics {
    /// Every semantics, in the order of the declaration.
    pub const ALL: [Semantics; 5] = [
        Semantics::Exact,
        Semantics::Fuzzylite,
        Semantics::Fuzzylite6,
        Semantics::Matlab,
        Semantics::Octave,
    ];

    /// Its name: `exact`, `fuzzylite`, `matlab`, `octave`.
    pub fn name(self) -> &'static str {
        match self {
            Semantics::Exact => "exact",
            Semantics::Fuzzylite => "fuzzylite",
            Semantics::Fuzzylite6 => "fuzzylite6",
            Semantics::Matlab => "matlab",
            Semantics::Octave => "octave",
        }
    }

    /// fuzzylite's, 7 or 6.
    pub fn is_fuzzylite(self) -> bool {
        matches!(self, Semantics::Fuzzylite | Semantics::Fuzzylite6)
    }

    fn is_exact(&self) -> bool {
        *self == Semantics::Exact
    }

    /// The integration this tool gives a set output that had `current`.
    fn integration(self, current: Integration) -> Integration {
        match (self, current) {
            (Semantics::Exact, _) => Integration::Exact,
            (Semantics::Fuzzylite | Semantics::Fuzzylite6, Integration::Midpoint { cells }) => {
                Integration::Midpoint { cells }
            }
            (Semantics::Fuzzylite | Semantics::Fuzzylite6, _) => Integration::Midpoint {
                cells: FUZZYLITE_RESOLUTION,
            },
            (Semantics::Matlab, Integration::Samples { points }) => Integration::Samples { points },
            (Semantics::Matlab, _) => Integration::Samples {
                points: TOOLBOX_POINTS,
            },
            (Semantics::Octave, Integration::Trapezoid { points }) => {
                Integration::Trapezoid { points }
            }
            (Semantics::Octave, _) => Integration::Trapezoid {
                points: TOOLBOX_POINTS,
            },
        }
    }

    /// What an output without a `default` is when no rule fires into it: MATLAB's midpoint of
    /// the range, fuzzylite's NaN, Octave's NaN (its Mamdani centroid is 0/0; its Sugeno
    /// `evalfis` stops with an error), and for the exact semantics an error.
    pub fn no_rule_fired(self, range: [f64; 2]) -> Option<f64> {
        match self {
            Semantics::Exact => None,
            Semantics::Matlab => Some(0.5 * (range[0] + range[1])),
            Semantics::Fuzzylite | Semantics::Fuzzylite6 | Semantics::Octave => Some(f64::NAN),
        }
    }

    /// How output `o`'s activations of one term combine: its `aggregation`, except for a
    /// Takagi-Sugeno output under MATLAB's and fuzzylite 6.0's semantics, where every rule
    /// counts apart whatever the aggregation says (fuzzylite 7 groups a term's activations with
    /// it, Octave merges equal outputs with the `AggMethod`).
    pub(crate) fn aggregation_of(self, o: &OutputSpec) -> SNorm {
        match self {
            Semantics::Matlab | Semantics::Fuzzylite6 if o.defuzzifier.method.is_weighted() => {
                SNorm::Sum
            }
            Semantics::Matlab
            | Semantics::Exact
            | Semantics::Fuzzylite
            | Semantics::Fuzzylite6
            | Semantics::Octave => o.aggregation,
        }
    }

    /// Closer than this, fuzzylite's comparisons take two numbers for equal (its `macheps`);
    /// the others compare exactly.
    pub(crate) fn tolerance(self) -> f64 {
        match self {
            Semantics::Fuzzylite | Semantics::Fuzzylite6 => FUZZYLITE_THRESHOLD,
            Semantics::Exact | Semantics::Matlab | Semantics::Octave => 0.0,
        }
    }

    /// The activation from which a rule fires.
    fn firing_threshold(self) -> f64 {
        match self {
            Semantics::Fuzzylite | Semantics::Fuzzylite6 => FUZZYLITE_THRESHOLD,
            Semantics::Exact | Semantics::Matlab | Semantics::Octave => 0.0,
        }
    }
}

impl core::str::FromStr for Semantics {
    type Err = crate::error::Error;
    fn from_str(s: &str) -> crate::error::Result<Semantics> {
        Semantics::ALL
            .into_iter()
            .find(|m| m.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| {
                let names: Vec<String> = Semantics::ALL.iter().map(|m| m.name().into()).collect();
                crate::error::Error::Unsupported(alloc::format!(
                    "semantics `{s}` (known: {})",
                    crate::error::alternatives(&names)
                ))
            })
    }
}

/// fuzzylite's default resolution of an integral defuzzifier.
pub(crate) const FUZZYLITE_RESOLUTION: usize = 100;

/// How many points MATLAB's and Octave's `evalfis` sample an output's set at by default.
pub(crate) const TOOLBOX_POINTS: usize = 101;

/// A variable of either kind, as the code that treats inputs and outputs alike sees it.
#[derive(Clone, Copy, Debug)]
pub struct Variable<'a> {
    /// Its name.
    pub name: &'a str,
    /// Its range.
    pub range: [f64; 2],
    /// Its terms.
    pub terms: &'a [TermSpec],
    /// Whether it is an output.
    pub is_output: bool,
    /// Its position among the inputs, or among the outputs.
    pub index: usize,
}

impl EngineSpec {
    /// What output `o` is when no rule fires into it: its `default`, else the semantics' own
    /// ([`Semantics::no_rule_fired`]); `None` where that is an error.
    pub fn no_rule_value(&self, o: &OutputSpec) -> Option<f64> {
        o.default.or(self.semantics.no_rule_fired(o.range))
    }

    /// Every variable, inputs first, in order.
    pub fn variables(&self) -> impl Iterator<Item = Variable<'_>> {
        let input = self.inputs.iter().enumerate().map(|(index, v)| Variable {
            name: &v.name,
            range: v.range,
            terms: &v.terms,
            is_output: false,
            index,
        });
        let output = self.outputs.iter().enumerate().map(|(index, v)| Variable {
            name: &v.name,
            range: v.range,
            terms: &v.terms,
            is_output: true,
            index,
        });
        input.chain(output)
    }

    /// The variable named `name`.
    pub fn variable(&self, name: &str) -> Option<Variable<'_>> {
        self.variables().find(|v| v.name == name)
    }

    /// Evaluates as `semantics` says (see [`Semantics`]): every output defuzzified by an
    /// integral gets that tool's integration (fuzzylite keeps its resolution, MATLAB and Octave
    /// their number of points), and the rules that tool's firing rule.
    ///
    /// ```
    /// use fuzzy_core::{Integration, Semantics};
    /// let mut spec = fuzzy_core::io::yaml::parse(fuzzy_core::io::yaml::PAPER_TABLE1).unwrap();
    /// spec.use_semantics(Semantics::Octave);
    /// assert_eq!(spec.outputs[0].defuzzifier.integration, Integration::Trapezoid { points: 101 });
    /// ```
    pub fn use_semantics(&mut self, semantics: Semantics) {
        self.semantics = semantics;
        for o in &mut self.outputs {
            if !o.defuzzifier.method.is_weighted() {
                o.defuzzifier.integration = semantics.integration(o.defuzzifier.integration);
            }
        }
        self.rules.firing_threshold = semantics.firing_threshold();
    }

    /// Gives every output the defuzzifier `d`. fuzzylite's midpoint rule comes with its firing
    /// rule: with a `midpoint` integration, activations below 1e-6 do not fire either (as
    /// `fuzzy --defuzzifier` does).
    ///
    /// ```
    /// # let mut spec = fuzzy_core::io::yaml::parse(fuzzy_core::io::yaml::PAPER_TABLE1).unwrap();
    /// spec.use_defuzzifier("centroid-midpoint:100".parse().unwrap());
    /// assert_eq!(spec.rules.firing_threshold, 1e-6);
    /// ```
    pub fn use_defuzzifier(&mut self, d: Defuzzifier) {
        for o in &mut self.outputs {
            o.defuzzifier = d;
        }
        self.follow_integration(d.integration);
    }

    /// Integrates every output as fuzzylite does: the midpoint rule on `cells` cells (each
    /// output keeps its method), and its firing rule.
    pub fn use_fuzzylite_integration(&mut self, cells: usize) {
        let integration = Integration::Midpoint { cells };
        for o in &mut self.outputs {
            o.defuzzifier.integration = integration;
        }
        self.follow_integration(integration);
    }

    /// The firing rule that comes with an integration convention: fuzzylite's with its
    /// midpoint rule.
    fn follow_integration(&mut self, integration: Integration) {
        match integration {
            Integration::Midpoint { .. } => self.rules.firing_threshold = FUZZYLITE_THRESHOLD,
            Integration::Exact | Integration::Trapezoid { .. } | Integration::Samples { .. } => {}
        }
    }
}

/// fuzzylite's firing threshold: it compares activations with 0 to within 1e-6, so that a rule
/// fires only from 1e-6 on.
pub(crate) const FUZZYLITE_THRESHOLD: f64 = 1e-6;

/// What a consequent term of a weighted output (`weighted_average`, `weighted_sum`) is worth at
/// its activation `w`, as fuzzylite 7's `WeightedDefuzzifier` types say.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Inference {
    /// Takagi-Sugeno terms (constant, linear, function) their value, monotonic terms (ramp,
    /// sigmoid, s_shape, z_shape, concave) the point where they reach `w` (Tsukamoto); an
    /// output that mixes the two, or has another shape, is refused (fuzzylite 7 throws).
    #[default]
    Automatic,
    /// Every term its degree at `w`: a constant's value, a linear term's or a formula's value,
    /// any other shape's membership at `w`.
    TakagiSugeno,
    /// Every term the point where it reaches `w`; only monotonic terms.
    Tsukamoto,
}

impl Inference {
    fn is_automatic(&self) -> bool {
        *self == Inference::Automatic
    }
}

/// What an input does with a value outside its range.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutOfRange {
    /// Evaluate the memberships at the value as given (fuzzylite, MATLAB and Octave do this).
    #[default]
    AsGiven,
    /// Clamp the value to the range first.
    Clamp,
}

impl OutOfRange {
    fn is_default(&self) -> bool {
        *self == OutOfRange::AsGiven
    }
}

/// A linguistic term: a name and its membership function.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TermSpec {
    /// The term's name, e.g. `NB`.
    pub name: String,
    /// Its shape, written inline: `{ name: NB, type: gaussian, mean: -6, sigma: 0.85 }`.
    #[serde(flatten)]
    pub function: MembershipFunction,
}

/// An input variable.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InputSpec {
    /// The variable's name, e.g. `E`.
    pub name: String,
    /// The universe of discourse `[lo, hi]`, `lo < hi`.
    pub range: [f64; 2],
    /// What to do with values outside the range.
    #[serde(default, skip_serializing_if = "OutOfRange::is_default")]
    pub out_of_range: OutOfRange,
    /// A disabled input (fuzzylite's `enabled: false`) makes every proposition about it 0,
    /// whatever its hedges; it still takes a value. Default true.
    #[serde(default = "yes", skip_serializing_if = "is_true")]
    pub enabled: bool,
    /// The terms.
    pub terms: Vec<TermSpec>,
}

fn yes() -> bool {
    true
}

fn is_true(b: &bool) -> bool {
    *b
}

/// An output variable.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// The variable's name, e.g. `U`.
    pub name: String,
    /// The universe of discourse `[lo, hi]` over which the output set is defuzzified.
    pub range: [f64; 2],
    /// How the activated terms combine into one set (default `maximum`).
    #[serde(default)]
    pub aggregation: SNorm,
    /// How a number is read off the set (default `centroid`, exact).
    #[serde(default)]
    pub defuzzifier: Defuzzifier,
    /// With a weighted defuzzifier, what a term is worth ([`Inference`]; default `automatic`).
    #[serde(default, skip_serializing_if = "Inference::is_automatic")]
    pub inference: Inference,
    /// The value returned when no rule fires (NaN allowed); without one, the semantics' own
    /// (MATLAB the middle of the range, fuzzylite and Octave NaN) or, for `exact`, an error.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub default: Option<f64>,
    /// When no rule fires, keep the last finite value this output had in an earlier evaluation
    /// with the same scratch, if any, before falling back to `default` (fuzzylite's
    /// `lock-previous`).
    #[serde(default, skip_serializing_if = "is_false")]
    pub lock_previous: bool,
    /// Clamp the defuzzified value to the range (fuzzylite's `lock-range` on an output).
    #[serde(default, skip_serializing_if = "is_false")]
    pub lock_range: bool,
    /// A disabled output (fuzzylite's `enabled: false`) is not computed: it is NaN, no rule
    /// fires into it, and propositions about it are 0. Default true.
    #[serde(default = "yes", skip_serializing_if = "is_true")]
    pub enabled: bool,
    /// The terms.
    pub terms: Vec<TermSpec>,
}

fn is_false(b: &bool) -> bool {
    !*b
}

/// The rules and their operators.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RuleBaseSpec {
    /// The t-norm of `and` (default `minimum`).
    #[serde(default)]
    pub conjunction: TNorm,
    /// The s-norm of `or` (default `maximum`).
    #[serde(default)]
    pub disjunction: SNorm,
    /// How a rule's activation shapes its consequent term (default `minimum`, i.e. clipping).
    #[serde(default)]
    pub implication: TNorm,
    /// A rule whose activation is below this does not fire (default 0: every rule with a
    /// positive activation fires). fuzzylite uses 1e-6: set it to reproduce fuzzylite.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub firing_threshold: f64,
    /// Which rules fire and how strongly (fuzzylite's activation methods; default `general`:
    /// every rule, with its own activation).
    #[serde(default, skip_serializing_if = "Activation::is_general")]
    pub activation: Activation,
    /// Text rules: `if E is NB and EC is NB then U is PB`, with `or`, `not`, parentheses, hedges
    /// (`very`, `somewhat`, `extremely`, `seldom`, `any`) and `with WEIGHT`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub text: Vec<String>,
    /// Rule tables (two inputs, one output), expanded after the text rules.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub tables: Vec<RuleTableSpec>,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

/// A two-input rule table like the paper's Table 1: cell `(r, c)` is the output term of the rule
/// `if COLUMNS is column_terms[c] and ROWS is row_terms[r] then OUTPUT is cells[r][c]`.
/// A cell `-`, `~` (or empty) holds no rule.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RuleTableSpec {
    /// The input whose terms index the rows.
    pub rows: String,
    /// The input whose terms index the columns.
    pub columns: String,
    /// The output the cells name terms of.
    pub output: String,
    /// The row terms, top to bottom (default: all terms of `rows`, in order).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub row_terms: Option<Vec<String>>,
    /// The column terms, left to right (default: all terms of `columns`, in order).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub column_terms: Option<Vec<String>>,
    /// One list of output terms per row.
    pub cells: Vec<Vec<String>>,
}
