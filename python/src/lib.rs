//! `fuzzycore`: fuzzy-core for Python. An [`Engine`](PyEngine) read from YAML, fuzzylite's
//! `.fll`, MATLAB's `.fis` or FCL (a path or a string), evaluated on numpy arrays of shape
//! `(n, inputs)` through the engine's batch path (`Engine::evaluate_batch_parallel`) with the GIL
//! released, the numbers bit for bit those of one evaluation per row. Errors are
//! `fuzzycore.FuzzyError` (a `ValueError`) with the library's message: file, line, column.
//!
//! Built by maturin from the repository's `pyproject.toml` (`pip install .`); one abi3 wheel
//! serves every CPython from 3.9.

#![forbid(unsafe_code)]

use numpy::ndarray::{Array1, Array2, ArrayView2, ArrayViewD, Axis};
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLikeDyn};
use pyo3::prelude::*;
use pyo3::types::PyDict;

pyo3::create_exception!(
    fuzzycore,
    FuzzyError,
    pyo3::exceptions::PyValueError,
    "What fuzzy-core refused: a file it cannot read, a rule base it does not accept, a point it \
     cannot evaluate. The message says what and where (file, line, column, rule, variable)."
);

fn error(e: impl std::fmt::Display) -> PyErr {
    FuzzyError::new_err(e.to_string())
}

/// An evaluation's error, a refused point named by its row of `x` as Python counts (from 0).
fn row_error(e: fuzzy_core::Error) -> PyErr {
    match e {
        fuzzy_core::Error::AtPoint {
            point,
            error: inner,
        } => error(format!("row {point} of x (counting from 0): {inner}")),
        other => error(other),
    }
}

/// A fuzzy inference engine (Mamdani, Takagi-Sugeno, Tsukamoto), validated once and then
/// evaluated on numpy arrays.
///
/// Example (from the repository's root)::
///
///     import fuzzycore
///     e = fuzzycore.Engine.load("fuzzy-core/rule-bases/paper_table1.yaml")
///     e.evaluate([[-6.0, -6.0]])   # array of shape (1, 1): U at E = EC = -6
#[pyclass(name = "Engine", module = "fuzzycore", frozen)]
struct PyEngine {
    engine: fuzzy_core::Engine,
}

impl PyEngine {
    /// The engine of `spec`, evaluated as `semantics` says (the file's own when `None`), every
    /// output's defuzzifier then replaced by `defuzzifier` if given. What the rule base itself
    /// is refused for is prefixed with `file`, where it came from one.
    fn new(
        mut spec: fuzzy_core::EngineSpec,
        (semantics, defuzzifier, firing_threshold): Options<'_>,
        file: Option<&std::path::Path>,
    ) -> PyResult<PyEngine> {
        if let Some(name) = semantics {
            spec.use_semantics(name.parse::<fuzzy_core::Semantics>().map_err(error)?);
        }
        let mut engine = fuzzy_core::Engine::new(spec).map_err(|e| match file {
            Some(path) => error(format!("{}: {e}", path.display())),
            None => error(e),
        })?;
        if let Some(d) = defuzzifier {
            let d: fuzzy_core::Defuzzifier = d.parse().map_err(error)?;
            engine = engine.with_defuzzifier(d).map_err(error)?;
        }
        if let Some(t) = firing_threshold {
            engine = engine.with_firing_threshold(t).map_err(error)?;
        }
        Ok(PyEngine { engine })
    }

    /// The engine on `n` points given as input columns, with the GIL released: the output
    /// columns.
    fn run(&self, py: Python<'_>, columns: Vec<Vec<f64>>, n: usize) -> PyResult<Vec<Vec<f64>>> {
        let no = self.engine.output_count();
        let engine = &self.engine;
        py.detach(move || -> Result<Vec<Vec<f64>>, fuzzy_core::Error> {
            let inputs: Vec<&[f64]> = columns.iter().map(Vec::as_slice).collect();
            let mut results = vec![vec![0.0; n]; no];
            let mut outputs: Vec<&mut [f64]> = results.iter_mut().map(Vec::as_mut_slice).collect();
            engine.evaluate_batch_on_all_cores(&inputs, &mut outputs)?;
            Ok(results)
        })
        .map_err(row_error)
    }

    /// `evaluate` on a dict of input columns: a dict of output columns.
    fn evaluate_dict<'py>(&self, py: Python<'py>, d: &Bound<'py, PyDict>) -> PyResult<Py<PyAny>> {
        let names: Vec<String> = self.input_names();
        for k in d.keys().iter() {
            if k.extract::<String>().is_err() {
                return Err(error(format!(
                    "the dict's keys must be input names (strings), got {}",
                    k.repr()?
                )));
            }
        }
        if let Some(extra) = d
            .keys()
            .iter()
            .filter_map(|k| k.extract::<String>().ok())
            .find(|k| !names.contains(k))
        {
            return Err(error(format!(
                "`{extra}` is not an input of `{}` (inputs: {})",
                self.engine.name(),
                names.join(", ")
            )));
        }
        let mut columns = Vec::with_capacity(names.len());
        for name in &names {
            let Some(v) = d.get_item(name)? else {
                return Err(error(format!("no values for the input `{name}`")));
            };
            let a: numpy::PyArrayLike1<'py, f64, AllowTypeChange> = v.extract().map_err(|e| {
                error(format!(
                    "input `{name}`: expected a 1-D array of its values ({e})"
                ))
            })?;
            columns.push(a.as_array().to_vec());
        }
        let n = columns.first().map_or(0, Vec::len);
        if let Some((name, c)) = names.iter().zip(&columns).find(|(_, c)| c.len() != n) {
            return Err(error(format!(
                "the input `{name}` has {} values, `{}` has {n}",
                c.len(),
                names[0]
            )));
        }
        let results = self.run(py, columns, n)?;
        let out = PyDict::new(py);
        for (name, c) in self.output_names().into_iter().zip(results) {
            out.set_item(name, Array1::from(c).into_pyarray(py))?;
        }
        Ok(out.into_any().unbind())
    }

    /// The points of `x` (shape `(n, inputs)`) as one column per input.
    fn columns(&self, x: ArrayView2<'_, f64>) -> PyResult<Vec<Vec<f64>>> {
        let ni = self.engine.input_count();
        if x.ncols() != ni {
            return Err(error(format!(
                "the points have {} column{}, but the engine `{}` has {ni} inputs ({})",
                x.ncols(),
                if x.ncols() == 1 { "" } else { "s" },
                self.engine.name(),
                self.engine.input_names().collect::<Vec<_>>().join(", ")
            )));
        }
        Ok(x.axis_iter(Axis(1)).map(|c| c.to_vec()).collect())
    }
}

#[pymethods]
impl PyEngine {
    /// Reads a rule base from a file, in the format its extension says (`.yaml`/`.yml`,
    /// `.fll`, `.fis`, `.fcl`) unless `format` names one. Latin-1, CRLF and a BOM are read as
    /// people write them.
    ///
    /// `semantics` evaluates it as a tool does where tools differ: `exact`, `fuzzylite` (7),
    /// `fuzzylite6`, `matlab`, `octave` (default: the file's own: fuzzylite's for `.fll`,
    /// MATLAB's for `.fis`). `defuzzifier` then replaces every output's: `centroid` (exact),
    /// `centroid-midpoint:N` (fuzzylite), `centroid-trapezoid:N` (Octave),
    /// `centroid-samples:N` (MATLAB), `bisector`, `mom`, `som`, `lom` with the same
    /// integrations, `weighted_average`, `weighted_sum`. `firing_threshold` last: the
    /// activation below which a rule does not fire (fuzzylite 6 and 7: 1e-6, which their
    /// `.fll` files get; pyfuzzylite 8: 0).
    #[staticmethod]
    #[pyo3(signature = (path, format = None, semantics = None, defuzzifier = None, firing_threshold = None))]
    fn load(
        path: std::path::PathBuf,
        format: Option<&str>,
        semantics: Option<&str>,
        defuzzifier: Option<&str>,
        firing_threshold: Option<f64>,
    ) -> PyResult<PyEngine> {
        let format = format.map(parse_format).transpose()?;
        if let Err(e) = std::fs::metadata(&path) {
            if e.kind() == std::io::ErrorKind::NotFound {
                return Err(pyo3::exceptions::PyFileNotFoundError::new_err(format!(
                    "{}: no such file",
                    path.display()
                )));
            }
        }
        // The file's errors name it (a reading error already does).
        let named = |e: fuzzy_core::Error| match e {
            fuzzy_core::Error::File { .. } => error(e),
            other => error(format!("{}: {other}", path.display())),
        };
        let spec = fuzzy_core::io::read_file(&path, format).map_err(named)?;
        PyEngine::new(
            spec,
            (semantics, defuzzifier, firing_threshold),
            Some(&path),
        )
    }

    /// Reads a rule base from a string in `format` (`yaml`, `fll`, `fis` or `fcl`);
    /// `semantics`, `defuzzifier` and `firing_threshold` as for `load`.
    #[staticmethod]
    #[pyo3(signature = (text, format = "yaml", semantics = None, defuzzifier = None, firing_threshold = None))]
    fn from_string(
        text: &str,
        format: &str,
        semantics: Option<&str>,
        defuzzifier: Option<&str>,
        firing_threshold: Option<f64>,
    ) -> PyResult<PyEngine> {
        let spec = parse_format(format)?.parse(text).map_err(error)?;
        PyEngine::new(spec, (semantics, defuzzifier, firing_threshold), None)
    }

    /// The rules' texts, in the rule base's order (text rules, then each table's cells).
    #[getter]
    fn rules(&self) -> Vec<String> {
        self.engine
            .rules()
            .map(|(text, _)| text.to_string())
            .collect()
    }

    /// The firing strength of every rule (in `rules`' order) at each point of `x` (shape
    /// `(n, inputs)`, or one point of shape `(inputs,)`): an array of shape `(n, rules)` (or
    /// `(rules,)`), each the rule's antecedent degree times its weight, before the activation
    /// method and the firing threshold. Which rules decided an output, and how much.
    fn firing_strengths<'py>(
        &self,
        py: Python<'py>,
        x: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    ) -> PyResult<Py<PyAny>> {
        let view = x.as_array();
        let (one_point, points) = points_of(view)?;
        let columns = self.columns(points)?;
        let (n, nr) = (points.nrows(), self.engine.rule_count());
        let engine = &self.engine;
        let strengths = py
            .detach(move || -> Result<Array2<f64>, fuzzy_core::Error> {
                let mut out = Array2::zeros((n, nr));
                let mut scratch = engine.scratch();
                let mut point = vec![0.0; columns.len()];
                let mut w = vec![0.0; nr];
                for k in 0..n {
                    for (p, c) in point.iter_mut().zip(&columns) {
                        *p = c[k];
                    }
                    // A point's own error names its row; the engine's (a rule reading an
                    // output) is the whole call's.
                    engine
                        .firing_strengths(&point, &mut w, &mut scratch)
                        .map_err(|e| match e {
                            e @ fuzzy_core::Error::NonFiniteInput { .. } => {
                                fuzzy_core::Error::AtPoint {
                                    point: k,
                                    error: Box::new(e),
                                }
                            }
                            other => other,
                        })?;
                    for (o, &v) in out.row_mut(k).iter_mut().zip(&w) {
                        *o = v;
                    }
                }
                Ok(out)
            })
            .map_err(row_error)?;
        if one_point {
            return Ok(strengths
                .row(0)
                .to_owned()
                .into_pyarray(py)
                .into_any()
                .unbind());
        }
        Ok(strengths.into_pyarray(py).into_any().unbind())
    }

    /// The rule base written in `format` (`yaml`, `fll`, `fis` or `fcl`): an error names
    /// what the format cannot express.
    fn to_string(&self, format: &str) -> PyResult<String> {
        parse_format(format)?
            .write(self.engine.spec())
            .map_err(error)
    }

    /// The control surface of `output` over inputs `x` and `y` (indices), on `nx` by `ny`
    /// points spanning their ranges, the other inputs held at `held` (one value per input;
    /// default each range's middle): `(xs, ys, values)` with `values` of shape `(ny, nx)`.
    #[pyo3(signature = (x = 0, y = 1, output = 0, nx = 61, ny = 61, held = None))]
    #[allow(clippy::too_many_arguments)] // Python's keyword arguments, each with its default
    fn surface<'py>(
        &self,
        py: Python<'py>,
        x: usize,
        y: usize,
        output: usize,
        nx: usize,
        ny: usize,
        held: Option<Vec<f64>>,
    ) -> PyResult<(Py<PyAny>, Py<PyAny>, Py<PyAny>)> {
        let held = held.unwrap_or_else(|| {
            (0..self.engine.input_count())
                .map(|i| {
                    self.engine
                        .input_range(i)
                        .map_or(0.0, |[lo, hi]| 0.5 * (lo + hi))
                })
                .collect()
        });
        let engine = &self.engine;
        let s = py
            .detach(move || engine.surface(x, y, output, nx, ny, &held))
            .map_err(error)?;
        let values = Array2::from_shape_vec((s.ys.len(), s.xs.len()), s.values).map_err(error)?;
        Ok((
            Array1::from(s.xs).into_pyarray(py).into_any().unbind(),
            Array1::from(s.ys).into_pyarray(py).into_any().unbind(),
            values.into_pyarray(py).into_any().unbind(),
        ))
    }

    /// The engine's name.
    #[getter]
    fn name(&self) -> String {
        self.engine.name().to_string()
    }

    /// The input variables' names, in order.
    #[getter]
    fn input_names(&self) -> Vec<String> {
        self.engine.input_names().map(String::from).collect()
    }

    /// The output variables' names, in order.
    #[getter]
    fn output_names(&self) -> Vec<String> {
        self.engine.output_names().map(String::from).collect()
    }

    /// Each input's range `(lo, hi)`, in order.
    #[getter]
    fn input_ranges(&self) -> Vec<(f64, f64)> {
        (0..self.engine.input_count())
            .filter_map(|i| self.engine.input_range(i).map(|[lo, hi]| (lo, hi)))
            .collect()
    }

    /// Each output's range `(lo, hi)`, in order.
    #[getter]
    fn output_ranges(&self) -> Vec<(f64, f64)> {
        (0..self.engine.output_count())
            .filter_map(|o| self.engine.output_range(o).map(|[lo, hi]| (lo, hi)))
            .collect()
    }

    /// Each variable's terms' names: a dict from variable name to list of term names.
    #[getter]
    fn terms(&self) -> std::collections::BTreeMap<String, Vec<String>> {
        self.engine
            .spec()
            .variables()
            .map(|v| {
                (
                    v.name.to_string(),
                    v.terms.iter().map(|t| t.name.to_string()).collect(),
                )
            })
            .collect()
    }

    /// Evaluates the engine at every row of `x`, a float array of shape `(n, inputs)` (a
    /// list of lists is converted), and returns an array of shape `(n, outputs)`; a 1-D `x`
    /// is one point and gives a 1-D array of the outputs. The rows are evaluated in order,
    /// as one evaluation each would (what the engine remembers, lock-previous, carried from
    /// row to row), on every core when the engine remembers nothing, with the GIL released.
    /// Each call starts afresh: an engine that remembers does not carry its state from one
    /// call to the next. A row the engine refuses (a NaN input, no rule fired and no default)
    /// raises `FuzzyError` naming the row (counting from 0) and why, for the whole call; what
    /// numpy cannot convert to floats raises numpy's own error.
    ///
    /// `x` may also be a dict from each input's name to an array of its values (all of one
    /// length); then the result is a dict from each output's name to its array.
    #[pyo3(signature = (x))]
    fn evaluate<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Py<PyAny>> {
        if let Ok(d) = x.cast::<PyDict>() {
            return self.evaluate_dict(py, d);
        }
        let x: PyArrayLikeDyn<'py, f64, AllowTypeChange> = x.extract()?;
        let view = x.as_array();
        let (one_point, points) = points_of(view)?;
        let columns = self.columns(points)?;
        let n = points.nrows();
        let results = self.run(py, columns, n)?;
        if one_point {
            let row: Array1<f64> = results.iter().map(|c| c[0]).collect();
            return Ok(row.into_pyarray(py).into_any().unbind());
        }
        let out = Array2::from_shape_fn((n, results.len()), |(k, o)| results[o][k]);
        Ok(out.into_pyarray(py).into_any().unbind())
    }

    fn __repr__(&self) -> String {
        format!(
            "Engine({:?}: inputs {:?}, outputs {:?})",
            self.engine.name(),
            self.input_names(),
            self.output_names()
        )
    }
}

/// The fuzzy PI controller of fuzzy-pi over an engine whose inputs are E and EC and whose one
/// output is U: `FuzzyPi(engine, config)` with `config` a dict as fuzzy-pi's `FuzzyPiConfig`
/// reads it, for example `{"k_e": 0.1, "k_ec": 0.17, "form": {"incremental": {"k_du": 0.75}},
/// "ts": 0.001}` (optional: `error_sign` `measurement_minus_setpoint` or
/// `setpoint_minus_measurement`, `rate` `difference` or `per_second`, `ec_filter` (s),
/// `limits` `{"min": .., "max": ..}`, `initial_output`), or `FuzzyPi.paper_table3(engine, ts)`.
#[pyclass(name = "FuzzyPi", module = "fuzzycore")]
struct PyFuzzyPi {
    controller: fuzzy_pi::FuzzyPi,
}

#[pymethods]
impl PyFuzzyPi {
    #[new]
    fn new(py: Python<'_>, engine: &PyEngine, config: &Bound<'_, PyDict>) -> PyResult<PyFuzzyPi> {
        let json: String = py
            .import("json")?
            .call_method1("dumps", (config,))?
            .extract()?;
        let config: fuzzy_pi::FuzzyPiConfig = serde_json::from_str(&json)
            .map_err(|e| error(format!("the fuzzy PI's config: {e}")))?;
        Ok(PyFuzzyPi {
            controller: fuzzy_pi::FuzzyPi::new(engine.engine.clone(), config).map_err(error)?,
        })
    }

    /// The paper's Table 3 gains taken literally (`k_e = 0.1`, `k_ec = 0.17`, `k_du = 0.75`,
    /// incremental, `e = y - r`, `ec` as a difference) at sample time `ts`.
    #[staticmethod]
    fn paper_table3(engine: &PyEngine, ts: f64) -> PyResult<PyFuzzyPi> {
        let config = fuzzy_pi::FuzzyPiConfig::paper_table3(ts);
        Ok(PyFuzzyPi {
            controller: fuzzy_pi::FuzzyPi::new(engine.engine.clone(), config).map_err(error)?,
        })
    }

    /// One sample: the command for `setpoint` and `measurement`.
    fn step(&mut self, setpoint: f64, measurement: f64) -> PyResult<f64> {
        use fuzzy_pi::Controller;
        self.controller.update(setpoint, measurement).map_err(error)
    }

    /// Back to the state before the first sample.
    fn reset(&mut self) {
        use fuzzy_pi::Controller;
        self.controller.reset();
    }

    /// The rule base's output at the last sample.
    #[getter]
    fn last_fuzzy_output(&self) -> f64 {
        self.controller.last_fuzzy_output()
    }

    /// The linearised stability analysis on a continuous plant `x' = A x + B u`, `y = C x`
    /// (`a` a list of rows, `b` and `c` lists), sampled at the controller's `ts`: a dict with
    /// the local gains, the loop gains, the sampled and continuous verdicts, the gain box and
    /// the margin (fuzzy-pi's `analysis::analyse`).
    fn stability(
        &self,
        py: Python<'_>,
        a: Vec<Vec<f64>>,
        b: Vec<f64>,
        c: Vec<f64>,
    ) -> PyResult<Py<PyAny>> {
        let plant = fuzzy_pi::StateSpace::from_rows(&a, &b, &c).map_err(error)?;
        let report = fuzzy_pi::analysis::analyse(&self.controller, &plant).map_err(error)?;
        let json = serde_json::to_string(&report).map_err(error)?;
        Ok(py.import("json")?.call_method1("loads", (json,))?.unbind())
    }
}

/// An array of points: `(true, one row)` for a 1-D array (one point), `(false, rows)` for a
/// 2-D one.
fn points_of(view: ArrayViewD<'_, f64>) -> PyResult<(bool, ArrayView2<'_, f64>)> {
    match view.ndim() {
        1 => Ok((
            true,
            view.insert_axis(Axis(0))
                .into_dimensionality()
                .map_err(error)?,
        )),
        2 => Ok((false, view.into_dimensionality().map_err(error)?)),
        d => Err(error(format!(
            "the points must be a 1-D or 2-D array, not {d}-D"
        ))),
    }
}

/// `(semantics, defuzzifier, firing_threshold)` of `load` and `from_string`.
type Options<'a> = (Option<&'a str>, Option<&'a str>, Option<f64>);

/// A format's name (`yaml`, `yml`, `fll`, `fis`, `fcl`).
fn parse_format(name: &str) -> PyResult<fuzzy_core::io::Format> {
    fuzzy_core::io::Format::from_name(name).ok_or_else(|| {
        error(format!(
            "`{name}`: not a rule-base format (yaml, fll, fis or fcl)"
        ))
    })
}

/// fuzzy-core's fuzzy inference engine.
#[pymodule]
fn _fuzzycore(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyEngine>()?;
    m.add_class::<PyFuzzyPi>()?;
    m.add("FuzzyError", m.py().get_type::<FuzzyError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
