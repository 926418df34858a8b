//! A run that keeps only its summary (`Keep::Summary`, what sweeps use) gives the same summary,
//! bit for bit, as the run that records every channel, on every preset scenario and on runs
//! that end early (lost control, a solver that gives up).
use handsim_core::presets;
use handsim_core::run::{run_keeping, Keep, RunOutput};
use handsim_core::scenario::Scenario;

fn both(text: &str, sets: &[String]) -> (RunOutput, RunOutput) {
    let sc = Scenario::from_json(text, sets).unwrap();
    let clock = || 0.0;
    (
        run_keeping(&sc, &clock, Keep::Channels),
        run_keeping(&sc, &clock, Keep::Summary),
    )
}

fn assert_same(name: &str, sets: &[String]) -> String {
    let text = presets::get("scenarios", name).unwrap();
    let (full, bare) = both(text, sets);
    assert!(full.columns.rows() > 0, "{name}: the full run has rows");
    assert!(
        bare.columns.names.is_empty() && bare.columns.data.is_empty(),
        "{name}: the summary-only run keeps no columns"
    );
    // serialised, so that every field (and a NaN) is compared as printed
    let (a, b) = (
        serde_json::to_string(&full.summary).unwrap(),
        serde_json::to_string(&bare.summary).unwrap(),
    );
    assert_eq!(a, b, "{name} {sets:?}");
    // and the summary's end-of-run figures are the last row's channels
    let last = |c: &str| *full.columns.get(c).unwrap().last().unwrap();
    let s = &full.summary;
    assert_eq!(s.time_s, last("t_s"), "{name}");
    if let Some(r) = s.yaw_rate_ss_degps {
        assert_eq!(r, last("yaw_rate_degps"), "{name}");
        assert_eq!(s.lat_acc_ss_mps2, Some(last("lat_acc_mps2")), "{name}");
        let want = last("yaw_rate_degps").to_radians() / last("steer_deg").to_radians();
        assert_eq!(s.yaw_gain_ss_per_s, Some(want), "{name}");
    }
    full.summary.end_reason
}

#[test]
fn summary_only_runs_give_the_full_runs_summary() {
    let names = presets::names("scenarios");
    assert!(names.len() >= 50);
    let mut ends = std::collections::BTreeSet::new();
    for name in names {
        ends.insert(assert_same(name, &[]));
    }
    // early ends: a path beyond the car's grip, and a car so light in yaw (Izz = 0.001 kg m^2)
    // that the solver exceeds its step budget
    ends.insert(assert_same(
        "fs-table-5-1-60kmh-2dof",
        &["speed_kmh=90".into()],
    ));
    ends.insert(assert_same(
        "carsimed-sine-steer-40kmh",
        &["vehicle.izz_kgm2=0.001".into()],
    ));
    for want in [
        "path_completed",
        "time_limit",
        "lost_control",
        "solver_failed",
    ] {
        assert!(ends.contains(want), "no run ended by {want}: {ends:?}");
    }
}

#[test]
fn no_steer_no_yaw_gain() {
    let text = presets::get("scenarios", "carsimed-constant-steer-40kmh").unwrap();
    let (full, _) = both(text, &[]);
    assert!(full.summary.yaw_gain_ss_per_s.is_some());
    let (zero, _) = both(text, &["manoeuvre.steer_deg=0".into()]);
    assert!(zero.summary.yaw_rate_ss_degps.is_some());
    assert_eq!(zero.summary.yaw_gain_ss_per_s, None);
}

/// A path-only run (what the page's live re-runs keep) has the full run's summary and the same
/// path, bit for bit.
#[test]
fn path_only_runs_keep_the_summary_and_the_path() {
    use handsim_core::run::{run_keeping, Keep, PATH_CHANNELS};
    for preset in [
        "fs-table-5-1-45kmh-2dof",
        "yaw-slalom-30kmh-with-yaw-control",
    ] {
        let sc = handsim_core::scenario::Scenario::from_json(
            handsim_core::presets::get("scenarios", preset).unwrap(),
            &[],
        )
        .unwrap();
        let full = run_keeping(&sc, &|| 0.0, Keep::Channels);
        let path = run_keeping(&sc, &|| 0.0, Keep::Path);
        let mut a = full.summary.clone();
        let mut b = path.summary.clone();
        a.solver.run_time_ms = 0.0;
        b.solver.run_time_ms = 0.0;
        assert_eq!(a, b, "{preset}");
        assert_eq!(path.columns.names, PATH_CHANNELS.to_vec(), "{preset}");
        for n in PATH_CHANNELS {
            assert_eq!(path.columns.get(n), full.columns.get(n), "{preset} {n}");
        }
    }
}
