//! The plant side: what exists physically, and the numerics it is computed with.
//!
//! - [`kinematics`]: the UPU constraint as five generalised coordinates, closed-form inverse
//!   kinematics, analytic Jacobians, Newton forward kinematics;
//! - [`dynamics`]: `M(q)`, `n(q, q')`, the weighted minimum-norm force distribution;
//! - [`friction`]: the sliders' guide friction; [`servo`]: PMSM + inverter + current loop;
//! - [`plant`]: the mechanism and its six servos as one ODE, integrated by RK4;
//! - [`linalg5`] (the 5 x 5 Cholesky factorisation of the hot path) and [`elementary`] (inline
//!   `tanh` and `sin_cos`).

pub mod dynamics;
pub mod elementary;
pub mod friction;
pub mod kinematics;
pub mod linalg5;
pub mod plant;
pub mod servo;
