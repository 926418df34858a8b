//! Runs one preset scenario N times, for a profiler (`perf record`, valgrind), and prints ms per
//! run, and the median of the run itself (summary.solver.run_time_ms: without reading the
//! scenario), which tests/e2e/bench.mjs holds the worker's wasm runs against.
//!   cargo run --release --example profile_run -- fs-table-5-1-45kmh-4dof 100 [key=value ...]
use handsim_core::run::run;
use handsim_core::scenario::Scenario;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (Some(name), Some(reps)) = (args.first(), args.get(1).and_then(|n| n.parse().ok())) else {
        eprintln!("usage: profile_run PRESET REPS [key=value ...]");
        std::process::exit(2);
    };
    let reps: usize = reps;
    let Some(text) = handsim_core::presets::get("scenarios", name) else {
        eprintln!("no scenario preset {name}");
        std::process::exit(1);
    };
    let t0 = Instant::now();
    let clock = || t0.elapsed().as_secs_f64() * 1e3;
    let mut core = Vec::with_capacity(reps);
    for _ in 0..reps {
        match Scenario::from_json(text, &args[2..]) {
            Ok(sc) => core.push(run(&sc, &clock).summary.solver.run_time_ms),
            Err(e) => {
                eprintln!("{}", e.0);
                std::process::exit(1);
            }
        }
    }
    core.sort_by(f64::total_cmp);
    println!(
        "{:.3} ms per run, run itself {:.3} ms (median), {:.3} ms (fastest)",
        t0.elapsed().as_secs_f64() * 1e3 / reps as f64,
        core[reps / 2],
        core[0]
    );
}
