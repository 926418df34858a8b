//! ISO 4138 steady-state circular driving, constant-radius method with discrete speeds: a path
//! driver (Stanley by default) holds a circle of radius R while the speed is raised from run to
//! run in steps of lateral acceleration; each run is averaged over its last quarter, once
//! steady. The handling diagram is the steer angle and the sideslip against the lateral
//! acceleration; the understeer gradient is the slope of δ − L·κ against a_y over the linear
//! range (κ = r/U, the curvature the car actually drives, so that a driver's small offset from
//! the circle does not enter).

use super::signal::mean_over;
use super::{col, num, simulate, Base, Outcome, Params};
use crate::tyre::G_MPS2;
use serde_json::{json, Map, Value};

/// One steady state on the circle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteadyPoint {
    pub speed_kmh: f64,
    pub lat_acc_mps2: f64,
    pub steer_deg: f64,
    pub swa_deg: f64,
    pub sideslip_deg: f64,
    pub yaw_rate_degps: f64,
}

/// The understeer gradient of steady states, rad per m/s²: the slope of δ − L κ against a_y,
/// κ = r / U the curvature the car drives (on a constant radius δ alone varies, at a constant
/// steer κ alone).
fn gradient(points: &[&SteadyPoint], l: f64) -> f64 {
    let ay: Vec<f64> = points.iter().map(|q| q.lat_acc_mps2).collect();
    let excess: Vec<f64> = points
        .iter()
        .map(|q| q.steer_deg.to_radians() - l * q.yaw_rate_degps.to_radians() / (q.speed_kmh / 3.6))
        .collect();
    slope(&ay, &excess)
}

/// The least-squares slope of y on x.
pub fn slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

pub(super) fn run(base: &Base, p: &mut Params) -> Result<Outcome, String> {
    let radius = p.get("radius_m", 40.0, 5.0, 500.0)?;
    let step = p.get("lat_acc_step_mps2", 0.5, 0.05, 5.0)?;
    let top = p.get("lat_acc_max_mps2", 12.0, 1.0, 30.0)?;
    let linear_hi = p.get("linear_range_mps2", 4.0, 0.5, 15.0)?;
    let l = base.vehicle.wheelbase_m();
    // 10-degree points round two laps, left-hand, from the start heading +x
    let pts: Vec<Value> = (0..=72)
        .map(|i| {
            let a = (f64::from(i) * 10.0).to_radians();
            json!([radius * a.sin(), radius - radius * a.cos()])
        })
        .collect();
    let driver = json!({"kind": "stanley", "hit_radius_m": 2.0});
    let mut runs = Vec::new();
    let mut diagram = Vec::new();
    let mut k = 1.0;
    while k * step <= top + 1e-9 {
        let ay_target = k * step;
        k += 1.0;
        let u = (ay_target * radius).sqrt();
        let speed = u * 3.6;
        // a lap, at least 8 s: the last quarter is steady
        let end = (2.0 * std::f64::consts::PI * radius / u).clamp(8.0, 120.0);
        let m = json!({"kind": "path", "points_m": pts});
        let sc = base.scenario(
            &format!("ISO 4138 R = {radius} m at {speed:.1} km/h"),
            m,
            speed,
            end,
            0.01,
            Some(driver.clone()),
        )?;
        let o = simulate(&sc);
        let t = col(&o, "t_s");
        let (t0, t1) = (0.75 * end, end);
        let mean = |ch: &str| mean_over(t, col(&o, ch), t0, t1);
        let x = col(&o, "x_m");
        let y = col(&o, "y_m");
        // the run holds the circle: its radius within 5 % over the steady part
        let held = t
            .iter()
            .zip(x.iter().zip(y))
            .filter(|(ti, _)| **ti >= t0)
            .all(|(_, (xi, yi))| {
                ((xi * xi + (yi - radius) * (yi - radius)).sqrt() / radius - 1.0).abs() <= 0.05
            });
        let ended_early = o.summary.end_reason != "time_limit";
        let point = SteadyPoint {
            speed_kmh: speed,
            lat_acc_mps2: mean("lat_acc_mps2"),
            steer_deg: mean("steer_deg"),
            swa_deg: mean("swa_deg"),
            sideslip_deg: mean("sideslip_deg"),
            yaw_rate_degps: mean("yaw_rate_degps"),
        };
        runs.push((format!("{speed:.1} km/h"), o));
        if !held || ended_early {
            break;
        }
        diagram.push(point);
    }
    let lin: Vec<&SteadyPoint> = diagram
        .iter()
        .filter(|q| q.lat_acc_mps2.abs() <= linear_hi + 1e-9)
        .collect();
    if lin.len() < 2 {
        return Err(format!("the car held the {radius} m circle at fewer than two speeds in the linear range (up to {linear_hi} m/s²)"));
    }
    let ax: Vec<f64> = lin.iter().map(|q| q.lat_acc_mps2).collect();
    let k_rad = gradient(&lin, l);
    let k_deg_g = k_rad.to_degrees() * G_MPS2;
    let max_ay = diagram.iter().map(|q| q.lat_acc_mps2).fold(0.0, f64::max);
    let mut metrics = Map::new();
    metrics.insert("understeer_gradient_deg_per_g".into(), num(k_deg_g));
    metrics.insert("max_lat_acc_mps2".into(), num(max_ay));
    metrics.insert("linear_range_mps2".into(), json!([ax[0], ax[ax.len() - 1]]));
    metrics.insert("radius_m".into(), num(radius));
    if k_rad > 1e-9 {
        metrics.insert(
            "characteristic_speed_kmh".into(),
            num((l / k_rad).sqrt() * 3.6),
        );
    } else if k_rad < -1e-9 {
        metrics.insert("critical_speed_kmh".into(), num((-l / k_rad).sqrt() * 3.6));
    }
    // the constant-steer-angle method: the steer of the slowest steady state on the circle held
    // at every speed of the series, open loop
    let delta_deg = diagram[0].steer_deg;
    let mut steady = Vec::new();
    for q in &diagram {
        let m = json!({"kind": "constant_steer", "steer_deg": delta_deg});
        let sc = base.scenario(
            &format!(
                "ISO 4138 constant steer {delta_deg:.3} deg at {:.1} km/h",
                q.speed_kmh
            ),
            m,
            q.speed_kmh,
            10.0,
            0.01,
            None,
        )?;
        let o = simulate(&sc);
        let t = col(&o, "t_s");
        let lost = o.summary.lost_control;
        let mean = |ch: &str| mean_over(t, col(&o, ch), 8.0, 10.0);
        let p = SteadyPoint {
            speed_kmh: q.speed_kmh,
            lat_acc_mps2: mean("lat_acc_mps2"),
            steer_deg: mean("steer_deg"),
            swa_deg: mean("swa_deg"),
            sideslip_deg: mean("sideslip_deg"),
            yaw_rate_degps: mean("yaw_rate_degps"),
        };
        runs.push((format!("constant steer {:.1} km/h", q.speed_kmh), o));
        if lost {
            break;
        }
        steady.push(p);
    }
    let lin_cs: Vec<&SteadyPoint> = steady
        .iter()
        .filter(|q| q.lat_acc_mps2.abs() <= linear_hi + 1e-9)
        .collect();
    if lin_cs.len() >= 2 {
        metrics.insert(
            "understeer_gradient_constant_steer_deg_per_g".into(),
            num(gradient(&lin_cs, l).to_degrees() * G_MPS2),
        );
    }
    metrics.insert("constant_steer_deg".into(), num(delta_deg));
    metrics.insert(
        "handling_diagram".into(),
        Value::Array(
            diagram
                .iter()
                .map(|q| json!({"speed_kmh": num(q.speed_kmh), "lat_acc_mps2": num(q.lat_acc_mps2), "steer_deg": num(q.steer_deg),
                                "swa_deg": num(q.swa_deg), "sideslip_deg": num(q.sideslip_deg)}))
                .collect(),
        ),
    );
    Ok(Outcome {
        test: "iso4138-constant-radius",
        metrics,
        pass: None,
        criteria: vec![],
        runs,
    })
}
