//! Open-loop inputs: the manoeuvre's road-wheel steer, the speed schedule's throttle and brake
//! pressure, and wheel pulses, all functions of time; and the model inputs they make together
//! with a path driver's held controls.

use super::Controls;
use crate::models::Inputs;
use crate::scenario::{Manoeuvre, Scenario};
use crate::vehicle::Vehicle;

/// The open-loop inputs of a scenario on the vehicle as its model uses it.
pub struct OpenLoop<'a> {
    sc: &'a Scenario,
    vehicle: &'a Vehicle,
    /// the model has wheels (brakes and drive act); else steer alone
    wheels: bool,
}

impl<'a> OpenLoop<'a> {
    pub fn new(sc: &'a Scenario, vehicle: &'a Vehicle, wheels: bool) -> OpenLoop<'a> {
        OpenLoop {
            sc,
            vehicle,
            wheels,
        }
    }

    /// Whether the inputs change with time between a driver's samples (schedule or pulses).
    pub fn varies_in_time(&self) -> bool {
        !self.sc.speed_schedule.is_empty() || !self.sc.wheel_pulses.is_empty()
    }

    /// The speed schedule's (throttle, brake pressure Pa) at t, if there is a schedule.
    pub fn schedule_at(&self, t: f64) -> Option<(f64, f64)> {
        (!self.sc.speed_schedule.is_empty()).then(|| self.throttle_brake(t))
    }

    /// The model's inputs at time t: the road-wheel steer (a driver's `closed_steer_rad`, else
    /// the manoeuvre's), and with wheels the driver's throttle and brakes or the speed
    /// schedule, plus any wheel pulse.
    pub fn inputs(&self, t: f64, c: &Controls, closed_steer_rad: Option<f64>) -> Inputs {
        let steer = closed_steer_rad.unwrap_or_else(|| self.steer_rad(t));
        let mut u = Inputs {
            steer_rad: steer,
            ..Default::default()
        };
        if self.wheels {
            let v = self.vehicle;
            // the driver's controls, or the open-loop speed schedule (never both: validated)
            let (throttle, brake_pa) = match self.schedule_at(t) {
                None => (c.throttle, c.brake_mpa.map(|p| p * 1e6)),
                Some((th, p)) => (th, [p; 4]),
            };
            let fd = v.drive_force_n(throttle) / 2.0;
            u.drive_n = [0.0, 0.0, fd, fd];
            u.brake_n = std::array::from_fn(|i| v.brake_force_n(brake_pa[i], i < 2));
            // open-loop pulses (HANDSIM ch. 4.4): brake pressure through the brake model, or a drive force
            for p in self
                .sc
                .wheel_pulses
                .iter()
                .filter(|p| t >= p.start_s && t < p.start_s + p.duration_s)
            {
                if p.brake {
                    u.brake_n[p.wheel] += v.brake_force_n(p.amount, p.wheel < 2);
                } else {
                    u.drive_n[p.wheel] += p.amount;
                }
            }
        }
        u
    }

    /// Open-loop road-wheel steer angle at time t, rad.
    pub fn steer_rad(&self, t: f64) -> f64 {
        match self.sc.manoeuvre {
            Manoeuvre::ConstantSteer { steer_rad } => steer_rad,
            Manoeuvre::StepSteer {
                steer_rad,
                step_time_s,
            } => {
                if t >= step_time_s {
                    steer_rad
                } else {
                    0.0
                }
            }
            Manoeuvre::SineSteer {
                amplitude_rad,
                period_s,
                cycles,
            } => {
                if cycles.is_some_and(|c| t > c * period_s) {
                    0.0
                } else {
                    amplitude_rad * crate::math::sin(2.0 * std::f64::consts::PI * t / period_s)
                }
            }
            Manoeuvre::RampSteer {
                rate_radps,
                max_rad,
            } => (rate_radps * t).clamp(-max_rad, max_rad),
            Manoeuvre::Table => {
                let tab = &self.sc.steer_table;
                if t <= tab[0].0 {
                    return tab[0].1;
                }
                for w in tab.windows(2) {
                    if t <= w[1].0 {
                        return w[0].1 + (w[1].1 - w[0].1) * (t - w[0].0) / (w[1].0 - w[0].0);
                    }
                }
                tab[tab.len() - 1].1
            }
            Manoeuvre::Path => 0.0,
        }
    }

    /// Times at which the open-loop input has a corner (the loop puts a step boundary there).
    pub fn breaks_s(&self) -> Vec<f64> {
        match self.sc.manoeuvre {
            Manoeuvre::StepSteer { step_time_s, .. } => vec![step_time_s],
            Manoeuvre::SineSteer {
                period_s,
                cycles: Some(c),
                ..
            } => vec![c * period_s],
            Manoeuvre::RampSteer {
                rate_radps,
                max_rad,
            } if rate_radps != 0.0 => vec![(max_rad / rate_radps).abs()],
            Manoeuvre::Table => self.sc.steer_table.iter().map(|p| p.0).collect(),
            _ => vec![],
        }
        .into_iter()
        .chain(
            self.sc
                .wheel_pulses
                .iter()
                .flat_map(|p| [p.start_s, p.start_s + p.duration_s]),
        )
        .chain(self.sc.speed_schedule.iter().map(|p| p.0))
        .collect()
    }

    /// Throttle (0-1) and brake line pressure (Pa) of the speed schedule at time t.
    pub fn throttle_brake(&self, t: f64) -> (f64, f64) {
        let s = &self.sc.speed_schedule;
        match s.iter().position(|p| p.0 > t) {
            None => s.last().map_or((0.0, 0.0), |p| (p.1, p.2)),
            Some(0) => (s[0].1, s[0].2),
            Some(k) => {
                let (a, b) = (s[k - 1], s[k]);
                let w = (t - a.0) / (b.0 - a.0);
                (a.1 + w * (b.1 - a.1), a.2 + w * (b.2 - a.2))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The loop stops the solver where an input jumps or bends: a step's time, a sine's end,
    /// a ramp's top, every wheel pulse's start and end and every schedule point, written here
    /// from the scenario's own numbers.
    #[test]
    fn breaks_are_where_the_inputs_jump_or_bend() {
        let sc = |m: &str, extra: &str| {
            let text = format!(
                r#"{{"model": "4dof", "speed_kmh": 40, "duration_s": 6, "vehicle": "carsimed-1700",
                   "manoeuvre": {m} {extra}}}"#
            );
            Scenario::from_json(&text, &[]).unwrap()
        };
        let breaks = |s: &Scenario| OpenLoop::new(s, &s.vehicle, true).breaks_s();
        let s = sc(
            r#"{"kind": "step_steer", "steer_deg": 2, "step_time_s": 0.7}"#,
            "",
        );
        assert_eq!(breaks(&s), [0.7]);
        let s = sc(
            r#"{"kind": "sine_steer", "amplitude_deg": 2, "period_s": 1.5, "cycles": 2}"#,
            "",
        );
        assert_eq!(breaks(&s), [3.0]);
        let s = sc(
            r#"{"kind": "constant_steer", "steer_deg": 1}"#,
            r#", "wheel_pulses": [
                {"wheel": "rl", "kind": "drive", "start_s": 0.5, "duration_s": 1.25, "force_n": 600},
                {"wheel": "fr", "kind": "brake", "start_s": 2.0, "duration_s": 0.5, "pressure_mpa": 3}],
               "speed_schedule": [[0, 0, 0], [4, 0.5, 0]]"#,
        );
        assert_eq!(breaks(&s), [0.5, 1.75, 2.0, 2.5, 0.0, 4.0]);
    }
}
