//! A general type-1 fuzzy inference engine (Mamdani, Sugeno) with MATLAB `.fis` I/O and
//! `evalfis` semantics. It knows nothing about vehicles: the driver module adapts it.
pub mod engine;
pub mod fis;
pub mod membership;

pub use engine::{Engine, EvalStatus};
pub use fis::{Fis, FisProblem};
