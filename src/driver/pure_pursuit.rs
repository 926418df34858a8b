//! Pure pursuit (Coulter 1992, "Implementation of the pure pursuit path tracking algorithm",
//! CMU-RI-TR-92-01): steer the rear axle onto the circle that passes through the goal point, the
//! point of the reference path ahead at the look-ahead distance Ld = Ld0 + k·U from the rear axle:
//! δ = atan(2 L sin α / Ld), α the goal's bearing from the car's heading.

use super::path_follower::{CarPose, SteeringLaw};
use super::reference_path::ReferencePath;
use crate::math as m;

pub struct PurePursuit {
    pub lookahead_m: f64,
    pub lookahead_gain_s: f64,
    hint: usize,
}

impl PurePursuit {
    pub fn new(lookahead_m: f64, lookahead_gain_s: f64) -> PurePursuit {
        PurePursuit {
            lookahead_m,
            lookahead_gain_s,
            hint: 0,
        }
    }
}

impl SteeringLaw for PurePursuit {
    fn road_wheel_angle_rad(&mut self, car: &CarPose, path: &ReferencePath) -> f64 {
        let rear = car.point_ahead(-car.b_m);
        let ld = self.lookahead_m + self.lookahead_gain_s * car.u_mps.abs();
        let foot = path.project(rear, self.hint);
        self.hint = foot.segment;
        let goal = path.point_at_distance(rear, foot.station_m, ld);
        let (gx, gy) = car.to_body(goal, rear);
        let alpha = m::atan2(gy, gx);
        m::atan(2.0 * car.wheelbase_m * m::sin(alpha) / ld)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::driver::path_follower::test_car as car;
    use crate::driver::reference_path::PathShape;

    /// Heading along a straight path 1 m to its right: the goal on the path at Ld from the rear
    /// axle is 1 m to the left, sin α = 1/Ld, so δ = atan(2 L / Ld²).
    #[test]
    fn offset_from_a_straight_path() {
        let path = ReferencePath::new(&[[-50.0, 1.0], [200.0, 1.0]], PathShape::Polyline);
        let mut law = PurePursuit::new(2.0, 0.1);
        let d = law.road_wheel_angle_rad(&car(0.0, 0.0, 0.0, 10.0), &path);
        let ld: f64 = 2.0 + 0.1 * 10.0;
        assert!((d - (2.0 * 2.5 / (ld * ld)).atan()).abs() < 1e-12, "{d}");
    }

    /// On the path, heading 30 deg to its left: the goal is Ld ahead on the path, at bearing
    /// -30 deg, δ = atan(2 L sin(-30°) / Ld).
    #[test]
    fn heading_error_on_the_path() {
        let path = ReferencePath::new(&[[-50.0, 0.0], [200.0, 0.0]], PathShape::Polyline);
        let mut law = PurePursuit::new(4.0, 0.0);
        // the rear axle on the path: the CG 1.5 m ahead of it along 30 deg
        let yaw = 30f64.to_radians();
        let c = car(1.5 * yaw.cos(), 1.5 * yaw.sin(), yaw, 5.0);
        let d = law.road_wheel_angle_rad(&c, &path);
        assert!(
            (d - (2.0 * 2.5 * (-yaw).sin() / 4.0).atan()).abs() < 1e-12,
            "{d}"
        );
    }
}
