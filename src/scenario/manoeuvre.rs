//! `manoeuvre`: the open-loop steer inputs and the path of target points.

use super::reader::{short, Obj, Reader};
use serde_json::Value;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Manoeuvre {
    ConstantSteer {
        steer_rad: f64,
    },
    StepSteer {
        steer_rad: f64,
        step_time_s: f64,
    },
    SineSteer {
        amplitude_rad: f64,
        period_s: f64,
        cycles: Option<f64>,
    },
    RampSteer {
        rate_radps: f64,
        max_rad: f64,
    },
    /// road-wheel steer from `Scenario::steer_table`
    Table,
    /// the driver steers through `Scenario::path_m`
    Path,
}

/// What a manoeuvre object gives: the manoeuvre, a steer table or a path.
pub(super) struct Parsed {
    pub manoeuvre: Manoeuvre,
    pub steer_table: Vec<(f64, f64)>,
    pub path_m: Vec<[f64; 2]>,
}

/// `[[a, b], ...]` as pairs; each item checked against the schema keys `item_keys`.
fn pairs(
    r: &mut Reader,
    list: &[Value],
    shown: &str,
    item_keys: [&str; 2],
) -> Option<Vec<[f64; 2]>> {
    let mut out = Vec::with_capacity(list.len());
    let mut ok = true;
    for (i, p) in list.iter().enumerate() {
        match p.as_array().map(Vec::as_slice) {
            Some([a, b]) => {
                let a = r.item_num(&format!("{shown}[{i}][0]"), item_keys[0], a);
                let b = r.item_num(&format!("{shown}[{i}][1]"), item_keys[1], b);
                match (a, b) {
                    (Some(a), Some(b)) => out.push([a, b]),
                    _ => ok = false,
                }
            }
            _ => {
                r.bad(format!(
                    "{shown}[{i}] must be a pair of numbers, got {}",
                    short(p)
                ));
                ok = false;
            }
        }
    }
    ok.then_some(out)
}

pub(super) fn parse(r: &mut Reader, m: &Obj) -> Option<Parsed> {
    let kind = r.choice(m, "kind")?;
    r.unknown_keys(m, |k| {
        let applies = k
            .when
            .iter()
            .all(|(p, vs)| *p != "manoeuvre.kind" || vs.contains(&kind));
        if applies {
            Ok(())
        } else {
            Err(format!("does not apply to manoeuvre.kind \"{kind}\""))
        }
    });
    let deg = |r: &mut Reader, name: &str| r.num(m, name).map(f64::to_radians);
    let mut steer_table = Vec::new();
    let mut path_m = Vec::new();
    let manoeuvre = match kind {
        "constant_steer" => Manoeuvre::ConstantSteer {
            steer_rad: deg(r, "steer_deg")?,
        },
        "step_steer" => {
            let steer = deg(r, "steer_deg");
            let at = r.num(m, "step_time_s");
            Manoeuvre::StepSteer {
                steer_rad: steer?,
                step_time_s: at?,
            }
        }
        "sine_steer" => {
            let a = deg(r, "amplitude_deg");
            let p = r.num(m, "period_s");
            let c = if m.has("cycles") {
                Some(r.num(m, "cycles"))
            } else {
                None
            };
            let cycles = match c {
                Some(None) => return None,
                Some(Some(c)) => Some(c),
                None => None,
            };
            Manoeuvre::SineSteer {
                amplitude_rad: a?,
                period_s: p?,
                cycles,
            }
        }
        "ramp_steer" => {
            let rate = deg(r, "rate_deg_per_s");
            let max = deg(r, "max_deg");
            Manoeuvre::RampSteer {
                rate_radps: rate?,
                max_rad: max?,
            }
        }
        "steer_table" => {
            let list = r.list(m, "points")?;
            if list.is_empty() {
                r.bad("manoeuvre.points must hold at least one [t_s, steer_deg] pair");
                return None;
            }
            let points = pairs(
                r,
                list,
                "manoeuvre.points",
                ["manoeuvre.points[].t_s", "manoeuvre.points[].steer_deg"],
            )?;
            for w in points.windows(2) {
                if w[1][0] <= w[0][0] {
                    r.bad(format!(
                        "manoeuvre.points times must increase, got {} after {}",
                        w[1][0], w[0][0]
                    ));
                    return None;
                }
            }
            steer_table = points.iter().map(|p| (p[0], p[1].to_radians())).collect();
            Manoeuvre::Table
        }
        "path" => {
            let list = r.list(m, "points_m")?;
            if list.len() < 2 {
                r.bad(format!("manoeuvre.points_m needs the start point and at least one target, got {} points", list.len()));
                return None;
            }
            let coord = "manoeuvre.points_m[]";
            let points = pairs(r, list, "manoeuvre.points_m", [coord, coord])?;
            for (i, w) in points.windows(2).enumerate() {
                if crate::math::hypot(w[1][0] - w[0][0], w[1][1] - w[0][1]) < 1e-6 {
                    r.bad(format!(
                        "manoeuvre.points_m[{}] repeats the point before it ({:?})",
                        i + 1,
                        w[1]
                    ));
                    return None;
                }
            }
            path_m = points;
            Manoeuvre::Path
        }
        _ => unreachable!("options of manoeuvre.kind"),
    };
    Some(Parsed {
        manoeuvre,
        steer_table,
        path_m,
    })
}
