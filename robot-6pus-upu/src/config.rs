//! The whole showcase configuration (`config/robot.yaml`): mechanics, servos, plant-only
//! effects, the controllers' nominal model, control gains, trajectory, interference, simulation.

use crate::error::{Error, Result};
use crate::params::{Geometry, Masses, RobotParams};

/// PMSM + inverter + ball screw, per axis (paper Table 2, read as MODEL.md section 6 does).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Servo {
    /// Stator inductance (H).
    pub inductance: f64,
    /// Stator resistance (ohm).
    pub resistance: f64,
    /// Pole pairs.
    pub pole_pairs: f64,
    /// Rotor + screw inertia (kg m^2).
    pub rotor_inertia: f64,
    /// Torque constant (N m/A) = back-EMF constant (V s/rad).
    pub torque_constant: f64,
    /// Inverter time constant (s).
    pub inverter_time_constant: f64,
    /// Inverter gain.
    pub inverter_gain: f64,
    /// Screw ratio K_s (m/rad).
    pub screw_ratio: f64,
    /// Voltage limit (V).
    pub voltage_limit: f64,
    /// Current command limit (A).
    pub current_limit: f64,
    /// Current loop model.
    pub current_model: CurrentModel,
}

/// Which current-loop model the servos use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CurrentModel {
    /// `i = i_ref / (2 tau_v s + 1)`, integrated exactly.
    Reduced,
    /// The q-axis circuit, inverter lag and PI current controller at 10 kHz.
    Full,
}

/// Effects only the plant has.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plant {
    /// Viscous friction per motor (N m s/rad).
    pub viscous_friction: f64,
    /// Coulomb friction per slider (N).
    pub coulomb_friction: f64,
}

/// The controllers' nominal model as fractions of the plant's values.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NominalModel {
    /// Nominal platform mass / true.
    pub platform_mass_factor: f64,
    /// Nominal rotor inertia / true.
    pub rotor_inertia_factor: f64,
}

/// Position law of branches 1-5.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PositionLaw {
    /// P position / PI speed / PI current with velocity feedforward.
    PPi,
    /// The paper's PID (`position_pid`, Table 3: 15, 50, 1.5) on the slider error, no
    /// feedforward.
    PaperPid,
}

/// Gains of the conventional force PI.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForcePi {
    /// Proportional gain.
    pub kp: f64,
    /// Integral gain (1/s).
    pub ki: f64,
}

/// The force branch's fuzzy PI.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FuzzyForce {
    /// The rule base file.
    pub rule_base: String,
    /// Error scaling (1/N).
    pub k_e: f64,
    /// Error-rate scaling (s/N).
    pub k_ec: f64,
    /// Output scaling.
    pub k_du: f64,
    /// Multiple of the equal-linearisation output gain.
    pub gain_factor: f64,
    /// Error-rate filter time constant (s); 0: no filter.
    pub ec_filter: f64,
}

/// The positional fuzzy PI: `u_F = k_fp F + k_fi integral(F dt)`, with `F` the rule base's
/// output normalised to slope 1 at the origin, on `E = k_e e` and `EC = k_ec de/dt`. Near zero
/// error it is a PID with `K_P = k_fp k_e + k_fi k_ec`, `K_I = k_fi k_e` and
/// `K_D = k_fp k_ec` (robot-6pus-upu/MODEL.md 7.2).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FuzzyPositional {
    /// Error scaling (1/N).
    pub k_e: f64,
    /// Error-rate scaling (s/N).
    pub k_ec: f64,
    /// Proportional gain on F (N).
    pub k_fp: f64,
    /// Integral gain on F (N/s).
    pub k_fi: f64,
}

impl Default for FuzzyPositional {
    /// Twice Table 3's small-signal gains, as the incremental law's default: `K_I = 11.4`,
    /// `K_P = 1.30` (1.243 through `k_fp`, 0.057 through `k_fi`), and `K_D = 0.0062 s`: with
    /// `k_ec = k_e / 200` the derivative path leaves a 9.3 dB gain margin (half of `K_P`
    /// through each path gives `K_D = 0.037 s` and a gain margin of -0.8 dB: unstable near zero
    /// error, bounded only by EC's saturation).
    fn default() -> FuzzyPositional {
        FuzzyPositional {
            k_e: 0.1,
            k_ec: 0.0005,
            k_fp: 12.43,
            k_fi: 114.0,
        }
    }
}

/// Control settings.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Control {
    /// Position gain K_pp (1/s).
    pub position_gain: f64,
    /// Velocity feedforward k_ff.
    pub velocity_feedforward: f64,
    /// Speed-loop bandwidth (rad/s).
    pub speed_bandwidth: f64,
    /// Position law.
    pub position_law: PositionLaw,
    /// The gains of the paper's position PID (`position_law: paper_pid`), on the slider error
    /// (m) giving the slider speed command (m/s); the paper's Table 3 when absent (configs
    /// written before the key existed).
    #[serde(default = "paper_position_pid")]
    pub position_pid: fuzzy_pi::PidGains,
    /// Conventional force PI.
    pub force_pi: ForcePi,
    /// Fuzzy force PI.
    pub fuzzy: FuzzyForce,
    /// The positional fuzzy PI (the paper's eq. 25, corrected), over the same rule base and EC
    /// filter as `fuzzy`; with the shipped configuration its defaults give the incremental one's
    /// small-signal gains.
    #[serde(default)]
    pub fuzzy_positional: FuzzyPositional,
    /// Controller sample time (s).
    pub sample_time: f64,
}

/// The test trajectory.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Trajectory {
    /// (x, y) waypoints in mm.
    pub waypoints_mm: Vec<[f64; 2]>,
    /// Duration of each quintic segment (s).
    pub segment_time: f64,
    /// Rest between segments (s).
    pub dwell_time: f64,
    /// Rest before the first segment (s).
    pub initial_hold: f64,
    /// Rest after the last segment (s).
    pub final_hold: f64,
}

/// Interference on branch 6.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Interference {
    /// Standard deviation of the process force (N).
    pub process_sigma: f64,
    /// Bandwidth of its first-order shaping filter (Hz).
    pub process_bandwidth: f64,
    /// Standard deviation of the force-sensor noise (N).
    pub sensor_sigma: f64,
}

/// Simulation settings.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Simulation {
    /// Integration step (s).
    pub step: f64,
    /// Figures of merit are taken after this time (s).
    pub metrics_after: f64,
}

/// Everything.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Config {
    /// Mechanics.
    pub robot: RobotParams,
    /// Servos.
    pub servo: Servo,
    /// Plant-only effects.
    pub plant: Plant,
    /// The controllers' model.
    pub nominal_model: NominalModel,
    /// Control.
    pub control: Control,
    /// Trajectory.
    pub trajectory: Trajectory,
    /// Interference.
    pub interference: Interference,
    /// Simulation.
    pub simulation: Simulation,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    geometry: Geometry,
    masses: Masses,
    servo: Servo,
    plant: Plant,
    nominal_model: NominalModel,
    control: Control,
    trajectory: Trajectory,
    interference: Interference,
    simulation: Simulation,
}

fn positive(name: &str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(Error::Config(format!(
            "{name} must be finite and > 0, got {v}"
        )))
    }
}

fn non_negative(name: &str, v: f64) -> Result<()> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(Error::Config(format!(
            "{name} must be finite and >= 0, got {v}"
        )))
    }
}

impl Config {
    /// This configuration with the paper's settings taken literally where it prints them
    /// (Table 3; robot-6pus-upu/MODEL.md 7.2 and 9, items 7-8): the PI's (0.65, 5.7); the
    /// incremental fuzzy PI's `k_e = 0.1`, `k_ec = 0.17`, `k_du = 0.75` at equal integral gain
    /// (`gain_factor` 1) with no EC filter; eq. 25 with `K_FP = 0.65`, `K_FI = 5.7` on the same
    /// scalings; the position PID of Table 3 without feedforward. What the paper does not give
    /// (the robot, the interference, the rule base's widths) stays as configured.
    pub fn paper_settings(&self) -> Config {
        let mut c = self.clone();
        c.control.force_pi = ForcePi { kp: 0.65, ki: 5.7 };
        let f = &mut c.control.fuzzy;
        (f.k_e, f.k_ec, f.k_du, f.gain_factor, f.ec_filter) = (0.1, 0.17, 0.75, 1.0, 0.0);
        c.control.fuzzy_positional = FuzzyPositional {
            k_e: 0.1,
            k_ec: 0.17,
            k_fp: 0.65,
            k_fi: 5.7,
        };
        c.control.position_law = PositionLaw::PaperPid;
        c.control.position_pid = paper_position_pid();
        c
    }

    /// The shipped defaults.
    pub fn default_config() -> Result<Config> {
        Config::from_yaml(crate::params::DEFAULT_YAML)
    }

    /// Parses and validates a configuration.
    pub fn from_yaml(text: &str) -> Result<Config> {
        let f: File = fuzzy_core::io::yaml::from_str(text).map_err(|e| {
            // A document that is not a mapping (a text file, a list, a bare word) is not a
            // configuration at all: say so, without echoing what it holds.
            match &e {
                fuzzy_core::Error::Parse { message, .. }
                    if message.starts_with("invalid type:")
                        && message.ends_with("expected struct File") =>
                {
                    Error::Config(
                        "not a YAML mapping with the keys \
                         geometry, masses, servo, plant, nominal_model, control, trajectory, \
                         interference and simulation (copy robot-6pus-upu/config/robot.yaml)"
                            .into(),
                    )
                }
                _ => Error::Config(e.to_string()),
            }
        })?;
        let c = Config {
            robot: RobotParams {
                geometry: f.geometry,
                masses: f.masses,
            },
            servo: f.servo,
            plant: f.plant,
            nominal_model: f.nominal_model,
            control: f.control,
            trajectory: f.trajectory,
            interference: f.interference,
            simulation: f.simulation,
        };
        c.validate()?;
        Ok(c)
    }

    /// Checks every number (finite, positive where it must be), naming the key.
    pub fn validate(&self) -> Result<()> {
        self.robot.validate()?;
        let s = &self.servo;
        for (n, v) in [
            ("servo.inductance", s.inductance),
            ("servo.resistance", s.resistance),
            ("servo.pole_pairs", s.pole_pairs),
            ("servo.rotor_inertia", s.rotor_inertia),
            ("servo.torque_constant", s.torque_constant),
            ("servo.inverter_time_constant", s.inverter_time_constant),
            ("servo.inverter_gain", s.inverter_gain),
            ("servo.screw_ratio", s.screw_ratio),
            ("servo.voltage_limit", s.voltage_limit),
            ("servo.current_limit", s.current_limit),
            (
                "nominal_model.platform_mass_factor",
                self.nominal_model.platform_mass_factor,
            ),
            (
                "nominal_model.rotor_inertia_factor",
                self.nominal_model.rotor_inertia_factor,
            ),
            ("control.position_gain", self.control.position_gain),
            ("control.speed_bandwidth", self.control.speed_bandwidth),
            ("control.sample_time", self.control.sample_time),
            ("control.fuzzy.k_e", self.control.fuzzy.k_e),
            ("control.fuzzy.k_ec", self.control.fuzzy.k_ec),
            ("control.fuzzy.k_du", self.control.fuzzy.k_du),
            ("control.fuzzy.gain_factor", self.control.fuzzy.gain_factor),
            (
                "control.fuzzy_positional.k_e",
                self.control.fuzzy_positional.k_e,
            ),
            (
                "control.fuzzy_positional.k_ec",
                self.control.fuzzy_positional.k_ec,
            ),
            (
                "control.fuzzy_positional.k_fp",
                self.control.fuzzy_positional.k_fp,
            ),
            (
                "control.fuzzy_positional.k_fi",
                self.control.fuzzy_positional.k_fi,
            ),
            ("trajectory.segment_time", self.trajectory.segment_time),
            (
                "interference.process_bandwidth",
                self.interference.process_bandwidth,
            ),
            ("simulation.step", self.simulation.step),
        ] {
            positive(n, v)?;
        }
        for (n, v) in [
            ("control.fuzzy.ec_filter", self.control.fuzzy.ec_filter),
            ("plant.viscous_friction", self.plant.viscous_friction),
            ("plant.coulomb_friction", self.plant.coulomb_friction),
            (
                "control.velocity_feedforward",
                self.control.velocity_feedforward,
            ),
            ("control.position_pid.kp", self.control.position_pid.kp),
            ("control.position_pid.ki", self.control.position_pid.ki),
            ("control.position_pid.kd", self.control.position_pid.kd),
            ("control.force_pi.kp", self.control.force_pi.kp),
            ("control.force_pi.ki", self.control.force_pi.ki),
            ("trajectory.dwell_time", self.trajectory.dwell_time),
            ("trajectory.initial_hold", self.trajectory.initial_hold),
            ("trajectory.final_hold", self.trajectory.final_hold),
            (
                "interference.process_sigma",
                self.interference.process_sigma,
            ),
            ("interference.sensor_sigma", self.interference.sensor_sigma),
            ("simulation.metrics_after", self.simulation.metrics_after),
        ] {
            non_negative(n, v)?;
        }
        if self.trajectory.waypoints_mm.len() < 2
            || self
                .trajectory
                .waypoints_mm
                .iter()
                .flatten()
                .any(|v| !v.is_finite())
        {
            return Err(Error::Config(
                "trajectory.waypoints_mm needs at least two finite (x, y) points".into(),
            ));
        }
        // Bounded before anything runs: the simulated time and the steps it takes.
        let duration = crate::trajectory::Trajectory::new(&self.trajectory, 0.0).duration();
        if !(duration <= MAX_DURATION) {
            return Err(Error::Config(format!(
                "the trajectory lasts {duration} s, at most {MAX_DURATION} s (trajectory: initial_hold, segment_time, dwell_time, final_hold)"
            )));
        }
        let steps = duration / self.simulation.step;
        if !(steps <= MAX_STEPS) {
            return Err(Error::Config(format!(
                "simulation.step {} over {duration} s is {steps:.3e} steps, at most {MAX_STEPS:e}",
                self.simulation.step
            )));
        }
        let ratio = self.control.sample_time / self.simulation.step;
        if (ratio - ratio.round()).abs() > 1e-9 || ratio.round() < 1.0 {
            return Err(Error::Config(format!(
                "control.sample_time ({}) must be a whole multiple of simulation.step ({})",
                self.control.sample_time, self.simulation.step
            )));
        }
        Ok(())
    }
}

/// The paper's position PID (Table 3), for configurations that do not give `position_pid`.
fn paper_position_pid() -> fuzzy_pi::PidGains {
    fuzzy_pi::PidGains::PAPER_TABLE3_POSITION
}

/// The longest trajectory a configuration may ask for (s).
pub const MAX_DURATION: f64 = 3600.0;

/// The most integration steps a scenario may take (each keeps a few samples: bounds memory).
pub const MAX_STEPS: f64 = 2e7;
