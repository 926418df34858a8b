//! `handsim compare`: one row per driver, each the summary `handsim run` gives with that
//! driver (the plumbing, not the numbers: those are checked in tests/drivers.rs), and a
//! message naming the kinds for an unknown driver.
use std::process::Command;

fn handsim(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_handsim"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn each_row_is_the_run_with_that_driver() {
    let preset = "fs-table-5-1-30kmh-4dof";
    let out = handsim(&[
        "compare",
        preset,
        "--drivers",
        "fuzzy_pilot,stanley",
        "--set",
        "speed_kmh=35",
        "--set",
        "name=plain",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(head[0], "driver");
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 2);
    for (row, kind) in rows.iter().zip(["fuzzy_pilot", "stanley"]) {
        assert!(row.starts_with(&format!("{kind},")));
        let run = handsim(&[
            "run",
            preset,
            "--set",
            "speed_kmh=35",
            "--set",
            "name=plain",
            "--set",
            &format!("driver.kind={kind}"),
            "--summary",
        ]);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let s: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
        for key in [
            "time_s",
            "distance_m",
            "cross_track_rms_m",
            "steer_rate_rms_degps",
            "targets_reached",
        ] {
            let col = head.iter().position(|h| *h == key).unwrap();
            // no field holds a comma (the name is plain)
            let cell: f64 = row.split(',').nth(col).unwrap().parse().unwrap();
            assert_eq!(cell, s[key].as_f64().unwrap(), "{kind} {key}");
        }
    }
}

#[test]
fn an_unknown_driver_is_named_with_the_kinds() {
    let out = handsim(&[
        "compare",
        "fs-table-5-1-30kmh-2dof",
        "--drivers",
        "stanley,bogus",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bogus") && err.contains("pure_pursuit"),
        "{err}"
    );
}
