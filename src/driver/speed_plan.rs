//! Speed planning (`driver.speed_plan`, the thesis's future work, ch. 9): the speed to hold
//! along the reference path. At every station the speed is at most sqrt(a_lat,max / |κ|) and
//! `max_kmh`; a backward pass brings it down ahead of each corner within the braking limit
//! (v² ≤ v_next² + 2·a_brake·Δs) and a forward pass up after it within the acceleration limit,
//! starting from the run's initial speed.

use super::reference_path::{PathShape, ReferencePath};
use crate::scenario::SpeedPlanCfg;

/// Station spacing of the planned profile, m.
const PLAN_STEP_M: f64 = 0.5;

pub struct SpeedPlan {
    path: ReferencePath,
    step_m: f64,
    /// planned speed at stations 0, step, 2 step, ..., m/s
    speed_mps: Vec<f64>,
    lat_acc_max_mps2: f64,
    max_mps: f64,
    hint: usize,
}

impl SpeedPlan {
    pub fn new(
        cfg: &SpeedPlanCfg,
        path_m: &[[f64; 2]],
        shape: PathShape,
        start_mps: f64,
    ) -> SpeedPlan {
        let path = ReferencePath::new(path_m, shape);
        let n = (path.length_m() / PLAN_STEP_M).ceil().max(1.0) as usize;
        let step_m = path.length_m() / n as f64;
        let max_mps = cfg.max_kmh / 3.6;
        let mut plan = SpeedPlan {
            path,
            step_m,
            speed_mps: Vec::new(),
            lat_acc_max_mps2: cfg.lat_acc_max_mps2,
            max_mps,
            hint: 0,
        };
        // the corner limit at every station, and between two stations the lower of the two
        // ends (the curvature is linear between the path's vertices, the limit is not)
        let mut v: Vec<f64> = (0..=n)
            .map(|i| plan.corner_limit_mps(i as f64 * step_m))
            .collect();
        for i in 0..n {
            let mid = plan.corner_limit_mps((i as f64 + 0.5) * step_m);
            v[i] = v[i].min(mid);
            v[i + 1] = v[i + 1].min(mid);
        }
        v[0] = v[0].min(start_mps.max(0.0));
        for i in (0..n).rev() {
            v[i] = v[i].min((v[i + 1] * v[i + 1] + 2.0 * cfg.decel_max_mps2 * step_m).sqrt());
        }
        for i in 1..=n {
            v[i] = v[i].min((v[i - 1] * v[i - 1] + 2.0 * cfg.accel_max_mps2 * step_m).sqrt());
        }
        plan.speed_mps = v;
        plan
    }

    /// sqrt(a_lat,max / |κ(s)|), at most `max_kmh`, m/s.
    pub fn corner_limit_mps(&self, s: f64) -> f64 {
        let k = self.path.curvature_at(s).abs();
        if k * self.max_mps * self.max_mps <= self.lat_acc_max_mps2 {
            self.max_mps
        } else {
            (self.lat_acc_max_mps2 / k).sqrt()
        }
    }

    /// The planned speed at station `s` (the end's beyond the ends), m/s: the profile between
    /// its stations, never above the corner limit at `s` itself.
    pub fn speed_at_station(&self, s: f64) -> f64 {
        let last = self.speed_mps.len() - 1;
        let f = (s / self.step_m).clamp(0.0, last as f64);
        let i = (f.floor() as usize).min(last.saturating_sub(1));
        let w = f - i as f64;
        let v = self.speed_mps[i] + w * (self.speed_mps[(i + 1).min(last)] - self.speed_mps[i]);
        v.min(self.corner_limit_mps(s))
    }

    /// The planned speed where the car at `pos` is, m/s.
    pub fn speed_at(&mut self, pos: [f64; 2]) -> f64 {
        let p = self.path.project(pos, self.hint);
        self.hint = p.segment;
        self.speed_at_station(p.station_m)
    }

    pub fn path(&self) -> &ReferencePath {
        &self.path
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg(max_kmh: f64, lat: f64) -> SpeedPlanCfg {
        SpeedPlanCfg {
            max_kmh,
            lat_acc_max_mps2: lat,
            accel_max_mps2: 2.0,
            decel_max_mps2: 4.0,
        }
    }

    #[test]
    fn straight_path_accelerates_within_the_limit() {
        // from 10 m/s with 2 m/s²: v² = 100 + 4 s, capped at 20 m/s (reached at s = 75 m)
        let p = SpeedPlan::new(
            &cfg(72.0, 8.0),
            &[[0.0, 0.0], [200.0, 0.0]],
            PathShape::Polyline,
            10.0,
        );
        for s in [0.0f64, 20.0, 50.0, 74.0, 100.0, 199.0] {
            let want = (100.0 + 4.0 * s).sqrt().min(20.0);
            assert!((p.speed_at_station(s) - want).abs() < 0.01, "s = {s}");
        }
    }

    #[test]
    fn on_a_circle_the_speed_is_the_lateral_limit() {
        // radius 25 m, 8 m/s²: sqrt(8 * 25) = 14.14 m/s, from a start at that speed
        let r: f64 = 25.0;
        let pts: Vec<[f64; 2]> = (0..=36)
            .map(|i| {
                let a = (i as f64 * 10.0).to_radians();
                [r * a.sin(), r - r * a.cos()]
            })
            .collect();
        let p = SpeedPlan::new(&cfg(100.0, 8.0), &pts, PathShape::Polyline, 14.0);
        let v_lim = (8.0 * r).sqrt();
        // a 10-degree polyline's corner circles are the circle itself
        let v = p.speed_at_station(80.0);
        assert!(
            v <= v_lim * (1.0 + 1e-9) && v > v_lim * 0.98,
            "{v} vs {v_lim}"
        );
    }
}
