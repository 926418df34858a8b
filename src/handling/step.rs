//! ISO 7401 step steer: from straight running at the test speed the steering wheel is turned at
//! a fixed rate to the angle that gives the target steady lateral acceleration (4 m/s²) and
//! held. Times count from t0, the instant the steer reaches 50 % of its final value: response
//! time to 90 % of the steady value, peak response time, overshoot, and the steady gains.

use super::signal::{crossing_time, mean_over};
use super::{col, num, simulate, Base, Outcome, Params};
use crate::run::RunOutput;
use serde_json::{json, Map};

/// The response of one channel to the step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepResponse {
    pub steady: f64,
    /// from t0 to the first time the response reaches 90 % of `steady`, s
    pub response_time_s: f64,
    /// from t0 to the first peak beyond `steady` (None without an overshoot), s
    pub peak_response_time_s: Option<f64>,
    pub overshoot_pct: f64,
}

/// The response of `y` (sampled at `t`) to a step whose steer passes 50 % at `t50`; the steady
/// value is the mean over the last `settle_s` of the run.
pub fn step_response(t: &[f64], y: &[f64], t50: f64, settle_s: f64) -> Option<StepResponse> {
    let end = *t.last()?;
    let steady = mean_over(t, y, end - settle_s, end);
    let from = t.partition_point(|&x| x < t50);
    let t90 = crossing_time(t, y, 0.9 * steady, from)?;
    // the first local extreme after t90 that lies beyond the steady value
    let sign = steady.signum();
    let mut peak = None;
    for i in from.max(1)..y.len() - 1 {
        if t[i] < t90 {
            continue;
        }
        let (a, b, c) = (y[i - 1] * sign, y[i] * sign, y[i + 1] * sign);
        if b >= a && b > c {
            if b > steady.abs() * (1.0 + 1e-4) {
                peak = Some((t[i], b));
            }
            break;
        }
    }
    Some(StepResponse {
        steady,
        response_time_s: t90 - t50,
        peak_response_time_s: peak.map(|(tp, _)| tp - t50),
        overshoot_pct: peak.map_or(0.0, |(_, v)| (v / steady.abs() - 1.0) * 100.0),
    })
}

pub(super) fn run(base: &Base, p: &mut Params) -> Result<Outcome, String> {
    let target = p.get("lat_acc_mps2", 4.0, 0.1, 15.0)?;
    let rate = p.get("swa_rate_degps", 400.0, 10.0, 2000.0)?;
    let hold = p.get("hold_s", 5.0, 1.0, 60.0)?;
    let dt = p.get("output_dt_s", 0.002, 1e-4, 0.05)?;
    let speed = base.speed_kmh;
    let u = speed / 3.6;
    let ratio = base.vehicle.steering_ratio;
    // the linear car's steer for the target, then scaled to what the car gives (twice at most)
    let mut delta = base.linear_steer_rad(u, target).to_degrees();
    let t_start = 0.5;
    let mut runs = Vec::new();
    let (out, t50) = loop {
        let ramp = delta.abs() * ratio / rate;
        let end = t_start + ramp + hold;
        let m = json!({"kind": "steer_table", "points": [[0.0, 0.0], [t_start, 0.0], [t_start + ramp, delta], [end, delta]]});
        let sc = base.scenario(
            &format!("ISO 7401 step steer {delta:.3} deg at {speed} km/h"),
            m,
            speed,
            end,
            dt,
            None,
        )?;
        let out = simulate(&sc);
        let t = col(&out, "t_s");
        let ay = mean_over(t, col(&out, "lat_acc_mps2"), end - 0.5, end);
        let t50 = t_start + ramp / 2.0;
        let good = (ay / target - 1.0).abs() <= 0.02 || runs.len() >= 2 || out.summary.lost_control;
        runs.push((format!("step {delta:.3} deg"), out));
        if good {
            break (runs.len() - 1, t50);
        }
        delta *= target / ay;
    };
    let o: &RunOutput = &runs[out].1;
    if o.summary.lost_control {
        return Err(format!(
            "the car lost control in the step steer: {}",
            o.summary.warnings.join("; ")
        ));
    }
    let t = col(o, "t_s");
    let delta_rad = delta.to_radians();
    let mut metrics = Map::new();
    for (prefix, ch, scale) in [
        ("yaw_rate", "yaw_rate_degps", std::f64::consts::PI / 180.0),
        ("lat_acc", "lat_acc_mps2", 1.0),
    ] {
        let y: Vec<f64> = col(o, ch).iter().map(|v| v * scale).collect();
        let r = step_response(t, &y, t50, 0.5)
            .ok_or_else(|| format!("the {ch} response does not reach 90 % of its steady value"))?;
        metrics.insert(format!("{prefix}_gain_ss_per_s"), num(r.steady / delta_rad));
        metrics.insert(format!("{prefix}_response_time_s"), num(r.response_time_s));
        metrics.insert(
            format!("{prefix}_peak_response_time_s"),
            r.peak_response_time_s.map_or(serde_json::Value::Null, num),
        );
        metrics.insert(format!("{prefix}_overshoot_pct"), num(r.overshoot_pct));
    }
    let end = *t.last().unwrap_or(&0.0);
    metrics.insert("steer_deg".into(), num(delta));
    metrics.insert("swa_deg".into(), num(delta * ratio));
    metrics.insert(
        "lat_acc_ss_mps2".into(),
        num(mean_over(t, col(o, "lat_acc_mps2"), end - 0.5, end)),
    );
    metrics.insert(
        "yaw_rate_ss_degps".into(),
        num(mean_over(t, col(o, "yaw_rate_degps"), end - 0.5, end)),
    );
    metrics.insert("t50_s".into(), num(t50));
    metrics.insert("speed_kmh".into(), num(speed));
    // the run the metrics come from is the last
    let last = runs.len() - 1;
    runs.swap(out, last);
    Ok(Outcome {
        test: "iso7401-step",
        metrics,
        pass: None,
        criteria: vec![],
        runs,
    })
}
