#![allow(clippy::neg_cmp_op_on_partial_ord)] // NaN-safe checks: `!(x > 0.0)` rejects NaN
//! `handsim`: the command-line front end over the same core the browser runs.
//!
//! Arguments are parsed by hand: the grammar is five subcommands with a few repeated flags,
//! and a hand parser keeps the error messages in the contract's form ("--vary expects
//! KEY=START:STOP:STEP, got ...") and the binary free of a large dependency.

mod driver_report;
mod model_report;
mod report;
mod test_report;

use handsim_core::fuzzy::{fis::problems_to_string, Engine, Fis};
use handsim_core::results::format_float;
use handsim_core::run::{run_keeping, Keep};
use handsim_core::scenario::ScenarioError;
use std::io::{Read, Write};
use std::process::ExitCode;
use std::time::Instant;

const USAGE: &str = "usage:
  handsim run SCENARIO.json [--set KEY=VALUE]... [--out RUN.csv] [--summary]
  handsim sweep SCENARIO.json --vary KEY=START:STOP:STEP [--set KEY=VALUE]... [--jobs N]
  handsim test NAME SCENARIO.json [--set KEY=VALUE]... [--param KEY=VALUE]... [--out DIR]
                                                  (NAME: iso4138-constant-radius, iso7401-step,
                                                  iso7401-frequency, iso3888-1, iso3888-2, sine-with-dwell)
  handsim tune SCENARIO.json [SCENARIO.json...] --out TUNED.fis [--fis START] [--budget N]
              [--seed S] [--method de|cmaes] [--population N]
              [--miss-penalty S_PER_M] [--weights] [--no-mfs] [--output-scale]
              [--set KEY=VALUE]...
                                                  (tunes the Fuzzy Pilot's system on the scenarios)
  handsim compare SCENARIO.json [--drivers KIND,KIND,...] [--set KEY=VALUE]...
                                                  (default: every driver.kind)
  handsim fis eval SYSTEM.fis [--points N]        (CSV on stdin: header = input names)
  handsim fis check SYSTEM.fis
  handsim fis surface SYSTEM.fis --x IN1 --y IN2 [--fix IN=VALUE]... [--grid N] [--points N]
  handsim fis convert SYSTEM --to fis|fll|fcl [--out FILE]   (SYSTEM: .fis, fuzzylite .fll or IEC 61131-7 .fcl)
  handsim presets                                 (lists the presets by kind)
  handsim schema                                  (the scenario format as JSON)
  handsim channels                                (the output channels as JSON)
  handsim docs [OUT.md]                           (regenerates docs/scenario.md)
  handsim report [OUT.md]                         (regenerates docs/reproduction.md)
  handsim report drivers [OUT.md]                 (regenerates docs/driver-comparison.md)
  handsim report tests [OUT.md]                   (regenerates docs/tests.md)
  handsim report models [OUT.md]                  (regenerates docs/models.md)
A preset name (e.g. fs-table-5-1-45kmh-2dof) may stand for SCENARIO.json.";

struct Fail(String);
impl From<ScenarioError> for Fail {
    fn from(e: ScenarioError) -> Self {
        Fail(e.0)
    }
}
/// Writes a generated document `md` to `path` (or `default`) and says so.
fn write_doc(md: String, path: Option<&String>, default: &str) -> Result<(), Fail> {
    let path = path.map_or(default, String::as_str);
    std::fs::write(path, md).map_err(|e| Fail(format!("cannot write {path}: {e}")))?;
    println!("wrote {path}");
    Ok(())
}

impl From<String> for Fail {
    fn from(e: String) -> Self {
        Fail(e)
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match dispatch(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Fail(m)) => {
            eprintln!("handsim: {m}");
            ExitCode::from(1)
        }
    }
}

fn dispatch(args: &[String]) -> Result<(), Fail> {
    match args.first().map(String::as_str) {
        Some("run") => cmd_run(&args[1..]),
        Some("sweep") => cmd_sweep(&args[1..]),
        Some("compare") => cmd_compare(&args[1..]),
        Some("test") => cmd_test(&args[1..]),
        Some("tune") => cmd_tune(&args[1..]),
        Some("fis") => match args.get(1).map(String::as_str) {
            Some("eval") => cmd_fis_eval(&args[2..]),
            Some("check") => cmd_fis_check(&args[2..]),
            Some("surface") => cmd_fis_surface(&args[2..]),
            Some("convert") => cmd_fis_convert(&args[2..]),
            _ => Err(Fail(format!(
                "fis needs eval, check, surface or convert\n{USAGE}"
            ))),
        },
        Some("report") => match args.get(1).map(String::as_str) {
            Some("tests") => {
                write_doc(test_report::tests_markdown()?, args.get(2), "docs/tests.md")
            }
            Some("models") => write_doc(
                model_report::models_markdown()?,
                args.get(2),
                "docs/models.md",
            ),
            Some("drivers") => write_doc(
                driver_report::drivers_markdown()?,
                args.get(2),
                "docs/driver-comparison.md",
            ),
            _ => write_doc(
                report::reproduction_markdown()?,
                args.get(1),
                "docs/reproduction.md",
            ),
        },
        Some("schema") => {
            println!("{}", handsim_core::scenario::schema::schema().to_json());
            Ok(())
        }
        Some("docs") => write_doc(
            handsim_core::scenario::doc::scenario_markdown(),
            args.get(1),
            "docs/scenario.md",
        ),
        Some("channels") => {
            println!("{}", handsim_core::channels::to_json());
            Ok(())
        }
        Some("presets") => {
            for kind in ["scenarios", "vehicles", "tyres", "fis"] {
                println!("{kind}: {}", handsim_core::presets::names(kind).join(", "));
            }
            Ok(())
        }
        Some("-h") | Some("--help") | Some("help") => {
            println!("{USAGE}");
            Ok(())
        }
        _ => Err(Fail(format!("unknown or missing command\n{USAGE}"))),
    }
}

/// Splits `args` into positionals and (flag, value) pairs; `switches` take no value.
type Flags = Vec<(String, String)>;

fn parse_flags(
    args: &[String],
    with_value: &[&str],
    switches: &[&str],
) -> Result<(Vec<String>, Flags), Fail> {
    let mut pos = Vec::new();
    let mut flags = Vec::new();
    let mut i = 0;
    while i < args.len() {
        let a = &args[i];
        if with_value.contains(&a.as_str()) {
            let v = args
                .get(i + 1)
                .ok_or_else(|| Fail(format!("{a} needs a value")))?;
            flags.push((a.clone(), v.clone()));
            i += 2;
        } else if switches.contains(&a.as_str()) {
            flags.push((a.clone(), String::new()));
            i += 1;
        } else if a.starts_with("--") {
            return Err(Fail(format!("unknown option {a}\n{USAGE}")));
        } else {
            pos.push(a.clone());
            i += 1;
        }
    }
    Ok((pos, flags))
}

fn read_text(path: &str, kind: &str) -> Result<String, Fail> {
    match std::fs::read_to_string(path) {
        Ok(t) => Ok(t),
        Err(e) => handsim_core::presets::get(
            kind,
            path.trim_end_matches(".json").trim_end_matches(".fis"),
        )
        .map(str::to_string)
        .ok_or_else(|| Fail(format!("cannot read {path}: {e}"))),
    }
}

/// The `--set KEY=VALUE` assignments among the flags, in order.
fn set_flags(flags: &[(String, String)]) -> Vec<String> {
    flags
        .iter()
        .filter(|f| f.0 == "--set")
        .map(|f| f.1.clone())
        .collect()
}

fn clock() -> impl Fn() -> f64 {
    let t0 = Instant::now();
    move || t0.elapsed().as_secs_f64() * 1e3
}

fn cmd_run(args: &[String]) -> Result<(), Fail> {
    let (pos, flags) = parse_flags(args, &["--set", "--out"], &["--summary"])?;
    let [path] = pos.as_slice() else {
        return Err(Fail(format!(
            "run needs exactly one SCENARIO.json\n{USAGE}"
        )));
    };
    let text = read_text(path, "scenarios")?;
    let sets = set_flags(&flags);
    let out = handsim_core::run_json(&text, &sets, &clock())?;
    if let Some((_, p)) = flags.iter().find(|f| f.0 == "--out") {
        std::fs::write(p, out.columns.to_csv())
            .map_err(|e| Fail(format!("cannot write {p}: {e}")))?;
    }
    let json = serde_json::to_string(&out.summary).map_err(|e| Fail(e.to_string()))?;
    if flags.iter().any(|f| f.0 == "--summary") {
        println!("{json}");
    } else {
        let s = &out.summary;
        println!(
            "{}: {} s, {:.2} m driven, end: {}{}",
            if s.name.is_empty() { path } else { &s.name },
            s.time_s,
            s.distance_m,
            s.end_reason,
            if s.targets_total > 0 {
                format!(", targets {}/{}", s.targets_reached, s.targets_total)
            } else {
                String::new()
            }
        );
        for w in &s.warnings {
            println!("warning: {w}");
        }
    }
    Ok(())
}

/// `handsim test`: a standard handling test on the scenario's vehicle and model; one JSON
/// object on stdout, and with `--out` every run's channels as CSV in DIR.
fn cmd_test(args: &[String]) -> Result<(), Fail> {
    let (pos, flags) = parse_flags(args, &["--set", "--param", "--out"], &[])?;
    let [name, path] = pos.as_slice() else {
        return Err(Fail(format!(
            "test needs a test NAME and one SCENARIO.json\n{USAGE}"
        )));
    };
    let text = read_text(path, "scenarios")?;
    let sets = set_flags(&flags);
    let params = flags
        .iter()
        .filter(|f| f.0 == "--param")
        .map(|(_, kv)| {
            let bad = || Fail(format!("--param expects KEY=NUMBER, got '{kv}'"));
            let (k, v) = kv.split_once('=').ok_or_else(bad)?;
            let v: f64 = v.trim().parse().map_err(|_| bad())?;
            Ok((k.trim().to_string(), v))
        })
        .collect::<Result<Vec<_>, Fail>>()?;
    let outcome = handsim_core::handling::run_test(name, &text, &sets, &params)?;
    if let Some((_, dir)) = flags.iter().rfind(|f| f.0 == "--out") {
        std::fs::create_dir_all(dir).map_err(|e| Fail(format!("cannot create {dir}: {e}")))?;
        for (i, (label, run)) in outcome.runs.iter().enumerate() {
            let file: String = label
                .chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() || c == '.' || c == '-' {
                        c
                    } else {
                        '_'
                    }
                })
                .collect();
            let p = std::path::Path::new(dir).join(format!("{:02}-{file}.csv", i + 1));
            std::fs::write(&p, run.columns.to_csv())
                .map_err(|e| Fail(format!("cannot write {}: {e}", p.display())))?;
        }
    }
    println!("{}", outcome.to_json());
    Ok(())
}

/// `handsim tune`: a derivative-free search (`--method de|cmaes`) over the Fuzzy Pilot's system
/// on the scenarios' closed-loop cost; writes the best system and prints `{cost_start, cost_best, evaluations,
/// seed}`. The population of each generation runs on all cores.
fn cmd_tune(args: &[String]) -> Result<(), Fail> {
    use handsim_core::tune::{check_scenarios, drive_cost, search, Encoding, Method, TuneOptions};
    let (pos, flags) = parse_flags(
        args,
        &[
            "--set",
            "--out",
            "--fis",
            "--budget",
            "--seed",
            "--method",
            "--population",
            "--miss-penalty",
        ],
        &["--weights", "--no-mfs", "--output-scale"],
    )?;
    if pos.is_empty() {
        return Err(Fail(format!(
            "tune needs at least one SCENARIO.json\n{USAGE}"
        )));
    }
    let out = flags
        .iter()
        .rfind(|f| f.0 == "--out")
        .map(|f| f.1.clone())
        .ok_or_else(|| Fail("tune needs --out TUNED.fis".into()))?;
    let sets = set_flags(&flags);
    let mut scenarios = Vec::new();
    for p in &pos {
        let mut these = sets.clone();
        if let Some((_, start)) = flags.iter().rfind(|f| f.0 == "--fis") {
            let text = read_text(start, "fis")?;
            these.push(format!("driver.fis={}", serde_json::Value::from(text)));
        }
        let text = read_text(p, "scenarios")?;
        scenarios.push(
            handsim_core::scenario::Scenario::from_json(&text, &these)
                .map_err(|e| Fail(format!("{p}: {}", e.0)))?,
        );
    }
    check_scenarios(&scenarios, &pos)?;
    let start = match scenarios[0].driver.as_ref().map(|d| &d.kind) {
        Some(handsim_core::scenario::DriverKind::FuzzyPilot(f)) => (*f.fis).clone(),
        _ => unreachable!("checked"),
    };
    let budget = whole_flag(&flags, "--budget", 1, 10_000_000, 600)?;
    let seed = whole_flag(&flags, "--seed", 0, usize::MAX, 1)? as u64;
    let miss_penalty = match flags.iter().rfind(|f| f.0 == "--miss-penalty") {
        None => handsim_core::tune::MISS_PENALTY_S_PER_M,
        Some((_, v)) => v
            .parse::<f64>()
            .ok()
            .filter(|p| *p >= 0.0 && p.is_finite())
            .ok_or_else(|| {
                Fail(format!(
                    "--miss-penalty must be a number of seconds per metre >= 0, got '{v}'"
                ))
            })?,
    };
    let population = whole_flag(&flags, "--population", 4, 100_000, 0)?;
    let method = match flags.iter().rfind(|f| f.0 == "--method") {
        None => Method::default(),
        Some((_, m)) => Method::from_name(m).ok_or_else(|| {
            let names: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
            Fail(format!(
                "--method expects one of {}, got '{m}'",
                names.join(", ")
            ))
        })?,
    };
    let opts = TuneOptions {
        budget,
        seed,
        membership_functions: !flags.iter().any(|f| f.0 == "--no-mfs"),
        rule_weights: flags.iter().any(|f| f.0 == "--weights"),
        output_scale: flags.iter().any(|f| f.0 == "--output-scale"),
        population,
        method,
    };
    let enc = Encoding::new(&start, &opts);
    if enc.dim() == 0 {
        return Err(Fail(
            "nothing to tune: --no-mfs without --weights or --output-scale".into(),
        ));
    }
    let cores = std::thread::available_parallelism().map_or(1, |j| j.get());
    let costs = |pts: &[Vec<f64>]| -> Vec<f64> {
        let chunk = pts.len().div_ceil(cores).max(1);
        std::thread::scope(|s| {
            let handles: Vec<_> = pts
                .chunks(chunk)
                .map(|c| {
                    let (enc, scenarios) = (&enc, &scenarios);
                    s.spawn(move || {
                        c.iter()
                            .map(|x| drive_cost(&enc.decode(x), scenarios, miss_penalty))
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            handles
                .into_iter()
                .flat_map(|h| h.join().expect("a cost thread"))
                .collect()
        })
    };
    let t0 = Instant::now();
    let mut progress = |evals: usize, best: f64| {
        eprintln!("handsim tune: {evals} evaluations, best cost {best:.3}")
    };
    let tuned = search(
        &enc.start(),
        &enc.lower,
        &enc.upper,
        &enc.spread,
        &opts,
        &costs,
        &mut progress,
    );
    let mut fis = enc.decode(&tuned.best);
    fis.name = format!("{}-tuned", start.name);
    std::fs::write(&out, fis.to_fis_string())
        .map_err(|e| Fail(format!("cannot write {out}: {e}")))?;
    println!(
        "{}",
        serde_json::json!({
            "cost_start": tuned.cost_start,
            "cost_best": tuned.cost_best,
            "evaluations": tuned.evaluations,
            "seed": seed,
            "miss_penalty_s_per_m": miss_penalty,
            "method": method.name(),
            "seconds": t0.elapsed().as_secs_f64(),
            "parameters": enc.dim(),
        })
    );
    Ok(())
}

/// `handsim compare`: the scenario with each driver, one CSV row of summary keys per driver.
fn cmd_compare(args: &[String]) -> Result<(), Fail> {
    let (pos, flags) = parse_flags(args, &["--set", "--drivers"], &[])?;
    let [path] = pos.as_slice() else {
        return Err(Fail(format!(
            "compare needs exactly one SCENARIO.json\n{USAGE}"
        )));
    };
    let text = read_text(path, "scenarios")?;
    let known: Vec<&str> = handsim_core::driver::KINDS.iter().map(|k| k.0).collect();
    let kinds: Vec<String> = match flags.iter().rfind(|f| f.0 == "--drivers") {
        Some((_, list)) => list.split(',').map(|k| k.trim().to_string()).collect(),
        None => known.iter().map(|k| k.to_string()).collect(),
    };
    let unknown: Vec<&String> = kinds
        .iter()
        .filter(|k| !known.contains(&k.as_str()))
        .collect();
    if !unknown.is_empty() || kinds.is_empty() {
        return Err(Fail(format!(
            "--drivers expects a comma-separated list of {}, got '{}'",
            known.join(", "),
            kinds.join(",")
        )));
    }
    let sets = set_flags(&flags);
    // every scenario is checked before the first run
    let scenarios = kinds
        .iter()
        .map(|k| handsim_core::compare::scenario_for(&text, &sets, k))
        .collect::<Result<Vec<_>, _>>()?;
    let clk = clock();
    let outs: Vec<_> = scenarios
        .iter()
        .map(|sc| run_keeping(sc, &clk, Keep::Summary))
        .collect();
    let rows: Vec<(&str, &handsim_core::results::Summary)> = kinds
        .iter()
        .zip(&outs)
        .map(|(k, o)| (k.as_str(), &o.summary))
        .collect();
    print!("{}", handsim_core::compare::csv(&rows));
    Ok(())
}

fn cmd_sweep(args: &[String]) -> Result<(), Fail> {
    let (pos, flags) = parse_flags(args, &["--set", "--vary", "--jobs"], &[])?;
    let [path] = pos.as_slice() else {
        return Err(Fail(format!(
            "sweep needs exactly one SCENARIO.json\n{USAGE}"
        )));
    };
    let text = read_text(path, "scenarios")?;
    let vary = flags
        .iter()
        .find(|f| f.0 == "--vary")
        .map(|f| f.1.clone())
        .ok_or_else(|| Fail("sweep needs --vary KEY=START:STOP:STEP".into()))?;
    let bad = || {
        Fail(format!(
            "--vary expects KEY=START:STOP:STEP with STEP > 0, got '{vary}'"
        ))
    };
    let (key, range) = vary.split_once('=').ok_or_else(bad)?;
    let r: Vec<f64> = range
        .split(':')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| bad())?;
    let [start, stop, stepv] = r.as_slice() else {
        return Err(bad());
    };
    if !(*stepv > 0.0) || !start.is_finite() || !stop.is_finite() || stop < start {
        return Err(bad());
    }
    let n = ((stop - start) / stepv + 1e-9).floor() as usize + 1;
    if n > 100_000 {
        return Err(Fail(format!("--vary gives {n} runs; at most 100000")));
    }
    let sets = set_flags(&flags);
    // The runs are independent: spread over the machine's cores (--jobs), every thread taking
    // every k-th value (the slow low speeds of a speed sweep are spread too); rows are printed
    // in order as soon as each is ready, and the first failing run stops the sweep
    let cores = std::thread::available_parallelism().map_or(1, |j| j.get());
    let jobs = whole_flag(&flags, "--jobs", 1, 256, cores)?.min(n);
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "{key},completed,targets_reached,targets_total,time_s,distance_m,lost_control,miss_max_m,miss_mean_m,max_lat_acc_mps2,max_roll_deg,max_sideslip_deg,yaw_rate_ss_degps,lat_acc_ss_mps2,yaw_gain_ss_per_s,understeer_gradient_deg_per_g,end_reason"
    )
    .ok();
    let (tx, rx) = std::sync::mpsc::channel::<(usize, Result<String, Fail>)>();
    let stop = std::sync::atomic::AtomicBool::new(false);
    std::thread::scope(|scope| -> Result<(), Fail> {
        for w in 0..jobs {
            let (tx, text, sets, stop) = (tx.clone(), &text, &sets, &stop);
            scope.spawn(move || {
                let clk = clock();
                for i in (w..n).step_by(jobs) {
                    if stop.load(std::sync::atomic::Ordering::Relaxed) {
                        break;
                    }
                    let value = start + i as f64 * stepv;
                    let row = handsim_core::sweep::point(text, sets, key, value)
                        .map(|sc| sweep_row(value, &run_keeping(&sc, &clk, Keep::Summary)))
                        .map_err(Fail::from);
                    if tx.send((i, row)).is_err() {
                        break;
                    }
                }
            });
        }
        drop(tx);
        let mut pending = std::collections::BTreeMap::new();
        let mut next = 0;
        for (i, row) in rx {
            pending.insert(i, row);
            while let Some(row) = pending.remove(&next) {
                match row {
                    Ok(line) => {
                        writeln!(out, "{line}").ok();
                    }
                    Err(e) => {
                        stop.store(true, std::sync::atomic::Ordering::Relaxed);
                        return Err(e);
                    }
                }
                next += 1;
            }
        }
        Ok(())
    })
}

/// One CSV row of `handsim sweep` (the columns of its header) for the run at `value`.
fn sweep_row(value: f64, o: &handsim_core::run::RunOutput) -> String {
    let m = &o.summary;
    let opt = |v: Option<f64>| v.map(format_float).unwrap_or_default();
    let miss_max = m.miss_m.iter().cloned().fold(f64::NAN, f64::max);
    let miss_mean = if m.miss_m.is_empty() {
        f64::NAN
    } else {
        m.miss_m.iter().sum::<f64>() / m.miss_m.len() as f64
    };
    let yaw_gain = m.yaw_gain_ss_per_s;
    let nan_empty = |v: f64| {
        if v.is_nan() {
            String::new()
        } else {
            format_float(v)
        }
    };
    format!(
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
        format_float(value),
        m.completed,
        m.targets_reached,
        m.targets_total,
        format_float(m.time_s),
        format_float(m.distance_m),
        m.lost_control,
        nan_empty(miss_max),
        nan_empty(miss_mean),
        format_float(m.max_lat_acc_mps2),
        format_float(m.max_roll_deg),
        format_float(m.max_sideslip_deg),
        opt(m.yaw_rate_ss_degps),
        opt(m.lat_acc_ss_mps2),
        opt(yaw_gain),
        opt(m.understeer_gradient_deg_per_g),
        m.end_reason
    )
}

fn load_fis(path: &str) -> Result<Fis, Fail> {
    let text = read_text(path, "fis")?;
    Fis::read_any(&text).map(|r| r.0).map_err(|p| {
        Fail(format!(
            "{path} has {} problem(s):\n{}",
            p.len(),
            problems_to_string(&p)
        ))
    })
}

fn points_flag(flags: &[(String, String)]) -> Result<usize, Fail> {
    whole_flag(flags, "--points", 2, 1_000_000, 101)
}

/// The whole number given with `name`, in [lo, hi], or `default` without it.
fn whole_flag(
    flags: &[(String, String)],
    name: &str,
    lo: usize,
    hi: usize,
    default: usize,
) -> Result<usize, Fail> {
    match flags.iter().find(|f| f.0 == name) {
        Some((_, v)) => v
            .parse::<usize>()
            .ok()
            .filter(|n| (lo..=hi).contains(n))
            .ok_or_else(|| {
                Fail(format!(
                    "{name} must be a whole number in [{lo}, {hi}], got '{v}'"
                ))
            }),
        None => Ok(default),
    }
}

fn cmd_fis_eval(args: &[String]) -> Result<(), Fail> {
    let (pos, flags) = parse_flags(args, &["--points"], &[])?;
    let [path] = pos.as_slice() else {
        return Err(Fail(format!(
            "fis eval needs exactly one SYSTEM.fis\n{USAGE}"
        )));
    };
    let fis = load_fis(path)?;
    let mut engine = Engine::new(fis, points_flag(&flags)?)?;
    let mut input = String::new();
    std::io::stdin()
        .read_to_string(&mut input)
        .map_err(|e| Fail(format!("cannot read stdin: {e}")))?;
    let mut lines = input
        .lines()
        .map(|l| l.trim_end_matches('\r'))
        .filter(|l| !l.trim().is_empty());
    let header = lines
        .next()
        .ok_or_else(|| Fail("stdin is empty: expected a CSV header of input names".into()))?;
    let fis = engine.fis().clone();
    let cols: Vec<usize> = header
        .split(',')
        .map(|h| {
            let h = h.trim().trim_matches('"');
            fis.input_index(h).ok_or_else(|| {
                Fail(format!(
                    "CSV column '{h}' is not an input of the system; inputs are {:?}",
                    fis.inputs.iter().map(|v| &v.name).collect::<Vec<_>>()
                ))
            })
        })
        .collect::<Result<_, _>>()?;
    for (i, v) in fis.inputs.iter().enumerate() {
        if !cols.contains(&i) {
            return Err(Fail(format!("CSV header lacks input '{}'", v.name)));
        }
    }
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    writeln!(
        out,
        "{}",
        fis.outputs
            .iter()
            .map(|o| o.name.as_str())
            .collect::<Vec<_>>()
            .join(",")
    )
    .ok();
    let mut x = vec![0.0; fis.inputs.len()];
    let mut y = vec![0.0; fis.outputs.len()];
    for (n, line) in lines.enumerate() {
        let vals: Vec<&str> = line.split(',').collect();
        if vals.len() != cols.len() {
            return Err(Fail(format!(
                "CSV row {} has {} values, the header has {}",
                n + 2,
                vals.len(),
                cols.len()
            )));
        }
        for (c, v) in cols.iter().zip(&vals) {
            x[*c] = v
                .trim()
                .parse::<f64>()
                .ok()
                .filter(|f| f.is_finite())
                .ok_or_else(|| {
                    Fail(format!(
                        "CSV row {}: '{}' is not a finite number",
                        n + 2,
                        v.trim()
                    ))
                })?;
        }
        engine.eval(&x, &mut y);
        writeln!(
            out,
            "{}",
            y.iter()
                .map(|v| format_float(*v))
                .collect::<Vec<_>>()
                .join(",")
        )
        .ok();
    }
    Ok(())
}

fn cmd_fis_check(args: &[String]) -> Result<(), Fail> {
    let [path] = args else {
        return Err(Fail(format!(
            "fis check needs exactly one SYSTEM.fis\n{USAGE}"
        )));
    };
    let text = read_text(path, "fis")?;
    match Fis::read_any(&text) {
        Ok((f, warnings)) => {
            for w in &warnings {
                println!("{path}: warning: {w}");
            }
            println!(
                "{path}: ok ({:?}, {} inputs, {} outputs, {} rules)",
                f.kind,
                f.inputs.len(),
                f.outputs.len(),
                f.rules.len()
            );
            Ok(())
        }
        Err(p) => {
            for x in &p {
                println!("{path}:{}", x);
            }
            Err(Fail(format!("{path}: {} problem(s)", p.len())))
        }
    }
}

fn cmd_fis_convert(args: &[String]) -> Result<(), Fail> {
    let (pos, flags) = parse_flags(args, &["--to", "--out"], &[])?;
    let [path] = pos.as_slice() else {
        return Err(Fail(format!(
            "fis convert needs exactly one SYSTEM\n{USAGE}"
        )));
    };
    let fis = load_fis(path)?;
    let to = flags
        .iter()
        .rfind(|f| f.0 == "--to")
        .map(|f| f.1.as_str())
        .unwrap_or("fis");
    let text = match to {
        "fis" => fis.to_fis_string(),
        "fll" => {
            handsim_core::fuzzy::fll::to_fll(&fis).map_err(|e| Fail(format!("{path}: {e}")))?
        }
        other => {
            return Err(Fail(format!(
                "fis convert --to must be fis or fll, got {other}"
            )))
        }
    };
    match flags.iter().rfind(|f| f.0 == "--out") {
        Some((_, out)) => {
            std::fs::write(out, text).map_err(|e| Fail(format!("cannot write {out}: {e}")))?
        }
        None => print!("{text}"),
    }
    Ok(())
}

fn cmd_fis_surface(args: &[String]) -> Result<(), Fail> {
    let (pos, flags) = parse_flags(args, &["--x", "--y", "--fix", "--grid", "--points"], &[])?;
    let [path] = pos.as_slice() else {
        return Err(Fail(format!(
            "fis surface needs exactly one SYSTEM.fis\n{USAGE}"
        )));
    };
    let fis = load_fis(path)?;
    let find = |flag: &str| -> Result<usize, Fail> {
        let name = flags
            .iter()
            .find(|f| f.0 == flag)
            .map(|f| f.1.clone())
            .ok_or_else(|| Fail(format!("fis surface needs {flag} INPUT")))?;
        fis.input_index(&name)
            .ok_or_else(|| Fail(format!("{flag}: '{name}' is not an input of the system")))
    };
    let (ix, iy) = (find("--x")?, find("--y")?);
    let grid = match flags.iter().find(|f| f.0 == "--grid") {
        Some((_, v)) => v
            .parse::<usize>()
            .ok()
            .filter(|n| (2..=2000).contains(n))
            .ok_or_else(|| Fail(format!("--grid must be in [2, 2000], got '{v}'")))?,
        None => 31,
    };
    let mut x: Vec<f64> = fis
        .inputs
        .iter()
        .map(|v| 0.5 * (v.range[0] + v.range[1]))
        .collect();
    for (_, fx) in flags.iter().filter(|f| f.0 == "--fix") {
        let (n, v) = fx
            .split_once('=')
            .ok_or_else(|| Fail(format!("--fix expects INPUT=VALUE, got '{fx}'")))?;
        let i = fis
            .input_index(n)
            .ok_or_else(|| Fail(format!("--fix: '{n}' is not an input")))?;
        x[i] = v
            .parse::<f64>()
            .ok()
            .filter(|f| f.is_finite())
            .ok_or_else(|| Fail(format!("--fix {n}: '{v}' is not a finite number")))?;
    }
    let names: Vec<String> = fis.outputs.iter().map(|o| o.name.clone()).collect();
    let (rx, ry) = (fis.inputs[ix].range, fis.inputs[iy].range);
    let (nx, ny) = (fis.inputs[ix].name.clone(), fis.inputs[iy].name.clone());
    let mut engine = Engine::new(fis, points_flag(&flags)?)?;
    let mut y = vec![0.0; names.len()];
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    writeln!(out, "{nx},{ny},{}", names.join(",")).ok();
    for j in 0..grid {
        for i in 0..grid {
            x[ix] = rx[0] + (rx[1] - rx[0]) * i as f64 / (grid - 1) as f64;
            x[iy] = ry[0] + (ry[1] - ry[0]) * j as f64 / (grid - 1) as f64;
            engine.eval(&x, &mut y);
            writeln!(
                out,
                "{},{},{}",
                format_float(x[ix]),
                format_float(x[iy]),
                y.iter()
                    .map(|v| format_float(*v))
                    .collect::<Vec<_>>()
                    .join(",")
            )
            .ok();
        }
    }
    Ok(())
}
