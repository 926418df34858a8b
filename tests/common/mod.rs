//! Helpers shared by the golden-vector tests.
#![allow(dead_code)] // each test binary uses a part

use handsim_core::fuzzy::{Engine, Fis};
use std::path::Path;

/// The rows of a golden CSV under tests/golden/ (header skipped; "nan" allowed).
pub fn golden_rows(rel: &str) -> Vec<Vec<f64>> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(rel);
    std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .map(|s| {
                    if s == "nan" {
                        f64::NAN
                    } else {
                        s.parse().unwrap()
                    }
                })
                .collect()
        })
        .collect()
}

/// Largest |golden - ours| over the rows, as a fraction of the golden column's peak |value|.
pub fn worst_of_peak(rows: &[Vec<f64>], col: usize, ours: &[f64]) -> f64 {
    let peak = rows.iter().map(|r| r[col].abs()).fold(0.0, f64::max);
    let worst = rows
        .iter()
        .zip(ours)
        .map(|(r, v)| (r[col] - v).abs())
        .fold(0.0, f64::max);
    worst / peak
}

/// The open-loop manoeuvre of the C4/C5 cases: a continuous sine of `steer` deg amplitude and
/// `period` s, or a constant `steer` deg.
pub fn steer_manoeuvre(steer: f64, sine: bool, period: f64) -> serde_json::Value {
    if sine {
        serde_json::json!({"kind": "sine_steer", "amplitude_deg": steer, "period_s": period})
    } else {
        serde_json::json!({"kind": "constant_steer", "steer_deg": steer})
    }
}

/// tests/golden/fis/NAME.fis as an engine at MATLAB's 101 points, with its output ranges
/// (hi - lo) and its number of inputs.
pub fn golden_engine(name: &str) -> (Engine, Vec<f64>, usize) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/golden/fis/{name}.fis"));
    let fis = Fis::parse(&std::fs::read_to_string(path).unwrap())
        .unwrap_or_else(|p| panic!("{name}: {p:?}"));
    let ranges = fis
        .outputs
        .iter()
        .map(|o| o.range[1] - o.range[0])
        .collect();
    let n_in = fis.inputs.len();
    (Engine::new(fis, 101).unwrap(), ranges, n_in)
}

/// The scenario preset `preset` with `--set` overrides.
pub fn preset_scenario(preset: &str, sets: &[&str]) -> handsim_core::scenario::Scenario {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    handsim_core::scenario::Scenario::from_json(
        handsim_core::presets::get("scenarios", preset).unwrap(),
        &sets,
    )
    .unwrap_or_else(|e| panic!("{preset}: {e}"))
}

/// What `handsim ARGS...` prints, the command having succeeded.
pub fn handsim_stdout(args: &[&str]) -> String {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_handsim"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "handsim {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}
