//! The per-run speed targets of the closed-loop benchmark (FS Table 5.1 path at 45 km/h: 2DOF
//! run <= 2 ms, 4DOF run <= 5 ms), measured on a shared machine.
//!
//! A VM's core can be shared with other work (another guest on the same physical core): a
//! throughput-bound loop then runs up to twice as slow, in phases of seconds to minutes, and a
//! run's time says as much about the neighbours as about the code. So each run here is
//! bracketed by a fixed workload that has nothing to do with the simulation (eight independent
//! multiply-add chains over a small table, like the runs' arithmetic and look-ups), and a run
//! counts as "uncontended" when the workload just before and just after it ran within 10 % of
//! its fastest time in this invocation. The selection is made on the workload, never on the run's
//! own time, so it does not pick the lucky runs.
//!
//! Prints figures; asserts nothing.
//!   cargo run --release --example speed_targets -- [SECONDS]     (default 60)
use handsim_core::run::run;
use handsim_core::scenario::Scenario;
use std::hint::black_box;
use std::time::Instant;

/// The fixed workload: ms it took.
fn workload_ms() -> f64 {
    let table: [f64; 64] = std::array::from_fn(|i| 1.0 + i as f64 * 1e-3);
    let table = black_box(table);
    let t0 = Instant::now();
    let mut a: [f64; 8] = std::array::from_fn(|q| 1.0 + q as f64 * 0.01);
    for i in 0..100_000usize {
        for (q, aq) in a.iter_mut().enumerate() {
            *aq = *aq * 0.999_999_9 + table[(i + q) & 63] * 1e-7;
        }
        a = black_box(a);
    }
    black_box(a);
    t0.elapsed().as_secs_f64() * 1e3
}

fn percentile(v: &[f64], p: f64) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    s[((s.len() - 1) as f64 * p).round() as usize]
}

struct Sample {
    before_ms: f64,
    run_ms: f64,
    after_ms: f64,
}

fn main() {
    let seconds: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(60.0);
    let kinds = [
        ("FS 45 km/h 2DOF", "fs-table-5-1-45kmh-2dof", 2.0),
        ("FS 45 km/h 4DOF", "fs-table-5-1-45kmh-4dof", 5.0),
    ];
    let scenarios: Vec<Scenario> = kinds
        .iter()
        .map(|(_, name, _)| {
            let text = handsim_core::presets::get("scenarios", name).expect("preset");
            Scenario::from_json(text, &[]).expect("preset parses")
        })
        .collect();
    let t0 = Instant::now();
    let clock = || t0.elapsed().as_secs_f64() * 1e3;
    // warm-up
    for sc in &scenarios {
        for _ in 0..5 {
            black_box(run(sc, &clock));
        }
    }
    let mut samples: Vec<Vec<Sample>> = kinds.iter().map(|_| Vec::new()).collect();
    let mut workload = Vec::new();
    let mut last = workload_ms();
    // (one round at least, whatever SECONDS says)
    while samples[0].is_empty() || t0.elapsed().as_secs_f64() < seconds {
        for (k, sc) in scenarios.iter().enumerate() {
            let before_ms = last;
            let run_ms = run(sc, &clock).summary.solver.run_time_ms;
            let after_ms = workload_ms();
            workload.push(after_ms);
            samples[k].push(Sample {
                before_ms,
                run_ms,
                after_ms,
            });
            last = after_ms;
        }
    }
    let fastest = workload.iter().copied().fold(f64::INFINITY, f64::min);
    let limit = 1.1 * fastest;
    println!(
        "fixed workload: fastest {fastest:.3} ms, median {:.3} ms, p90 {:.3} ms ({} times in {seconds:.0} s); uncontended: within 10 % of the fastest ({:.0} % of the times)",
        percentile(&workload, 0.5),
        percentile(&workload, 0.9),
        workload.len(),
        100.0 * workload.iter().filter(|&&w| w <= limit).count() as f64 / workload.len() as f64,
    );
    for ((label, _, target_ms), s) in kinds.iter().zip(&samples) {
        let all: Vec<f64> = s.iter().map(|x| x.run_ms).collect();
        let calm: Vec<f64> = s
            .iter()
            .filter(|x| x.before_ms <= limit && x.after_ms <= limit)
            .map(|x| x.run_ms)
            .collect();
        print!(
            "{label}: all {} runs: median {:.3} ms, fastest {:.3} ms",
            all.len(),
            percentile(&all, 0.5),
            percentile(&all, 0.0)
        );
        if calm.is_empty() {
            println!("; no uncontended run (target {target_ms} ms)");
        } else {
            let med = percentile(&calm, 0.5);
            println!(
                "; {} uncontended runs: median {med:.3} ms, p90 {:.3} ms (target {target_ms} ms: {})",
                calm.len(),
                percentile(&calm, 0.9),
                if med <= *target_ms { "met" } else { "not met" }
            );
        }
    }
}
