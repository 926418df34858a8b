//! Yaw-rate control by single-wheel braking under an open-loop steer (`esc`): the Fuzzy
//! Pilot's yaw-rate controller (ch. 7.3.2) without the pilot, so that a manoeuvre such as the
//! sine with dwell judges it as an ESC. Its system's brake rules read YawError (the reference
//! car's yaw rate minus the car's, signed by the turn); the path inputs are fed zero and the
//! steering output is not used.

use super::fuzzy_pilot::{Feedback, FuzzyPilot};
use super::reference_car::ReferenceCar;
use super::reference_path::PathShape;
use super::targets::PilotInputs;
use crate::models::{State, IR, IU};
use crate::scenario::{
    BrakeWheels, DriverCfg, DriverKind, FuzzyPilotCfg, NoRule, OutputMode, SpeedErrorUnit,
    TargetAdvance, YawErrorInput, YawErrorUnit, YawReference,
};
use crate::vehicle::Vehicle;

/// `esc`: the fuzzy system whose brake outputs act.
#[derive(Clone, Debug)]
pub struct EscCfg {
    pub fis: std::sync::Arc<crate::fuzzy::Fis>,
    pub fis_name: String,
}

pub struct Esc {
    pilot: FuzzyPilot,
    reference: ReferenceCar,
}

const NO_PATH: PilotInputs = PilotInputs {
    error1_deg: 0.0,
    error2_deg: 0.0,
    distance_m: 0.0,
    x1_body_m: 0.0,
};

impl Esc {
    /// The controller of `vehicle` starting at `speed_mps`, deciding every `dt_s`.
    pub fn new(cfg: &EscCfg, vehicle: &Vehicle, speed_mps: f64, dt_s: f64) -> Esc {
        let fp = FuzzyPilotCfg {
            fis: cfg.fis.clone(),
            fis_name: cfg.fis_name.clone(),
            output: OutputMode::Absolute,
            no_rule: NoRule::MidRange,
            points: 101,
            speed_control: false,
            yaw_control: true,
            yaw_error_unit: YawErrorUnit::RadPerS,
            yaw_reference: YawReference::Neutral,
            yaw_error_input: YawErrorInput::Error,
            yaw_brake_wheels: BrakeWheels::All,
            speed_pi: None,
            speed_error_unit: SpeedErrorUnit::MPerS,
            incremental_rate_per_s: 1.0,
        };
        // what a path driver would carry; only the sample time is read here
        let common = DriverCfg {
            kind: DriverKind::FuzzyPilot(fp.clone()),
            sample_time_s: dt_s,
            reach_radius_m: 0.5,
            hit_radius_m: 1.0,
            steering_wheel_limit_deg: 90.0,
            wrap_error2: true,
            error2_sign: -1.0,
            target_advance: TargetAdvance::Crossing,
            path_shape: PathShape::Spline,
            speed_plan: None,
        };
        Esc {
            pilot: FuzzyPilot::new(&common, &fp).expect("esc system validated in scenario"),
            reference: ReferenceCar::new(vehicle, speed_mps, dt_s, true),
        }
    }

    /// The brake pressures (MPa, FL FR RL RR) for the car at `x`.
    pub fn brakes_mpa(&mut self, x: &State) -> [f64; 4] {
        let fb = Feedback {
            speed_mps: x[IU],
            target_speed_mps: x[IU],
            yaw_rate_radps: x[IR],
            yaw_rate_ref_radps: self.reference.state()[IR],
        };
        self.pilot.step(&NO_PATH, &fb).brake_mpa
    }

    /// The reference car driven from `t0_s` to `t1_s` with the car's road-wheel steer.
    pub fn advance(&mut self, t0_s: f64, t1_s: f64, steer_rad: f64) {
        self.reference.advance(t0_s, t1_s, steer_rad);
    }

    pub fn reference(&self) -> &State {
        self.reference.state()
    }
}
