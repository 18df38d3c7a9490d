//! The hybrid position/force controller, sampled at `control.sample_time`: the desired pose
//! from the trajectory, the measured pose from the encoders ([`PoseTracker`], `estimator.rs`),
//! branches 1-5 under cascade position control (`position.rs`) and branch 6 under force control
//! ([`ForceLaw`], `force.rs`).

mod estimator;
mod force;
mod position;

pub use estimator::PoseTracker;
pub use force::{ForceLaw, Probe, SmallSignal};

use crate::config::Config;
use crate::error::Result;
use crate::model::kinematics::{Kinematics, PoseState, Sliders};
use crate::model::plant::Here;
use crate::trajectory::Trajectory;
use force::ForceBranch;
use position::PositionLoops;

/// The controller of all six branches.
pub struct Controller {
    kin: Kinematics,
    traj: Trajectory,
    /// The desired pose's state at time `desired_t` (NaN: none): computed once per tick, at the
    /// end of the step before it.
    desired: PoseState,
    desired_t: f64,
    /// The measured pose's tracker and the state it finds.
    tracker: PoseTracker,
    measured: PoseState,
    position: PositionLoops,
    force: ForceBranch,
}

impl Controller {
    /// Adds a sine to branch 6's force correction (see [`Probe`]).
    pub fn probe(&mut self, probe: Probe) {
        self.force.probe(probe);
    }

    /// The controller of `cfg` following `traj`, branch 6 under `law` (the fuzzy PI runs
    /// `rule_base`).
    pub fn new(
        cfg: &Config,
        traj: Trajectory,
        law: ForceLaw,
        rule_base: Option<&fuzzy_core::Engine>,
    ) -> Result<Controller> {
        let force = ForceBranch::new(cfg, law, rule_base)?;
        let position = PositionLoops::new(cfg)?;
        let q0 = traj.at(0.0).q;
        Ok(Controller {
            kin: Kinematics::new(&cfg.robot),
            traj,
            desired: PoseState::zeros(),
            desired_t: f64::NAN,
            tracker: PoseTracker::new(q0, 4),
            measured: PoseState::zeros(),
            position,
            force,
        })
    }

    /// The trajectory followed.
    pub fn trajectory(&self) -> &Trajectory {
        &self.traj
    }

    /// The force law.
    pub fn law(&self) -> ForceLaw {
        self.force.law()
    }

    /// Branch 6's last reference thrust (N).
    pub fn force_reference(&self) -> f64 {
        self.force.reference()
    }

    /// Starts bumplessly from the plant at rest: motor currents `currents`, thrusts `thrusts`.
    pub fn start_at_rest(&mut self, currents: &[f64; 6], thrusts: &Sliders) -> Result<()> {
        self.position.start_from(currents)?;
        self.force.start_from(thrusts[5]);
        Ok(())
    }

    /// The desired sliders at time `t` (the pose state is kept for the tick at `t`).
    pub fn desired_sliders(&mut self, t: f64) -> Result<Sliders> {
        Ok(self.desired_state(t)?.rho)
    }

    fn desired_state(&mut self, t: f64) -> Result<&PoseState> {
        if self.desired_t != t {
            self.desired_t = f64::NAN;
            self.kin.state_into(&self.traj.at(t).q, &mut self.desired)?;
            self.desired_t = t;
        }
        Ok(&self.desired)
    }

    /// One tick at time `t`: the motor current commands for the next sample period, from the
    /// plant's state `here` (its sliders are what the encoders read) and branch 6's measured
    /// thrust `f6_meas`.
    pub fn tick(&mut self, t: f64, here: Here<'_>, f6_meas: f64) -> Result<[f64; 6]> {
        let (rho, rhod) = (here.state.rho, here.state.j * here.qd);
        let des = self.traj.at(t);
        let desired = self.desired_state(t)?;
        let rho_d = desired.rho;
        let rhod_d = desired.j * des.qd;
        let rhodd6_desired = (desired.j * des.qdd)[5];
        let currents = self.position.currents(&rho_d, &rhod_d, &rho, &rhod)?;
        // Branch 6: the measured pose from the encoders of sliders 1-5.
        let meas = [rho[0], rho[1], rho[2], rho[3], rho[4]];
        let qm = self.tracker.track(&self.kin, &meas, &mut self.measured)?;
        let qdm = self
            .tracker
            .rate(&[rhod[0], rhod[1], rhod[2], rhod[3], rhod[4]]);
        // The encoders are exact, so the measured pose is within a picometre of the plant's
        // and the plant's Jacobian rates serve; a pose measured further off takes its own.
        let rates = if (qm - here.q).amax() < 1e-9 && (qdm - here.qd).amax() < 1e-9 {
            *here.rates
        } else {
            self.kin.rates(&self.measured, &qm, &qdm)
        };
        let i6 = self.force.current(
            &self.measured,
            &qdm,
            rates,
            &des.qdd,
            rhodd6_desired,
            f6_meas,
        )?;
        Ok([
            currents[0],
            currents[1],
            currents[2],
            currents[3],
            currents[4],
            i6,
        ])
    }
}
