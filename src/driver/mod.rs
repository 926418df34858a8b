//! Drivers: what steers, brakes and drives the car. Open-loop inputs (manoeuvres, the speed
//! schedule, wheel pulses) are functions of time (`open_loop`); path drivers look at the car at
//! their sample instants and set the controls (`Driver`), held until the next sample. The Fuzzy
//! Pilot and its speed and yaw-rate controller (ch. 5, 7) adapt the general fuzzy engine to the
//! vehicle; the yaw controller's reference car is `reference_car`.
pub mod esc;
pub mod fuzzy_pilot;
pub mod open_loop;
pub mod path_follower;
pub mod preview;
pub mod pure_pursuit;
pub mod reference_car;
pub mod reference_path;
pub mod speed_pi;
pub mod speed_plan;
pub mod stanley;
pub mod targets;
pub use fuzzy_pilot::{FuzzyPilot, FuzzyPilotDriver};

use crate::models::State;
use crate::scenario::{DriverCfg, DriverKind};
use targets::PilotInputs;

/// What a driver sets: held from one of its samples to the next.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Controls {
    pub swa_deg: f64,
    pub throttle: f64,
    pub brake_mpa: [f64; 4],
    pub no_rule_fired: bool,
    pub input_out_of_range: bool,
}

/// What a driver sees at a sample instant.
#[derive(Clone, Copy, Debug)]
pub struct Observation<'a> {
    pub state: &'a State,
    /// the current target's geometry (5.3.2)
    pub target: &'a PilotInputs,
    /// the speed to hold
    pub target_speed_mps: f64,
}

/// A path driver.
pub trait Driver: Send {
    /// The controls from what the driver sees now.
    fn decide(&mut self, obs: &Observation) -> Controls;
    /// The car has driven from `t0_s` to `t1_s` with the road-wheel steer `steer_rad`: advance
    /// what the driver simulates for itself (a reference car).
    fn advance(&mut self, _t0_s: f64, _t1_s: f64, _steer_rad: f64) {}
    /// The state of the reference car the driver tracks, if it has one.
    fn reference(&self) -> Option<&State> {
        None
    }
}

/// The path drivers (`driver.kind`) with their labels.
pub const KINDS: &[(&str, &str)] = &[
    ("fuzzy_pilot", "Fuzzy Pilot (thesis ch. 5)"),
    ("pure_pursuit", "pure pursuit (Coulter 1992)"),
    ("stanley", "Stanley (Hoffmann et al. 2007)"),
    ("preview", "single-point preview (MacAdam 1981)"),
];

/// The path driver of a scenario on path `path_m` (the start and the targets): a new driver is
/// a module, an entry in `KINDS` and an arm here.
pub fn build(
    cfg: &DriverCfg,
    vehicle: &crate::vehicle::Vehicle,
    path_m: &[[f64; 2]],
    speed_mps: f64,
    dt_s: f64,
) -> Box<dyn Driver> {
    match &cfg.kind {
        DriverKind::FuzzyPilot(f) => {
            Box::new(FuzzyPilotDriver::new(cfg, f, vehicle, speed_mps, dt_s))
        }
        DriverKind::Geometric(g) => Box::new(path_follower::PathFollower::new(
            cfg,
            g,
            vehicle,
            path_m,
            g.holds_speed,
        )),
    }
}
