//! Result columns (one per output channel, one row per output step) and the run summary.

use serde::Serialize;

/// Channels as columns; `names[i]` is the CSV header of `data[i]` (SI or the unit in the name).
#[derive(Clone, Debug, Default)]
pub struct Columns {
    pub names: Vec<&'static str>,
    pub data: Vec<Vec<f64>>,
}

impl Columns {
    pub fn new(names: Vec<&'static str>, capacity: usize) -> Self {
        let data = names.iter().map(|_| Vec::with_capacity(capacity)).collect();
        Columns { names, data }
    }
    /// A `Recorder` that fills these columns row by row.
    pub fn recorder(self) -> Recorder {
        let width = self.names.len();
        Recorder {
            block: Vec::with_capacity(width * RECORDER_BLOCK_ROWS),
            width,
            cols: self,
            keep: true,
        }
    }
    /// A `Recorder` that keeps nothing: a row's values are not even computed (`push_row_with`
    /// does not call its writer) and `finish` gives no columns. For runs whose summary is all
    /// that is read (sweeps).
    pub fn discarding_recorder() -> Recorder {
        Recorder {
            cols: Columns::default(),
            block: Vec::new(),
            width: 0,
            keep: false,
        }
    }
    pub fn rows(&self) -> usize {
        self.data.first().map_or(0, |c| c.len())
    }
    pub fn get(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| *n == name)
            .map(|i| self.data[i].as_slice())
    }
    /// CSV text: header row, then one row per sample, shortest round-trip float formatting.
    pub fn to_csv(&self) -> String {
        let mut s = String::with_capacity(self.rows() * self.names.len() * 12);
        s.push_str(&self.names.join(","));
        s.push('\n');
        for r in 0..self.rows() {
            for (i, c) in self.data.iter().enumerate() {
                if i > 0 {
                    s.push(',');
                }
                s.push_str(&format_float(c[r]));
            }
            s.push('\n');
        }
        s
    }
}

/// Rows per block of a `Recorder`: 64 rows of 55 channels are 28 KB, within a first-level cache.
const RECORDER_BLOCK_ROWS: usize = 64;

/// Records rows into `Columns` a block of rows at a time: a row is appended to a small
/// row-major block, and a full block is moved into the columns, each column's part in one
/// contiguous write. Pushing every value of a row onto its own column cost 14 instructions a
/// value (each column's length, capacity and pointer, at every sample), a seventh of the 2DOF
/// run's loop outside the solver and the driver.
pub struct Recorder {
    cols: Columns,
    block: Vec<f64>,
    width: usize,
    /// false: a `discarding_recorder`
    keep: bool,
}

impl Recorder {
    /// Appends the row that `write` pushes onto the end of the block (one value per channel,
    /// in channel order): written in place, not built elsewhere and copied in (a call to
    /// memcpy at every sample).
    #[inline]
    pub fn push_row_with(&mut self, write: impl FnOnce(&mut Vec<f64>)) {
        if !self.keep {
            return;
        }
        let before = self.block.len();
        write(&mut self.block);
        assert_eq!(
            self.block.len() - before,
            self.width,
            "a row has one value per channel"
        );
        if self.block.len() >= self.width * RECORDER_BLOCK_ROWS {
            self.flush();
        }
    }

    fn flush(&mut self) {
        for (i, c) in self.cols.data.iter_mut().enumerate() {
            // (an exact-size iterator: one capacity check per column, not one per value)
            c.extend(self.block.chunks_exact(self.width).map(|row| row[i]));
        }
        self.block.clear();
    }

    /// The columns with every row pushed.
    pub fn finish(mut self) -> Columns {
        self.flush();
        self.cols
    }
}

/// Shortest representation that reads back to the same f64 (Rust's `{}` of f64 is that).
pub fn format_float(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else if v.is_nan() {
        "NaN".into()
    } else if v > 0.0 {
        "Inf".into()
    } else {
        "-Inf".into()
    }
}

#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct SolverSummary {
    pub method: String,
    pub steps: u64,
    pub rejected_steps: u64,
    pub rhs_evaluations: u64,
    pub run_time_ms: f64,
}

/// The summary of ../shared/interfaces.md plus more figures; `None` fields are omitted.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct Summary {
    pub name: String,
    pub model: String,
    pub completed: bool,
    pub targets_total: usize,
    pub targets_reached: usize,
    /// path runs: targets passed without the driver ever going for them (the target-advance
    /// rule passed them in the sample they became current) and not hit either
    #[serde(skip_serializing_if = "Option::is_none")]
    pub targets_skipped: Option<usize>,
    /// closest approach to each target, m
    pub miss_m: Vec<f64>,
    /// simulated time at the end, s
    pub time_s: f64,
    /// path length driven, m
    pub distance_m: f64,
    pub lost_control: bool,
    pub warnings: Vec<String>,
    /// why the run ended: "time_limit", "path_completed", "lost_control", "solver_failed"
    pub end_reason: String,
    pub max_lat_acc_mps2: f64,
    pub max_roll_deg: f64,
    pub max_sideslip_deg: f64,
    /// largest |yaw rate| of the run, deg/s
    pub max_yaw_rate_degps: f64,
    pub no_rule_steps: u64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_brake_pressure_mpa: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub yaw_rate_ss_degps: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lat_acc_ss_mps2: Option<f64>,
    /// yaw rate over road-wheel steer at the end (1/s), where the steer is not 0
    #[serde(skip_serializing_if = "Option::is_none")]
    pub yaw_gain_ss_per_s: Option<f64>,
    /// open-loop steady steer runs: the linear bicycle's U / (L + K U²) at the end speed, 1/s
    #[serde(skip_serializing_if = "Option::is_none")]
    pub yaw_gain_linear_per_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub understeer_gradient_deg_per_g: Option<f64>,
    /// from the linearised car at static loads: K = m/L (b/Cf - a/Cr)
    pub understeer_gradient_linear_deg_per_g: f64,
    /// "understeer", "neutral" or "oversteer" (HANDSIM C1: sign of b Cr - a Cf)
    pub steer_characteristic: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub characteristic_speed_kmh: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub critical_speed_kmh: Option<f64>,
    /// path runs: the CG's distance to the polyline through the start and the targets, RMS
    /// over the output samples, m
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cross_track_rms_m: Option<f64>,
    /// path runs: its largest value, m
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cross_track_max_m: Option<f64>,
    /// path runs: the heading minus the nearest segment's, RMS, deg
    #[serde(skip_serializing_if = "Option::is_none")]
    pub heading_error_rms_deg: Option<f64>,
    /// path runs: the steering-wheel rate between the driver's samples, RMS, deg/s
    #[serde(skip_serializing_if = "Option::is_none")]
    pub steer_rate_rms_degps: Option<f64>,
    pub solver: SolverSummary,
}

impl Summary {
    /// Adds a path run's tracking metrics.
    pub fn add_tracking(&mut self, t: &crate::run::tracking::TrackingMetrics) {
        self.cross_track_rms_m = Some(t.cross_track_rms_m);
        self.cross_track_max_m = Some(t.cross_track_max_m);
        self.heading_error_rms_deg = Some(t.heading_error_rms_deg);
        self.steer_rate_rms_degps = Some(t.steer_rate_rms_degps);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recorder_columns_hold_every_row_in_order() {
        // a partial block, exactly one block and blocks plus a remainder
        for rows in [
            0,
            1,
            RECORDER_BLOCK_ROWS - 1,
            RECORDER_BLOCK_ROWS,
            3 * RECORDER_BLOCK_ROWS + 5,
        ] {
            let mut rec = Columns::new(vec!["a", "b", "c"], rows).recorder();
            for r in 0..rows {
                let r = r as f64;
                rec.push_row_with(|row| row.extend_from_slice(&[r, -r, r * 0.5]));
            }
            let cols = rec.finish();
            assert_eq!(cols.rows(), rows);
            for r in 0..rows {
                let v = r as f64;
                assert_eq!(
                    [cols.data[0][r], cols.data[1][r], cols.data[2][r]],
                    [v, -v, v * 0.5],
                    "row {r} of {rows}"
                );
            }
        }
    }
}
