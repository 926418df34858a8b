//! A general type-1 fuzzy inference engine (Mamdani, Sugeno) with MATLAB `.fis` I/O and
//! `evalfis` semantics. It knows nothing about vehicles: the driver module adapts it.
mod aggregation;
pub mod defuzz;
pub mod description;
pub mod engine;
pub mod fcl;
pub mod fis;
pub mod fll;
mod fuzzify;
pub mod norms;
mod rules;
pub mod terms;

pub use engine::{Engine, EvalStatus};
pub use fis::{Fis, FisProblem};
