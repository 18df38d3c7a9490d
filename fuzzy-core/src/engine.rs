//! The engine: validated once from an [`EngineSpec`], then evaluated any number of times without
//! allocating.
//!
//! Evaluation runs in three steps: the input memberships, the rule activations (one t-norm fold
//! per rule; with max aggregation they reduce at once to one cut level per output term), and the
//! defuzzification of each output. The tables a grid integration needs (the terms sampled on the
//! grid and their prefix sums) are built here, once.

use crate::activation::{Activation, Rules};
use crate::aggregate::envelope::{Envelope, Implication, MomentSum, Piece, PieceSink};
use crate::aggregate::equal_width::{self, EqualWidth, Levels};
use crate::aggregate::grid::{Grid, GridSum};
use crate::aggregate::segment::Segments;
use crate::aggregate::{Activated, AggregatedSet};
use crate::defuzz::weighted::{self, TermValue, term_value};
use crate::defuzz::{Defuzzifier, Integration, Method, Reading, maxima};
use crate::error::{Error, Result};
use crate::math::{fmax, fmin};
use crate::membership::MembershipFunction;
use crate::norm::{SNorm, TNorm};
use crate::rule::program::{Names, Offsets, Op, Program, ProgramRule, RuleCode};
use crate::rule::{self, Rule, expanded_rules};
use crate::spec::{EngineSpec, OutOfRange};
use alloc::boxed::Box;
use alloc::format;
use alloc::string::{String, ToString};
use alloc::sync::Arc;
use alloc::vec;
use alloc::vec::Vec;

/// fuzzylite's firing threshold: it compares activations with 0 to within 1e-6.
pub const FUZZYLITE_THRESHOLD: f64 = 1e-6;

/// The largest grid (points times output terms) an output may tabulate.
const MAX_TABLE: usize = 20_000_000;

/// Samples per output range with which the quadrature looks for changes of formula.
const SAMPLES: usize = 64;

#[derive(Clone, Debug)]
struct Input {
    name: Arc<str>,
    lo: f64,
    hi: f64,
    clamp: bool,
    offset: usize,
    terms: Vec<MembershipFunction>,
    partition: Option<GaussianPartition>,
    /// The terms' means and `1/sigma`s when all are Gaussian (their logs are then exact and
    /// free), in blocks of [`GAUSS_BLOCK`] padded with zeros, so that the logs are computed a
    /// whole block at a time (the padding's logs land in the next input's slots before they
    /// are written, or in the spare slots of `Scratch::lmu`).
    gaussian: Option<Vec<GaussBlock>>,
}

/// Gaussian input terms are fuzzified this many at a time.
const GAUSS_BLOCK: usize = 8;

/// Up to [`GAUSS_BLOCK`] Gaussian terms (padded with zeros).
#[derive(Clone, Copy, Debug, Default)]
struct GaussBlock {
    means: [f64; GAUSS_BLOCK],
    inv_sigmas: [f64; GAUSS_BLOCK],
}

impl GaussBlock {
    /// `ln mu = -((x - mean) / sigma)^2 / 2` of each term: a fixed-size loop, which compiles
    /// to a few vector instructions.
    #[inline]
    fn logs(&self, x: f64) -> [f64; GAUSS_BLOCK] {
        core::array::from_fn(|k| {
            let t = (x - self.means[k]) * self.inv_sigmas[k];
            -0.5 * t * t
        })
    }
}

/// Gaussians of one width at equally spaced centres `m0 + k delta`: their degrees follow from
/// two exponentials, `g_{k+1} = g_k R q^k` with `R = exp(t0 d - d^2/2)` and `q = exp(-d^2)`.
#[derive(Clone, Copy, Debug)]
struct GaussianPartition {
    m0: f64,
    inv_sigma: f64,
    /// `delta / sigma`.
    d: f64,
    q: f64,
    last: f64,
}

impl GaussianPartition {
    fn detect(terms: &[MembershipFunction]) -> Option<GaussianPartition> {
        let mut ms = Vec::new();
        let mut sigma = None;
        for t in terms {
            match *t {
                MembershipFunction::Gaussian { mean, sigma: s } if sigma.is_none_or(|x| x == s) => {
                    sigma = Some(s);
                    ms.push(mean);
                }
                _ => return None,
            }
        }
        let sigma = sigma?;
        if ms.len() < 2 {
            return None;
        }
        let delta = ms[1] - ms[0];
        if !(delta > 0.0) {
            return None;
        }
        let scale = ms.iter().fold(0.0f64, |a, m| a.max(m.abs())).max(delta);
        if ms
            .iter()
            .enumerate()
            .any(|(k, m)| (m - (ms[0] + k as f64 * delta)).abs() > 1e-13 * scale)
        {
            return None;
        }
        let d = delta / sigma;
        Some(GaussianPartition {
            m0: ms[0],
            inv_sigma: 1.0 / sigma,
            d,
            q: crate::math::exp(-d * d),
            last: (ms.len() - 1) as f64 * d,
        })
    }

    /// Writes the degrees of `x`; `false` (nothing written) when `x` is too far out for the
    /// recurrence to stay accurate.
    #[inline]
    fn degrees(&self, x: f64, out: &mut [f64]) -> bool {
        let t0 = (x - self.m0) * self.inv_sigma;
        if !(t0.abs() <= 30.0 && (t0 - self.last).abs() <= 30.0) {
            return false;
        }
        let mut g = crate::math::exp(-0.5 * t0 * t0);
        let mut r = crate::math::exp(t0 * self.d - 0.5 * self.d * self.d);
        for o in out.iter_mut() {
            *o = g;
            g *= r;
            r *= self.q;
        }
        true
    }
}

#[derive(Clone, Debug)]
struct Output {
    name: Arc<str>,
    lo: f64,
    hi: f64,
    default: Option<f64>,
    aggregation: SNorm,
    defuzzifier: Defuzzifier,
    terms: Vec<MembershipFunction>,
    cut_offset: usize,
    /// Max aggregation: every rule reduces to a cut level per term.
    per_term: bool,
    /// The terms as elementary segments, when the envelope can be walked exactly.
    segments: Option<Vec<Segments>>,
    /// Gaussian terms of one width under min implication: the linear-time walk.
    equal_width: Option<EqualWidth>,
    /// The cuts stay logs until the walk needs one (all-Gaussian pair rules into an
    /// equal-width output whose centroid is walked): `Scratch::cuts` is not written.
    lazy_cuts: bool,
    grid: Option<Grid>,
    threshold: f64,
    /// A Takagi-Sugeno output: the value of each term at its activation.
    weighted: Option<Vec<TermValue>>,
    lock_previous: bool,
    lock_range: bool,
    enabled: bool,
}

/// The common rule `if A is a and B is b then O is o` (weight 1, min conjunction, max
/// aggregation): two membership indices and the flat index of the cut it raises.
#[derive(Clone, Copy, Debug)]
struct PairRule {
    a: u32,
    b: u32,
    cut: u32,
    threshold: f64,
}

/// The pair rules `start..end` all raise cut `cut`.
#[derive(Clone, Copy, Debug)]
struct PairGroup {
    start: u32,
    end: u32,
    /// Its entries of `Engine::pair_index`, `ceil((end - start) / 2)`.
    twos: u32,
    cut: u32,
    threshold: f64,
    /// `ln threshold` (`-inf` for 0), for outputs with `lazy_cuts`.
    ln_threshold: f64,
    /// The output's `lazy_cuts`.
    lazy: bool,
}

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
    pair_rules: Vec<PairRule>,
    pair_groups: Vec<PairGroup>,
    /// `[a0, b0, a1, b1]`: two pair rules of a group as `u8` (when `log_cuts`), compact and
    /// check-free, group after group; a group of odd size repeats its last rule (max is
    /// idempotent), so that its two running maxima need no remainder.
    pair_index: Vec<[u8; 4]>,
    conjunction: TNorm,
    disjunction: SNorm,
    implication: TNorm,
    activation: Activation,
    firing_threshold: f64,
    /// Every input is Gaussian and every rule a pair rule: the logs of the cuts come free from
    /// the logs of the memberships, and the envelope walk needs no `ln`.
    log_cuts: bool,
    /// Every rule is a pair rule and every output term has one: activation writes every cut
    /// (and, with `log_cuts`, its log), so nothing needs clearing first.
    sets_every_cut: bool,
    shape: ScratchShape,
}

/// The sizes a scratch needs for an engine.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct ScratchShape {
    n_mu: usize,
    n_cuts: usize,
    max_terms: usize,
    max_grid: usize,
    max_stack: usize,
    n_consequents: usize,
    n_inputs: usize,
    n_outputs: usize,
    n_rules: usize,
}

/// Reusable work space for [`Engine::evaluate`]; make one per thread with [`Engine::scratch`].
#[derive(Clone, Debug)]
pub struct Scratch {
    shape: ScratchShape,
    mu: Vec<f64>,
    /// `ln mu`, kept for Gaussian inputs when `Engine::log_cuts` (at most 256 terms, so that a
    /// `u8` index needs no bounds check in the rule loop; then room for a block's padding).
    lmu: Box<[f64; 256 + GAUSS_BLOCK]>,
    stack: Vec<f64>,
    cuts: Vec<f64>,
    /// `ln cuts`, when `Engine::log_cuts`.
    lcuts: Vec<f64>,
    acts: Vec<(u32, u32, f64)>,
    env: Envelope,
    buf: Vec<f64>,
    kinks: Vec<f64>,
    quad: Vec<(f64, f64)>,
    pieces: Vec<Piece>,
    /// The inputs as evaluated (clamped where the input says so).
    xs: Vec<f64>,
    /// The outputs of the last evaluation (NaN before the first), which formulas read.
    values: Vec<f64>,
    /// Each output's last finite value, for `lock_previous`.
    previous: Vec<f64>,
    /// Rule activations, for the activation methods that look at all rules first.
    rule_acts: Vec<f64>,
}

struct NameTable<'a> {
    spec: &'a EngineSpec,
}

impl Names for NameTable<'_> {
    fn input(&self, name: &str) -> Option<usize> {
        self.spec.inputs.iter().position(|v| v.name == name)
    }
    fn input_term(&self, input: usize, term: &str) -> Option<usize> {
        self.spec.inputs[input]
            .terms
            .iter()
            .position(|t| t.name == term)
    }
    fn output(&self, name: &str) -> Option<usize> {
        self.spec.outputs.iter().position(|v| v.name == name)
    }
    fn output_term(&self, output: usize, term: &str) -> Option<usize> {
        self.spec.outputs[output]
            .terms
            .iter()
            .position(|t| t.name == term)
    }
    fn enabled(&self, output: bool, i: usize) -> bool {
        if output {
            self.spec.outputs.get(i).is_none_or(|v| v.enabled)
        } else {
            self.spec.inputs.get(i).is_none_or(|v| v.enabled)
        }
    }
}

fn param(path: String, message: impl Into<String>) -> Error {
    Error::Parameter {
        path,
        message: message.into(),
    }
}

fn check_name(path: &str, name: &str) -> Result<()> {
    let ok = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_alphanumeric() || c == '_' || c == '.')
        && !name.chars().next().is_some_and(|c| c.is_ascii_digit())
        && !rule::is_reserved(name);
    if ok {
        Ok(())
    } else {
        Err(param(
            path.to_string(),
            format!("`{name}` is not a usable name (letters, digits, `_`, `.`; not a keyword)"),
        ))
    }
}

fn check_range(path: &str, r: [f64; 2]) -> Result<()> {
    if !(r[0].is_finite() && r[1].is_finite()) || r[0] >= r[1] {
        return Err(param(
            format!("{path}.range"),
            format!("must be finite with lo < hi, got [{}, {}]", r[0], r[1]),
        ));
    }
    Ok(())
}

fn check_terms(path: &str, terms: &[crate::spec::TermSpec]) -> Result<()> {
    if terms.is_empty() {
        return Err(param(
            format!("{path}.terms"),
            "a variable needs at least one term",
        ));
    }
    for (i, t) in terms.iter().enumerate() {
        let tp = format!("{path}.terms[{i}] ({})", t.name);
        check_name(&tp, &t.name)?;
        if terms[..i].iter().any(|u| u.name == t.name) {
            return Err(param(tp, "duplicate term name"));
        }
        t.function
            .validate()
            .map_err(|m| param(format!("{tp} {}", t.function.kind()), m))?;
    }
    Ok(())
}

impl Engine {
    /// Validates and compiles a specification. Every problem is reported with its place.
    pub fn new(spec: EngineSpec) -> Result<Engine> {
        if spec.inputs.is_empty() || spec.outputs.is_empty() {
            return Err(param(
                "engine".into(),
                "needs at least one input and one output",
            ));
        }
        // Variables.
        let mut all_names: Vec<&str> = Vec::new();
        let mut inputs = Vec::new();
        let mut n_mu = 0;
        for (i, v) in spec.inputs.iter().enumerate() {
            let path = format!("inputs[{i}] ({})", v.name);
            check_name(&path, &v.name)?;
            if all_names.contains(&v.name.as_str()) {
                return Err(param(path, "duplicate variable name"));
            }
            all_names.push(&v.name);
            check_range(&path, v.range)?;
            check_terms(&path, &v.terms)?;
            refuse_consequents(&path, &v.terms, "inputs need membership functions")?;
            inputs.push(Input {
                name: Arc::from(v.name.as_str()),
                lo: v.range[0],
                hi: v.range[1],
                clamp: v.out_of_range == OutOfRange::Clamp,
                offset: n_mu,
                terms: v.terms.iter().map(|t| t.function.clone()).collect(),
                partition: None,
                gaussian: None,
            });
            if let Some(last) = inputs.last_mut() {
                last.partition = GaussianPartition::detect(&last.terms);
                last.gaussian = last
                    .terms
                    .iter()
                    .map(|t| match *t {
                        MembershipFunction::Gaussian { mean, sigma } => Some((mean, 1.0 / sigma)),
                        _ => None,
                    })
                    .collect::<Option<Vec<(f64, f64)>>>()
                    .map(|g| {
                        g.chunks(GAUSS_BLOCK)
                            .map(|c| {
                                let mut b = GaussBlock::default();
                                for (k, &(m, inv)) in c.iter().enumerate() {
                                    (b.means[k], b.inv_sigmas[k]) = (m, inv);
                                }
                                b
                            })
                            .collect()
                    });
            }
            n_mu += v.terms.len();
        }
        let implication = spec.rules.implication;
        let ft = spec.rules.firing_threshold;
        if !(0.0..1.0).contains(&ft) {
            return Err(param(
                "rules.firing_threshold".into(),
                format!("must be in [0, 1), got {ft}"),
            ));
        }
        let mut outputs = Vec::new();
        let mut n_cuts = 0;
        for (i, v) in spec.outputs.iter().enumerate() {
            let path = format!("outputs[{i}] ({})", v.name);
            check_name(&path, &v.name)?;
            if all_names.contains(&v.name.as_str()) {
                return Err(param(path, "duplicate variable name"));
            }
            all_names.push(&v.name);
            check_range(&path, v.range)?;
            check_terms(&path, &v.terms)?;
            if let Some(d) = v.default {
                if d.is_infinite() {
                    return Err(param(format!("{path}.default"), "must be finite or NaN"));
                }
            }
            outputs.push(build_output(
                &path,
                v,
                &spec,
                implication,
                spec.rules.firing_threshold,
                n_cuts,
            )?);
            n_cuts += v.terms.len();
        }
        // Rules.
        let names = NameTable { spec: &spec };
        let input_offsets: Vec<usize> = inputs.iter().map(|i| i.offset).collect();
        let output_offsets: Vec<usize> = outputs.iter().map(|o| o.cut_offset).collect();
        let offsets = Offsets {
            inputs: &input_offsets,
            outputs: &output_offsets,
        };
        spec.rules.activation.validate()?;
        let texts = expanded_rules(&spec)?;
        if texts.is_empty() {
            return Err(param("rules".into(), "the rule base has no rules"));
        }
        let mut program = Program::new();
        let mut pair_rules = Vec::new();
        let mut compiled = Vec::with_capacity(texts.len());
        let mut rules = Vec::with_capacity(texts.len());
        for (index, text) in texts.into_iter().enumerate() {
            let parsed = rule::parse_rule(&text).map_err(|e| Error::RuleSyntax {
                index,
                rule: text.clone(),
                position: e.position,
                message: e.message,
            })?;
            compiled.push(RuleCode::new(index, &text, &parsed, &names, &offsets)?);
            rules.push((text, parsed));
        }
        // Rules that read outputs, and activation methods other than `general`, need the rules
        // evaluated one by one in their order.
        let ordered =
            spec.rules.activation.is_ordered() || compiled.iter().any(RuleCode::reads_outputs);
        for code in compiled {
            // `L L And` into a per-term output: the pair fast path.
            if let ([Op::Load(a), Op::Load(b), Op::And], [(o, t)], false, true) = (
                code.ops.as_slice(),
                code.consequents.as_slice(),
                ordered,
                code.plain(),
            ) {
                let out = &outputs[*o as usize];
                if code.weight == 1.0 && out.per_term && spec.rules.conjunction == TNorm::Minimum {
                    pair_rules.push(PairRule {
                        a: *a,
                        b: *b,
                        cut: (out.cut_offset + *t as usize) as u32,
                        threshold: out.threshold,
                    });
                    continue;
                }
            }
            program.push(code);
        }
        let log_cuts =
            program.rules.is_empty() && n_mu <= 256 && inputs.iter().all(|i| i.gaussian.is_some());
        for out in &mut outputs {
            out.lazy_cuts = log_cuts
                && out.equal_width.is_some()
                && out.defuzzifier.method == Method::Centroid
                && !matches!(out.defuzzifier.integration, Integration::Trapezoid { .. });
        }
        let lazy_cut = |cut: u32| {
            outputs.iter().any(|o| {
                o.lazy_cuts
                    && (o.cut_offset..o.cut_offset + o.terms.len()).contains(&(cut as usize))
            })
        };
        pair_rules.sort_by_key(|r| r.cut);
        let mut pair_groups: Vec<PairGroup> = Vec::new();
        for (i, r) in pair_rules.iter().enumerate() {
            match pair_groups.last_mut() {
                Some(g) if g.cut == r.cut => g.end = i as u32 + 1,
                _ => pair_groups.push(PairGroup {
                    start: i as u32,
                    end: i as u32 + 1,
                    twos: 0,
                    cut: r.cut,
                    threshold: r.threshold,
                    ln_threshold: if r.threshold > 0.0 {
                        crate::math::ln(r.threshold)
                    } else {
                        f64::NEG_INFINITY
                    },
                    lazy: lazy_cut(r.cut),
                }),
            }
        }
        let mut pair_index = Vec::new();
        for g in &mut pair_groups {
            let rules = &pair_rules[g.start as usize..g.end as usize];
            let ab = |r: &PairRule| [r.a.min(255) as u8, r.b.min(255) as u8];
            for two in rules.chunks(2) {
                let ([a0, b0], [a1, b1]) = (ab(&two[0]), ab(&two[two.len() - 1]));
                pair_index.push([a0, b0, a1, b1]);
            }
            g.twos = rules.len().div_ceil(2) as u32;
        }
        let shape = ScratchShape {
            n_mu,
            n_cuts,
            max_terms: outputs.iter().map(|o| o.terms.len()).max().unwrap_or(0),
            max_grid: outputs
                .iter()
                .filter_map(|o| o.grid.as_ref().map(|g| g.n))
                .max()
                .unwrap_or(0),
            max_stack: program.max_stack,
            n_consequents: program.consequent_count(),
            n_inputs: inputs.len(),
            n_outputs: outputs.len(),
            n_rules: program.rules.len(),
        };
        Ok(Engine {
            log_cuts,
            sets_every_cut: program.rules.is_empty() && pair_groups.len() == n_cuts,
            activation: spec.rules.activation,
            firing_threshold: spec.rules.firing_threshold,
            conjunction: spec.rules.conjunction,
            disjunction: spec.rules.disjunction,
            implication,
            spec,
            inputs,
            outputs,
            rules,
            program,
            pair_rules,
            pair_groups,
            pair_index,
            shape,
        })
    }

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
        spec.rules.firing_threshold = FUZZYLITE_THRESHOLD;
        for o in &mut spec.outputs {
            o.defuzzifier.integration = Integration::Midpoint { cells };
        }
        Engine::new(spec)
    }

    /// Work space sized for this engine.
    pub fn scratch(&self) -> Scratch {
        let ScratchShape {
            n_mu,
            n_cuts,
            max_terms,
            max_grid,
            max_stack,
            n_consequents,
            n_inputs,
            n_outputs,
            n_rules,
        } = self.shape;
        Scratch {
            shape: self.shape,
            mu: vec![0.0; n_mu],
            lmu: Box::new([0.0; 256 + GAUSS_BLOCK]),
            lcuts: vec![0.0; n_cuts],
            stack: Vec::with_capacity(max_stack + 1),
            cuts: vec![0.0; n_cuts],
            acts: Vec::with_capacity(n_consequents),
            env: Envelope::with_capacity(max_terms),
            buf: vec![0.0; max_grid],
            kinks: Vec::with_capacity(2 * (4 * max_terms + SAMPLES + 2)),
            quad: Vec::with_capacity(128),
            pieces: Vec::with_capacity(8 * max_terms * max_terms + 16),
            xs: vec![0.0; n_inputs],
            values: vec![f64::NAN; n_outputs],
            previous: vec![f64::NAN; n_outputs],
            rule_acts: vec![0.0; n_rules],
        }
    }

    /// Whether a scratch was made for an engine of this shape (its buffers cannot grow).
    #[inline]
    fn fits(&self, s: &Scratch) -> bool {
        s.shape == self.shape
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
        if inputs.len() != self.inputs.len() {
            return Err(Error::Arity {
                what: "inputs",
                expected: self.inputs.len(),
                got: inputs.len(),
            });
        }
        if outputs.len() != self.outputs.len() {
            return Err(Error::Arity {
                what: "outputs",
                expected: self.outputs.len(),
                got: outputs.len(),
            });
        }
        if !self.fits(scratch) {
            *scratch = self.scratch();
        }
        let s = scratch;
        for (i, (v, &x0)) in self.inputs.iter().zip(inputs).enumerate() {
            if !x0.is_finite() {
                return Err(Error::NonFiniteInput {
                    variable: v.name.clone(),
                    value: x0,
                });
            }
            let x = if v.clamp {
                fmin(fmax(x0, v.lo), v.hi)
            } else {
                x0
            };
            s.xs[i] = x;
            if self.log_cuts {
                // All Gaussian: the logs of the degrees are exact and cost no exp; the rules
                // work on them, and only the cuts are exponentiated.
                if let Some(blocks) = &v.gaussian {
                    for (b, block) in blocks.iter().enumerate() {
                        let at = v.offset + b * GAUSS_BLOCK;
                        let Some(out) = s.lmu.get_mut(at..at + GAUSS_BLOCK) else {
                            break;
                        };
                        out.copy_from_slice(&block.logs(x));
                    }
                }
                continue;
            }
            let mu = &mut s.mu[v.offset..v.offset + v.terms.len()];
            if !v.partition.is_some_and(|p| p.degrees(x, mu)) {
                for (m, mf) in mu.iter_mut().zip(&v.terms) {
                    *m = mf.degree(x);
                }
            }
        }
        self.activate(s);
        for (o, y) in outputs.iter_mut().enumerate() {
            let out = &self.outputs[o];
            if !out.enabled {
                s.values[o] = f64::NAN;
                *y = f64::NAN;
                continue;
            }
            let mut v = match self.defuzzify(o, s) {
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
            *y = v;
        }
        Ok(())
    }

    /// Evaluates and returns the outputs in a new vector (allocates; for scripts and tests).
    pub fn eval(&self, inputs: &[f64]) -> Result<Vec<f64>> {
        let mut out = vec![0.0; self.outputs.len()];
        let mut s = self.scratch();
        self.evaluate(inputs, &mut out, &mut s)?;
        Ok(out)
    }

    fn activate(&self, s: &mut Scratch) {
        if !self.sets_every_cut {
            s.cuts.fill(0.0);
            s.lcuts.fill(f64::NEG_INFINITY);
        }
        s.acts.clear();
        let mu: &[f64] = &s.mu;
        // Pair rules are sorted by the cut they raise: each cut is a running max in a register.
        let (lmu, cuts, lcuts): (&[f64; 256 + GAUSS_BLOCK], &mut [f64], &mut [f64]) =
            (&s.lmu, &mut s.cuts, &mut s.lcuts);
        if self.log_cuts {
            let mut rest = &self.pair_index[..];
            for g in &self.pair_groups {
                // exp is monotone: the max of the mins of the logs is the log of the cut. A
                // rule below the threshold never decides the max unless every rule is below it.
                let Some((pairs, tail)) = rest.split_at_checked(g.twos as usize) else {
                    break;
                };
                rest = tail;
                // Two running maxima, to halve the chain of dependent max instructions.
                let (mut l0, mut l1) = (f64::NEG_INFINITY, f64::NEG_INFINITY);
                for &[a0, b0, a1, b1] in pairs {
                    l0 = fmax(l0, fmin(lmu[a0 as usize], lmu[b0 as usize]));
                    l1 = fmax(l1, fmin(lmu[a1 as usize], lmu[b1 as usize]));
                }
                let lbest = fmax(l0, l1);
                let cut = g.cut as usize;
                if g.lazy {
                    // Compared in the log domain, except within rounding of the threshold.
                    let fires = if (lbest - g.ln_threshold).abs() > 1e-9 {
                        lbest > g.ln_threshold
                    } else {
                        crate::math::exp(lbest) >= g.threshold
                    };
                    lcuts[cut] = if fires { lbest } else { f64::NEG_INFINITY };
                    cuts[cut] = f64::NAN;
                } else {
                    let best = crate::math::exp(lbest);
                    (cuts[cut], lcuts[cut]) = if best >= g.threshold {
                        (best, lbest)
                    } else {
                        (0.0, f64::NEG_INFINITY)
                    };
                }
            }
        } else {
            for g in &self.pair_groups {
                let mut best = 0.0;
                for r in &self.pair_rules[g.start as usize..g.end as usize] {
                    let v = fmin(mu[r.a as usize], mu[r.b as usize]);
                    if v >= g.threshold {
                        best = fmax(best, v);
                    }
                }
                cuts[g.cut as usize] = best;
            }
        }
        let threshold = self.firing_threshold;
        self.activation
            .run(&mut EngineRules { engine: self, s }, |a| {
                a > 0.0 && a >= threshold
            });
    }

    /// A rule's activation: its antecedent times its weight.
    #[inline]
    fn rule_activation(&self, r: &ProgramRule, s: &mut Scratch) -> f64 {
        self.program.activation(
            r,
            &s.mu,
            &s.cuts,
            &mut s.stack,
            self.conjunction,
            self.disjunction,
        )
    }

    /// Fires a rule with activation `a` into its consequents' cuts (and, for aggregations other
    /// than max, into the list of activated terms).
    #[inline]
    fn trigger(&self, r: &ProgramRule, a: f64, s: &mut Scratch) {
        if !(a > 0.0) {
            return;
        }
        for (&(o, t), hedges) in self.program.consequents(r) {
            let out = &self.outputs[o as usize];
            // Consequent hedges change the activation the term receives (as fuzzylite).
            let a = hedges.iter().rev().fold(a, |v, h| h.apply(v));
            if !(a > 0.0) || a < out.threshold {
                continue;
            }
            let c = &mut s.cuts[out.cut_offset + t as usize];
            if out.per_term {
                *c = fmax(*c, a);
            } else {
                *c = out.aggregation.apply(*c, a);
                if out.weighted.is_none() && s.acts.len() < s.acts.capacity() {
                    s.acts.push((o, t, a));
                }
            }
        }
    }

    /// A Takagi-Sugeno output: `sum(w z) / sum(w)` (or `sum(w z)`) over the fired terms.
    fn weighted(&self, o: usize, values: &[TermValue], s: &Scratch) -> Option<f64> {
        let out = &self.outputs[o];
        let weighting = match out.defuzzifier.method.reading() {
            Reading::Weighted(w) => w,
            _ => return None,
        };
        weighted::value(
            weighting,
            &out.terms,
            values,
            &s.cuts[out.cut_offset..out.cut_offset + out.terms.len()],
            &s.xs,
            &s.values,
        )
    }

    /// The output's value, `None` when no rule fired or the set has no value (an empty set).
    fn defuzzify(&self, o: usize, s: &mut Scratch) -> Option<f64> {
        let out = &self.outputs[o];
        if let Some(values) = &out.weighted {
            return self.weighted(o, values, s).filter(|v| !v.is_infinite());
        }
        let nt = out.terms.len();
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
        let cuts = &cuts[out.cut_offset..out.cut_offset + nt];
        let lcuts = if self.log_cuts {
            Some(&lcuts[out.cut_offset..out.cut_offset + nt])
        } else {
            None
        };
        let set = AggregatedSet {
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
        let fired = if out.lazy_cuts {
            lcuts.is_some_and(|l| l.iter().any(|&lc| lc >= equal_width::LOG_TINY))
        } else {
            set.fired()
        };
        if !fired {
            return None;
        }
        let how = match self.implication {
            TNorm::Product => Implication::Scale,
            _ => Implication::Clip,
        };
        let value = match (
            out.defuzzifier.method.reading(),
            out.defuzzifier.integration,
        ) {
            (Reading::Centroid, Integration::Exact) => {
                let (m0, m1) = match walk(out, env, cuts, lcuts, how, MomentSum::default()) {
                    Some(sum) => (sum.m0, sum.m1),
                    None => set.quadrature((out.lo, out.hi), kinks, quad, SAMPLES),
                };
                ratio(m1, m0)
            }
            (Reading::Centroid, integration) => {
                let Some(g) = &out.grid else {
                    return None;
                };
                let (mut m0, mut m1);
                let sum = GridSum::new(g, out.lo, out.hi);
                // Walk the envelope when the shapes allow it (constant cost in the grid size);
                // else sum the tabulated grid.
                if let Some(ew) = &out.equal_width {
                    let mut sum = sum;
                    let levels = levels(out, cuts, lcuts);
                    ew.visible_terms(env, levels, (out.lo, out.hi), |v| sum.term(v));
                    (m0, m1) = (sum.m0, sum.m1);
                } else if let Some(sum) = walk(out, env, cuts, lcuts, how, sum) {
                    (m0, m1) = (sum.m0, sum.m1);
                } else {
                    let e = &mut buf[..g.n];
                    set.fill_grid(g, e);
                    (m0, m1) = (0.0, 0.0);
                    for (v, x) in e.iter().zip(&g.xs) {
                        m0 += v;
                        m1 += v * x;
                    }
                }
                if let Integration::Trapezoid { .. } = integration {
                    let n = g.n;
                    let (e0, e1) = (set.grid_value(g, 0), set.grid_value(g, n - 1));
                    m0 -= 0.5 * (e0 + e1);
                    m1 -= 0.5 * (e0 * g.xs[0] + e1 * g.xs[n - 1]);
                }
                ratio(m1, m0)
            }
            (reading @ (Reading::Bisector | Reading::Maxima(_)), Integration::Exact) => {
                pieces.clear();
                walk(out, env, cuts, lcuts, how, &mut *pieces)?;
                match reading {
                    Reading::Maxima(which) => maxima::exact_maxima(which, pieces),
                    _ => maxima::exact_bisector(pieces),
                }
            }
            (reading @ (Reading::Bisector | Reading::Maxima(_)), _) => {
                let Some(g) = &out.grid else {
                    return None;
                };
                let e = &mut buf[..g.n];
                set.fill_grid(g, e);
                match reading {
                    Reading::Maxima(which) => maxima::grid_maxima(which, e, &g.xs),
                    _ => maxima::grid_bisector(e, &g.xs, out.lo, out.hi),
                }
            }
            // Takagi-Sugeno outputs have no set (read by `weighted` above).
            (Reading::Weighted(_), _) => None,
        };
        value.filter(|v| v.is_finite())
    }
}

/// The engine's rules over one evaluation's scratch, as the activation methods run them.
struct EngineRules<'a> {
    engine: &'a Engine,
    s: &'a mut Scratch,
}

impl Rules for EngineRules<'_> {
    #[inline]
    fn len(&self) -> usize {
        self.engine.program.rules.len()
    }
    #[inline]
    fn activation(&mut self, i: usize) -> f64 {
        self.engine
            .rule_activation(&self.engine.program.rules[i], self.s)
    }
    #[inline]
    fn fire(&mut self, i: usize, a: f64) {
        self.engine
            .trigger(&self.engine.program.rules[i], a, self.s)
    }
    #[inline]
    fn memo(&mut self) -> &mut [f64] {
        &mut self.s.rule_acts
    }
}

/// Walks the envelope of the output's activated terms into `sink` and returns it, if their
/// shapes allow it. `lcuts` are read instead of `cuts` for outputs with `lazy_cuts`.
#[inline]
fn walk<S: PieceSink>(
    out: &Output,
    env: &mut Envelope,
    cuts: &[f64],
    lcuts: Option<&[f64]>,
    how: Implication,
    mut sink: S,
) -> Option<S> {
    if let Some(ew) = &out.equal_width {
        return Some(ew.walk(env, levels(out, cuts, lcuts), (out.lo, out.hi), sink));
    }
    let segs = out.segments.as_ref()?;
    if !env.build(segs, cuts, how, out.lo, out.hi) {
        return None;
    }
    for p in &env.pieces {
        sink.piece(p);
    }
    Some(sink)
}

/// The levels an equal-width walk reads: the cuts, their logs, or both.
fn levels<'a>(out: &Output, cuts: &'a [f64], lcuts: Option<&'a [f64]>) -> Levels<'a> {
    match lcuts {
        Some(l) if out.lazy_cuts => Levels::Logs(l),
        Some(logs) => Levels::Both { cuts, logs },
        None => Levels::Cuts(cuts),
    }
}

fn ratio(m1: f64, m0: f64) -> Option<f64> {
    if m0 > 0.0 { Some(m1 / m0) } else { None }
}

/// An error for the first Takagi-Sugeno consequent (linear, formula) among `terms`, which may
/// only stand in the outputs of a weighted defuzzifier.
fn refuse_consequents(path: &str, terms: &[crate::spec::TermSpec], hint: &str) -> Result<()> {
    match terms
        .iter()
        .enumerate()
        .find(|(_, t)| t.function.is_consequent())
    {
        Some((k, t)) => Err(param(
            format!("{path}.terms[{k}] ({})", t.name),
            format!(
                "a `{}` term is a Takagi-Sugeno consequent: {hint}",
                t.function.kind()
            ),
        )),
        None => Ok(()),
    }
}

fn build_output(
    path: &str,
    v: &crate::spec::OutputSpec,
    spec: &EngineSpec,
    implication: TNorm,
    threshold: f64,
    cut_offset: usize,
) -> Result<Output> {
    let terms: Vec<MembershipFunction> = v.terms.iter().map(|t| t.function.clone()).collect();
    let per_term = v.aggregation == SNorm::Maximum;
    let (weighted, segments, grid, equal_width) = if v.defuzzifier.method.is_weighted() {
        let values = v
            .terms
            .iter()
            .enumerate()
            .map(|(k, t)| {
                term_value(
                    &format!("{path}.terms[{k}] ({})", t.name),
                    &t.function,
                    spec,
                )
            })
            .collect::<Result<Vec<TermValue>>>()?;
        (Some(values), None, None, None)
    } else {
        refuse_consequents(
            path,
            &v.terms,
            "use `defuzzifier: weighted_average` (or weighted_sum)",
        )?;
        let (segments, grid, equal_width) = mamdani_tables(path, v, &terms, per_term, implication)?;
        (None, segments, grid, equal_width)
    };
    Ok(Output {
        equal_width,
        lazy_cuts: false,
        name: Arc::from(v.name.as_str()),
        lo: v.range[0],
        hi: v.range[1],
        default: v.default,
        aggregation: v.aggregation,
        defuzzifier: v.defuzzifier,
        terms,
        cut_offset,
        per_term,
        segments,
        grid,
        threshold,
        weighted,
        lock_previous: v.lock_previous,
        lock_range: v.lock_range,
        enabled: v.enabled,
    })
}

/// What a Mamdani output's defuzzifier reads: the terms as segments (when the envelope can be
/// walked exactly), the sampled grid (grid integrations), the equal-width walk's tables.
#[allow(clippy::type_complexity)]
fn mamdani_tables(
    path: &str,
    v: &crate::spec::OutputSpec,
    terms: &[MembershipFunction],
    per_term: bool,
    implication: TNorm,
) -> Result<(Option<Vec<Segments>>, Option<Grid>, Option<EqualWidth>)> {
    let mut segments = None;
    if per_term && matches!(implication, TNorm::Minimum | TNorm::Product) {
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
    if d.method != Method::Centroid && d.integration == Integration::Exact && segments.is_none() {
        return Err(param(
            format!("{path}.defuzzifier"),
            format!(
                "`{d}` needs a grid for these terms and operators (exact form only for Gaussian or piecewise-linear terms with max aggregation and min/product implication): use e.g. `{d}-midpoint:1000`"
            ),
        ));
    }
    let grid = match d.integration.points() {
        None => None,
        Some(n) => {
            if n.saturating_mul(terms.len()) > MAX_TABLE {
                return Err(param(
                    format!("{path}.defuzzifier"),
                    format!(
                        "{n} points is more than this engine tabulates ({MAX_TABLE} points x terms)"
                    ),
                ));
            }
            Some(Grid::new(d.integration, v.range[0], v.range[1], n, terms))
        }
    };
    let equal_width = if segments.is_some() && implication == TNorm::Minimum {
        let gs: Option<Vec<(f64, f64)>> = terms
            .iter()
            .map(|t| match *t {
                MembershipFunction::Gaussian { mean, sigma } => Some((mean, sigma)),
                _ => None,
            })
            .collect();
        gs.and_then(|g| EqualWidth::new(&g, v.range[0], v.range[1]))
    } else {
        None
    };
    Ok((segments, grid, equal_width))
}

#[cfg(test)]
impl Engine {
    /// The centroid of output 0 by adaptive quadrature alone (no envelope walk), for tests.
    fn centroid_by_quadrature(&self, inputs: &[f64]) -> Option<f64> {
        let mut s = self.scratch();
        let mut out = vec![0.0; self.outputs.len()];
        self.evaluate(inputs, &mut out, &mut s).ok()?;
        let nt = self.outputs[0].terms.len();
        let cuts: Vec<f64> = if self.outputs[0].lazy_cuts {
            s.lcuts[..nt]
                .iter()
                .map(|&l| {
                    if l >= equal_width::LOG_TINY {
                        crate::math::exp(l)
                    } else {
                        0.0
                    }
                })
                .collect()
        } else {
            s.cuts[..nt].to_vec()
        };
        let mut kinks = Vec::with_capacity(20_000);
        let o = &self.outputs[0];
        let set = AggregatedSet {
            terms: &o.terms,
            implication: self.implication,
            activated: Activated::PerTerm(&cuts),
        };
        let (m0, m1) = set.quadrature((o.lo, o.hi), &mut kinks, &mut s.quad, 4096);
        ratio(m1, m0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn shapes(gauss: bool) -> impl Strategy<Value = MembershipFunction> {
        use MembershipFunction as M;
        let g = prop_oneof![
            (-4f64..4.0, 0.1f64..2.0).prop_map(|(mean, sigma)| M::Gaussian { mean, sigma }),
            (-4f64..4.0, 0.1f64..2.0, -4f64..4.0, 0.1f64..2.0).prop_map(
                |(mean1, sigma1, mean2, sigma2)| M::Gaussian2 {
                    mean1,
                    sigma1,
                    mean2,
                    sigma2
                }
            ),
            (0.05f64..0.9).prop_map(|value| M::Constant { value }),
        ]
        .boxed();
        let l = prop_oneof![
            (-4f64..4.0, 0f64..3.0, 0f64..3.0).prop_map(|(a, d1, d2)| M::Triangle {
                a,
                b: a + d1,
                c: a + d1 + d2 + 0.05
            }),
            (-4f64..4.0, 0f64..2.0, 0f64..2.0, 0f64..2.0).prop_map(|(a, d1, d2, d3)| {
                M::Trapezoid {
                    a,
                    b: a + d1,
                    c: a + d1 + d2,
                    d: a + d1 + d2 + d3,
                }
            }),
            (-4f64..4.0, 0.1f64..3.0).prop_map(|(start, w)| M::Rectangle {
                start,
                end: start + w
            }),
            (0.05f64..0.9).prop_map(|value| M::Constant { value }),
        ]
        .boxed();
        let family = if gauss { g } else { l };
        // Now and then a term with a height (fuzzylite's), through the same walks.
        prop_oneof![
            3 => family.clone(),
            1 => (family, 0.2f64..1.0).prop_map(|(f, height)| M::Scaled {
                height,
                function: Box::new(f),
            }),
        ]
        .boxed()
    }

    /// An engine whose cuts are the input memberships of `x`: rule k maps term k to term k.
    fn engine(outs: &[MembershipFunction], implication: TNorm) -> Engine {
        engine_with(outs, implication, false)
    }

    /// With `pair`, every rule also asks `z is one` (a second Gaussian input), so that all rules
    /// are pair rules and the cuts stay logs for the walk.
    fn engine_with(outs: &[MembershipFunction], implication: TNorm, pair: bool) -> Engine {
        use crate::spec::*;
        let terms: Vec<TermSpec> = outs
            .iter()
            .enumerate()
            .map(|(i, f)| TermSpec {
                name: format!("t{i}"),
                function: f.clone(),
            })
            .collect();
        let ins: Vec<TermSpec> = (0..outs.len())
            .map(|i| TermSpec {
                name: format!("t{i}"),
                function: MembershipFunction::Gaussian {
                    mean: i as f64 - 2.0,
                    sigma: 0.7,
                },
            })
            .collect();
        let and_z = if pair { " and z is one" } else { "" };
        let text = (0..outs.len())
            .map(|i| format!("if x is t{i}{and_z} then y is t{i}"))
            .collect();
        let mut inputs = vec![InputSpec {
            name: "x".into(),
            range: [-5.0, 5.0],
            out_of_range: OutOfRange::AsGiven,
            enabled: true,
            terms: ins,
        }];
        if pair {
            inputs.push(InputSpec {
                name: "z".into(),
                range: [-5.0, 5.0],
                out_of_range: OutOfRange::AsGiven,
                enabled: true,
                terms: vec![TermSpec {
                    name: "one".into(),
                    function: MembershipFunction::Gaussian {
                        mean: 0.0,
                        sigma: 1.5,
                    },
                }],
            });
        }
        Engine::new(EngineSpec {
            name: "t".into(),
            description: String::new(),
            inputs,
            outputs: vec![OutputSpec {
                name: "y".into(),
                range: [-5.0, 5.0],
                aggregation: SNorm::Maximum,
                defuzzifier: Defuzzifier::EXACT_CENTROID,
                default: None,
                lock_previous: false,
                lock_range: false,
                enabled: true,
                terms,
            }],
            rules: RuleBaseSpec {
                conjunction: TNorm::Minimum,
                disjunction: SNorm::Maximum,
                implication,
                firing_threshold: 0.0,
                activation: Default::default(),
                text,
                tables: vec![],
            },
        })
        .unwrap()
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

        /// The envelope walk (closed form between exact crossings) agrees with brute-force
        /// adaptive quadrature of max_k T(c_k, mu_k(x)), for both shape families and both
        /// implications.
        #[test]
        fn walk_matches_quadrature(
            outs in any::<bool>().prop_flat_map(|g| prop::collection::vec(shapes(g), 1..6)),
            product in any::<bool>(),
            x in -3f64..3.0,
        ) {
            let e = engine(&outs, if product { TNorm::Product } else { TNorm::Minimum });
            prop_assert!(e.outputs[0].segments.is_some());
            let walked = e.eval(&[x]).unwrap()[0];
            let quad = e.centroid_by_quadrature(&[x]).unwrap();
            prop_assert!((walked - quad).abs() < 1e-9, "walk {walked} vs quadrature {quad}: {outs:?}, x = {x}");
        }

        /// The equal-width walk agrees with quadrature on uniform and non-uniform centres.
        #[test]
        fn equal_width_walk_matches_quadrature(
            means in prop::collection::vec(-5f64..5.0, 1..8),
            sigma in 0.2f64..2.0,
            x in -3f64..3.0,
        ) {
            let outs: Vec<MembershipFunction> = means.iter().map(|&mean| MembershipFunction::Gaussian { mean, sigma }).collect();
            let e = engine(&outs, TNorm::Minimum);
            prop_assert!(e.outputs[0].equal_width.is_some());
            let walked = e.eval(&[x]).unwrap()[0];
            let quad = e.centroid_by_quadrature(&[x]).unwrap();
            prop_assert!((walked - quad).abs() < 1e-9, "walk {walked} vs quadrature {quad}: {means:?}, sigma {sigma}, x = {x}");
        }

        /// The same with pair rules, whose cuts reach the walk as logs and are exponentiated
        /// only where a piece needs them; `z` moves every cut below 1.
        #[test]
        fn equal_width_walk_from_logs_matches_quadrature(
            means in prop::collection::vec(-5f64..5.0, 1..8),
            sigma in 0.2f64..2.0,
            x in -3f64..3.0,
            z in -4f64..4.0,
        ) {
            let outs: Vec<MembershipFunction> = means.iter().map(|&mean| MembershipFunction::Gaussian { mean, sigma }).collect();
            let e = engine_with(&outs, TNorm::Minimum, true);
            prop_assert!(e.outputs[0].lazy_cuts);
            let walked = e.eval(&[x, z]).unwrap()[0];
            let quad = e.centroid_by_quadrature(&[x, z]).unwrap();
            prop_assert!((walked - quad).abs() < 1e-9, "walk {walked} vs quadrature {quad}: {means:?}, sigma {sigma}, x = {x}, z = {z}");
        }
    }

    fn assert_send_sync<T: Send + Sync>() {}

    /// A rule fires when its activation equals the firing threshold and not when it is one
    /// ulp below it, whether the cuts stay logs (midpoint) or are exponentiated (trapezoid).
    #[test]
    fn the_firing_threshold_is_exact_on_both_cut_paths() {
        let yaml = |threshold: f64, defuzzifier: &str| {
            format!(
                "name: t
inputs:
  - {{ name: a, range: [-3, 3], terms: [{{ name: A, type: gaussian, mean: 0, sigma: 0.7 }}] }}
  - {{ name: b, range: [-3, 3], terms: [{{ name: B, type: gaussian, mean: 0, sigma: 0.7 }}] }}
outputs:
  - name: y
    range: [-3, 3]
    defuzzifier: {defuzzifier}
    terms:
      - {{ name: L, type: gaussian, mean: -1, sigma: 0.5 }}
      - {{ name: R, type: gaussian, mean: 1, sigma: 0.5 }}
rules:
  firing_threshold: {threshold:e}
  text: [\"if a is A and b is B then y is R\"]
"
            )
        };
        let a = 1.3;
        let t = (a - 0.0) * (1.0 / 0.7);
        let activation = crate::math::exp(-0.5 * t * t);
        for defuzzifier in ["centroid-midpoint:100", "centroid-trapezoid:101"] {
            let at = Engine::from_yaml_str(&yaml(activation, defuzzifier)).unwrap();
            assert!(at.outputs[0].lazy_cuts == defuzzifier.contains("midpoint"));
            assert!(
                at.eval(&[a, 0.0]).is_ok(),
                "{defuzzifier}: fires at the threshold"
            );
            let above = f64::from_bits(activation.to_bits() + 1);
            let over = Engine::from_yaml_str(&yaml(above, defuzzifier)).unwrap();
            assert!(
                matches!(over.eval(&[a, 0.0]), Err(Error::NoRuleFired { .. })),
                "{defuzzifier}: does not fire one ulp below the threshold"
            );
        }
    }

    #[test]
    fn engine_and_scratch_are_send_and_sync() {
        assert_send_sync::<Engine>();
        assert_send_sync::<Scratch>();
    }
}
