//! # robot-6pus-upu
//!
//! The reference application of the workspace: the 5-DOF redundantly actuated 6PUS-UPU parallel
//! robot of Wen et al., modelled as `shared/design/robot-model.md` describes it.
//!
//! Implemented so far: the parameters ([`params`], shipped as `config/robot.yaml`), the
//! kinematics ([`kinematics`]: UPU constraint as five generalised coordinates, closed-form
//! inverse kinematics, analytic Jacobians, Newton forward kinematics) and the rigid-body dynamics
//! with the minimum-norm force distribution ([`dynamics`]). Not yet: the PMSM servo models, the
//! hybrid position/force control, scenarios, metrics, plots and the `compare` showcase.

#![forbid(unsafe_code)]

pub mod dynamics;
pub mod error;
pub mod kinematics;
pub mod params;

pub use error::{Error, Result};
pub use params::RobotParams;
