//! The physics paths the C4 and C5 goldens leave out, against the thesis's equations re-typed
//! for Octave (tests/octave/equation4dof_full.m and equation2_table.m, additions listed there)
//! and integrated by Octave's ode45 at tight tolerance (tests/octave/make_c5x_goldens.m writes
//! tests/golden/c5x/ and c4x/): the 2DOF car on table tyres, with and without aligning moments;
//! the 4DOF car with aligning moments and a drive and a brake pulse (3.25-3.28); the 4DOF car
//! with roll steer and camber with roll. Same trajectories within the solvers' tolerances.
mod common;
use handsim_core::run::run;
use handsim_core::scenario::Scenario;
use serde_json::{json, Value};

/// The open-loop run of `vehicle` under `model`, at the tight solver.
fn base(model: &str, vehicle: &str, kmh: f64, manoeuvre: Value, dur: f64) -> Value {
    json!({
        "model": model, "speed_kmh": kmh, "duration_s": dur, "solver": {"method": "accurate"},
        "vehicle": vehicle, "manoeuvre": manoeuvre
    })
}

fn scenario(base: Value, sets: &[&str]) -> Scenario {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    Scenario::from_json(&base.to_string(), &sets).unwrap_or_else(|e| panic!("{e}"))
}

/// The largest difference of each golden column as a fraction of its peak.
fn check(golden: &str, sc: &Scenario, channels: &[(&str, f64)], tol: f64) {
    let o = run(sc, &|| 0.0);
    let rows = common::golden_rows(golden);
    assert_eq!(rows.len(), o.columns.rows(), "{golden}: sample count");
    for (c, (name, k)) in channels.iter().enumerate() {
        let ours: Vec<f64> = o.columns.get(name).unwrap().iter().map(|v| v * k).collect();
        let worst = common::worst_of_peak(&rows, c + 1, &ours);
        println!("{golden} {name}: {worst:e}");
        assert!(worst <= tol, "{golden} {name}: worst {worst:e} of the peak");
    }
}

const RAD: f64 = std::f64::consts::PI / 180.0;
const FOUR: &[(&str, f64)] = &[
    ("speed_kmh", 1.0 / 3.6),
    ("lat_vel_mps", 1.0),
    ("yaw_rate_degps", RAD),
    ("roll_rate_degps", RAD),
    ("roll_deg", RAD),
    ("yaw_deg", RAD),
    ("x_m", 1.0),
    ("y_m", 1.0),
];
const TWO: &[(&str, f64)] = &[
    ("lat_vel_mps", 1.0),
    ("yaw_rate_degps", RAD),
    ("yaw_deg", RAD),
    ("x_m", 1.0),
    ("y_m", 1.0),
];

/// Tolerance: both solvers at relative 1e-10 or tighter; 1e-6 of the peak, as for C5.
#[test]
fn four_dof_with_aligning_moments_and_wheel_pulses_matches_octave() {
    let mut run = base(
        "4dof",
        "carsimed-1700",
        40.0,
        json!({"kind": "constant_steer", "steer_deg": 3}),
        4.0,
    );
    run["wheel_pulses"] = json!([
        {"wheel": "rl", "kind": "drive", "start_s": 0.5, "duration_s": 1.0, "force_n": 600},
        {"wheel": "fr", "kind": "brake", "start_s": 2.0, "duration_s": 1.0, "pressure_mpa": 10}
    ]);
    let sc = scenario(run, &["vehicle.tyre.aligning_moment=true"]);
    check(
        "c5x/carsimed_dunlop_moments_pulses_40kmh.csv",
        &sc,
        FOUR,
        1e-6,
    );
}

#[test]
fn four_dof_with_roll_steer_and_camber_matches_octave() {
    let sc = scenario(
        base(
            "4dof",
            "fs-table-5-1",
            40.0,
            common::steer_manoeuvre(1.5, true, 2.0),
            5.0,
        ),
        &[
            "vehicle.suspension.roll_steer_front=-0.1",
            "vehicle.suspension.roll_steer_rear=0.05",
            "vehicle.suspension.camber_with_roll_front=-1",
            "vehicle.suspension.camber_with_roll_rear=-1",
            "vehicle.tyre.camber_stiffness_front_n_per_rad=3000",
            "vehicle.tyre.camber_stiffness_rear_n_per_rad=2000",
        ],
    );
    check(
        "c5x/fs_avon_roll_steer_camber_sine_40kmh.csv",
        &sc,
        FOUR,
        1e-6,
    );
}

/// Tolerance 1e-7 of the peak, as for C4.
#[test]
fn two_dof_on_table_tyres_with_and_without_aligning_moments_matches_octave() {
    let sc = scenario(
        base(
            "2dof",
            "fs-table-5-1",
            40.0,
            common::steer_manoeuvre(1.5, true, 2.0),
            5.0,
        ),
        &[],
    );
    check("c4x/fs_avon_table_sine_40kmh.csv", &sc, TWO, 1e-7);
    let constant = json!({"kind": "constant_steer", "steer_deg": 3});
    let sc = scenario(
        base("2dof", "carsimed-1700", 40.0, constant, 4.0),
        &["vehicle.tyre.aligning_moment=true"],
    );
    check(
        "c4x/carsimed_dunlop_moments_constant_40kmh.csv",
        &sc,
        TWO,
        1e-7,
    );
}
