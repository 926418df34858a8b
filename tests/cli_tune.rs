//! `handsim tune`: the contract's JSON, a written system that reads back and that the engine
//! accepts, never worse than the start, and the same file for the same seed.
use std::process::Command;

fn tune(out: &std::path::Path, seed: &str) -> serde_json::Value {
    let o = Command::new(env!("CARGO_BIN_EXE_handsim"))
        .args([
            "tune",
            "fs-table-5-1-50kmh-2dof",
            "fs-table-5-1-55kmh-2dof",
            "--budget",
            "60",
            "--seed",
            seed,
            "--out",
        ])
        .arg(out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn tune_writes_a_system_no_worse_than_the_start_and_repeats_with_a_seed() {
    let dir = std::env::temp_dir().join(format!("handsim-tune-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (a, b) = (dir.join("a.fis"), dir.join("b.fis"));
    let r = tune(&a, "3");
    for k in ["cost_start", "cost_best", "evaluations", "seed"] {
        assert!(r.get(k).is_some(), "{k}: {r}");
    }
    assert!(r["cost_best"].as_f64().unwrap() <= r["cost_start"].as_f64().unwrap());
    assert_eq!(r["evaluations"], 60);
    let text = std::fs::read_to_string(&a).unwrap();
    let fis = handsim_core::fuzzy::Fis::parse(&text).unwrap();
    assert_eq!(
        handsim_core::fuzzy::Fis::parse(&fis.to_fis_string()).unwrap(),
        fis
    );
    let check = Command::new(env!("CARGO_BIN_EXE_handsim"))
        .args(["fis", "check"])
        .arg(&a)
        .output()
        .unwrap();
    assert!(
        check.status.success(),
        "{}",
        String::from_utf8_lossy(&check.stdout)
    );
    tune(&b, "3");
    assert_eq!(std::fs::read_to_string(&b).unwrap(), text);
    // a scenario the pilot does not drive is refused by name
    let o = Command::new(env!("CARGO_BIN_EXE_handsim"))
        .args(["tune", "carsimed-constant-steer-40kmh", "--out"])
        .arg(dir.join("c.fis"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("Fuzzy Pilot"));
    std::fs::remove_dir_all(&dir).ok();
}

/// `--method cmaes` repeats itself with a seed and is never worse than the start; a bad
/// method, population or miss penalty is refused with what was given.
#[test]
fn tune_by_cmaes_repeats_and_bad_options_are_refused() {
    let dir = std::env::temp_dir().join(format!("handsim-tune-cmaes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let run = |extra: &[&str], out: &str| {
        Command::new(env!("CARGO_BIN_EXE_handsim"))
            .args(["tune", "fs-table-5-1-55kmh-2dof", "--budget", "40", "--out"])
            .arg(dir.join(out))
            .args(extra)
            .output()
            .unwrap()
    };
    let a = run(
        &["--method", "cmaes", "--seed", "5", "--miss-penalty", "20"],
        "a.fis",
    );
    assert!(a.status.success(), "{}", String::from_utf8_lossy(&a.stderr));
    let r: serde_json::Value = serde_json::from_slice(&a.stdout).unwrap();
    assert_eq!(r["method"], "cmaes");
    assert_eq!(r["miss_penalty_s_per_m"], 20.0);
    assert_eq!(r["evaluations"], 40);
    assert!(r["cost_best"].as_f64().unwrap() <= r["cost_start"].as_f64().unwrap());
    run(
        &["--method", "cmaes", "--seed", "5", "--miss-penalty", "20"],
        "b.fis",
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("a.fis")).unwrap(),
        std::fs::read_to_string(dir.join("b.fis")).unwrap()
    );
    for (flag, value, says) in [
        (
            "--method",
            "pso",
            "--method expects one of de, cmaes, got 'pso'",
        ),
        (
            "--miss-penalty",
            "-1",
            "--miss-penalty must be a number of seconds per metre >= 0, got '-1'",
        ),
        (
            "--population",
            "2",
            "--population must be a whole number in [4, 100000], got '2'",
        ),
    ] {
        let o = run(&[flag, value], "c.fis");
        assert_eq!(o.status.code(), Some(1), "{flag} {value}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(says), "{flag} {value}: {err}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
