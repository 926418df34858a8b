//! The path-tracking metrics every path driver is judged by, from one piece of code: the
//! cross-track error of the CG to the polyline through the start and the targets (RMS and
//! largest, over the output samples), the heading error to the nearest segment (RMS), and the
//! steering effort as the RMS of the steering-wheel rate between the driver's samples.

use crate::driver::path_follower::wrap_rad;
use crate::math as m;

#[derive(Clone, Debug, Default)]
pub struct Tracking {
    segments: Vec<Segment>,
    samples: u64,
    cross_track_sq_sum: f64,
    cross_track_max_sq: f64,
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

/// One segment of the polyline, with what every sample's distance needs.
#[derive(Clone, Copy, Debug)]
struct Segment {
    start: [f64; 2],
    /// end minus start
    d: [f64; 2],
    /// 1 / |d|² (0 for a segment of no length)
    inv_len_sq: f64,
    heading_rad: f64,
}

impl Segment {
    /// Squared distance of `q` from the segment (`targets::point_segment_distance_sq`, with
    /// the segment's own numbers computed once).
    fn distance_sq(&self, q: [f64; 2]) -> f64 {
        let (px, py) = (q[0] - self.start[0], q[1] - self.start[1]);
        let t = ((px * self.d[0] + py * self.d[1]) * self.inv_len_sq).clamp(0.0, 1.0);
        m::sq(px - t * self.d[0]) + m::sq(py - t * self.d[1])
    }
}

impl Tracking {
    /// The metrics to the polyline `path` (the start and the targets).
    pub fn new(path: &[[f64; 2]]) -> Tracking {
        let segments = path
            .windows(2)
            .map(|w| {
                let d = [w[1][0] - w[0][0], w[1][1] - w[0][1]];
                let l2 = d[0] * d[0] + d[1] * d[1];
                Segment {
                    start: w[0],
                    d,
                    inv_len_sq: if l2 > 0.0 { 1.0 / l2 } else { 0.0 },
                    heading_rad: m::atan2(d[1], d[0]),
                }
            })
            .collect();
        Tracking {
            segments,
            ..Default::default()
        }
    }

    /// The car's CG at `pos` with heading `yaw_rad` at an output sample.
    pub fn pose(&mut self, pos: [f64; 2], yaw_rad: f64) {
        let mut nearest: Option<(f64, &Segment)> = None;
        for s in &self.segments {
            let d_sq = s.distance_sq(pos);
            if nearest.is_none_or(|(best, _)| d_sq < best) {
                nearest = Some((d_sq, s));
            }
        }
        let Some((d_sq, seg)) = nearest else {
            return;
        };
        let mut e = yaw_rad - seg.heading_rad;
        if e.abs() > std::f64::consts::PI {
            e = wrap_rad(e);
        }
        self.samples += 1;
        self.cross_track_sq_sum += d_sq;
        self.cross_track_max_sq = self.cross_track_max_sq.max(d_sq);
        self.heading_error_sq_sum += e * e;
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
            cross_track_max_m: self.cross_track_max_sq.sqrt(),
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
        let mut t = Tracking::new(&path);
        for i in 0..50 {
            t.pose([i as f64, 1.0], 0.0);
            t.pose([i as f64 + 0.5, -3.0], 0.0);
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
        let mut t = Tracking::new(&path);
        t.pose([5.0, 0.0], 10f64.to_radians());
        t.pose([10.0, 6.0], 70f64.to_radians());
        let m = t.metrics();
        assert!((m.heading_error_rms_deg - 250f64.sqrt()).abs() < 1e-9);
        assert_eq!(m.cross_track_max_m, 0.0);
    }

    /// The precomputed segment distance is the one the targets' misses use.
    #[test]
    fn segment_distance_equals_the_point_segment_distance() {
        use crate::driver::targets::point_segment_distance_sq;
        let (a, b) = ([1.0, 2.0], [7.0, -3.0]);
        let t = Tracking::new(&[a, b]);
        for q in [[0.0, 0.0], [4.0, 1.0], [9.0, -5.0], [1.0, 2.0], [-3.0, 8.0]] {
            let (got, want) = (
                t.segments[0].distance_sq(q),
                point_segment_distance_sq(q, a, b),
            );
            assert!(
                (got - want).abs() <= 1e-12 * want.max(1.0),
                "{q:?}: {got} vs {want}"
            );
        }
    }

    /// A sine steer of amplitude A (deg) and frequency w sampled finely: the rate's RMS is
    /// A w / sqrt(2).
    #[test]
    fn steer_rate_rms_of_a_sine() {
        let (a, w, dt) = (30.0, 2.0, 1e-3);
        let mut t = Tracking::new(&[]);
        let n = (2.0 * std::f64::consts::PI / w / dt).round() as usize * 5;
        for i in 0..=n {
            let ti = i as f64 * dt;
            t.steer(ti, a * (w * ti).sin());
        }
        let want = a * w / 2f64.sqrt();
        assert!((t.metrics().steer_rate_rms_degps - want).abs() < 1e-3 * want);
    }
}
