//! The committed tuned system (presets/fis/path-2dof-tuned.fis, made by the command in
//! docs/tuning.md) against what docs/tuning.md claims for it, beside D1.

use handsim_core::presets;

fn run(preset: &str, fis: &str) -> handsim_core::results::Summary {
    let set = format!("driver.fis={}", serde_json::Value::from(fis));
    handsim_core::run_json(presets::get("scenarios", preset).unwrap(), &[set], &|| 0.0)
        .unwrap()
        .summary
}

#[test]
fn the_tuned_pilot_hits_every_target_up_to_60kmh_where_d1_misses() {
    let tuned = presets::get("fis", "path-2dof-tuned").unwrap();
    let d1 = presets::get("fis", "path-2dof").unwrap();
    for v in ["45", "50", "55", "60"] {
        let s = run(&format!("fs-table-5-1-{v}kmh-2dof"), tuned);
        assert!(
            s.completed && s.targets_reached == 7 && s.miss_m.iter().all(|m| *m <= 1.0),
            "{v} km/h: {:?}",
            s.miss_m
        );
    }
    for v in ["55", "60"] {
        let d = run(&format!("fs-table-5-1-{v}kmh-2dof"), d1);
        assert!(d.targets_reached < 7, "D1 at {v} km/h: {:?}", d.miss_m);
    }
    // at least 3 % faster than D1 at 45 km/h
    let (t, d) = (
        run("fs-table-5-1-45kmh-2dof", tuned).time_s,
        run("fs-table-5-1-45kmh-2dof", d1).time_s,
    );
    assert!(t <= 0.97 * d, "{t} vs {d}");
}
