//! Kinematics of the 6PUS-UPU (MODEL.md sections 2-4): the UPU constraint as five
//! generalised coordinates `q = (x, y, z, alpha, beta)`, closed-form inverse kinematics of the six
//! PUS legs, the analytic Jacobians, and forward kinematics by Newton from five sliders.
//!
//! Platform orientation: `R(q) = Rx(theta1) Ry(beta) Rx(alpha - theta1)` with
//! `theta1 = atan2(-y, z)`: level for `alpha = beta = 0` at every position, and no spin about the
//! UPU leg (its constraint couple does no work, so it leaves the 5-coordinate equations).

use crate::error::{Error, Result};
use crate::model::elementary::sin_cos;
use crate::params::RobotParams;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// Generalised coordinates `(x, y, z, alpha, beta)`.
pub type Pose = SVector<f64, 5>;
/// Six slider positions.
pub type Sliders = SVector<f64, 6>;
/// The 6 x 5 inverse Jacobian `d rho / d q`.
pub type Jacobian = SMatrix<f64, 6, 5>;
/// The 3 x 5 angular-velocity Jacobian.
pub type AngularJacobian = SMatrix<f64, 3, 5>;

/// How many times the forward kinematics halve a Newton step that leaves the workspace.
const MAX_HALVINGS: usize = 30;

/// Below this link direction cosine a leg counts as near-singular (MODEL.md section 3).
pub const MIN_LINK_COSINE: f64 = 0.3;

/// The geometry, precomputed for kinematics.
#[derive(Clone, Debug)]
pub struct Kinematics {
    /// Column points `a_i`.
    pub a: [Vector3<f64>; 6],
    /// Joint points `b_i` in {B}.
    pub b: [Vector3<f64>; 6],
    /// Link length.
    pub link: f64,
    /// `1 / link`.
    inv_link: f64,
}

/// `(sin theta1, cos theta1)` for `theta1 = atan2(-y, z)`, without trigonometry.
fn theta1(y: f64, z: f64) -> (f64, f64) {
    let rn = (y * y + z * z).sqrt();
    if rn > 0.0 {
        (-y / rn, z / rn)
    } else {
        (0.0, 1.0)
    }
}

/// Everything about one pose the dynamics and controllers need.
#[derive(Clone, Debug)]
pub struct PoseState {
    /// Platform rotation.
    pub r: Matrix3<f64>,
    /// Slider positions `rho_i`.
    pub rho: Sliders,
    /// Unit link vectors `u_i` (slider to platform).
    pub u: [Vector3<f64>; 6],
    /// `J_rho = d rho / d q` (6 x 5).
    pub j: Jacobian,
    /// `J_omega`, with `omega = J_omega q'` (3 x 5).
    pub jw: AngularJacobian,
    /// `R b_i`: the S joints relative to O_B, in the world frame.
    pub rb: [Vector3<f64>; 6],
}

impl PoseState {
    /// All zeros: storage for [`Kinematics::state_into`].
    pub fn zeros() -> PoseState {
        PoseState {
            r: Matrix3::zeros(),
            rho: Sliders::zeros(),
            u: [Vector3::zeros(); 6],
            j: Jacobian::zeros(),
            jw: AngularJacobian::zeros(),
            rb: [Vector3::zeros(); 6],
        }
    }
}

impl Kinematics {
    /// From the robot parameters.
    pub fn new(p: &RobotParams) -> Kinematics {
        Kinematics {
            a: p.column_points(),
            b: p.joint_points(),
            link: p.geometry.link_length,
            inv_link: 1.0 / p.geometry.link_length,
        }
    }

    /// The platform rotation `R(q)`.
    pub fn rotation(q: &Pose) -> Matrix3<f64> {
        let (s1, c1) = theta1(q[1], q[2]);
        Self::rotation_with(s1, c1, sin_cos(q[3]), sin_cos(q[4]))
    }

    /// `J_omega(q)` (MODEL.md section 2). It does not depend on `alpha`.
    pub fn angular_jacobian(q: &Pose) -> AngularJacobian {
        let (s1, c1) = theta1(q[1], q[2]);
        let (sb, cb) = sin_cos(q[4]);
        Self::angular_jacobian_with(q, s1, c1, sb, cb)
    }

    /// `J_omega` from the sines and cosines of `theta1` and `beta`. With `A = Rx(theta1)`, its
    /// columns are `0`, `(e_x - A Ry(beta) e_x) (-z, y) / (y^2 + z^2)`, `A Ry(beta) e_x`, `A e_y`.
    fn angular_jacobian_with(q: &Pose, s1: f64, c1: f64, sb: f64, cb: f64) -> AngularJacobian {
        let (y, z) = (q[1], q[2]);
        let abx = Vector3::new(cb, s1 * sb, -(c1 * sb));
        let w1 = Vector3::x() - abx;
        let r2 = y * y + z * z;
        let mut jw = AngularJacobian::zeros();
        jw.set_column(1, &(w1 * (-z / r2)));
        jw.set_column(2, &(w1 * (y / r2)));
        jw.set_column(3, &abx);
        jw.set_column(4, &Vector3::new(0.0, c1, s1));
        jw
    }

    /// `R(q)` and `J_omega(q)` together, sharing their trigonometry.
    pub fn rotation_and_angular_jacobian(q: &Pose) -> (Matrix3<f64>, AngularJacobian) {
        let (s1, c1) = theta1(q[1], q[2]);
        let (sb, cb) = sin_cos(q[4]);
        let r = Self::rotation_with(s1, c1, sin_cos(q[3]), (sb, cb));
        (r, Self::angular_jacobian_with(q, s1, c1, sb, cb))
    }

    /// `R = Rx(theta1) Ry(beta) Rx(alpha - theta1)` from the sines and cosines, the products
    /// of the elementary rotations written out (each entry the same two products a general
    /// 3 x 3 product would sum).
    fn rotation_with(s1: f64, c1: f64, (sa, ca): (f64, f64), (sb, cb): (f64, f64)) -> Matrix3<f64> {
        // A Ry(beta), A = Rx(theta1).
        let ab = Matrix3::new(
            cb,
            0.0,
            sb,
            s1 * sb,
            c1,
            -(s1 * cb),
            -(c1 * sb),
            s1,
            c1 * cb,
        );
        // Times Rx(alpha - theta1), its sine and cosine by the difference formulas.
        let (s, c) = (sa * c1 - ca * s1, ca * c1 + sa * s1);
        let mut r = ab;
        for i in 0..3 {
            let (u, v) = (ab[(i, 1)], ab[(i, 2)]);
            r[(i, 1)] = u * c + v * s;
            r[(i, 2)] = v * c - u * s;
        }
        r
    }

    /// Inverse kinematics: slider positions of pose `q`, or which leg cannot reach it.
    pub fn sliders(&self, q: &Pose) -> Result<Sliders> {
        let r = Self::rotation(q);
        let p = Vector3::new(q[0], q[1], q[2]);
        let mut rho = Sliders::zeros();
        for i in 0..6 {
            rho[i] = self.leg(i, &p, &r, q)?.0;
        }
        Ok(rho)
    }

    /// The error of leg `i` out of reach (off the hot path: `leg` stays small enough to inline).
    #[cold]
    #[inline(never)]
    fn unreachable(&self, i: usize, q: &Pose, dx: f64, dy: f64) -> Error {
        Error::Unreachable {
            leg: i + 1,
            pose: pose_array(q),
            reason: format!(
                "the S joint is {:.4} m from the column, farther than the link ({} m)",
                (dx * dx + dy * dy).sqrt(),
                self.link
            ),
        }
    }

    /// `(rho_i, u_i, R b_i)` of leg `i`.
    #[inline]
    fn leg(
        &self,
        i: usize,
        p: &Vector3<f64>,
        r: &Matrix3<f64>,
        q: &Pose,
    ) -> Result<(f64, Vector3<f64>, Vector3<f64>)> {
        let rb = r * self.b[i];
        let bi = p + rb;
        let (dx, dy) = (bi.x - self.a[i].x, bi.y - self.a[i].y);
        let h2 = self.link * self.link - dx * dx - dy * dy;
        if !(h2 > 0.0) {
            return Err(self.unreachable(i, q, dx, dy));
        }
        let h = h2.sqrt();
        let rho = bi.z - h;
        let u = Vector3::new(dx, dy, h) * self.inv_link;
        Ok((rho, u, rb))
    }

    /// Sliders, link vectors and Jacobians at pose `q`.
    pub fn state(&self, q: &Pose) -> Result<PoseState> {
        let mut s = PoseState::zeros();
        self.state_into(q, &mut s)?;
        Ok(s)
    }

    /// [`Self::state`] written into `out` (the simulation's hot path keeps its states in place).
    /// On an error `out` holds a partial state.
    pub fn state_into(&self, q: &Pose, out: &mut PoseState) -> Result<()> {
        if !q.iter().all(|v| v.is_finite()) {
            return Err(Error::Unreachable {
                leg: 0,
                pose: [q[0], q[1], q[2], q[3], q[4]],
                reason: "the pose is not finite".into(),
            });
        }
        let (r, jw) = Self::rotation_and_angular_jacobian(q);
        let p = Vector3::new(q[0], q[1], q[2]);
        for i in 0..6 {
            let (rho_i, u_i, rb) = self.leg(i, &p, &r, q)?;
            if u_i.z < MIN_LINK_COSINE {
                return Err(near_singular(i, q, u_i.z));
            }
            out.rho[i] = rho_i;
            out.u[i] = u_i;
            out.rb[i] = rb;
            // rho_i' = [u^T, ((R b) x u)^T] / u_z . [p'; omega], with omega = J_omega q' and
            // the first column of J_omega zero.
            let inv = 1.0 / u_i.z;
            let m = rb.cross(&u_i) * inv;
            out.j[(i, 0)] = u_i.x * inv;
            out.j[(i, 1)] = u_i.y * inv + m.dot(&jw.column(1));
            out.j[(i, 2)] = 1.0 + m.dot(&jw.column(2));
            out.j[(i, 3)] = m.dot(&jw.column(3));
            out.j[(i, 4)] = m.dot(&jw.column(4));
        }
        out.r = r;
        out.jw = jw;
        Ok(())
    }

    /// Forward kinematics from the sliders of legs 1-5 by Newton, starting from `guess`; a step
    /// that leaves the workspace (or tilts a leg past `MIN_LINK_COSINE`) is halved until it
    /// does not.
    pub fn forward(
        &self,
        rho_measured: &[f64; 5],
        guess: &Pose,
        iterations: usize,
    ) -> Result<Pose> {
        self.forward_state(rho_measured, guess, iterations)
            .map(|(q, _)| q)
    }

    /// Forward kinematics, also returning the pose state at the solution (to a picometre).
    pub fn forward_state(
        &self,
        rho_measured: &[f64; 5],
        guess: &Pose,
        iterations: usize,
    ) -> Result<(Pose, PoseState)> {
        let mut s = PoseState::zeros();
        let q = self.forward_into(rho_measured, guess, iterations, &mut s)?;
        Ok((q, s))
    }

    /// [`Self::forward_state`] with the state written into `out`.
    pub fn forward_into(
        &self,
        rho_measured: &[f64; 5],
        guess: &Pose,
        iterations: usize,
        out: &mut PoseState,
    ) -> Result<Pose> {
        self.newton(rho_measured, guess, iterations, out)
            .map(|(q, _)| q)
    }

    /// Newton's method for the forward kinematics; with the pose, the factored 5 x 5 slider
    /// Jacobian of the state left in `out` when the last iteration computed it.
    pub(crate) fn newton(
        &self,
        rho_measured: &[f64; 5],
        guess: &Pose,
        iterations: usize,
        out: &mut PoseState,
    ) -> Result<(Pose, Option<SliderLu>)> {
        let mut q = *guess;
        let mut residual = f64::INFINITY;
        // The last iterate whose state was valid and the step taken from it: a step that
        // leaves the workspace (or tilts a leg too far) is halved from there.
        let mut back: Option<(Pose, Pose)> = None;
        let mut halvings = 0;
        let mut done = 0;
        while done < iterations.max(1) {
            if let Err(e) = self.state_into(&q, out) {
                match back {
                    Some((from, step)) if halvings < MAX_HALVINGS => {
                        let half = step * 0.5;
                        q = from - half;
                        back = Some((from, half));
                        halvings += 1;
                        continue;
                    }
                    _ => return Err(e),
                }
            }
            halvings = 0;
            done += 1;
            let f = SVector::<f64, 5>::from_fn(|i, _| out.rho[i] - rho_measured[i]);
            residual = f.amax();
            if residual < 1e-12 {
                return Ok((q, None));
            }
            let lu = slider_lu(out);
            let dq = lu.solve(&f).ok_or_else(|| Error::Singular {
                pose: [q[0], q[1], q[2], q[3], q[4]],
                reason: "the 5 x 5 slider Jacobian is singular".into(),
            })?;
            back = Some((q, dq));
            q -= dq;
            if dq.amax() < 1e-10 {
                // Quadratic convergence: the step just taken leaves a residual below 1e-18 m.
                // The state at the previous iterate is 1e-10 m off, well within what its
                // Jacobian is used for.
                return Ok((q, Some(lu)));
            }
        }
        self.state_into(&q, out)?;
        residual = residual.min(
            (0..5)
                .map(|i| (out.rho[i] - rho_measured[i]).abs())
                .fold(0.0, f64::max),
        );
        if residual < 1e-9 {
            Ok((q, None))
        } else {
            Err(Error::NoConvergence {
                start: [guess[0], guess[1], guess[2], guess[3], guess[4]],
                residual,
            })
        }
    }

    /// `(J_rho' q', J_omega' q')` at a pose whose state is `s`: second-order kinematics of each
    /// leg for the first (from `|d|^2 = L^2`: `rho'' = (d'.d' + d.a_B) / d_z`), a central
    /// difference of the cheap `J_omega` alone for the second.
    pub fn rates(&self, s: &PoseState, q: &Pose, qd: &Pose) -> (Sliders, Vector3<f64>) {
        let eps = 1e-6;
        let jwd_qd = (Self::angular_jacobian(&(q + qd * eps))
            - Self::angular_jacobian(&(q - qd * eps)))
            * qd
            * (0.5 / eps);
        let w = s.jw * qd;
        let pd = Vector3::new(qd[0], qd[1], qd[2]);
        let rhod = s.j * qd;
        let mut out = Sliders::zeros();
        for i in 0..6 {
            let d = s.u[i] * self.link;
            let rb = s.rb[i];
            let vb = pd + w.cross(&rb);
            let dd = vb - Vector3::z() * rhod[i];
            // The velocity-product part of a_B: (J_omega' q') x rb + omega x (omega x rb).
            let ab = jwd_qd.cross(&rb) + w.cross(&w.cross(&rb));
            out[i] = (dd.dot(&dd) + d.dot(&ab)) / d.z;
        }
        (out, jwd_qd)
    }

    /// `J_rho(q)' q'` by a central difference along `q'` (MODEL.md section 4).
    pub fn jacobian_rate_times(&self, q: &Pose, qd: &Pose) -> Result<(Sliders, Vector3<f64>)> {
        let eps = 1e-6;
        let (plus, minus) = (q + qd * eps, q - qd * eps);
        let (sp, sm) = (self.state(&plus)?, self.state(&minus)?);
        let jd = (sp.j - sm.j) / (2.0 * eps);
        let jwd = (sp.jw - sm.jw) / (2.0 * eps);
        Ok((jd * qd, jwd * qd))
    }

    /// The condition number of `J_rho` (ratio of extreme singular values), from the eigenvalues
    /// of `J^T J` (the 5 x 5 symmetric eigenproblem costs half the 6 x 5 SVD); `inf` for a
    /// rank-deficient `J`.
    pub fn condition(j: &Jacobian) -> f64 {
        let ev = crate::model::dynamics::gram(j, &[1.0; 6]).symmetric_eigenvalues();
        let (lo, hi) = (ev.min(), ev.max());
        if lo > 0.0 {
            (hi / lo).sqrt()
        } else {
            f64::INFINITY
        }
    }
}

/// The factored 5 x 5 Jacobian of sliders 1-5.
pub(crate) type SliderLu = nalgebra::LU<f64, nalgebra::U5, nalgebra::U5>;

/// The factored Jacobian of sliders 1-5 at a pose state.
pub(crate) fn slider_lu(s: &PoseState) -> SliderLu {
    s.j.fixed_rows::<5>(0).into_owned().lu()
}

/// The error of leg `i` too far from vertical (cold: off the hot path).
#[cold]
#[inline(never)]
fn near_singular(i: usize, q: &Pose, cosine: f64) -> Error {
    Error::Singular {
        pose: pose_array(q),
        reason: format!(
            "leg {} is {:.1} deg from vertical",
            i + 1,
            cosine.acos().to_degrees()
        ),
    }
}

fn pose_array(q: &Pose) -> [f64; 5] {
    [q[0], q[1], q[2], q[3], q[4]]
}

/// The home pose `(0, 0, home_height, 0, 0)`.
pub fn home(p: &RobotParams) -> Pose {
    Pose::from([0.0, 0.0, p.geometry.home_height, 0.0, 0.0])
}
