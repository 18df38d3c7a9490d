//! # robot-6pus-upu
//!
//! The reference application of the workspace: the 5-DOF redundantly actuated 6PUS-UPU parallel
//! robot of Wen et al., modelled as this crate's `MODEL.md` describes it.
//!
//! - [`config`] / [`params`]: every number, shipped as `config/robot.yaml` (copy and edit);
//! - [`model`]: the plant side: kinematics (the UPU constraint as five generalised coordinates,
//!   closed-form inverse kinematics, analytic Jacobians, Newton forward kinematics), dynamics
//!   (`M(q)`, `n(q, q')`, the weighted minimum-norm force distribution), guide friction, PMSM
//!   servos, and the [`model::plant::Plant`] that integrates them as one ODE;
//! - [`control`]: the controller side: branches 1-5 under cascade position control on
//!   `fuzzy_pi::Pi` (and the paper's PID on `fuzzy_pi::Pid`), branch 6 under force control by
//!   PI, fuzzy PI or feedforward only, and the [`control::PoseTracker`] that estimates the pose
//!   from the encoders;
//! - [`trajectory`]: the test trajectory; [`sim`]: the plant and the controller on one clock,
//!   with the interference;
//! - [`scenario`], [`report`], [`figures`] and [`html`]: the showcase's runs, figures of merit,
//!   summary, CSV, SVG figures and the self-contained `report.html`; [`sweep`], [`frequency`] and
//!   [`tuning`]: the sweeps, the force loop's frequency response, each law at its own optimum.
//!
//! The binary's `compare` subcommand is the project's main job.
//!
//! ## Where the implementation departs from MODEL.md, and why
//!
//! - The Jacobian rates `J_rho' q'`, `J_omega' q'` come from each leg's second-order kinematics
//!   (`rho'' = (d'.d' + d.a_B)/d_z`) and a central difference of `J_omega` alone, checked
//!   against central differences of the Jacobians.
//! - RK4's third stage shares the second's pose state, Jacobian rates and mass model (`J_rho`,
//!   `M`, `n`): its pose differs from the second's by `h^2 q'' / 4`, tens of nanometres, while
//!   its velocity, and so the friction, is its own. The end of a step (the next one's first
//!   stage) takes the fourth stage's rates, `O(h^2)` away. The unforced frictionless plant
//!   keeps its kinetic energy to 1.1e-10 over 0.25 s (tested). The third stage's sharing alone
//!   moves the figures of merit by at most 1.5e-7 (relative). Halving the step (the loops still
//!   at 2 kHz) moves the clean scenarios' force-error RMS by 3e-5 to 7e-5 and their peaks and
//!   internal-force index by 1e-6 to 1e-5 (the PI's peak by 2.7e-4); with the step's middle
//!   rates for the fourth stage and the step's end, as before, by 6e-6 to 2.3e-4 (and the
//!   energy drifted by 6e-6).
//! - Over one step the motor torque is the mean current's (the reduced current lag integrated
//!   exactly, or the full loop sub-stepped at 10 us with the motor speed held).
//! - The encoders are exact, so the "measured" pose is the forward kinematics of exact slider
//!   positions; the force sensor adds the configured noise.
//! - The fuzzy PI's output gain uses the slope of the paper's surface with the exact centroid,
//!   1.0707 at the origin (the model's 1.094 is MATLAB's 101-sample centroid).
//! - The internal-force index is `|P_N f|` of the thrusts at the nuts, which include the
//!   friction each slider overcomes (20 N Coulomb in the default plant): it is not 0 even when
//!   branch 6 tracks its reference exactly.

#![forbid(unsafe_code)]

pub mod config;
pub mod control;
mod error;
pub mod figures;
pub mod frequency;
pub mod html;
pub mod loop_model;
pub mod model;
pub mod params;
pub mod report;
pub mod scenario;
pub mod sim;
pub mod sweep;
pub mod trajectory;
pub mod tuning;

pub use error::{Error, Result};
