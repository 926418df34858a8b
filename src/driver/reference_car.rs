//! The yaw-rate controller's reference car (ch. 7.2): a 2DOF neutral-steer copy of the vehicle
//! (the CG moved to mid-wheelbase), or a 2DOF copy of the car as it is, driven with the same
//! steer, integrated with RK4 at the output step. Its yaw rate is what the controller asks the
//! real car for.

use crate::models::{bicycle_2dof::Bicycle2dof, Inputs, State, VehicleModel, IU, NX};
use crate::solver::{Integrator, Method};
use crate::vehicle::Vehicle;

pub struct ReferenceCar {
    model: Bicycle2dof,
    integ: Integrator,
    x: State,
}

impl ReferenceCar {
    /// The reference of `vehicle` starting straight ahead at `speed_mps`, stepped every `dt_s`:
    /// the neutral-steer copy if `neutral`, else the car's own 2DOF.
    pub fn new(vehicle: &Vehicle, speed_mps: f64, dt_s: f64, neutral: bool) -> ReferenceCar {
        let mut r = vehicle.clone();
        if neutral {
            let l = r.wheelbase_m();
            r.a_m = l / 2.0;
            r.b_m = l / 2.0;
        }
        let mut x = [0.0; NX];
        x[IU] = speed_mps;
        ReferenceCar {
            model: Bicycle2dof::new(&r),
            integ: Integrator::new(Method::Rk4 { step_s: dt_s }, 1.0),
            x,
        }
    }

    pub fn state(&self) -> &State {
        &self.x
    }

    /// Drives the reference from `t0_s` to `t1_s` with road-wheel steer `steer_rad`.
    pub fn advance(&mut self, t0_s: f64, t1_s: f64, steer_rad: f64) {
        let u = Inputs {
            steer_rad,
            ..Default::default()
        };
        let model = &self.model;
        let mut f = |_: f64, xx: &State| model.derivatives(xx, &u, None);
        self.integ.advance(&mut f, t0_s, t1_s, &mut self.x, |_| {});
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;

    /// On linear tyres the reference settles at the closed-form steady yaw rate
    /// r = U delta / (L + K U^2), K = m / L (b / Cf - a / Cr): with a = b = L / 2 for the
    /// neutral copy, with the car's own a and b otherwise. The closed form drops the front
    /// force's cos(delta), which the model keeps: at 0.1 deg that is 1.5e-6 of it.
    #[test]
    fn the_reference_settles_at_the_linear_bicycle_yaw_rate() {
        let doc = serde_json::json!({
            "model": "2dof", "speed_kmh": 60, "duration_s": 1,
            "vehicle": {"mass_kg": 1200, "izz_kgm2": 1800, "a_m": 1.0, "b_m": 1.6,
                "tyre": {"kind": "linear", "cornering_stiffness_front_n_per_rad": 80000,
                    "cornering_stiffness_rear_n_per_rad": 110000}},
            "manoeuvre": {"kind": "constant_steer", "steer_deg": 0.1},
        });
        let sc = Scenario::from_value(doc).unwrap();
        let (u, delta) = (sc.speed_mps, 0.1f64.to_radians());
        let (m, cf, cr) = (1200.0, 80000.0, 110000.0);
        for (neutral, a, b) in [(true, 1.3, 1.3), (false, 1.0, 1.6)] {
            let mut r = ReferenceCar::new(&sc.vehicle, u, 0.01, neutral);
            r.advance(0.0, 20.0, delta);
            let l: f64 = a + b;
            let k = m / l * (b / cf - a / cr);
            let want = u * delta / (l + k * u * u);
            let got = r.state()[crate::models::IR];
            assert!(
                (got / want - 1.0).abs() < 1e-5,
                "neutral {neutral}: {got} against {want}"
            );
        }
    }
}
