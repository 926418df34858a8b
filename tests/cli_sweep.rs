//! `handsim sweep` runs its values on several threads: the rows come out in the order of the
//! values and are the same, byte for byte, whatever the number of threads.
use std::process::Command;

fn sweep(extra: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_handsim"))
        .args([
            "sweep",
            "carsimed-constant-steer-40kmh",
            "--vary",
            "speed_kmh=20:70:10",
            "--set",
            "duration_s=2",
        ])
        .args(extra)
        .output()
        .unwrap()
}

#[test]
fn rows_in_order_and_the_same_on_any_number_of_threads() {
    let one = sweep(&["--jobs", "1"]);
    assert!(
        one.status.success(),
        "{}",
        String::from_utf8_lossy(&one.stderr)
    );
    let text = String::from_utf8(one.stdout).unwrap();
    let speeds: Vec<&str> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(speeds, ["20", "30", "40", "50", "60", "70"]);
    for jobs in ["2", "4"] {
        let many = sweep(&["--jobs", jobs]);
        assert!(many.status.success());
        assert_eq!(
            String::from_utf8(many.stdout).unwrap(),
            text,
            "--jobs {jobs}"
        );
    }
}

#[test]
fn bad_jobs_and_failing_runs_say_why() {
    let bad = sweep(&["--jobs", "0"]);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr)
        .contains("--jobs must be a whole number in [1, 256], got '0'"));
    assert!(bad.stdout.is_empty(), "nothing printed before the error");
    let fail = sweep(&["--set", "vehicle.mass_kg=-3"]);
    assert!(!fail.status.success());
    assert!(String::from_utf8_lossy(&fail.stderr).contains("mass_kg"));
}

/// A speed sweep of a path gives each point the time limit base × base speed / speed (never
/// less than the base's, at most an hour): the Formula Student preset has 42 s for 45 km/h.
#[test]
fn a_path_speed_sweep_scales_the_time_limit_with_one_over_speed() {
    let text = handsim_core::presets::get("scenarios", "fs-table-5-1-45kmh-2dof").unwrap();
    let base: serde_json::Value = serde_json::from_str(text).unwrap();
    assert_eq!(base["duration_s"], 42.0);
    for (v, want) in [
        (10.0, 42.0 * 45.0 / 10.0),
        (45.0, 42.0),
        (60.0, 42.0),
        (0.5, 3600.0),
    ] {
        let d = handsim_core::sweep::point(text, &[], "speed_kmh", v).map(|s| s.duration_s);
        if v < 1.0 {
            // below the speed range: refused by name, not run with a clamped limit
            assert!(d.unwrap_err().0.contains("speed_kmh must be in [1, 400]"));
        } else {
            assert_eq!(d.unwrap(), want, "{v} km/h");
        }
    }
    // an open-loop sweep keeps its time limit
    let ol = handsim_core::presets::get("scenarios", "carsimed-constant-steer-40kmh").unwrap();
    let d0: serde_json::Value = serde_json::from_str(ol).unwrap();
    let d = handsim_core::sweep::point(ol, &[], "speed_kmh", 10.0)
        .unwrap()
        .duration_s;
    assert_eq!(d, d0["duration_s"].as_f64().unwrap());
    // and the CLI's 10 km/h row now finishes the path
    let out = Command::new(env!("CARGO_BIN_EXE_handsim"))
        .args([
            "sweep",
            "fs-table-5-1-45kmh-2dof",
            "--vary",
            "speed_kmh=10:10:1",
        ])
        .output()
        .unwrap();
    let rows = String::from_utf8(out.stdout).unwrap();
    let row: Vec<&str> = rows.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(row[1], "true", "{rows}");
    assert!(row[4].parse::<f64>().unwrap() > 42.0, "{rows}");
}
