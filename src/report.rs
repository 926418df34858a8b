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

pub const SEED_CH7_30: Cite = Cite {
    first: 2104,
    last: 2104,
    quotes: &["slight improvement in vehicle path by use of the yaw rate control"],
};
pub const SEED_CH7_40: Cite = Cite {
    first: 2130,
    last: 2130,
    quotes: &[
        "significantly stabilised after the 60th meter longitudinal displacement",
        "the decrease in velocity is very small",
    ],
};

pub const SEED_FIG_6_18: Cite = Cite {
    first: 1856,
    last: 1856,
    quotes: &["slight decrease in the front load transfer with a corresponding increase in the rear load transfer", "first 0.1 seconds"],
};

pub const SEED_B1_ACCURACY: Cite = Cite {
    first: 2434,
    last: 2434,
    quotes: &[
        "at low speed the 2DOF vehicle model can traverse the points quite accurately",
        "beyond 50 km/hr",
    ],
};
pub const SEED_4DOF_WORSE: Cite = Cite {
    first: 1577,
    last: 1577,
    quotes: &[
        "the 2 DOF vehicle model simulations give better results than the 4 DOF model simulations",
        "above 50 kph",
    ],
};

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
    &SEED_CH7_30,
    &SEED_CH7_40,
    &SEED_FIG_6_18,
    &SEED_B1_ACCURACY,
    &SEED_4DOF_WORSE,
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
        worst(o)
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
    let _ = writeln!(w, "Defaults that these runs use, each a parameter: Error2 sign -1 (`driver.error2_sign`), absolute fuzzy output, controller sample 0.01 s, target advance one target at a time, when within 0.5 m or when the car crosses the line through it (`driver.target_advance` crossing), Dormand-Prince 5(4) rel 1e-6 / abs 1e-9, the Avon tyre table on the Formula Student cars and Dunlop D8 on the 1200 kg car, D1 for 2DOF and D2 (with its fuzzy speed control) for 4DOF.\n");

    let _ = writeln!(w, "How agreement is judged: the thesis states no accuracy for its tables, so a diff column is a measurement, not a pass or a fail. Agreement is judged by the thesis's own criteria, its statements of what its pilot and models do (\"all the targeted points were hit\", \"better results\", \"very small\"), each checked against the runs in [The thesis's qualitative claims, checked](#the-thesiss-qualitative-claims-checked) and marked reproduced or not. tests/thesis_tables.rs holds today's diffs within limits of ours (5 % for Table 5.2 at 45-55 km/h, 3 % for B1 Table 2, 4 % at its 60 km/h row): regression guards, named so, that say the differences have not grown.\n");
    table_5_2(w)?;
    target_advance(w)?;
    readings(w)?;
    b1_table_2(w)?;
    yaw_control(w)?;
    car_201(w)?;
    qualitative(w)?;
    Ok(md)
}

/// The largest miss of a run, m.
fn worst(o: &RunOutput) -> f64 {
    o.summary.miss_m.iter().cloned().fold(0.0, f64::max)
}

/// The report's section: the thesis's qualitative claims, each checked against the runs.
fn qualitative(w: &mut String) -> Result<(), String> {
    let _ = writeln!(w, "\n## The thesis's qualitative claims, checked\n");
    // ch. 5: every target hit up to 45 km/h; the highest speed at which each model hits all
    let mut upto = Vec::new();
    for m in ["2dof", "4dof"] {
        let mut top = None;
        let mut first_miss = String::new();
        for v in [10.0, 20.0, 30.0, 40.0, 45.0] {
            let o = run_preset(&format!("fs-table-5-1-{}-{m}", kmh(v)), &[])?;
            if o.summary.targets_reached == o.summary.targets_total {
                top = Some(v);
            } else {
                first_miss = format!(" ({v} km/h: {})", hits(&o));
                break;
            }
        }
        upto.push((m, top, first_miss));
    }
    let (yes, no): (Vec<_>, Vec<_>) = upto.iter().partition(|(_, t, _)| *t == Some(45.0));
    let names = |v: &[&(&str, Option<f64>, String)]| {
        v.iter()
            .map(|(m, _, _)| m.to_uppercase())
            .collect::<Vec<_>>()
            .join(" and ")
    };
    let verdict = match (yes.is_empty(), no.is_empty()) {
        (_, true) => "reproduced".to_string(),
        (true, _) => "not reproduced".to_string(),
        _ => format!(
            "reproduced on the {} car, not on the {}",
            names(&yes),
            names(&no)
        ),
    };
    let said = upto
        .iter()
        .map(|(m, t, miss)| {
            format!(
                "{}: every target within 1 m {}{miss}",
                m.to_uppercase(),
                t.map_or("at none of these speeds".into(), |v| format!(
                    "up to {v} km/h"
                ))
            )
        })
        .collect::<Vec<_>>()
        .join("; ");
    let _ = writeln!(w, "- **\"All the targeted points were hit almost without any error\" up to 45 km/h** ({}): {}. {said}.", SEED_ALL_POINTS_45.at(), verdict);
    // B1: the 2DOF car accurate at low speed, not beyond 50 km/h
    let b1: Vec<(f64, RunOutput)> = B1_TABLE_2
        .iter()
        .map(|r| run_preset(&format!("b1-passenger-path-{}-2dof", kmh(r.0)), &[]).map(|o| (r.0, o)))
        .collect::<Result<_, _>>()?;
    let accurate_to = b1
        .iter()
        .take_while(|(_, o)| worst(o) <= 1.0)
        .last()
        .map(|(v, _)| *v);
    let list = b1
        .iter()
        .map(|(v, o)| format!("{v} km/h {:.2} m", worst(o)))
        .collect::<Vec<_>>()
        .join(", ");
    let ok = accurate_to.is_some_and(|v| v >= 50.0)
        && b1.iter().any(|(v, o)| *v > 50.0 && worst(o) > 1.0);
    let _ = writeln!(w, "- **B1: \"at low speed the 2DOF vehicle model can traverse the points quite accurately, but as the speed increases beyond 50 km/hr\" it cannot** ({}): {}. Our 2DOF car's worst miss: {list}; every target within 1 m {}.", SEED_B1_ACCURACY.at(), if ok { "reproduced" } else { "not reproduced" }, accurate_to.map_or("at none of these speeds".into(), |v| format!("up to {v} km/h")));
    // ch. 5: the 4DOF model worse than the 2DOF above 50 km/h
    let mut rows = Vec::new();
    let mut worse = true;
    for v in [55.0, 60.0] {
        let a = run_preset(&format!("fs-table-5-1-{}-2dof", kmh(v)), &[])?;
        let b = run_preset(&format!("fs-table-5-1-{}-4dof", kmh(v)), &[])?;
        worse &= b.summary.targets_reached < a.summary.targets_reached
            || (b.summary.targets_reached == a.summary.targets_reached && worst(&b) > worst(&a));
        rows.push(format!("{v} km/h: 2DOF {}, 4DOF {}", hits(&a), hits(&b)));
    }
    let _ = writeln!(w, "- **\"Above 50 kph\" the 2DOF simulations give better results than the 4DOF ones** ({}): {}. {}.", SEED_4DOF_WORSE.at(), if worse { "reproduced" } else { "not reproduced at every speed" }, rows.join("; "));
    // ch. 7: the speed drop of the controlled car very small
    let with = run_preset("yaw-slalom-40kmh-with-yaw-control", &[])?;
    let without = run_preset("yaw-slalom-40kmh-without-yaw-control", &[])?;
    let (u1, u0) = (
        with.columns.get("speed_kmh").unwrap(),
        without.columns.get("speed_kmh").unwrap(),
    );
    let drop = u0.iter().zip(u1).map(|(a, b)| a - b).fold(0.0, f64::max);
    let ok = drop < 0.05 * 40.0;
    let _ = writeln!(w, "- **With yaw control at 40 km/h \"the decrease in velocity is very small\"** ({}): {}: the controlled car is at most {drop:.2} km/h slower than the uncontrolled one at the same time ({:.1} % of 40 km/h).", SEED_CH7_40.at(), if ok { "reproduced" } else { "not reproduced" }, drop / 40.0 * 100.0);
    Ok(())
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

/// Every reading on the evidence the target-advance default was decided by: the mean |distance
/// difference| over Table 5.2 and B1 Table 2 (both models, 18 rows) and the targets hit over
/// them. (Tyre readings are the Formula Student car's: B1's rows keep B1's tyre.)
fn evidence_table(w: &mut String, readings: &[(&str, &[&str])]) -> Result<(), String> {
    let _ = writeln!(w, "\nThe same readings on the evidence that decides `driver.target_advance` (above): every row of Table 5.2 and B1 Table 2 in both models, each preset with the reading's keys (B1's rows keep B1's tyre).\n");
    let _ = writeln!(
        w,
        "| reading | mean \\|distance diff\\|, Table 5.2 / B1 / both | targets hit |\n|---|---|---|"
    );
    let mut rows: Vec<(&str, f64, usize)> = Vec::new();
    for &(label, sets) in readings {
        let all: Vec<String> = sets.iter().map(|k| k.to_string()).collect();
        let no_tyre: Vec<String> = all
            .iter()
            .filter(|k| !k.starts_with("vehicle.tyre."))
            .cloned()
            .collect();
        let (mut t52, mut b1, mut hit, mut total) = (0.0f64, 0.0f64, 0usize, 0usize);
        for &(v, d2, _, d4, _) in TABLE_5_2 {
            for (m, d) in [("2dof", d2), ("4dof", d4)] {
                let o = run_preset(&format!("fs-table-5-1-{}-{m}", kmh(v)), &all)?;
                t52 += pct(o.summary.distance_m, d).abs() / (2 * TABLE_5_2.len()) as f64;
                hit += o.summary.targets_reached;
                total += o.summary.targets_total;
            }
        }
        for &(v, _, p2, _, p3) in B1_TABLE_2 {
            for (m, d) in [("2dof", p2), ("4dof", p3)] {
                let o = run_preset(&format!("b1-passenger-path-{}-{m}", kmh(v)), &no_tyre)?;
                b1 += pct(o.summary.distance_m, d).abs() / (2 * B1_TABLE_2.len()) as f64;
                hit += o.summary.targets_reached;
                total += o.summary.targets_total;
            }
        }
        let (n52, nb1) = ((2 * TABLE_5_2.len()) as f64, (2 * B1_TABLE_2.len()) as f64);
        let both = (t52 * n52 + b1 * nb1) / (n52 + nb1);
        let _ = writeln!(
            w,
            "| {label} | {t52:.1} % / {b1:.1} % / {both:.1} % | {hit} of {total} |"
        );
        rows.push((label, both, hit));
    }
    // the rule every default is held to: more targets hit over the 18 rows, then closer to the
    // tables by at least the table's resolution (0.1 percentage point); nearer than that is a
    // tie, which the reasons below decide
    let (d_label, d_both, d_hit) = rows[0];
    let better: Vec<String> = rows
        .iter()
        .skip(1)
        .filter(|r| r.2 > d_hit || (r.2 == d_hit && r.1 <= d_both - 0.1))
        .map(|r| format!("{} ({:.1} %, {} targets)", r.0, r.1, r.2))
        .collect();
    let ties: Vec<&str> = rows
        .iter()
        .skip(1)
        .filter(|r| r.2 == d_hit && (r.1 - d_both).abs() < 0.1)
        .map(|r| r.0)
        .collect();
    let _ = writeln!(w, "\nThe rule for every default: more targets hit over these rows, then a mean |diff| lower by at least 0.1 percentage point (the table's resolution); nearer than that is a tie.");
    if better.is_empty() {
        let _ = writeln!(w, "No reading hits more targets than the default ({d_hit}), or as many while closer than its {d_both:.1} %: every default stands on this evidence. Tied with it: {}; the reasons below decide those.", ties.join(", "));
    } else {
        let _ = writeln!(
            w,
            "Better than the default ({d_label}: {d_both:.1} %, {d_hit} targets) by that rule: {}.",
            better.join("; ")
        );
    }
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
            "incremental output (10/s)",
            &["driver.output=incremental", "driver.incremental_rate_per_s=10"],
        ),
        (
            "incremental output (50/s)",
            &["driver.output=incremental", "driver.incremental_rate_per_s=50"],
        ),
        (
            "incremental output (100/s)",
            &["driver.output=incremental", "driver.incremental_rate_per_s=100"],
        ),
        (
            "incremental output (200/s)",
            &["driver.output=incremental", "driver.incremental_rate_per_s=200"],
        ),
        (
            "incremental output (500/s)",
            &["driver.output=incremental", "driver.incremental_rate_per_s=500"],
        ),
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
    evidence_table(w, readings)?;
    let unwrapped = scores
        .iter()
        .find(|s| s.label == "Error2 not wrapped")
        .ok_or("no unwrapped reading")?;
    let wrap_words = if unwrapped.mean_diff == default.mean_diff
        && unwrapped.worst_miss_m == default.worst_miss_m
    {
        ", and on these paths the unwrapped reading drives the same distances with the same misses (table above)"
            .to_string()
    } else {
        format!(
            "; unwrapped, the mean |diff| at 45 and 50 km/h is {:.1} % against {:.1} %",
            unwrapped.mean_diff, default.mean_diff
        )
    };
    let _ = writeln!(w, "\nThe defaults stay: the middle of the output range when no rule fires is what MATLAB's evalfis (and so the thesis's Fuzzy Logic Controller block) outputs, \"hold\" is not; a reach radius of 2 m shortens the path by counting a target reached 2 m before the car gets there (it is then missed by up to 2 m, over our 1 m hit threshold); the 10 ms controller sample equals the output step, and the thesis's \"at every time step\" (seed 1447) is approached by 5 ms, which drives the same line (table above); Error2 wrapped to (-180, 180] is the difference of two headings as an angle{}.", wrap_words);

    let _ = writeln!(
        w,
        "\n### Differences from the tables, and their causes (investigated, not tuned away)\n"
    );
    let d1_45 = run_preset(
        "fs-table-5-1-45kmh-4dof",
        &[
            "driver.fis=path-2dof".into(),
            "driver.speed_control=false".into(),
        ],
    )?;
    let d1_pi = run_preset(
        "fs-table-5-1-45kmh-4dof",
        &[
            "driver.fis=path-2dof".into(),
            "driver.speed_controller=pi".into(),
        ],
    )?;
    let d2_45 = run_preset("fs-table-5-1-45kmh-4dof", &[])?;
    let slowest = |o: &RunOutput| {
        o.columns.get("speed_kmh").map_or(f64::NAN, |c| {
            c.iter().cloned().fold(f64::INFINITY, f64::min)
        })
    };
    // Error1's zero half-width and Low+ peak of a system, deg
    let error1_sets = |name: &str| -> Result<(f64, f64), String> {
        let text = presets::get("fis", name).ok_or(format!("no preset {name}"))?;
        let f = handsim_core::fuzzy::Fis::parse(text).map_err(|p| format!("{p:?}"))?;
        let e1 = f
            .inputs
            .iter()
            .find(|v| v.name == "Error1")
            .ok_or("no Error1")?;
        let param = |term: &str, i: usize| {
            e1.terms
                .iter()
                .find(|t| t.name == term)
                .map(|t| t.mf.to_matlab().1[i])
                .ok_or(format!("{name} has no Error1 term {term}"))
        };
        Ok((param("zero", 2)?, param("Low+", 1)?))
    };
    let ((d2_zero, d2_low), (d1_zero, d1_low)) =
        (error1_sets("yaw-control")?, error1_sets("path-2dof")?);
    let _ = writeln!(w, "- **4DOF at 45 km/h ({:+.1} % with D2)**: the 4DOF runs use D2 (the thesis's 4DOF system), whose Error1 sets are narrower than D1's (zero ±{d2_zero} deg against ±{d1_zero}, Low+ peaking at {d2_low} deg against {d1_low}): it steers harder at each target and drives a longer line ({}). The same 4DOF car driven by D1, like for like with its speed held by the PI speed controller (`driver.speed_controller=pi`: D1 has no speed rules; the speed stays above {:.1} km/h), covers {:.2} m ({:+.1} %, {}), like our 2DOF runs; with speed control off it slows to {:.1} km/h and covers {:.2} m ({:+.1} %). The thesis's 4DOF distance equals its 2DOF one at 45 km/h, which fits D1 rather than D2 there.", pct(d2_45.summary.distance_m, TABLE_5_2[0].3), hits(&d2_45), slowest(&d1_pi), d1_pi.summary.distance_m, pct(d1_pi.summary.distance_m, TABLE_5_2[0].3), hits(&d1_pi), slowest(&d1_45), d1_45.summary.distance_m, pct(d1_45.summary.distance_m, TABLE_5_2[0].3));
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

/// The distance of `p` to the polyline `path`, m.
fn to_polyline_m(p: [f64; 2], path: &[[f64; 2]]) -> f64 {
    path.windows(2)
        .map(|s| handsim_core::driver::targets::point_segment_distance_sq(p, s[0], s[1]))
        .fold(f64::INFINITY, f64::min)
        .sqrt()
}

/// What chapter 7's figures show, measured on one run: the RMS and largest distance from the
/// targets' polyline beyond x = 60 m, the RMS yaw-rate error to the reference (with yaw
/// control), and the median front brake pressure as a fraction of the maximum.
struct SlalomFigures {
    dev_rms_m: f64,
    dev_max_m: f64,
    yaw_err_rms_degps: Option<f64>,
    brake_fraction: f64,
}

fn slalom_figures(o: &RunOutput, sc: &Scenario) -> SlalomFigures {
    let c = |n: &str| o.columns.get(n).unwrap_or(&[]);
    let (x, y) = (c("x_m"), c("y_m"));
    let d: Vec<f64> = x
        .iter()
        .zip(y)
        .filter(|(x, _)| **x > 60.0)
        .map(|(x, y)| to_polyline_m([*x, *y], &sc.path_m))
        .collect();
    let rms = |v: &[f64]| (v.iter().map(|e| e * e).sum::<f64>() / v.len().max(1) as f64).sqrt();
    let (r, r_ref) = (c("yaw_rate_degps"), c("yaw_rate_ref_degps"));
    let yaw_err = (!r_ref.is_empty()).then(|| {
        let e: Vec<f64> = r.iter().zip(r_ref).map(|(a, b)| a - b).collect();
        rms(&e)
    });
    let mut p: Vec<f64> = c("brake_fl_mpa")
        .iter()
        .zip(c("brake_fr_mpa"))
        .map(|(a, b)| a.max(*b))
        .collect();
    p.sort_by(f64::total_cmp);
    SlalomFigures {
        dev_rms_m: rms(&d),
        dev_max_m: d.iter().cloned().fold(0.0, f64::max),
        yaw_err_rms_degps: yaw_err,
        brake_fraction: p.get(p.len() / 2).copied().unwrap_or(0.0)
            / (sc.vehicle.max_brake_pressure_pa * 1e-6),
    }
}

/// The report's section: chapter 7's yaw control in the slalom, under each candidate reading.
fn yaw_control(w: &mut String) -> Result<(), String> {
    let _ = writeln!(w, "\n## Yaw control in the slalom (ch. 7)\n");
    let _ = writeln!(w, "The thesis: at 30 km/h \"a slight improvement in vehicle path by use of the yaw rate control\" ({}); at 40 km/h \"the vehicle is significantly stabilised after the 60th meter longitudinal displacement\" ({}); \"the level of braking force varies from about 1/40 to 1/10 of the maximum braking force applicable to the wheels\" ({}).\n", SEED_CH7_30.at(), SEED_CH7_40.at(), SEED_BRAKE_LEVEL.at());
    let _ = writeln!(w, "Each row drives the slalom preset with and without yaw control under one reading. Deviation: the distance from the polyline through the targets beyond x = 60 m (RMS / largest). Yaw error: the RMS of the yaw rate minus the reference car's, with control. Brake: the median of the larger front pressure over the run, as a fraction of the maximum.\n");
    let _ = writeln!(w, "| reading | speed | deviation without (m) | deviation with (m) | change of the RMS | yaw error with control (deg/s) | brake, fraction of max | targets hit without / with |\n|---|---|---|---|---|---|---|---|");
    let d2 = presets::get("fis", "yaw-control").ok_or("no preset yaw-control")?;
    let d2_with = |method: &str| {
        let text = d2.replace(
            "DefuzzMethod='centroid'",
            &format!("DefuzzMethod='{method}'"),
        );
        format!("driver.fis={}", serde_json::Value::from(text))
    };
    // the slalom car's brake gain, N m per MPa
    let gain = {
        let text = presets::get("scenarios", "yaw-slalom-30kmh-with-yaw-control")
            .ok_or("no slalom preset")?;
        Scenario::from_json(text, &[])
            .map_err(|e| e.0)?
            .vehicle
            .brake_gain_nm_per_pa
            * 1e6
    };
    let readings: Vec<(&str, Vec<String>)> = vec![
        (
            "default (YawError in rad/s, D2 by centroid, 10 ms controller)",
            vec![],
        ),
        (
            "YawError in deg/s",
            vec!["driver.yaw_error_unit=deg_per_s".into()],
        ),
        (
            "controller every 5 ms",
            vec![
                "driver.sample_time_s=0.005".into(),
                "output_dt_s=0.005".into(),
            ],
        ),
        ("D2 by mean of maximum (every output)", vec![d2_with("mom")]),
        ("D2 by bisector (every output)", vec![d2_with("bisector")]),
        (
            "SpeedError in km/h",
            vec!["driver.speed_error_unit=km_per_h".into()],
        ),
        (
            "SpeedError as a fraction of the speed",
            vec!["driver.speed_error_unit=fraction".into()],
        ),
        (
            "reference: the car's own 2DOF (not neutral steer)",
            vec!["driver.yaw_reference=as_given".into()],
        ),
        (
            "YawError fed the error's rate",
            vec!["driver.yaw_error_input=rate".into()],
        ),
        (
            "brakes on the front wheels only",
            vec!["driver.yaw_brake_wheels=front".into()],
        ),
        (
            "brake gain a quarter",
            vec![format!("vehicle.brake_gain_nm_per_mpa={}", gain / 4.0)],
        ),
        (
            "brake gain four times",
            vec![format!("vehicle.brake_gain_nm_per_mpa={}", gain * 4.0)],
        ),
    ];
    // per reading: the changes of the deviation RMS at 30 and 40 km/h, and whether the
    // controlled car still hit every target the uncontrolled one hit
    let mut verdicts = Vec::new();
    let mut default_40 = None;
    for (name, sets) in &readings {
        let mut change = Vec::new();
        let mut kept = true;
        for v in [30, 40] {
            let run_one = |with: bool| -> Result<(RunOutput, Scenario), String> {
                let preset = format!(
                    "yaw-slalom-{v}kmh-{}-yaw-control",
                    if with { "with" } else { "without" }
                );
                let text =
                    presets::get("scenarios", &preset).ok_or(format!("no preset {preset}"))?;
                let sc = Scenario::from_json(text, sets).map_err(|e| e.0)?;
                Ok((run(&sc, &clock_none), sc))
            };
            let ((a, sa), (b, sb)) = (run_one(false)?, run_one(true)?);
            let (fa, fb) = (slalom_figures(&a, &sa), slalom_figures(&b, &sb));
            let ch = pct(fb.dev_rms_m, fa.dev_rms_m);
            change.push(ch);
            kept &= b.summary.targets_reached >= a.summary.targets_reached;
            let _ = writeln!(
                w,
                "| {name} | {v} km/h | {:.3} / {:.3} | {:.3} / {:.3} | {ch:+.0} % | {} | {} | {} / {} |",
                fa.dev_rms_m,
                fa.dev_max_m,
                fb.dev_rms_m,
                fb.dev_max_m,
                fb.yaw_err_rms_degps.map_or("-".into(), |e| format!("{e:.2}")),
                if fb.brake_fraction > 0.0 { format!("1/{:.0}", 1.0 / fb.brake_fraction) } else { "0".into() },
                hits(&a),
                hits(&b)
            );
            if sets.is_empty() && v == 40 {
                default_40 = Some((fa, fb, sb));
            }
        }
        verdicts.push((name, change[0], change[1], kept));
    }
    // the claims as the runs decide them: an improvement at 30 km/h and a clear one at 40 km/h
    // (the deviation beyond 60 m at least a fifth lower), every target still hit
    let reproducing: Vec<String> = verdicts
        .iter()
        .filter(|(_, c30, c40, kept)| *kept && *c30 < 0.0 && *c40 <= -20.0)
        .map(|(n, ..)| n.to_string())
        .collect();
    let lost: Vec<String> = verdicts
        .iter()
        .filter(|v| !v.3)
        .map(|v| v.0.to_string())
        .collect();
    let best = verdicts
        .iter()
        .filter(|v| v.3)
        .min_by(|a, b| a.2.total_cmp(&b.2))
        .expect("the default keeps its targets");
    let (fa, fb, sb) = default_40.expect("the default reading ran");
    if reproducing.is_empty() {
        let _ = writeln!(w, "\n**Verdict: not reproduced.** No reading tried makes the path beyond 60 m at 40 km/h at least a fifth closer to the targets with yaw control, while improving it at 30 km/h and keeping every target; among those that keep them the largest reduction at 40 km/h is {:+.0} % ({}){}. The controller acts (the yaw error and the brake pressure above), but in the default reading it moves the path beyond 60 m by {:.1} cm RMS on a slalom whose targets the uncontrolled car already hits.", best.2, best.0, if lost.is_empty() { String::new() } else { format!("; {} {} targets with control", lost.join(", "), if lost.len() == 1 { "loses" } else { "lose" }) }, 100.0 * (fb.dev_rms_m - fa.dev_rms_m).abs());
    } else {
        let _ = writeln!(
            w,
            "\n**Verdict: reproduced under** {}.",
            reproducing.join("; ")
        );
    }
    // why the brakes sit where they do: D2's sets at the measured yaw error
    let f = handsim_core::fuzzy::Fis::parse(d2).map_err(|p| format!("{p:?}"))?;
    let term = |var: &handsim_core::fuzzy::fis::Variable, name: &str| {
        var.terms
            .iter()
            .find(|t| t.name == name)
            .map(|t| t.mf.clone())
    };
    let width = |mf: &handsim_core::fuzzy::terms::MembershipFn| {
        let p = mf.to_matlab().1;
        p.iter().cloned().fold(f64::MIN, f64::max) - p.iter().cloned().fold(f64::MAX, f64::min)
    };
    let yaw_in = f
        .inputs
        .iter()
        .find(|v| v.name == "YawError")
        .ok_or("D2 has no YawError")?;
    let brake = f
        .outputs
        .iter()
        .find(|v| v.name == "Pbif")
        .ok_or("D2 has no Pbif")?;
    let (Some(z), Some(l), Some(bz), Some(bs)) = (
        term(yaw_in, "ZERO"),
        term(yaw_in, "LOW[+]"),
        term(brake, "ZERO"),
        term(brake, "SOFT"),
    ) else {
        return Err("D2's YawError or Pbif sets are not where the report reads them".into());
    };
    let e = fb.yaw_err_rms_degps.unwrap_or(0.0).to_radians();
    let _ = writeln!(w, "\nThe default reading brakes at 1/{:.0} of the maximum ({:.1} MPa median at 40 km/h), far above the thesis's 1/40 to 1/10. Cause (measured): the yaw-rate error is {e:.4} rad/s RMS, where D2's YawError sets give ZERO {:.2} and LOW[+] {:.2}; the brake outputs' ZERO set is {:.1} MPa wide and SOFT {:.1} MPa wide, so the centroid of their union is dominated by SOFT's area for any error off ZERO's peak. The side is right (a car yawing more than the reference brakes its outer front wheel). Not tuned away.\n", 1.0 / fb.brake_fraction, fb.brake_fraction * sb.vehicle.max_brake_pressure_pa * 1e-6, z.eval(e), l.eval(e), width(&bz), width(&bs));
    Ok(())
}

/// Chapter 6's path runs: the twelve Car-201 path presets (rockers original, A and B at 40 and
/// 48 km/h, without and with the 2250 Ns/m auxiliary damper), and the claims about them.
fn car_201_paths(w: &mut String) -> Result<(), String> {
    let _ = writeln!(w, "\n### Car-201 on the path (ch. 6.6.1)\n");
    let _ = writeln!(w, "The thesis: rocker A at 40 km/h gives \"an improved, quicker turn\" ({}); rocker B at 48 km/h raises the yaw rate in the first 15 s and completes the path \"quicker and with a shorter path\" ({}). Mean |yaw rate| over the first 15 s; end: why the run ended.\n", SEED_ROCKER_A_RATE.at(), SEED_ROCKER_B_RATE.at());
    let _ = writeln!(w, "| rocker | speed | aux. damper (Ns/m) | distance (m) | time (s) | peak yaw rate (deg/s) | mean yaw rate, first 15 s (deg/s) | targets hit | end |\n|---|---|---|---|---|---|---|---|---|");
    let mut by = std::collections::BTreeMap::new();
    for (rocker, prefix) in [
        ("original", "car-201"),
        ("A", "car-201-rocker-a"),
        ("B", "car-201-rocker-b"),
    ] {
        for v in [40, 48] {
            for aux in [0, 2250] {
                let o = run_preset(&format!("{prefix}-path-{v}kmh-aux-{aux}"), &[])?;
                let (t, r) = (
                    o.columns.get("t_s").unwrap(),
                    o.columns.get("yaw_rate_degps").unwrap(),
                );
                let first: Vec<f64> = t
                    .iter()
                    .zip(r)
                    .filter(|(t, _)| **t <= 15.0)
                    .map(|(_, r)| r.abs())
                    .collect();
                let mean15 = first.iter().sum::<f64>() / first.len().max(1) as f64;
                let _ = writeln!(
                    w,
                    "| {rocker} | {v} km/h | {aux} | {:.2} | {:.2} | {:.1} | {mean15:.2} | {} | {} |",
                    o.summary.distance_m,
                    o.summary.time_s,
                    o.summary.max_yaw_rate_degps,
                    hits(&o),
                    o.summary.end_reason.replace('_', " ")
                );
                by.insert((rocker, v, aux), (o.summary.clone(), mean15));
            }
        }
    }
    let verdict = |rocker: &'static str, v: u32| {
        let (a, _) = &by[&(rocker, v, 0)];
        let (b, _) = &by[&(rocker, v, 2250)];
        let quicker =
            b.completed && a.completed && b.time_s < a.time_s && b.distance_m < a.distance_m;
        (a.clone(), b.clone(), quicker)
    };
    let (a, b, ok) = verdict("A", 40);
    let _ = writeln!(w, "\n- **Rocker A at 40 km/h, \"improved, quicker turn\"**: {}: {:.2} m in {:.2} s without the damper, {:.2} m in {:.2} s with it ({:+.2} m).", if ok { "reproduced" } else { "not reproduced" }, a.distance_m, a.time_s, b.distance_m, b.time_s, b.distance_m - a.distance_m);
    let (a, b, ok) = verdict("B", 48);
    let (m0, m1) = (by[&("B", 48, 0)].1, by[&("B", 48, 2250)].1);
    let first_miss = |s: &handsim_core::results::Summary| {
        s.miss_m
            .iter()
            .position(|m| *m > 5.0)
            .map_or("none".into(), |k| {
                format!("target {} by {:.0} m", k + 1, s.miss_m[k])
            })
    };
    let ends = if a.completed && b.completed {
        format!("both runs complete the path: {:.2} m in {:.2} s without the damper, {:.2} m in {:.2} s with it ({:+.2} m, {:+.2} s)", a.distance_m, a.time_s, b.distance_m, b.time_s, b.distance_m - a.distance_m, b.time_s - a.time_s)
    } else {
        format!("without the damper the run ends \"{}\" after {:.1} s (first target missed by more than 5 m: {}), with it \"{}\" after {:.1} s ({})", a.end_reason.replace('_', " "), a.time_s, first_miss(&a), b.end_reason.replace('_', " "), b.time_s, first_miss(&b))
    };
    let _ = writeln!(w, "- **Rocker B at 48 km/h, \"yaw rate raised for 15 s, the path completed quicker and shorter\"**: {}. The mean yaw rate of the first 15 s goes from {m0:.2} to {m1:.2} deg/s ({:+.2} %); {ends}.", if ok && m1 > m0 { "reproduced" } else { "not reproduced" }, pct(m1, m0));
    Ok(())
}

/// Fig 6.18: the lateral load transfer at each axle in the first 0.1 s of the constant-steer
/// test, without and with the 10000 Ns/m auxiliary damper.
fn car_201_load_transfer(w: &mut String) -> Result<(), String> {
    let lt = |o: &RunOutput, front: bool| -> f64 {
        let (l, r) = if front {
            ("fz_fl_n", "fz_fr_n")
        } else {
            ("fz_rl_n", "fz_rr_n")
        };
        let t = o.columns.get("t_s").unwrap();
        let (l, r) = (o.columns.get(l).unwrap(), o.columns.get(r).unwrap());
        // the mean of |Fz_right - Fz_left| / 2 over the first 0.1 s
        let v: Vec<f64> = t
            .iter()
            .zip(l.iter().zip(r))
            .filter(|(t, _)| **t <= 0.1)
            .map(|(_, (a, b))| 0.5 * (b - a).abs())
            .collect();
        v.iter().sum::<f64>() / v.len().max(1) as f64
    };
    let o0 = run_preset("car-201-constant-steer-43kmh-no-aux", &[])?;
    let o1 = run_preset("car-201-constant-steer-43kmh-aux-10000", &[])?;
    let (f0, f1, r0, r1) = (lt(&o0, true), lt(&o1, true), lt(&o0, false), lt(&o1, false));
    let _ = writeln!(
        w,
        "\n### Fig 6.18: lateral load transfer in the first 0.1 s\n"
    );
    let _ = writeln!(w, "The thesis: \"a slight decrease in the front load transfer with a corresponding increase in the rear load transfer ... during the first 0.1 seconds\" ({}), 3 deg at 43 km/h with the 10000 Ns/m auxiliary damper. Ours, the mean of |Fz right - Fz left| / 2 over the first 0.1 s:\n", SEED_FIG_6_18.at());
    let _ = writeln!(w, "| axle | without (N) | with (N) | change |\n|---|---|---|---|\n| front | {f0:.2} | {f1:.2} | {:+.2} % |\n| rear | {r0:.2} | {r1:.2} | {:+.2} % |", pct(f1, f0), pct(r1, r0));
    let ok = f1 < f0 && r1 > r0;
    let _ = writeln!(
        w,
        "\n**{}**: the damper {} the front transfer and {} the rear.",
        if ok { "Reproduced" } else { "Not reproduced" },
        if f1 < f0 { "lowers" } else { "raises" },
        if r1 > r0 { "raises" } else { "lowers" }
    );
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
    // when the roll with the damper settles: within 2 % of its final value from then on
    let (t1, roll1) = (
        o1.columns.get("t_s").ok_or("no t_s")?,
        o1.columns.get("roll_deg").ok_or("no roll_deg")?,
    );
    let end = *roll1.last().ok_or("an empty run")?;
    let settled = roll1
        .iter()
        .rposition(|r| (r - end).abs() > 0.02 * end.abs())
        .map_or(0.0, |i| t1[(i + 1).min(t1.len() - 1)]);
    let _ = write!(w, "\nThe auxiliary damper acts only while the body rolls (it adds roll damping, not stiffness): in this constant-steer test the roll is within 2 % of its final value from {settled:.2} s on, and with our roll-damping reading (C_phi enters the load transfer 6.3/6.4 and the roll equation 3.27) the path changes by {:.1} mm at most.", gain * 1000.0);
    let _ = writeln!(w, " The thesis's 7 cm suggests a larger transient load transfer through the damper than our reading gives; Car-201's unsprung masses and its real roll inertia are not given, and the garbled C5 code (which uses the front damping on the rear lines) may be what produced the thesis's figure. Not tuned away.\n");
    car_201_paths(w)?;
    car_201_load_transfer(w)?;
    Ok(())
}
