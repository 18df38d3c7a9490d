//! PMSM + inverter + current loop per axis (MODEL.md section 6): the reduced first-order
//! current model, or the q-axis circuit with inverter lag and a PI current controller at 10 kHz.

use crate::config::{CurrentModel, Servo};

/// One axis's current loop.
#[derive(Clone, Copy, Debug, Default)]
pub struct CurrentLoop {
    /// q-axis current (A).
    pub i: f64,
    /// Inverter output voltage (V), full model.
    pub uq: f64,
    /// PI integrator (V), full model.
    pub integral: f64,
}

/// Gains of the full model's current PI (technical optimum).
pub fn current_pi(s: &Servo) -> (f64, f64) {
    let tl = s.inductance / s.resistance;
    let kp = s.resistance * tl / (2.0 * s.inverter_gain * s.inverter_time_constant);
    (kp, kp / tl)
}

impl CurrentLoop {
    /// Advances the loop by `h` with reference `i_ref`, motor speed `omega` (rad/s, held over the
    /// step); returns the mean current over the step (what the torque integrates to).
    pub fn step(&mut self, s: &Servo, i_ref: f64, omega: f64, h: f64) -> f64 {
        match s.current_model {
            CurrentModel::Reduced => {
                let tc = 2.0 * s.inverter_time_constant;
                let a = (-h / tc).exp();
                let i0 = self.i;
                self.i = i_ref + (i0 - i_ref) * a;
                // Mean of i_ref + (i0 - i_ref) e^(-t/tc) over [0, h].
                i_ref + (i0 - i_ref) * tc * (1.0 - a) / h
            }
            CurrentModel::Full => {
                let (kp, ki) = current_pi(s);
                let n = ((h / 1e-5).round() as usize).max(1);
                let dt = h / n as f64;
                let (ai, au) = (
                    (-dt * s.resistance / s.inductance).exp(),
                    (-dt / s.inverter_time_constant).exp(),
                );
                let mut sum = 0.0;
                for _ in 0..n {
                    let err = i_ref - self.i;
                    self.integral += ki * err * dt;
                    let uc = kp * err + self.integral;
                    let target = (s.inverter_gain * uc).clamp(-s.voltage_limit, s.voltage_limit);
                    self.uq = target + (self.uq - target) * au;
                    // L di/dt = uq - R i - Ke omega: exact for constant uq and omega.
                    let i_inf = (self.uq - s.torque_constant * omega) / s.resistance;
                    self.i = i_inf + (self.i - i_inf) * ai;
                    sum += self.i;
                }
                sum / n as f64
            }
        }
    }
}
