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
