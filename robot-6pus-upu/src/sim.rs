//! The closed-loop simulation (MODEL.md sections 5.3, 7, 8): the [`Plant`] integrated at
//! `simulation.step`, the [`Controller`] ticking at `control.sample_time` with its commands held
//! in between (zero-order hold), and the interference: a process force on slider 6 and the
//! force sensor's noise. Same seed, same bits.

use crate::config::Config;
use crate::control::{Controller, ForceLaw};
use crate::error::Result;
use crate::model::kinematics::{Kinematics, Pose};
use crate::model::plant::Plant;
use crate::trajectory::Trajectory;
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};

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
    /// Every branch's driving force (thrust), true (N).
    pub thrusts: [f64; 6],
    /// The platform's pose `(x, y, z, alpha, beta)` (m, rad).
    pub pose: [f64; 5],
}

/// The interference on branch 6 and its random source.
struct Interference {
    rng: rand::rngs::StdRng,
    /// The filter's pole over one step, `exp(-2 pi f h)`.
    pole: f64,
    process_sigma: f64,
    sensor_sigma: f64,
    /// The process force now (N).
    force: f64,
}

impl Interference {
    /// The process force over the next step: white noise through a first-order filter,
    /// stationary at `process_sigma`.
    fn next_force(&mut self) -> f64 {
        let a = self.pole;
        let w: f64 = StandardNormal.sample(&mut self.rng);
        self.force = a * self.force + (1.0 - a * a).sqrt() * self.process_sigma * w;
        self.force
    }

    /// The force sensor's noise on one reading.
    fn sensor_noise(&mut self) -> f64 {
        let n: f64 = StandardNormal.sample(&mut self.rng);
        self.sensor_sigma * n
    }
}

/// A simulation run: the plant and the controller on one clock.
pub struct Simulation {
    plant: Plant,
    controller: Controller,
    interference: Option<Interference>,
    /// Simulation time (s) and step (s).
    t: f64,
    h: f64,
    /// The current commands held since the last tick (A).
    i_ref: [f64; 6],
    /// Branch 6's last measured thrust (N).
    f6_meas: f64,
    /// Steps taken, steps per controller tick, steps of the whole run.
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
        let traj = Trajectory::new(&cfg.trajectory, cfg.robot.geometry.home_height);
        let mut controller = Controller::new(cfg, traj.clone(), law, rule_base)?;
        traj.check_conditioning(&Kinematics::new(&cfg.robot))?;
        let (h, ts) = (cfg.simulation.step, cfg.control.sample_time);
        let every = (ts / h).round() as usize;
        let steps = (traj.duration() / h).round() as usize;
        // Start at rest with the static minimum-norm currents, so the platform does not sag.
        let mut plant = Plant::new(cfg, traj.at(0.0).q);
        let currents = plant.start_at_rest()?;
        controller.start_at_rest(&currents, plant.thrusts())?;
        let i = &cfg.interference;
        Ok(Simulation {
            f6_meas: plant.thrusts()[5],
            plant,
            controller,
            interference: interference.then(|| Interference {
                rng: rand::rngs::StdRng::seed_from_u64(seed),
                pole: (-2.0 * core::f64::consts::PI * i.process_bandwidth * h).exp(),
                process_sigma: i.process_sigma,
                sensor_sigma: i.sensor_sigma,
                force: 0.0,
            }),
            t: 0.0,
            h,
            i_ref: currents,
            ticks: 0,
            every: every.max(1),
            steps,
        })
    }

    /// Adds a sine to branch 6's force correction (the frequency response's measurement).
    pub fn probe(&mut self, probe: crate::control::Probe) {
        self.controller.probe(probe);
    }

    /// Steps per controller tick.
    pub fn steps_per_tick(&self) -> usize {
        self.every
    }

    /// The controllers' law.
    pub fn law(&self) -> ForceLaw {
        self.controller.law()
    }

    /// One integration step; returns the sample at its end.
    pub fn step(&mut self) -> Result<Sample> {
        let h = self.h;
        if self.ticks % self.every == 0 {
            self.i_ref = self
                .controller
                .tick(self.t, self.plant.here()?, self.f6_meas)?;
        }
        self.ticks += 1;
        // Currents over the step (mean, for the torque), with the motor speeds held.
        let i_mean = self.plant.drive(&self.i_ref, h)?;
        let d = match &mut self.interference {
            Some(i) => i.next_force(),
            None => 0.0,
        };
        self.plant.advance(&i_mean, d, h)?;
        self.t += h;
        let noise = match &mut self.interference {
            Some(i) => i.sensor_noise(),
            None => 0.0,
        };
        let thrusts = *self.plant.thrusts();
        let f6 = thrusts[5];
        self.f6_meas = f6 + noise;
        // The next tick's controllers need the desired pose's whole state: computed once.
        let rho_d = self.controller.desired_sliders(self.t)?;
        let rho = self.plant.sliders()?;
        let currents = self.plant.currents();
        Ok(Sample {
            t: self.t,
            f6_ref: self.controller.force_reference(),
            f6,
            f6_meas: self.f6_meas,
            rho_d: core::array::from_fn(|k| rho_d[k]),
            rho: core::array::from_fn(|k| rho[k]),
            internal: self.plant.internal_force()?,
            peak_current: currents.iter().fold(0.0f64, |m, c| m.max(c.abs())),
            disturbance: d,
            thrusts: core::array::from_fn(|k| thrusts[k]),
            pose: core::array::from_fn(|k| self.plant.pose()[k]),
        })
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
        self.steps as f64 * self.h
    }

    /// The current pose (for tests).
    pub fn pose(&self) -> Pose {
        self.plant.pose()
    }
}
