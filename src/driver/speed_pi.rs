//! The geometric laws' speed controller in a model with speed as a state: a PI on the speed
//! error that asks for a longitudinal acceleration, turned into throttle through the drive
//! model or into one brake line pressure at every wheel through the brake model.

use crate::scenario::GeometricCfg;
use crate::vehicle::Vehicle;

pub struct SpeedPi {
    gain_per_s: f64,
    integral_gain_per_s2: f64,
    sample_time_s: f64,
    mass_kg: f64,
    /// drive force at full throttle, N
    full_drive_n: f64,
    /// the four wheels' brake force per MPa of line pressure, N
    brake_n_per_mpa: f64,
    max_brake_mpa: f64,
    integral_m: f64,
}

/// The integral's share of the acceleration is kept within this, m/s² (anti-windup).
const MAX_INTEGRAL_MPS2: f64 = 3.0;

impl SpeedPi {
    pub fn new(cfg: &GeometricCfg, v: &Vehicle, sample_time_s: f64) -> SpeedPi {
        SpeedPi::with_gains(
            (cfg.speed_gain_per_s, cfg.speed_integral_gain_per_s2),
            v,
            sample_time_s,
        )
    }

    /// The controller with gain (1/s) and integral gain (1/s^2) `gains`.
    pub fn with_gains((gain, integral): (f64, f64), v: &Vehicle, sample_time_s: f64) -> SpeedPi {
        SpeedPi {
            gain_per_s: gain,
            integral_gain_per_s2: integral,
            sample_time_s,
            mass_kg: v.mass_kg,
            full_drive_n: v.drive_force_n(1.0),
            // `Vehicle::brake_force_n` summed over the wheels, below the pressure limit
            brake_n_per_mpa: 4.0 * v.brake_gain_nm_per_pa * 1e6 / v.wheel_radius_m,
            max_brake_mpa: v.max_brake_pressure_pa / 1e6,
            integral_m: 0.0,
        }
    }

    /// Throttle (0-1) and the brake pressure at every wheel (MPa) for speed `u_mps` to follow
    /// `target_mps`.
    pub fn step(&mut self, u_mps: f64, target_mps: f64) -> (f64, [f64; 4]) {
        let e = target_mps - u_mps;
        let ki = self.integral_gain_per_s2;
        if ki > 0.0 {
            self.integral_m = (self.integral_m + e * self.sample_time_s)
                .clamp(-MAX_INTEGRAL_MPS2 / ki, MAX_INTEGRAL_MPS2 / ki);
        }
        let force = self.mass_kg * (self.gain_per_s * e + ki * self.integral_m);
        if force >= 0.0 {
            ((force / self.full_drive_n).clamp(0.0, 1.0), [0.0; 4])
        } else {
            let p = (-force / self.brake_n_per_mpa).min(self.max_brake_mpa);
            (0.0, [p; 4])
        }
    }
}
