//! The target-advance rule and the summary's counts, on paths whose answer is known by
//! construction.

use serde_json::json;

/// A run's summary under the thesis's printed rule ("behind", 5.3.1), the rule that can pass
/// targets unsought and so the one whose counting these tests pin down.
fn summary(points: serde_json::Value) -> serde_json::Value {
    let sc = json!({
        "model": "2dof", "speed_kmh": 30, "duration_s": 60,
        "vehicle": "fs-table-5-1",
        "manoeuvre": {"kind": "path", "points_m": points},
        "driver": {"target_advance": "behind"}
    });
    let out = handsim_core::run_json(&sc.to_string(), &[], &|| 0.0).unwrap();
    serde_json::to_value(&out.summary).unwrap()
}

#[test]
fn a_target_passed_unsought_but_driven_through_counts_as_hit() {
    // straight ahead along y = 0; the third target lies 50 m behind the second, so the rule
    // passes it the moment the second is reached; the car drove through (10, 0) on its way
    // there, so its closest approach is 0: a hit, not a skip
    let s = summary(json!([[0, 0], [30, 0], [60, 0], [10, 0], [90, 0]]));
    assert_eq!(s["targets_total"], 4);
    assert_eq!(s["targets_skipped"], 0, "{s}");
    assert_eq!(s["targets_reached"], 4, "{s}");
    assert!(s["miss_m"][2].as_f64().unwrap() < 1e-6, "{s}");
}

#[test]
fn a_target_off_the_path_and_behind_is_skipped_and_missed() {
    // the third target is 20 m to the side of the start: behind the car once the second target
    // (60, 0) is reached, never driven near
    let s = summary(json!([[0, 0], [30, 0], [60, 0], [5, 20], [90, 0]]));
    assert_eq!(s["targets_skipped"], 1, "{s}");
    assert_eq!(s["targets_reached"], 3, "{s}");
    assert!(s["miss_m"][2].as_f64().unwrap() > 15.0, "{s}");
}

#[test]
fn a_path_driven_through_skips_nothing() {
    let s = summary(json!([[0, 0], [30, 0], [60, 0], [90, 0]]));
    assert_eq!(s["targets_skipped"], 0, "{s}");
    assert_eq!(s["targets_reached"], 3, "{s}");
    assert_eq!(s["end_reason"], "path_completed");
}

#[test]
fn open_loop_runs_have_no_skip_count() {
    let text = handsim_core::presets::get("scenarios", "carsimed-constant-steer-40kmh").unwrap();
    let out = handsim_core::run_json(text, &[], &|| 0.0).unwrap();
    let s = serde_json::to_value(&out.summary).unwrap();
    assert!(s.get("targets_skipped").is_none(), "{s}");
}

#[test]
fn the_crossing_rule_passes_one_target_at_a_time() {
    // with the target behind the car, "behind" passes it with the one before, in one sample;
    // "crossing" waits until the car crosses the line through it (it never does here: the
    // car drives away from it), so the driver turns back for it
    let sc = |rule: &str| {
        json!({
            "model": "2dof", "speed_kmh": 30, "duration_s": 60,
            "vehicle": "fs-table-5-1",
            "manoeuvre": {"kind": "path", "points_m": [[0, 0], [30, 0], [60, 0], [5, 20], [90, 0]]},
            "driver": {"target_advance": rule}
        })
    };
    let run = |rule: &str| {
        let out = handsim_core::run_json(&sc(rule).to_string(), &[], &|| 0.0).unwrap();
        serde_json::to_value(&out.summary).unwrap()
    };
    let (behind, crossing) = (run("behind"), run("crossing"));
    assert_eq!(behind["targets_skipped"], 1, "{behind}");
    assert_eq!(crossing["targets_skipped"], 0, "{crossing}");
    assert!(crossing["miss_m"][2].as_f64().unwrap() < behind["miss_m"][2].as_f64().unwrap());
}

#[test]
fn targets_the_run_ends_before_are_not_skipped() {
    // 5 s at 30 km/h is 41.7 m: the first target (30 m) is hit, the run ends before the others
    for rule in ["behind", "crossing"] {
        let sc = json!({
            "model": "2dof", "speed_kmh": 30, "duration_s": 5,
            "vehicle": "fs-table-5-1",
            "manoeuvre": {"kind": "path", "points_m": [[0, 0], [30, 0], [60, 0], [90, 0]]},
            "driver": {"target_advance": rule}
        });
        let out = handsim_core::run_json(&sc.to_string(), &[], &|| 0.0).unwrap();
        let s = serde_json::to_value(&out.summary).unwrap();
        assert_eq!(s["end_reason"], "time_limit", "{rule}: {s}");
        assert_eq!(s["targets_reached"], 1, "{rule}: {s}");
        assert_eq!(s["targets_skipped"], 0, "{rule}: {s}");
    }
}
