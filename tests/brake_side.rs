//! Which wheel the yaw-rate controller brakes, from the geometry of a turn: a car that yaws more
//! than its reference (oversteer) is braked at the outer front wheel, whose backward force
//! yaws it out of the turn; a car that yaws less (understeer) at the inner front. Checked on
//! the channels of 4DOF runs under the `esc` controller, turning left and right, and by the yaw
//! moment the brake forces put on the car, computed here from the wheels' positions.
mod common;
use handsim_core::run::{run, RunOutput};
use handsim_core::scenario::Scenario;

/// HANDSIM's default car on 2 deg of constant steer, 40 km/h, 4DOF, with the controller; its
/// CG moved back (a 1.7 m, b 0.9 m) so that it oversteers while the brakes slow it (later in
/// the run it yaws less than its reference, which keeps the first speed: both signs occur).
fn esc_run(steer_deg: f64) -> (RunOutput, Scenario) {
    let steer = format!("manoeuvre.steer_deg={steer_deg}");
    let sc = common::preset_scenario(
        "handsim-default-constant-steer",
        &[
            "model=4dof",
            "esc={}",
            "vehicle.izz_kgm2=250",
            "vehicle.a_m=1.7",
            "vehicle.b_m=0.9",
            &steer,
        ],
    );
    (run(&sc, &|| 0.0), sc)
}

#[test]
fn the_outer_front_brakes_when_the_car_over_yaws_and_the_inner_when_it_under_yaws() {
    for steer in [2.0, -2.0] {
        let (out, sc) = esc_run(steer);
        assert_eq!(out.summary.steer_characteristic, "oversteer");
        let col = |n: &str| out.columns.get(n).unwrap();
        let (r, r_ref) = (col("yaw_rate_degps"), col("yaw_rate_ref_degps"));
        let (fl, fr) = (col("brake_fl_mpa"), col("brake_fr_mpa"));
        let (ffl, ffr) = (col("brake_force_fl_n"), col("brake_force_fr_n"));
        let (frl, frr) = (col("brake_force_rl_n"), col("brake_force_rr_n"));
        let left = steer > 0.0;
        let (tf, tr) = (sc.vehicle.track_front_m, sc.vehicle.track_rear_m);
        let (mut over, mut under) = (0, 0);
        for i in 0..r.len() {
            // the reference's yaw rate minus the car's, positive when the car yaws less, in the
            // turn's sense (rad/s)
            let e = (r_ref[i] - r[i]).to_radians() * steer.signum();
            let (outer, inner) = if left { (fr[i], fl[i]) } else { (fl[i], fr[i]) };
            // a brake force acts backwards at the wheel; the left wheels sit at +t/2 (ISO y
            // left), so each one's moment about z is -(y) * (-F) = +t/2 F, the right's -t/2 F
            let mz = tf / 2.0 * (ffl[i] - ffr[i]) + tr / 2.0 * (frl[i] - frr[i]);
            if e < -0.005 {
                over += 1;
                assert!(
                    outer > inner + 0.1,
                    "row {i}: over-yaw {e}, outer {outer} inner {inner}"
                );
                assert!(
                    mz * r[i] < 0.0,
                    "row {i}: the brakes' moment {mz} N m must oppose the yaw"
                );
            } else if e > 0.005 {
                under += 1;
                assert!(
                    inner > outer + 0.1,
                    "row {i}: under-yaw {e}, outer {outer} inner {inner}"
                );
                assert!(
                    mz * r[i] > 0.0,
                    "row {i}: the brakes' moment {mz} N m must add to the yaw"
                );
            }
        }
        assert!(
            over >= 10 && under >= 10,
            "steer {steer}: {over} over-yaw and {under} under-yaw rows"
        );
    }
}
