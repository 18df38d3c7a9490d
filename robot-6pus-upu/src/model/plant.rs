//! The plant: the mechanism (rigid-body dynamics in the five generalised coordinates, the
//! sliders' guide friction) driven by six PMSM servos through ball screws, its ODE integrated by
//! RK4 (the third stage sharing the second's pose state and mass model, see the crate docs).
//!
//! What the controllers may read of it is [`Plant::here`]: the pose, its rate, the pose state
//! (sliders, Jacobians) and the Jacobian rates at the current state.

use super::dynamics::{self, Dynamics, Generalised};
use super::friction;
use super::kinematics::{Kinematics, Pose, PoseState, Sliders};
use super::linalg5::Cholesky5;
use super::servo::CurrentLoop;
use crate::config::{Config, Servo};
use crate::error::{Error, Result};

/// `(J_rho' q', J_omega' q')`.
pub type Rates = (Sliders, nalgebra::Vector3<f64>);

/// The plant's state as the controllers see it.
#[derive(Clone, Copy, Debug)]
pub struct Here<'a> {
    /// The pose.
    pub q: &'a Pose,
    /// Its rate.
    pub qd: &'a Pose,
    /// The pose state at `q` (sliders, Jacobians).
    pub state: &'a PoseState,
    /// The Jacobian rates at `(q, qd)`.
    pub rates: &'a Rates,
}

/// The robot with its motors.
pub struct Plant {
    kin: Kinematics,
    dynamics: Dynamics,
    servo: Servo,
    coulomb_friction: f64,
    viscous_friction: f64,
    q: Pose,
    qd: Pose,
    loops: [CurrentLoop; 6],
    /// Pose state and Jacobian rates at the current state (from the end of the last step),
    /// when `here_valid`. The states live in place: the step writes them, nothing copies them.
    here_state: PoseState,
    here_rates: Rates,
    here_valid: bool,
    /// The mass matrix (factored) and bias forces at the current state, from the end of the
    /// last step: the next step's first stage has the same state and rates.
    here_dynamics: Option<(Cholesky5, Generalised)>,
    /// Work space for the integration stages' states.
    stage: PoseState,
    /// The thrusts at the nuts at the current state (what a load cell reads).
    thrusts: Sliders,
}

impl Plant {
    /// The plant of `cfg` at rest at pose `q0`.
    pub fn new(cfg: &Config, q0: Pose) -> Plant {
        Plant {
            kin: Kinematics::new(&cfg.robot),
            dynamics: Dynamics::new(&cfg.robot),
            servo: cfg.servo.clone(),
            coulomb_friction: cfg.plant.coulomb_friction,
            viscous_friction: cfg.plant.viscous_friction,
            q: q0,
            qd: Pose::zeros(),
            loops: [CurrentLoop::default(); 6],
            here_state: PoseState::zeros(),
            here_rates: (Sliders::zeros(), nalgebra::Vector3::zeros()),
            here_valid: false,
            here_dynamics: None,
            stage: PoseState::zeros(),
            thrusts: Sliders::zeros(),
        }
    }

    /// Puts the motors in their steady state holding the platform still: the minimum-norm
    /// static thrusts, as currents; returns the currents.
    pub fn start_at_rest(&mut self) -> Result<[f64; 6]> {
        let f = dynamics::static_thrusts(&self.kin, &self.dynamics, &self.q)?;
        let (ks, kt) = (self.servo.screw_ratio, self.servo.torque_constant);
        let mut currents = [0.0; 6];
        for i in 0..6 {
            let current = ks * f[i] / kt;
            self.loops[i].i = current;
            self.loops[i].uq = self.servo.resistance * current;
            self.loops[i].integral = self.loops[i].uq / self.servo.inverter_gain;
            currents[i] = current;
        }
        self.thrusts = f;
        Ok(currents)
    }

    /// The current state, as the controllers read it.
    pub fn here(&mut self) -> Result<Here<'_>> {
        self.ensure_here()?;
        Ok(Here {
            q: &self.q,
            qd: &self.qd,
            state: &self.here_state,
            rates: &self.here_rates,
        })
    }

    /// The pose.
    pub fn pose(&self) -> Pose {
        self.q
    }

    /// The thrusts at the nuts (N).
    pub fn thrusts(&self) -> &Sliders {
        &self.thrusts
    }

    /// The motor currents (A).
    pub fn currents(&self) -> [f64; 6] {
        core::array::from_fn(|k| self.loops[k].i)
    }

    /// The sliders' positions (m).
    pub fn sliders(&mut self) -> Result<Sliders> {
        self.ensure_here()?;
        Ok(self.here_state.rho)
    }

    /// The internal-force index `|P_N f|` of the thrusts.
    pub fn internal_force(&mut self) -> Result<f64> {
        self.ensure_here()?;
        Ok(dynamics::internal_force(&self.here_state, &self.thrusts))
    }

    /// Makes `here_state` and `here_rates` those of the current state.
    fn ensure_here(&mut self) -> Result<()> {
        if !self.here_valid {
            self.here_dynamics = None;
            self.kin.state_into(&self.q, &mut self.here_state)?;
            self.here_rates = self.kin.rates(&self.here_state, &self.q, &self.qd);
            self.here_valid = true;
        }
        Ok(())
    }

    /// The current loops over a step of `h` with references `i_ref`, the motor speeds held:
    /// returns the mean currents (what the torques integrate to).
    pub fn drive(&mut self, i_ref: &[f64; 6], h: f64) -> Result<[f64; 6]> {
        let qd = self.qd;
        self.ensure_here()?;
        let rhod = self.here_state.j * qd;
        let ks = self.servo.screw_ratio;
        let mut i_mean = [0.0; 6];
        for k in 0..6 {
            i_mean[k] = self.loops[k].step(&self.servo, i_ref[k], rhod[k] / ks, h);
        }
        Ok(i_mean)
    }

    /// One step of `h` with mean currents `i_mean` and interference `d` on slider 6 held over
    /// it; then the state at its end and the thrusts there.
    pub fn advance(&mut self, i_mean: &[f64; 6], d: f64, h: f64) -> Result<()> {
        self.ensure_here()?;
        let rates0 = self.here_rates;
        let rates = self.integrate(i_mean, d, &rates0, h)?;
        // Thrusts at the nuts (what a load cell reads) at the new state.
        let currents = self.currents();
        // The end state is the next step's start: written in place.
        self.here_valid = false;
        self.kin.state_into(&self.q, &mut self.here_state)?;
        self.here_rates = rates;
        self.here_valid = true;
        let s = &self.here_state;
        let mass = self.mass_at(s, &self.q, &self.qd, &rates)?;
        let qdd = self.acceleration_with(&mass, s, &self.qd, &currents, d, &rates);
        let jd_qd = rates.0;
        let rhod = s.j * self.qd;
        let rhodd = s.j * qdd + jd_qd;
        let sv = &self.servo;
        let ks = sv.screw_ratio;
        for k in 0..6 {
            let torque = sv.torque_constant * currents[k];
            self.thrusts[k] =
                (torque - self.viscous_friction * rhod[k] / ks - sv.rotor_inertia * rhodd[k] / ks)
                    / ks;
        }
        // The state at the end of this step starts the next one, with its mass model.
        self.here_dynamics = Some(mass);
        Ok(())
    }

    /// The plant's generalised acceleration at a state whose pose state is `s`, for motor
    /// currents `i` and interference `d`. `rates` are `(J_rho' q', J_omega' q')`, evaluated once
    /// per step: they change little over one step and cost two extra kinematic evaluations each.
    fn acceleration_at(
        &self,
        s: &PoseState,
        q: &Pose,
        qd: &Pose,
        i: &[f64; 6],
        d: f64,
        rates: &Rates,
    ) -> Result<Pose> {
        let mass = self.mass_at(s, q, qd, rates)?;
        Ok(self.acceleration_with(&mass, s, qd, i, d, rates))
    }

    /// The plant's mass matrix, factored, and its bias forces `n` at a state.
    fn mass_at(
        &self,
        s: &PoseState,
        q: &Pose,
        qd: &Pose,
        rates: &Rates,
    ) -> Result<(Cholesky5, Generalised)> {
        let (jd_qd, jwd_qd) = *rates;
        let sv = &self.servo;
        let ma = sv.rotor_inertia / (sv.screw_ratio * sv.screw_ratio);
        let mm = self
            .dynamics
            .model_with_reflected(s, qd, &jd_qd, &jwd_qd, ma);
        // The mass matrix is symmetric positive definite.
        match Cholesky5::new(&mm.m) {
            Some(ch) => Ok((ch, mm.n)),
            None => Err(Error::Singular {
                pose: pose_array(q),
                reason: "the mass matrix is not positive definite".into(),
            }),
        }
    }

    /// The acceleration for motor currents `i` and interference `d`, the mass model known.
    fn acceleration_with(
        &self,
        (ch, n): &(Cholesky5, Generalised),
        s: &PoseState,
        qd: &Pose,
        i: &[f64; 6],
        d: f64,
        rates: &Rates,
    ) -> Pose {
        let jd_qd = rates.0;
        let sv = &self.servo;
        let (ks, jm) = (sv.screw_ratio, sv.rotor_inertia);
        let ma = jm / (ks * ks);
        let (thrust_per_amp, viscous) =
            (sv.torque_constant / ks, self.viscous_friction / (ks * ks));
        let rhod = s.j * qd;
        let mut force = Sliders::zeros();
        for k in 0..6 {
            let fric = friction::force(self.coulomb_friction, rhod[k]);
            force[k] = thrust_per_amp * i[k] - viscous * rhod[k] - ma * jd_qd[k] - fric;
        }
        force[5] += d;
        let rhs = s.j.tr_mul(&force) - n;
        ch.solve(&rhs)
    }

    /// One RK4 step of the plant ODE from the current state (whose pose state and rates are
    /// `here_state`, `rates0`), for motor currents `i_mean` and interference `d` held over it;
    /// returns the Jacobian rates of its fourth stage, which serve the step's end (the next
    /// step's first stage) too: the two states differ by `O(h^2)`.
    fn integrate(&mut self, i_mean: &[f64; 6], d: f64, rates0: &Rates, h: f64) -> Result<Rates> {
        // RK4 on (q, q'); the Jacobian rates are the second stage's for the third, their own for
        // the fourth.
        let (q, v) = (self.q, self.qd);
        // The first stage's mass model is the one the last step ended with.
        let a1 = match self.here_dynamics.take() {
            Some(mass) => self.acceleration_with(&mass, &self.here_state, &v, i_mean, d, rates0),
            None => self.acceleration_at(&self.here_state, &q, &v, i_mean, d, rates0)?,
        };
        let (q2, v2) = (q + v * (h / 2.0), v + a1 * (h / 2.0));
        self.kin.state_into(&q2, &mut self.stage)?;
        let rates = self.kin.rates(&self.stage, &q2, &v2);
        let mass2 = self.mass_at(&self.stage, &q2, &v2, &rates)?;
        let a2 = self.acceleration_with(&mass2, &self.stage, &v2, i_mean, d, &rates);
        // The third stage's pose is the second's to h^2/4 q'' (tens of nanometres): it shares
        // the second's pose state and mass model; its velocity (and so the friction) is its own.
        let v3 = v + a2 * (h / 2.0);
        let a3 = self.acceleration_with(&mass2, &self.stage, &v3, i_mean, d, &rates);
        let (q4, v4) = (q + v3 * h, v + a3 * h);
        self.kin.state_into(&q4, &mut self.stage)?;
        let rates4 = self.kin.rates(&self.stage, &q4, &v4);
        let a4 = self.acceleration_at(&self.stage, &q4, &v4, i_mean, d, &rates4)?;
        self.q = q + (v + v2 * 2.0 + v3 * 2.0 + v4) * (h / 6.0);
        self.qd = v + (a1 + a2 * 2.0 + a3 * 2.0 + a4) * (h / 6.0);
        Ok(rates4)
    }
}

fn pose_array(q: &Pose) -> [f64; 5] {
    [q[0], q[1], q[2], q[3], q[4]]
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    /// The plant's own integrator (the third RK4 stage sharing the second's mass model, the
    /// step's end the fourth's Jacobian rates) conserves the kinetic energy, rotors included,
    /// of the unforced frictionless plant without gravity: 1.1e-10 over 0.25 s. (With the
    /// rates of the step's middle for the fourth stage and the end, as before, 6e-6.)
    #[test]
    fn the_integrator_conserves_energy() {
        let mut cfg = Config::default_config().unwrap();
        cfg.robot.masses.gravity = 0.0;
        cfg.plant.coulomb_friction = 0.0;
        cfg.plant.viscous_friction = 0.0;
        let mut plant = Plant::new(&cfg, Pose::from([0.01, -0.02, 0.93, 0.02, -0.01]));
        plant.qd = Pose::from([0.05, 0.04, -0.03, 0.3, -0.2]);
        let energy = |p: &Plant| {
            let s = p.kin.state(&p.q).unwrap();
            let sv = &p.servo;
            let ma = sv.rotor_inertia / (sv.screw_ratio * sv.screw_ratio);
            let zero = (Sliders::zeros(), nalgebra::Vector3::zeros());
            let m = p
                .dynamics
                .model_with_reflected(&s, &p.qd, &zero.0, &zero.1, ma)
                .m;
            0.5 * p.qd.dot(&(m * p.qd))
        };
        let e0 = energy(&plant);
        // 0.25 s at the default 0.5 ms step; each step starts from the last one's end rates.
        assert_eq!(cfg.simulation.step, 0.5e-3);
        plant.ensure_here().unwrap();
        let mut rates = plant.here_rates;
        for _ in 0..500 {
            plant.here_dynamics = None;
            let q = plant.q;
            plant.kin.state_into(&q, &mut plant.here_state).unwrap();
            rates = plant
                .integrate(&[0.0; 6], 0.0, &rates, cfg.simulation.step)
                .unwrap();
        }
        let e1 = energy(&plant);
        let drift = (e1 - e0).abs() / e0;
        println!("kinetic energy {e0:.12e} -> {e1:.12e} (relative drift {drift:.2e})");
        assert!(drift < 1e-8, "{e0} -> {e1}");
    }
}
