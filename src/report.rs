//! The reproduction report: every number the thesis gives, the thesis value, ours, the
//! difference in %, and which targets were hit. `handsim report` writes docs/reproduction.md.
//! The thesis values are typed in here from the seed (line numbers given); they are not ours.

use handsim_core::presets;
use handsim_core::run::{run, RunOutput};
use handsim_core::scenario::Scenario;
use std::fmt::Write as _;

/// A passage of the thesis the report cites: its lines in the seed text and what the report
/// quotes from it (`tests/seed_citations.rs` finds every quote on those lines).
pub struct Cite {
    pub first: usize,
    pub last: usize,
    /// read by tests/seed_citations.rs
    #[allow(dead_code)]
    pub quotes: &'static [&'static str],
}

impl Cite {
    /// "seed 1571-1575" or "seed 1628".
    pub fn at(&self) -> String {
        if self.first == self.last {
            format!("seed {}", self.first)
        } else {
            format!("seed {}-{}", self.first, self.last)
        }
    }
}

pub const SEED_TABLE_5_2: Cite = Cite {
    first: 1571,
    last: 1575,
    quotes: &[
        "283.25", "22.66", "283.31", "283.285", "21.47", "284.518", "21.56", "286.667", "20.64",
        "289.056", "20.81", "295.167", "19.32", "299.303", "19.59", "305.167", "18.31", "339.162",
        "20.35",
    ],
};
pub const SEED_B1_TABLE_2: Cite = Cite {
    first: 2439,
    last: 2442,
    quotes: &[
        "113.8", "316.11", "114.2", "317.22", "57.27", "318.17", "57.5", "319.44", "23.07",
        "320.42", "23.62", "328.05", "19.91", "331.83", "22.17", "369.5",
    ],
};
pub const SEED_ALL_POINTS_45: Cite = Cite {
    first: 1628,
    last: 1628,
    quotes: &[
        "45 Kph",
        "all the targeted points were hit almost without any er",
    ],
};
pub const SEED_EVERY_TIME_STEP: Cite = Cite {
    first: 1447,
    last: 1447,
    quotes: &["at every time step"],
};
pub const SEED_B1_CONTROLLER: Cite = Cite {
    first: 2351,
    last: 2351,
    quotes: &["Error1 and Beta"],
};
pub const SEED_BRAKE_LEVEL: Cite = Cite {
    first: 2116,
    last: 2116,
    quotes: &["1/40 to 1/10 of the maximum braking force"],
};
pub const SEED_ROCKER_A_FACTOR: Cite = Cite {
    first: 1899,
    last: 1901,
    quotes: &["0.564", "2.54"],
};
pub const SEED_ROCKER_A_RATE: Cite = Cite {
    first: 1905,
    last: 1905,
    quotes: &["2250 Ns/m", "5627 Ns/m"],
};
pub const SEED_ROCKER_B_FACTOR: Cite = Cite {
    first: 1936,
    last: 1936,
    quotes: &["0.716", "4.096"],
};
pub const SEED_ROCKER_B_RATE: Cite = Cite {
    first: 1960,
    last: 1960,
    quotes: &["9216.6 Ns/m"],
};
pub const SEED_PATH_GAIN: Cite = Cite {
    first: 1856,
    last: 1856,
    quotes: &["up to 7 cm", "10000 Ns/m"],
};
pub const SEED_TABLE_6_4: Cite = Cite {
    first: 1952,
    last: 1956,
    quotes: &[
        "750\t295\t183",
        "1500\t589\t366",
        "3000\t1179\t732",
        "6000\t2358\t1464",
        "10000\t3930\t2441",
    ],
};
pub const SEED_B1_MODELS: Cite = Cite {
    first: 2432,
    last: 2432,
    quotes: &["2DOF and 3DOF"],
};
/// Table 6.4 (`SEED_TABLE_6_4`): original-design auxiliary damper rate, its equivalent with
/// rocker A and with rocker B and the modified axle, Ns/m.
pub const TABLE_6_4: &[(f64, f64, f64)] = &[
    (750.0, 295.0, 183.0),
    (1500.0, 589.0, 366.0),
    (3000.0, 1179.0, 732.0),
    (6000.0, 2358.0, 1464.0),
    (10000.0, 3930.0, 2441.0),
];

/// Every passage the report cites (tests/seed_citations.rs checks them).
#[allow(dead_code)]
pub const CITES: &[&Cite] = &[
    &SEED_TABLE_5_2,
    &SEED_B1_TABLE_2,
    &SEED_ALL_POINTS_45,
    &SEED_EVERY_TIME_STEP,
    &SEED_B1_CONTROLLER,
    &SEED_BRAKE_LEVEL,
    &SEED_ROCKER_A_FACTOR,
    &SEED_ROCKER_A_RATE,
    &SEED_ROCKER_B_FACTOR,
    &SEED_ROCKER_B_RATE,
    &SEED_PATH_GAIN,
    &SEED_TABLE_6_4,
    &SEED_B1_MODELS,
];

/// Table 5.2 (`SEED_TABLE_5_2`): speed km/h, 2DOF distance m, 2DOF time s, 4DOF distance m, 4DOF time s.
pub const TABLE_5_2: &[(f64, f64, f64, f64, f64)] = &[
    (45.0, 283.25, 22.66, 283.31, 22.66),
    (47.5, 283.285, 21.47, 284.518, 21.56),
    (50.0, 286.667, 20.64, 289.056, 20.81),
    (55.0, 295.167, 19.32, 299.303, 19.59),
    (60.0, 305.167, 18.31, 339.162, 20.35),
];
/// B1 Table 2 (`SEED_B1_TABLE_2`): speed km/h, 2DOF time s, 2DOF path m, 3DOF time s, 3DOF path m.
pub const B1_TABLE_2: &[(f64, f64, f64, f64, f64)] = &[
    (10.0, 113.8, 316.11, 114.2, 317.22),
    (20.0, 57.27, 318.17, 57.5, 319.44),
    (50.0, 23.07, 320.42, 23.62, 328.05),
    (60.0, 19.91, 331.83, 22.17, 369.5),
];

pub fn clock_none() -> f64 {
    0.0
}

/// Runs a preset scenario with overrides.
pub fn run_preset(name: &str, sets: &[String]) -> Result<RunOutput, String> {
    let text =
        presets::get("scenarios", name).ok_or_else(|| format!("no scenario preset {name}"))?;
    let sc = Scenario::from_json(text, sets).map_err(|e| e.0)?;
    Ok(run(&sc, &clock_none))
}

/// (ours - theirs) / theirs in %.
pub fn pct(ours: f64, theirs: f64) -> f64 {
    (ours - theirs) / theirs * 100.0
}

fn hits(o: &RunOutput) -> String {
    let s = &o.summary;
    format!(
        "{}/{} (worst miss {:.2} m)",
        s.targets_reached,
        s.targets_total,
        s.miss_m.iter().cloned().fold(0.0, f64::max)
    )
}

/// The speed part of a preset name: 47.5 -> "47p5kmh".
pub fn kmh(v: f64) -> String {
    format!("{v}").replace('.', "p") + "kmh"
}

/// The whole report as Markdown.
pub fn reproduction_markdown() -> Result<String, String> {
    let mut md = String::new();
    let w = &mut md;
    let _ = writeln!(w, "# Reproduction of the thesis's numbers\n");
    let _ = writeln!(w, "Generated by `handsim report` (src/report.rs); do not edit by hand. Thesis values are typed in from the seed (line numbers below). \"diff\" is (ours - thesis) / thesis. A target counts as hit when the car passes within 1 m (`driver.hit_radius_m`), our threshold, not the thesis's.\n");
    let _ = writeln!(w, "Defaults that these runs use, each a parameter: Error2 sign -1 (`driver.error2_sign`), absolute fuzzy output, controller sample 0.01 s, target advance when within 0.5 m or passed (x' < 0), Dormand-Prince 5(4) rel 1e-6 / abs 1e-9, the Avon tyre table on the Formula Student cars and Dunlop D8 on the 1200 kg car, D1 for 2DOF and D2 (with its fuzzy speed control) for 4DOF.\n");

    table_5_2(w)?;
    target_advance(w)?;
    readings(w)?;
    b1_table_2(w)?;
    yaw_control(w)?;
    car_201(w)?;
    Ok(md)
}

/// The report's section: Table 5.2.
fn table_5_2(w: &mut String) -> Result<(), String> {
    let _ = writeln!(
        w,
        "## Table 5.2: Formula Student (Table 5.1), displacement and time ({})\n",
        SEED_TABLE_5_2.at()
    );
    let _ = writeln!(w, "| speed | model | thesis distance (m) | ours | diff | thesis time (s) | ours | diff | targets hit | end |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|---|---|---|");
    for &(v, d2, t2, d4, t4) in TABLE_5_2 {
        for (m, d, t) in [("2dof", d2, t2), ("4dof", d4, t4)] {
            let o = run_preset(&format!("fs-table-5-1-{}-{m}", kmh(v)), &[])?;
            let s = &o.summary;
            let _ = writeln!(
                w,
                "| {v} km/h | {m} | {d} | {:.2} | {:+.1} % | {t} | {:.2} | {:+.1} % | {} | {} |",
                s.distance_m,
                pct(s.distance_m, d),
                s.time_s,
                pct(s.time_s, t),
                hits(&o),
                s.end_reason
            );
        }
    }
    let _ = writeln!(w, "\n\"All points hit almost without error up to 45 km/h\" (seed 1628): the Formula Student path below 45 km/h:\n");
    let _ = writeln!(
        w,
        "| speed | 2DOF targets hit | 4DOF targets hit |\n|---|---|---|"
    );
    for v in [10.0, 20.0, 30.0, 40.0] {
        let a = run_preset(&format!("fs-table-5-1-{}-2dof", kmh(v)), &[])?;
        let b = run_preset(&format!("fs-table-5-1-{}-4dof", kmh(v)), &[])?;
        let _ = writeln!(w, "| {v} km/h | {} | {} |", hits(&a), hits(&b));
    }

    Ok(())
}

/// The report's section: the two target-advance rules on Table 5.2.
fn target_advance(w: &mut String) -> Result<(), String> {
    let _ = writeln!(
        w,
        "\n## The target-advance rule (`driver.target_advance`) on Table 5.2\n"
    );
    let _ = writeln!(w, "\"behind\" (5.3.1 as printed): a target is passed once it is reached or behind the car, which can pass several at once. \"crossing\" (the default): the current target only, once reached or once the car crosses the line through it square to the segment leading to it. Both columns are computed by this report.\n");
    let _ = writeln!(w, "| speed | model | thesis distance (m) | behind | diff | targets hit (skipped) | crossing | diff | targets hit (skipped) |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|---|---|");
    let behind = ["driver.target_advance=behind".to_string()];
    let crossing = ["driver.target_advance=crossing".to_string()];
    let mut mean = [0.0f64; 2];
    for &(v, d2, _, d4, _) in TABLE_5_2 {
        for (m, d) in [("2dof", d2), ("4dof", d4)] {
            let name = format!("fs-table-5-1-{}-{m}", kmh(v));
            let a = run_preset(&name, &behind)?;
            let b = run_preset(&name, &crossing)?;
            let cell =
                |o: &RunOutput| format!("{} ({})", hits(o), o.summary.targets_skipped.unwrap_or(0));
            let (pa, pb) = (pct(a.summary.distance_m, d), pct(b.summary.distance_m, d));
            mean[0] += pa.abs() / (2 * TABLE_5_2.len()) as f64;
            mean[1] += pb.abs() / (2 * TABLE_5_2.len()) as f64;
            let _ = writeln!(
                w,
                "| {v} km/h | {m} | {d} | {:.2} | {pa:+.1} % | {} | {:.2} | {pb:+.1} % | {} |",
                a.summary.distance_m,
                cell(&a),
                b.summary.distance_m,
                cell(&b)
            );
        }
    }
    // B1 Table 2 (appendix), the path lengths of both models
    let mut b1 = [0.0f64; 2];
    let mut b1_rows = String::new();
    for &(v, _, p2, _, p3) in B1_TABLE_2 {
        for (m, d) in [("2dof", p2), ("4dof", p3)] {
            let name = format!("b1-passenger-path-{}-{m}", kmh(v));
            let (a, b) = (run_preset(&name, &behind)?, run_preset(&name, &crossing)?);
            let (pa, pb) = (pct(a.summary.distance_m, d), pct(b.summary.distance_m, d));
            b1[0] += pa.abs() / (2 * B1_TABLE_2.len()) as f64;
            b1[1] += pb.abs() / (2 * B1_TABLE_2.len()) as f64;
            let _ = writeln!(
                b1_rows,
                "| {v} km/h | {m} | {d} | {:.2} | {pa:+.1} % | {:.2} | {pb:+.1} % |",
                a.summary.distance_m, b.summary.distance_m
            );
        }
    }
    let n52 = (2 * TABLE_5_2.len()) as f64;
    let nb1 = (2 * B1_TABLE_2.len()) as f64;
    let both = |i: usize| (mean[i] * n52 + b1[i] * nb1) / (n52 + nb1);
    let closer = if both(1) <= both(0) {
        "crossing, the default, is the closer"
    } else {
        "behind is the closer, although crossing is the default"
    };
    let _ = writeln!(
        w,
        "\nMean |distance diff| over the table: behind {:.1} %, crossing {:.1} %.\n",
        mean[0], mean[1]
    );
    let _ = writeln!(w, "B1 Table 2 (path length, {}):\n\n| speed | model | thesis path (m) | behind | diff | crossing | diff |\n|---|---|---|---|---|---|---|\n{b1_rows}", SEED_B1_TABLE_2.at());
    let _ = writeln!(w, "Mean |distance diff| over B1 Table 2: behind {:.1} %, crossing {:.1} %. Over both tables ({} rows): behind {:.1} %, crossing {:.1} %: {closer} of the two.", b1[0], b1[1], n52 + nb1, both(0), both(1));
    Ok(())
}

/// The report's section: the contested readings (GUIDE), each a parameter, measured.
fn readings(w: &mut String) -> Result<(), String> {
    let _ = writeln!(
        w,
        "\n### Which reading reproduces ch. 5 (measured, 2DOF, Formula Student path)\n"
    );
    let _ = writeln!(w, "Each contested reading of the GUIDE is a scenario key; every row changes one of them from the default (first row). The last column compares the distance driven with Table 5.2 at 45 and 50 km/h ({} and {} m).\n", TABLE_5_2[0].1, TABLE_5_2[2].1);
    let _ = writeln!(
        w,
        "| reading | keys | 10 km/h | 30 km/h | 45 km/h | 50 km/h | distance vs Table 5.2 at 45 / 50 km/h |\n|---|---|---|---|---|---|---|"
    );
    let readings: &[(&str, &[&str])] = &[
        (
            "default (Error2 sign -1, Avon, absolute output, 10 ms sample, reached within 0.5 m, mid-range when no rule fires, Error2 wrapped)",
            &[],
        ),
        (
            "Error2 sign +1 (eq. 5.7 as printed)",
            &["driver.error2_sign=1"],
        ),
        ("Goodyear FSAE tyre", &["vehicle.tyre.table=goodyear-fsae"]),
        (
            "Error2 sign +1, Goodyear FSAE",
            &["driver.error2_sign=1", "vehicle.tyre.table=goodyear-fsae"],
        ),
        ("incremental output (1/s)", &["driver.output=incremental"]),
        (
            "controller sample 0.005 s (nearer \"every time step\", seed 1447)",
            &["driver.sample_time_s=0.005", "output_dt_s=0.005"],
        ),
        ("controller sample 0.02 s", &["driver.sample_time_s=0.02"]),
        ("controller sample 0.05 s", &["driver.sample_time_s=0.05"]),
        ("controller sample 0.1 s", &["driver.sample_time_s=0.1"]),
        ("reached within 0.25 m", &["driver.reach_radius_m=0.25"]),
        ("reached within 2 m", &["driver.reach_radius_m=2"]),
        (
            "no rule fired: hold the last angle",
            &["driver.no_rule=hold"],
        ),
        ("Error2 not wrapped", &["driver.wrap_error2=false"]),
    ];
    // per reading: mean |distance diff| at 45/50 km/h (%), every target hit at 10-45 km/h,
    // worst miss at 10-45 km/h (m)
    struct Score<'a> {
        label: &'a str,
        mean_diff: f64,
        all_hit: bool,
        worst_miss_m: f64,
    }
    let mut scores: Vec<Score> = Vec::new();
    for &(label, sets) in readings {
        let keys = if sets.is_empty() {
            "(none)".to_string()
        } else {
            sets.iter()
                .map(|k| format!("`{k}`"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        let mut row = format!("| {label} | {keys} |");
        let (mut all_hit, mut worst, mut diffs) = (true, 0.0f64, Vec::new());
        for v in [10.0, 30.0, 45.0, 50.0] {
            let mut s: Vec<String> = sets.iter().map(|k| k.to_string()).collect();
            s.push(format!("speed_kmh={v}"));
            s.push("duration_s=150".into());
            let o = run_preset("fs-table-5-1-45kmh-2dof", &s)?;
            let _ = write!(row, " {}, {:.1} m |", hits(&o), o.summary.distance_m);
            let sm = &o.summary;
            if v <= 45.0 {
                all_hit &= sm.targets_reached == sm.targets_total;
                worst = sm.miss_m.iter().cloned().fold(worst, f64::max);
            }
            if let Some(t) = TABLE_5_2.iter().find(|t| t.0 == v) {
                diffs.push(pct(sm.distance_m, t.1));
            }
        }
        let _ = writeln!(w, "{row} {:+.1} % / {:+.1} % |", diffs[0], diffs[1]);
        scores.push(Score {
            label,
            mean_diff: diffs.iter().map(|d| d.abs()).sum::<f64>() / diffs.len() as f64,
            all_hit,
            worst_miss_m: worst,
        });
    }
    let default = &scores[0];
    let lost: Vec<&str> = scores
        .iter()
        .filter(|s| s.worst_miss_m > 5.0)
        .map(|s| s.label)
        .collect();
    let close: Vec<&Score> = scores
        .iter()
        .filter(|s| s.all_hit && s.label != default.label)
        .collect();
    let spread = close
        .iter()
        .map(|s| (s.mean_diff - default.mean_diff).abs())
        .fold(0.0, f64::max);
    let best = scores
        .iter()
        .filter(|s| s.all_hit)
        .min_by(|a, b| a.mean_diff.total_cmp(&b.mean_diff))
        .map_or(("none".to_string(), f64::NAN), |s| {
            (s.label.to_string(), s.mean_diff)
        });
    let _ = writeln!(
        w,
        "\nWhat decides the thesis's behaviour: with {} the pilot loses the path at or below 45 km/h (a target missed by more than 5 m), against seed 1628. The readings that keep every target up to 45 km/h ({}) drive within {:.1} % (mean |diff| at 45 and 50 km/h) of the default's {:.1} %: the thesis does not decide between them. Closest to Table 5.2 of them: **{}** ({:.1} %).",
        lost.join(", "),
        close.iter().map(|s| s.label).collect::<Vec<_>>().join(", "),
        spread,
        default.mean_diff,
        best.0,
        best.1
    );
    let _ = writeln!(w, "\nThe defaults stay: the middle of the output range when no rule fires is what MATLAB's evalfis (and so the thesis's Fuzzy Logic Controller block) outputs, \"hold\" is not; a reach radius of 2 m shortens the path by counting a target reached 2 m before the car gets there (it is then missed by up to 2 m, over our 1 m hit threshold); the 10 ms controller sample equals the output step, and the thesis's \"at every time step\" (seed 1447) is approached by 5 ms, which drives the same line (table above).");

    let _ = writeln!(
        w,
        "\n### Differences above 5 %, and their causes (investigated, not tuned away)\n"
    );
    let d1_45 = run_preset(
        "fs-table-5-1-45kmh-4dof",
        &[
            "driver.fis=path-2dof".into(),
            "driver.speed_control=false".into(),
        ],
    )?;
    let d2_45 = run_preset("fs-table-5-1-45kmh-4dof", &[])?;
    let _ = writeln!(w, "- **4DOF at 45 km/h ({:+.1} % with D2)**: the 4DOF runs use D2 (the thesis's 4DOF system), whose Error1/Error2 sets are narrower than D1's (zero +-1.5 deg, Low peaking at 0.5 deg): it steers harder at each target and drives a longer line. The same 4DOF car driven by D1 covers {:.2} m at 45 km/h ({:+.1} %), like our 2DOF runs, but not like for like: D1 has no speed outputs, so speed control is off and the car slows to {:.1} km/h. The thesis's 4DOF distance equals its 2DOF one at 45 km/h, which fits D1 rather than D2 there.", pct(d2_45.summary.distance_m, 283.31), d1_45.summary.distance_m, pct(d1_45.summary.distance_m, 283.31), d1_45.columns.get("speed_kmh").and_then(|c| c.last().copied()).unwrap_or(f64::NAN));
    // the 60 km/h rows, described from their runs
    let mut at60 = Vec::new();
    for (m, d) in [("2dof", TABLE_5_2[4].1), ("4dof", TABLE_5_2[4].3)] {
        let o = run_preset(&format!("fs-table-5-1-60kmh-{m}"), &[])?;
        let miss = &o.summary.miss_m;
        let first = miss
            .iter()
            .position(|x| *x > 5.0)
            .map_or("no target".into(), |k| {
                format!("target {} by {:.0} m", k + 1, miss[k])
            });
        at60.push(format!(
            "{} {:+.0} % (first missed by more than 5 m: {first}; {}, {} of 7 hit, {} skipped)",
            m.to_uppercase(),
            pct(o.summary.distance_m, d),
            o.summary.end_reason.replace('_', " "),
            o.summary.targets_reached,
            o.summary.targets_skipped.unwrap_or(0)
        ));
    }
    let _ = writeln!(w, "- **60 km/h**: {}. The thesis's car at 60 km/h drove the whole path (305 m in 2DOF). Either its car had more grip at that speed or its driver turned earlier; the tyre of the thesis is not stated (GUIDE), and the Avon table ends at 10 deg of slip.", at60.join("; "));
    // the 45-55 km/h rows' spread, per model
    let mut spread = Vec::new();
    for (m, col) in [("2DOF", 1usize), ("4DOF", 3)] {
        let mut p = Vec::new();
        for r in TABLE_5_2.iter().filter(|r| r.0 <= 55.0) {
            let d = if col == 1 { r.1 } else { r.3 };
            p.push(pct(
                run_preset(
                    &format!("fs-table-5-1-{}-{}", kmh(r.0), m.to_lowercase()),
                    &[],
                )?
                .summary
                .distance_m,
                d,
            ));
        }
        let (lo, hi) = p
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(*x), b.max(*x)));
        spread.push(format!("{m} {lo:+.1} to {hi:+.1} %"));
    }
    let _ = writeln!(w, "- **Our Table 5.2 distances at 45-55 km/h are longer than the thesis's** ({}): our pilot passes each target and then turns, overshooting by a few tenths of a metre; no other reading of the GUIDE shortens it by more than a fraction of this (table above).", spread.join(", "));
    let b60 = run_preset("b1-passenger-path-60kmh-4dof", &[])?;
    let wide: Vec<String> = b60
        .summary
        .miss_m
        .iter()
        .enumerate()
        .filter(|(_, m)| **m > 1.0)
        .map(|(k, m)| format!("{} by {m:.1} m", k + 1))
        .collect();
    let _ = writeln!(w, "- **B1 at 60 km/h, 4DOF ({:+.1} %)**: B1's 3DOF model lost cornering power through roll and drove 369.5 m; our 4DOF car (with the roll stiffness we had to choose, 5 deg/g, stated in the vehicle file) misses targets {} and cuts the path short. B1 used another controller.", pct(b60.summary.distance_m, 369.5), wide.join(", "));

    Ok(())
}

/// The report's section: B1 Table 2.
fn b1_table_2(w: &mut String) -> Result<(), String> {
    let _ = writeln!(
        w,
        "\n## B1 Table 2: 1200 kg car, time and path length ({})\n",
        SEED_B1_TABLE_2.at()
    );
    let _ = writeln!(w, "B1's numbers came from an earlier controller (two inputs, Error1 and Beta, no Distance; a minimum rule set; seed 2351, 2432) and a 3DOF model with an unstated tyre. Our 2DOF column uses D1, our \"3DOF\" column is the 4DOF model with D2. Their times are path length / speed, so the comparison tests the path length.\n");
    let _ = writeln!(w, "| speed | thesis 2DOF path (m) | ours 2DOF | diff | thesis 2DOF time (s) | ours | diff | thesis 3DOF path (m) | ours 4DOF | diff | targets hit 2DOF / 4DOF |");
    let _ = writeln!(w, "|---|---|---|---|---|---|---|---|---|---|---|");
    for &(v, t2, p2, _t3, p3) in B1_TABLE_2 {
        let a = run_preset(&format!("b1-passenger-path-{}-2dof", kmh(v)), &[])?;
        let b = run_preset(&format!("b1-passenger-path-{}-4dof", kmh(v)), &[])?;
        let _ = writeln!(
            w,
            "| {v} km/h | {p2} | {:.2} | {:+.1} % | {t2} | {:.2} | {:+.1} % | {p3} | {:.2} | {:+.1} % | {} / {} |",
            a.summary.distance_m,
            pct(a.summary.distance_m, p2),
            a.summary.time_s,
            pct(a.summary.time_s, t2),
            b.summary.distance_m,
            pct(b.summary.distance_m, p3),
            hits(&a),
            hits(&b)
        );
    }

    Ok(())
}

/// The report's section: yaw control.
fn yaw_control(w: &mut String) -> Result<(), String> {
    let _ = writeln!(w, "\n## Yaw control in the slalom (ch. 7): brake level\n");
    let _ = writeln!(w, "The thesis: \"the level of braking force varies from about 1/40 to 1/10 of the maximum braking force applicable to the wheels\" (seed 2116).\n");
    let _ = writeln!(w, "| speed | median front brake pressure with yaw control | as a fraction of 13 MPa | targets hit with / without yaw control |\n|---|---|---|---|");
    for v in [30, 40] {
        let with = run_preset(&format!("yaw-slalom-{v}kmh-with-yaw-control"), &[])?;
        let without = run_preset(&format!("yaw-slalom-{v}kmh-without-yaw-control"), &[])?;
        let (fl, fr) = (
            with.columns.get("brake_fl_mpa").unwrap(),
            with.columns.get("brake_fr_mpa").unwrap(),
        );
        let mut p: Vec<f64> = fl.iter().zip(fr).map(|(a, b)| a.max(*b)).collect();
        p.sort_by(|a, b| a.total_cmp(b));
        let med = p[p.len() / 2];
        let _ = writeln!(
            w,
            "| {v} km/h | {med:.2} MPa | 1/{:.1} | {} / {} |",
            13.0 / med,
            hits(&with),
            hits(&without)
        );
    }
    let _ = writeln!(w, "\nOurs brakes at about 1/6 of the maximum, almost all the time. Cause (measured): the yaw-rate error stays within a few 0.001 rad/s, where D2's YawError sets give ZERO about 0.9 and LOW[+] or LOW[-] about 0.1; the brake outputs' ZERO set is 0.2 MPa wide and SOFT 5.5 MPa wide, so the centroid of their union is dominated by SOFT's area and comes out near 2.1 MPa for any error off ZERO's peak. The side is right (a car yawing more than the reference brakes its outer front wheel). The thesis's lower level would follow from a yaw error that sits exactly in ZERO, or from another defuzzification of the brake outputs; with YawError read in deg/s the braking is three times harder and the car leaves the path. Not tuned away.\n");

    Ok(())
}

/// The report's section: Car-201.
fn car_201(w: &mut String) -> Result<(), String> {
    let _ = writeln!(w, "\n## Car-201 rear load-transfer mechanism (ch. 6.6)\n");
    let n0 = handsim_core::vehicle::rocker_n_phi_m("original").unwrap();
    let na = handsim_core::vehicle::rocker_n_phi_m("a").unwrap();
    let nb = handsim_core::vehicle::rocker_n_phi_m("b").unwrap();
    let fa = (na / n0).powi(2);
    let fb = (nb / n0).powi(2);
    let _ = writeln!(w, "| quantity | thesis | ours | diff |\n|---|---|---|---|");
    let _ = writeln!(
        w,
        "| damping factor rocker A, (0.564/0.3537)^2 (seed 1901) | 2.54 | {fa:.4} | {:+.2} % |",
        pct(fa, 2.54)
    );
    let _ = writeln!(
        w,
        "| damping factor rocker B, (0.716/0.3537)^2 (seed 1936) | 4.096 | {fb:.4} | {:+.2} % |",
        pct(fb, 4.096)
    );
    let _ = writeln!(
        w,
        "| 2250 Ns/m with rocker A as original-design rate (seed 1905) | 5627 | {:.1} | {:+.2} % |",
        2250.0 * fa,
        pct(2250.0 * fa, 5627.0)
    );
    let _ = writeln!(w, "| 2250 Ns/m with rocker B as original-design rate (seed 1960) | 9216.6 | {:.1} | {:+.2} % |", 2250.0 * fb, pct(2250.0 * fb, 9216.6));
    let _ = writeln!(
        w,
        "| aux. damping coefficient original, 2 n_phi^2 (Table 6.1) | 0.2503 | {:.4} | {:+.2} % |",
        2.0 * n0 * n0,
        pct(2.0 * n0 * n0, 0.2503)
    );
    let _ = writeln!(
        w,
        "| aux. damping coefficient rocker B, 2 n_phi^2 (Table 6.3) | 1.0253 | {:.4} | {:+.2} % |",
        2.0 * nb * nb,
        pct(2.0 * nb * nb, 1.0253)
    );
    for &(orig, ra, rb) in TABLE_6_4 {
        let _ = writeln!(
            w,
            "| Table 6.4: {orig} Ns/m as rocker-A rate | {ra} | {:.1} | {:+.2} % |",
            orig / fa,
            pct(orig / fa, ra)
        );
        let _ = writeln!(
            w,
            "| Table 6.4: {orig} Ns/m as rocker-B rate | {rb} | {:.1} | {:+.2} % |",
            orig / fb,
            pct(orig / fb, rb)
        );
    }
    // the factor each printed column divides by, fitted by least squares (orig / rate = k)
    let fit = |col: fn(&(f64, f64, f64)) -> f64| {
        let (num, den) = TABLE_6_4.iter().fold((0.0, 0.0), |(n, d), r| {
            (n + r.0 * col(r), d + col(r) * col(r))
        });
        num / den
    };
    let (ka, kb) = (fit(|r| r.1), fit(|r| r.2));
    let _ = writeln!(w, "\nThe thesis's 5627 Ns/m corresponds to a factor {:.4}, not its own 2.54 (2250 x 2.54 = {:.0}): the two numbers of {} and {} disagree by {:.1} %; ours follows n_phi ({fa:.4}). Table 6.4 ({}) divides by {ka:.3} in its rocker-A column and by {kb:.3} in its rocker-B column (least-squares fits over its five rows), against our {fa:.3} and {fb:.3}.\n", 5627.0 / 2250.0, 2250.0 * 2.54, SEED_ROCKER_A_FACTOR.at(), SEED_ROCKER_A_RATE.at(), pct(2.54, 5627.0 / 2250.0), SEED_TABLE_6_4.at());
    let o0 = run_preset("car-201-constant-steer-43kmh-no-aux", &[])?;
    let o1 = run_preset("car-201-constant-steer-43kmh-aux-10000", &[])?;
    let (x0, y0) = (
        o0.columns.get("x_m").unwrap(),
        o0.columns.get("y_m").unwrap(),
    );
    let (x1, y1) = (
        o1.columns.get("x_m").unwrap(),
        o1.columns.get("y_m").unwrap(),
    );
    let gain = x0
        .iter()
        .zip(y0)
        .zip(x1.iter().zip(y1))
        .map(|((a, b), (c, d))| handsim_core::math::hypot(a - c, b - d))
        .fold(0.0, f64::max);
    let _ = writeln!(w, "| path gain with a 10000 Ns/m auxiliary damper, 3 deg at 43 km/h, 4 s (seed 1856) | up to 0.07 m | {gain:.4} m | {:+.0} % |", pct(gain, 0.07));
    let _ = writeln!(w, "\nThe auxiliary damper acts only while the body rolls (it adds roll damping, not stiffness): in a constant-steer test the roll transient is over within about 0.3 s, and with our roll-damping reading (C_phi enters the load transfer 6.3/6.4 and the roll equation 3.27) the path changes by millimetres. The thesis's 7 cm suggests a larger transient load transfer through the damper than our reading gives; Car-201's unsprung masses and its real roll inertia are not given, and the garbled C5 code (which uses the front damping on the rear lines) may be what produced the thesis's figure. Not tuned away.\n");
    Ok(())
}
