//! Conventional PI and PID controllers (parallel form), the paper's baselines, and
//! Ziegler-Nichols tuning.
//!
//! `u = kp e + ki integral(e) + kd d/dt(-y)`: the derivative acts on the measurement (no kick on
//! setpoint steps) through a first-order filter, and the integrator stops while the output is
//! saturated and the error would drive it further (conditional integration: no wind-up).

use crate::controller::{
    Controller, Limits, check_finite, check_gain, check_positive, integrate_unless_winding,
};
use crate::error::Result;

/// Parallel-form PID gains.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PidGains {
    /// Proportional gain.
    pub kp: f64,
    /// Integral gain (1/s).
    pub ki: f64,
    /// Derivative gain (s).
    pub kd: f64,
}

impl PidGains {
    /// The paper's position PID (Table 3): `K_p = 15, K_I = 50, K_D = 1.5`, i.e. `T_I = 0.3 s`,
    /// `T_D = 0.1 s` by eq. (19).
    pub const PAPER_TABLE3_POSITION: PidGains = PidGains {
        kp: 15.0,
        ki: 50.0,
        kd: 1.5,
    };

    /// The paper's conventional force PI (Table 3): `K_FP = 0.65, K_FI = 5.7`.
    pub const PAPER_TABLE3_FORCE_PI: PidGains = PidGains {
        kp: 0.65,
        ki: 5.7,
        kd: 0.0,
    };

    /// From the standard form `kp (1 + 1/(Ti s) + Td s)` (paper eq. 18-19).
    pub fn from_standard(kp: f64, ti: f64, td: f64) -> Result<PidGains> {
        check_gain("kp", kp)?;
        check_positive("ti", ti)?;
        check_gain("td", td)?;
        Ok(PidGains {
            kp,
            ki: kp / ti,
            kd: kp * td,
        })
    }
}

/// Which controller Ziegler-Nichols tunes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ZieglerNichols {
    /// `kp = 0.5 Ku`.
    P,
    /// `kp = 0.45 Ku`, `Ti = Tu / 1.2`.
    Pi,
    /// `kp = 0.6 Ku`, `Ti = Tu / 2`, `Td = Tu / 8` (the classic rule the paper cites).
    Pid,
}

impl ZieglerNichols {
    /// Gains from the ultimate gain `ku` and the ultimate period `tu` (s) of the frequency
    /// response method.
    pub fn tune(self, ku: f64, tu: f64) -> Result<PidGains> {
        check_positive("ku", ku)?;
        check_positive("tu", tu)?;
        Ok(match self {
            ZieglerNichols::P => PidGains {
                kp: 0.5 * ku,
                ki: 0.0,
                kd: 0.0,
            },
            ZieglerNichols::Pi => {
                let kp = 0.45 * ku;
                PidGains {
                    kp,
                    ki: kp / (tu / 1.2),
                    kd: 0.0,
                }
            }
            ZieglerNichols::Pid => {
                let kp = 0.6 * ku;
                PidGains {
                    kp,
                    ki: kp / (0.5 * tu),
                    kd: kp * tu / 8.0,
                }
            }
        })
    }
}

/// A PID controller: parallel form, derivative on the measurement with a first-order filter,
/// output limits, conditional-integration anti-windup.
///
/// ```
/// use fuzzy_pi::{Controller, Limits, Pid, PidGains};
/// let mut pid = Pid::new(PidGains { kp: 2.0, ki: 1.0, kd: 0.0 }, 0.01, Limits::NONE).unwrap();
/// let u = pid.update(1.0, 0.0).unwrap();
/// assert!((u - (2.0 + 0.01)).abs() < 1e-12); // kp e + ki e ts
/// ```
#[derive(Clone, Debug)]
pub struct Pid {
    gains: PidGains,
    ts: f64,
    tf: f64,
    limits: Limits,
    derivative_of: DerivativeOf,
    integral: f64,
    derivative: f64,
    /// The last measurement (derivative on the measurement) or error (on the error).
    last: Option<f64>,
    initial_integral: f64,
}

/// What a [`Pid`]'s derivative acts on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum DerivativeOf {
    /// `-y`: no kick when the setpoint steps (the default).
    #[default]
    Measurement,
    /// The error `r - y`, as the textbook law `kp e + ki integral(e) + kd e'` writes it (the
    /// paper's eq. 18).
    Error,
}

impl Pid {
    /// A PID with sample time `ts` (s) and a derivative filter of `kd/kp / 10` (s), the usual
    /// `N = 10`.
    pub fn new(gains: PidGains, ts: f64, limits: Limits) -> Result<Pid> {
        let tf = if gains.kp != 0.0 && gains.kd != 0.0 {
            (gains.kd / gains.kp).abs() / 10.0
        } else {
            0.0
        };
        Self::with_filter(gains, ts, tf, limits)
    }

    /// A PID with an explicit derivative filter time constant `tf >= 0` (s).
    pub fn with_filter(gains: PidGains, ts: f64, tf: f64, limits: Limits) -> Result<Pid> {
        check_gain("kp", gains.kp)?;
        check_gain("ki", gains.ki)?;
        check_gain("kd", gains.kd)?;
        check_positive("ts", ts)?;
        if !(tf.is_finite() && tf >= 0.0) {
            return Err(crate::error::param(
                "tf",
                format!("must be finite and >= 0, got {tf}"),
            ));
        }
        Limits::new(limits.min, limits.max)?;
        Ok(Pid {
            gains,
            ts,
            tf,
            limits,
            derivative_of: DerivativeOf::Measurement,
            integral: 0.0,
            derivative: 0.0,
            last: None,
            initial_integral: 0.0,
        })
    }

    /// The same PID with its derivative on `source` (the first sample gives no derivative
    /// either way).
    pub fn derivative_of(mut self, source: DerivativeOf) -> Pid {
        self.derivative_of = source;
        self
    }

    /// Starts bumplessly from output `u0`: the integrator is set so that the first command, at
    /// zero error, is `u0`. [`Controller::reset`] returns to this start.
    pub fn start_from(mut self, u0: f64) -> Result<Pid> {
        check_gain("u0", u0)?;
        self.initial_integral = self.limits.clamp(u0);
        self.integral = self.initial_integral;
        Ok(self)
    }

    /// The gains.
    pub fn gains(&self) -> PidGains {
        self.gains
    }

    /// The integrator's contribution to the output (in output units).
    pub fn integral(&self) -> f64 {
        self.integral
    }
}

impl Controller for Pid {
    fn update(&mut self, setpoint: f64, measurement: f64) -> Result<f64> {
        check_finite(setpoint, measurement)?;
        let e = setpoint - measurement;
        // Derivative of -y (or of e), filtered (backward Euler); none on the first sample.
        let slope = match self.derivative_of {
            DerivativeOf::Measurement => {
                let dy = measurement - self.last.unwrap_or(measurement);
                self.last = Some(measurement);
                -(self.gains.kd * dy)
            }
            DerivativeOf::Error => {
                let de = e - self.last.unwrap_or(e);
                self.last = Some(e);
                self.gains.kd * de
            }
        };
        self.derivative = (self.tf * self.derivative + slope) / (self.tf + self.ts);
        let step = self.gains.ki * e * self.ts;
        let p = self.gains.kp * e;
        self.integral = integrate_unless_winding(
            &self.limits,
            self.integral,
            step,
            p + self.integral + step + self.derivative,
        );
        Ok(self.limits.clamp(p + self.integral + self.derivative))
    }

    fn reset(&mut self) {
        self.integral = self.initial_integral;
        self.derivative = 0.0;
        self.last = None;
    }
}

/// A PI controller: a [`Pid`] without derivative.
#[derive(Clone, Debug)]
pub struct Pi(Pid);

impl Pi {
    /// A PI `u = kp e + ki integral(e)` with sample time `ts` (s).
    pub fn new(kp: f64, ki: f64, ts: f64, limits: Limits) -> Result<Pi> {
        Ok(Pi(Pid::with_filter(
            PidGains { kp, ki, kd: 0.0 },
            ts,
            0.0,
            limits,
        )?))
    }

    /// Starts bumplessly from output `u0`.
    pub fn start_from(self, u0: f64) -> Result<Pi> {
        Ok(Pi(self.0.start_from(u0)?))
    }

    /// The gains `(kp, ki)`.
    pub fn gains(&self) -> (f64, f64) {
        (self.0.gains.kp, self.0.gains.ki)
    }

    /// The integrator's contribution to the output.
    pub fn integral(&self) -> f64 {
        self.0.integral
    }
}

impl Controller for Pi {
    fn update(&mut self, setpoint: f64, measurement: f64) -> Result<f64> {
        self.0.update(setpoint, measurement)
    }
    fn reset(&mut self) {
        self.0.reset()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ziegler_nichols_classic_values() {
        let g = ZieglerNichols::Pid.tune(20.0, 0.5).unwrap();
        assert_eq!(
            g,
            PidGains {
                kp: 12.0,
                ki: 48.0,
                kd: 0.75
            }
        );
        let g = ZieglerNichols::Pi.tune(20.0, 1.2).unwrap();
        assert!((g.kp - 9.0).abs() < 1e-12 && (g.ki - 9.0).abs() < 1e-12);
        assert_eq!(ZieglerNichols::P.tune(4.0, 1.0).unwrap().kp, 2.0);
        assert!(ZieglerNichols::Pid.tune(-1.0, 1.0).is_err());
    }

    #[test]
    fn table3_is_consistent_with_eq19() {
        let g = PidGains::from_standard(15.0, 0.3, 0.1).unwrap();
        assert!((g.ki - PidGains::PAPER_TABLE3_POSITION.ki).abs() < 1e-12);
        assert!((g.kd - PidGains::PAPER_TABLE3_POSITION.kd).abs() < 1e-12);
    }

    #[test]
    fn derivative_acts_on_measurement_only() {
        let mut pid = Pid::with_filter(
            PidGains {
                kp: 0.0,
                ki: 0.0,
                kd: 1.0,
            },
            0.1,
            0.0,
            Limits::NONE,
        )
        .unwrap();
        assert_eq!(pid.update(0.0, 0.0).unwrap(), 0.0);
        assert_eq!(
            pid.update(5.0, 0.0).unwrap(),
            0.0,
            "setpoint step gives no kick"
        );
        assert!(
            (pid.update(5.0, 1.0).unwrap() + 10.0).abs() < 1e-12,
            "-kd dy/dt"
        );
    }

    #[test]
    fn derivative_on_the_error_kicks_on_a_setpoint_step() {
        let gains = PidGains {
            kp: 0.0,
            ki: 0.0,
            kd: 1.0,
        };
        let mut pid = Pid::with_filter(gains, 0.1, 0.0, Limits::NONE)
            .unwrap()
            .derivative_of(DerivativeOf::Error);
        assert_eq!(
            pid.update(0.0, 0.0).unwrap(),
            0.0,
            "none on the first sample"
        );
        assert!(
            (pid.update(5.0, 0.0).unwrap() - 50.0).abs() < 1e-12,
            "kd de/dt"
        );
        assert!((pid.update(5.0, 1.0).unwrap() + 10.0).abs() < 1e-12);
    }

    #[test]
    fn non_finite_inputs_are_errors_and_change_nothing() {
        let mut pi = Pi::new(1.0, 1.0, 0.1, Limits::NONE).unwrap();
        pi.update(1.0, 0.0).unwrap();
        let before = pi.integral();
        assert!(pi.update(f64::NAN, 0.0).is_err());
        assert!(pi.update(1.0, f64::INFINITY).is_err());
        assert_eq!(pi.integral(), before);
    }
}
