//! Branch 6 under force control: its reference thrust is the weighted minimum-norm split of the
//! nominal model's generalised force at the measured pose, and its current command that thrust
//! with the feedback `u_F` of the force law (PI, fuzzy PI or none) and the rotor inertia's
//! feedforward.

use super::position::config;
use crate::config::Config;
use crate::error::{Error, Result};
use crate::model::dynamics::{self, Dynamics, Generalised};
use crate::model::kinematics::{Pose, PoseState};
use crate::model::plant::Rates;
use fuzzy_pi::{Controller, ErrorSign, Form, FuzzyPi, FuzzyPiConfig, Limits, Pi, Rate};

/// The branch-6 force controller.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ForceLaw {
    /// Model feedforward only (`u_F = 0`).
    Feedforward,
    /// The conventional PI of Table 3.
    Pi,
    /// A PI at the fuzzy PI's small-signal gains (`gain_factor` times Table 3's): the fair
    /// comparison, where the two differ only by the rule base's nonlinearity.
    PiMatched,
    /// The fuzzy PI over the paper's rule base (incremental: eqs. 22-23).
    FuzzyPi,
    /// The positional fuzzy PI over the same rule base (eq. 25 corrected:
    /// `u_F = k_fp F + k_fi integral(F dt)`, `control.fuzzy_positional`).
    FuzzyPiPositional,
}

impl ForceLaw {
    /// The law near zero error, path by path (`u_F` in N, the error in N): Table 3's PI for
    /// the PI; for the fuzzy PI `K_I = gain_factor K_FI` and `K_P = K_I k_ec / k_e` through
    /// the EC filter (the surface's two slopes at the origin are equal for Table 1:
    /// robot-6pus-upu/MODEL.md 7.2), and the matched PI runs at those without a filter; for
    /// the positional fuzzy PI `k_fp k_e` direct, `k_fi k_ec` through the filter,
    /// `K_I = k_fi k_e` and `K_D = k_fp k_ec`; none for feedforward.
    pub fn small_signal(self, cfg: &Config) -> Option<SmallSignal> {
        let (kp, ki) = (cfg.control.force_pi.kp, cfg.control.force_pi.ki);
        let f = &cfg.control.fuzzy;
        let ki_eq = f.gain_factor * ki;
        let p = &cfg.control.fuzzy_positional;
        let pi = |kp, ki| SmallSignal {
            kp_direct: kp,
            kp_filtered: 0.0,
            ki,
            kd: 0.0,
        };
        match self {
            ForceLaw::Feedforward => None,
            ForceLaw::Pi => Some(pi(kp, ki)),
            ForceLaw::PiMatched => Some(pi(ki_eq * f.k_ec / f.k_e, ki_eq)),
            ForceLaw::FuzzyPi => Some(SmallSignal {
                kp_direct: 0.0,
                kp_filtered: ki_eq * f.k_ec / f.k_e,
                ki: ki_eq,
                kd: 0.0,
            }),
            ForceLaw::FuzzyPiPositional => Some(SmallSignal {
                kp_direct: p.k_fp * p.k_e,
                kp_filtered: p.k_fi * p.k_ec,
                ki: p.k_fi * p.k_e,
                kd: p.k_fp * p.k_ec,
            }),
        }
    }

    /// The small-signal gains `(K_P, K_I)` the law runs with under `cfg` (both proportional
    /// paths of [`ForceLaw::small_signal`] together); none for feedforward.
    pub fn small_signal_gains(self, cfg: &Config) -> Option<(f64, f64)> {
        self.small_signal(cfg)
            .map(|g| (g.kp_direct + g.kp_filtered, g.ki))
    }

    /// The small-signal derivative gain `K_D` (N s/N): `k_fp k_ec` for the positional fuzzy
    /// PI, 0 for the others.
    pub fn small_signal_kd(self, cfg: &Config) -> f64 {
        self.small_signal(cfg).map_or(0.0, |g| g.kd)
    }

    /// The law's name in the outputs (`feedforward`, `pi`, `pi_matched`, `fuzzy_pi`,
    /// `fuzzy_pi_positional`).
    pub fn name(self) -> &'static str {
        match self {
            ForceLaw::Feedforward => "feedforward",
            ForceLaw::Pi => "pi",
            ForceLaw::PiMatched => "pi_matched",
            ForceLaw::FuzzyPi => "fuzzy_pi",
            ForceLaw::FuzzyPiPositional => "fuzzy_pi_positional",
        }
    }
}

/// A force law near zero error: `u_F = kp_direct e + kp_filtered e_f + K_I integral(e) +
/// K_D de_f/dt`, `e_f` the error through the fuzzy PIs' EC filter (none for the PIs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SmallSignal {
    /// Proportional gain on the error itself.
    pub kp_direct: f64,
    /// Proportional gain on the filtered error.
    pub kp_filtered: f64,
    /// Integral gain (1/s).
    pub ki: f64,
    /// Derivative gain (s), on the filtered error.
    pub kd: f64,
}

/// A small sinusoid added to branch 6's force correction `u_F` (N) at every controller tick,
/// `amplitude cos(2 pi hz k Ts)` at tick `k` (a cosine, so that it is not zero at the Nyquist
/// frequency): what measures the force loop's frequency response.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Probe {
    /// Amplitude (N).
    pub amplitude: f64,
    /// Frequency (Hz).
    pub hz: f64,
}

enum Feedback {
    None,
    Pi(Pi),
    Fuzzy(Box<FuzzyPi>),
}

/// The fuzzy PI of `law` (incremental or positional) over `rule_base`, its output `U`
/// normalised to slope 1 at the origin so that the gains are those of robot-6pus-upu/MODEL.md 7.2.
fn fuzzy_law(
    cfg: &Config,
    law: ForceLaw,
    rule_base: Option<&fuzzy_core::Engine>,
) -> Result<FuzzyPi> {
    let engine = rule_base
        .ok_or_else(|| Error::Config("the fuzzy PI needs a rule base".into()))?
        .clone();
    let g = fuzzy_pi::linearize::local_gains(&engine, 0.0, 0.0)
        .map_err(|e| Error::Config(format!("control.fuzzy.rule_base: {e}")))?;
    // The signed slope dF/dE at the origin: U = F / slope has dU/dE = 1 whatever the rule
    // base's sign (Table 1's slope is negative: it gives PB for E = NB).
    let slope = g.k1;
    // The gains below divide by the slope: a flat surface has no gain to match.
    if !(slope.is_finite() && slope != 0.0) {
        return Err(Error::Config(format!(
            "control.fuzzy.rule_base: the surface's slope dU/dE at (0, 0) is {slope}, \
             but the fuzzy PI's gain is set by it (robot-6pus-upu/MODEL.md 7.2): it \
             must be finite and non-zero, as a rule base over E and EC centred on 0 has"
        )));
    }
    // The small-signal gains (ForceLaw::small_signal_gains) take dU/dEC = dU/dE, as Table 1
    // has it: a rule base whose slopes differ would run at other gains than reported.
    if !((g.k2 - g.k1).abs() <= 1e-3 * g.k1.abs()) {
        return Err(Error::Config(format!(
            "control.fuzzy.rule_base: the surface's slopes at (0, 0) differ (dU/dE {}, dU/dEC \
             {}): the force laws' small-signal gains assume them equal (robot-6pus-upu/MODEL.md \
             7.2), as Table 1 has them",
            g.k1, g.k2
        )));
    }
    let ts = cfg.control.sample_time;
    let f = &cfg.control.fuzzy;
    let (k_e, k_ec, form) = match law {
        ForceLaw::FuzzyPiPositional => {
            // u_F = k_fp U + k_fi integral(U dt) with U = F / slope.
            let p = &cfg.control.fuzzy_positional;
            let form = Form::Positional {
                k_fp: p.k_fp / slope,
                k_fi: p.k_fi / slope,
            };
            (p.k_e, p.k_ec, form)
        }
        ForceLaw::FuzzyPi => {
            // u'_F = G k_du U with U = F / slope (so that dU/dE = 1 at the origin) and
            // G = factor K_FI / (k_du k_e): K_I,eq = G k_du k_e = factor K_FI and
            // K_P,eq = G k_du k_ec = factor K_FP, equal linearisation with the PI for
            // factor 1 (robot-6pus-upu/MODEL.md 7.2). The slope divides once, in U.
            let g = f.gain_factor * cfg.control.force_pi.ki / (f.k_du * f.k_e);
            let k_du = g * f.k_du * ts / slope;
            (f.k_e, f.k_ec, Form::Incremental { k_du })
        }
        ForceLaw::Feedforward | ForceLaw::Pi | ForceLaw::PiMatched => {
            return Err(Error::Config(format!(
                "the {} law has no fuzzy PI",
                law.name()
            )));
        }
    };
    let fc = FuzzyPiConfig {
        k_e,
        k_ec,
        form,
        ts,
        error_sign: ErrorSign::SetpointMinusMeasurement,
        rate: Rate::PerSecond,
        ec_filter: (f.ec_filter > 0.0).then_some(f.ec_filter),
        limits: Limits::NONE,
        initial_output: 0.0,
    };
    FuzzyPi::new(engine, fc).map_err(config)
}

/// The force-controlled branch.
pub struct ForceBranch {
    law: ForceLaw,
    feedback: Feedback,
    /// The controllers' model of the mechanism (a mismatched platform mass).
    nominal: Dynamics,
    /// Screw ratio (m/rad), torque constant (N m/A), current limit (A).
    ks: f64,
    kt: f64,
    current_limit: f64,
    /// The nominal rotor inertia (kg m^2), for the feedforward of the slider's acceleration.
    rotor_inertia: f64,
    /// The last reference thrust (N).
    reference: f64,
    /// A sine added to `u_F`, the controller's sample time and the ticks so far.
    probe: Option<Probe>,
    ts: f64,
    ticks: u64,
}

impl ForceBranch {
    /// The branch of `cfg` under `law`; the fuzzy PI runs `rule_base` (inputs E, EC).
    pub fn new(
        cfg: &Config,
        law: ForceLaw,
        rule_base: Option<&fuzzy_core::Engine>,
    ) -> Result<ForceBranch> {
        let ts = cfg.control.sample_time;
        let feedback = match law {
            ForceLaw::Feedforward => Feedback::None,
            ForceLaw::Pi | ForceLaw::PiMatched => {
                let (kp, ki) = law
                    .small_signal_gains(cfg)
                    .unwrap_or((cfg.control.force_pi.kp, cfg.control.force_pi.ki));
                Feedback::Pi(Pi::new(kp, ki, ts, Limits::NONE).map_err(config)?)
            }
            ForceLaw::FuzzyPi | ForceLaw::FuzzyPiPositional => {
                Feedback::Fuzzy(Box::new(fuzzy_law(cfg, law, rule_base)?))
            }
        };
        let mut nominal_robot = cfg.robot.clone();
        nominal_robot.masses.platform *= cfg.nominal_model.platform_mass_factor;
        let sv = &cfg.servo;
        Ok(ForceBranch {
            law,
            feedback,
            nominal: Dynamics::new(&nominal_robot),
            ks: sv.screw_ratio,
            kt: sv.torque_constant,
            current_limit: sv.current_limit,
            rotor_inertia: sv.rotor_inertia * cfg.nominal_model.rotor_inertia_factor,
            reference: 0.0,
            probe: None,
            ts,
            ticks: 0,
        })
    }

    /// The force law.
    pub fn law(&self) -> ForceLaw {
        self.law
    }

    /// The last reference thrust (N).
    pub fn reference(&self) -> f64 {
        self.reference
    }

    /// Adds `probe` to `u_F` from the next tick on (its phase counted from the first tick).
    pub fn probe(&mut self, probe: Probe) {
        self.probe = Some(probe);
    }

    /// Starts from a reference thrust (the plant at rest).
    pub fn start_from(&mut self, reference: f64) {
        self.reference = reference;
    }

    /// The current command (A) of branch 6 at the measured pose `(qm, qdm)` whose state is
    /// `sm` and Jacobian rates `rates`, for the desired pose's acceleration `qdd` and its
    /// slider 6's `rhodd6` (without the Jacobian rate), the thrust measured `f6_meas`.
    pub fn current(
        &mut self,
        sm: &PoseState,
        qdm: &Pose,
        (jd_qd, jwd_qd): Rates,
        qdd: &Pose,
        rhodd6: f64,
        f6_meas: f64,
    ) -> Result<f64> {
        let mm = self.nominal.model(sm, qdm, &jd_qd, &jwd_qd);
        let fprime: Generalised = mm.m * qdd + mm.n;
        let tau = dynamics::min_norm(sm, &fprime, &[1.0; 6])?;
        self.reference = tau[5];
        let u_f = match &mut self.feedback {
            Feedback::None => 0.0,
            Feedback::Pi(pi) => pi.update(self.reference, f6_meas).map_err(config)?,
            Feedback::Fuzzy(fz) => fz.update(self.reference, f6_meas).map_err(config)?,
        } + self.probe.map_or(0.0, |p| {
            p.amplitude * (2.0 * core::f64::consts::PI * p.hz * self.ticks as f64 * self.ts).cos()
        });
        self.ticks += 1;
        // Feedforward of the rotor inertia along the desired slider acceleration, with the
        // Jacobian rate of the measured pose (micrometres from the desired one).
        let rhodd6 = rhodd6 + jd_qd[5];
        let (ks, kt) = (self.ks, self.kt);
        Ok(
            ((ks * (self.reference + u_f) + self.rotor_inertia * rhodd6 / ks) / kt)
                .clamp(-self.current_limit, self.current_limit),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// With `gain_factor` 1 the fuzzy PI's linearised loop gains, as fuzzy-pi's analysis
    /// computes them from the controller it runs, are the PI's (equal linearisation); the
    /// matched PI reports the same gains.
    #[test]
    fn gain_factor_one_is_equal_linearisation() {
        let mut cfg = Config::default_config().unwrap();
        cfg.control.fuzzy.gain_factor = 1.0;
        let engine = fuzzy_core::Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1).unwrap();
        let branch = ForceBranch::new(&cfg, ForceLaw::FuzzyPi, Some(&engine)).unwrap();
        let Feedback::Fuzzy(fz) = &branch.feedback else {
            panic!("not a fuzzy PI");
        };
        let g = fuzzy_pi::linearize::local_gains(fz.engine(), 0.0, 0.0).unwrap();
        let [k1, k2] = fuzzy_pi::analysis::loop_gains(fz, g).unwrap();
        let (kp, ki) = (cfg.control.force_pi.kp, cfg.control.force_pi.ki);
        // u = u + K1 Ts e + K2 (e - e_prev): K1 is the integral gain, K2 the proportional.
        assert!((k1 - ki).abs() <= 1e-9 * ki, "K_I {k1} against {ki}");
        assert!((k2 - kp).abs() <= 1e-3 * kp, "K_P {k2} against {kp}");
        let (mp, mi) = ForceLaw::PiMatched.small_signal_gains(&cfg).unwrap();
        assert!((mp - kp).abs() <= 1e-12 && (mi - ki).abs() <= 1e-12);
    }

    /// The positional fuzzy PI's small-signal gains, as its controller's own surface slopes
    /// give them, are the ones it reports: `K_I = k_fi k_e`, `K_P = k_fp k_e + k_fi k_ec`,
    /// `K_D = k_fp k_ec`.
    #[test]
    fn positional_gains_are_its_linearisation() {
        let cfg = Config::default_config().unwrap();
        let engine = fuzzy_core::Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1).unwrap();
        let branch = ForceBranch::new(&cfg, ForceLaw::FuzzyPiPositional, Some(&engine)).unwrap();
        let Feedback::Fuzzy(fz) = &branch.feedback else {
            panic!("not a fuzzy PI");
        };
        let c = fz.config();
        let Form::Positional { k_fp, k_fi } = c.form else {
            panic!("not positional");
        };
        let g = fuzzy_pi::linearize::local_gains(fz.engine(), 0.0, 0.0).unwrap();
        let (p, d) = (g.k1 * c.k_e, g.k2 * c.k_ec);
        let (kp, ki) = ForceLaw::FuzzyPiPositional
            .small_signal_gains(&cfg)
            .unwrap();
        let kd = ForceLaw::FuzzyPiPositional.small_signal_kd(&cfg);
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-3 * b.abs();
        assert!(close(k_fi * p, ki), "K_I {} against {ki}", k_fi * p);
        assert!(
            close(k_fp * p + k_fi * d, kp),
            "K_P {} against {kp}",
            k_fp * p + k_fi * d
        );
        assert!(close(k_fp * d, kd), "K_D {} against {kd}", k_fp * d);
    }

    /// A rule base of the usual sign (U rising with E: Table 1 with its output terms
    /// mirrored) gets negative feedback too: the gains divide by the signed slope.
    #[test]
    fn either_slope_sign_gives_negative_feedback() {
        let cfg = Config::default_config().unwrap();
        let text = fuzzy_core::io::yaml::PAPER_TABLE1;
        let at = text.find("outputs:").unwrap();
        let mirrored = text[at..]
            .replace("mean: -", "mean: @")
            .replace("mean: ", "mean: -")
            .replace("mean: -@", "mean: ");
        let engine =
            fuzzy_core::Engine::from_yaml_str(&format!("{}{mirrored}", &text[..at])).unwrap();
        let g = fuzzy_pi::linearize::local_gains(&engine, 0.0, 0.0).unwrap();
        assert!(g.k1 > 0.0, "the mirrored table's slope {}", g.k1);
        for law in [ForceLaw::FuzzyPi, ForceLaw::FuzzyPiPositional] {
            let branch = ForceBranch::new(&cfg, law, Some(&engine)).unwrap();
            let Feedback::Fuzzy(fz) = &branch.feedback else {
                panic!("not a fuzzy PI");
            };
            // One step of a positive error (setpoint above the measurement) raises u_F.
            let mut fz = fz.clone();
            let u = fz.update(1.0, 0.0).unwrap();
            assert!(u > 0.0, "{law:?}: u_F {u}");
        }
        // And Table 1 itself, of the other sign, does the same.
        let table1 = fuzzy_core::Engine::from_yaml_str(text).unwrap();
        for law in [ForceLaw::FuzzyPi, ForceLaw::FuzzyPiPositional] {
            let branch = ForceBranch::new(&cfg, law, Some(&table1)).unwrap();
            let Feedback::Fuzzy(fz) = &branch.feedback else {
                panic!("not a fuzzy PI");
            };
            let mut fz = fz.clone();
            assert!(fz.update(1.0, 0.0).unwrap() > 0.0, "{law:?}");
        }
    }
}
