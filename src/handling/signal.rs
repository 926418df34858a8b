//! Signal measurements the tests share: level crossings and sine fits.

use nalgebra::{Matrix3, Vector3};

/// The first time at or after `t[from]` where `y` reaches `level` (from below for a positive
/// level, from above for a negative one), linear between samples.
pub fn crossing_time(t: &[f64], y: &[f64], level: f64, from: usize) -> Option<f64> {
    let up = level >= 0.0;
    let reached = |v: f64| if up { v >= level } else { v <= level };
    for i in from.max(1)..t.len().min(y.len()) {
        if reached(y[i]) && !reached(y[i - 1]) {
            let w = (level - y[i - 1]) / (y[i] - y[i - 1]);
            return Some(t[i - 1] + w * (t[i] - t[i - 1]));
        }
        if i == from.max(1) && reached(y[i - 1]) {
            return Some(t[i - 1]);
        }
    }
    None
}

/// y ≈ a sin(ωt) + b cos(ωt) + c over the samples with t in [t0, t1] (least squares).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SineFit {
    pub amplitude: f64,
    /// phase of a sin(ωt + φ), rad
    pub phase_rad: f64,
    pub offset: f64,
}

pub fn sine_fit(t: &[f64], y: &[f64], omega: f64, t0: f64, t1: f64) -> Option<SineFit> {
    let mut m = Matrix3::zeros();
    let mut r = Vector3::zeros();
    for (&ti, &yi) in t.iter().zip(y) {
        if ti < t0 || ti > t1 {
            continue;
        }
        let (s, c) = crate::math::sin_cos(omega * ti);
        let v = Vector3::new(s, c, 1.0);
        m += v * v.transpose();
        r += v * yi;
    }
    let x = m.lu().solve(&r)?;
    Some(SineFit {
        amplitude: crate::math::hypot(x[0], x[1]),
        phase_rad: crate::math::atan2(x[1], x[0]),
        offset: x[2],
    })
}

/// The mean of `y` over the samples with t in [t0, t1].
pub fn mean_over(t: &[f64], y: &[f64], t0: f64, t1: f64) -> f64 {
    let (mut s, mut n) = (0.0, 0usize);
    for (&ti, &yi) in t.iter().zip(y) {
        if ti >= t0 && ti <= t1 {
            s += yi;
            n += 1;
        }
    }
    if n > 0 {
        s / n as f64
    } else {
        f64::NAN
    }
}

/// `y` at time `at`, linear between samples (None outside the run).
pub fn value_at(t: &[f64], y: &[f64], at: f64) -> Option<f64> {
    let i = t.partition_point(|&x| x < at);
    if i == 0 {
        return (t.first() == Some(&at)).then(|| y[0]);
    }
    if i >= t.len() {
        return None;
    }
    let w = (at - t[i - 1]) / (t[i] - t[i - 1]);
    Some(y[i - 1] + w * (y[i] - y[i - 1]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_of_a_line() {
        let t: Vec<f64> = (0..=10).map(f64::from).collect();
        let y: Vec<f64> = t.iter().map(|x| 2.0 * x).collect();
        assert_eq!(crossing_time(&t, &y, 5.0, 0), Some(2.5));
        let neg: Vec<f64> = y.iter().map(|v| -v).collect();
        assert_eq!(crossing_time(&t, &neg, -5.0, 0), Some(2.5));
        assert_eq!(crossing_time(&t, &y, 50.0, 0), None);
        assert_eq!(value_at(&t, &y, 2.25), Some(4.5));
    }

    #[test]
    fn sine_fit_recovers_amplitude_phase_and_offset() {
        let w = 2.0 * std::f64::consts::PI * 0.7;
        let t: Vec<f64> = (0..2000).map(|i| f64::from(i) * 0.005).collect();
        let y: Vec<f64> = t.iter().map(|x| 3.0 * (w * x - 0.4).sin() + 0.25).collect();
        let f = sine_fit(&t, &y, w, 1.0, 9.0).unwrap();
        assert!((f.amplitude - 3.0).abs() < 1e-9 && (f.phase_rad + 0.4).abs() < 1e-9);
        assert!((f.offset - 0.25).abs() < 1e-9);
    }
}
