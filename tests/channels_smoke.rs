//! Smoke test of the channel table: every run records exactly the table's channels for its
//! model and driver, in the table's order, and `handsim channels` lists them with the contract's
//! fields.

use handsim_core::channels;
use handsim_core::models::by_name;
use handsim_core::presets;

fn run(name: &str) -> handsim_core::run::RunOutput {
    handsim_core::run_json(presets::get("scenarios", name).unwrap(), &[], &|| 0.0).unwrap()
}

#[test]
fn each_run_records_the_tables_channels_for_its_model_and_driver() {
    for (preset, model, path, yaw) in [
        ("fs-table-5-1-45kmh-2dof", "2dof", true, false),
        ("fs-table-5-1-45kmh-4dof", "4dof", true, false),
        ("yaw-slalom-30kmh-with-yaw-control", "4dof", true, true),
        ("carsimed-constant-steer-40kmh", "4dof", false, false),
        ("handsim-default-constant-steer", "2dof", false, false),
    ] {
        let out = run(preset);
        let kind = channels::RunKind {
            path,
            yaw_control: yaw,
            speed_plan: false,
        };
        let want: Vec<&str> = channels::for_run(by_name(model).unwrap().caps, kind)
            .iter()
            .map(|c| c.name)
            .collect();
        assert_eq!(out.columns.names, want, "{preset}");
        assert!(out.columns.rows() > 10, "{preset}");
    }
}

#[test]
fn the_contract_channels_are_in_the_table_with_units() {
    let v: serde_json::Value = serde_json::from_str(&channels::to_json()).unwrap();
    let list = v.as_array().unwrap();
    let find = |n: &str| list.iter().find(|c| c["name"] == n);
    for n in [
        "t_s",
        "x_m",
        "y_m",
        "yaw_deg",
        "yaw_rate_degps",
        "lat_vel_mps",
        "lat_acc_mps2",
        "speed_kmh",
        "steer_deg",
        "swa_deg",
    ] {
        let c = find(n).unwrap_or_else(|| panic!("{n} missing"));
        assert_eq!(
            c["models"],
            serde_json::json!(["2dof", "4dof", "6dof"]),
            "{n}"
        );
        assert!(!c["label"].as_str().unwrap().is_empty(), "{n}");
    }
    for n in [
        "roll_deg",
        "roll_rate_degps",
        "fz_fl_n",
        "fz_rr_n",
        "slip_fl_deg",
    ] {
        assert_eq!(
            find(n).unwrap()["models"],
            serde_json::json!(["4dof", "6dof"]),
            "{n}"
        );
    }
    for n in [
        "pitch_deg",
        "pitch_rate_degps",
        "heave_m",
        "fx_fl_n",
        "slip_ratio_rr",
    ] {
        assert_eq!(
            find(n).unwrap()["models"],
            serde_json::json!(["6dof"]),
            "{n}"
        );
    }
    assert_eq!(find("yaw_rate_degps").unwrap()["unit"], "deg/s");
    assert_eq!(
        find("slip_front_deg").unwrap()["models"],
        serde_json::json!(["2dof"])
    );
}
