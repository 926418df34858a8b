//! The simulation loop: model + driver + solver -> result columns and summary.
//!
//! Time advances in output steps of `output_dt_s`. Open-loop steer inputs are functions of time
//! evaluated inside the right-hand side (with step boundaries at their corners); the driver runs
//! every `driver.sample_time_s` and its outputs are held in between (zero-order hold).

use crate::channels::{self, Sample};
use crate::driver::targets::{pilot_inputs_at, point_segment_distance_sq, PilotInputs};
use crate::driver::{Controls, Feedback, FuzzyPilot};
use crate::math as m;
use crate::model::*;
use crate::results::{Columns, SolverSummary, Summary};
use crate::scenario::{Manoeuvre, Scenario};
use crate::solver::{Integrator, Method, Moving};
use crate::tyre::G_MPS2;
use crate::vehicle::Vehicle;

pub struct RunOutput {
    pub columns: Columns,
    pub summary: Summary,
}

/// What a run keeps besides its summary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Keep {
    /// every output channel at every output step
    Channels,
    /// the summary alone (`RunOutput::columns` empty): what a sweep reads. The same summary
    /// as with `Channels`, without building, storing and transposing the rows (FS 45 km/h,
    /// the run itself: 2DOF 18.6 -> 17.6 M instructions, 4DOF 51.7 -> 49.9 M; and no columns
    /// of 2-5 MB allocated per run of a 150 s sweep)
    Summary,
}

/// The driver's geometry recorded before its first sample.
const NO_GEOMETRY: PilotInputs = PilotInputs {
    error1_deg: 0.0,
    error2_deg: 0.0,
    distance_m: 0.0,
    x1_body_m: 0.0,
};

/// Runs a scenario; `clock_ms` returns a monotonic time in ms (for the run-time figure only).
pub fn run(sc: &Scenario, clock_ms: &dyn Fn() -> f64) -> RunOutput {
    run_keeping(sc, clock_ms, Keep::Channels)
}

/// `run` keeping what `keep` says.
pub fn run_keeping(sc: &Scenario, clock_ms: &dyn Fn() -> f64, keep: Keep) -> RunOutput {
    let t_start = clock_ms();
    let four = sc.model == ModelKind::FourDof;
    // the 2DOF model's wheel loads never change: its tyre tables reduced to them once
    let fixed_loads = |v: &Vehicle| {
        let (wf, wr) = v.static_axle_loads_n();
        Vehicle {
            tyre: v.tyre.at_fixed_loads(wf / 2.0, wr / 2.0),
            ..v.clone()
        }
    };
    let v2;
    let v = if four {
        &sc.vehicle
    } else {
        v2 = fixed_loads(&sc.vehicle);
        &v2
    };
    // the vehicle's constant terms computed once for the run
    let model = Model::new(sc.model, v);
    let path = sc.manoeuvre == Manoeuvre::Path;
    let mut pilot = sc
        .driver
        .as_ref()
        .map(|d| FuzzyPilot::new(d).expect("driver validated in scenario"));
    let yaw_ctl = sc.driver.as_ref().is_some_and(|d| d.yaw_control);
    let has_brakes = sc
        .driver
        .as_ref()
        .is_some_and(|d| d.speed_control || d.yaw_control);

    let chans = channels::for_run(sc.model, path, yaw_ctl);
    // what the summary reads of the last row recorded
    let end_chans = [
        "t_s",
        "yaw_rate_degps",
        "lat_acc_mps2",
        "steer_deg",
        "speed_kmh",
    ]
    .map(|n| channels::by_name(n).expect("an end-value channel"));
    let n_steps = (sc.duration_s / sc.output_dt_s).round() as usize;
    let mut rec = match keep {
        Keep::Channels => {
            Columns::new(chans.iter().map(|c| c.name).collect(), n_steps + 1).recorder()
        }
        Keep::Summary => Columns::discarding_recorder(),
    };
    // the end values of the last row recorded, and the number of rows
    let mut last_row: [f64; 5];
    let mut rows = 0usize;

    let mut x: State = [0.0; NX];
    x[IU] = sc.speed_mps;
    let method_name = match sc.solver {
        Method::Dopri5 { rel_tol, abs_tol } => {
            format!("dopri5 rel_tol={rel_tol:e} abs_tol={abs_tol:e}")
        }
        Method::Rk4 { step_s } => format!("rk4 step_s={step_s}"),
    };
    let mut integ = Integrator::new(sc.solver, sc.max_step_s);
    if !four {
        // the 2DOF car's speed and roll do not move (its derivatives there are 0)
        integ.set_moving(Moving::Planar);
    }
    integ.start(0.0, x);

    // reference 2DOF neutral-steer car (50/50 weight) for the yaw controller (ch. 7.2)
    let ref_vehicle = yaw_ctl.then(|| {
        let mut r = sc.vehicle.clone();
        let l = r.wheelbase_m();
        r.a_m = l / 2.0;
        r.b_m = l / 2.0;
        fixed_loads(&r)
    });
    let ref_model = ref_vehicle
        .as_ref()
        .map(|r| Model::new(ModelKind::TwoDof, r));
    let mut x_ref: State = [0.0; NX];
    x_ref[IU] = sc.speed_mps;
    let mut ref_integ = Integrator::new(
        Method::Rk4 {
            step_s: sc.output_dt_s,
        },
        1.0,
    );

    let targets = if path { sc.path_m.len() - 1 } else { 0 };
    // closest approach to every target, squared until the end of the run
    let mut miss_sq = vec![f64::INFINITY; targets];
    let mut k_target = 1usize; // index into path_m of the first target
    let mut controls = Controls::default();
    let mut warnings: Vec<String> = Vec::new();
    let mut no_rule_steps = 0u64;
    let mut oor_steps = 0u64;
    let mut tyre_clamped_samples = 0u64;
    let mut lost: Option<String> = None;
    let mut end_reason = "time_limit".to_string();
    let mut completed_path = false;
    let mut distance = 0.0;
    let (mut max_ay, mut max_roll, mut max_beta, mut max_p) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let steps_per_ctl = sc
        .driver
        .as_ref()
        .map_or(1, |d| (d.sample_time_s / sc.output_dt_s).round() as usize);
    let breaks = sc.input_breaks_s();
    let mut geom = None;

    let inputs_for = |t: f64, c: &Controls, steer_rad: Option<f64>| -> Inputs {
        let steer = steer_rad.unwrap_or_else(|| sc.open_loop_steer_rad(t));
        let mut u = Inputs {
            steer_rad: steer,
            ..Default::default()
        };
        if four {
            // the driver's controls, or the open-loop speed schedule (never both: validated)
            let (throttle, brake_pa) = if sc.speed_schedule.is_empty() {
                (c.throttle, c.brake_mpa.map(|p| p * 1e6))
            } else {
                let (th, p) = sc.scheduled_throttle_brake(t);
                (th, [p; 4])
            };
            let fd = v.drive_force_n(throttle) / 2.0;
            u.drive_n = [0.0, 0.0, fd, fd];
            u.brake_n = std::array::from_fn(|i| v.brake_force_n(brake_pa[i], i < 2));
            // open-loop pulses (HANDSIM ch. 4.4): brake pressure through the brake model, or a drive force
            for p in sc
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
    };

    let mut prev_pos = [0.0, 0.0];
    let mut step = 0usize;
    loop {
        let t = step as f64 * sc.output_dt_s;
        // with a driver, the heading's sine and cosine: for its geometry, and the anchor from
        // which the right-hand side reaches the headings within this sample
        let heading = sc.driver.is_some().then(|| m::SinCosAnchor::at(x[IPSI]));
        // ---- targets: advance past those reached (within the reach radius) or passed (x' < 0),
        // then the geometry of the current one, which the driver uses at this sample
        let mut g_now = None;
        if let (Some(d), Some(h)) = (sc.driver.as_ref(), heading) {
            while k_target < sc.path_m.len() {
                let g = pilot_inputs_at(
                    &sc.path_m,
                    k_target,
                    x[IX],
                    x[IY],
                    (h.sin, h.cos),
                    d.wrap_error2,
                    d.error2_sign,
                );
                if g.distance_m <= d.reach_radius_m || g.x1_body_m < 0.0 {
                    k_target += 1;
                } else {
                    g_now = Some(g);
                    break;
                }
            }
            completed_path = k_target >= sc.path_m.len();
        }
        // ---- driver at its sample instants
        let closed_steer = if let Some(p) = pilot.as_mut() {
            if let (true, Some(g)) = (step.is_multiple_of(steps_per_ctl), g_now) {
                let fb = Feedback {
                    speed_mps: x[IU],
                    target_speed_mps: sc.speed_mps,
                    yaw_rate_radps: x[IR],
                    yaw_rate_ref_radps: x_ref[IR],
                };
                controls = p.step(&g, &fb);
                geom = Some(g);
                if controls.no_rule_fired {
                    no_rule_steps += 1;
                }
                if controls.input_out_of_range {
                    oor_steps += 1;
                }
                integ.inputs_changed();
            }
            Some((controls.swa_deg / v.steering_ratio).to_radians())
        } else {
            None
        };
        if !sc.speed_schedule.is_empty() {
            // recorded in the throttle and brake channels
            let (th, p) = sc.scheduled_throttle_brake(t);
            controls.throttle = th;
            controls.brake_mpa = [p / 1e6; 4];
        }
        let u_now = inputs_for(t, &controls, closed_steer);

        // the driver's inputs are held until its next sample: the same for every evaluation
        // (open-loop steering, speed schedules and pulses depend on the time; with a driver
        // there is a heading anchor)
        let held = heading
            .filter(|_| sc.speed_schedule.is_empty() && sc.wheel_pulses.is_empty())
            .map(|h| u_now.held(h));

        // ---- record the sample at t
        let mut aux = Aux::default();
        let dx = model.derivatives(&x, held.as_ref().unwrap_or(&u_now), Some(&mut aux));
        // the first stage of the next step, if the integration stands at t
        integ.offer_derivative(t, dx);
        if aux.tyre_clamped {
            tyre_clamped_samples += 1;
        }
        let pos = [x[IX], x[IY]];
        if step > 0 {
            distance += m::hypot(pos[0] - prev_pos[0], pos[1] - prev_pos[1]);
        }
        for (i, m) in miss_sq.iter_mut().enumerate() {
            let d = point_segment_distance_sq(
                sc.path_m[i + 1],
                if step > 0 { prev_pos } else { pos },
                pos,
            );
            if d < *m {
                *m = d;
            }
        }
        prev_pos = pos;
        let beta = m::atan2(x[IV], x[IU]);
        let sample = Sample {
            t_s: t,
            x: &x,
            dx: &dx,
            aux: &aux,
            inputs: &u_now,
            controls: &controls,
            vehicle: v,
            geometry: geom.as_ref().unwrap_or(&NO_GEOMETRY),
            target_index: k_target,
            x_ref: &x_ref,
        };
        last_row = end_chans.map(|c| c.value(&sample));
        rows += 1;
        rec.push_row_with(|row| row.extend(chans.iter().map(|c| c.value(&sample))));
        max_ay = max_ay.max(aux.lat_acc_mps2.abs());
        max_roll = max_roll.max(x[IPHI].abs().to_degrees());
        max_beta = max_beta.max(beta.abs().to_degrees());
        if has_brakes {
            max_p = max_p.max(controls.brake_mpa.iter().cloned().fold(0.0, f64::max));
        }

        // ---- end conditions at this sample
        if let Some(why) = loss_of_control(sc, &x, beta, k_target.saturating_sub(1)) {
            lost = Some(why);
            end_reason = "lost_control".into();
            break;
        }
        if completed_path {
            end_reason = "path_completed".into();
            break;
        }
        if step >= n_steps {
            break;
        }

        // ---- integrate to the next sample. Steps stop at the times where the inputs change
        // (controller samples, input corners); in between, dopri5 may run ahead of the
        // output samples, which are read from its dense output
        let t1 = (step + 1) as f64 * sc.output_dt_s;
        let mut f = |tt: f64, xx: &State| {
            let at_t;
            let u = match &held {
                Some(u) => u,
                None => {
                    at_t = inputs_for(tt, &controls, closed_steer);
                    &at_t
                }
            };
            model.derivatives(xx, u, None)
        };
        let mut failed = None;
        let next_break = |after: f64| {
            breaks
                .iter()
                .copied()
                .filter(|&b| b > after)
                .fold(f64::INFINITY, f64::min)
        };
        let mut nb = next_break(integ.time());
        while failed.is_none() && nb < t1 {
            if let Err(m) = integ.advance_to(&mut f, nb, nb) {
                failed = Some(m);
            }
            integ.inputs_changed();
            nb = next_break(integ.time());
        }
        let ctl_stop = if pilot.is_some() {
            ((step / steps_per_ctl + 1) * steps_per_ctl) as f64 * sc.output_dt_s
        } else {
            f64::INFINITY
        };
        let t_stop = ctl_stop.min(nb).min(n_steps as f64 * sc.output_dt_s);
        if failed.is_none() {
            match integ.advance_to(&mut f, t1, t_stop) {
                Ok(y) => x = y,
                Err(m) => failed = Some(m),
            }
        }
        // a budget, so that no input can make a run hang: ~1000 solver steps per output step
        let budget = 20_000 + 1_000 * step as u64;
        if failed.is_none() && integ.stats.steps + integ.stats.rejected > budget {
            failed = Some(format!(
                "more than {budget} steps by t = {t1:.2} s ({} rejected): the right-hand side is stiff or discontinuous here; try solver.method = \"rk4\"",
                integ.stats.rejected
            ));
        }
        if let Some(m) = failed {
            lost = Some(format!("solver stopped: {m}"));
            end_reason = "solver_failed".into();
            break;
        }
        if let Some(ref_model) = &ref_model {
            let u_ref = Inputs {
                steer_rad: closed_steer.unwrap_or(0.0),
                ..Default::default()
            };
            let mut g = |_: f64, xx: &State| ref_model.derivatives(xx, &u_ref, None);
            ref_integ.advance(&mut g, t, t1, &mut x_ref, |_| {});
        }
        step += 1;
    }

    let cols = rec.finish();
    let [t_end, r_end_degps, ay_end, steer_end_deg, speed_end_kmh] = last_row;
    let hit_radius = sc.driver.as_ref().map_or(1.0, |d| d.hit_radius_m);
    let miss: Vec<f64> = miss_sq.iter().map(|d| d.sqrt()).collect();
    let targets_reached = miss.iter().filter(|m| **m <= hit_radius).count();
    if path && !completed_path && lost.is_none() {
        warnings.push(format!(
            "time limit {} s reached before the last target",
            sc.duration_s
        ));
    }
    for (i, m) in miss.iter().enumerate() {
        if path && *m > hit_radius && m.is_finite() {
            warnings.push(format!(
                "target {} ({:?}) missed by {:.2} m",
                i + 1,
                sc.path_m[i + 1],
                m
            ));
        }
    }
    if let Some(w) = &lost {
        warnings.push(format!("lost control: {w}"));
    }
    if tyre_clamped_samples > 0 {
        warnings.push(format!(
            "tyre table clamped (slip or load outside the table) in {tyre_clamped_samples} samples"
        ));
    }
    if no_rule_steps > 0 {
        warnings.push(format!(
            "no steering rule fired in {no_rule_steps} controller steps"
        ));
    }
    if oor_steps > 0 {
        warnings.push(format!(
            "a fuzzy input was outside its range in {oor_steps} controller steps"
        ));
    }

    // open-loop steady state and understeer
    let k_lin = v.understeer_gradient_rad_per_mps2();
    let l = v.wheelbase_m();
    let deg_per_g = |k: f64| k.to_degrees() * G_MPS2;
    let mut s = Summary {
        name: sc.name.clone(),
        model: if four { "4dof".into() } else { "2dof".into() },
        completed: path && completed_path && miss.last().is_some_and(|m| *m <= hit_radius),
        targets_total: targets,
        targets_reached,
        miss_m: miss.iter().map(|m| (m * 1e4).round() / 1e4).collect(),
        time_s: t_end,
        distance_m: distance,
        lost_control: lost.is_some(),
        warnings,
        end_reason,
        max_lat_acc_mps2: max_ay,
        max_roll_deg: max_roll,
        max_sideslip_deg: max_beta,
        no_rule_steps,
        max_brake_pressure_mpa: if has_brakes { Some(max_p) } else { None },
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
        ..Default::default()
    };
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
        if ay.abs() > 1e-6 {
            let u = speed_end_kmh / 3.6;
            s.understeer_gradient_deg_per_g =
                Some(deg_per_g((delta - l * r.to_radians() / u) / ay));
        }
    }
    s.solver = SolverSummary {
        method: method_name,
        steps: integ.stats.steps,
        rejected_steps: integ.stats.rejected,
        rhs_evaluations: integ.stats.rhs_evals,
        run_time_ms: clock_ms() - t_start,
    };
    RunOutput {
        columns: cols,
        summary: s,
    }
}

/// `near`: the path segment to test first (the one leading to the current target, which the
/// car is usually within the limit of: the test then ends there).
fn loss_of_control(sc: &Scenario, x: &State, beta: f64, near: usize) -> Option<String> {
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
