//! HandSim Web core: vehicle-handling simulation with a fuzzy-logic driver.
//!
//! Conventions: SI units inside (m, s, kg, N, rad); degrees and km/h only at the edges (scenario
//! keys and output channels carry their unit in the name). ISO body axes: x forward, y left,
//! z up; yaw and roll positive by the right-hand rule (yaw to the left, roll right side down).
//! Slip angles as in the thesis's 2DOF code: alpha_f = delta - (V + a r)/U,
//! alpha_r = -(V - b r)/U; a positive slip gives a positive (leftward) force.
//!
//! Data flows one way: scenario (parse, validate, resolve presets) -> run (model + driver +
//! solver) -> results (columns, summary). `fuzzy` is a general engine that knows nothing about
//! vehicles; `model` is a pure right-hand side. The wasm binding (`wasm`, wasm32 only) is a thin
//! layer over `run`.
// `!(x > 0.0)` is deliberate throughout: a NaN must fail a validation check, which
// `x <= 0.0` would let through.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
#[doc(hidden)] // the loop the native and wasm benchmarks time
pub mod bench;
pub mod channels;
pub mod compare;
pub mod driver;
pub mod fuzzy;
pub mod handling;
pub mod math;
pub mod models;
pub mod presets;
pub mod results;
pub mod run;
pub mod scenario;
pub mod solver;
pub mod sweep;
pub mod tune;
pub mod tyre;
pub mod vehicle;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

/// Runs scenario JSON text (with `--set` assignments) to columns and summary.
pub fn run_json(
    text: &str,
    sets: &[String],
    clock_ms: &dyn Fn() -> f64,
) -> Result<run::RunOutput, scenario::ScenarioError> {
    run_json_keeping(text, sets, clock_ms, run::Keep::Channels)
}

/// `run_json` keeping what `keep` says (`Keep::Summary`: the summary alone, for sweeps).
pub fn run_json_keeping(
    text: &str,
    sets: &[String],
    clock_ms: &dyn Fn() -> f64,
    keep: run::Keep,
) -> Result<run::RunOutput, scenario::ScenarioError> {
    let sc = scenario::Scenario::from_json(text, sets)?;
    Ok(run::run_keeping(&sc, clock_ms, keep))
}
