//! The end of a run: when control is lost, and the summary's figures and warnings.

use super::path::PathProgress;
use super::Tally;
use crate::driver::targets::point_segment_distance_sq;
use crate::models::{State, IPHI, IR, IU, IX, IY};
use crate::results::{SolverSummary, Summary};
use crate::scenario::{Manoeuvre, Scenario};
use crate::solver::Method;
use crate::tyre::G_MPS2;
use crate::vehicle::Vehicle;

/// Why control is lost at state `x` (sideslip `beta`), if it is; `near`: the path segment to
/// test first (the one leading to the current target, which the car is usually within the
/// limit of: the test then ends there).
pub fn loss_of_control(sc: &Scenario, x: &State, beta: f64, near: usize) -> Option<String> {
    let l = &sc.limits;
    if x.iter().any(|v| !v.is_finite()) {
        return Some("the state became non-finite".into());
    }
    if beta.abs().to_degrees() > l.max_sideslip_deg {
        return Some(format!(
            "sideslip {:.1} deg beyond limits.max_sideslip_deg = {}",
            beta.to_degrees(),
            l.max_sideslip_deg
        ));
    }
    if x[IR].abs().to_degrees() > l.max_yaw_rate_degps {
        return Some(format!(
            "yaw rate {:.1} deg/s beyond limits.max_yaw_rate_degps = {}",
            x[IR].to_degrees(),
            l.max_yaw_rate_degps
        ));
    }
    if x[IPHI].abs().to_degrees() > l.max_roll_deg {
        return Some(format!(
            "roll {:.1} deg beyond limits.max_roll_deg = {}",
            x[IPHI].to_degrees(),
            l.max_roll_deg
        ));
    }
    if x[IU] < 0.5 {
        return Some(format!("speed fell to {:.2} m/s", x[IU]));
    }
    if sc.manoeuvre == Manoeuvre::Path {
        let q = [x[IX], x[IY]];
        let d_sq = |w: &[[f64; 2]]| point_segment_distance_sq(q, w[0], w[1]);
        // beyond the limit from every segment (the test stops at the first segment within it);
        // then the distance from the path for the message: the root of the least square, the
        // same number as the least root (the root is monotonic and correctly rounded)
        let far = |w: &[[f64; 2]]| d_sq(w).sqrt() > l.max_path_deviation_m;
        let near_far = sc.path_m.get(near..near + 2).is_none_or(far);
        if near_far && sc.path_m.windows(2).all(far) {
            let dev = sc
                .path_m
                .windows(2)
                .map(d_sq)
                .fold(f64::INFINITY, f64::min)
                .sqrt();
            return Some(format!(
                "{dev:.1} m from the path, beyond limits.max_path_deviation_m = {}",
                l.max_path_deviation_m
            ));
        }
    }
    None
}

/// The solver's part of the summary (its run time is filled in last).
pub fn solver_summary(sc: &Scenario, stats: &crate::solver::Stats) -> SolverSummary {
    SolverSummary {
        method: match sc.solver {
            Method::Dopri5 { rel_tol, abs_tol } => {
                format!("dopri5 rel_tol={rel_tol:e} abs_tol={abs_tol:e}")
            }
            Method::Rk4 { step_s } => format!("rk4 step_s={step_s}"),
        },
        steps: stats.steps,
        rejected_steps: stats.rejected,
        rhs_evaluations: stats.rhs_evals,
        run_time_ms: 0.0,
    }
}

/// The run's warnings, in the order a reader needs them.
fn warnings(
    sc: &Scenario,
    tally: &Tally,
    miss: &[f64],
    hit_radius: f64,
    path: bool,
) -> Vec<String> {
    let mut w = Vec::new();
    if path && !tally.completed_path && tally.lost.is_none() {
        w.push(format!(
            "time limit {} s reached before the last target",
            sc.duration_s
        ));
    }
    for (i, m) in miss.iter().enumerate() {
        if path && *m > hit_radius && m.is_finite() {
            w.push(format!(
                "target {} ({:?}) missed by {:.2} m",
                i + 1,
                sc.path_m[i + 1],
                m
            ));
        }
    }
    if let Some(why) = &tally.lost {
        w.push(format!("lost control: {why}"));
    }
    if tally.tyre_clamped_samples > 0 {
        w.push(format!(
            "tyre table clamped (slip or load outside the table) in {} samples",
            tally.tyre_clamped_samples
        ));
    }
    if tally.no_rule_steps > 0 {
        w.push(format!(
            "no steering rule fired in {} controller steps",
            tally.no_rule_steps
        ));
    }
    if tally.out_of_range_steps > 0 {
        w.push(format!(
            "a fuzzy input was outside its range in {} controller steps",
            tally.out_of_range_steps
        ));
    }
    w
}

/// The summary of a finished run: `v` is the vehicle as the model used it.
pub fn summarise(
    sc: &Scenario,
    v: &Vehicle,
    tally: &Tally,
    progress: &PathProgress,
    solver: SolverSummary,
) -> Summary {
    let miss = &progress.misses_m();
    let distance_m = progress.distance_m;
    let path = sc.manoeuvre == Manoeuvre::Path;
    let rows = tally.rows;
    let [t_end, r_end_degps, ay_end, steer_end_deg, speed_end_kmh] = tally.end_values;
    let hit_radius = sc.driver.as_ref().map_or(1.0, |d| d.hit_radius_m);
    let targets_reached = miss.iter().filter(|m| **m <= hit_radius).count();
    let has_brakes = sc.esc.is_some() || sc.driver.as_ref().is_some_and(|d| d.uses_brakes());
    // the linear car's understeer gradient and its characteristic or critical speed
    let k_lin = v.understeer_gradient_rad_per_mps2();
    let l = v.wheelbase_m();
    let deg_per_g = |k: f64| k.to_degrees() * G_MPS2;
    let mut s = Summary {
        name: sc.name.clone(),
        model: sc.model.name.into(),
        completed: path && tally.completed_path && miss.last().is_some_and(|m| *m <= hit_radius),
        targets_total: miss.len(),
        targets_reached,
        targets_skipped: path.then(|| progress.skipped(hit_radius)),
        miss_m: miss.iter().map(|m| (m * 1e4).round() / 1e4).collect(),
        time_s: t_end,
        distance_m,
        lost_control: tally.lost.is_some(),
        warnings: warnings(sc, tally, miss, hit_radius, path),
        end_reason: tally.end_reason.into(),
        max_lat_acc_mps2: tally.max_lat_acc_mps2,
        max_roll_deg: tally.max_roll_deg,
        max_sideslip_deg: tally.max_sideslip_deg,
        max_yaw_rate_degps: tally.max_yaw_rate_degps,
        no_rule_steps: tally.no_rule_steps,
        max_brake_pressure_mpa: has_brakes.then_some(tally.max_brake_mpa),
        understeer_gradient_linear_deg_per_g: deg_per_g(k_lin),
        steer_characteristic: if k_lin.abs() < 1e-9 {
            "neutral"
        } else if k_lin > 0.0 {
            "understeer"
        } else {
            "oversteer"
        }
        .into(),
        characteristic_speed_kmh: (k_lin > 1e-9).then(|| (l / k_lin).sqrt() * 3.6),
        critical_speed_kmh: (k_lin < -1e-9).then(|| (-l / k_lin).sqrt() * 3.6),
        solver,
        ..Default::default()
    };
    // the steady state of an open-loop steer, from the last row
    if matches!(
        sc.manoeuvre,
        Manoeuvre::ConstantSteer { .. } | Manoeuvre::StepSteer { .. } | Manoeuvre::RampSteer { .. }
    ) && rows > 1
    {
        let (r, ay) = (r_end_degps, ay_end);
        let delta = steer_end_deg.to_radians();
        s.yaw_rate_ss_degps = Some(r);
        s.lat_acc_ss_mps2 = Some(ay);
        if delta.abs() > 1e-12 {
            s.yaw_gain_ss_per_s = Some(r.to_radians() / delta);
        }
        // the linear bicycle's steady yaw gain U / (L + K U²) at the end speed: the theory the
        // gain is read against (its peak is the characteristic speed)
        let u_end = speed_end_kmh / 3.6;
        s.yaw_gain_linear_per_s = Some(u_end / (l + k_lin * u_end * u_end));
        if ay.abs() > 1e-6 {
            let u = speed_end_kmh / 3.6;
            s.understeer_gradient_deg_per_g =
                Some(deg_per_g((delta - l * r.to_radians() / u) / ay));
        }
    }
    s
}
