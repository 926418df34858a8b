//! The simulation loop: model + driver + solver -> result columns and summary.
//!
//! Time advances in output steps of `output_dt_s`. Open-loop steer inputs are functions of time
//! evaluated inside the right-hand side (with step boundaries at their corners); a path driver
//! decides every `driver.sample_time_s` and its controls are held in between (zero-order hold).

mod path;
mod summary;
pub mod tracking;

use crate::channels::{self, Channel, Sample};
use crate::driver::open_loop::OpenLoop;
use crate::driver::speed_plan::SpeedPlan;
use crate::driver::targets::PilotInputs;
use crate::driver::{Controls, Driver, Observation};
use crate::math as m;
use crate::models::{Aux, BodyState, State, IPHI, IPSI, IR, IU, IX, IY};
use crate::results::{Columns, Recorder, Summary};
use crate::scenario::{Manoeuvre, Scenario};
use crate::solver::Integrator;
use path::PathProgress;
pub use summary::loss_of_control;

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
    /// as with `Channels`, without building, storing and transposing the rows
    Summary,
    /// the summary and the channels that draw the path and the car (`PATH_CHANNELS`): what
    /// the page's live re-runs draw while a target or a slider moves
    Path,
}

/// The channels `Keep::Path` records.
pub const PATH_CHANNELS: [&str; 6] = [
    "t_s",
    "x_m",
    "y_m",
    "yaw_deg",
    "steer_deg",
    "distance_travelled_m",
];

/// The driver's geometry recorded before its first sample.
const NO_GEOMETRY: PilotInputs = PilotInputs {
    error1_deg: 0.0,
    error2_deg: 0.0,
    distance_m: 0.0,
    x1_body_m: 0.0,
};

/// The channels whose last values the summary reads.
const END_CHANNELS: [&str; 5] = [
    "t_s",
    "yaw_rate_degps",
    "lat_acc_mps2",
    "steer_deg",
    "speed_kmh",
];

/// What the summary counts and keeps over a run.
#[derive(Default)]
pub struct Tally {
    pub no_rule_steps: u64,
    pub out_of_range_steps: u64,
    pub tyre_clamped_samples: u64,
    pub lost: Option<String>,
    pub end_reason: &'static str,
    pub completed_path: bool,
    pub max_lat_acc_mps2: f64,
    pub max_roll_deg: f64,
    pub max_sideslip_deg: f64,
    pub max_yaw_rate_degps: f64,
    pub max_brake_mpa: f64,
    /// the END_CHANNELS of the last row recorded, and the number of rows
    pub end_values: [f64; 5],
    pub rows: usize,
}

/// Runs a scenario; `clock_ms` returns a monotonic time in ms (for the run-time figure only).
pub fn run(sc: &Scenario, clock_ms: &dyn Fn() -> f64) -> RunOutput {
    run_keeping(sc, clock_ms, Keep::Channels)
}

/// `run` keeping what `keep` says.
pub fn run_keeping(sc: &Scenario, clock_ms: &dyn Fn() -> f64, keep: Keep) -> RunOutput {
    let t_start = clock_ms();
    let model = (sc.model.build)(&sc.vehicle);
    let v = model.vehicle();
    let caps = sc.model.caps;
    let path = sc.manoeuvre == Manoeuvre::Path;
    let mut driver: Option<Box<dyn Driver>> = sc
        .driver
        .as_ref()
        .map(|d| crate::driver::build(d, &sc.vehicle, &sc.path_m, sc.speed_mps, sc.output_dt_s));
    let mut plan = sc.driver.as_ref().and_then(|d| {
        d.speed_plan
            .map(|p| SpeedPlan::new(&p, &sc.path_m, d.path_shape, sc.speed_mps))
    });
    let mut esc = sc
        .esc
        .as_ref()
        .map(|e| crate::driver::esc::Esc::new(e, &sc.vehicle, sc.speed_mps, sc.output_dt_s));
    let open_loop = OpenLoop::new(sc, v, caps.wheels);
    let chans = channels::for_run(
        caps,
        channels::RunKind {
            path,
            yaw_control: esc.is_some() || driver.as_ref().is_some_and(|d| d.reference().is_some()),
            speed_plan: plan.is_some(),
        },
    );
    let end_chans = END_CHANNELS.map(|n| channels::by_name(n).expect("an end-value channel"));
    let n_steps = (sc.duration_s / sc.output_dt_s).round() as usize;
    let chans: Vec<&Channel> = match keep {
        Keep::Path => chans
            .into_iter()
            .filter(|c| PATH_CHANNELS.contains(&c.name))
            .collect(),
        _ => chans,
    };
    let mut rec = match keep {
        Keep::Channels | Keep::Path => {
            Columns::new(chans.iter().map(|c| c.name).collect(), n_steps + 1).recorder()
        }
        Keep::Summary => Columns::discarding_recorder(),
    };
    let mut x: State = model.initial_state(sc.speed_mps);
    let mut integ = start_integrator(sc, x);
    integ.span = model.states();
    let mut progress = PathProgress::new(sc);
    let mut tracking = tracking::Tracking::new(&sc.path_m);
    let mut tally = Tally {
        end_reason: "time_limit",
        ..Default::default()
    };
    let mut controls = Controls::default();
    let mut geometry = None;
    let steps_per_sample = sc
        .driver
        .as_ref()
        .map_or(1, |d| (d.sample_time_s / sc.output_dt_s).round() as usize);
    let breaks = open_loop.breaks_s();
    let has_brakes = esc.is_some() || sc.driver.as_ref().is_some_and(|d| d.uses_brakes());
    let mut step = 0usize;
    loop {
        let t = step as f64 * sc.output_dt_s;
        // with a driver, the heading's sine and cosine: for its geometry, and the anchor from
        // which the right-hand side reaches the headings within this sample
        let heading = driver.is_some().then(|| m::SinCosAnchor::at(x[IPSI]));
        let g_now = match (sc.driver.as_ref(), heading) {
            (Some(d), Some(h)) => progress.advance(&sc.path_m, d, &x, (h.sin, h.cos)),
            _ => None,
        };
        tally.completed_path = progress.completed;
        let at_sample = step.is_multiple_of(steps_per_sample);
        let target_speed_mps = plan
            .as_mut()
            .map_or(sc.speed_mps, |p| p.speed_at([x[IX], x[IY]]));
        if plan.is_some() && !caps.speed && at_sample && g_now.is_some() {
            // a model without a speed state drives the planned speed as given
            x[IU] = target_speed_mps;
            integ.start(t, x);
        }
        let closed_steer_rad = decide(
            driver.as_mut(),
            &DecideCtx {
                x: &x,
                target: g_now,
                at_sample,
                target_speed_mps,
                steering_ratio: v.steering_ratio,
            },
            &mut controls,
            &mut geometry,
            &mut tally,
            &mut integ,
        );
        if driver.is_some() && at_sample && g_now.is_some() {
            tracking.steer(t, controls.swa_deg);
        }
        if let Some(e) = esc.as_mut() {
            controls.brake_mpa = e.brakes_mpa(&x);
            integ.inputs_changed();
        }
        if let Some((th, p)) = open_loop.schedule_at(t) {
            // recorded in the throttle and brake channels
            controls.throttle = th;
            controls.brake_mpa = [p / 1e6; 4];
        }
        let u_now = open_loop.inputs(t, &controls, closed_steer_rad);
        // the driver's inputs are held until its next sample: the same for every evaluation
        // (open-loop steering, speed schedules and pulses depend on the time; with a driver
        // there is a heading anchor)
        let held = heading
            .filter(|_| !open_loop.varies_in_time())
            .map(|h| u_now.held(h));

        // ---- record the sample at t
        let mut aux = Aux::default();
        let dx = model.derivatives(&x, held.as_ref().unwrap_or(&u_now), Some(&mut aux));
        // the first stage of the next step, if the integration stands at t
        integ.offer_derivative(t, dx);
        progress.record(&sc.path_m, step, &x);
        if path {
            tracking.pose([x[IX], x[IY]], x[IPSI]);
        }
        let beta = BodyState::from_vector(&x).sideslip_rad();
        let sample = Sample {
            t_s: t,
            x: &x,
            dx: &dx,
            aux: &aux,
            inputs: &u_now,
            controls: &controls,
            vehicle: v,
            geometry: geometry.as_ref().unwrap_or(&NO_GEOMETRY),
            target_index: progress.target,
            x_ref: driver
                .as_ref()
                .and_then(|d| d.reference())
                .or(esc.as_ref().map(|e| e.reference())),
            sideslip_rad: beta,
            target_speed_mps,
            distance_m: progress.distance_m,
        };
        record(&mut rec, &chans, &end_chans, &sample, &mut tally);
        tally_sample(&mut tally, &aux, &x, beta, &controls, has_brakes);

        // ---- end conditions at this sample
        if ends_here(sc, &x, beta, &progress, step >= n_steps, &mut tally) {
            break;
        }
        // ---- integrate to the next sample
        let t1 = (step + 1) as f64 * sc.output_dt_s;
        let next_sample = (step / steps_per_sample + 1) * steps_per_sample;
        let stops = Stops {
            t1,
            controller_s: if esc.is_some() {
                t1
            } else {
                driver
                    .as_ref()
                    .map_or(f64::INFINITY, |_| next_sample as f64 * sc.output_dt_s)
            },
            end_s: n_steps as f64 * sc.output_dt_s,
            breaks: &breaks,
            budget: 20_000 + 1_000 * step as u64,
        };
        let rhs = |tt: f64, xx: &State| {
            let at_t;
            let u = match &held {
                Some(u) => u,
                None => {
                    at_t = open_loop.inputs(tt, &controls, closed_steer_rad);
                    &at_t
                }
            };
            model.derivatives(xx, u, None)
        };
        match integrate(&mut integ, rhs, &stops) {
            Ok(y) => x = y,
            Err(msg) => {
                tally.lost = Some(format!("solver stopped: {msg}"));
                tally.end_reason = "solver_failed";
                break;
            }
        }
        if let Some(d) = driver.as_mut() {
            d.advance(t, t1, closed_steer_rad.unwrap_or(0.0));
        }
        if let Some(e) = esc.as_mut() {
            e.advance(t, t1, u_now.steer_rad);
        }
        step += 1;
    }
    let columns = rec.finish();
    let solver = summary::solver_summary(sc, &integ.stats);
    let mut summary = summary::summarise(sc, v, &tally, &progress, solver);
    if path {
        summary.add_tracking(&tracking.metrics());
    }
    summary.solver.run_time_ms = clock_ms() - t_start;
    RunOutput { columns, summary }
}

/// Whether the run ends at this sample (control lost, the path done, or `last`), with the
/// reason in `tally`.
fn ends_here(
    sc: &Scenario,
    x: &State,
    beta: f64,
    progress: &PathProgress,
    last: bool,
    tally: &mut Tally,
) -> bool {
    if let Some(why) = loss_of_control(sc, x, beta, progress.target.saturating_sub(1)) {
        tally.lost = Some(why);
        tally.end_reason = "lost_control";
        return true;
    }
    if progress.completed {
        tally.end_reason = "path_completed";
        return true;
    }
    last
}

/// The integrator of a run, started at state `x`.
fn start_integrator(sc: &Scenario, x: State) -> Integrator {
    let mut integ = Integrator::new(sc.solver, sc.max_step_s);
    integ.start(0.0, x);
    integ
}

/// What the driver decides from at one output sample.
struct DecideCtx<'a> {
    x: &'a State,
    /// the current target's geometry (none once the path is done)
    target: Option<PilotInputs>,
    /// the sample is one of the driver's sample instants
    at_sample: bool,
    target_speed_mps: f64,
    steering_ratio: f64,
}

/// At the driver's sample instants (while there is a target), its new controls; returns the
/// road-wheel steer the driver holds (none without a driver).
fn decide(
    driver: Option<&mut Box<dyn Driver>>,
    ctx: &DecideCtx,
    controls: &mut Controls,
    geometry: &mut Option<PilotInputs>,
    tally: &mut Tally,
    integ: &mut Integrator,
) -> Option<f64> {
    let d = driver?;
    if let (true, Some(g)) = (ctx.at_sample, ctx.target) {
        *controls = d.decide(&Observation {
            state: ctx.x,
            target: &g,
            target_speed_mps: ctx.target_speed_mps,
        });
        *geometry = Some(g);
        tally.no_rule_steps += controls.no_rule_fired as u64;
        tally.out_of_range_steps += controls.input_out_of_range as u64;
        integ.inputs_changed();
    }
    Some((controls.swa_deg / ctx.steering_ratio).to_radians())
}

/// Records the sample's row (unless the recorder discards) and keeps its end values.
fn record(
    rec: &mut Recorder,
    chans: &[&Channel],
    end: &[&Channel; 5],
    s: &Sample,
    tally: &mut Tally,
) {
    tally.end_values = end.map(|c| c.value(s));
    tally.rows += 1;
    rec.push_row_with(|row| row.extend(chans.iter().map(|c| c.value(s))));
}

/// The sample's peaks and counts.
fn tally_sample(
    tally: &mut Tally,
    aux: &Aux,
    x: &State,
    beta: f64,
    controls: &Controls,
    has_brakes: bool,
) {
    if aux.tyre_clamped {
        tally.tyre_clamped_samples += 1;
    }
    tally.max_lat_acc_mps2 = tally.max_lat_acc_mps2.max(aux.lat_acc_mps2.abs());
    tally.max_roll_deg = tally.max_roll_deg.max(x[IPHI].abs().to_degrees());
    tally.max_sideslip_deg = tally.max_sideslip_deg.max(beta.abs().to_degrees());
    tally.max_yaw_rate_degps = tally.max_yaw_rate_degps.max(x[IR].abs().to_degrees());
    if has_brakes {
        tally.max_brake_mpa = tally
            .max_brake_mpa
            .max(controls.brake_mpa.iter().cloned().fold(0.0, f64::max));
    }
}

/// Where the integration to the next output sample must stop on its way.
struct Stops<'a> {
    /// the next output sample
    t1: f64,
    /// the driver's next sample (its controls change there)
    controller_s: f64,
    /// the end of the run
    end_s: f64,
    /// the times where open-loop inputs have corners
    breaks: &'a [f64],
    /// most solver steps (accepted and rejected) by then, so that no input makes a run hang
    budget: u64,
}

/// Integrates to `stops.t1`. Steps stop at the times where the inputs change (controller
/// samples, input corners); in between, dopri5 may run ahead of the output samples, which are
/// read from its dense output.
fn integrate(
    integ: &mut Integrator,
    mut f: impl FnMut(f64, &State) -> State,
    stops: &Stops,
) -> Result<State, String> {
    let next_break = |after: f64| {
        stops
            .breaks
            .iter()
            .copied()
            .filter(|&b| b > after)
            .fold(f64::INFINITY, f64::min)
    };
    let mut nb = next_break(integ.time());
    while nb < stops.t1 {
        integ.advance_to(&mut f, nb, nb)?;
        integ.inputs_changed();
        nb = next_break(integ.time());
    }
    let t_stop = stops.controller_s.min(nb).min(stops.end_s);
    let y = integ.advance_to(&mut f, stops.t1, t_stop)?;
    let s = integ.stats;
    if s.steps + s.rejected > stops.budget {
        return Err(format!(
            "more than {} steps by t = {:.2} s ({} rejected): the right-hand side is stiff or discontinuous here; try solver.method = \"rk4\"",
            stops.budget, stops.t1, s.rejected
        ));
    }
    Ok(y)
}
