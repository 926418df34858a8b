//! `handsim report tests`: docs/tests.md, the standard handling tests' definitions as this
//! program runs them, and the scorecards of the thesis's cars computed by `handling::run_test`.

use handsim_core::handling::{run_test, Outcome};
use handsim_core::presets;
use serde_json::Value;
use std::fmt::Write;

/// One row of a scorecard: (test, --set assignments, --param values).
type Step<'a> = (&'a str, &'a [&'a str], &'a [(&'a str, f64)]);

/// The cars of the scorecards: (title, preset).
const CARS: &[(&str, &str)] = &[
    (
        "Formula Student car (Table 5.1), 4DOF, Avon tyres",
        "fs-table-5-1-45kmh-4dof",
    ),
    (
        "CarSimEd validation car (Table 4.6), 4DOF, Dunlop D8",
        "carsimed-constant-steer-40kmh",
    ),
    (
        "B1 passenger car (1200 kg), 4DOF, Dunlop D8",
        "b1-passenger-path-50kmh-4dof",
    ),
];

const DEFINITIONS: &str = r#"Each test builds its manoeuvres from a scenario's vehicle and model and runs them through the
ordinary run loop; `handsim test NAME SCENARIO [--set KEY=VALUE]... [--param KEY=VALUE]...
[--out DIR]` prints `{"test", "metrics", "pass", "criteria", "runs"}` and `--out` writes every
run's channels. The test speed is the scenario's `speed_kmh` where the test has one. Parameters
(`--param`) have the defaults named below. The sources are the standards' and the regulation's
definitions as summarised in the issue that asked for them and in FMVSS No. 126 (49 CFR 571.126,
S7.9); the standards' own texts were not at hand, so the numbers below (gate tables, criteria,
times) are those secondary definitions, cross-checked against Project Chrono's ISO 3888 demo for
the lane changes.

## iso4138-constant-radius: steady-state circular driving (ISO 4138)

Constant radius R (`radius_m`, 40 m), discrete speeds: one run per speed, the speeds chosen for
lateral accelerations in steps of `lat_acc_step_mps2` (0.5 m/s²) up to `lat_acc_max_mps2`
(12 m/s²), until the car no longer holds the circle within 5 % or loses control. A Stanley
driver holds the circle (in 4DOF its PI holds the speed). Each run lasts a lap (8–120 s) and is
averaged over its last quarter. Metrics: `understeer_gradient_deg_per_g`, the least-squares slope
of δ − L·κ against a_y over 0.5 m/s² to `linear_range_mps2` (4 m/s²), with κ = r/U the curvature
the car drives (a driver's small offset from the circle does not enter); `max_lat_acc_mps2`, the
largest steady a_y on the circle; `characteristic_speed_kmh` √(L/K) (or `critical_speed_kmh`);
`handling_diagram`, steer, steering-wheel angle and sideslip against a_y. The constant-steer-angle
method runs too: the steer of the slowest steady state on the circle held open loop at every
speed of the series (10 s, averaged over the last 2 s), its gradient the same slope
(`understeer_gradient_constant_steer_deg_per_g`; on a car with linear tyres the two agree, on a
real tyre they differ, each taken at other operating points). Deviation: discrete speeds rather
than a continuous slow speed rise.
Checked: on the linear car both gradients equal m/L (b/C_f − a/C_r) within 0.2 % on a 100 m
circle (on 40 m the model's cos δ makes it 1 % larger than the closed form, which takes cos δ = 1).

## iso7401-step: step steer (ISO 7401)

From straight running at the test speed the steering wheel turns at `swa_rate_degps` (400 deg/s,
within the standard's 200–500) to the angle that gives `lat_acc_mps2` (4 m/s²) steady: first the
linear car's (L/U² + K)·a_y, then scaled to what the car gives (at most twice), and held for
`hold_s` (5 s). Times count from t0, when the steer passes 50 % of its final value. For the yaw
rate and the lateral acceleration: `..._gain_ss_per_s` (steady value over the steer, 1/s, and
m/s² per rad for `lat_acc_`), `..._response_time_s` (t0 to 90 % of the steady value),
`..._peak_response_time_s` (t0 to the first peak beyond it; null without overshoot) and
`..._overshoot_pct`. The steady value is the mean over the last 0.5 s. Deviation: in 4DOF the car
coasts (no throttle), losing a little speed; in 2DOF the speed is constant. Checked: the steady
yaw gain equals U / (L + K U²) within 0.5 %, and the response and peak times equal those of the
linear model (integrated independently) within 2 %.

## iso7401-frequency: frequency response by sine steer (ISO 7401)

One run per frequency (0.1, 0.15, 0.2, 0.3 … 1.0, 1.2 … 2.0 Hz) with a sine steer sized for
`lat_acc_mps2` (2 m/s²) in the linear car; after `settle_s` (3 s, at least one period) a
least-squares sine at the input frequency is fitted to the steer, the yaw rate and the lateral
acceleration over `fit_periods` (3) periods. Metrics: `yaw_rate_gain_1hz_per_s`,
`yaw_rate_phase_1hz_deg` (negative = lag), `yaw_rate_resonance_hz` (peak of the gain, a parabola
in log frequency through the largest point; null when the gain only falls), the gains at the
peak and at 0.1 Hz and their ratio, the lateral acceleration at 1 Hz, and `bode`. Deviation: the
sine method rather than random or swept steer. Checked: gain and phase equal the linear 2DOF
transfer function C(jωI − A)⁻¹B within 1 % and 1° from 0.1 to 2 Hz.

## iso3888-1, iso3888-2: double lane change and obstacle avoidance (ISO 3888)

Three gated lanes from the vehicle width b (`width_m`, default the wider track plus 0.2 m of
tyre): ISO 3888-1: 15 m at 1.1b + 0.25, 30 m gap, 25 m at 1.2b + 0.25 with its right edge 3.5 m
left of lane 1's centre line, 25 m gap, 15 m at 1.3b + 0.25; ISO 3888-2: 12 m at 1.1b + 0.25,
13.5 m, 11 m at b + 1 with its right edge 1 m beyond lane 1's left edge, 12.5 m, 12 m at 3 m. Lane
3's right edge is lane 1's. A 30 m straight precedes lane 1. The driver is the scenario's (with
no driver: Stanley) and follows the lanes' centre lines (a point every 5 m or less in each gate,
a spline through them). Cones stand along both edges of every gate at most 1 m apart; a cone is
hit when a tyre's outer edge at the cone's x lies beyond its edge. `cones_hit`, and pass with
none hit, the last gate passed and control kept. `--param search_to_kmh=V` also finds
`max_passing_speed_kmh`, the highest entry speed on a `search_step_kmh` (2.5) grid from
`search_from_kmh` (30) up to which every run passes, the runs in batches of one per core; the
page's Tests tab searches the same grid to 150 km/h on its workers. Deviations: the speed is held (the standards release the throttle at lane 1 in
3888-2); the cone spacing is ours.

## sine-with-dwell: the ESC test (FMVSS 126, UN R140 / GTR 8)

A is the steering-wheel angle at which a slowly increasing steer (`slow_steer_degps`,
13.5 deg/s) reaches 0.3 g at the test speed. Each run enters at the test speed and coasts (in
2DOF: constant speed): a 0.7 Hz steering-wheel sine of amplitude k·A, k = 1.5, 2, … up to
`max_multiple` (6.5) or `max_swa_deg` (270), held 500 ms at the second half-wave's peak, then
back to zero (completion of steer, COS); it begins 0.5 s into the run (BOS). Criteria at every
amplitude: the yaw rate 1.00 s after COS at most 35 % of the first yaw-rate peak after the steer
changes sign, 1.75 s after COS at most 20 %; the lateral displacement of the CG 1.07 s after BOS
at least 1.83 m at 5 A and more (vehicles up to 3,500 kg). Metrics: `amplitude_a_deg`, the
worst `yaw_rate_ratio_1s_pct` and `yaw_rate_ratio_175s_pct` of the series, the smallest
`lateral_displacement_107s_m` at 5 A and more, and the `series`. `--param esc=1` (4DOF) runs the
thesis's fuzzy yaw-rate controller (D2, ch. 7.3.2) as the ESC: it brakes single wheels toward a
neutral-steer reference car's yaw rate (`esc` in the scenario). Checked: the figures recomputed
from the runs' channels by an independent helper equal the test's to 1e-9.
"#;

fn fmt(v: &Value) -> String {
    match v {
        Value::Number(n) => {
            let x = n.as_f64().unwrap_or(f64::NAN);
            if x.fract() == 0.0 && x.abs() < 1e6 {
                format!("{x:.0}")
            } else if x.abs() >= 100.0 {
                format!("{x:.1}")
            } else if x.abs() >= 0.01 || x == 0.0 {
                format!("{x:.3}")
            } else {
                format!("{x:.2e}")
            }
        }
        Value::Null => "—".into(),
        Value::Bool(b) => if *b { "yes" } else { "no" }.into(),
        Value::String(s) => s.clone(),
        _ => String::new(),
    }
}

fn scalars(o: &Outcome) -> Vec<(String, String)> {
    o.metrics
        .iter()
        .filter(|(_, v)| !v.is_array() && !v.is_object())
        .map(|(k, v)| (k.clone(), fmt(v)))
        .collect()
}

fn verdict(o: &Outcome) -> &'static str {
    match o.pass {
        Some(true) => "pass",
        Some(false) => "fail",
        None => "no criterion",
    }
}

pub fn tests_markdown() -> Result<String, String> {
    let mut md = String::new();
    let w = &mut md;
    let _ = writeln!(w, "# Standard handling tests\n");
    let _ = writeln!(w, "Generated by `handsim report tests` (src/test_report.rs) from runs; do not edit by hand.\n");
    let _ = writeln!(w, "{DEFINITIONS}");
    let _ = writeln!(w, "## Scorecards of the thesis's cars\n");
    let mut esc_rows = Vec::new();
    let _ = writeln!(w, "Step, frequency response and sine with dwell at 80 km/h; the lane changes at 60 km/h with Stanley and the speed search up to 120 km/h; the circle at R = 40 m.\n");
    for (title, preset) in CARS {
        let text =
            presets::get("scenarios", preset).ok_or_else(|| format!("no preset {preset}"))?;
        let _ = writeln!(w, "### {title} (`{preset}`)\n");
        let plan: [Step; 7] = [
            ("iso4138-constant-radius", &[], &[]),
            ("iso7401-step", &["speed_kmh=80"], &[]),
            ("iso7401-frequency", &["speed_kmh=80"], &[]),
            (
                "iso3888-1",
                &["speed_kmh=60", "driver={\"kind\":\"stanley\"}"],
                &[("search_to_kmh", 120.0)],
            ),
            (
                "iso3888-2",
                &["speed_kmh=60", "driver={\"kind\":\"stanley\"}"],
                &[("search_to_kmh", 120.0)],
            ),
            ("sine-with-dwell", &["speed_kmh=80"], &[("esc", 0.0)]),
            ("sine-with-dwell", &["speed_kmh=80"], &[("esc", 1.0)]),
        ];
        let _ = writeln!(w, "| test | verdict | metrics |\n|---|---|---|");
        for (name, sets, params) in plan {
            let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
            let params: Vec<(String, f64)> =
                params.iter().map(|(k, v)| (k.to_string(), *v)).collect();
            let label = if name == "sine-with-dwell" {
                format!(
                    "{name}, ESC {}",
                    if params[0].1 > 0.5 {
                        "on (thesis D2)"
                    } else {
                        "off"
                    }
                )
            } else {
                name.to_string()
            };
            match run_test(name, text, &sets, &params) {
                Ok(o) => {
                    if name == "sine-with-dwell" {
                        let r1 = o.metrics["yaw_rate_ratio_1s_pct"]
                            .as_f64()
                            .unwrap_or(f64::NAN);
                        esc_rows.push((title.to_string(), params[0].1 > 0.5, r1, o.pass));
                    }
                    let m: Vec<String> = scalars(&o)
                        .into_iter()
                        .filter(|(k, _)| {
                            !matches!(
                                k.as_str(),
                                "speed_kmh" | "entry_speed_kmh" | "esc" | "driver" | "t50_s"
                            )
                        })
                        .map(|(k, v)| format!("{k} {v}"))
                        .collect();
                    let _ = writeln!(
                        w,
                        "| {label} | {} ({} runs) | {} |",
                        verdict(&o),
                        o.runs.len(),
                        m.join("; ")
                    );
                }
                Err(e) => {
                    let _ = writeln!(
                        w,
                        "| {label} | not run | {} |",
                        e.replace('|', "/").replace('\n', " ")
                    );
                }
            }
        }
        let _ = writeln!(w);
    }
    esc_verdict(w, &esc_rows);
    Ok(md)
}

/// The thesis's controller judged as an ESC, from the sine-with-dwell runs above.
fn esc_verdict(w: &mut String, rows: &[(String, bool, f64, Option<bool>)]) {
    let _ = writeln!(w, "## The thesis's yaw-rate controller as an ESC\n");
    let _ = writeln!(w, "| car | worst yaw-rate ratio 1.00 s after COS, ESC off | ESC on | verdict off / on |\n|---|---|---|---|");
    let mut worse = 0;
    let mut cars = 0;
    for pair in rows.chunks(2) {
        let [(car, _, off, pass_off), (_, _, on, pass_on)] = pair else {
            continue;
        };
        cars += 1;
        if on > off {
            worse += 1;
        }
        let v = |p: &Option<bool>| match p {
            Some(true) => "pass",
            Some(false) => "fail",
            None => "—",
        };
        let _ = writeln!(
            w,
            "| {car} | {off:.3} % | {on:.3} % | {} / {} |",
            v(pass_off),
            v(pass_on)
        );
    }
    let _ = writeln!(w);
    let _ = writeln!(
        w,
        "On {worse} of {cars} cars the controller leaves the yaw rate after the manoeuvre larger than without it. It brakes single wheels toward the yaw rate of its reference car (ch. 7.3.2), a 2DOF neutral-steer copy of the car with the same tyres, driven with the same steer and with no control of its own. At the larger amplitudes that reference itself spins: 1.75 s after COS its yaw rate is still about its peak on all three cars (channel yaw_rate_ref_degps in `handsim test sine-with-dwell SCENARIO --set speed_kmh=80 --param esc=1 --out DIR`), and the controller holds the car to it. An ESC aims at what the driver's steer asks of a car that stays within its grip; the thesis's reference does not, so the controller is a path-following aid, not an ESC."
    );
}
