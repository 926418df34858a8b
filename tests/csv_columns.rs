//! Every column of the CSV files the CLI writes against what it names: `handsim run --out`'s
//! columns equal the run's channels to the last bit, and `handsim sweep`'s columns equal each
//! run's summary, with time and distance read independently off the run's last sample.
mod common;
use common::{handsim_stdout as handsim, preset_scenario as scenario};
use handsim_core::run::run;
use std::collections::HashMap;

/// Header names and the columns under them.
fn parse_csv(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = text.lines();
    let names: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let mut cols = vec![Vec::new(); names.len()];
    for l in lines {
        let cells: Vec<&str> = l.split(',').collect();
        assert_eq!(cells.len(), names.len(), "{l}");
        for (c, v) in cols.iter_mut().zip(cells) {
            c.push(v.to_string());
        }
    }
    (names, cols)
}

#[test]
fn run_csv_columns_are_the_channels_to_the_last_bit() {
    let dir = std::env::temp_dir().join(format!("handsim-csv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for preset in [
        "yaw-slalom-30kmh-with-yaw-control",
        "fs-table-5-1-45kmh-2dof",
    ] {
        let path = dir.join(format!("{preset}.csv"));
        handsim(&["run", preset, "--out", path.to_str().unwrap()]);
        let (names, cols) = parse_csv(&std::fs::read_to_string(&path).unwrap());
        let out = run(&scenario(preset, &[]), &|| 0.0);
        assert_eq!(names.len(), out.columns.names.len(), "{preset}");
        for (name, col) in names.iter().zip(&cols) {
            let want = out
                .columns
                .get(name)
                .unwrap_or_else(|| panic!("{preset}: no channel {name}"));
            assert_eq!(col.len(), want.len(), "{preset} {name}");
            for (i, (text, w)) in col.iter().zip(want).enumerate() {
                let got: f64 = text
                    .parse()
                    .unwrap_or_else(|_| panic!("{name} row {i}: '{text}'"));
                assert!(
                    got.to_bits() == w.to_bits() || (got.is_nan() && w.is_nan()),
                    "{preset} {name} row {i}: CSV {text} against channel {w:e}"
                );
            }
        }
        // t_s is the output step count times the step, the row's own reference
        let t = out.columns.get("t_s").unwrap();
        let dt = t[1] - t[0];
        assert!(t
            .iter()
            .enumerate()
            .all(|(i, ti)| (ti - i as f64 * dt).abs() < 1e-9));
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn sweep_csv_columns_are_each_runs_summary() {
    for preset in ["fs-table-5-1-45kmh-2dof", "handsim-default-constant-steer"] {
        sweep_columns(preset);
    }
}

fn sweep_columns(preset: &str) {
    let text = handsim(&[
        "sweep",
        preset,
        "--vary",
        "speed_kmh=40:50:5",
        "--jobs",
        "1",
    ]);
    let (names, cols) = parse_csv(&text);
    assert_eq!(names[0], "speed_kmh");
    for row in 0..cols[0].len() {
        let cell: HashMap<&str, &str> = names
            .iter()
            .zip(&cols)
            .map(|(n, c)| (n.as_str(), c[row].as_str()))
            .collect();
        let value: f64 = cell["speed_kmh"].parse().unwrap();
        assert_eq!(value, 40.0 + 5.0 * row as f64);
        let sc = handsim_core::sweep::point(
            handsim_core::presets::get("scenarios", preset).unwrap(),
            &[],
            "speed_kmh",
            value,
        )
        .unwrap();
        let out = run(&sc, &|| 0.0);
        let s = serde_json::to_value(&out.summary).unwrap();
        let num = |k: &str| -> f64 {
            cell[k]
                .parse()
                .unwrap_or_else(|_| panic!("{k}: '{}'", cell[k]))
        };
        // the run's last sample: its time and its distance travelled
        let last = |ch: &str| *out.columns.get(ch).unwrap().last().unwrap();
        assert_eq!(num("time_s"), last("t_s"), "row {row}");
        assert_eq!(num("distance_m"), last("distance_travelled_m"), "row {row}");
        for k in [
            "time_s",
            "distance_m",
            "max_lat_acc_mps2",
            "max_roll_deg",
            "max_sideslip_deg",
        ] {
            assert_eq!(num(k), s[k].as_f64().unwrap(), "{k} row {row}");
        }
        for k in ["targets_reached", "targets_total"] {
            assert_eq!(cell[k], s[k].to_string(), "{k} row {row}");
        }
        for k in ["completed", "lost_control"] {
            assert_eq!(cell[k], s[k].to_string(), "{k} row {row}");
        }
        assert_eq!(cell["end_reason"], s["end_reason"].as_str().unwrap());
        let miss: Vec<f64> = s["miss_m"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| m.as_f64().unwrap())
            .collect();
        if miss.is_empty() {
            assert_eq!((cell["miss_max_m"], cell["miss_mean_m"]), ("", ""));
        } else {
            let max = miss.iter().cloned().fold(f64::NAN, f64::max);
            let mean = miss.iter().sum::<f64>() / miss.len() as f64;
            assert_eq!(num("miss_max_m"), max, "row {row}");
            assert!(
                (num("miss_mean_m") - mean).abs() <= 1e-15 * mean,
                "row {row}"
            );
        }
        // a path run has no steady state (empty cells), an open-loop steer has one
        let steady = [
            "yaw_rate_ss_degps",
            "lat_acc_ss_mps2",
            "yaw_gain_ss_per_s",
            "understeer_gradient_deg_per_g",
        ];
        assert_eq!(miss.is_empty(), s.get(steady[0]).is_some(), "{preset}");
        for k in steady {
            match s.get(k) {
                Some(v) => assert_eq!(num(k), v.as_f64().unwrap(), "{k} row {row}"),
                None => assert_eq!(cell[k], "", "{k} row {row}"),
            }
        }
    }
}
