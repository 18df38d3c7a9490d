//! The linearised stability analysis of the fuzzy PI loop (paper eqs. 26-35), made sound.
//!
//! With the fuzzy map linearised to `u = K1 e + K2 ec` (paper eq. 28, `e = r - y`), two loops:
//!
//! - [`LoopForm::Paper`]: the paper's eq. 30, `Phi = (I + K2 B C)^-1 (A - K1 B C)`, which is a
//!   **PD** law on the plant (defined only when `1 + K2 C B != 0`);
//! - [`LoopForm::Pi`]: the loop the incremental fuzzy PI really forms, `u' = K1 e + K2 e'`, with
//!   the controller's state appended: `d/dt [x; u] = [[A, B], [-K1 C - K2 C A, -K2 C B]] [x; u]`
//!   (robot-6pus-upu/MODEL.md section 10).
//!
//! Either in continuous time, or — as a digital controller really runs — sampled: the plant by
//! its zero-order-hold equivalent and the law in its discrete form
//! (`Paper`: `u(k) = K1 e(k) + K2 (e(k) - e(k-1)) / Ts`;
//! `Pi`: `u(k) = u(k-1) + K1 Ts e(k) + K2 (e(k) - e(k-1))`). A continuous analysis alone can call a
//! loop stable that the sampled controller makes oscillate: the paper's literal gains are such a
//! case.
//!
//! Stability is decided twice and the two verdicts are cross-checked: by the eigenvalues of the
//! closed-loop matrix, and by the Lyapunov equation with `Q = I` (`P` positive definite).

use crate::error::{Error, Result};
use crate::lyapunov::{self, Lyapunov};
use crate::state_space::StateSpace;
use nalgebra::DMatrix;

/// Which closed loop.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LoopForm {
    /// The paper's eq. 30 (a PD law).
    Paper,
    /// The PI loop, augmented with the controller state.
    Pi,
}

/// Continuous time, or sampled with a zero-order hold.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Time {
    /// `x' = Phi x`.
    Continuous,
    /// `x(k+1) = Phi x(k)`.
    Discrete {
        /// Sample time (s).
        ts: f64,
    },
}

/// The closed-loop matrix `Phi` for gains `k1`, `k2`.
pub fn closed_loop(
    plant: &StateSpace,
    k1: f64,
    k2: f64,
    form: LoopForm,
    time: Time,
) -> Result<DMatrix<f64>> {
    if !(k1.is_finite() && k2.is_finite()) {
        return Err(Error::Parameter {
            name: "k1, k2",
            message: format!("must be finite, got {k1}, {k2}"),
        });
    }
    let n = plant.order();
    let (a, b, c) = (&plant.a, &plant.b, &plant.c);
    match (form, time) {
        (LoopForm::Paper, Time::Continuous) => {
            let cb = (c * b)[(0, 0)];
            if (1.0 + k2 * cb).abs() <= 1e-12 * (1.0 + (k2 * cb).abs()) {
                return Err(Error::Undefined(format!(
                    "1 + K2 C B = 0 (K2 = {k2}, C B = {cb}): I + K2 B C is singular"
                )));
            }
            let bc = b * c;
            let lhs = DMatrix::identity(n, n) + &bc * k2;
            let rhs = a - &bc * k1;
            lhs.lu()
                .solve(&rhs)
                .ok_or_else(|| Error::Undefined("I + K2 B C is singular".into()))
        }
        (LoopForm::Pi, Time::Continuous) => {
            let mut phi = DMatrix::zeros(n + 1, n + 1);
            phi.view_mut((0, 0), (n, n)).copy_from(a);
            phi.view_mut((0, n), (n, 1)).copy_from(b);
            let row = -(c * k1) - (c * a) * k2;
            phi.view_mut((n, 0), (1, n)).copy_from(&row);
            phi[(n, n)] = -k2 * (c * b)[(0, 0)];
            Ok(phi)
        }
        (LoopForm::Paper, Time::Discrete { ts }) => {
            let d = plant.zoh(ts)?;
            // z = [x(k); e(k-1)], e = -C x (r = 0), u = g e(k) - h e(k-1).
            let (g, h) = (k1 + k2 / ts, k2 / ts);
            let mut phi = DMatrix::zeros(n + 1, n + 1);
            phi.view_mut((0, 0), (n, n))
                .copy_from(&(&d.a - &d.b * &d.c * g));
            phi.view_mut((0, n), (n, 1)).copy_from(&(&d.b * -h));
            phi.view_mut((n, 0), (1, n)).copy_from(&(-&d.c));
            Ok(phi)
        }
        (LoopForm::Pi, Time::Discrete { ts }) => {
            // z = [x(k); u(k-1); e(k-1)], u(k) = u(k-1) + g e(k) - K2 e(k-1), g = K1 Ts + K2:
            // the integrator is the command itself.
            taps_loop(plant, Taps::pi(k1, k2, ts), ts)
        }
    }
}

/// A sampled controller with an integrator, written in taps of the error `e = r - y`:
/// `u(k) = i(k-1) + a0 e(k) + a1 e(k-1)` and `i(k) = i(k-1) + b0 e(k) + b1 e(k-1)`. A PI
/// `u(k) = u(k-1) + (K1 Ts + K2) e(k) - K2 e(k-1)` is `a = b = (K1 Ts + K2, -K2)`; the
/// positional fuzzy PI linearised is `u = k_fp f + i`, `i(k) = i(k-1) + k_fi Ts f(k)` with
/// `f(k) = alpha e(k) - beta e(k-1)` ([`crate::analysis::positional_taps`]).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Taps {
    /// `u`'s weight on `e(k)`.
    pub a0: f64,
    /// `u`'s weight on `e(k-1)`.
    pub a1: f64,
    /// The integrator's weight on `e(k)`.
    pub b0: f64,
    /// The integrator's weight on `e(k-1)`.
    pub b1: f64,
}

impl Taps {
    /// The discrete PI `u(k) = u(k-1) + (K1 Ts + K2) e(k) - K2 e(k-1)` (`K1` the integral
    /// gain, `K2` the proportional one): `a = b = (K1 Ts + K2, -K2)`.
    pub fn pi(k1: f64, k2: f64, ts: f64) -> Taps {
        let g = k1 * ts + k2;
        Taps {
            a0: g,
            a1: -k2,
            b0: g,
            b1: -k2,
        }
    }
}

/// The closed-loop matrix of `plant` (zero-order hold, sample time `ts`) under the controller
/// `taps`, on the state `z = [x(k); i(k-1); e(k-1)]` (the reference 0).
pub fn taps_loop(plant: &StateSpace, taps: Taps, ts: f64) -> Result<DMatrix<f64>> {
    sampled_taps_loop(&plant.zoh(ts)?, taps)
}

/// [`taps_loop`] on a plant already sampled: `d` is `x(k+1) = A x(k) + B u(k)`,
/// `y(k) = C x(k)` (for example a model identified from a measured frequency response).
pub fn sampled_taps_loop(d: &StateSpace, taps: Taps) -> Result<DMatrix<f64>> {
    let Taps { a0, a1, b0, b1 } = taps;
    if ![a0, a1, b0, b1].iter().all(|v| v.is_finite()) {
        return Err(Error::Parameter {
            name: "taps",
            message: format!("must be finite, got {taps:?}"),
        });
    }
    let n = d.order();
    // e(k) = -C x(k); x(k+1) = A x + B u(k); i(k) = i(k-1) + b0 e(k) + b1 e(k-1).
    let mut phi = DMatrix::zeros(n + 2, n + 2);
    phi.view_mut((0, 0), (n, n))
        .copy_from(&(&d.a - &d.b * &d.c * a0));
    phi.view_mut((0, n), (n, 1)).copy_from(&d.b);
    phi.view_mut((0, n + 1), (n, 1)).copy_from(&(&d.b * a1));
    phi.view_mut((n, 0), (1, n)).copy_from(&(&d.c * -b0));
    phi[(n, n)] = 1.0;
    phi[(n, n + 1)] = b1;
    phi.view_mut((n + 1, 0), (1, n)).copy_from(&(-&d.c));
    Ok(phi)
}

/// A complex number, as the JSON report writes it.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Complex {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

/// Everything the analysis of one loop found.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct StabilityReport {
    /// Which loop.
    pub form: LoopForm,
    /// Continuous or sampled.
    pub time: Time,
    /// The gains analysed.
    pub k1: f64,
    /// The gains analysed.
    pub k2: f64,
    /// The verdict: asymptotically stable (eigenvalues, confirmed by Lyapunov unless
    /// `agree` is false).
    pub stable: bool,
    /// Whether the Lyapunov solution with `Q = I` is positive definite.
    pub lyapunov_stable: bool,
    /// Whether the eigenvalue and Lyapunov verdicts agree (they must, up to round-off near
    /// the boundary).
    pub agree: bool,
    /// The closed-loop matrix, row by row.
    pub phi: Vec<Vec<f64>>,
    /// The Lyapunov solution, row by row (`None` when the operator is singular: on the
    /// stability boundary).
    pub p: Option<Vec<Vec<f64>>>,
    /// The relative residual of the Lyapunov solution.
    pub residual: Option<f64>,
    /// The eigenvalues of `Phi`.
    pub eigenvalues: Vec<Complex>,
    /// Distance to the stability boundary: `-max Re(lambda)` (continuous) or `1 - max |lambda|`
    /// (sampled); positive when stable.
    pub margin: f64,
}

fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

/// The eigenvalue margin of `phi`: `-max Re` or `1 - spectral radius`.
pub fn margin(phi: &DMatrix<f64>, time: Time) -> f64 {
    let ev = phi.clone().complex_eigenvalues();
    match time {
        Time::Continuous => -ev.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max),
        Time::Discrete { .. } => 1.0 - ev.iter().map(|z| z.norm()).fold(0.0, f64::max),
    }
}

/// Analyses one loop.
pub fn analyse(
    plant: &StateSpace,
    k1: f64,
    k2: f64,
    form: LoopForm,
    time: Time,
) -> Result<StabilityReport> {
    let phi = closed_loop(plant, k1, k2, form, time)?;
    let eigenvalues: Vec<Complex> = phi
        .clone()
        .complex_eigenvalues()
        .iter()
        .map(|z| Complex { re: z.re, im: z.im })
        .collect();
    let m = margin(&phi, time);
    let q = DMatrix::identity(phi.nrows(), phi.nrows());
    let lyap: Option<Lyapunov> = match time {
        Time::Continuous => lyapunov::continuous(&phi, &q).ok(),
        Time::Discrete { .. } => lyapunov::discrete(&phi, &q).ok(),
    };
    let stable = m > 0.0;
    let lyapunov_stable = lyap.as_ref().is_some_and(|l| l.positive_definite);
    Ok(StabilityReport {
        form,
        time,
        k1,
        k2,
        stable,
        lyapunov_stable,
        agree: stable == lyapunov_stable,
        phi: rows(&phi),
        p: lyap.as_ref().map(|l| rows(&l.p)),
        residual: lyap.as_ref().map(|l| l.residual),
        eigenvalues,
        margin: m,
    })
}

/// One point of a stable-region map.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct RegionPoint {
    /// Gain `K1`.
    pub k1: f64,
    /// Gain `K2`.
    pub k2: f64,
    /// Whether the loop is defined and stable.
    pub stable: bool,
    /// The eigenvalue margin (NaN where the loop is not defined).
    pub margin: f64,
}

/// The stability of the loop over a grid of gains (`k1s` outer, `k2s` inner).
pub fn region(
    plant: &StateSpace,
    k1s: &[f64],
    k2s: &[f64],
    form: LoopForm,
    time: Time,
) -> Result<Vec<RegionPoint>> {
    let mut out = Vec::with_capacity(k1s.len() * k2s.len());
    for &k1 in k1s {
        for &k2 in k2s {
            let p = match closed_loop(plant, k1, k2, form, time) {
                Ok(phi) => {
                    let m = margin(&phi, time);
                    RegionPoint {
                        k1,
                        k2,
                        stable: m > 0.0,
                        margin: m,
                    }
                }
                Err(Error::Undefined(_)) => RegionPoint {
                    k1,
                    k2,
                    stable: false,
                    margin: f64::NAN,
                },
                Err(e) => return Err(e),
            };
            out.push(p);
        }
    }
    Ok(out)
}

/// Whether one quadratic Lyapunov function `x^T P x` proves every loop with gains in the box
/// `[k1_lo, k1_hi] x [k2_lo, k2_hi]` stable. For the PI form the closed loop is affine in the
/// gains, so checking the four vertices suffices; the test is sufficient, not necessary.
pub fn common_lyapunov(
    plant: &StateSpace,
    k1: [f64; 2],
    k2: [f64; 2],
    p: &DMatrix<f64>,
    form: LoopForm,
    time: Time,
) -> Result<bool> {
    for &a in &k1 {
        for &b in &k2 {
            let phi = closed_loop(plant, a, b, form, time)?;
            let m = match time {
                Time::Continuous => -(phi.transpose() * p + p * &phi),
                Time::Discrete { .. } => -(phi.transpose() * p * &phi - p),
            };
            if m.nrows() != p.nrows() || ((&m + m.transpose()) * 0.5).cholesky().is_none() {
                return Ok(false);
            }
        }
    }
    Ok(true)
}
