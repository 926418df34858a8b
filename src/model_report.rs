//! `handsim report models`: docs/models.md, the vehicle models and what the 6DOF model adds,
//! with its heave and pitch modes for every vehicle preset, braking in a turn in 4DOF and
//! 6DOF, and how far a body rigid in pitch is from the 4DOF model, all computed from runs.

use handsim_core::models::pitch_6dof::pitch_modes;
use handsim_core::models::MODELS;
use handsim_core::presets;
use handsim_core::results::Columns;
use handsim_core::run::run;
use handsim_core::scenario::{apply_set, Scenario};
use handsim_core::tyre::G_MPS2;
use serde_json::Value;
use std::fmt::Write;

const VEHICLES: &[&str] = &[
    "fs-table-5-1",
    "car-201",
    "handsim-default",
    "passenger-1200-b1",
    "carsimed-1700",
];

/// The brake-in-turn presets' brakes come on at this time, s.
const BRAKES_ON_S: f64 = 2.0;

fn no_clock() -> f64 {
    0.0
}

fn scenario(preset: &str, sets: &[&str]) -> Result<Scenario, String> {
    let text = presets::get("scenarios", preset).ok_or_else(|| format!("no preset {preset}"))?;
    let mut root: Value = serde_json::from_str(text).map_err(|e| e.to_string())?;
    for s in sets {
        apply_set(&mut root, s).map_err(|e| e.0)?;
    }
    Scenario::from_value(root).map_err(|e| e.0)
}

fn columns(sc: &Scenario) -> Columns {
    run(sc, &no_clock).columns
}

fn col<'a>(c: &'a Columns, name: &str) -> Result<&'a [f64], String> {
    c.get(name).ok_or_else(|| format!("no channel {name}"))
}

/// The value of channel `name` at time `t_s`.
fn at(c: &Columns, name: &str, t_s: f64) -> Result<f64, String> {
    let t = col(c, "t_s")?;
    let i = t
        .iter()
        .position(|&x| x >= t_s - 1e-9)
        .unwrap_or(t.len() - 1);
    Ok(col(c, name)?[i])
}

/// The channels the rigid-body comparison reads: the motion, the roll and a load.
const COMPARED: &[&str] = &[
    "y_m",
    "yaw_rate_degps",
    "lat_acc_mps2",
    "speed_kmh",
    "roll_deg",
    "fz_fl_n",
];

/// The largest difference of the `COMPARED` channels, over its peak in the first run: (the
/// worst channel, its relative difference).
fn worst_shared(a: &Columns, b: &Columns) -> Result<(String, f64), String> {
    let mut worst = (String::new(), 0.0);
    for name in COMPARED {
        let (ours, other) = (col(a, name)?, col(b, name)?);
        let peak = ours.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let d = ours
            .iter()
            .zip(other)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
            / peak;
        if d > worst.1 {
            worst = (name.to_string(), d);
        }
    }
    Ok(worst)
}

pub fn models_markdown() -> Result<String, String> {
    let mut md = String::new();
    let w = &mut md;
    let _ = writeln!(w, "# Vehicle models\n");
    let _ = writeln!(
        w,
        "Written by `handsim report models` from runs (tests/docs_generated.rs holds it). The \
         scenario key `model` picks one:\n"
    );
    let _ = writeln!(w, "| `model` | what it is |\n|---|---|");
    for m in MODELS {
        let what = match m.name {
            "2dof" => "the bicycle model: lateral velocity and yaw rate at a constant speed, one tyre force per axle at the static loads (thesis 3.1–3.3)",
            "4dof" => "speed, lateral velocity, yaw rate and roll, with per-wheel loads from the lateral load transfer (3.25–3.28, 6.1–6.4), brakes and traction as forces (3.4–3.7)",
            "6dof" => "the 4DOF model with the sprung mass's pitch and heave: braking and traction move load between the axles; wheel spin as an option",
            _ => "",
        };
        let _ = writeln!(w, "| `{}` ({}) | {what} |", m.name, m.label);
    }
    let _ = writeln!(
        w,
        "\n## The 6DOF model\n\n\
The thesis's future work (ch. 9) asks for \"a more complex (at least five or six degrees of \
freedom) vehicle model including the pitch motion\", so that longitudinal load transfer is taken \
into account. The 4DOF model keeps its static axle loads under braking and traction; the 6DOF \
model adds the sprung mass's pitch θ (positive nose down) and heave z (up), from the static \
position, on a spring and damper per axle at the wheels (vertical rates k, c; front at x = a, rear \
at x = −b):\n\n\
    F_f = −k_f (z − a θ) − c_f (z' − a θ'),   F_r = −k_r (z + b θ) − c_r (z' + b θ')\n\
    m_s z'' = F_f + F_r\n\
    I_yy θ'' = −a F_f + b F_r − (1 − anti) m_s a_x h_s\n\n\
with a_x = U' − rV the body's longitudinal acceleration and h_s the sprung mass's centre-of-gravity \
height (m h = m_s h_s + m_u h_u). The share `anti` (`anti_dive` under braking, `anti_squat` under \
traction) of the sprung mass's transfer goes through the suspension links at once, without \
deflecting the springs; the unsprung masses' share m_u a_x h_u / L is immediate too. Each axle's \
wheels get half of its spring force and of the immediate transfer on top of the 4DOF model's loads, \
so in the steady state the front axle gains −m a_x h / L. With `rigid_pitch` the body neither \
pitches nor heaves and the whole transfer is immediate. The loads depend on a_x, which depends on \
the tyre forces at those loads: the model iterates the 4DOF right-hand side to the fixed point. \
Small angles; the anti geometry's jacking force and the roll–pitch coupling are not modelled.\n\n\
**Wheel spin** (`vehicle.wheel_spin`): each wheel's spin ω is a state, I_w ω' = T_drive − \
T_brake − R F_x, the brake torque fading to 0 below 0.5 rad/s so that a locked wheel holds still. \
The slip ratio is κ = (R ω − u) / u (u the speed of the wheel's centre along the wheel, at least \
1 m/s in the denominator) and F_x = μ F_z tanh(C κ / μ) with μ the road friction and C \
`vehicle.tyre.longitudinal_slip_stiffness`; the friction ellipse, if on, limits the lateral force \
by it. Without wheel spin the drive and brake forces act on the tyres as in the 4DOF model.\n\n\
**Defaults** from what a vehicle file already gives: each axle's ride rate is the vertical rate of \
the springs its roll stiffness is made of, 4 × roll coefficient × spring rate / track² (so 2 × \
the spring rate with the springs at the wheels), and its ride damping likewise from the dampers; \
I_yy = I_zz − I_xx (a flat body's perpendicular axes), at least I_zz / 2; a wheel's inertia is a \
disc of its corner's unsprung mass. Checked against closed forms in tests/pitch_6dof.rs: the \
load shift and the pitch angle under steady braking within 0.5 %, anti-dive's share, the modes \
below against the eigenvalues of the model's own linearisation (nalgebra), a locked-wheel stop \
against v² / (2 μ g) within 1 %, and a driven wheel's slip ratio against its tyre curve within \
1 %.\n"
    );

    let _ = writeln!(w, "## Heave and pitch of the vehicle presets\n");
    let _ = writeln!(
        w,
        "The linearised modes (`pitch_modes`, checked against the eigenvalues) with the default \
         ride rates, and the pitch under 0.5 g of braking in the steady state, \
         (1 − anti) m_s h_s (1/k_f + 1/k_r) / L² × 0.5 g.\n"
    );
    let _ = writeln!(
        w,
        "| vehicle | ride rate front / rear, N/m | I_yy, kg m² | heave mode | pitch mode | pitch at 0.5 g braking |\n|---|---|---|---|---|---|"
    );
    for name in VEHICLES {
        let doc = serde_json::json!({
            "model": "6dof", "speed_kmh": 40, "duration_s": 1, "vehicle": name,
            "manoeuvre": {"kind": "constant_steer", "steer_deg": 0},
        });
        let sc = Scenario::from_value(doc).map_err(|e| format!("{name}: {}", e.0))?;
        let v = &sc.vehicle;
        let p = &v.pitch;
        let modes = pitch_modes(v);
        let mode = |i: usize| {
            format!(
                "{:.2} Hz, ζ {:.2}",
                modes[i].frequency_hz, modes[i].damping_ratio
            )
        };
        let (k, l) = (p.ride_rate_n_per_m, v.wheelbase_m());
        let pitch = (1.0 - p.anti_dive)
            * v.sprung_mass_kg()
            * v.sprung_cg_height_m()
            * (1.0 / k[0] + 1.0 / k[1])
            / (l * l)
            * 0.5
            * G_MPS2;
        let _ = writeln!(
            w,
            "| `{name}` | {:.0} / {:.0} | {:.0} | {} | {} | {:.2} deg |",
            k[0],
            k[1],
            p.iyy_kgm2,
            mode(0),
            mode(1),
            pitch.to_degrees()
        );
    }

    brake_in_turn(w)?;
    rigid_limit(w)?;
    Ok(md)
}

/// Braking in a turn: the presets `brake-in-turn-60kmh-4dof` and `-6dof`, and the 6DOF car
/// rigid in pitch and with wheel spin.
fn brake_in_turn(w: &mut String) -> Result<(), String> {
    let _ = writeln!(w, "\n## Braking in a turn: 4DOF against 6DOF\n");
    let _ = writeln!(
        w,
        "Presets `brake-in-turn-60kmh-4dof` and `brake-in-turn-60kmh-6dof`: the B1 passenger car \
         (1200 kg) on a 2° steer at 60 km/h, the brakes on over 0.2 s at {BRAKES_ON_S} s at the \
         brake model's full pressure, the steer held. The thesis's remark (ch. 9) predicts what \
         a model with pitch shows and the 4DOF cannot: braking moves load to the front axle, whose \
         tyres gain cornering force while the rear's lose it, so the car turns in (its yaw rate \
         rises) although it slows, where the 4DOF car's yaw rate only falls with the speed.\n"
    );
    let _ = writeln!(
        w,
        "| model | yaw rate at {BRAKES_ON_S} s, deg/s | peak after, deg/s | at {:.1} s | front axle load at {:.1} s, N | pitch at {:.1} s | sideslip at {:.1} s | Y at 5 s, m |\n|---|---|---|---|---|---|---|---|",
        BRAKES_ON_S + 1.0,
        BRAKES_ON_S + 1.0,
        BRAKES_ON_S + 1.0,
        BRAKES_ON_S + 1.0
    );
    let runs: [(&str, &str, &[&str]); 4] = [
        ("4dof", "brake-in-turn-60kmh-4dof", &[]),
        (
            "6dof, rigid in pitch",
            "brake-in-turn-60kmh-6dof",
            &["vehicle.suspension.rigid_pitch=true"],
        ),
        ("6dof", "brake-in-turn-60kmh-6dof", &[]),
        (
            "6dof with wheel spin",
            "brake-in-turn-60kmh-6dof",
            &["vehicle.wheel_spin=true"],
        ),
    ];
    let mut rise = Vec::new();
    for (label, preset, sets) in runs {
        let c = columns(&scenario(preset, sets)?);
        let t = col(&c, "t_s")?;
        let r = col(&c, "yaw_rate_degps")?;
        let before = at(&c, "yaw_rate_degps", BRAKES_ON_S)?;
        let peak = t
            .iter()
            .zip(r)
            .filter(|(t, _)| **t > BRAKES_ON_S)
            .fold(f64::NEG_INFINITY, |m, (_, r)| m.max(*r));
        let later = BRAKES_ON_S + 1.0;
        let front = at(&c, "fz_fl_n", later)? + at(&c, "fz_fr_n", later)?;
        let pitch = c.get("pitch_deg").map_or("–".to_string(), |_| {
            format!("{:.2} deg", at(&c, "pitch_deg", later).unwrap_or(0.0))
        });
        let _ = writeln!(
            w,
            "| {label} | {before:.2} | {peak:.2} | {:.2} | {front:.0} | {pitch} | {:.2} deg | {:.2} |",
            at(&c, "yaw_rate_degps", later)?,
            at(&c, "sideslip_deg", later)?,
            *col(&c, "y_m")?.last().unwrap_or(&0.0),
        );
        rise.push((label, (peak / before - 1.0) * 100.0));
    }
    let words: Vec<String> = rise
        .iter()
        .map(|(l, p)| {
            if *p > 0.05 {
                format!("{l}: the yaw rate rises {p:.0} % over its value before the brakes")
            } else {
                format!("{l}: the yaw rate does not rise")
            }
        })
        .collect();
    let _ = writeln!(w, "\n{}.", words.join("; "));
    Ok(())
}

/// A body rigid in pitch against the 4DOF model, on the paths and the constant steer.
fn rigid_limit(w: &mut String) -> Result<(), String> {
    let _ = writeln!(
        w,
        "\n## Rigid in pitch and heave: the 4DOF model plus m a_x h / L\n"
    );
    let _ = writeln!(
        w,
        "With `rigid_pitch` and without wheel spin the 6DOF car is the 4DOF car with the \
         longitudinal load transfer m a_x h / L, at once. A rigid body still transfers load (the \
         closed form holds at any stiffness), so the runs are not the 4DOF runs: they differ by \
         what that transfer does, which the table measures (the largest difference of Y, yaw rate, \
         lateral acceleration, speed, roll and the front-left load, over its peak in the 4DOF \
         run). With the transfer taken out too, the 6DOF \
         model gives the 4DOF runs bit for bit (the unit test in src/models/pitch_6dof.rs).\n"
    );
    let _ = writeln!(
        w,
        "| scenario | largest difference, of peak | in channel |\n|---|---|---|"
    );
    for preset in [
        "fs-table-5-1-45kmh-4dof",
        "carsimed-constant-steer-40kmh",
        "brake-in-turn-60kmh-4dof",
    ] {
        let four = columns(&scenario(preset, &[])?);
        let six = columns(&scenario(
            preset,
            &["model=6dof", "vehicle.suspension.rigid_pitch=true"],
        )?);
        let (name, d) = worst_shared(&four, &six)?;
        let _ = writeln!(w, "| `{preset}` | {:.1} % | `{name}` |", d * 100.0);
    }
    Ok(())
}
