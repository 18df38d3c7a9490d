//! The fuzzy PI controller of the seed paper (section 3.3), over any two-input `fuzzy-core`
//! engine: `E = sat(k_e e)`, `EC = sat(k_ec ec)` on the input universes, `F = engine(E, EC)`, and
//!
//! - the **incremental** law (paper eqs. 22-23): `u(k) = u(k-1) + k_du F(E, EC)`;
//! - the **positional** PI form (eq. 25 as corrected in robot-6pus-upu/MODEL.md section 9, item 8):
//!   `u = K_FP F + K_FI integral(F dt)`: the paper's eq. 25 integrates both terms and lacks a `dt`,
//!   which is neither P nor PI.
//!
//! The sign convention is explicit: the paper's Table 1 gives `U = PB` for `E = NB`, which is
//! negative feedback only with `e = y - r` ([`ErrorSign::MeasurementMinusSetpoint`]).

use crate::controller::{
    Controller, Limits, check_finite, check_gain, check_positive, integrate_unless_winding,
};
use crate::error::{Error, Result, param};
use fuzzy_core::{Engine, Scratch};

/// How the error is formed from setpoint `r` and measurement `y`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ErrorSign {
    /// `e = r - y` (the usual convention; use with rule bases whose output rises with E).
    SetpointMinusMeasurement,
    /// `e = y - r` (what the paper's Table 1 needs: it gives PB for NB).
    #[default]
    MeasurementMinusSetpoint,
}

/// How the error rate `ec` is formed from two successive errors.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Rate {
    /// `ec(k) = e(k) - e(k-1)` (the discrete fuzzy-PI literature's usual choice).
    #[default]
    Difference,
    /// `ec(k) = (e(k) - e(k-1)) / Ts` (a derivative in 1/s: then `k_ec` is in s).
    PerSecond,
}

/// The law that turns the fuzzy output into a command.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Form {
    /// `u(k) = u(k-1) + k_du F`.
    Incremental {
        /// Output scaling factor `k_du` (the paper's `k_Δu`).
        k_du: f64,
    },
    /// `u(k) = k_fp F(k) + k_fi sum(F Ts)`.
    Positional {
        /// Proportional gain `K_FP`.
        k_fp: f64,
        /// Integral gain `K_FI` (1/s).
        k_fi: f64,
    },
}

/// Everything about a fuzzy PI but its rule base.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FuzzyPiConfig {
    /// Error scaling factor `k_e`.
    pub k_e: f64,
    /// Error-rate scaling factor `k_ec`.
    pub k_ec: f64,
    /// Incremental or positional law.
    pub form: Form,
    /// Sample time (s).
    pub ts: f64,
    /// Error sign convention.
    #[serde(default)]
    pub error_sign: ErrorSign,
    /// Error rate convention.
    #[serde(default)]
    pub rate: Rate,
    /// Time constant (s) of a first-order filter on `ec`, or none.
    #[serde(default)]
    pub ec_filter: Option<f64>,
    /// Output limits.
    #[serde(default)]
    pub limits: Limits,
    /// The command before the first sample (`u(-1)`), for a bumpless start.
    #[serde(default)]
    pub initial_output: f64,
}

impl FuzzyPiConfig {
    /// The paper's Table 3 fuzzy gains, taken literally: `k_e = 0.1`, `k_ec = 0.17`,
    /// `k_du = 0.75`, incremental, `e = y - r`, `ec` as a difference.
    pub fn paper_table3(ts: f64) -> FuzzyPiConfig {
        FuzzyPiConfig {
            k_e: 0.1,
            k_ec: 0.17,
            form: Form::Incremental { k_du: 0.75 },
            ts,
            error_sign: ErrorSign::MeasurementMinusSetpoint,
            rate: Rate::Difference,
            ec_filter: None,
            limits: Limits::NONE,
            initial_output: 0.0,
        }
    }

    fn validate(&self) -> Result<()> {
        check_gain("k_e", self.k_e)?;
        check_gain("k_ec", self.k_ec)?;
        check_positive("ts", self.ts)?;
        match self.form {
            Form::Incremental { k_du } => check_gain("k_du", k_du)?,
            Form::Positional { k_fp, k_fi } => {
                check_gain("k_fp", k_fp)?;
                check_gain("k_fi", k_fi)?;
            }
        }
        if let Some(tf) = self.ec_filter {
            check_positive("ec_filter", tf)?;
        }
        Limits::new(self.limits.min, self.limits.max)?;
        check_gain("initial_output", self.initial_output)?;
        Ok(())
    }
}

/// A fuzzy PI controller.
#[derive(Clone, Debug)]
pub struct FuzzyPi {
    engine: Engine,
    scratch: Scratch,
    config: FuzzyPiConfig,
    e_range: [f64; 2],
    ec_range: [f64; 2],
    u: f64,
    integral: f64,
    e_prev: f64,
    ec_filtered: f64,
    last_f: f64,
}

impl FuzzyPi {
    /// A fuzzy PI over `engine`, whose first input is E, second EC, and only output U.
    pub fn new(engine: Engine, config: FuzzyPiConfig) -> Result<FuzzyPi> {
        config.validate()?;
        if engine.input_count() != 2 || engine.output_count() != 1 {
            return Err(param(
                "engine",
                format!(
                    "needs 2 inputs (E, EC) and 1 output, has {} and {}",
                    engine.input_count(),
                    engine.output_count()
                ),
            ));
        }
        let e_range = engine
            .input_range(0)
            .ok_or_else(|| param("engine", "no input 0"))?;
        let ec_range = engine
            .input_range(1)
            .ok_or_else(|| param("engine", "no input 1"))?;
        let scratch = engine.scratch();
        let mut c = FuzzyPi {
            engine,
            scratch,
            config,
            e_range,
            ec_range,
            u: 0.0,
            integral: 0.0,
            e_prev: 0.0,
            ec_filtered: 0.0,
            last_f: 0.0,
        };
        c.reset();
        Ok(c)
    }

    /// Reads a controller from YAML: the [`FuzzyPiConfig`] fields plus `engine: NAME` (a rule
    /// base file relative to this one, or `builtin:paper_table1`, see
    /// [`fuzzy_core::io::read_named`]) or `engine_spec:` (one inline).
    pub fn from_yaml_file(path: impl AsRef<std::path::Path>) -> Result<FuzzyPi> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::Parse(format!("{}: {e}", path.display())))?;
        Self::from_yaml_str(&text, path.parent())
    }

    /// Parses a controller from YAML; a relative `engine:` path is taken from `base`.
    ///
    /// ```
    /// let c = fuzzy_pi::FuzzyPi::from_yaml_str(fuzzy_pi::PAPER_CONTROLLER, None)?;
    /// assert_eq!(*c.config(), fuzzy_pi::FuzzyPiConfig::paper_table3(0.001));
    /// # Ok::<(), fuzzy_pi::Error>(())
    /// ```
    pub fn from_yaml_str(text: &str, base: Option<&std::path::Path>) -> Result<FuzzyPi> {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        struct File {
            engine: Option<String>,
            engine_spec: Option<fuzzy_core::EngineSpec>,
            #[serde(flatten)]
            config: FuzzyPiConfig,
        }
        let f: File =
            fuzzy_core::io::yaml::from_str(text).map_err(|e| Error::Parse(e.to_string()))?;
        let engine = match (f.engine, f.engine_spec) {
            (Some(name), None) => Engine::new(fuzzy_core::io::read_named(&name, base)?)?,
            (None, Some(spec)) => Engine::new(spec)?,
            _ => {
                return Err(Error::Parse(
                    "give exactly one of `engine` (a path) and `engine_spec`".into(),
                ));
            }
        };
        FuzzyPi::new(engine, f.config)
    }

    /// The configuration.
    pub fn config(&self) -> &FuzzyPiConfig {
        &self.config
    }

    /// The rule base.
    pub fn engine(&self) -> &Engine {
        &self.engine
    }

    /// The fuzzy output `F(E, EC)` of the last update.
    pub fn last_fuzzy_output(&self) -> f64 {
        self.last_f
    }

    /// `F(E, EC)` on the saturated, scaled inputs.
    fn fuzzy(&mut self, e: f64, ec: f64) -> Result<f64> {
        let big_e = (self.config.k_e * e).clamp(self.e_range[0], self.e_range[1]);
        let big_ec = (self.config.k_ec * ec).clamp(self.ec_range[0], self.ec_range[1]);
        let mut out = [0.0];
        self.engine
            .evaluate(&[big_e, big_ec], &mut out, &mut self.scratch)?;
        Ok(out[0])
    }
}

impl Controller for FuzzyPi {
    fn update(&mut self, setpoint: f64, measurement: f64) -> Result<f64> {
        check_finite(setpoint, measurement)?;
        let c = self.config;
        let e = match c.error_sign {
            ErrorSign::SetpointMinusMeasurement => setpoint - measurement,
            ErrorSign::MeasurementMinusSetpoint => measurement - setpoint,
        };
        let mut ec = e - self.e_prev;
        if c.rate == Rate::PerSecond {
            ec /= c.ts;
        }
        let ec = match c.ec_filter {
            Some(tf) => self.ec_filtered + (ec - self.ec_filtered) * c.ts / (tf + c.ts),
            None => ec,
        };
        let f = self.fuzzy(e, ec)?;
        let u = match c.form {
            // Clamping the accumulated command itself is the incremental form's anti-windup.
            Form::Incremental { k_du } => c.limits.clamp(self.u + k_du * f),
            Form::Positional { k_fp, k_fi } => {
                let step = k_fi * f * c.ts;
                self.integral = integrate_unless_winding(
                    &c.limits,
                    self.integral,
                    step,
                    k_fp * f + self.integral + step,
                );
                c.limits.clamp(k_fp * f + self.integral)
            }
        };
        self.u = u;
        self.e_prev = e;
        self.ec_filtered = ec;
        self.last_f = f;
        Ok(u)
    }

    fn reset(&mut self) {
        self.u = self.config.limits.clamp(self.config.initial_output);
        self.integral = match self.config.form {
            Form::Positional { .. } => self.u,
            Form::Incremental { .. } => 0.0,
        };
        self.e_prev = 0.0;
        self.ec_filtered = 0.0;
        self.last_f = 0.0;
    }
}
