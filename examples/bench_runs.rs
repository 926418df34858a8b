//! Whole-run benchmarks, native: one RHS evaluation, a 10 s 4DOF table-tyre run, the Formula
//! Student Table 5.1 path at 45 km/h (2DOF and 4DOF), and the 11-speed sweep 10-60 km/h; then
//! the memory of those runs (heap peak, allocations, the result columns).
//! Prints figures; asserts nothing.   cargo run --release --example bench_runs
// the report's preset runner, compiled into this example
#[path = "../src/report.rs"]
#[allow(dead_code)]
mod report;
use report::run_preset;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};
use std::time::Instant;

/// The system allocator, counting: bytes live now, their peak, and bytes and calls allocated.
struct Counting;
static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);
static ALLOCATED: AtomicUsize = AtomicUsize::new(0);
static CALLS: AtomicUsize = AtomicUsize::new(0);

fn count_alloc(size: usize) {
    let live = LIVE.fetch_add(size, Relaxed) + size;
    PEAK.fetch_max(live, Relaxed);
    ALLOCATED.fetch_add(size, Relaxed);
    CALLS.fetch_add(1, Relaxed);
}

// SAFETY: every call is passed on to the system allocator unchanged; only counters are added
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count_alloc(layout.size());
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE.fetch_sub(layout.size(), Relaxed);
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        LIVE.fetch_sub(layout.size(), Relaxed);
        count_alloc(new_size);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Heap figures of one run of `preset` with `sets`, the output still held.
fn memory_of(label: &str, preset: &str, sets: &[String]) {
    let base = LIVE.load(Relaxed);
    PEAK.store(base, Relaxed);
    ALLOCATED.store(0, Relaxed);
    CALLS.store(0, Relaxed);
    let out = run_preset(preset, sets).unwrap();
    let (peak, allocated, calls) = (
        PEAK.load(Relaxed) - base,
        ALLOCATED.load(Relaxed),
        CALLS.load(Relaxed),
    );
    let held = LIVE.load(Relaxed) - base;
    let cols = &out.columns;
    let column_bytes = cols.rows() * cols.names.len() * 8;
    println!(
        "memory, {label}: heap peak {:.0} KiB, {calls} allocations ({:.0} KiB), result held {:.0} KiB, of which the columns {} x {} x 8 B = {:.0} KiB",
        peak as f64 / 1024.0,
        allocated as f64 / 1024.0,
        held as f64 / 1024.0,
        cols.rows(),
        cols.names.len(),
        column_bytes as f64 / 1024.0
    );
}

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
    // (the scenario is read once inside; 2 million evaluations make that negligible)
    let n = 2_000_000;
    let t = Instant::now();
    let s = handsim_core::bench::rhs_4dof(n);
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
    memory_of(
        "10 s 4DOF open loop",
        "carsimed-constant-steer-40kmh",
        &[
            "duration_s=10".into(),
            "vehicle.tyre.table=dunlop-d8".into(),
        ],
    );
    for m in ["2dof", "4dof"] {
        memory_of(
            &format!("FS path 45 km/h {m}"),
            &format!("fs-table-5-1-45kmh-{m}"),
            &[],
        );
    }
}
