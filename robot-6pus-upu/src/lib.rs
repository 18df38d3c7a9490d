//! # robot-6pus-upu
//!
//! The reference application: kinematics, dynamics, minimum-norm force distribution, PMSM servo
//! models and the hybrid position/force control of the 6PUS-UPU parallel robot.
//!
//! Not yet implemented: this crate is a workspace member with only its documentation until the
//! issue "robot-6pus-upu" is done. It contains no functions yet.

#![forbid(unsafe_code)]
