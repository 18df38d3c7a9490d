//! # fuzzy-pi
//!
//! The controller crate of the seed paper (sections 3.3 and 3.4): the fuzzy PI controller over a
//! two-input `fuzzy-core` engine, conventional PI/PID baselines, linearisation of a fuzzy surface
//! and the linearised Lyapunov stability analysis of the closed loop.
//!
//! Not yet implemented: this crate is a workspace member with only its documentation until the
//! issue "fuzzy-pi" is done. It contains no functions yet.

#![forbid(unsafe_code)]
