//! The test trajectory (MODEL.md section 8.1): O_B through the paper's waypoints at the
//! home height, level, each segment a rest-to-rest quintic (minimum jerk), with dwells.

use crate::config::Trajectory as Spec;
use crate::error::{Error, Result};
use crate::model::kinematics::{Kinematics, Pose};

/// The largest condition number of `J_rho` a trajectory may reach.
pub const MAX_CONDITION: f64 = 50.0;

/// A piecewise-quintic trajectory in x and y.
#[derive(Clone, Debug)]
pub struct Trajectory {
    points: Vec<[f64; 2]>,
    z: f64,
    segment: f64,
    dwell: f64,
    start: f64,
    total: f64,
}

/// Desired pose, velocity and acceleration.
#[derive(Clone, Copy, Debug)]
pub struct Desired {
    /// Pose.
    pub q: Pose,
    /// Velocity.
    pub qd: Pose,
    /// Acceleration.
    pub qdd: Pose,
}

impl Trajectory {
    /// From the configuration (waypoints in mm) at height `z` (m).
    pub fn new(spec: &Spec, z: f64) -> Trajectory {
        let points = spec
            .waypoints_mm
            .iter()
            .map(|p| [p[0] * 1e-3, p[1] * 1e-3])
            .collect::<Vec<_>>();
        let n = points.len().saturating_sub(1) as f64;
        let total = spec.initial_hold
            + n * spec.segment_time
            + (n - 1.0).max(0.0) * spec.dwell_time
            + spec.final_hold;
        Trajectory {
            points,
            z,
            segment: spec.segment_time,
            dwell: spec.dwell_time,
            start: spec.initial_hold,
            total,
        }
    }

    /// The duration (s).
    pub fn duration(&self) -> f64 {
        self.total
    }

    /// Checks that the trajectory stays away from singularities: `cond(J_rho)` below
    /// [`MAX_CONDITION`] every 10 ms (MODEL.md: at most 6.3 on the test trajectory).
    pub fn check_conditioning(&self, kin: &Kinematics) -> Result<()> {
        let mut t = 0.0;
        while t <= self.duration() {
            let q = self.at(t).q;
            let s = kin.state(&q)?;
            let cond = Kinematics::condition(&s.j);
            if !(cond < MAX_CONDITION) {
                return Err(Error::Singular {
                    pose: [q[0], q[1], q[2], q[3], q[4]],
                    reason: format!(
                        "cond(J_rho) = {cond:.1} at t = {t:.2} s (limit {MAX_CONDITION})"
                    ),
                });
            }
            t += 0.01;
        }
        Ok(())
    }

    /// The desired motion at time `t`.
    pub fn at(&self, t: f64) -> Desired {
        let mut q = Pose::from([self.points[0][0], self.points[0][1], self.z, 0.0, 0.0]);
        let (mut qd, mut qdd) = (Pose::zeros(), Pose::zeros());
        let mut t0 = self.start;
        for w in self.points.windows(2) {
            let (a, b) = (w[0], w[1]);
            if t < t0 {
                break;
            }
            let tau = ((t - t0) / self.segment).clamp(0.0, 1.0);
            let s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
            let inside = t < t0 + self.segment;
            let ds = if inside {
                30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) / self.segment
            } else {
                0.0
            };
            let dds = if inside {
                60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) / (self.segment * self.segment)
            } else {
                0.0
            };
            for k in 0..2 {
                q[k] = a[k] + (b[k] - a[k]) * s;
                qd[k] = (b[k] - a[k]) * ds;
                qdd[k] = (b[k] - a[k]) * dds;
            }
            t0 += self.segment + self.dwell;
        }
        Desired { q, qd, qdd }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn timing_and_waypoints() {
        let spec = crate::config::Config::default_config().unwrap().trajectory;
        let t = Trajectory::new(&spec, 0.928);
        assert!((t.duration() - 8.5).abs() < 1e-12);
        let at = |s: f64| t.at(s).q;
        assert!(at(0.0)[0].abs() < 1e-15);
        assert!((at(2.6)[0] + 0.1).abs() < 1e-12 && (at(2.6)[1] + 0.011).abs() < 1e-12);
        assert!(at(5.1)[0].abs() < 1e-12);
        assert!((at(8.0)[0] - 0.1).abs() < 1e-12 && (at(8.0)[1] - 0.1).abs() < 1e-12);
        // Velocity is the derivative of position.
        let h = 1e-6;
        for s in [0.9, 1.7, 3.3, 6.2] {
            let fd = (at(s + h) - at(s - h)) / (2.0 * h);
            assert!((fd - t.at(s).qd).amax() < 1e-7, "at {s}");
            let fdd = (t.at(s + h).qd - t.at(s - h).qd) / (2.0 * h);
            assert!((fdd - t.at(s).qdd).amax() < 1e-6, "at {s}");
        }
    }
}
