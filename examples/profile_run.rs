//! Runs one preset scenario N times, for a profiler (`perf record`), and prints ms per run.
//!   cargo run --release --example profile_run -- fs-table-5-1-45kmh-4dof 100 [key=value ...]
use handsim_core::report::run_preset;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (Some(name), Some(reps)) = (args.first(), args.get(1).and_then(|n| n.parse().ok())) else {
        eprintln!("usage: profile_run PRESET REPS [key=value ...]");
        std::process::exit(2);
    };
    let reps: usize = reps;
    let t = std::time::Instant::now();
    for _ in 0..reps {
        if let Err(e) = run_preset(name, &args[2..]) {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
    println!(
        "{:.3} ms per run",
        t.elapsed().as_secs_f64() * 1e3 / reps as f64
    );
}
