//! The yaw-rate controller's reference car (ch. 7.2): a 2DOF neutral-steer copy of the vehicle
//! (the CG moved to mid-wheelbase) driven with the same steer, integrated with RK4 at the
//! output step. Its yaw rate is what the controller asks the real car for.

use crate::models::{bicycle_2dof::Bicycle2dof, Inputs, State, VehicleModel, IU, NX};
use crate::solver::{Integrator, Method};
use crate::vehicle::Vehicle;

pub struct ReferenceCar {
    model: Bicycle2dof,
    integ: Integrator,
    x: State,
}

impl ReferenceCar {
    /// The reference of `vehicle` starting straight ahead at `speed_mps`, stepped every `dt_s`.
    pub fn new(vehicle: &Vehicle, speed_mps: f64, dt_s: f64) -> ReferenceCar {
        let mut r = vehicle.clone();
        let l = r.wheelbase_m();
        r.a_m = l / 2.0;
        r.b_m = l / 2.0;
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
