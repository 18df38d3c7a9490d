//! # fuzzy-pi
//!
//! The controller crate of the seed paper (Wen et al., sections 3.3 and 3.4):
//!
//! - [`FuzzyPi`]: the fuzzy PI controller over any two-input `fuzzy-core` engine, in the
//!   incremental form of the paper's eqs. 22-23 or a positional PI form, with scaling factors,
//!   an explicit error sign convention, an optional `ec` filter, output limits and anti-windup,
//!   reset and bumpless start;
//! - [`Pi`] and [`Pid`] baselines (parallel form, derivative on measurement with a filter,
//!   conditional integration) and [`ZieglerNichols`] tuning;
//! - [`linearize`]: local gains and sector bounds of a fuzzy surface;
//! - [`StateSpace`], [`lyapunov`] (continuous and discrete Lyapunov equations), [`stability`]
//!   (the paper's eq. 30, the PI loop the controller really forms, in continuous time or
//!   sampled with a zero-order hold, stable-gain regions), and [`analysis`], which puts them
//!   together for a controller and a plant.
//!
//! ```
//! use fuzzy_pi::{Controller, FuzzyPi, FuzzyPiConfig};
//! let engine = fuzzy_core::Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1)?;
//! let mut c = FuzzyPi::new(engine, FuzzyPiConfig::paper_table3(1e-3))?;
//! let u = c.update(1.0, 0.0)?; // e = y - r = -1: the table pushes u up
//! assert!((u - 0.208_745_364_678_801_9).abs() < 1e-12);
//! # Ok::<(), fuzzy_pi::Error>(())
//! ```

#![forbid(unsafe_code)]

// The controllers and their parts, each reached at the root.
mod controller;
mod error;
mod fuzzy_pi;
mod pid;
mod state_space;

// The analyses, each a module of functions (`stability::analyse`, `lyapunov::continuous`, ...).
pub mod analysis;
pub mod linearize;
pub mod lyapunov;
pub mod stability;

pub use controller::{Controller, Limits};

/// The paper's fuzzy PI (Table 3's scaling factors over the Table 1 rule base, 1 ms) as a
/// controller file, as this crate ships it in `controllers/paper_fuzzy_pi.yaml`: it documents
/// the controller file's fields in its comments. Read it with [`FuzzyPi::from_yaml_str`].
pub const PAPER_CONTROLLER: &str = include_str!("../controllers/paper_fuzzy_pi.yaml");
pub use error::{Error, Result};
pub use fuzzy_pi::{ErrorSign, Form, FuzzyPi, FuzzyPiConfig, Rate};
pub use pid::{DerivativeOf, Pi, Pid, PidGains, ZieglerNichols};
pub use state_space::{PlantFile, StateSpace, Vector};

/// The crate README's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctest;
