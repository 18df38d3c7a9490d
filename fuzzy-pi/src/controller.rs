//! The small interface every controller of this crate shares, and output limits.

use crate::error::{Error, Result, param};

/// A sampled controller: one call per sample, allocating nothing.
pub trait Controller {
    /// Takes the setpoint and the measurement of this sample, returns the command.
    /// A NaN or infinite argument is an error and leaves the state unchanged.
    fn update(&mut self, setpoint: f64, measurement: f64) -> Result<f64>;

    /// Returns to the state it had when built: the next `update` behaves exactly like the first.
    fn reset(&mut self);
}

/// Output limits `min <= u <= max` (either may be infinite).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Limits {
    /// Lower limit.
    pub min: f64,
    /// Upper limit.
    pub max: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits::NONE
    }
}

impl Limits {
    /// No limits.
    pub const NONE: Limits = Limits {
        min: f64::NEG_INFINITY,
        max: f64::INFINITY,
    };

    /// `[min, max]`, checked: not NaN, `min < max`.
    pub fn new(min: f64, max: f64) -> Result<Limits> {
        if min.is_nan() || max.is_nan() || min >= max {
            return Err(param(
                "limits",
                format!("need min < max, got [{min}, {max}]"),
            ));
        }
        Ok(Limits { min, max })
    }

    /// `u` clamped into the limits.
    #[inline]
    pub fn clamp(&self, u: f64) -> f64 {
        u.clamp(self.min, self.max)
    }

    /// Whether `u` lies outside the limits.
    #[inline]
    pub fn saturates(&self, u: f64) -> bool {
        u > self.max || u < self.min
    }
}

pub(crate) fn check_finite(setpoint: f64, measurement: f64) -> Result<()> {
    if !setpoint.is_finite() {
        return Err(Error::NonFinite {
            what: "setpoint",
            value: setpoint,
        });
    }
    if !measurement.is_finite() {
        return Err(Error::NonFinite {
            what: "measurement",
            value: measurement,
        });
    }
    Ok(())
}

pub(crate) fn check_positive(name: &'static str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(param(name, format!("must be finite and > 0, got {v}")))
    }
}

pub(crate) fn check_gain(name: &'static str, v: f64) -> Result<()> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(param(name, format!("must be finite, got {v}")))
    }
}

/// Conditional integration: the integrator may move only if that does not drive a saturated
/// output further out. Returns the new integrator value.
#[inline]
pub(crate) fn integrate_unless_winding(
    limits: &Limits,
    integral: f64,
    step: f64,
    unclamped_with_step: f64,
) -> f64 {
    let pushes_out = (unclamped_with_step > limits.max && step > 0.0)
        || (unclamped_with_step < limits.min && step < 0.0);
    if pushes_out {
        integral
    } else {
        integral + step
    }
}
