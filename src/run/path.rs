//! A path run's progress: which target the driver is after (a target counts as passed once it
//! is reached or behind the car, thesis 5.3.1), the closest approach to every target, and the
//! distance driven.

use crate::driver::targets::{pilot_inputs_at, point_segment_distance_sq, PilotInputs};
use crate::models::{State, IX, IY};
use crate::scenario::{DriverCfg, Scenario, TargetAdvance};

pub struct PathProgress {
    /// index into the path of the target the driver is after (the path's first point is the
    /// start)
    pub target: usize,
    /// the last target has been passed
    pub completed: bool,
    /// closest approach to every target, squared until the end of the run
    miss_sq: Vec<f64>,
    /// every target the driver has gone for (it was current after the advance at a sample)
    approached: Vec<bool>,
    prev_pos: [f64; 2],
    pub distance_m: f64,
}

impl PathProgress {
    pub fn new(sc: &Scenario) -> PathProgress {
        let targets = sc.path_m.len().saturating_sub(1);
        PathProgress {
            target: 1,
            completed: false,
            miss_sq: vec![f64::INFINITY; targets],
            approached: vec![false; targets],
            prev_pos: [0.0, 0.0],
            distance_m: 0.0,
        }
    }

    /// Passes the targets the advance rule says are done (`driver.target_advance`) and
    /// returns the geometry of the current one, which the driver uses at this sample; `yaw` is
    /// the heading's (sine, cosine).
    pub fn advance(
        &mut self,
        path: &[[f64; 2]],
        d: &DriverCfg,
        x: &State,
        yaw: (f64, f64),
    ) -> Option<PilotInputs> {
        let mut now = None;
        let mut moved = false;
        while self.target < path.len() {
            let g = pilot_inputs_at(
                path,
                self.target,
                x[IX],
                x[IY],
                yaw,
                d.wrap_error2,
                d.error2_sign,
            );
            let reached = g.distance_m <= d.reach_radius_m;
            let pass = match d.target_advance {
                TargetAdvance::Behind => reached || g.x1_body_m < 0.0,
                // the current target only, once reached or crossed
                TargetAdvance::Crossing => !moved && (reached || crossed(path, self.target, x)),
            };
            if pass {
                self.target += 1;
                moved = true;
            } else {
                self.approached[self.target - 1] = true;
                now = Some(g);
                break;
            }
        }
        self.completed = self.target >= path.len();
        now
    }

    /// Takes the car's position at output step `step`: the distance driven and the closest
    /// approach of the segment since the last step to every target.
    pub fn record(&mut self, path: &[[f64; 2]], step: usize, x: &State) {
        let pos = [x[IX], x[IY]];
        if step > 0 {
            self.distance_m +=
                crate::math::hypot(pos[0] - self.prev_pos[0], pos[1] - self.prev_pos[1]);
        }
        let from = if step > 0 { self.prev_pos } else { pos };
        for (i, m) in self.miss_sq.iter_mut().enumerate() {
            let d = point_segment_distance_sq(path[i + 1], from, pos);
            if d < *m {
                *m = d;
            }
        }
        self.prev_pos = pos;
    }

    /// The targets passed without being gone for and missed (beyond `hit_radius_m`); targets
    /// the run ended before (time limit, lost control) were not passed and are not skipped.
    pub fn skipped(&self, hit_radius_m: f64) -> usize {
        let passed = self.target.saturating_sub(1).min(self.approached.len());
        self.misses_m()
            .iter()
            .zip(&self.approached)
            .take(passed)
            .filter(|(m, gone_for)| !**gone_for && **m > hit_radius_m)
            .count()
    }

    /// The closest approach to every target, m.
    pub fn misses_m(&self) -> Vec<f64> {
        self.miss_sq.iter().map(|d| d.sqrt()).collect()
    }
}

/// Whether the car at `x` is beyond the line through target `k` square to the segment from
/// point `k - 1` to it.
fn crossed(path: &[[f64; 2]], k: usize, x: &State) -> bool {
    let (a, b) = (path[k - 1], path[k]);
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    (x[IX] - b[0]) * dx + (x[IY] - b[1]) * dy > 0.0
}
