//! The controllers' estimate of the platform pose: forward kinematics of the five measured
//! sliders, tracked from sample to sample.

use crate::error::Result;
use crate::model::kinematics::{Kinematics, Pose, PoseState, SliderLu, slider_lu};
use nalgebra::SVector;

/// Forward kinematics for a pose that moves little between calls, as a controller's measured
/// pose does at its sample rate. Each call starts from the extrapolation of the last two
/// solutions, corrected by one chord step (the last solution's factored Jacobian, with the
/// sliders alone at the extrapolation), and finishes by Newton: on a smooth motion one pose
/// state and one factorisation per call, which also give the pose rate.
#[derive(Clone, Debug)]
pub struct PoseTracker {
    last: Pose,
    before: Option<Pose>,
    lu: Option<SliderLu>,
    iterations: usize,
}

impl PoseTracker {
    /// Starts at `start`, with at most `iterations` Newton iterations per call.
    pub fn new(start: Pose, iterations: usize) -> PoseTracker {
        PoseTracker {
            last: start,
            before: None,
            lu: None,
            iterations,
        }
    }

    /// The pose whose sliders 1-5 are `rho_measured`; `out` receives its state (to within
    /// 1e-10 m of the pose).
    ///
    /// ```
    /// use robot_6pus_upu::control::PoseTracker;
    /// use robot_6pus_upu::model::kinematics::{home, Kinematics, PoseState};
    /// use robot_6pus_upu::params::RobotParams;
    /// let p = RobotParams::default_model().unwrap();
    /// let k = Kinematics::new(&p);
    /// let mut tracker = PoseTracker::new(home(&p), 4);
    /// let mut out = PoseState::zeros();
    /// for step in 0..5 {
    ///     let mut q = home(&p);
    ///     q[0] = 1e-4 * step as f64;
    ///     let rho = k.sliders(&q).unwrap();
    ///     let found = tracker
    ///         .track(&k, &[rho[0], rho[1], rho[2], rho[3], rho[4]], &mut out)
    ///         .unwrap();
    ///     assert!((found - q).amax() < 1e-12);
    /// }
    /// ```
    pub fn track(
        &mut self,
        kin: &Kinematics,
        rho_measured: &[f64; 5],
        out: &mut PoseState,
    ) -> Result<Pose> {
        let guess = match self.before {
            Some(before) => self.last * 2.0 - before,
            None => self.last,
        };
        let start = match (&self.lu, kin.sliders(&guess)) {
            (Some(lu), Ok(rho)) => {
                let f = rho.fixed_rows::<5>(0) - SVector::<f64, 5>::from(*rho_measured);
                lu.solve(&f).map_or(guess, |dq| guess - dq)
            }
            (None, Ok(_)) => guess,
            // The extrapolation leaves the workspace (a sharp turn at a boundary): start from
            // the last solution instead.
            (_, Err(_)) => self.last,
        };
        self.lu = None;
        let (q, lu) = kin.newton(rho_measured, &start, self.iterations, out)?;
        self.lu = Some(lu.unwrap_or_else(|| slider_lu(out)));
        self.before = Some(self.last);
        self.last = q;
        Ok(q)
    }

    /// The pose rate `q'` for slider rates `rhod` of legs 1-5 at the last pose tracked (zero
    /// before the first call or at a singular Jacobian).
    pub fn rate(&self, rhod: &[f64; 5]) -> Pose {
        self.lu
            .as_ref()
            .and_then(|lu| lu.solve(&SVector::<f64, 5>::from(*rhod)))
            .unwrap_or_else(Pose::zeros)
    }
}
