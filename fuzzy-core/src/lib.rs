//! # fuzzy-core
//!
//! A fuzzy inference engine for control, Mamdani and Takagi-Sugeno: linguistic variables with
//! Gaussian and the usual families of membership functions (MATLAB's and fuzzylite's), rules as
//! text (`if E is NB and EC is NB then U is PB`) or as a two-input rule table like a controller's
//! textbook matrix, t-norms and s-norms, fuzzylite's activation methods, and defuzzification with
//! the centroid above all. Rule bases come from YAML, fuzzylite's `.fll` or MATLAB's and Octave's
//! `.fis` ([`io`]) and go back out the same way. The centroid is computed **exactly** (no grid:
//! closed form on every smooth piece of the aggregated set) or on the grid of a reference tool,
//! reproducing fuzzylite (midpoint rule), Octave (trapezoid rule) and MATLAB (sample sums) to
//! 1e-12, at a cost that does not grow with the grid.
//!
//! Data flows one way: a specification ([`EngineSpec`], read from YAML by [`io::yaml`]) is
//! validated once by [`Engine::new`], and the [`Engine`] is then evaluated with a reusable
//! [`Scratch`], allocating nothing; [`Engine::evaluate_batch`] evaluates many points at once
//! (columns in, columns out, the same numbers bit for bit) and, with `std`,
//! [`Engine::evaluate_batch_parallel`] splits a large batch over threads.
//!
//! ```
//! use fuzzy_core::Engine;
//! let engine = Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1)?;
//! let mut scratch = engine.scratch();
//! let mut u = [0.0];
//! engine.evaluate(&[-6.0, -6.0], &mut u, &mut scratch)?;
//! assert!((u[0] - 5.3222103698428649).abs() < 1e-12);
//! # Ok::<(), fuzzy_core::Error>(())
//! ```
//!
//! Without the default `std` feature the crate is `no_std` + `alloc` (math through `libm`); YAML
//! and file I/O need `std`.

#![cfg_attr(not(feature = "std"), no_std)]
// Without `std` there is no `io` module, which the overview links to.
#![cfg_attr(not(feature = "std"), allow(rustdoc::broken_intra_doc_links))]
#![forbid(unsafe_code)]

extern crate alloc;

mod activation;
mod aggregate;
mod defuzz;
mod engine;
mod error;
mod expression;
mod hedge;
#[cfg(feature = "std")]
pub mod io;
pub mod math;
mod membership;
mod norm;
#[cfg(feature = "plot")]
pub mod plot;
mod rule;
mod spec;
mod surface;

pub use defuzz::{Defuzzifier, Integration, Method};

pub use activation::{Activation, Comparison};
#[cfg(feature = "std")]
pub use engine::available_threads;
pub use engine::{Engine, PieceShape, Scratch, SetPiece};
pub use error::{Error, ParameterError, Result, SyntaxError};
pub use expression::Expression;
pub use hedge::Hedge;
pub use membership::{MembershipFunction, shapes};
pub use norm::{SNorm, TNorm};
pub use rule::{Antecedent, Rule, RuleName, parse_rule};
pub use spec::{
    EngineSpec, Inference, InputSpec, OutOfRange, OutputSpec, RuleBaseSpec, RuleTableSpec,
    Semantics, TermSpec, Variable,
};
pub use surface::{MAX_SURFACE_POINTS, Surface};

/// The crate README's example, compiled and run as a doctest.
#[cfg(all(doctest, feature = "std"))]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctest;
