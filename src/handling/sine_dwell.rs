//! Sine with dwell (FMVSS 126 S7.9, UN R140 / GTR 8), the ESC test. A at the test speed is the
//! steering-wheel angle at which a slowly increasing steer (13.5 deg/s) reaches 0.3 g. Each run
//! enters at the test speed and coasts (no throttle; a model without a speed state holds it): a
//! 0.7 Hz steering-wheel sine of amplitude k·A, held for 500 ms at the second half-wave's peak
//! and then returned to zero (completion of steer, COS). k = 1.5, 2, ..., up to 6.5 A or 270 deg.
//! Criteria: the yaw rate 1.00 s after COS at most 35 % of the first yaw-rate peak after the
//! steer changes sign, 1.75 s after COS at most 20 %; the lateral displacement of the CG 1.07 s
//! after the beginning of steer (BOS) at least 1.83 m at amplitudes of 5 A and more (vehicles up
//! to 3,500 kg).

use super::signal::{crossing_time, value_at};
use super::{col, num, simulate, Base, Criterion, Outcome, Params};
use crate::run::RunOutput;
use crate::tyre::G_MPS2;
use serde_json::{json, Map, Value};

pub const FREQUENCY_HZ: f64 = 0.7;
pub const DWELL_S: f64 = 0.5;
/// The steer starts (BOS) after this much straight running, s.
pub const BOS_S: f64 = 0.5;

/// The steering-wheel angle of the sine with dwell at time `t` after BOS, for amplitude `a`.
pub fn swa_deg(t: f64, a: f64) -> f64 {
    let w = 2.0 * std::f64::consts::PI * FREQUENCY_HZ;
    let peak2 = 0.75 / FREQUENCY_HZ;
    if t <= 0.0 {
        0.0
    } else if t <= peak2 {
        a * (w * t).sin()
    } else if t <= peak2 + DWELL_S {
        -a
    } else if t <= 1.0 / FREQUENCY_HZ + DWELL_S {
        a * (w * (t - DWELL_S)).sin()
    } else {
        0.0
    }
}

/// Completion of steer after BOS, s.
pub fn cos_s() -> f64 {
    1.0 / FREQUENCY_HZ + DWELL_S
}

/// The regulation's figures of one run (times from the run's start).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Figures {
    /// the first yaw-rate peak after the steer changes sign, deg/s (signed)
    pub yaw_rate_peak_degps: f64,
    pub ratio_1s_pct: f64,
    pub ratio_175s_pct: f64,
    pub lateral_displacement_107s_m: f64,
}

/// The figures from a run's channels; `bos` is the time of the beginning of steer.
pub fn figures(t: &[f64], yaw_rate_degps: &[f64], y_m: &[f64], bos: f64) -> Option<Figures> {
    let reversal = bos + 0.5 / FREQUENCY_HZ;
    let cos = bos + cos_s();
    // the first extreme (negative: the second half-wave turns right) after the reversal
    let from = t.partition_point(|&x| x < reversal);
    let mut peak = None;
    for i in from.max(1)..yaw_rate_degps.len().saturating_sub(1) {
        let (a, b, c) = (
            -yaw_rate_degps[i - 1],
            -yaw_rate_degps[i],
            -yaw_rate_degps[i + 1],
        );
        if b > 0.0 && b >= a && b > c {
            peak = Some(yaw_rate_degps[i]);
            break;
        }
    }
    let peak = peak?;
    let at = |tt: f64| value_at(t, yaw_rate_degps, tt);
    Some(Figures {
        yaw_rate_peak_degps: peak,
        ratio_1s_pct: at(cos + 1.0)? / peak * 100.0,
        ratio_175s_pct: at(cos + 1.75)? / peak * 100.0,
        lateral_displacement_107s_m: value_at(t, y_m, bos + 1.07)? - value_at(t, y_m, bos)?,
    })
}

pub(super) fn run(base: &Base, p: &mut Params) -> Result<Outcome, String> {
    let speed = base.speed_kmh;
    let ratio = base.vehicle.steering_ratio;
    let slow_rate = p.get("slow_steer_degps", 13.5, 1.0, 100.0)?;
    let max_k = p.get("max_multiple", 6.5, 1.5, 20.0)?;
    let max_swa = p.get("max_swa_deg", 270.0, 10.0, 1080.0)?;
    // the thesis's yaw-rate controller as the ESC (4DOF): 1 on, 0 off
    let esc_on = p.get("esc", 0.0, 0.0, 1.0)? >= 0.5;
    if esc_on && !crate::models::by_name(base.model).is_some_and(|m| m.caps.wheels) {
        return Err(format!(
            "--param esc=1 needs the 4dof or 6dof model (the ESC brakes single wheels), got {}",
            base.model
        ));
    }
    let mut runs = Vec::new();
    // A: the slowly increasing steer to 0.3 g
    let end = 40.0;
    let m = json!({"kind": "ramp_steer", "rate_deg_per_s": slow_rate / ratio, "max_deg": 45.0});
    let sc = base.scenario(
        &format!("slowly increasing steer at {speed} km/h"),
        m,
        speed,
        end,
        0.01,
        None,
    )?;
    let o = simulate(&sc);
    let t = col(&o, "t_s");
    let ay = col(&o, "lat_acc_mps2");
    let t03 = crossing_time(t, ay, 0.3 * G_MPS2, 0).ok_or_else(|| {
        format!("the slowly increasing steer at {speed} km/h never reached 0.3 g")
    })?;
    let a = value_at(t, col(&o, "swa_deg"), t03).unwrap_or(f64::NAN);
    runs.push(("slowly increasing steer".to_string(), o));
    // the series
    let mut series = Vec::new();
    let mut k: f64 = 1.5;
    loop {
        let amp = (k * a).min(max_swa);
        let dt = 0.005;
        let end_t = BOS_S + cos_s() + 2.5;
        let n = (end_t / dt).round() as usize;
        let pts: Vec<Value> = (0..=n)
            .map(|i| {
                let ti = i as f64 * dt;
                json!([ti, swa_deg(ti - BOS_S, amp) / ratio])
            })
            .collect();
        let m = json!({"kind": "steer_table", "points": pts});
        let sc = base.scenario_with(
            &format!("sine with dwell {amp:.1} deg at {speed} km/h"),
            m,
            speed,
            end_t,
            0.005,
            None,
            esc_on.then(|| json!({})),
        )?;
        let o: RunOutput = simulate(&sc);
        let f = figures(
            col(&o, "t_s"),
            col(&o, "yaw_rate_degps"),
            col(&o, "y_m"),
            BOS_S,
        );
        series.push((
            k,
            amp,
            f,
            o.summary.lost_control,
            o.summary.max_brake_pressure_mpa,
        ));
        runs.push((format!("{:.2} A", amp / a), o));
        if amp >= max_swa - 1e-9 || k >= max_k - 1e-9 {
            break;
        }
        k += 0.5;
    }
    let mut criteria = Vec::new();
    let mut worst_1s: f64 = f64::NEG_INFINITY;
    let mut worst_175: f64 = f64::NEG_INFINITY;
    let mut lat_at_5a = f64::INFINITY;
    let light = base.vehicle.mass_kg <= 3500.0;
    let mut rows = Vec::new();
    for (k, amp, f, lost, brake) in &series {
        let Some(f) = f else {
            rows.push(
                json!({"multiple": k, "swa_deg": num(*amp), "lost_control": lost, "figures": null}),
            );
            criteria.push(Criterion::at_most(
                format!("{amp:.0} deg: a yaw-rate peak after the reversal"),
                f64::NAN,
                0.0,
            ));
            continue;
        };
        worst_1s = worst_1s.max(f.ratio_1s_pct);
        worst_175 = worst_175.max(f.ratio_175s_pct);
        criteria.push(Criterion::at_most(
            format!("{amp:.0} deg: yaw rate 1.00 s after COS, % of peak"),
            f.ratio_1s_pct,
            35.0,
        ));
        criteria.push(Criterion::at_most(
            format!("{amp:.0} deg: yaw rate 1.75 s after COS, % of peak"),
            f.ratio_175s_pct,
            20.0,
        ));
        if *k >= 5.0 - 1e-9 && light {
            lat_at_5a = lat_at_5a.min(f.lateral_displacement_107s_m.abs());
            criteria.push(Criterion::at_least(
                format!("{amp:.0} deg: lateral displacement 1.07 s after BOS, m"),
                f.lateral_displacement_107s_m.abs(),
                1.83,
            ));
        }
        rows.push(json!({"multiple": k, "swa_deg": num(*amp), "lost_control": lost, "yaw_rate_peak_degps": num(f.yaw_rate_peak_degps),
                         "yaw_rate_ratio_1s_pct": num(f.ratio_1s_pct), "yaw_rate_ratio_175s_pct": num(f.ratio_175s_pct),
                         "lateral_displacement_107s_m": num(f.lateral_displacement_107s_m),
                         "max_brake_pressure_mpa": brake.map_or(Value::Null, num)}));
    }
    let mut metrics = Map::new();
    metrics.insert("amplitude_a_deg".into(), num(a));
    metrics.insert("yaw_rate_ratio_1s_pct".into(), num(worst_1s));
    metrics.insert("yaw_rate_ratio_175s_pct".into(), num(worst_175));
    metrics.insert("lateral_displacement_107s_m".into(), num(lat_at_5a));
    metrics.insert("entry_speed_kmh".into(), num(speed));
    metrics.insert("esc".into(), json!(esc_on));
    metrics.insert("series".into(), Value::Array(rows));
    let pass = criteria.iter().all(|c| c.pass);
    Ok(Outcome {
        test: "sine-with-dwell",
        metrics,
        pass: Some(pass),
        criteria,
        runs,
    })
}
