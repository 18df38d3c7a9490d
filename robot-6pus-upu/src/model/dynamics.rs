//! Rigid-body dynamics in the five generalised coordinates (MODEL.md section 5.2) and the
//! weighted minimum-norm force distribution (the paper's eqs. 2-6, corrected in section 5.4).
//!
//! `G f = F'` with `G = J_rho^T` (5 x 6), `F' = M(q) q'' + n(q, q')`, `f` the six screw thrusts.

use crate::error::{Error, Result};
use crate::model::kinematics::{Jacobian, Kinematics, Pose, PoseState, Sliders};
use crate::model::linalg5::Cholesky5;
use crate::params::RobotParams;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// A 5 x 5 matrix.
pub type Matrix5 = SMatrix<f64, 5, 5>;
/// A generalised force.
pub type Generalised = SVector<f64, 5>;

/// The mechanism's mass model.
#[derive(Clone, Debug)]
pub struct Dynamics {
    mp: f64,
    ms: f64,
    /// Principal moments of inertia of the platform, in {B}.
    ip: [f64; 3],
    g: f64,
}

/// `M(q)` and `n(q, q')` at one state.
#[derive(Clone, Debug)]
pub struct MassModel {
    /// Mass matrix.
    pub m: Matrix5,
    /// Coriolis, centripetal and gravity terms.
    pub n: Generalised,
}

impl Dynamics {
    /// From the robot parameters.
    pub fn new(p: &RobotParams) -> Dynamics {
        let m = &p.masses;
        Dynamics {
            mp: m.platform_effective(),
            ms: m.slider_effective(),
            ip: m.platform_inertia,
            g: m.gravity,
        }
    }

    /// `M(q)`, `n(q, q')` given the pose state at `q` and the rate terms
    /// `(J_rho' q', J_omega' q')`.
    pub fn model(
        &self,
        s: &PoseState,
        qd: &Pose,
        jd_qd: &Sliders,
        jwd_qd: &Vector3<f64>,
    ) -> MassModel {
        self.model_with_reflected(s, qd, jd_qd, jwd_qd, 0.0)
    }

    /// [`Self::model`] with `extra` kg more moving with every slider in `M` (the rotors'
    /// reflected inertia `J_m / K_s^2` of the plant ODE), its rate term left to the caller.
    pub fn model_with_reflected(
        &self,
        s: &PoseState,
        qd: &Pose,
        jd_qd: &Sliders,
        jwd_qd: &Vector3<f64>,
        extra: f64,
    ) -> MassModel {
        // I_w = R diag(I_p) R^T, symmetric: six entries.
        let r = &s.r;
        let mut iw = Matrix3::zeros();
        for a in 0..3 {
            let ra: [f64; 3] = core::array::from_fn(|k| r[(a, k)] * self.ip[k]);
            for b in a..3 {
                let v = ra[0] * r[(b, 0)] + ra[1] * r[(b, 1)] + ra[2] * r[(b, 2)];
                iw[(a, b)] = v;
                iw[(b, a)] = v;
            }
        }
        // M = m_p Jv^T Jv + Jw^T Iw Jw + (m_s + extra) J^T J, with Jv = [I3 0] (the platform
        // translates with q[0..3]). Symmetric: the upper triangle is summed, then mirrored,
        // by dot products of columns (nalgebra's general products cost twice as much here).
        let (j, jw) = (&s.j, &s.jw);
        let iw_jw = iw * jw;
        let ks = self.ms + extra;
        // Column-major storage: column `a` of a 6 x 5 matrix is `[6a, 6a + 6)`. The legs' part
        // is `gram(j, ks)`, fused here with the spin's (a separate pass costs 2.5%).
        let (jc, wc, bc) = (j.as_slice(), jw.as_slice(), iw_jw.as_slice());
        let mut m = Matrix5::zeros();
        for a in 0..5 {
            for b in a..5 {
                let (ja, jb) = (&jc[6 * a..6 * a + 6], &jc[6 * b..6 * b + 6]);
                let (wa, bb) = (&wc[3 * a..3 * a + 3], &bc[3 * b..3 * b + 3]);
                let legs: f64 = (0..6).map(|i| ja[i] * jb[i]).sum();
                let spin: f64 = (0..3).map(|i| wa[i] * bb[i]).sum();
                let v = ks * legs + spin;
                m[(a, b)] = v;
                m[(b, a)] = v;
            }
        }
        for a in 0..3 {
            m[(a, a)] += self.mp;
        }
        let w = jw * qd;
        let mut n = jw.tr_mul(&(iw * jwd_qd + w.cross(&(iw * w))))
            + j.tr_mul(&(jd_qd + Sliders::from_element(self.g))) * self.ms;
        // -Jv^T (m_p g), g = (0, 0, -g).
        n[2] += self.mp * self.g;
        MassModel { m, n }
    }

    /// The effective platform mass (kg).
    pub fn platform_mass(&self) -> f64 {
        self.mp
    }

    /// The effective slider mass (kg).
    pub fn slider_mass(&self) -> f64 {
        self.ms
    }
}

/// The weighted minimum-norm thrusts: `min f^T W f` subject to `J_rho^T f = F'`, i.e.
/// `f* = W^-1 G^T (G W^-1 G^T)^-1 F'` (eq. 5; `W = I` gives eq. 6, `f* = G^+ F'`).
pub fn min_norm(s: &PoseState, f_prime: &Generalised, weights: &[f64; 6]) -> Result<Sliders> {
    if weights.iter().any(|w| !(w.is_finite() && *w > 0.0)) {
        return Err(Error::Config(format!(
            "weights must be finite and > 0, got {weights:?}"
        )));
    }
    let winv: [f64; 6] = core::array::from_fn(|i| 1.0 / weights[i]);
    // G W^-1 G^T is symmetric positive definite while G has full row rank.
    let lambda = Cholesky5::new(&gram(&s.j, &winv))
        .map(|c| c.solve(f_prime))
        .ok_or_else(|| Error::Singular {
            pose: [f64::NAN; 5],
            reason: "G W^-1 G^T is singular".into(),
        })?;
    let f = s.j * lambda;
    Ok(Sliders::from_fn(|i, _| winv[i] * f[i]))
}

/// `J^T diag(w) J` (5 x 5), summed by dot products of the columns of `J` over the upper
/// triangle and mirrored.
pub fn gram(j: &Jacobian, w: &[f64; 6]) -> Matrix5 {
    // Column-major storage: column `a` of a 6 x 5 matrix is `[6a, 6a + 6)`.
    let jc = j.as_slice();
    let mut m = Matrix5::zeros();
    for a in 0..5 {
        let ja = &jc[6 * a..6 * a + 6];
        let wa: [f64; 6] = core::array::from_fn(|i| w[i] * ja[i]);
        for b in a..5 {
            let jb = &jc[6 * b..6 * b + 6];
            let v: f64 = (0..6).map(|i| wa[i] * jb[i]).sum();
            m[(a, b)] = v;
            m[(b, a)] = v;
        }
    }
    m
}

/// The internal-force index `|P_N f|`: the part of `f` in the null space of `J_rho^T` (0 for a
/// minimum-norm set).
pub fn internal_force(s: &PoseState, f: &Sliders) -> f64 {
    match Cholesky5::new(&gram(&s.j, &[1.0; 6])) {
        Some(c) => (f - s.j * c.solve(&s.j.tr_mul(f))).norm(),
        None => f64::NAN,
    }
}

/// Static thrusts at rest at pose `q` (no motion): the minimum-norm split of the weight.
pub fn static_thrusts(k: &Kinematics, d: &Dynamics, q: &Pose) -> Result<Sliders> {
    let s = k.state(q)?;
    let zero = Pose::zeros();
    let mm = d.model(&s, &zero, &Sliders::zeros(), &Vector3::zeros());
    min_norm(&s, &mm.n, &[1.0; 6])
}
