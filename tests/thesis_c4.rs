//! Our 2DOF model against the thesis's own C4 function, re-typed for Octave (tests/octave/,
//! fixes listed there) and integrated by Octave's ode45 at tight tolerance
//! (tests/octave/make_c4_goldens.m writes tests/golden/c4/). Same trajectories within the
//! solvers' tolerance: <= 1e-7 of each channel's peak.
mod common;
use handsim_core::run::run;
use handsim_core::scenario::Scenario;
use serde_json::json;

#[allow(clippy::type_complexity)]
const CASES: &[(&str, f64, f64, f64, f64, f64, f64, f64, f64, bool, f64, f64)] = &[
    (
        "b1_linear_constant_60kmh",
        1200.0,
        1728.0,
        1.1,
        1.2,
        74000.0,
        69000.0,
        60.0,
        2.0,
        false,
        0.0,
        5.0,
    ),
    (
        "b1_linear_sine_40kmh",
        1200.0,
        1728.0,
        1.1,
        1.2,
        74000.0,
        69000.0,
        40.0,
        3.0,
        true,
        3.0,
        6.0,
    ),
    (
        "fs_linear_sine_45kmh",
        300.0,
        200.0,
        0.821,
        0.821,
        40000.0,
        42000.0,
        45.0,
        2.0,
        true,
        2.0,
        6.0,
    ),
    (
        "oversteer_constant_50kmh",
        1500.0,
        2500.0,
        1.4,
        1.1,
        70000.0,
        50000.0,
        50.0,
        1.5,
        false,
        0.0,
        4.0,
    ),
];

#[test]
fn two_dof_matches_thesis_c4_in_octave() {
    for &(name, m, iz, a, b, cf, cr, kmh, steer, sine, period, dur) in CASES {
        let manoeuvre = common::steer_manoeuvre(steer, sine, period);
        let sc = Scenario::from_value(json!({
            "model": "2dof", "speed_kmh": kmh, "duration_s": dur, "solver": {"method": "accurate"},
            "vehicle": {"mass_kg": m, "izz_kgm2": iz, "a_m": a, "b_m": b,
                "tyre": {"kind": "linear", "cornering_stiffness_front_n_per_rad": cf, "cornering_stiffness_rear_n_per_rad": cr}},
            "manoeuvre": manoeuvre
        }))
        .unwrap();
        let o = run(&sc, &|| 0.0);
        let rows = common::golden_rows(&format!("c4/{name}.csv"));
        assert_eq!(rows.len(), o.columns.rows(), "{name}: sample count");
        let ours: Vec<Vec<f64>> = vec![
            o.columns.get("lat_vel_mps").unwrap().to_vec(),
            o.columns
                .get("yaw_rate_degps")
                .unwrap()
                .iter()
                .map(|v| v.to_radians())
                .collect(),
            o.columns
                .get("yaw_deg")
                .unwrap()
                .iter()
                .map(|v| v.to_radians())
                .collect(),
            o.columns.get("x_m").unwrap().to_vec(),
            o.columns.get("y_m").unwrap().to_vec(),
        ];
        for (c, ch) in ["lat_vel", "yaw_rate", "yaw", "x", "y"].iter().enumerate() {
            let worst = common::worst_of_peak(&rows, c + 1, &ours[c]);
            assert!(worst <= 1e-7, "{name} {ch}: worst {worst:e} of the peak");
        }
    }
}
