//! The path-tracking metrics every path driver is judged by, from one piece of code: the
//! cross-track error of the CG to the polyline through the start and the targets (RMS and
//! largest, over the output samples), the heading error to the nearest segment (RMS), and the
//! steering effort as the RMS of the steering-wheel rate between the driver's samples.

use crate::driver::path_follower::wrap_rad;
use crate::driver::targets::point_segment_distance_sq;
use crate::math as m;

#[derive(Clone, Debug, Default)]
pub struct Tracking {
    samples: u64,
    cross_track_sq_sum: f64,
    cross_track_max_m: f64,
    heading_error_sq_sum: f64,
    /// (time, steering-wheel angle) of the driver's last sample
    last_steer: Option<(f64, f64)>,
    steer_rate_sq_sum: f64,
    steer_rate_samples: u64,
}

/// The metrics at the end of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackingMetrics {
    pub cross_track_rms_m: f64,
    pub cross_track_max_m: f64,
    pub heading_error_rms_deg: f64,
    pub steer_rate_rms_degps: f64,
}

impl Tracking {
    /// The car's CG at `pos` with heading `yaw_rad` at an output sample.
    pub fn pose(&mut self, path: &[[f64; 2]], pos: [f64; 2], yaw_rad: f64) {
        let Some((d_sq, k)) = path
            .windows(2)
            .enumerate()
            .map(|(k, w)| (point_segment_distance_sq(pos, w[0], w[1]), k))
            .min_by(|a, b| a.0.total_cmp(&b.0))
        else {
            return;
        };
        let (a, b) = (path[k], path[k + 1]);
        let seg = m::atan2(b[1] - a[1], b[0] - a[0]);
        self.samples += 1;
        self.cross_track_sq_sum += d_sq;
        self.cross_track_max_m = self.cross_track_max_m.max(d_sq.sqrt());
        self.heading_error_sq_sum += m::sq(wrap_rad(yaw_rad - seg));
    }

    /// The driver's steering-wheel angle at one of its samples.
    pub fn steer(&mut self, t_s: f64, swa_deg: f64) {
        if let Some((t0, a0)) = self.last_steer {
            if t_s > t0 {
                self.steer_rate_sq_sum += m::sq((swa_deg - a0) / (t_s - t0));
                self.steer_rate_samples += 1;
            }
        }
        self.last_steer = Some((t_s, swa_deg));
    }

    pub fn metrics(&self) -> TrackingMetrics {
        let rms = |sum: f64, n: u64| if n > 0 { (sum / n as f64).sqrt() } else { 0.0 };
        TrackingMetrics {
            cross_track_rms_m: rms(self.cross_track_sq_sum, self.samples),
            cross_track_max_m: self.cross_track_max_m,
            heading_error_rms_deg: rms(self.heading_error_sq_sum, self.samples).to_degrees(),
            steer_rate_rms_degps: rms(self.steer_rate_sq_sum, self.steer_rate_samples),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A trajectory 1 m left of a straight path for half its samples and 3 m right for the
    /// other half: RMS sqrt((1 + 9) / 2) = sqrt(5), largest 3.
    #[test]
    fn cross_track_of_a_known_trajectory() {
        let path = [[0.0, 0.0], [100.0, 0.0]];
        let mut t = Tracking::default();
        for i in 0..50 {
            t.pose(&path, [i as f64, 1.0], 0.0);
            t.pose(&path, [i as f64 + 0.5, -3.0], 0.0);
        }
        let m = t.metrics();
        assert!((m.cross_track_rms_m - 5f64.sqrt()).abs() < 1e-12);
        assert_eq!(m.cross_track_max_m, 3.0);
        assert_eq!(m.heading_error_rms_deg, 0.0);
    }

    /// Heading 10 deg off the first segment, then -20 deg off the second (a 90-degree corner):
    /// RMS sqrt((100 + 400) / 2).
    #[test]
    fn heading_error_to_the_nearest_segment() {
        let path = [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]];
        let mut t = Tracking::default();
        t.pose(&path, [5.0, 0.0], 10f64.to_radians());
        t.pose(&path, [10.0, 6.0], 70f64.to_radians());
        let m = t.metrics();
        assert!((m.heading_error_rms_deg - 250f64.sqrt()).abs() < 1e-9);
        assert_eq!(m.cross_track_max_m, 0.0);
    }

    /// A sine steer of amplitude A (deg) and frequency w sampled finely: the rate's RMS is
    /// A w / sqrt(2).
    #[test]
    fn steer_rate_rms_of_a_sine() {
        let (a, w, dt) = (30.0, 2.0, 1e-3);
        let mut t = Tracking::default();
        let n = (2.0 * std::f64::consts::PI / w / dt).round() as usize * 5;
        for i in 0..=n {
            let ti = i as f64 * dt;
            t.steer(ti, a * (w * ti).sin());
        }
        let want = a * w / 2f64.sqrt();
        assert!((t.metrics().steer_rate_rms_degps - want).abs() < 1e-3 * want);
    }
}
