//! The steering laws and the speed plan on whole runs, against what the issue and the laws'
//! geometry say: every law hits the Formula Student targets at 30 km/h, pure pursuit settles on
//! a circle's radius, and the speed plan stays under the lateral limit and beats the thesis's
//! constant-speed time.

use handsim_core::driver::reference_path::{PathShape, ReferencePath};
use handsim_core::driver::speed_plan::SpeedPlan;
use handsim_core::presets;
use handsim_core::scenario::SpeedPlanCfg;

const LAWS: [&str; 3] = ["pure_pursuit", "stanley", "preview"];

fn run(preset: &str, sets: &[&str]) -> handsim_core::run::RunOutput {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    handsim_core::run_json(presets::get("scenarios", preset).unwrap(), &sets, &|| 0.0).unwrap()
}

/// The thesis's Fuzzy Pilot on the Table 5.1 path at a constant 45 km/h: 22.66 s (Table 5.2).
const THESIS_FP_45_TIME_S: f64 = 22.66;

#[test]
fn every_law_hits_all_formula_student_targets_at_30kmh() {
    for model in ["2dof", "4dof"] {
        for law in LAWS {
            let kind = format!("driver.kind={law}");
            let o = run(&format!("fs-table-5-1-30kmh-{model}"), &[&kind]);
            let s = &o.summary;
            assert!(
                s.completed && s.targets_reached == 7 && s.miss_m.iter().all(|m| *m <= 1.0),
                "{law} {model}: {:?}",
                s.miss_m
            );
        }
    }
}

#[test]
fn with_a_speed_plan_to_60kmh_the_laws_beat_the_fuzzy_pilot_at_45() {
    for model in ["2dof", "4dof"] {
        for law in LAWS {
            let kind = format!("driver.kind={law}");
            let o = run(
                &format!("fs-table-5-1-30kmh-{model}"),
                &[&kind, r#"driver.speed_plan={"max_kmh":60}"#],
            );
            let s = &o.summary;
            assert!(
                s.completed && s.miss_m.iter().all(|m| *m <= 1.0),
                "{law} {model}: {:?}",
                s.miss_m
            );
            assert!(
                s.time_s < THESIS_FP_45_TIME_S,
                "{law} {model}: {}",
                s.time_s
            );
            // the planned speed is a channel, and the car reached the top speed somewhere
            let plan = o.columns.get("speed_plan_kmh").unwrap();
            let top = plan.iter().cloned().fold(0.0, f64::max);
            assert!(top <= 60.0 + 1e-9 && top > 55.0, "{law} {model}: {top}");
        }
    }
}

/// Pure pursuit steers the rear axle onto the circle through the goal point: on a circular
/// path the car settles on the path's radius (the CG a hair outside: sqrt(R² + b²)).
#[test]
fn pure_pursuit_settles_on_a_circles_radius() {
    let r = 40.0;
    let pts: Vec<serde_json::Value> = (0..=72)
        .map(|i| {
            let a = (f64::from(i) * 10.0).to_radians();
            serde_json::json!([r * a.sin(), r - r * a.cos()])
        })
        .collect();
    let pts = serde_json::to_string(&pts).unwrap();
    let o = run(
        "fs-table-5-1-30kmh-2dof",
        &[
            "driver.kind=pure_pursuit",
            "speed_kmh=25",
            &format!("manoeuvre.points_m={pts}"),
        ],
    );
    let (x, y) = (o.columns.get("x_m").unwrap(), o.columns.get("y_m").unwrap());
    // the second lap, settled
    let n = x.len();
    for i in n / 2..n * 9 / 10 {
        let rad = (x[i] * x[i] + (y[i] - r) * (y[i] - r)).sqrt();
        assert!((rad / r - 1.0).abs() < 0.01, "sample {i}: radius {rad}");
    }
}

/// The planned speed never exceeds sqrt(a_lat,max / |κ|) anywhere on the Formula Student path.
#[test]
fn planned_speed_stays_under_the_lateral_limit() {
    let text = presets::get("scenarios", "fs-table-5-1-30kmh-2dof").unwrap();
    let v: serde_json::Value = serde_json::from_str(text).unwrap();
    let pts: Vec<[f64; 2]> = serde_json::from_value(v["manoeuvre"]["points_m"].clone()).unwrap();
    let cfg = SpeedPlanCfg {
        max_kmh: 80.0,
        lat_acc_max_mps2: 8.0,
        accel_max_mps2: 2.0,
        decel_max_mps2: 4.0,
    };
    for shape in [PathShape::Spline, PathShape::Polyline] {
        let plan = SpeedPlan::new(&cfg, &pts, shape, 30.0 / 3.6);
        let path = ReferencePath::new(&pts, shape);
        let n = 20_000;
        let mut slowest = f64::INFINITY;
        for i in 0..=n {
            let s = path.length_m() * f64::from(i) / f64::from(n);
            let v = plan.speed_at_station(s);
            let k = path.curvature_at(s).abs();
            assert!(
                v * v * k <= 8.0 * (1.0 + 1e-12),
                "{shape:?} s = {s}: {v} m/s, κ = {k}"
            );
            assert!(v <= 80.0 / 3.6 + 1e-12);
            slowest = slowest.min(v);
        }
        // it does slow down for the corners
        assert!(slowest < 0.6 * 80.0 / 3.6, "{shape:?}: {slowest}");
    }
}
