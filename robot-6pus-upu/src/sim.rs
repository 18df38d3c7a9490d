//! The closed-loop simulation (robot-model.md sections 5.3, 7, 8): the plant ODE with rotor
//! inertia, friction and interference, integrated by RK4 (the third stage sharing the second's
//! pose state and mass model, see the crate docs); branches 1-5 under cascade position
//! control; branch 6 under force control (PI, fuzzy PI, or feedforward only) with its reference
//! from the minimum-norm distribution at the measured pose. Controllers run on their own sample
//! clock with a zero-order hold. Same seed, same bits.

use crate::config::{Config, PositionLaw};
use crate::dynamics::{self, Dynamics, Generalised};
use crate::error::{Error, Result};
use crate::friction;
use crate::kinematics::{Kinematics, Pose, PoseState, PoseTracker, Sliders};
use crate::linalg5::Cholesky5;
use crate::servo::CurrentLoop;
use crate::trajectory::Trajectory;
use fuzzy_pi::{Controller, ErrorSign, Form, FuzzyPi, FuzzyPiConfig, Limits, Pi, Rate};
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};

/// The largest condition number of `J_rho` a trajectory may reach.
pub const MAX_CONDITION: f64 = 50.0;

/// `(J_rho' q', J_omega' q')`.
type Rates = (Sliders, nalgebra::Vector3<f64>);

/// The branch-6 force controller.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ForceLaw {
    /// Model feedforward only (`u_F = 0`).
    Feedforward,
    /// The conventional PI of Table 3.
    Pi,
    /// The fuzzy PI over the paper's rule base.
    FuzzyPi,
}

enum ForceController {
    None,
    Pi(Pi),
    Fuzzy(Box<FuzzyPi>),
}

/// One sample of the recorded time series.
#[derive(Clone, Copy, Debug, Default, serde::Serialize)]
pub struct Sample {
    /// Time (s).
    pub t: f64,
    /// Branch-6 force reference (N).
    pub f6_ref: f64,
    /// Branch-6 thrust, true (N).
    pub f6: f64,
    /// Branch-6 thrust as measured (N).
    pub f6_meas: f64,
    /// Desired slider positions 1-5 (m).
    pub rho_d: [f64; 5],
    /// Slider positions 1-5 (m).
    pub rho: [f64; 5],
    /// Internal-force index |P_N f| (N).
    pub internal: f64,
    /// Largest |motor current| (A).
    pub peak_current: f64,
    /// Interference force on slider 6 (N).
    pub disturbance: f64,
}

/// A simulation run.
pub struct Simulation {
    cfg: Config,
    kin: Kinematics,
    plant: Dynamics,
    nominal: Dynamics,
    traj: Trajectory,
    law: ForceLaw,
    force: ForceController,
    interference: bool,
    rng: rand::rngs::StdRng,
    // State.
    t: f64,
    q: Pose,
    qd: Pose,
    loops: [CurrentLoop; 6],
    speed_integral: [f64; 5],
    pid_integral: [f64; 5],
    pid_prev: [f64; 5],
    i_ref: [f64; 6],
    /// The forward kinematics of the measured sliders.
    tracker: PoseTracker,
    /// The desired pose's state at time `desired_t` (NaN: none), from the end of the last step
    /// (the next controller tick needs the same one).
    desired_state: PoseState,
    desired_t: f64,
    /// The measured pose's state (the forward kinematics write it here).
    fk_state: PoseState,
    /// Work space for the integration stages' states.
    stage: PoseState,
    /// The plant's mass matrix (factored) and bias forces at `here`, from the end of the last
    /// step: the next step's first stage has the same state and rates.
    here_dynamics: Option<(Cholesky5, Generalised)>,
    disturbance: f64,
    f_true: Sliders,
    f6_ref: f64,
    f6_meas: f64,
    /// Pose state and Jacobian rates at the current state (from the end of the last step),
    /// when `here_valid`. The states live in place: the step writes them, nothing copies them.
    here_state: PoseState,
    here_rates: Rates,
    here_valid: bool,
    ticks: usize,
    every: usize,
    steps: usize,
}

impl Simulation {
    /// A run of `law`, with or without interference, seeded. The fuzzy PI's rule base is
    /// `rule_base` (a fuzzy-core engine with inputs E, EC).
    pub fn new(
        cfg: &Config,
        law: ForceLaw,
        interference: bool,
        seed: u64,
        rule_base: Option<&fuzzy_core::Engine>,
    ) -> Result<Simulation> {
        let kin = Kinematics::new(&cfg.robot);
        let plant = Dynamics::new(&cfg.robot);
        let mut nominal_robot = cfg.robot.clone();
        nominal_robot.masses.platform *= cfg.nominal_model.platform_mass_factor;
        let nominal = Dynamics::new(&nominal_robot);
        let traj = Trajectory::new(&cfg.trajectory, cfg.robot.geometry.home_height);
        let ts = cfg.control.sample_time;
        let force = match law {
            ForceLaw::Feedforward => ForceController::None,
            ForceLaw::Pi => ForceController::Pi(
                Pi::new(
                    cfg.control.force_pi.kp,
                    cfg.control.force_pi.ki,
                    ts,
                    Limits::NONE,
                )
                .map_err(cfg_err)?,
            ),
            ForceLaw::FuzzyPi => {
                let engine = rule_base
                    .ok_or_else(|| Error::Config("the fuzzy PI needs a rule base".into()))?
                    .clone();
                let slope = fuzzy_pi::linearize::local_gains(&engine, 0.0, 0.0)
                    .map_err(cfg_err)?
                    .k1
                    .abs();
                let f = &cfg.control.fuzzy;
                // u'_F = G k_du U with U = -F / |slope| and G = factor K_FI / (k_du k_e |slope|):
                // equal linearisation with the PI for factor 1 (robot-model.md 7.2).
                let g = f.gain_factor * cfg.control.force_pi.ki / (f.k_du * f.k_e * slope);
                let k_du = -g * f.k_du * ts / slope;
                let fc = FuzzyPiConfig {
                    k_e: f.k_e,
                    k_ec: f.k_ec,
                    form: Form::Incremental { k_du },
                    ts,
                    error_sign: ErrorSign::SetpointMinusMeasurement,
                    rate: Rate::PerSecond,
                    ec_filter: Some(f.ec_filter),
                    limits: Limits::NONE,
                    initial_output: 0.0,
                };
                ForceController::Fuzzy(Box::new(FuzzyPi::new(engine, fc).map_err(cfg_err)?))
            }
        };
        // Singularity guard: the trajectory must stay well conditioned (robot-model.md: cond(J_rho)
        // <= 6.3 on the test trajectory), checked every 10 ms before anything runs.
        let mut t = 0.0;
        while t <= traj.duration() {
            let q = traj.at(t).q;
            let s = kin.state(&q)?;
            let cond = Kinematics::condition(&s.j);
            if !(cond < MAX_CONDITION) {
                return Err(Error::Singular {
                    pose: pose_array(&q),
                    reason: format!(
                        "cond(J_rho) = {cond:.1} at t = {t:.2} s (limit {MAX_CONDITION})"
                    ),
                });
            }
            t += 0.01;
        }
        let every = (ts / cfg.simulation.step).round() as usize;
        let steps = (traj.duration() / cfg.simulation.step).round() as usize;
        let q0 = traj.at(0.0).q;
        let mut s = Simulation {
            cfg: cfg.clone(),
            kin,
            plant,
            nominal,
            traj,
            law,
            force,
            interference,
            rng: rand::rngs::StdRng::seed_from_u64(seed),
            t: 0.0,
            q: q0,
            qd: Pose::zeros(),
            loops: [CurrentLoop::default(); 6],
            speed_integral: [0.0; 5],
            pid_integral: [0.0; 5],
            pid_prev: [0.0; 5],
            i_ref: [0.0; 6],
            tracker: PoseTracker::new(q0, 4),
            desired_state: PoseState::zeros(),
            desired_t: f64::NAN,
            fk_state: PoseState::zeros(),
            stage: PoseState::zeros(),
            here_dynamics: None,
            disturbance: 0.0,
            f_true: Sliders::zeros(),
            f6_ref: 0.0,
            f6_meas: 0.0,
            here_state: PoseState::zeros(),
            here_rates: (Sliders::zeros(), nalgebra::Vector3::zeros()),
            here_valid: false,
            ticks: 0,
            every: every.max(1),
            steps,
        };
        s.start_at_rest()?;
        Ok(s)
    }

    /// The controllers' law.
    pub fn law(&self) -> ForceLaw {
        self.law
    }

    fn ks(&self) -> f64 {
        self.cfg.servo.screw_ratio
    }

    /// Starts at rest with the static minimum-norm currents, so the platform does not sag.
    fn start_at_rest(&mut self) -> Result<()> {
        let f = dynamics::static_thrusts(&self.kin, &self.plant, &self.q)?;
        let (ks, kt) = (self.ks(), self.cfg.servo.torque_constant);
        for i in 0..6 {
            let current = ks * f[i] / kt;
            self.loops[i].i = current;
            self.loops[i].uq = self.cfg.servo.resistance * current;
            self.loops[i].integral = self.loops[i].uq / self.cfg.servo.inverter_gain;
            self.i_ref[i] = current;
            if i < 5 {
                self.speed_integral[i] = current;
            }
        }
        self.f_true = f;
        self.f6_ref = f[5];
        self.f6_meas = f[5];
        Ok(())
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
        let sv = &self.cfg.servo;
        let ma = sv.rotor_inertia / (sv.screw_ratio * sv.screw_ratio);
        let mm = self.plant.model_with_reflected(s, qd, &jd_qd, &jwd_qd, ma);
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
        let sv = &self.cfg.servo;
        let (ks, jm) = (sv.screw_ratio, sv.rotor_inertia);
        let ma = jm / (ks * ks);
        let (thrust_per_amp, viscous) = (
            sv.torque_constant / ks,
            self.cfg.plant.viscous_friction / (ks * ks),
        );
        let rhod = s.j * qd;
        let mut force = Sliders::zeros();
        for k in 0..6 {
            let fric = friction::force(self.cfg.plant.coulomb_friction, rhod[k]);
            force[k] = thrust_per_amp * i[k] - viscous * rhod[k] - ma * jd_qd[k] - fric;
        }
        force[5] += d;
        let rhs = s.j.tr_mul(&force) - n;
        ch.solve(&rhs)
    }

    /// The controllers' tick: commands for the next sample period.
    fn control(&mut self) -> Result<()> {
        let qd_now = self.qd;
        self.ensure_here()?;
        let (rho, rhod, here_rates) = (
            self.here_state.rho,
            self.here_state.j * qd_now,
            self.here_rates,
        );
        let c = &self.cfg.control;
        let sv = &self.cfg.servo;
        let (ks, kt) = (sv.screw_ratio, sv.torque_constant);
        let ts = c.sample_time;
        let des = self.traj.at(self.t);
        if self.desired_t != self.t {
            self.desired_t = f64::NAN;
            self.kin.state_into(&des.q, &mut self.desired_state)?;
            self.desired_t = self.t;
        }
        let rho_d = self.desired_state.rho;
        let rhod_d = self.desired_state.j * des.qd;
        let rhodd6_desired = (self.desired_state.j * des.qdd)[5];
        let kpv = sv.rotor_inertia * c.speed_bandwidth / kt;
        let kiv = kpv * c.speed_bandwidth / 4.0;
        for k in 0..5 {
            let omega = rhod[k] / ks;
            let omega_ref = match c.position_law {
                PositionLaw::PPi => {
                    (c.velocity_feedforward * rhod_d[k] + c.position_gain * (rho_d[k] - rho[k]))
                        / ks
                }
                PositionLaw::PaperPid => {
                    let e = rho_d[k] - rho[k];
                    self.pid_integral[k] += e * ts;
                    let de = (e - self.pid_prev[k]) / ts;
                    self.pid_prev[k] = e;
                    (15.0 * e + 50.0 * self.pid_integral[k] + 1.5 * de) / ks
                }
            };
            let err = omega_ref - omega;
            let step = kiv * err * ts;
            let candidate = kpv * err + self.speed_integral[k] + step;
            let lim = sv.current_limit;
            if !((candidate > lim && step > 0.0) || (candidate < -lim && step < 0.0)) {
                self.speed_integral[k] += step;
            }
            self.i_ref[k] = (kpv * err + self.speed_integral[k]).clamp(-lim, lim);
        }
        // Branch 6: the reference thrust from the minimum-norm split at the measured pose.
        let meas = [rho[0], rho[1], rho[2], rho[3], rho[4]];
        let qm = self.tracker.track(&self.kin, &meas, &mut self.fk_state)?;
        let sm = &self.fk_state;
        let qdm = self
            .tracker
            .rate(&[rhod[0], rhod[1], rhod[2], rhod[3], rhod[4]]);
        // The measured pose is within a picometre of the state the rates were taken at when the
        // encoders are exact; otherwise take the rates afresh.
        let (jd_qd, jwd_qd) = if (qm - self.q).amax() < 1e-9 && (qdm - self.qd).amax() < 1e-9 {
            here_rates
        } else {
            self.kin.rates(sm, &qm, &qdm)
        };
        let mm = self.nominal.model(sm, &qdm, &jd_qd, &jwd_qd);
        let fprime: Generalised = mm.m * des.qdd + mm.n;
        let tau = dynamics::min_norm(sm, &fprime, &[1.0; 6])?;
        self.f6_ref = tau[5];
        let u_f = match &mut self.force {
            ForceController::None => 0.0,
            ForceController::Pi(pi) => pi.update(self.f6_ref, self.f6_meas).map_err(cfg_err)?,
            ForceController::Fuzzy(fz) => fz.update(self.f6_ref, self.f6_meas).map_err(cfg_err)?,
        };
        // Feedforward of the rotor inertia along the desired slider acceleration, with the
        // Jacobian rate of the measured pose (micrometres from the desired one).
        let rhodd6 = rhodd6_desired + jd_qd[5];
        let jm_nom = sv.rotor_inertia * self.cfg.nominal_model.rotor_inertia_factor;
        self.i_ref[5] = ((ks * (self.f6_ref + u_f) + jm_nom * rhodd6 / ks) / kt)
            .clamp(-sv.current_limit, sv.current_limit);
        Ok(())
    }

    /// One RK4 step of the plant ODE from the current state (whose pose state and rates are
    /// `here_state`, `rates0`), for motor currents `i_mean` and interference `d` held over it;
    /// returns the Jacobian rates of its fourth stage, which serve the step's end (the next
    /// step's first stage) too: the two states differ by `O(h^2)`.
    fn integrate(&mut self, i_mean: &[f64; 6], d: f64, rates0: &Rates) -> Result<Rates> {
        let h = self.cfg.simulation.step;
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

    /// One integration step; returns the sample at its end.
    pub fn step(&mut self) -> Result<Sample> {
        let h = self.cfg.simulation.step;
        if self.ticks % self.every == 0 {
            self.control()?;
        }
        self.ticks += 1;
        // Currents over the step (mean, for the torque), with the motor speeds held.
        let qd = self.qd;
        self.ensure_here()?;
        let (rhod, rates0) = (self.here_state.j * qd, self.here_rates);
        let mut i_mean = [0.0; 6];
        for k in 0..6 {
            i_mean[k] = self.loops[k].step(&self.cfg.servo, self.i_ref[k], rhod[k] / self.ks(), h);
        }
        // Interference: white noise through a first-order filter, stationary sigma.
        let d = if self.interference {
            let i = &self.cfg.interference;
            let a = (-2.0 * core::f64::consts::PI * i.process_bandwidth * h).exp();
            let w: f64 = StandardNormal.sample(&mut self.rng);
            self.disturbance = a * self.disturbance + (1.0 - a * a).sqrt() * i.process_sigma * w;
            self.disturbance
        } else {
            0.0
        };
        let end_rates = self.integrate(&i_mean, d, &rates0)?;
        self.t += h;
        // Thrusts at the nuts (what a load cell reads) at the new state.
        let currents: [f64; 6] = core::array::from_fn(|k| self.loops[k].i);
        let rates = end_rates;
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
        let sv = &self.cfg.servo;
        let ks = sv.screw_ratio;
        for k in 0..6 {
            let torque = sv.torque_constant * currents[k];
            self.f_true[k] = (torque
                - self.cfg.plant.viscous_friction * rhod[k] / ks
                - sv.rotor_inertia * rhodd[k] / ks)
                / ks;
        }
        let noise: f64 = if self.interference {
            StandardNormal.sample(&mut self.rng)
        } else {
            0.0
        };
        self.f6_meas = self.f_true[5] + self.cfg.interference.sensor_sigma * noise;
        let des = self.traj.at(self.t);
        // The next tick's controllers need the desired pose's whole state: computed once.
        self.desired_t = f64::NAN;
        self.kin.state_into(&des.q, &mut self.desired_state)?;
        self.desired_t = self.t;
        let rho_d = self.desired_state.rho;
        let s = &self.here_state;
        let sample = Sample {
            t: self.t,
            f6_ref: self.f6_ref,
            f6: self.f_true[5],
            f6_meas: self.f6_meas,
            rho_d: core::array::from_fn(|k| rho_d[k]),
            rho: core::array::from_fn(|k| s.rho[k]),
            internal: dynamics::internal_force(s, &self.f_true),
            peak_current: currents.iter().fold(0.0f64, |m, c| m.max(c.abs())),
            disturbance: d,
        };
        // The state at the end of this step starts the next one, with its mass model.
        self.here_dynamics = Some(mass);
        Ok(sample)
    }

    /// Runs to the end of the trajectory, recording every sample.
    pub fn run(mut self) -> Result<Vec<Sample>> {
        let mut out = Vec::with_capacity(self.steps);
        for _ in 0..self.steps {
            out.push(self.step()?);
        }
        Ok(out)
    }

    /// The duration of a run (s).
    pub fn duration(&self) -> f64 {
        self.steps as f64 * self.cfg.simulation.step
    }

    /// The current pose (for tests).
    pub fn pose(&self) -> Pose {
        self.q
    }
}

fn cfg_err(e: impl std::fmt::Display) -> Error {
    Error::Config(e.to_string())
}

fn pose_array(q: &Pose) -> [f64; 5] {
    [q[0], q[1], q[2], q[3], q[4]]
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    /// The simulation's own integrator (the third RK4 stage sharing the second's mass model,
    /// the step's end the fourth's Jacobian rates) conserves the kinetic energy, rotors
    /// included, of the unforced frictionless plant without gravity: 1.1e-10 over 0.25 s. (With
    /// the rates of the step's middle for the fourth stage and the end, as before, 6e-6.)
    #[test]
    fn the_integrator_conserves_energy() {
        let mut cfg = Config::default_config().unwrap();
        cfg.robot.masses.gravity = 0.0;
        cfg.plant.coulomb_friction = 0.0;
        cfg.plant.viscous_friction = 0.0;
        let mut sim = Simulation::new(&cfg, ForceLaw::Feedforward, false, 1, None).unwrap();
        sim.q = Pose::from([0.01, -0.02, 0.93, 0.02, -0.01]);
        sim.qd = Pose::from([0.05, 0.04, -0.03, 0.3, -0.2]);
        let energy = |sim: &Simulation| {
            let s = sim.kin.state(&sim.q).unwrap();
            let sv = &sim.cfg.servo;
            let ma = sv.rotor_inertia / (sv.screw_ratio * sv.screw_ratio);
            let zero = (Sliders::zeros(), nalgebra::Vector3::zeros());
            let m = sim
                .plant
                .model_with_reflected(&s, &sim.qd, &zero.0, &zero.1, ma)
                .m;
            0.5 * sim.qd.dot(&(m * sim.qd))
        };
        let e0 = energy(&sim);
        // 0.25 s at the default 0.5 ms step.
        // As `step` does: each step starts from the last one's end rates.
        sim.ensure_here().unwrap();
        let mut rates = sim.here_rates;
        for _ in 0..500 {
            sim.here_dynamics = None;
            let q = sim.q;
            sim.kin.state_into(&q, &mut sim.here_state).unwrap();
            rates = sim.integrate(&[0.0; 6], 0.0, &rates).unwrap();
        }
        let e1 = energy(&sim);
        let drift = (e1 - e0).abs() / e0;
        println!("kinetic energy {e0:.12e} -> {e1:.12e} (relative drift {drift:.2e})");
        assert!(drift < 1e-8, "{e0} -> {e1}");
    }
}
