//! The geometric steering laws as path drivers: each law turns the car's pose and the reference
//! path into a road-wheel angle; this driver adds what they share: the steering ratio, the
//! steering-wheel limit and rate limit, and in a model with speed as a state the PI speed
//! controller.

use super::reference_path::ReferencePath;
use super::speed_pi::SpeedPi;
use super::{Controls, Driver, Observation};
use crate::math as m;
use crate::models::{IPSI, IR, IU, IV, IX, IY};
use crate::scenario::{DriverCfg, GeometricCfg, SteeringLawCfg};
use crate::vehicle::Vehicle;

/// What a steering law sees of the car.
#[derive(Clone, Copy, Debug)]
pub struct CarPose {
    pub x_m: f64,
    pub y_m: f64,
    pub yaw_rad: f64,
    pub u_mps: f64,
    pub v_mps: f64,
    pub yaw_rate_radps: f64,
    pub a_m: f64,
    pub b_m: f64,
    pub wheelbase_m: f64,
}

impl CarPose {
    /// The point `d_m` ahead of the CG on the car's centre line (the front axle at a, the rear
    /// at -b).
    pub fn point_ahead(&self, d_m: f64) -> [f64; 2] {
        let (s, c) = m::sin_cos(self.yaw_rad);
        [self.x_m + d_m * c, self.y_m + d_m * s]
    }
    /// Point `p` in the car's axes with origin `o` (x ahead, y to the left).
    pub fn to_body(&self, p: [f64; 2], o: [f64; 2]) -> (f64, f64) {
        let (s, c) = m::sin_cos(self.yaw_rad);
        let (dx, dy) = (p[0] - o[0], p[1] - o[1]);
        (dx * c + dy * s, dy * c - dx * s)
    }
}

/// A car 2.5 m long between the axles (a = 1, b = 1.5) at a pose, with no lateral velocity or
/// yaw rate: what the laws' tests steer.
#[cfg(test)]
pub(crate) fn test_car(x: f64, y: f64, yaw: f64, u: f64) -> CarPose {
    CarPose {
        x_m: x,
        y_m: y,
        yaw_rad: yaw,
        u_mps: u,
        v_mps: 0.0,
        yaw_rate_radps: 0.0,
        a_m: 1.0,
        b_m: 1.5,
        wheelbase_m: 2.5,
    }
}

/// A steering law: the road-wheel angle it asks for (before the driver's limits).
pub trait SteeringLaw: Send {
    fn road_wheel_angle_rad(&mut self, car: &CarPose, path: &ReferencePath) -> f64;
}

/// Wraps an angle to (-π, π].
pub fn wrap_rad(a: f64) -> f64 {
    let w = a - (a / std::f64::consts::TAU).round() * std::f64::consts::TAU;
    if w <= -std::f64::consts::PI {
        w + std::f64::consts::TAU
    } else {
        w
    }
}

pub struct PathFollower {
    law: Box<dyn SteeringLaw>,
    path: ReferencePath,
    a_m: f64,
    b_m: f64,
    steering_ratio: f64,
    limit_deg: f64,
    /// the largest change of the steering-wheel angle in one sample, deg
    step_deg: f64,
    speed: Option<SpeedPi>,
    swa_deg: f64,
}

impl PathFollower {
    /// `speed_state`: the model has speed as a state (the PI holds the target speed).
    pub fn new(
        common: &DriverCfg,
        cfg: &GeometricCfg,
        vehicle: &Vehicle,
        path_m: &[[f64; 2]],
        speed_state: bool,
    ) -> PathFollower {
        let law: Box<dyn SteeringLaw> = match cfg.law {
            SteeringLawCfg::PurePursuit {
                lookahead_m,
                lookahead_gain_s,
            } => Box::new(super::pure_pursuit::PurePursuit::new(
                lookahead_m,
                lookahead_gain_s,
            )),
            SteeringLawCfg::Stanley {
                gain_per_s,
                softening_speed_mps,
            } => Box::new(super::stanley::Stanley::new(
                gain_per_s,
                softening_speed_mps,
            )),
            SteeringLawCfg::Preview { preview_time_s } => Box::new(super::preview::Preview::new(
                preview_time_s,
                vehicle.understeer_gradient_rad_per_mps2(),
            )),
        };
        PathFollower {
            law,
            path: ReferencePath::new(path_m, common.path_shape),
            a_m: vehicle.a_m,
            b_m: vehicle.b_m,
            steering_ratio: vehicle.steering_ratio,
            limit_deg: common.steering_wheel_limit_deg,
            step_deg: cfg.steering_rate_limit_degps * common.sample_time_s,
            speed: speed_state.then(|| SpeedPi::new(cfg, vehicle, common.sample_time_s)),
            swa_deg: 0.0,
        }
    }
}

impl Driver for PathFollower {
    fn decide(&mut self, obs: &Observation) -> Controls {
        let x = obs.state;
        let car = CarPose {
            x_m: x[IX],
            y_m: x[IY],
            yaw_rad: x[IPSI],
            u_mps: x[IU],
            v_mps: x[IV],
            yaw_rate_radps: x[IR],
            a_m: self.a_m,
            b_m: self.b_m,
            wheelbase_m: self.a_m + self.b_m,
        };
        let delta = self.law.road_wheel_angle_rad(&car, &self.path);
        let wanted =
            (delta.to_degrees() * self.steering_ratio).clamp(-self.limit_deg, self.limit_deg);
        self.swa_deg += (wanted - self.swa_deg).clamp(-self.step_deg, self.step_deg);
        let mut c = Controls {
            swa_deg: self.swa_deg,
            ..Default::default()
        };
        if let Some(pi) = self.speed.as_mut() {
            (c.throttle, c.brake_mpa) = pi.step(x[IU], obs.target_speed_mps);
        }
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_rad_range() {
        use std::f64::consts::PI;
        assert_eq!(wrap_rad(PI), PI);
        assert!((wrap_rad(-PI) - PI).abs() < 1e-15);
        assert!((wrap_rad(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert!((wrap_rad(0.1 - 4.0 * PI) - 0.1).abs() < 1e-12);
    }
}
