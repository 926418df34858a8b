//! The reproduction of the thesis's tables. The tests named `regression_guard_*` hold today's
//! differences from the tables (their numbers typed in src/report.rs from the seed, with line
//! numbers; not our output) within limits of ours: a pass says the differences in
//! docs/reproduction.md have not grown, not that ours agree with the thesis, which states no
//! accuracy. The others check the thesis's own statements (every target hit up to 40 km/h on
//! both models, misses and paths growing above 45 km/h), and that docs/reproduction.md, which
//! judges agreement by those statements, is what the runs give.
// the report's code and the thesis's numbers it types, compiled into this test
#[path = "../src/report.rs"]
#[allow(dead_code)]
mod report;
use report::{kmh, pct, run_preset, B1_TABLE_2, TABLE_5_2};

#[test]
fn formula_student_all_targets_within_1m_up_to_40kmh() {
    for v in [10.0, 20.0, 30.0, 40.0] {
        for m in ["2dof", "4dof"] {
            let o = run_preset(&format!("fs-table-5-1-{}-{m}", kmh(v)), &[]).unwrap();
            assert_eq!(
                o.summary.targets_reached, 7,
                "{v} km/h {m}: misses {:?}",
                o.summary.miss_m
            );
            assert!(o.summary.completed && !o.summary.lost_control);
        }
    }
}

#[test]
fn regression_guard_table_5_2_two_dof_within_5_percent_45_to_55() {
    for &(v, d2, t2, _, _) in TABLE_5_2.iter().filter(|r| r.0 <= 55.0) {
        let o = run_preset(&format!("fs-table-5-1-{}-2dof", kmh(v)), &[]).unwrap();
        assert!(
            pct(o.summary.distance_m, d2).abs() < 5.0,
            "{v}: {} vs {d2}",
            o.summary.distance_m
        );
        assert!(
            pct(o.summary.time_s, t2).abs() < 5.0,
            "{v}: {} vs {t2}",
            o.summary.time_s
        );
    }
}

#[test]
fn regression_guard_table_5_2_four_dof_within_5_percent_45_to_55() {
    for &(v, _, _, d4, _) in TABLE_5_2.iter().filter(|r| r.0 <= 55.0) {
        let o = run_preset(&format!("fs-table-5-1-{}-4dof", kmh(v)), &[]).unwrap();
        assert!(
            pct(o.summary.distance_m, d4).abs() < 5.0,
            "{v}: {} vs {d4}",
            o.summary.distance_m
        );
    }
}

#[test]
fn misses_and_path_grow_above_45kmh() {
    let worst = |v: f64, m: &str| {
        let o = run_preset(&format!("fs-table-5-1-{}-{m}", kmh(v)), &[]).unwrap();
        (
            o.summary.miss_m.iter().cloned().fold(0.0, f64::max),
            o.summary.distance_m,
        )
    };
    for m in ["2dof", "4dof"] {
        let (m45, d45) = worst(45.0, m);
        let (m55, d55) = worst(55.0, m);
        assert!(
            m55 > m45 && d55 > d45,
            "{m}: 45 km/h miss {m45} path {d45}; 55 km/h miss {m55} path {d55}"
        );
    }
}

#[test]
fn regression_guard_b1_table_2_path_lengths_2dof() {
    // goal 3 %: met at 10, 20, 50 km/h. 60 km/h misses it under both target-advance rules
    // (-3.2 % behind, -3.6 % crossing; docs/reproduction.md), so there the limit is only a
    // regression guard, not evidence of agreement
    for &(v, _, p2, _, _) in B1_TABLE_2 {
        let o = run_preset(&format!("b1-passenger-path-{}-2dof", kmh(v)), &[]).unwrap();
        let lim = if v < 55.0 { 3.0 } else { 4.0 };
        assert!(
            pct(o.summary.distance_m, p2).abs() < lim,
            "{v}: {} vs {p2}",
            o.summary.distance_m
        );
    }
}

#[test]
fn target_geometry_on_a_straight_line_of_targets() {
    // targets on the x axis: the pilot hits them all and stays near the line. It does not
    // drive perfectly straight: within 12 m of a target D1 has no rule for Error2 'zero' (its
    // zero-error rules need Distance 'not all', > 12 m), so the output snaps between regimes
    // and the car weaves by centimetres (the 1e-16 asymmetry of the 101-point centroid starts it)
    let o = handsim_core::run_json(
        r#"{"model":"2dof","speed_kmh":40,"duration_s":30,"vehicle":"fs-table-5-1","manoeuvre":{"kind":"path","points_m":[[0,0],[20,0],[40,0],[60,0],[80,0]]}}"#,
        &[],
        &|| 0.0,
    )
    .unwrap();
    assert_eq!(o.summary.targets_reached, 4);
    assert!(o.summary.completed && o.summary.end_reason == "path_completed");
    assert!(
        o.summary.miss_m.iter().all(|m| *m < 0.5),
        "{:?}",
        o.summary.miss_m
    );
    assert!(o.columns.get("y_m").unwrap().iter().all(|y| y.abs() < 0.5));
    // ends when the last target is reached (within reach_radius_m = 0.5) or passed
    let x_end = *o.columns.get("x_m").unwrap().last().unwrap();
    assert!((79.4..80.2).contains(&x_end), "{x_end}");
}

#[test]
fn leaving_the_path_beyond_the_limit_is_lost_control() {
    // the Formula Student path's corners are cut by a few metres between targets: a tight
    // limit stops the run where the car first lies that far from every segment
    let path = [
        [0.0, 0.0],
        [30.0, 12.0],
        [60.0, 0.0],
        [90.0, 8.0],
        [120.0, 25.0],
        [105.0, 70.0],
        [70.0, 50.0],
        [40.0, 80.0],
    ];
    // distance from the path by hand: the least over the segments of the distance to the
    // nearest point of the segment
    let from_path = |q: [f64; 2]| {
        path.windows(2)
            .map(|w| {
                let (a, b) = (w[0], w[1]);
                let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                let t = (((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / (dx * dx + dy * dy))
                    .clamp(0.0, 1.0);
                (q[0] - a[0] - t * dx).hypot(q[1] - a[1] - t * dy)
            })
            .fold(f64::INFINITY, f64::min)
    };
    for limit in [3.0, 6.0] {
        let o = run_preset(
            "fs-table-5-1-45kmh-2dof",
            &[format!("limits.max_path_deviation_m={limit}")],
        )
        .unwrap();
        let s = &o.summary;
        assert!(
            s.lost_control && s.end_reason == "lost_control",
            "{limit}: {s:?}"
        );
        let (x, y) = (o.columns.get("x_m").unwrap(), o.columns.get("y_m").unwrap());
        let n = x.len();
        let last = from_path([x[n - 1], y[n - 1]]);
        let before = from_path([x[n - 2], y[n - 2]]);
        assert!(
            last > limit && before <= limit,
            "{limit}: {before} then {last}"
        );
        let w = s
            .warnings
            .iter()
            .find(|w| w.contains("from the path"))
            .unwrap();
        assert!(
            w.contains(&format!("{last:.1} m from the path")),
            "{w} ({last})"
        );
    }
    let o = run_preset("fs-table-5-1-45kmh-2dof", &[]).unwrap();
    assert!(!o.summary.lost_control && o.summary.completed);
}

/// docs/reproduction.md is computed from the runs: it must equal what `handsim report` writes
/// now, byte for byte.
#[test]
fn reproduction_md_equals_what_the_runs_give() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/reproduction.md");
    let file = std::fs::read_to_string(path).unwrap();
    let want = report::reproduction_markdown().unwrap();
    assert!(
        file == want,
        "docs/reproduction.md differs from the runs: run `handsim report`"
    );
}
