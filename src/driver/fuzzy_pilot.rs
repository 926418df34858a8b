//! The Fuzzy Pilot (ch. 5) and the fuzzy speed and yaw-rate controller (ch. 7) as one adapter
//! over a general fuzzy system: it feeds Error1/Error2/Distance (and YawError, SpeedError, Speed
//! where the system has them) and reads SteerAngle (steering-wheel angle, degrees) and, where
//! present, Throttle (0-1) and the brake pressures Pbif, Pbir, Pbof, Pbor (MPa; inner/outer,
//! front/rear, relative to the turn).

use super::targets::PilotInputs;
use crate::fuzzy::{Engine, Fis};
use crate::scenario::{DriverCfg, NoRule, OutputMode, SpeedErrorUnit, YawErrorUnit};

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Controls {
    /// steering-wheel angle, deg
    pub swa_deg: f64,
    pub throttle: f64,
    /// line pressure per wheel FL, FR, RL, RR, MPa
    pub brake_mpa: [f64; 4],
    pub no_rule_fired: bool,
    pub input_out_of_range: bool,
}

pub struct FuzzyPilot {
    engine: Engine,
    cfg: DriverCfg,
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
    pub fn new(cfg: &DriverCfg) -> Result<FuzzyPilot, String> {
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
            last: Controls::default(),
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
            self.x[i] = if self.cfg.yaw_error_unit == YawErrorUnit::DegPerS {
                e.to_degrees()
            } else {
                e
            };
        }
        if let (Some(i), true) = (self.i_speed_err, self.cfg.speed_control) {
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
        if let (Some(o), true) = (self.o_throttle, self.cfg.speed_control) {
            wanted |= 1 << o;
        }
        if let (Some(b), true) = (
            self.o_brakes,
            self.cfg.speed_control || self.cfg.yaw_control,
        ) {
            wanted |= b.iter().fold(0u64, |m, &o| m | 1 << o);
        }
        let st = self.engine.eval_outputs(&self.x, &mut self.y, wanted);
        let steer_no_rule = st.no_rule_fired & (1 << self.o_steer) != 0;
        let mut c = self.last;
        c.no_rule_fired = steer_no_rule;
        // Distance beyond its range (12 m) is the intended 'not all' region, not a problem
        c.input_out_of_range = st.out_of_range & !(1u64 << self.i_dist) != 0;
        let lim = self.cfg.steering_wheel_limit_deg;
        if !(steer_no_rule && self.cfg.no_rule == NoRule::Hold) {
            let out = self.y[self.o_steer];
            c.swa_deg = match self.cfg.output {
                OutputMode::Absolute => out,
                OutputMode::Incremental => {
                    c.swa_deg + out * self.cfg.incremental_rate_per_s * self.cfg.sample_time_s
                }
            };
        }
        c.swa_deg = c.swa_deg.clamp(-lim, lim);
        c.throttle = match (self.o_throttle, self.cfg.speed_control) {
            (Some(o), true) => self.y[o].clamp(0.0, 1.0),
            _ => 0.0,
        };
        c.brake_mpa = match (
            self.o_brakes,
            self.cfg.speed_control || self.cfg.yaw_control,
        ) {
            (Some([bif, bir, bof, bor]), true) => {
                let p = |o: usize| self.y[o].max(0.0);
                // inner = left in a left turn
                if dir >= 0.0 {
                    [p(bif), p(bof), p(bir), p(bor)]
                } else {
                    [p(bof), p(bif), p(bor), p(bir)]
                }
            }
            _ => [0.0; 4],
        };
        self.last = c;
        c
    }
}
