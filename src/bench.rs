//! The loops the benchmarks time, shared by `examples/bench_runs.rs` (native) and the wasm
//! binding (`bench_rhs_4dof`, timed in the worker by tests/e2e/bench.mjs), so that both print
//! the same measurement.
use crate::models::VehicleModel;
use crate::models::*;
use crate::scenario::Scenario;

/// `n` evaluations of the 4DOF right-hand side of the Formula Student car on its Avon table at
/// states that differ slightly (so that nothing is hoisted out of the loop); returns a checksum
/// the caller prints, so the work cannot be optimised away.
pub fn rhs_4dof(n: usize) -> f64 {
    let text = crate::presets::get("scenarios", "fs-table-5-1-45kmh-4dof").expect("preset");
    let sc = Scenario::from_json(text, &[]).expect("preset is valid");
    let x: State = crate::models::body_vector([10.0, 2.0, 0.3, 12.5, 0.2, 0.3, 0.01, 0.02]);
    let u = Inputs {
        steer_rad: 0.04,
        ..Default::default()
    };
    let mut aux = Aux::default();
    let model = crate::models::roll_4dof::Roll4dof::new(&sc.vehicle);
    let mut s = 0.0;
    for i in 0..n {
        let mut xx = x;
        xx[IV] += i as f64 * 1e-9;
        s += model.derivatives(&xx, &u, Some(&mut aux))[IR];
    }
    s
}
