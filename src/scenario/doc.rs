//! docs/scenario.md, written from the schema and the channel table (`handsim docs`), so that
//! the document and the program cannot disagree.

use super::schema::{schema, IfAbsent, Key, Ty};
use crate::channels;

const INTRO: &str = "# The scenario file

One JSON object; the same object travels CLI → worker → share link (`../shared/interfaces.md`).
Every key is checked once at the edge, against the table below: a file with mistakes gets one
message for each (the CLI exits with status 1, the page shows them), naming the key, the value
and what was expected. Unknown keys are errors. SI inside; degrees and km/h only where the key
says so. `handsim schema` prints the same table as JSON.

This file is written by `handsim docs` from the program's schema; edit the schema
(`src/scenario/schema.rs`), not this file.
";

const TYRE_TABLES: &str = "## Tyre tables

`vehicle.tyre.table` names a preset under presets/tyres/ or holds a table object: `quantity`
(`\"lateral_force_n\"` or `\"cornering_stiffness_n_per_deg\"`), `slip_deg` (strictly increasing),
`load` (strictly increasing, > 0), `load_unit` (`\"n\"` or `\"kg\"`), `force_sign` (+1, or −1 for
tables printed with negative force at positive slip), and `values[load][slip]`. Interpolation is
bilinear like interp2 with the point clamped into the table (a warning reports it); below the
lightest load the force falls linearly to zero. A table may also have
`aligning_moment_nm[load][slip]` (N m, same grid; its sign is flipped with `force_sign`).

## Roll stiffness and damping

K_φ = roll coefficient · spring rate + anti-roll bar; C_φ = roll coefficient · damper rate
(+ 2 n_φ² · auxiliary damper on the rear). A 4dof run needs K_φ > m_s g d (else the body rolls
over) and C_φ > 0. With `rear_roll_law` \"ch4.3\": K = 2 K_s (φ²/(1.6158 φ² + 0.387))²,
C = 2 c (φ/(1.6158 φ² + 0.387))² + 2 c_aux (φ/(3.8788 φ² + 0.2574))², φ in rad.
";

const SWEEPS: &str = "## Sweeps

`handsim sweep SCENARIO --vary KEY=START:STOP:STEP` and the page's Sweep tab run the same
points: the scenario with KEY set to each value. A speed sweep of a path gives each point the
time limit `duration_s × speed_kmh / value` (never less than the scenario's own, at most 3600 s),
so that a slower car has the time it needs for the same path.
";

const SUMMARY: &str = "## Summary

`completed` (last target hit), `targets_total`, `targets_reached` (within `hit_radius_m`),
`targets_skipped` (path runs: targets the driver never went for, because the advance rule passed
them the moment they became current, and that were not hit either), `miss_m` (closest approach to each target), `time_s`, `distance_m` (path length driven),
`lost_control`, `warnings`, `end_reason` (`time_limit`, `path_completed`, `lost_control`,
`solver_failed`), `max_lat_acc_mps2`, `max_roll_deg`, `max_sideslip_deg`, `no_rule_steps`,
`max_brake_pressure_mpa` (with speed or yaw control); open loop (constant, step, ramp steer):
`yaw_rate_ss_degps`, `lat_acc_ss_mps2`, `yaw_gain_ss_per_s` (yaw rate over road-wheel steer,
where the steer is not 0), `understeer_gradient_deg_per_g` (from the final state); always
`understeer_gradient_linear_deg_per_g` (K = m/L (b/C_f − a/C_r) at static loads),
`steer_characteristic`, `characteristic_speed_kmh` or `critical_speed_kmh`; `solver`
{method, steps, rejected_steps, rhs_evaluations, run_time_ms}.

Loss of control ends a run: beyond a `limits` value, a speed below 0.5 m/s, a non-finite state,
or a solver that cannot proceed.
";

fn cell(s: &str) -> String {
    s.replace('|', "\\|")
}

fn default_text(k: &Key) -> String {
    match k.default {
        IfAbsent::Required => "required".into(),
        IfAbsent::RequiredFor4dof(_) => "required for 4dof".into(),
        IfAbsent::Number(v) => format!("{v}"),
        IfAbsent::Boolean(b) => format!("{b}"),
        IfAbsent::Text("") => "\"\"".into(),
        IfAbsent::Text(t) => format!("`\"{t}\"`"),
        IfAbsent::Derived(how) => format!("from {how}"),
        IfAbsent::Unset => String::new(),
    }
}

fn allowed_text(k: &Key) -> String {
    match k.ty {
        Ty::Choice => k
            .options
            .iter()
            .map(|(v, _)| format!("`\"{v}\"`"))
            .collect::<Vec<_>>()
            .join(", "),
        Ty::NumberChoice => k
            .options
            .iter()
            .map(|(v, _)| format!("`{v}`"))
            .collect::<Vec<_>>()
            .join(", "),
        Ty::Preset(kind) => {
            let names: Vec<String> = crate::presets::names(kind)
                .iter()
                .map(|n| format!("`{n}`"))
                .collect();
            format!("a preset ({}) or inline", names.join(", "))
        }
        _ => k.range_text(),
    }
}

fn when_text(k: &Key) -> String {
    k.when
        .iter()
        .map(|(p, vs)| format!("{p} = {}", vs.join(" or ")))
        .collect::<Vec<_>>()
        .join("; ")
}

/// The whole of docs/scenario.md.
pub fn scenario_markdown() -> String {
    let mut out = String::from(INTRO);
    let mut group = "";
    for k in &schema().keys {
        if k.group != group {
            group = k.group;
            out.push_str(&format!(
                "\n## {group}\n| key | type | unit | default | allowed | used when | meaning |\n|---|---|---|---|---|---|---|\n"
            ));
        }
        out.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} | {} |\n",
            k.path,
            k.ty.name(),
            cell(k.unit),
            cell(&default_text(k)),
            cell(&allowed_text(k)),
            cell(&when_text(k)),
            cell(k.description)
        ));
    }
    out.push('\n');
    out.push_str(TYRE_TABLES);
    out.push_str("\n## Output channels\nCSV header names; one row per output step. `handsim channels` prints this table as JSON.\n\n| channel | unit | label | models | recorded |\n|---|---|---|---|---|\n");
    for c in channels::all() {
        let models = channels::models_of(c);
        let when = match c.when {
            channels::When::Always => "always",
            channels::When::Path => "path runs",
            channels::When::YawControl => "with yaw control",
            channels::When::SpeedPlan => "with a speed plan",
        };
        out.push_str(&format!(
            "| `{}` | {} | {} | {} | {} |\n",
            c.name,
            cell(c.unit),
            cell(c.label),
            models.join(", "),
            when
        ));
    }
    out.push('\n');
    out.push_str(SWEEPS);
    out.push('\n');
    out.push_str(SUMMARY);
    out
}
