//! A single-point preview driver in the manner of MacAdam's optimal preview control (MacAdam
//! 1981, "Application of an optimal preview control for simulation of closed-loop automobile
//! driving", IEEE Trans. SMC 11(6)): the driver looks one preview time Tp ahead, predicts where
//! the car's present motion takes it then (y = V·Tp + U·r·Tp²/2 across its heading), and asks
//! for the lateral acceleration that closes the gap to the path's point at that distance,
//! ay = U·r + 2·(y_path − y)/Tp². The car's own linear bicycle model turns it into a road-wheel
//! angle by its steady-state gain: δ = (L/U² + K)·ay, K the understeer gradient.

use super::path_follower::{CarPose, SteeringLaw};
use super::reference_path::ReferencePath;

pub struct Preview {
    pub preview_time_s: f64,
    /// K of the linearised car at static loads, rad per m/s²
    pub understeer_gradient_rad_per_mps2: f64,
    hint: usize,
}

/// The shortest preview distance, m (a car standing still still looks ahead).
const MIN_PREVIEW_M: f64 = 1.0;

impl Preview {
    pub fn new(preview_time_s: f64, understeer_gradient_rad_per_mps2: f64) -> Preview {
        Preview {
            preview_time_s,
            understeer_gradient_rad_per_mps2,
            hint: 0,
        }
    }
}

impl SteeringLaw for Preview {
    fn road_wheel_angle_rad(&mut self, car: &CarPose, path: &ReferencePath) -> f64 {
        let tp = self.preview_time_s;
        let u = car.u_mps.abs().max(0.1);
        let cg = car.point_ahead(0.0);
        let foot = path.project(cg, self.hint);
        self.hint = foot.segment;
        let ahead = path.point_at(foot.station_m + (u * tp).max(MIN_PREVIEW_M));
        let (_, y_path) = car.to_body(ahead, cg);
        let y_free = car.v_mps * tp + 0.5 * u * car.yaw_rate_radps * tp * tp;
        let ay = u * car.yaw_rate_radps + 2.0 * (y_path - y_free) / (tp * tp);
        (car.wheelbase_m / (u * u) + self.understeer_gradient_rad_per_mps2) * ay
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::driver::path_follower::CarPose;
    use crate::driver::reference_path::PathShape;

    /// 1 m left of a straight path, heading along it, no lateral velocity or yaw rate: the
    /// previewed point is 1 m to the right, ay = 2 (-1) / Tp², δ = (L/U² + K) ay.
    #[test]
    fn offset_hand_computed() {
        let path = ReferencePath::new(&[[-50.0, 0.0], [500.0, 0.0]], PathShape::Polyline);
        let k = 0.002;
        let mut law = Preview::new(0.8, k);
        let c = CarPose {
            x_m: 0.0,
            y_m: 1.0,
            yaw_rad: 0.0,
            u_mps: 10.0,
            v_mps: 0.0,
            yaw_rate_radps: 0.0,
            a_m: 1.0,
            b_m: 1.5,
            wheelbase_m: 2.5,
        };
        let d = law.road_wheel_angle_rad(&c, &path);
        // the previewed point is 1 m to the right: y_path = -1
        let want = (2.5 / 100.0 + k) * (-2.0 / 0.64);
        assert!((d - want).abs() < 1e-12, "{d} vs {want}");
        // turning at the rate that keeps it on a circle through the previewed point: with
        // V = 0 and r = U κ, y = U r Tp² / 2 and the demand is ay = U r = U² κ
        let r = 0.2;
        let on_arc = CarPose {
            yaw_rate_radps: r,
            y_m: 0.0,
            ..c
        };
        let arc = ReferencePath::new(
            &(0..=90)
                .map(|i| {
                    let a = f64::from(i).to_radians();
                    let rad = 10.0 / r;
                    [rad * a.sin(), rad - rad * a.cos()]
                })
                .collect::<Vec<_>>(),
            PathShape::Spline,
        );
        let mut law = Preview::new(0.8, k);
        let d = law.road_wheel_angle_rad(&on_arc, &arc);
        let want = (2.5 / 100.0 + k) * (10.0 * r);
        assert!((d / want - 1.0).abs() < 0.02, "{d} vs {want}");
    }
}
