//! Tuning an engine to data: RMSE on a training set, the engine kept that does best on a
//! checking set (as MATLAB's `anfis` returns its checking FIS), by one of argmin's optimisers.
//!
//! - `hybrid` (ANFIS's rule): the consequents by least squares for every premise, the premise
//!   by L-BFGS on the exact gradient: on an engine in ANFIS's form ([`crate::anfis`]), or on
//!   any Takagi-Sugeno engine [`crate::sugeno`] differentiates, also under the constraints.
//! - `lbfgs`: L-BFGS with More-Thuente line search on every selected parameter, with the exact
//!   gradient for an ANFIS engine, a Mamdani engine's exact centroid ([`crate::mamdani`]) and a
//!   general Takagi-Sugeno output ([`crate::sugeno`]), central finite differences otherwise
//!   (said in the outcome).
//! - `anfis`: MATLAB's `anfis` epoch by epoch: the consequents by least squares, the premise
//!   by steepest descent with Jang's step-size rule ([`crate::jang`]), on an engine in ANFIS's
//!   form, without constraints (it steps in the parameters themselves).
//! - `nelder-mead`, `pso`, `cma-es`: derivative-free, on any engine and any parameter selection
//!   (CMA-ES from the `cmaes` crate: argmin has none).
//!
//! Widths, sigmas and slopes are tuned as their logarithms, so they stay positive.

use crate::activations::Work as ExactWork;
use crate::anfis::{Anfis, Work};
use crate::data::Samples;
use crate::error::{Error, Result};
use crate::exact::Exact;
use crate::jang::JangDescent;
use crate::params::{Constraints, Layout, Selection};
use crate::sugeno::Sugeno;
use argmin::core::observers::{Observe, ObserverMode};
use argmin::core::{CostFunction, Executor, Gradient, KV, State};
use argmin::solver::linesearch::MoreThuenteLineSearch;
use argmin::solver::neldermead::NelderMead;
use argmin::solver::particleswarm::{Particle, ParticleSwarm};
use argmin::solver::quasinewton::LBFGS;
use cmaes::{CMAESOptions, DVector};
use fuzzy_core::{Engine, EngineSpec};
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

/// An optimiser.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// L-BFGS (argmin), More-Thuente line search.
    Lbfgs,
    /// Nelder-Mead simplex (argmin).
    NelderMead,
    /// Particle swarm (argmin), seeded.
    Pso,
    /// ANFIS's hybrid rule: least squares for the consequents, L-BFGS for the premise.
    Hybrid,
    /// MATLAB's `anfis` itself: least squares for the consequents, steepest descent for the
    /// premise with Jang's step-size rule ([`JangDescent`]), one epoch per iteration.
    Anfis,
    /// CMA-ES (the `cmaes` crate), seeded, one generation per iteration, the population
    /// evaluated on every core.
    CmaEs,
}

impl Method {
    /// Every method with its CLI name.
    pub const ALL: [(&'static str, Method); 6] = [
        ("lbfgs", Method::Lbfgs),
        ("nelder-mead", Method::NelderMead),
        ("pso", Method::Pso),
        ("hybrid", Method::Hybrid),
        ("anfis", Method::Anfis),
        ("cma-es", Method::CmaEs),
    ];

    /// Whether the consequents are fitted by least squares at every premise.
    fn fits_consequents(self) -> bool {
        match self {
            Method::Hybrid | Method::Anfis => true,
            Method::Lbfgs | Method::NelderMead | Method::Pso | Method::CmaEs => false,
        }
    }
}

/// How the gradient was had.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GradientKind {
    /// Analytic, of the engine's own function ([`Anfis::check`] or [`Exact::check`] held on
    /// the data).
    Exact,
    /// Central finite differences (the engine is not one whose gradient is known here).
    FiniteDifferences,
    /// None: a derivative-free method.
    None,
}

/// What to tune and how.
#[derive(Clone, Debug)]
pub struct Options {
    /// The optimiser.
    pub method: Method,
    /// The most iterations.
    pub iterations: usize,
    /// The seed of the particle swarm.
    pub seed: u64,
    /// The parameters (`all`, or patterns as [`Selection::parse`] reads them); `hybrid` and an
    /// ANFIS `lbfgs` tune every premise and consequent parameter.
    pub params: String,
    /// Constraints of the partition (order of centres, shared widths, symmetry): applied by
    /// `lbfgs` (finite differences), `nelder-mead` and `pso` through the engine.
    pub constraints: Constraints,
    /// Early stopping: end the run when the checking error (the training error without a
    /// checking set) has not improved for this many iterations.
    pub patience: Option<u64>,
}

/// One iteration's errors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// The iteration (0: the start).
    pub iteration: u64,
    /// RMSE on the training set.
    pub rmse_train: f64,
    /// RMSE on the checking set.
    pub rmse_check: Option<f64>,
}

/// The result of tuning.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The tuned engine (with a checking set: the one with the least checking error).
    pub spec: EngineSpec,
    /// Its RMSE on the training set.
    pub rmse_train: f64,
    /// Its RMSE on the checking set.
    pub rmse_check: Option<f64>,
    /// `rmse_check` over the standard deviation of the checking targets.
    pub ndei_check: Option<f64>,
    /// Iterations run.
    pub iterations: u64,
    /// Whether early stopping ended the run.
    pub stopped_early: bool,
    /// Each iteration's errors, in order.
    pub history: Vec<Step>,
    /// How the gradient was had.
    pub gradient: GradientKind,
    /// How many parameters were tuned.
    pub parameters: usize,
    /// The method that ran (another than the one asked for when the engine has no gradient).
    pub method: Method,
    /// Why the method differs from the one asked for, if it does.
    pub note: Option<String>,
}

/// A cost for argmin: RMSE on the training data as a function of the tuned vector.
trait Model: Send + Sync {
    /// The training RMSE at `z` (infinite where the engine is refused).
    fn rmse(&self, z: &[f64], data: &Samples) -> f64;
    /// The gradient of the training RMSE at `z`.
    fn gradient(&self, z: &[f64], data: &Samples) -> Vec<f64>;
    /// The engine at `z`.
    fn spec(&self, z: &[f64]) -> Result<EngineSpec>;
    /// Parameters fitted at every `z` besides it (the hybrid rule's consequents).
    fn fitted(&self) -> usize {
        0
    }
}

/// ANFIS: `z` is the premise (logarithms where positive), then the consequents unless hybrid.
struct AnfisModel {
    model: Anfis,
    positive: Vec<bool>,
    hybrid: bool,
    /// The data the hybrid rule fits the consequents to (always the training set, also when
    /// the error is measured on the checking set).
    train: Arc<Samples>,
}

impl AnfisModel {
    /// The model at `z` (the consequents fitted to the training set when hybrid).
    fn at(&self, z: &[f64]) -> Result<Anfis> {
        let np = self.model.premise_len();
        let premise: Vec<f64> = z[..np]
            .iter()
            .zip(&self.positive)
            .map(|(v, &pos)| if pos { v.exp() } else { *v })
            .collect();
        let mut m = self.model.clone();
        m.set_premise(&premise);
        if self.hybrid {
            m.fit_consequents(&self.train)?;
        } else {
            m.set_consequents(&z[np..]);
        }
        Ok(m)
    }

    fn start(&self) -> Vec<f64> {
        let mut z: Vec<f64> = self
            .model
            .premise()
            .iter()
            .zip(&self.positive)
            .map(|(v, &pos)| if pos { v.ln() } else { *v })
            .collect();
        if !self.hybrid {
            z.extend(self.model.consequents());
        }
        z
    }
}

impl Model for AnfisModel {
    fn rmse(&self, z: &[f64], data: &Samples) -> f64 {
        match self.at(z) {
            Ok(m) => {
                let r = m.rmse(data);
                if r.is_finite() { r } else { f64::INFINITY }
            }
            Err(_) => f64::INFINITY,
        }
    }

    fn gradient(&self, z: &[f64], data: &Samples) -> Vec<f64> {
        let np = self.model.premise_len();
        let Ok(m) = self.at(z) else {
            return vec![0.0; z.len()];
        };
        let mut gp = vec![0.0; np];
        let mut gc = vec![0.0; m.consequent_len()];
        let mse = m.mse_gradient(data, &mut gp, &mut gc, &mut Work::default());
        let rmse = mse.sqrt().max(1e-300);
        // d rmse = d mse / (2 rmse); a positive parameter p = exp(z): dp/dz = p. With the
        // consequents at their least-squares optimum (hybrid), their gradient is zero and the
        // premise gradient at fixed consequents is the total one.
        let premise = m.premise();
        let mut g: Vec<f64> = gp
            .iter()
            .zip(&premise)
            .zip(&self.positive)
            .map(|((g, p), &pos)| g / (2.0 * rmse) * if pos { *p } else { 1.0 })
            .collect();
        if !self.hybrid {
            g.extend(gc.iter().map(|g| g / (2.0 * rmse)));
        }
        g
    }

    fn spec(&self, z: &[f64]) -> Result<EngineSpec> {
        self.at(z)?.to_spec()
    }

    fn fitted(&self) -> usize {
        if self.hybrid {
            self.model.consequent_len()
        } else {
            0
        }
    }
}

/// Any engine: `z` is the selection's values (logarithms where positive), the RMSE computed by
/// fuzzy-core; the gradient exact for an engine [`Exact`] differentiates (`exact`), by central
/// differences otherwise.
struct EngineModel {
    spec: EngineSpec,
    selection: Selection,
    layout: Layout,
    exact: bool,
}

impl EngineModel {
    fn values(&self, z: &[f64]) -> Vec<f64> {
        self.layout.values(&self.selection, z)
    }

    fn start(&self) -> Vec<f64> {
        self.layout
            .free(&self.selection, &self.selection.values(&self.spec))
    }
}

impl Model for EngineModel {
    fn rmse(&self, z: &[f64], data: &Samples) -> f64 {
        let Ok(spec) = self.spec(z) else {
            return f64::INFINITY;
        };
        let Ok(engine) = Engine::new(spec) else {
            return f64::INFINITY;
        };
        let r = rmse(&engine, data);
        if r.is_finite() { r } else { f64::INFINITY }
    }

    /// Exact where the engine is one [`Exact`] differentiates, else central differences, the
    /// parameters shared out over every core (each component is computed alone, so the result
    /// does not depend on the number of threads).
    fn gradient(&self, z: &[f64], data: &Samples) -> Vec<f64> {
        if self.exact {
            let g = self.spec(z).ok().and_then(|spec| {
                exact_rmse_gradient(&spec, &self.selection, &self.layout, z, data)
            });
            if let Some(g) = g {
                return g;
            }
        }
        central_differences(self, z, data)
    }

    fn spec(&self, z: &[f64]) -> Result<EngineSpec> {
        self.selection.apply(&self.spec, &self.values(z))
    }
}

/// The hybrid rule on a Takagi-Sugeno engine in general form ([`Sugeno`]: any conjunction the
/// exact gradient covers, several rules into a term, under the partition constraints): `z` is
/// the premise's free vector, the consequents are fitted by least squares at every premise,
/// and the gradient is the premise's at those consequents (their own is zero there).
struct HybridModel {
    spec: EngineSpec,
    premise: Selection,
    layout: Layout,
    consequents: usize,
    train: Arc<Samples>,
}

impl HybridModel {
    fn fitted(&self, z: &[f64]) -> Result<EngineSpec> {
        let x = self.layout.values(&self.premise, z);
        Sugeno::fit_consequents(&self.premise.apply(&self.spec, &x)?, &self.train)
    }
}

impl Model for HybridModel {
    fn rmse(&self, z: &[f64], data: &Samples) -> f64 {
        let Some(engine) = self.fitted(z).ok().and_then(|s| Engine::new(s).ok()) else {
            return f64::INFINITY;
        };
        let r = rmse(&engine, data);
        if r.is_finite() { r } else { f64::INFINITY }
    }

    /// Exact; by central differences of the fitted model where the exact one is refused (a
    /// set not walked, a slope that is not finite).
    fn gradient(&self, z: &[f64], data: &Samples) -> Vec<f64> {
        self.fitted(z)
            .ok()
            .and_then(|spec| exact_rmse_gradient(&spec, &self.premise, &self.layout, z, data))
            .unwrap_or_else(|| central_differences(self, z, data))
    }

    fn spec(&self, z: &[f64]) -> Result<EngineSpec> {
        self.fitted(z)
    }

    fn fitted(&self) -> usize {
        self.consequents
    }
}

/// The exact gradient of the RMSE over `data` with respect to the free vector `z` of
/// `layout`, for `spec` (the engine at `z`) and the parameters `selection` (`None` where the
/// engine is refused or not differentiated): the rows in blocks of 64 over the cores, their
/// sums added in order, so the result does not depend on the number of threads.
fn exact_rmse_gradient(
    spec: &EngineSpec,
    selection: &Selection,
    layout: &Layout,
    z: &[f64],
    data: &Samples,
) -> Option<Vec<f64>> {
    let model = Exact::new(spec, selection).ok()?;
    let n = selection.len();
    let rows: Vec<(&[f64], &[f64])> = data.rows().collect();
    let blocks: Vec<Option<(f64, Vec<f64>)>> = rows
        .par_chunks(64)
        .map(|block| {
            let (mut work, mut g) = (ExactWork::default(), vec![0.0; n]);
            let (mut sse, mut gx) = (0.0, vec![0.0; n]);
            let mut out = [0.0];
            for (x, t) in block {
                let e = match model.value_and_gradient(x, &mut g, &mut work).ok()? {
                    Some(y) => {
                        let e = y - t[0];
                        gx.iter_mut().zip(&g).for_each(|(a, d)| *a += e * d);
                        e
                    }
                    // No rule fired: the default value, which no parameter moves.
                    None => {
                        let mut scratch = model.engine().scratch();
                        model.engine().evaluate(x, &mut out, &mut scratch).ok()?;
                        out[0] - t[0]
                    }
                };
                sse += e * e;
            }
            Some((sse, gx))
        })
        .collect();
    let (mut sse, mut gx) = (0.0, vec![0.0; n]);
    for (s, g) in blocks.into_iter().collect::<Option<Vec<_>>>()? {
        sse += s;
        gx.iter_mut().zip(&g).for_each(|(a, d)| *a += d);
    }
    // d rmse = sum e dy / (N rmse).
    let rmse = (sse / rows.len().max(1) as f64).sqrt().max(1e-300);
    let scale = 1.0 / (rows.len().max(1) as f64 * rmse);
    gx.iter_mut().for_each(|g| *g *= scale);
    // A slope that is not finite (an activation at a monotonic term's end) is no gradient.
    let gz = layout.pullback(selection, z, &gx);
    gz.iter().all(|g| g.is_finite()).then_some(gz)
}

/// `model`'s RMSE gradient at `z` by central differences, the parameters shared out over
/// every core (each component computed alone, so the result does not depend on the number of
/// threads); a component whose difference is not finite (a refused engine) is 0.
fn central_differences(model: &(impl Model + ?Sized), z: &[f64], data: &Samples) -> Vec<f64> {
    (0..z.len())
        .into_par_iter()
        .map_init(
            || z.to_vec(),
            |z, i| {
                let x = z[i];
                let h = 1e-6 * x.abs().max(1e-3);
                z[i] = x + h;
                let up = model.rmse(z, data);
                z[i] = x - h;
                let down = model.rmse(z, data);
                z[i] = x;
                let g = (up - down) / (2.0 * h);
                if g.is_finite() { g } else { 0.0 }
            },
        )
        .collect()
}

/// The RMSE of `engine`'s outputs over `data` (NaN where a point is refused), the rows
/// evaluated in order through the batch path (`Engine::evaluate_batch`, the numbers of one
/// evaluation per row, bit for bit), 1024 at a time.
pub fn rmse(engine: &Engine, data: &Samples) -> f64 {
    const CHUNK: usize = 1024;
    let (ni, no) = (engine.input_count(), engine.output_count());
    if data.inputs.len() != ni {
        return f64::NAN;
    }
    let mut scratch = engine.scratch();
    let (mut xs, mut ys) = (vec![vec![0.0; CHUNK]; ni], vec![vec![0.0; CHUNK]; no]);
    let rows: Vec<(&[f64], &[f64])> = data.rows().collect();
    let mut sse = 0.0;
    for chunk in rows.chunks(CHUNK) {
        let m = chunk.len();
        for (k, (x, _)) in chunk.iter().enumerate() {
            for (column, &v) in xs.iter_mut().zip(x.iter()) {
                column[k] = v;
            }
        }
        let inputs: Vec<&[f64]> = xs.iter().map(|c| &c[..m]).collect();
        let mut outputs: Vec<&mut [f64]> = ys.iter_mut().map(|c| &mut c[..m]).collect();
        if engine
            .evaluate_batch(&inputs, &mut outputs, &mut scratch)
            .is_err()
        {
            return f64::NAN;
        }
        for (k, (_, t)) in chunk.iter().enumerate() {
            sse += ys
                .iter()
                .zip(t.iter())
                .map(|(y, t)| (y[k] - t).powi(2))
                .sum::<f64>();
        }
    }
    (sse / (data.len() * data.outputs.len().max(1)) as f64).sqrt()
}

/// argmin's view of a model and its training data. Once `stop` is set (early stopping), every
/// call fails with [`STOPPED`], which ends argmin's run.
struct Problem {
    model: Arc<dyn Model>,
    data: Arc<Samples>,
    stop: Arc<AtomicBool>,
}

/// The error that ends a run stopped early.
const STOPPED: &str = "stopped early";

impl Problem {
    fn go_on(&self) -> std::result::Result<(), argmin::core::Error> {
        if self.stop.load(Ordering::Relaxed) {
            return Err(argmin::core::Error::msg(STOPPED));
        }
        Ok(())
    }
}

impl CostFunction for Problem {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, z: &Vec<f64>) -> std::result::Result<f64, argmin::core::Error> {
        self.go_on()?;
        Ok(self.model.rmse(z, &self.data))
    }
}

impl Gradient for Problem {
    type Param = Vec<f64>;
    type Gradient = Vec<f64>;
    fn gradient(&self, z: &Vec<f64>) -> std::result::Result<Vec<f64>, argmin::core::Error> {
        self.go_on()?;
        Ok(self.model.gradient(z, &self.data))
    }
}

/// A solver's current point, whatever its state holds.
trait Position {
    fn position(&self) -> &[f64];
}

impl Position for Vec<f64> {
    fn position(&self) -> &[f64] {
        self
    }
}

impl Position for Particle<Vec<f64>, f64> {
    fn position(&self) -> &[f64] {
        &self.position
    }
}

/// What the observer records: every iteration's errors, and the best point (by the checking
/// error when there is a checking set, else by the training error).
struct Track {
    history: Vec<Step>,
    best: Option<(f64, Vec<f64>)>,
    /// The iteration of the best point.
    best_at: u64,
}

struct Tracker {
    track: Arc<Mutex<Track>>,
    model: Arc<dyn Model>,
    check: Option<Arc<Samples>>,
    progress: Arc<dyn Fn(&Step) + Send + Sync>,
    patience: Option<u64>,
    stop: Arc<AtomicBool>,
}

impl<I> Observe<I> for Tracker
where
    I: State<Float = f64>,
    I::Param: Position,
{
    fn observe_iter(
        &mut self,
        state: &I,
        _kv: &KV,
    ) -> std::result::Result<(), argmin::core::Error> {
        let Some(z) = state.get_best_param().map(|p| p.position().to_vec()) else {
            return Ok(());
        };
        // The best point's cost is its training RMSE: the solver has computed it already.
        self.record(state.get_iter(), state.get_best_cost(), z);
        Ok(())
    }
}

impl Tracker {
    /// Records iteration `iteration`, whose best point so far is `z` at training RMSE
    /// `rmse_train`; sets `stop` when the patience has run out.
    fn record(&mut self, iteration: u64, rmse_train: f64, z: Vec<f64>) {
        let rmse_check = self.check.as_ref().map(|c| self.model.rmse(&z, c));
        let step = Step {
            iteration,
            rmse_train,
            rmse_check,
        };
        (self.progress)(&step);
        let score = rmse_check.unwrap_or(rmse_train);
        if let Ok(mut t) = self.track.lock() {
            t.history.push(step);
            if t.best.as_ref().is_none_or(|(s, _)| score < *s) {
                t.best = Some((score, z));
                t.best_at = step.iteration;
            }
            if self
                .patience
                .is_some_and(|p| step.iteration >= t.best_at + p)
            {
                self.stop.store(true, Ordering::Relaxed);
            }
        }
    }
}

/// Tunes `spec` to `train` (checking on `check` if given); `progress` hears every iteration.
pub fn tune(
    spec: &EngineSpec,
    train: &Samples,
    check: Option<&Samples>,
    options: &Options,
    progress: Arc<dyn Fn(&Step) + Send + Sync>,
) -> Result<Outcome> {
    if train.is_empty() {
        return Err(Error::Data("no training data".into()));
    }
    if !(1..=100_000).contains(&options.iterations) {
        return Err(Error::Setting(format!(
            "--iterations {}: must be 1 to 100000",
            options.iterations
        )));
    }
    if train.inputs.len() != spec.inputs.len() || train.outputs.len() != spec.outputs.len() {
        return Err(Error::Data(format!(
            "the data have {} input and {} output columns, the engine {} inputs and {} outputs",
            train.inputs.len(),
            train.outputs.len(),
            spec.inputs.len(),
            spec.outputs.len()
        )));
    }
    if let Some(c) = check {
        if c.inputs.len() != train.inputs.len() || c.outputs.len() != train.outputs.len() {
            return Err(Error::Data(
                "the checking data's columns are not the training data's".into(),
            ));
        }
    }
    let engine = Engine::new(spec.clone())?;
    // ANFIS's form, and only where it evaluates as the engine does.
    let anfis = Anfis::from_spec(spec).and_then(|m| m.check(&engine, train).map(|()| m));
    let anfis_failed = anfis.is_err();
    let constrained = options.constraints.any();
    // Outputs without a gradient to follow: L-BFGS would stall on their plateaus, so a
    // derivative-free method runs instead, and the outcome says so.
    let no_gradient = spec.outputs.iter().find_map(|o| {
        let d = o.defuzzifier;
        let maxima = matches!(
            d.method,
            fuzzy_core::Method::SmallestOfMaximum
                | fuzzy_core::Method::MeanOfMaximum
                | fuzzy_core::Method::LargestOfMaximum
        );
        let grid = !d.method.is_weighted() && d.integration != fuzzy_core::Integration::Exact;
        (maxima || grid).then(|| {
            format!(
                "output `{}` is read by {d} ({}): no gradient to follow",
                o.name,
                if maxima { "maxima" } else { "a grid sum" }
            )
        })
    });
    let (method, note) = match (options.method, &no_gradient) {
        (Method::Lbfgs, Some(why)) => (
            Method::NelderMead,
            Some(format!("lbfgs asked, nelder-mead run: {why}")),
        ),
        (m, _) => (m, None),
    };
    let name = Method::ALL
        .iter()
        .find(|(_, m)| *m == method)
        .map_or("?", |(n, _)| n);
    if constrained && method == Method::Anfis {
        return Err(Error::Setting(format!(
            "--method {name}: the partition constraints are applied by hybrid, lbfgs, nelder-mead, pso and cma-es"
        )));
    }
    let (model, start, gradient): (Arc<dyn Model>, Vec<f64>, GradientKind) = match (method, anfis) {
        (Method::Anfis, Err(e)) => {
            return Err(Error::Setting(format!("--method {name}: {e}")));
        }
        // Outside ANFIS's form, or under constraints: the general hybrid rule.
        (Method::Hybrid, _) if constrained || anfis_failed => {
            let hybrid = |why: String| Error::Setting(format!("--method hybrid: {why}"));
            let premise = Selection::parse(spec, &options.params)?.side(false);
            if premise.is_empty() {
                return Err(hybrid(
                    "--params selects no input term parameter (the consequents are fitted)".into(),
                ));
            }
            let layout = premise.layout(spec, options.constraints)?;
            let fitted = Sugeno::fit_consequents(spec, train).map_err(|e| hybrid(e.to_string()))?;
            Exact::new(&fitted, &premise)
                .and_then(|m| m.check(train.rows().map(|(x, _)| x)))
                .map_err(|e| hybrid(e.to_string()))?;
            let m = HybridModel {
                spec: spec.clone(),
                layout,
                consequents: Selection::parse(spec, "all")?.side(true).len(),
                premise,
                train: Arc::new(train.clone()),
            };
            let z = m.layout.free(&m.premise, &m.premise.values(spec));
            (Arc::new(m), z, GradientKind::Exact)
        }
        (Method::Hybrid | Method::Lbfgs | Method::Anfis, Ok(model)) if !constrained => {
            // MATLAB's rule steps in the parameters themselves; the others in the
            // logarithms of the positive ones.
            let positive = match method {
                Method::Anfis => vec![false; model.premise_len()],
                _ => model.premise_positive(),
            };
            let m = AnfisModel {
                positive,
                hybrid: method.fits_consequents(),
                model,
                train: Arc::new(train.clone()),
            };
            let z = m.start();
            (Arc::new(m), z, GradientKind::Exact)
        }
        (method, _) => {
            let selection = Selection::parse(spec, &options.params)?;
            let layout = selection.layout(spec, options.constraints)?;
            // The exact gradient where the engine is in the form and the model's
            // activations are the engine's on the training data.
            let exact = method == Method::Lbfgs
                && Exact::new(spec, &selection)
                    .and_then(|m| m.check(train.rows().map(|(x, _)| x)))
                    .is_ok();
            let m = EngineModel {
                spec: spec.clone(),
                selection,
                layout,
                exact,
            };
            let z = m.start();
            let g = match (method, exact) {
                (Method::Lbfgs, true) => GradientKind::Exact,
                (Method::Lbfgs, false) => GradientKind::FiniteDifferences,
                _ => GradientKind::None,
            };
            (Arc::new(m), z, g)
        }
    };
    let train = Arc::new(train.clone());
    let check = check.map(|c| Arc::new(c.clone()));
    let track = Arc::new(Mutex::new(Track {
        history: Vec::new(),
        best: None,
        best_at: 0,
    }));
    let stop = Arc::new(AtomicBool::new(false));
    let tracker = || Tracker {
        track: track.clone(),
        model: model.clone(),
        check: check.clone(),
        progress: progress.clone(),
        patience: options.patience,
        stop: stop.clone(),
    };
    let problem = Problem {
        model: model.clone(),
        data: train.clone(),
        stop: stop.clone(),
    };
    let first = Step {
        iteration: 0,
        rmse_train: model.rmse(&start, &train),
        rmse_check: check.as_ref().map(|c| model.rmse(&start, c)),
    };
    if let Ok(mut t) = track.lock() {
        t.history.push(first);
        t.best = Some((first.rmse_check.unwrap_or(first.rmse_train), start.clone()));
    }
    let iters = options.iterations as u64;
    let failed = |e: argmin::core::Error| Error::Model(format!("optimiser: {e}"));
    // A run ended by early stopping is not a failure: its iterations are the observer's.
    let ended = |r: std::result::Result<u64, argmin::core::Error>| match r {
        Ok(n) => Ok(n),
        Err(_) if stop.load(Ordering::Relaxed) => Ok(track
            .lock()
            .map(|t| t.history.last().map_or(0, |s| s.iteration))
            .unwrap_or(0)),
        Err(e) => Err(failed(e)),
    };
    let iterations = match method {
        Method::Lbfgs | Method::Hybrid => {
            let solver = LBFGS::new(MoreThuenteLineSearch::new(), 20)
                .with_tolerance_grad(1e-12)
                .map_err(failed)?
                .with_tolerance_cost(0.0)
                .map_err(failed)?;
            ended(
                Executor::new(problem, solver)
                    .configure(|s| s.param(start.clone()).max_iters(iters))
                    .add_observer(tracker(), ObserverMode::Always)
                    .run()
                    .map(|r| r.state().get_iter()),
            )?
        }
        Method::Anfis => ended(
            Executor::new(problem, JangDescent::default())
                .configure(|s| s.param(start.clone()).max_iters(iters))
                .add_observer(tracker(), ObserverMode::Always)
                .run()
                .map(|r| r.state().get_iter()),
        )?,
        Method::CmaEs => {
            let objective = {
                let (model, train) = (model.clone(), train.clone());
                move |x: &DVector<f64>| model.rmse(x.as_slice(), &train)
            };
            // One step size for every coordinate: 5 % of their mean magnitude, as Nelder-Mead's
            // first simplex is 5 % of each.
            let mean = start.iter().map(|v| v.abs()).sum::<f64>() / start.len().max(1) as f64;
            let mut solver = CMAESOptions::new(start.clone(), 0.05 * mean.max(0.1))
                .seed(options.seed)
                .max_generations(options.iterations)
                .build(objective)
                .map_err(|e| Error::Setting(format!("--method cma-es: {e:?}")))?;
            let mut tracker = tracker();
            loop {
                let end = solver.next_parallel();
                if let Some(best) = solver.overall_best_individual() {
                    let generation = solver.generation() as u64;
                    tracker.record(generation, best.value, best.point.as_slice().to_vec());
                }
                if end.is_some() || stop.load(Ordering::Relaxed) {
                    break solver.generation() as u64;
                }
            }
        }
        Method::NelderMead => {
            let mut simplex = vec![start.clone()];
            for i in 0..start.len() {
                let mut p = start.clone();
                p[i] += 0.05 * p[i].abs().max(0.1);
                simplex.push(p);
            }
            let solver = NelderMead::new(simplex)
                .with_sd_tolerance(1e-14)
                .map_err(failed)?;
            ended(
                Executor::new(problem, solver)
                    .configure(|s| s.max_iters(iters))
                    .add_observer(tracker(), ObserverMode::Always)
                    .run()
                    .map(|r| r.state().get_iter()),
            )?
        }
        Method::Pso => {
            let spread: Vec<f64> = start.iter().map(|v| 0.25 * v.abs().max(0.1)).collect();
            let lower: Vec<f64> = start.iter().zip(&spread).map(|(v, s)| v - s).collect();
            let upper: Vec<f64> = start.iter().zip(&spread).map(|(v, s)| v + s).collect();
            let rng = <rand::rngs::StdRng as rand::SeedableRng>::seed_from_u64(options.seed);
            let solver = ParticleSwarm::new((lower, upper), 40).with_rng_generator(rng);
            ended(
                Executor::new(problem, solver)
                    .configure(|s| s.max_iters(iters))
                    .add_observer(tracker(), ObserverMode::Always)
                    .run()
                    .map(|r| r.state().get_iter()),
            )?
        }
    };
    let (history, best) = match track.lock() {
        Ok(mut t) => (std::mem::take(&mut t.history), t.best.take()),
        Err(_) => return Err(Error::Model("the observer failed".into())),
    };
    let z = best.map(|(_, z)| z).unwrap_or(start);
    // The hybrid rule's consequents are the least-squares ones for the chosen premise.
    let parameters = z.len() + model.fitted();
    let spec = model.spec(&z)?;
    let engine = Engine::new(spec.clone())?;
    let rmse_train = rmse(&engine, &train);
    let rmse_check = check.as_ref().map(|c| rmse(&engine, c));
    let ndei_check = check
        .as_ref()
        .zip(rmse_check)
        .map(|(c, r)| r / c.output_std(0));
    Ok(Outcome {
        spec,
        rmse_train,
        rmse_check,
        ndei_check,
        iterations,
        stopped_early: stop.load(Ordering::Relaxed),
        history,
        gradient,
        parameters,
        method,
        note,
    })
}
