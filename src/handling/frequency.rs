//! ISO 7401 frequency response, by the sine method: at the test speed, one run per frequency
//! with a small sine steer (sized for 2 m/s² steady lateral acceleration in the linear car);
//! after the start transient, a least-squares sine at the input frequency is fitted to the
//! road-wheel steer, the yaw rate and the lateral acceleration over whole periods. Gain and
//! phase (negative = lag) from 0.1 to 2 Hz, the resonance of the yaw-rate gain, the 1 Hz values.

use super::signal::sine_fit;
use super::{col, num, simulate, Base, Outcome, Params};
use serde_json::{json, Map, Value};

/// The test frequencies, Hz.
pub const FREQUENCIES_HZ: [f64; 16] = [
    0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0,
];

/// Gain and phase of one channel at one frequency.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    pub hz: f64,
    pub gain: f64,
    pub phase_deg: f64,
}

/// Phase of `out` minus `inp` in degrees, in (-360, 0] for a lag that grows past -180.
fn phase_deg(out: f64, inp: f64) -> f64 {
    let mut d = (out - inp).to_degrees();
    while d > 90.0 {
        d -= 360.0;
    }
    while d <= -360.0 {
        d += 360.0;
    }
    d
}

pub(super) fn run(base: &Base, p: &mut Params) -> Result<Outcome, String> {
    let ay = p.get("lat_acc_mps2", 2.0, 0.05, 10.0)?;
    let settle = p.get("settle_s", 3.0, 0.5, 60.0)?;
    let periods = p.get("fit_periods", 3.0, 1.0, 20.0)?.round();
    let speed = base.speed_kmh;
    let delta = base.linear_steer_rad(speed / 3.6, ay).to_degrees();
    let mut runs = Vec::new();
    let mut yaw = Vec::new();
    let mut lat = Vec::new();
    for hz in FREQUENCIES_HZ {
        let period = 1.0 / hz;
        // the transient first (at least one period), then whole periods for the fit
        let t0 = (settle / period).ceil().max(1.0) * period;
        let end = t0 + periods * period;
        let m = json!({"kind": "sine_steer", "amplitude_deg": delta, "period_s": period});
        let sc = base.scenario(
            &format!("ISO 7401 sine steer {hz} Hz at {speed} km/h"),
            m,
            speed,
            end,
            (period / 200.0).min(0.01),
            None,
        )?;
        let o = simulate(&sc);
        if o.summary.lost_control {
            return Err(format!(
                "the car lost control at {hz} Hz: {}",
                o.summary.warnings.join("; ")
            ));
        }
        let t = col(&o, "t_s");
        let w = 2.0 * std::f64::consts::PI * hz;
        let fit = |ch: &str, scale: f64| {
            let y: Vec<f64> = col(&o, ch).iter().map(|v| v * scale).collect();
            sine_fit(t, &y, w, t0, end).ok_or_else(|| format!("no sine fit for {ch} at {hz} Hz"))
        };
        let d = fit("steer_deg", std::f64::consts::PI / 180.0)?;
        let r = fit("yaw_rate_degps", std::f64::consts::PI / 180.0)?;
        let a = fit("lat_acc_mps2", 1.0)?;
        yaw.push(Point {
            hz,
            gain: r.amplitude / d.amplitude,
            phase_deg: phase_deg(r.phase_rad, d.phase_rad),
        });
        lat.push(Point {
            hz,
            gain: a.amplitude / d.amplitude,
            phase_deg: phase_deg(a.phase_rad, d.phase_rad),
        });
        runs.push((format!("{hz} Hz"), o));
    }
    let at_1hz = |v: &[Point]| {
        *v.iter()
            .find(|q| q.hz == 1.0)
            .expect("1 Hz is a test frequency")
    };
    let (y1, a1) = (at_1hz(&yaw), at_1hz(&lat));
    let mut metrics = Map::new();
    metrics.insert("yaw_rate_gain_1hz_per_s".into(), num(y1.gain));
    metrics.insert("yaw_rate_phase_1hz_deg".into(), num(y1.phase_deg));
    let (res_hz, res_gain) = resonance(&yaw);
    metrics.insert(
        "yaw_rate_resonance_hz".into(),
        res_hz.map_or(Value::Null, num),
    );
    metrics.insert("yaw_rate_gain_peak_per_s".into(), num(res_gain));
    metrics.insert("yaw_rate_gain_low_per_s".into(), num(yaw[0].gain));
    metrics.insert("yaw_rate_peak_ratio".into(), num(res_gain / yaw[0].gain));
    metrics.insert("lat_acc_gain_1hz_per_s".into(), num(a1.gain));
    metrics.insert("lat_acc_phase_1hz_deg".into(), num(a1.phase_deg));
    metrics.insert("steer_amplitude_deg".into(), num(delta));
    metrics.insert("speed_kmh".into(), num(speed));
    metrics.insert(
        "bode".into(),
        Value::Array(
            yaw.iter()
                .zip(&lat)
                .map(|(r, a)| {
                    json!({"hz": r.hz, "yaw_rate_gain_per_s": num(r.gain), "yaw_rate_phase_deg": num(r.phase_deg),
                           "lat_acc_gain_per_s": num(a.gain), "lat_acc_phase_deg": num(a.phase_deg)})
                })
                .collect(),
        ),
    );
    Ok(Outcome {
        test: "iso7401-frequency",
        metrics,
        pass: None,
        criteria: vec![],
        runs,
    })
}

/// The frequency and gain of the yaw-rate gain's peak: a parabola in log frequency through the
/// largest point and its neighbours; no resonance (None) when the gain only falls from the
/// lowest frequency.
fn resonance(v: &[Point]) -> (Option<f64>, f64) {
    let (k, best) =
        v.iter().enumerate().fold(
            (0, v[0]),
            |acc, (i, q)| if q.gain > acc.1.gain { (i, *q) } else { acc },
        );
    if k == 0 || k + 1 == v.len() {
        return (None, best.gain);
    }
    let (x0, x1, x2) = (v[k - 1].hz.ln(), v[k].hz.ln(), v[k + 1].hz.ln());
    let (g0, g1, g2) = (v[k - 1].gain, v[k].gain, v[k + 1].gain);
    // vertex of the parabola through the three points
    let d01 = (g1 - g0) / (x1 - x0);
    let d12 = (g2 - g1) / (x2 - x1);
    let c = (d12 - d01) / (x2 - x0);
    if c >= 0.0 {
        return (Some(best.hz), best.gain);
    }
    let xv = 0.5 * (x0 + x1) - d01 / (2.0 * c);
    let gv = g1 + d01 * (xv - x1) + c * (xv - x0) * (xv - x1);
    (Some(xv.exp()), gv.max(best.gain))
}
