//! The Stanley law (Hoffmann, Tomlin, Montemerlo, Thrun 2007, "Autonomous automobile
//! trajectory tracking for off-road driving: controller design, experimental validation and
//! racing", ACC): δ = θe + atan(k·e / (ks + U)), θe the path's heading at the front axle's
//! foot point minus the car's heading, e the front axle's cross-track error (positive when the
//! axle is right of the path, so that it steers back left), ks a softening speed that keeps the
//! law defined at low speed.

use super::path_follower::{CarPose, SteeringLaw};
use super::reference_path::ReferencePath;
use crate::math as m;

pub struct Stanley {
    pub gain_per_s: f64,
    pub softening_speed_mps: f64,
    hint: usize,
}

impl Stanley {
    pub fn new(gain_per_s: f64, softening_speed_mps: f64) -> Stanley {
        Stanley {
            gain_per_s,
            softening_speed_mps,
            hint: 0,
        }
    }
}

impl SteeringLaw for Stanley {
    fn road_wheel_angle_rad(&mut self, car: &CarPose, path: &ReferencePath) -> f64 {
        let front = car.point_ahead(car.a_m);
        let foot = path.project(front, self.hint);
        self.hint = foot.segment;
        let heading_error = super::path_follower::wrap_rad(foot.heading_rad - car.yaw_rad);
        // the projection's offset is positive to the left of the path: e = -offset
        let e = -foot.offset_m;
        heading_error + m::atan(self.gain_per_s * e / (self.softening_speed_mps + car.u_mps.abs()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::driver::path_follower::test_car as car;
    use crate::driver::reference_path::PathShape;

    /// CG 0.5 m left of a path along +x, heading 10 deg to the left: the front axle is
    /// 0.5 + a sin 10° left, θe = -10°, δ = -10° + atan(-k (0.5 + a sin 10°) / (ks + U)).
    #[test]
    fn offset_and_heading_hand_computed() {
        let path = ReferencePath::new(&[[-50.0, 0.0], [200.0, 0.0]], PathShape::Polyline);
        let mut law = Stanley::new(2.0, 1.0);
        let yaw = 10f64.to_radians();
        let d = law.road_wheel_angle_rad(&car(0.0, 0.5, yaw, 9.0), &path);
        let e = -(0.5 + yaw.sin());
        let want = -yaw + (2.0 * e / (1.0 + 9.0)).atan();
        assert!((d - want).abs() < 1e-12, "{d} vs {want}");
    }

    /// A kinematic bicycle steered by the law from 1 m off a straight line: the front axle
    /// moves along ψ + δ, so ė = -U sin(atan(k e / (ks + U))), and near the line the error
    /// decays as exp(-k U / (ks + U) t), the law's linearisation (Hoffmann et al. 2007).
    #[test]
    fn cross_track_error_decays_at_the_linearised_rate() {
        let path = ReferencePath::new(&[[-50.0, 0.0], [1000.0, 0.0]], PathShape::Polyline);
        let (k, ks, u, l) = (1.5, 1.0, 5.0, 2.5);
        let mut law = Stanley::new(k, ks);
        let (mut xf, mut yf, mut yaw) = (0.0f64, 1.0f64, 0.0f64);
        let dt = 1e-4;
        let mut t = 0.0;
        let mut crossings = Vec::new();
        for level in [0.1, 0.01] {
            while yf > level {
                // the CG a metres behind the front axle
                let c = CarPose {
                    x_m: xf - yaw.cos(),
                    y_m: yf - yaw.sin(),
                    ..car(0.0, 0.0, yaw, u)
                };
                let delta = law.road_wheel_angle_rad(&c, &path);
                xf += u * (yaw + delta).cos() * dt;
                yf += u * (yaw + delta).sin() * dt;
                yaw += u * delta.sin() / l * dt;
                t += dt;
                assert!(t < 60.0, "no decay");
            }
            crossings.push(t);
        }
        let rate = (10f64).ln() / (crossings[1] - crossings[0]);
        let want = k * u / (ks + u);
        assert!((rate / want - 1.0).abs() < 0.01, "{rate} vs {want}");
    }
}
