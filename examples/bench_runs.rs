//! Whole-run benchmarks, native: one RHS evaluation, a 10 s 4DOF table-tyre run, the Formula
//! Student Table 5.1 path at 45 km/h (2DOF and 4DOF), and the 11-speed sweep 10-60 km/h.
//! Prints figures; asserts nothing.   cargo run --release --example bench_runs
use handsim_core::model::*;
use handsim_core::report::run_preset;
use handsim_core::scenario::Scenario;
use std::time::Instant;

/// Median of 7 batches of `reps` runs, in ms per run (the VM's noise is large; the median of
/// batches is stable to a few %).
fn time_it<F: FnMut()>(reps: usize, mut f: F) -> f64 {
    f(); // warm up
    let mut batches: Vec<f64> = (0..7)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..reps {
                f();
            }
            t.elapsed().as_secs_f64() * 1e3 / reps as f64
        })
        .collect();
    batches.sort_by(f64::total_cmp);
    batches[3]
}

fn main() {
    let text = handsim_core::presets::get("scenarios", "fs-table-5-1-45kmh-4dof").unwrap();
    let sc = Scenario::from_json(text, &[]).unwrap();
    let x: State = [10.0, 2.0, 0.3, 12.5, 0.2, 0.3, 0.01, 0.02];
    let u = Inputs {
        steer_rad: 0.04,
        ..Default::default()
    };
    let mut aux = Aux::default();
    let n = 2_000_000;
    let t = Instant::now();
    let mut s = 0.0;
    for i in 0..n {
        let mut xx = x;
        xx[IV] += i as f64 * 1e-9;
        s += derivatives(ModelKind::FourDof, &sc.vehicle, &xx, &u, &mut aux)[IR];
    }
    println!(
        "4DOF RHS (table tyres, load loop solved on the table pieces): {:.1} ns per evaluation ({s:.1})",
        t.elapsed().as_secs_f64() * 1e9 / n as f64
    );
    let ms = time_it(10, || {
        run_preset(
            "carsimed-constant-steer-40kmh",
            &[
                "duration_s=10".into(),
                "vehicle.tyre.table=dunlop-d8".into(),
            ],
        )
        .unwrap();
    });
    println!("10 s 4DOF open-loop run, Dunlop table tyres (1001 samples): {ms:.3} ms");
    for m in ["2dof", "4dof"] {
        let ms = time_it(5, || {
            run_preset(&format!("fs-table-5-1-45kmh-{m}"), &[]).unwrap();
        });
        println!("Formula Student Table 5.1 path, 45 km/h, {m}: {ms:.3} ms per run");
    }
    for m in ["2dof", "4dof"] {
        let ms = time_it(1, || {
            for v in (10..=60).step_by(5) {
                run_preset(
                    &format!("fs-table-5-1-45kmh-{m}"),
                    &[format!("speed_kmh={v}"), "duration_s=150".into()],
                )
                .unwrap();
            }
        });
        println!("11-speed sweep 10-60 km/h, {m}: {ms:.1} ms");
    }
}
