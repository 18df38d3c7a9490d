//! # robot-6pus-upu
//!
//! The reference application of the workspace: the 5-DOF redundantly actuated 6PUS-UPU parallel
//! robot of Wen et al., modelled as `shared/design/robot-model.md` describes it.
//!
//! - [`config`] / [`params`]: every number, shipped as `config/robot.yaml` (copy and edit);
//! - [`kinematics`]: the UPU constraint as five generalised coordinates, closed-form inverse
//!   kinematics, analytic Jacobians, Newton forward kinematics;
//! - [`dynamics`]: `M(q)`, `n(q, q')`, the weighted minimum-norm force distribution;
//! - [`servo`]: PMSM + inverter + current loop, reduced or full;
//! - [`sim`]: the hybrid position/force control loop (branches 1-5 cascade position control,
//!   branch 6 force control by PI, fuzzy PI or feedforward only) on the plant ODE;
//! - [`scenario`] and [`report`]: the showcase's runs, figures of merit, summary, CSV and SVG.
//!
//! The binary's `compare` subcommand is the project's main job.

#![forbid(unsafe_code)]

pub mod config;
pub mod dynamics;
pub mod error;
pub mod kinematics;
pub mod params;
pub mod report;
pub mod scenario;
pub mod servo;
pub mod sim;
pub mod trajectory;

pub use error::{Error, Result};
pub use params::RobotParams;
