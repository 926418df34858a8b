//! Our 4DOF model against the thesis's own C5 function, re-typed for Octave
//! (tests/octave/equation4dof.m, fixes listed there; among them the GUIDE's load transfer, with
//! its algebraic loop iterated to convergence) and integrated by Octave's ode45 at tight
//! tolerance (tests/octave/make_c5_goldens.m writes tests/golden/c5/): the FS car on the Avon
//! cornering-stiffness table and the Table 4.6 car on the Dunlop force table.
mod common;
use handsim_core::run::run;
use handsim_core::scenario::Scenario;
use serde_json::json;

/// name, vehicle preset, speed km/h, steer deg, sine?, period s, duration s
const CASES: &[(&str, &str, f64, f64, bool, f64, f64)] = &[
    (
        "fs_avon_sine_40kmh",
        "fs-table-5-1",
        40.0,
        1.5,
        true,
        2.0,
        5.0,
    ),
    (
        "fs_avon_constant_40kmh",
        "fs-table-5-1",
        40.0,
        1.5,
        false,
        0.0,
        4.0,
    ),
    (
        "carsimed_dunlop_constant_40kmh",
        "carsimed-1700",
        40.0,
        3.0,
        false,
        0.0,
        4.0,
    ),
];

/// Largest difference of each channel as a fraction of its peak in the golden.
fn worst_errors(
    name: &str,
    vehicle: &str,
    kmh: f64,
    steer: f64,
    sine: bool,
    period: f64,
    dur: f64,
) -> Vec<(&'static str, f64)> {
    let manoeuvre = common::steer_manoeuvre(steer, sine, period);
    let sc = Scenario::from_value(json!({
        "model": "4dof", "speed_kmh": kmh, "duration_s": dur, "solver": {"method": "accurate"},
        "vehicle": vehicle, "manoeuvre": manoeuvre
    }))
    .unwrap();
    let o = run(&sc, &|| 0.0);
    let rows = common::golden_rows(&format!("c5/{name}.csv"));
    assert_eq!(rows.len(), o.columns.rows(), "{name}: sample count");
    let col =
        |n: &str, k: f64| -> Vec<f64> { o.columns.get(n).unwrap().iter().map(|v| v * k).collect() };
    let rad = 1f64.to_radians();
    let ours = [
        ("speed", col("speed_kmh", 1.0 / 3.6)),
        ("lat_vel", col("lat_vel_mps", 1.0)),
        ("yaw_rate", col("yaw_rate_degps", rad)),
        ("roll_rate", col("roll_rate_degps", rad)),
        ("roll", col("roll_deg", rad)),
        ("yaw", col("yaw_deg", rad)),
        ("x", col("x_m", 1.0)),
        ("y", col("y_m", 1.0)),
    ];
    ours.iter()
        .enumerate()
        .map(|(c, (ch, v))| (*ch, common::worst_of_peak(&rows, c + 1, v)))
        .collect()
}

#[test]
fn four_dof_matches_thesis_c5_in_octave() {
    for &(name, vehicle, kmh, steer, sine, period, dur) in CASES {
        let errs = worst_errors(name, vehicle, kmh, steer, sine, period, dur);
        println!("{name}: {errs:?}");
        for (ch, e) in errs {
            assert!(e <= 1e-6, "{name} {ch}: worst error {e:e} of the peak");
        }
    }
}
