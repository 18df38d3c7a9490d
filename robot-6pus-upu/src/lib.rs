//! # robot-6pus-upu
//!
//! The reference application of the workspace: the 5-DOF redundantly actuated 6PUS-UPU parallel
//! robot of Wen et al., modelled as `shared/design/robot-model.md` describes it.
//!
//! - [`config`] / [`params`]: every number, shipped as `config/robot.yaml` (copy and edit);
//! - [`kinematics`]: the UPU constraint as five generalised coordinates, closed-form inverse
//!   kinematics, analytic Jacobians, Newton forward kinematics and the controller's
//!   `PoseTracker`;
//! - [`dynamics`]: `M(q)`, `n(q, q')`, the weighted minimum-norm force distribution; [`linalg5`]:
//!   the Cholesky factorisation of the hot path's 5 x 5 matrices;
//! - [`friction`]: the plant's guide friction; [`elementary`]: inline `tanh` and `sin_cos`;
//! - [`servo`]: PMSM + inverter + current loop, reduced or full;
//! - [`sim`]: the hybrid position/force control loop (branches 1-5 cascade position control,
//!   branch 6 force control by PI, fuzzy PI or feedforward only) on the plant ODE;
//! - [`scenario`] and [`report`]: the showcase's runs, figures of merit, summary, CSV and SVG.
//!
//! The binary's `compare` subcommand is the project's main job.
//!
//! ## Where the implementation departs from robot-model.md, and why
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
pub mod dynamics;
pub mod elementary;
pub mod error;
pub mod friction;
pub mod kinematics;
pub mod linalg5;
pub mod params;
pub mod report;
pub mod scenario;
pub mod servo;
pub mod sim;
pub mod trajectory;

pub use error::{Error, Result};
pub use params::RobotParams;
