//! The force loop as fuzzy-pi's sampled-loop analysis sees it: branch 6's plant, measured on the
//! simulation ([`crate::frequency`]), identified as a sampled transfer function
//! `H(z) = (b1 z^-1 + ... + bn z^-n) / (1 + a1 z^-1 + ... + an z^-n)` and written as a state-space
//! model, on which `fuzzy_pi::stability::sampled_taps_loop` decides each PI's stability by the
//! closed loop's eigenvalues. The stable region of `(K_P, K_I)` it gives is checked against the
//! Nyquist criterion on the measurement itself and against the simulation's own limit.
//!
//! The fit is linear least squares on `H_i A(z_i) - B(z_i)` (Levy's method), reweighted by
//! `1 / |A(z_i)|` from the previous pass (Sanathanan and Koerner) and by `1 / |H_i|`, so that
//! the error is relative: the loop turns unstable where the plant is smallest, at the Nyquist
//! frequency.

use crate::error::{Error, Result};
use crate::frequency::Point;
use fuzzy_pi::StateSpace;
use fuzzy_pi::stability::{Taps, Time, margin, sampled_taps_loop};
use nalgebra::{DMatrix, DVector, RowDVector};

/// The identified model's order.
pub const ORDER: usize = 4;
/// Sanathanan-Koerner passes after Levy's.
const PASSES: usize = 8;

/// The identified plant and what fuzzy-pi's analysis finds on it.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct LoopModel {
    /// `a1 .. an` of `A(z)`.
    pub a: Vec<f64>,
    /// `b1 .. bn` of `B(z)`.
    pub b: Vec<f64>,
    /// The largest `|H_fit - H| / |H|` over the frequencies measured.
    pub fit_max_relative_error: f64,
    /// The largest pole modulus of the model (below 1: the plant is stable).
    pub pole_radius: f64,
    /// The PI's `K_P` limit at the configured `K_I`, from the closed loop's eigenvalues.
    pub kp_limit: Option<f64>,
    /// `[K_I, K_P limit]` along the stability boundary (a limit of 0: unstable at any `K_P`;
    /// `K_I > 0`: at 0 the PI's integrator
    /// is a pole on the unit circle, marginal whatever `K_P`).
    pub region: Vec<[f64; 2]>,
}

type Cx = nalgebra::Complex<f64>;

/// `sum c_k z^-k` for `k = 1..n`, plus `lead` (1 for `A`, 0 for `B`).
fn poly(c: &[f64], zinv: Cx, lead: f64) -> Cx {
    let mut p = Cx::new(lead, 0.0);
    let mut w = Cx::new(1.0, 0.0);
    for &ck in c {
        w *= zinv;
        p += w * ck;
    }
    p
}

/// Fits `H(z) = B / A` of order `n` to `points` sampled at `ts`.
fn fit(points: &[Point], n: usize, ts: f64) -> Result<(Vec<f64>, Vec<f64>)> {
    let zinv: Vec<Cx> = points
        .iter()
        .map(|p| Cx::from_polar(1.0, -2.0 * core::f64::consts::PI * p.hz * ts))
        .collect();
    let h: Vec<Cx> = points.iter().map(|p| Cx::new(p.re, p.im)).collect();
    let mut a = vec![0.0; n];
    let mut b = vec![0.0; n];
    for _ in 0..=PASSES {
        let mut m = DMatrix::zeros(2 * points.len(), 2 * n);
        let mut rhs = DVector::zeros(2 * points.len());
        for (i, (&zi, &hi)) in zinv.iter().zip(&h).enumerate() {
            let w = 1.0 / (poly(&a, zi, 1.0).norm() * hi.norm()).max(1e-12);
            let mut zk = Cx::new(1.0, 0.0);
            for k in 0..n {
                zk *= zi;
                let ca = hi * zk * w;
                let cb = -zk * w;
                (m[(2 * i, k)], m[(2 * i + 1, k)]) = (ca.re, ca.im);
                (m[(2 * i, n + k)], m[(2 * i + 1, n + k)]) = (cb.re, cb.im);
            }
            let r = -hi * w;
            (rhs[2 * i], rhs[2 * i + 1]) = (r.re, r.im);
        }
        let theta = m
            .svd(true, true)
            .solve(&rhs, 1e-12)
            .map_err(|e| Error::Config(format!("identifying the force loop's plant: {e}")))?;
        a = theta.rows(0, n).iter().copied().collect();
        b = theta.rows(n, n).iter().copied().collect();
    }
    Ok((a, b))
}

/// `H(z)` as a state-space model in controllable canonical form: `x(k+1) = A x(k) + B u(k)`,
/// `y(k) = C x(k)`.
fn state_space(a: &[f64], b: &[f64]) -> Result<StateSpace> {
    let n = a.len();
    let mut am = DMatrix::zeros(n, n);
    for (k, &ak) in a.iter().enumerate() {
        am[(0, k)] = -ak;
    }
    for k in 1..n {
        am[(k, k - 1)] = 1.0;
    }
    let mut bm = DVector::zeros(n);
    bm[0] = 1.0;
    StateSpace::new(am, bm, RowDVector::from_row_slice(b))
        .map_err(|e| Error::Config(format!("the force loop's identified plant: {e}")))
}

/// Whether the PI `(kp, ki)` keeps the identified loop stable (eigenvalues inside the unit
/// circle), through fuzzy-pi's sampled-loop matrix.
fn stable(model: &StateSpace, kp: f64, ki: f64, ts: f64) -> bool {
    sampled_taps_loop(model, Taps::pi(ki, kp, ts))
        .map(|phi| margin(&phi, Time::Discrete { ts }) > 0.0)
        .unwrap_or(false)
}

/// The smallest `K_P > 0` at `ki` where the identified loop turns unstable (scanned in steps
/// of 2 % up to `kp_max`, then bisected): 0 if it is unstable already at `K_P = 0.001`,
/// `None` if it stays stable up to `kp_max`.
fn kp_limit(model: &StateSpace, ki: f64, ts: f64, kp_max: f64) -> Option<f64> {
    let mut lo = 1e-3;
    if !stable(model, lo, ki, ts) {
        return Some(0.0);
    }
    let mut hi = lo;
    while stable(model, hi, ki, ts) {
        lo = hi;
        hi *= 1.02;
        if hi > kp_max {
            return None;
        }
    }
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if stable(model, mid, ki, ts) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// Identifies `plant` (sampled at `ts`) and finds the PI's stability limit at `ki` and along
/// `kis`.
pub fn identify(plant: &[Point], ts: f64, ki: f64, kis: &[f64]) -> Result<LoopModel> {
    if plant.len() < 2 * ORDER {
        return Err(Error::Config(format!(
            "identifying the force loop's plant: {} frequencies measured, {} needed",
            plant.len(),
            2 * ORDER
        )));
    }
    let (a, b) = fit(plant, ORDER, ts)?;
    let fit_max_relative_error = plant
        .iter()
        .map(|p| {
            let zinv = Cx::from_polar(1.0, -2.0 * core::f64::consts::PI * p.hz * ts);
            let h = Cx::new(p.re, p.im);
            (poly(&b, zinv, 0.0) / poly(&a, zinv, 1.0) - h).norm() / h.norm()
        })
        .fold(0.0, f64::max);
    let model = state_space(&a, &b)?;
    let pole_radius = model
        .a
        .clone()
        .complex_eigenvalues()
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max);
    // The plant is measured open loop, under feedforward: a model with a pole on or outside
    // the unit circle is a bad fit, not the plant.
    if !(pole_radius < 1.0) {
        return Err(Error::Config(format!(
            "identifying the force loop's plant: the order-{ORDER} model has a pole of modulus \
             {pole_radius}, not inside the unit circle"
        )));
    }
    const KP_MAX: f64 = 1e3;
    Ok(LoopModel {
        kp_limit: kp_limit(&model, ki, ts, KP_MAX),
        region: kis
            .iter()
            .filter_map(|&k| kp_limit(&model, k, ts, KP_MAX).map(|p| [k, p]))
            .collect(),
        a,
        b,
        fit_max_relative_error,
        pole_radius,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A known sampled plant is identified back from its own frequency response, and the
    /// eigenvalue limit agrees with the Nyquist criterion on the same response
    /// (`frequency::margins`, which knows nothing of state space).
    #[test]
    fn identifies_a_known_plant() {
        let ts = 5e-4;
        let (a, b) = ([-1.2, 0.5, -0.1, 0.02], [0.3, -0.1, 0.05, 0.01]);
        let points: Vec<Point> = (1..=40)
            .map(|k| {
                let hz = 1000.0 * k as f64 / 40.0;
                let zinv = Cx::from_polar(1.0, -2.0 * core::f64::consts::PI * hz * ts);
                let h = poly(&b, zinv, 0.0) / poly(&a, zinv, 1.0);
                Point {
                    hz,
                    re: h.re,
                    im: h.im,
                }
            })
            .collect();
        let m = identify(&points, ts, 5.7, &[0.0, 5.7]).unwrap();
        assert!(m.fit_max_relative_error < 1e-8, "{m:?}");
        for (x, y) in m.a.iter().zip(a).chain(m.b.iter().zip(b)) {
            assert!((x - y).abs() < 1e-8, "{m:?}");
        }
        assert!(m.pole_radius < 1.0);
        let limit = m.kp_limit.unwrap();
        let nyquist =
            crate::frequency::margins(&points, crate::frequency::Law::pi(1.0, 5.7, None), ts)
                .predicted_kp_limit
                .unwrap();
        assert!(
            (limit - nyquist).abs() <= 0.01 * nyquist,
            "eigenvalues {limit}, Nyquist {nyquist}"
        );
    }
}
