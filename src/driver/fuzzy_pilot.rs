//! The Fuzzy Pilot (ch. 5) and the fuzzy speed and yaw-rate controller (ch. 7) as one adapter
//! over a general fuzzy system: it feeds Error1/Error2/Distance (and YawError, SpeedError, Speed
//! where the system has them) and reads SteerAngle (steering-wheel angle, degrees) and, where
//! present, Throttle (0-1) and the brake pressures Pbif, Pbir, Pbof, Pbor (MPa; inner/outer,
//! front/rear, relative to the turn).

use super::reference_car::ReferenceCar;
use super::speed_pi::SpeedPi;
use super::targets::PilotInputs;
use super::{Controls, Driver, Observation};
use crate::fuzzy::{Engine, Fis};
use crate::models::{State, IR, IU};
use crate::scenario::{
    BrakeWheels, DriverCfg, FuzzyPilotCfg, NoRule, OutputMode, SpeedErrorUnit, YawErrorInput,
    YawErrorUnit, YawReference,
};
use crate::vehicle::Vehicle;

/// The variables the pilot feeds to and reads from its system, by name, with their units (a
/// `.fis` file carries none) and what they mean: the geometry of 5.3.2 in degrees and metres,
/// the controller's errors in the readings' default units, the steering-wheel angle and the
/// brake line pressures.
pub const VARIABLES: &[(&str, &str, &str)] = &[
    ("Error1", "deg", "the angle from the car's heading to the current target"),
    ("Error2", "deg", "how far the path turns at the current target: the angle between the line to it and the line from it to the next target"),
    ("Distance", "m", "the distance to the current target"),
    ("YawError", "rad/s", "the reference car's yaw rate minus the car's, signed by the turn"),
    ("SpeedError", "m/s", "the speed minus the speed to hold"),
    ("Speed", "km/h", "the car's speed"),
    ("SteerAngle", "deg, steering wheel", "the steering-wheel angle the pilot asks for"),
    ("Throttle", "0-1", "the throttle position"),
    ("Pbif", "MPa", "brake pressure, inner front wheel"),
    ("Pbir", "MPa", "brake pressure, inner rear wheel"),
    ("Pbof", "MPa", "brake pressure, outer front wheel"),
    ("Pbor", "MPa", "brake pressure, outer rear wheel"),
];

pub struct FuzzyPilot {
    engine: Engine,
    cfg: FuzzyPilotCfg,
    steering_wheel_limit_deg: f64,
    sample_time_s: f64,
    i_e1: usize,
    i_e2: usize,
    i_dist: usize,
    i_yaw: Option<usize>,
    i_speed_err: Option<usize>,
    i_speed: Option<usize>,
    o_steer: usize,
    o_throttle: Option<usize>,
    /// Pbif, Pbir, Pbof, Pbor
    o_brakes: Option<[usize; 4]>,
    x: Vec<f64>,
    y: Vec<f64>,
    last: Controls,
    /// the yaw-rate error of the last sample (for `YawErrorInput::Rate`)
    last_yaw_error: Option<f64>,
}

/// Measurements the controller needs besides the path geometry.
#[derive(Clone, Copy, Debug)]
pub struct Feedback {
    pub speed_mps: f64,
    pub target_speed_mps: f64,
    pub yaw_rate_radps: f64,
    pub yaw_rate_ref_radps: f64,
}

impl FuzzyPilot {
    pub fn new(common: &DriverCfg, cfg: &FuzzyPilotCfg) -> Result<FuzzyPilot, String> {
        let fis = Fis::clone(&cfg.fis);
        let idx = |n: &str| fis.input_index(n);
        let out = |n: &str| fis.output_index(n);
        let o_brakes = match (out("Pbif"), out("Pbir"), out("Pbof"), out("Pbor")) {
            (Some(a), Some(b), Some(c), Some(d)) => Some([a, b, c, d]),
            _ => None,
        };
        let p = FuzzyPilot {
            i_e1: idx("Error1").ok_or("no input Error1")?,
            i_e2: idx("Error2").ok_or("no input Error2")?,
            i_dist: idx("Distance").ok_or("no input Distance")?,
            i_yaw: idx("YawError"),
            i_speed_err: idx("SpeedError"),
            i_speed: idx("Speed"),
            o_steer: out("SteerAngle").ok_or("no output SteerAngle")?,
            o_throttle: out("Throttle"),
            o_brakes,
            x: vec![0.0; fis.inputs.len()],
            y: vec![0.0; fis.outputs.len()],
            engine: Engine::new(fis, cfg.points)?,
            cfg: cfg.clone(),
            steering_wheel_limit_deg: common.steering_wheel_limit_deg,
            sample_time_s: common.sample_time_s,
            last: Controls::default(),
            last_yaw_error: None,
        };
        Ok(p)
    }

    pub fn engine(&self) -> &Engine {
        &self.engine
    }

    /// One controller sample: geometry + feedback in, controls out (held until the next sample).
    pub fn step(&mut self, g: &PilotInputs, fb: &Feedback) -> Controls {
        self.x.iter_mut().for_each(|v| *v = 0.0);
        self.x[self.i_e1] = g.error1_deg;
        self.x[self.i_e2] = g.error2_deg;
        self.x[self.i_dist] = g.distance_m;
        // turn direction: from the reference yaw rate where yaw control runs, else from the error
        let dir = if fb.yaw_rate_ref_radps != 0.0 {
            fb.yaw_rate_ref_radps.signum()
        } else {
            g.error1_deg.signum()
        };
        if let (Some(i), true) = (self.i_yaw, self.cfg.yaw_control) {
            // positive = the car yaws less than the neutral-steer reference (in the turn's sense)
            let e = (fb.yaw_rate_ref_radps - fb.yaw_rate_radps) * dir;
            let fed = match self.cfg.yaw_error_input {
                YawErrorInput::Error => e,
                YawErrorInput::Rate => {
                    let before = self.last_yaw_error.replace(e).unwrap_or(e);
                    (e - before) / self.sample_time_s
                }
            };
            self.x[i] = if self.cfg.yaw_error_unit == YawErrorUnit::DegPerS {
                fed.to_degrees()
            } else {
                fed
            };
        }
        let fuzzy_speed = self.cfg.speed_control && self.cfg.speed_pi.is_none();
        if let (Some(i), true) = (self.i_speed_err, fuzzy_speed) {
            let e = fb.speed_mps - fb.target_speed_mps;
            self.x[i] = match self.cfg.speed_error_unit {
                SpeedErrorUnit::MPerS => e,
                SpeedErrorUnit::KmPerH => e * 3.6,
                SpeedErrorUnit::Fraction => e / fb.target_speed_mps,
            };
        }
        if let Some(i) = self.i_speed {
            self.x[i] = fb.speed_mps * 3.6;
        }
        // only the outputs this configuration uses are computed
        let mut wanted = 1u64 << self.o_steer;
        if let (Some(o), true) = (self.o_throttle, fuzzy_speed) {
            wanted |= 1 << o;
        }
        if let (Some(b), true) = (self.o_brakes, fuzzy_speed || self.cfg.yaw_control) {
            wanted |= b.iter().fold(0u64, |m, &o| m | 1 << o);
        }
        let st = self.engine.eval_outputs(&self.x, &mut self.y, wanted);
        let steer_no_rule = st.no_rule_fired & (1 << self.o_steer) != 0;
        let mut c = self.last;
        c.no_rule_fired = steer_no_rule;
        // Distance beyond its range (12 m) is the intended 'not all' region, not a problem
        c.input_out_of_range = st.out_of_range & !(1u64 << self.i_dist) != 0;
        let lim = self.steering_wheel_limit_deg;
        if !(steer_no_rule && self.cfg.no_rule == NoRule::Hold) {
            let out = self.y[self.o_steer];
            c.swa_deg = match self.cfg.output {
                OutputMode::Absolute => out,
                OutputMode::Incremental => {
                    c.swa_deg + out * self.cfg.incremental_rate_per_s * self.sample_time_s
                }
            };
        }
        c.swa_deg = c.swa_deg.clamp(-lim, lim);
        c.throttle = match (self.o_throttle, fuzzy_speed) {
            (Some(o), true) => self.y[o].clamp(0.0, 1.0),
            _ => 0.0,
        };
        c.brake_mpa = match (self.o_brakes, fuzzy_speed || self.cfg.yaw_control) {
            (Some([bif, bir, bof, bor]), true) => {
                let p = |o: usize| self.y[o].max(0.0);
                let rear = |o: usize| match self.cfg.yaw_brake_wheels {
                    BrakeWheels::All => p(o),
                    BrakeWheels::Front => 0.0,
                };
                // inner = left in a left turn
                if dir >= 0.0 {
                    [p(bif), p(bof), rear(bir), rear(bor)]
                } else {
                    [p(bof), p(bif), rear(bor), rear(bir)]
                }
            }
            _ => [0.0; 4],
        };
        self.last = c;
        c
    }
}

/// The Fuzzy Pilot as a path driver: the pilot, and with yaw control its reference car.
pub struct FuzzyPilotDriver {
    pilot: FuzzyPilot,
    reference: Option<ReferenceCar>,
    /// the PI that holds the speed instead of the system's speed rules
    speed_pi: Option<SpeedPi>,
}

impl FuzzyPilotDriver {
    /// `vehicle` is the car as given (the reference is a 2DOF copy of it), starting at
    /// `speed_mps`; the reference steps at `dt_s`.
    pub fn new(
        common: &DriverCfg,
        cfg: &FuzzyPilotCfg,
        vehicle: &Vehicle,
        speed_mps: f64,
        dt_s: f64,
    ) -> FuzzyPilotDriver {
        FuzzyPilotDriver {
            pilot: FuzzyPilot::new(common, cfg).expect("driver validated in scenario"),
            reference: cfg.yaw_control.then(|| {
                let neutral = cfg.yaw_reference == YawReference::Neutral;
                ReferenceCar::new(vehicle, speed_mps, dt_s, neutral)
            }),
            speed_pi: cfg
                .speed_pi
                .filter(|_| cfg.speed_control)
                .map(|g| SpeedPi::with_gains(g, vehicle, common.sample_time_s)),
        }
    }
}

impl Driver for FuzzyPilotDriver {
    fn decide(&mut self, obs: &Observation) -> Controls {
        let x = obs.state;
        let fb = Feedback {
            speed_mps: x[IU],
            target_speed_mps: obs.target_speed_mps,
            yaw_rate_radps: x[IR],
            yaw_rate_ref_radps: self.reference.as_ref().map_or(0.0, |r| r.state()[IR]),
        };
        let mut c = self.pilot.step(obs.target, &fb);
        if let Some(pi) = self.speed_pi.as_mut() {
            // the PI's throttle, and its pressure where the yaw control brakes less
            let (throttle, brakes) = pi.step(fb.speed_mps, fb.target_speed_mps);
            c.throttle = throttle;
            for (b, p) in c.brake_mpa.iter_mut().zip(brakes) {
                *b = b.max(p);
            }
        }
        c
    }
    fn advance(&mut self, t0_s: f64, t1_s: f64, steer_rad: f64) {
        if let Some(r) = self.reference.as_mut() {
            r.advance(t0_s, t1_s, steer_rad);
        }
    }
    fn reference(&self) -> Option<&State> {
        self.reference.as_ref().map(|r| r.state())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{DriverKind, Scenario};

    /// The slalom preset's driver and its pilot's configuration (yaw control on) with `sets`.
    fn pilot_cfg(sets: &[&str]) -> (DriverCfg, FuzzyPilotCfg) {
        let text = crate::presets::get("scenarios", "yaw-slalom-30kmh-with-yaw-control").unwrap();
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        let d = Scenario::from_json(text, &sets).unwrap().driver.unwrap();
        let DriverKind::FuzzyPilot(cfg) = &d.kind else {
            panic!("a fuzzy pilot")
        };
        let cfg = cfg.clone();
        (d, cfg)
    }

    /// The slalom preset's pilot with `sets`.
    fn pilot(sets: &[&str]) -> FuzzyPilot {
        let (d, cfg) = pilot_cfg(sets);
        FuzzyPilot::new(&d, &cfg).unwrap()
    }

    const AT_TARGET: PilotInputs = PilotInputs {
        error1_deg: 2.0,
        error2_deg: 10.0,
        distance_m: 8.0,
        x1_body_m: 8.0,
    };

    fn feedback(yaw_rate_radps: f64) -> Feedback {
        Feedback {
            speed_mps: 30.0 / 3.6,
            target_speed_mps: 30.0 / 3.6,
            yaw_rate_radps,
            yaw_rate_ref_radps: 0.3,
        }
    }

    /// `yaw_error_input = rate` feeds (e_k - e_k-1) / T: 0 at the first sample, then the change
    /// of the error over the sample time; `error` feeds the error itself.
    #[test]
    fn the_yaw_error_input_is_the_error_or_its_rate() {
        let mut p = pilot(&[]);
        let i = p.i_yaw.unwrap();
        p.step(&AT_TARGET, &feedback(0.28));
        assert!((p.x[i] - 0.02).abs() < 1e-15, "{}", p.x[i]);
        let mut p = pilot(&["driver.yaw_error_input=rate"]);
        let t = p.sample_time_s;
        p.step(&AT_TARGET, &feedback(0.28));
        assert_eq!(p.x[i], 0.0);
        p.step(&AT_TARGET, &feedback(0.25));
        // the error went from 0.02 to 0.05 rad/s in one sample
        assert!(
            (p.x[i] - 0.03 / t).abs() < 1e-9,
            "{} against {}",
            p.x[i],
            0.03 / t
        );
    }

    /// The pressure and the wheel from D2's yaw rules worked by hand. A yaw error of -0.15 rad/s
    /// (the car yaws more than the reference) is HIGH[-] with degree 1 and nothing else, whose
    /// rule asks Pbof HARD, trapmf [7 9.5 13 13]: its centroid is (1.25 x 8.667 + 3.5 x 11.25)
    /// / 4.75 = 10.570 MPa; -0.04 is MODERATE[-] alone, Pbof MODERATE [3 5.5 7 9.5], centroid
    /// 6.25 by symmetry; +0.15 is HIGH[+], Pbif HARD. Every other pressure is ZERO [-0.1 0 0.1],
    /// 0.031 MPa on the 101 points of [-0.1, 13]. The outer wheel is the right one in a left
    /// turn and the left one in a right turn. Tolerance: the centroid on 101 points (0.131 MPa
    /// apart) against the integral, a few hundredths.
    #[test]
    fn yaw_rules_brake_the_outer_front_when_over_yawing_at_the_hand_computed_level() {
        let level = |e: f64, turn: f64| {
            let mut p = pilot(&[]);
            let fb = Feedback {
                yaw_rate_radps: (0.3 - e) * turn,
                yaw_rate_ref_radps: 0.3 * turn,
                ..feedback(0.0)
            };
            p.step(&AT_TARGET, &fb).brake_mpa
        };
        let near = |got: f64, want: f64| (got - want).abs() < 0.04;
        for (e, wheel_left, wheel_right, want) in [
            (-0.15, 1, 0, 10.570),
            (-0.04, 1, 0, 6.25),
            (0.15, 0, 1, 10.570),
        ] {
            // left turn: FR is outer; right turn: FL
            for (turn, braked) in [(1.0, wheel_left), (-1.0, wheel_right)] {
                let b = level(e, turn);
                assert!(near(b[braked], want), "e {e} turn {turn}: {b:?}");
                for (i, p) in b.iter().enumerate().filter(|(i, _)| *i != braked) {
                    assert!(
                        near(*p, 0.031),
                        "e {e} turn {turn}: wheel {i} at {p}: {b:?}"
                    );
                }
            }
        }
    }

    /// The pilot finds its variables by name: the same system with its outputs in another
    /// order (SteerAngle last) gives the same controls, sample after sample.
    #[test]
    fn outputs_are_found_by_name_in_any_order() {
        let (d, cfg) = pilot_cfg(&[]);
        let mut fis = Fis::clone(&cfg.fis);
        fis.outputs.rotate_left(1);
        for r in &mut fis.rules {
            r.consequent.rotate_left(1);
        }
        assert_eq!(fis.outputs.last().unwrap().name, "SteerAngle");
        let moved = FuzzyPilotCfg {
            fis: std::sync::Arc::new(fis),
            ..cfg.clone()
        };
        let (mut a, mut b) = (
            FuzzyPilot::new(&d, &cfg).unwrap(),
            FuzzyPilot::new(&d, &moved).unwrap(),
        );
        for (i, r) in [0.1, 0.25, 0.3, 0.35, 0.5].iter().enumerate() {
            let g = PilotInputs {
                error1_deg: 10.0 - 4.0 * i as f64,
                ..AT_TARGET
            };
            let fb = Feedback {
                speed_mps: 31.0 / 3.6,
                ..feedback(*r)
            };
            let (ca, cb) = (a.step(&g, &fb), b.step(&g, &fb));
            assert!(ca.swa_deg != 0.0);
            assert_eq!(
                (ca.swa_deg, ca.throttle, ca.brake_mpa),
                (cb.swa_deg, cb.throttle, cb.brake_mpa)
            );
        }
    }

    /// `yaw_brake_wheels = front` applies the system's front outputs as they are and no rear
    /// pressure.
    #[test]
    fn front_only_braking_drops_the_rear_outputs() {
        let (mut all, mut front) = (pilot(&[]), pilot(&["driver.yaw_brake_wheels=front"]));
        let fb = feedback(0.1);
        let (a, f) = (all.step(&AT_TARGET, &fb), front.step(&AT_TARGET, &fb));
        assert!(
            a.brake_mpa[2] + a.brake_mpa[3] > 0.0,
            "the rear brakes act: {:?}",
            a.brake_mpa
        );
        assert_eq!(f.brake_mpa[..2], a.brake_mpa[..2]);
        assert_eq!(f.brake_mpa[2..], [0.0, 0.0]);
    }
}
