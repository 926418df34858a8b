//! Fuzzy engine benchmark: evaluations per second for D1 and D2 on the golden inputs, native,
//! side by side with fuzzylite 6.0 (C++, Debian package `fuzzylite`) on the same inputs and
//! resolution in the same run when its binary is installed. Prints figures; asserts nothing.
//!   cargo run --release --example bench_fuzzy
use handsim_core::fuzzy::{Engine, Fis};
use std::io::Write;
use std::process::Command;
use std::time::Instant;

fn load(name: &str) -> (Fis, Vec<Vec<f64>>) {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/fis/");
    let fis = Fis::parse(&std::fs::read_to_string(format!("{dir}{name}.fis")).unwrap()).unwrap();
    let n = fis.inputs.len();
    let rows = std::fs::read_to_string(format!("{dir}{name}.csv"))
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').take(n).map(|v| v.parse().unwrap()).collect())
        .collect();
    (fis, rows)
}

/// fuzzylite's .fll of the same system: the one tests/golden/make_fuzzylite_goldens.py wrote
/// for the second golden witness (its 101-midpoint centroid samples MATLAB's 101 points, so both
/// engines do the same work per evaluation), and its input names.
fn golden_fll(name: &str) -> (String, Vec<String>) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/fuzzylite/");
    let fll = std::fs::read_to_string(format!("{path}{name}.fll")).unwrap();
    let inputs = fll
        .lines()
        .filter_map(|l| l.strip_prefix("InputVariable: "))
        .map(|n| n.trim().to_string())
        .collect();
    (fll, inputs)
}

fn main() {
    println!("fuzzy engine benchmark (evaluations per second; higher is better)");
    for name in ["path_2dof", "yaw_control"] {
        let (fis, rows) = load(name);
        let no = fis.outputs.len();
        let (fll, fll_inputs) = golden_fll(name);
        let mut e = Engine::new(fis, 101).unwrap();
        let mut y = vec![0.0; no];
        let reps = if name == "path_2dof" { 40 } else { 20 };
        let mut sink = 0.0;
        // median of 7 batches: this VM's run-to-run noise is large, the median is stable
        let mut batches: Vec<f64> = (0..7)
            .map(|_| {
                let t = Instant::now();
                for _ in 0..reps {
                    for r in &rows {
                        e.eval(r, &mut y);
                        sink += y[0];
                    }
                }
                t.elapsed().as_secs_f64() * 1e6 / (reps * rows.len()) as f64
            })
            .collect();
        batches.sort_by(f64::total_cmp);
        let ours_us = batches[3];
        print!(
            "{name}: {} rules, {} cases x {reps} x 7 batches: ours {:.3} us/eval (median; {:.2e} eval/s)",
            e.fis().rules.len(),
            rows.len(),
            ours_us,
            1e6 / ours_us
        );
        let _ = sink;
        // fuzzylite, if installed: `fuzzylite benchmark ENGINE.fll INPUTS.fld RUNS`
        if Command::new("fuzzylite").arg("--help").output().is_ok() {
            let dir = std::env::temp_dir().join(format!("handsim-bench-{name}"));
            std::fs::create_dir_all(&dir).unwrap();
            std::fs::write(dir.join("engine.fll"), &fll).unwrap();
            let mut fld = std::fs::File::create(dir.join("inputs.fld")).unwrap();
            writeln!(fld, "{}", fll_inputs.join(" ")).unwrap();
            for r in &rows {
                writeln!(
                    fld,
                    "{}",
                    r.iter()
                        .map(|v| v.to_string())
                        .collect::<Vec<_>>()
                        .join(" ")
                )
                .unwrap();
            }
            let runs = 3;
            let out = Command::new("fuzzylite")
                .args(["benchmark", "engine.fll", "inputs.fld", &runs.to_string()])
                .current_dir(&dir)
                .output();
            match out {
                Ok(o) if o.status.success() => {
                    let text = String::from_utf8_lossy(&o.stdout).to_string()
                        + &String::from_utf8_lossy(&o.stderr);
                    // fuzzylite prints a table with the mean time in nanoseconds per run of all cases
                    // a header row and a values row, tab-separated, ending in
                    // sum(t) mean(t) sd(t) t1..tRUNS (nanoseconds for all cases of one run)
                    let lines: Vec<&str> = text.lines().filter(|l| l.contains('\t')).collect();
                    let mean_ns = lines
                        .iter()
                        .position(|l| l.contains("mean(t)"))
                        .and_then(|h| {
                            let vals: Vec<&str> = lines.get(h + 1)?.split('\t').collect();
                            vals.len()
                                .checked_sub(runs + 2)
                                .and_then(|i| vals[i].trim().parse::<f64>().ok())
                        });
                    match mean_ns {
                        Some(ns) => {
                            let fl_us = ns / 1e3 / rows.len() as f64;
                            println!(
                                "; fuzzylite {fl_us:.3} us/eval; ours is {:.1}x faster",
                                fl_us / ours_us
                            );
                        }
                        None => println!("; fuzzylite output not understood:\n{text}"),
                    }
                }
                Ok(o) => println!(
                    "; fuzzylite failed: {}",
                    String::from_utf8_lossy(&o.stderr)
                        .lines()
                        .last()
                        .unwrap_or("")
                ),
                Err(e) => println!("; fuzzylite not runnable: {e}"),
            }
        } else {
            println!("; fuzzylite not installed (apt-get install fuzzylite)");
        }
    }
}
