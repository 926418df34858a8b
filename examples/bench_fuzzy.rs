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

/// fuzzylite's .fll of the same system (resolution 101 points = 100 divisions... fuzzylite's
/// centroid uses `resolution` midpoints; we give it 101 for the same work per evaluation).
fn to_fll(f: &Fis) -> String {
    let mut s = format!("Engine: {}\n", f.name.replace(' ', "_"));
    let term = |t: &handsim_core::fuzzy::fis::Term, k: usize| {
        let (kind, p) = t.mf.to_matlab();
        let fl = match kind {
            "trimf" => "Triangle",
            "trapmf" => "Trapezoid",
            "gaussmf" => "Gaussian",
            _ => "Triangle",
        };
        let p: Vec<String> = if kind == "gaussmf" {
            vec![p[1].to_string(), p[0].to_string()]
        } else {
            p.iter().map(|v| v.to_string()).collect()
        };
        format!("  term: t{k} {fl} {}\n", p.join(" "))
    };
    for v in &f.inputs {
        s += &format!(
            "InputVariable: {}\n  enabled: true\n  range: {} {}\n",
            v.name, v.range[0], v.range[1]
        );
        for (k, t) in v.terms.iter().enumerate() {
            s += &term(t, k + 1);
        }
    }
    for v in &f.outputs {
        s += &format!("OutputVariable: {}\n  enabled: true\n  range: {} {}\n  aggregation: Maximum\n  defuzzifier: Centroid 101\n  default: nan\n", v.name, v.range[0], v.range[1]);
        for (k, t) in v.terms.iter().enumerate() {
            s += &term(t, k + 1);
        }
    }
    s += "RuleBlock: rules\n  enabled: true\n  conjunction: AlgebraicProduct\n  disjunction: AlgebraicSum\n  implication: AlgebraicProduct\n  activation: General\n";
    for r in &f.rules {
        let ant: Vec<String> = r
            .antecedent
            .iter()
            .enumerate()
            .filter(|(_, &i)| i != 0)
            .map(|(j, &i)| {
                format!(
                    "{} is {}t{}",
                    f.inputs[j].name,
                    if i < 0 { "not " } else { "" },
                    i.abs()
                )
            })
            .collect();
        let con: Vec<String> = r
            .consequent
            .iter()
            .enumerate()
            .filter(|(_, &i)| i > 0)
            .map(|(j, &i)| format!("{} is t{}", f.outputs[j].name, i))
            .collect();
        if ant.is_empty() || con.is_empty() {
            continue;
        }
        s += &format!(
            "  rule: if {} then {}\n",
            ant.join(if r.or { " or " } else { " and " }),
            con.join(" and ")
        );
    }
    s
}

fn main() {
    println!("fuzzy engine benchmark (evaluations per second; higher is better)");
    for name in ["path_2dof", "yaw_control"] {
        let (fis, rows) = load(name);
        let no = fis.outputs.len();
        let fll = to_fll(&fis);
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
            let names: Vec<String> = e.fis().inputs.iter().map(|v| v.name.clone()).collect();
            writeln!(fld, "{}", names.join(" ")).unwrap();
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
