//! Branches 1-5 under cascade position control: a position law gives each slider's speed
//! command, and a speed PI ([`fuzzy_pi::Pi`], conditional integration against the current
//! limit) the motor's current command.
//!
//! The position law is P with velocity feedforward (`p_pi`, the default) or the paper's PID on
//! the slider error without feedforward (`paper_pid`, [`fuzzy_pi::Pid`] with its derivative on
//! the error).

use crate::config::{Config, PositionLaw};
use crate::error::{Error, Result};
use crate::model::kinematics::Sliders;
use fuzzy_pi::{Controller, DerivativeOf, Limits, Pi, Pid};

/// How each slider's speed command is made.
#[derive(Clone, Debug)]
enum Law {
    /// `omega_ref = (k_ff rho_d' + K_pp (rho_d - rho)) / K_s`.
    PPi {
        position_gain: f64,
        velocity_feedforward: f64,
    },
    /// `omega_ref = PID(rho_d - rho) / K_s`.
    PaperPid(Box<[Pid; 5]>),
}

/// The five position-controlled branches.
#[derive(Clone, Debug)]
pub struct PositionLoops {
    law: Law,
    /// The speed PIs (A per rad/s), limited to the current limit.
    speed: [Pi; 5],
    /// The speed PI's gains, sample time and limits, to restart it from a current.
    speed_pi: (f64, f64, f64, Limits),
    /// Screw ratio (m/rad).
    ks: f64,
}

impl PositionLoops {
    /// The loops of `cfg`, their integrators at zero.
    pub fn new(cfg: &Config) -> Result<PositionLoops> {
        let (c, sv) = (&cfg.control, &cfg.servo);
        let ts = c.sample_time;
        // The speed PI: its bandwidth `speed_bandwidth` on the rotor inertia, integral corner
        // a quarter of it.
        let kpv = sv.rotor_inertia * c.speed_bandwidth / sv.torque_constant;
        let kiv = kpv * c.speed_bandwidth / 4.0;
        let limits = Limits::new(-sv.current_limit, sv.current_limit).map_err(config)?;
        let pi = || Pi::new(kpv, kiv, ts, limits).map_err(config);
        let law = match c.position_law {
            PositionLaw::PPi => Law::PPi {
                position_gain: c.position_gain,
                velocity_feedforward: c.velocity_feedforward,
            },
            PositionLaw::PaperPid => {
                let pid = || {
                    Pid::with_filter(c.position_pid, ts, 0.0, Limits::NONE)
                        .map(|p| p.derivative_of(DerivativeOf::Error))
                        .map_err(config)
                };
                Law::PaperPid(Box::new([pid()?, pid()?, pid()?, pid()?, pid()?]))
            }
        };
        Ok(PositionLoops {
            law,
            speed: [pi()?, pi()?, pi()?, pi()?, pi()?],
            speed_pi: (kpv, kiv, ts, limits),
            ks: sv.screw_ratio,
        })
    }

    /// Starts the speed PIs bumplessly from the motors' currents.
    pub fn start_from(&mut self, currents: &[f64; 6]) -> Result<()> {
        let (kp, ki, ts, limits) = self.speed_pi;
        for (pi, &i0) in self.speed.iter_mut().zip(currents) {
            *pi = Pi::new(kp, ki, ts, limits)
                .and_then(|p| p.start_from(i0))
                .map_err(config)?;
        }
        Ok(())
    }

    /// The current commands (A) of branches 1-5 for desired sliders `rho_d` moving at
    /// `rhod_d`, measured at `rho` moving at `rhod`.
    pub fn currents(
        &mut self,
        rho_d: &Sliders,
        rhod_d: &Sliders,
        rho: &Sliders,
        rhod: &Sliders,
    ) -> Result<[f64; 5]> {
        let ks = self.ks;
        let mut i_ref = [0.0; 5];
        for k in 0..5 {
            let omega = rhod[k] / ks;
            let omega_ref = match &mut self.law {
                Law::PPi {
                    position_gain,
                    velocity_feedforward,
                } => {
                    (*velocity_feedforward * rhod_d[k] + *position_gain * (rho_d[k] - rho[k])) / ks
                }
                Law::PaperPid(pids) => pids[k].update(rho_d[k], rho[k]).map_err(config)? / ks,
            };
            i_ref[k] = self.speed[k].update(omega_ref, omega).map_err(config)?;
        }
        Ok(i_ref)
    }
}

pub(crate) fn config(e: impl std::fmt::Display) -> Error {
    Error::Config(e.to_string())
}
