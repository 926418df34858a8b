//! ISO 3888-1 (double lane change) and ISO 3888-2 (obstacle avoidance): three gated lanes laid
//! out from the vehicle width b, driven at an entry speed by a path driver through the lanes'
//! centres. A wheel's outer edge outside a lane within its gate is a cone hit; the run passes
//! with none. The layout follows the standards' tables as Project Chrono's ISO 3888 demo
//! (demo_VEH_HMMWV_DoubleLaneChange) lays them out: lane 2's near edge 3.5 m (3888-1) or 1 m
//! beyond lane 1's far edge (3888-2) from lane 1's centre line, lane 3 with its right edge on
//! lane 1's.

use super::signal::value_at;
use super::{col, num, simulate, Base, Criterion, Outcome, Params};
use crate::run::RunOutput;
use serde_json::{json, Map, Value};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    Iso3888_1,
    Iso3888_2,
}

/// One gated lane: x from `x0_m` to `x1_m`, between `right_m` and `left_m`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gate {
    pub x0_m: f64,
    pub x1_m: f64,
    pub right_m: f64,
    pub left_m: f64,
}

/// The three gates for a vehicle `width_m` wide, lane 1 starting at `x0_m`.
pub fn gates(variant: Variant, width_m: f64, x0_m: f64) -> [Gate; 3] {
    let b = width_m;
    // (length, width) of lanes 1, 2, 3 and the gaps between them
    let (l1, w1, gap12, l2, w2, gap23, l3, w3) = match variant {
        Variant::Iso3888_1 => (
            15.0,
            1.1 * b + 0.25,
            30.0,
            25.0,
            1.2 * b + 0.25,
            25.0,
            15.0,
            1.3 * b + 0.25,
        ),
        Variant::Iso3888_2 => (12.0, 1.1 * b + 0.25, 13.5, 11.0, b + 1.0, 12.5, 12.0, 3.0),
    };
    let lane2_right = match variant {
        Variant::Iso3888_1 => 3.5,
        Variant::Iso3888_2 => w1 / 2.0 + 1.0,
    };
    let x1 = x0_m + l1;
    let x2 = x1 + gap12;
    let x3 = x2 + l2;
    let x4 = x3 + gap23;
    [
        Gate {
            x0_m,
            x1_m: x1,
            right_m: -w1 / 2.0,
            left_m: w1 / 2.0,
        },
        Gate {
            x0_m: x2,
            x1_m: x3,
            right_m: lane2_right,
            left_m: lane2_right + w2,
        },
        Gate {
            x0_m: x4,
            x1_m: x4 + l3,
            right_m: -w1 / 2.0,
            left_m: -w1 / 2.0 + w3,
        },
    ]
}

/// Cone spacing along a lane's edge, at most, m.
pub const CONE_SPACING_M: f64 = 1.0;

/// The cones (x, y): along both edges of each gate, from its start to its end, evenly at most
/// `CONE_SPACING_M` apart, so that a wheel outside a lane anywhere in a gate passes a cone.
pub fn cones(g: &[Gate; 3]) -> Vec<[f64; 2]> {
    let mut c = Vec::new();
    for gate in g {
        let n = ((gate.x1_m - gate.x0_m) / CONE_SPACING_M).ceil() as usize;
        for y in [gate.right_m, gate.left_m] {
            for i in 0..=n {
                c.push([gate.x0_m + (gate.x1_m - gate.x0_m) * i as f64 / n as f64, y]);
            }
        }
    }
    c
}

/// The outer edges of the four tyres over a run: for each wheel, its x and its y at every sample.
fn tyre_edges(o: &RunOutput, base: &Base) -> Vec<(Vec<f64>, Vec<f64>)> {
    let v = &base.vehicle;
    let (x, y, yaw) = (col(o, "x_m"), col(o, "y_m"), col(o, "yaw_deg"));
    let half_tyre = TYRE_WIDTH_M / 2.0;
    let corners = [
        (v.a_m, v.track_front_m / 2.0 + half_tyre),
        (v.a_m, -v.track_front_m / 2.0 - half_tyre),
        (-v.b_m, v.track_rear_m / 2.0 + half_tyre),
        (-v.b_m, -v.track_rear_m / 2.0 - half_tyre),
    ];
    corners
        .iter()
        .map(|&(dx, dy)| {
            (0..x.len())
                .map(|i| {
                    let (s, c) = crate::math::sin_cos(yaw[i].to_radians());
                    (x[i] + dx * c - dy * s, y[i] + dx * s + dy * c)
                })
                .unzip()
        })
        .collect()
}

/// The tyre width the vehicle width counts (b = widest track + a tyre), m.
pub const TYRE_WIDTH_M: f64 = 0.2;

/// The cones the wheels' outer edges pass beyond: a cone is hit when a wheel edge at the
/// cone's x lies outside the cone's lane edge.
fn hits(edges: &[(Vec<f64>, Vec<f64>)], g: &[Gate; 3], cones: &[[f64; 2]]) -> Vec<usize> {
    let mut hit = Vec::new();
    for (k, c) in cones.iter().enumerate() {
        let gate = g
            .iter()
            .find(|gt| c[0] >= gt.x0_m - 1e-9 && c[0] <= gt.x1_m + 1e-9)
            .expect("a cone of a gate");
        let right_edge = (c[1] - gate.right_m).abs() < 1e-9;
        let passes_beyond = edges.iter().any(|(xs, ys)| {
            // x increases along a lane change (a car that turns back is already out)
            value_at(xs, ys, c[0]).is_some_and(|yy| if right_edge { yy < c[1] } else { yy > c[1] })
        });
        if passes_beyond {
            hit.push(k);
        }
    }
    hit
}

/// Entry straight before lane 1 and run-out after lane 3, m.
const ENTRY_M: f64 = 30.0;
const RUN_OUT_M: f64 = 40.0;

/// Drives the lane change at `speed_kmh`: (the run, cones hit, whether it passed: no cone hit,
/// through the last gate, control kept).
fn drive(
    base: &Base,
    variant: Variant,
    width: f64,
    speed_kmh: f64,
    driver: &Value,
) -> Result<(RunOutput, Vec<usize>, bool), String> {
    let g = gates(variant, width, ENTRY_M);
    let c = |gt: &Gate| 0.5 * (gt.right_m + gt.left_m);
    // the lanes' centre lines, a point every 5 m or less in each gate, so that a spline through
    // them runs straight inside the gates
    let mut pts = vec![json!([0.0, 0.0])];
    for gt in &g {
        let n = ((gt.x1_m - gt.x0_m) / 5.0).ceil() as usize;
        for i in 0..=n {
            pts.push(json!([
                gt.x0_m + (gt.x1_m - gt.x0_m) * i as f64 / n as f64,
                c(gt)
            ]));
        }
    }
    pts.push(json!([g[2].x1_m + RUN_OUT_M, c(&g[2])]));
    let length = g[2].x1_m + RUN_OUT_M;
    let end = (length / (speed_kmh / 3.6) * 1.5 + 2.0).min(600.0);
    let name = match variant {
        Variant::Iso3888_1 => "ISO 3888-1",
        Variant::Iso3888_2 => "ISO 3888-2",
    };
    let m = json!({"kind": "path", "points_m": pts});
    let sc = base.scenario(
        &format!("{name} at {speed_kmh} km/h"),
        m,
        speed_kmh,
        end,
        0.01,
        Some(driver.clone()),
    )?;
    let o = simulate(&sc);
    let edges = tyre_edges(&o, base);
    let cs = cones(&g);
    let hit = hits(&edges, &g, &cs);
    let through = o
        .columns
        .get("x_m")
        .and_then(|x| x.last())
        .is_some_and(|&x| x >= g[2].x1_m)
        && !o.summary.lost_control;
    let pass = hit.is_empty() && through;
    Ok((o, hit, pass))
}

type Drive = Result<(RunOutput, Vec<usize>, bool), String>;

/// How many runs go at once: the cores natively, one in the page's worker (wasm32 has no
/// threads; the page runs its tests in a worker already).
fn parallelism() -> usize {
    #[cfg(not(target_arch = "wasm32"))]
    {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    }
    #[cfg(target_arch = "wasm32")]
    {
        1
    }
}

/// `drive` at each speed, on threads where there are any.
fn drive_all(
    base: &Base,
    variant: Variant,
    width: f64,
    speeds: &[f64],
    driver: &Value,
) -> Vec<Drive> {
    if speeds.len() < 2 || parallelism() < 2 {
        return speeds
            .iter()
            .map(|&s| drive(base, variant, width, s, driver))
            .collect();
    }
    std::thread::scope(|sc| {
        let hs: Vec<_> = speeds
            .iter()
            .map(|&s| sc.spawn(move || drive(base, variant, width, s, driver)))
            .collect();
        hs.into_iter()
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err("a search run failed".into()))
            })
            .collect()
    })
}

pub(super) fn run(base: &Base, p: &mut Params, variant: Variant) -> Result<Outcome, String> {
    let v = &base.vehicle;
    let width = p.get(
        "width_m",
        v.track_front_m.max(v.track_rear_m) + TYRE_WIDTH_M,
        0.5,
        5.0,
    )?;
    let search_to = p.get("search_to_kmh", 0.0, 0.0, 300.0)?;
    let search_from = p.get("search_from_kmh", 30.0, 1.0, 300.0)?;
    let search_step = p.get("search_step_kmh", 2.5, 0.5, 50.0)?;
    let driver = base
        .driver
        .clone()
        .unwrap_or_else(|| json!({"kind": "stanley"}));
    let speed = base.speed_kmh;
    let (o, hit, clean) = drive(base, variant, width, speed, &driver)?;
    let g = gates(variant, width, ENTRY_M);
    let mut metrics = Map::new();
    metrics.insert("cones_hit".into(), json!(hit.len()));
    metrics.insert("entry_speed_kmh".into(), num(speed));
    metrics.insert("vehicle_width_m".into(), num(width));
    metrics.insert(
        "driver".into(),
        driver.get("kind").cloned().unwrap_or(json!("fuzzy_pilot")),
    );
    metrics.insert(
        "gates".into(),
        Value::Array(g.iter().map(|gt| json!({"x0_m": gt.x0_m, "x1_m": gt.x1_m, "right_m": gt.right_m, "left_m": gt.left_m})).collect()),
    );
    metrics.insert("cones".into(), json!(cones(&g)));
    metrics.insert("cones_hit_index".into(), json!(hit));
    let mut runs = vec![(format!("{speed} km/h"), o)];
    // the highest entry speed up to which every run passes, on a grid from `search_from`:
    // the grid's speeds in batches of one per core, until a batch holds a failure
    if search_to > 0.0 {
        let n = ((search_to - search_from) / search_step + 1e-9).floor() as usize + 1;
        let speeds: Vec<f64> = (0..n)
            .map(|i| search_from + i as f64 * search_step)
            .collect();
        let mut best = None;
        'grid: for batch in speeds.chunks(parallelism()) {
            for (s, r) in batch
                .iter()
                .zip(drive_all(base, variant, width, batch, &driver))
            {
                let (o, _, ok) = r?;
                runs.push((format!("search {s} km/h"), o));
                if !ok {
                    break 'grid;
                }
                best = Some(*s);
            }
        }
        metrics.insert(
            "max_passing_speed_kmh".into(),
            best.map_or(Value::Null, num),
        );
    }
    let criteria = vec![Criterion::at_most("cones_hit", hit.len() as f64, 0.0)];
    Ok(Outcome {
        test: match variant {
            Variant::Iso3888_1 => "iso3888-1",
            Variant::Iso3888_2 => "iso3888-2",
        },
        metrics,
        pass: Some(clean),
        criteria,
        runs,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The gates against the standards' tables for two widths (lengths and widths as printed;
    /// lane 2's offset as Chrono's demo lays it out).
    #[test]
    fn gates_follow_the_tables() {
        for b in [1.55, 1.85] {
            let g = gates(Variant::Iso3888_1, b, 0.0);
            let len = |gt: &Gate| gt.x1_m - gt.x0_m;
            let wid = |gt: &Gate| gt.left_m - gt.right_m;
            assert_eq!([len(&g[0]), len(&g[1]), len(&g[2])], [15.0, 25.0, 15.0]);
            assert_eq!([g[1].x0_m - g[0].x1_m, g[2].x0_m - g[1].x1_m], [30.0, 25.0]);
            for (w, want) in [
                (wid(&g[0]), 1.1 * b + 0.25),
                (wid(&g[1]), 1.2 * b + 0.25),
                (wid(&g[2]), 1.3 * b + 0.25),
            ] {
                assert!((w - want).abs() < 1e-12, "{b}: {w} vs {want}");
            }
            assert!(
                (g[1].right_m - 3.5).abs() < 1e-12 && (g[2].right_m - g[0].right_m).abs() < 1e-12
            );
            let g = gates(Variant::Iso3888_2, b, 0.0);
            assert_eq!([len(&g[0]), len(&g[1]), len(&g[2])], [12.0, 11.0, 12.0]);
            assert_eq!([g[1].x0_m - g[0].x1_m, g[2].x0_m - g[1].x1_m], [13.5, 12.5]);
            for (w, want) in [
                (wid(&g[0]), 1.1 * b + 0.25),
                (wid(&g[1]), b + 1.0),
                (wid(&g[2]), 3.0),
            ] {
                assert!((w - want).abs() < 1e-12, "{b}: {w} vs {want}");
            }
            assert!((g[1].right_m - (g[0].left_m + 1.0)).abs() < 1e-12);
        }
    }
}
