//! Tyre lateral force models: linear (cornering stiffness per axle), tables interpolated
//! bilinearly like MATLAB's `interp2` (thesis 3.1-3.3, appendix A), and a Pacejka Magic Formula.
//!
//! Sign convention (ISO, GUIDE): a positive slip angle gives a positive (leftward) force. Tables
//! printed with the opposite convention (Dunlop D8) are mirrored when loaded.

use crate::math as m;
use serde::{Deserialize, Serialize};

pub const G_MPS2: f64 = 9.81;

/// What a table's values are.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TableQuantity {
    /// lateral force in N
    LateralForceN,
    /// cornering stiffness in N per degree (force = value * slip in degrees)
    CorneringStiffnessNPerDeg,
}

/// A tyre table as stored in `presets/tyres/*.json` (user tables use the same format).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TyreTableFile {
    #[serde(default)]
    pub name: String,
    #[serde(default)]
    pub notes: String,
    pub quantity: TableQuantity,
    /// slip angles in degrees, strictly increasing
    pub slip_deg: Vec<f64>,
    /// vertical loads, strictly increasing, in `load_unit`
    pub load: Vec<f64>,
    /// "n" or "kg"
    pub load_unit: String,
    /// +1 if a positive slip gives a positive force in the printed table, -1 if negative
    #[serde(default = "one")]
    pub force_sign: f64,
    /// values[i][j]: at load[i] and slip_deg[j]
    pub values: Vec<Vec<f64>>,
}
fn one() -> f64 {
    1.0
}

/// A validated table in SI loads and ISO sign.
#[derive(Clone, Debug, PartialEq)]
pub struct TyreTable {
    pub name: String,
    pub quantity: TableQuantity,
    pub slip_deg: Vec<f64>,
    pub load_n: Vec<f64>,
    pub values: Vec<Vec<f64>>,
    /// use the odd part (T(a) - T(-a)) / 2 (default), or the table as printed
    pub odd_part: bool,
    /// with `odd_part` on a slip grid symmetric about 0: the odd part (forces) or even part
    /// (cornering stiffness) of the table, precomputed once, so one look-up replaces two
    /// (interpolation commutes with the reflection on a symmetric grid)
    sym_values: Option<Vec<Vec<f64>>>,
}

fn strictly_increasing(v: &[f64]) -> bool {
    v.windows(2).all(|w| w[0] < w[1])
}

impl TyreTable {
    pub fn from_file(f: &TyreTableFile, odd_part: bool) -> Result<TyreTable, String> {
        let scale = match f.load_unit.as_str() {
            "n" | "N" => 1.0,
            "kg" => G_MPS2,
            u => return Err(format!("load_unit must be \"n\" or \"kg\", got \"{u}\"")),
        };
        if f.slip_deg.len() < 2 || f.load.is_empty() {
            return Err(format!(
                "table needs >= 2 slip angles and >= 1 load, got {} and {}",
                f.slip_deg.len(),
                f.load.len()
            ));
        }
        if !strictly_increasing(&f.slip_deg) {
            return Err(format!(
                "slip_deg must be strictly increasing, got {:?}",
                f.slip_deg
            ));
        }
        if !strictly_increasing(&f.load) {
            return Err(format!(
                "load must be strictly increasing (monotonic in load), got {:?}",
                f.load
            ));
        }
        if f.values.len() != f.load.len() || f.values.iter().any(|r| r.len() != f.slip_deg.len()) {
            return Err(format!(
                "values must have {} rows (loads) of {} numbers (slip angles)",
                f.load.len(),
                f.slip_deg.len()
            ));
        }
        let all = f.values.iter().flatten().chain(&f.slip_deg).chain(&f.load);
        if all.clone().any(|x| !x.is_finite()) {
            return Err("table contains a non-finite number".into());
        }
        if f.force_sign != 1.0 && f.force_sign != -1.0 {
            return Err(format!("force_sign must be 1 or -1, got {}", f.force_sign));
        }
        if f.load[0] <= 0.0 {
            return Err(format!("loads must be > 0, got {}", f.load[0]));
        }
        let sign = if f.quantity == TableQuantity::LateralForceN {
            f.force_sign
        } else {
            1.0
        };
        let values: Vec<Vec<f64>> = f
            .values
            .iter()
            .map(|r| r.iter().map(|v| v * sign).collect())
            .collect();
        let n = f.slip_deg.len();
        let symmetric_grid = (0..n).all(|j| f.slip_deg[j] == -f.slip_deg[n - 1 - j]);
        let sym_values = (odd_part && symmetric_grid).then(|| {
            let s = if f.quantity == TableQuantity::LateralForceN {
                -1.0
            } else {
                1.0
            };
            values
                .iter()
                .map(|r| (0..n).map(|j| 0.5 * (r[j] + s * r[n - 1 - j])).collect())
                .collect()
        });
        Ok(TyreTable {
            name: f.name.clone(),
            quantity: f.quantity,
            slip_deg: f.slip_deg.clone(),
            load_n: f.load.iter().map(|l| l * scale).collect(),
            values,
            odd_part,
            sym_values,
        })
    }

    /// Bilinear interpolation as interp2 (linear), with the point clamped into the table.
    /// Returns (value, clamped).
    pub fn interp2(&self, slip_deg: f64, load_n: f64) -> (f64, bool) {
        interp2_of(&self.values, &self.slip_deg, &self.load_n, slip_deg, load_n)
    }

    /// Lateral force of one tyre in N at slip angle `slip_deg` and vertical load `fz_n`.
    pub fn lateral_force_n(&self, slip_deg: f64, fz_n: f64) -> (f64, bool) {
        let lo = self.slip_deg[0];
        let hi = *self.slip_deg.last().unwrap();
        let s = slip_deg.clamp(lo, hi);
        let clamped_slip = s != slip_deg;
        let f_at = |a: f64| -> (f64, bool) {
            let (v, c) = self.interp2(a, fz_n);
            match self.quantity {
                TableQuantity::LateralForceN => (v, c),
                TableQuantity::CorneringStiffnessNPerDeg => (v * a, c),
            }
        };
        let (f, c) = if let Some(sym) = &self.sym_values {
            // looked up at |slip| and signed, so left and right mirror exactly
            let (v, c) = interp2_of(sym, &self.slip_deg, &self.load_n, s.abs(), fz_n);
            match self.quantity {
                TableQuantity::LateralForceN => (if s < 0.0 { -v } else { v }, c),
                TableQuantity::CorneringStiffnessNPerDeg => (v * s, c),
            }
        } else if self.odd_part {
            let (p, c1) = f_at(s);
            let (n, c2) = f_at(-s);
            (0.5 * (p - n), c1 || c2)
        } else {
            f_at(s)
        };
        // below the lightest tabulated load the force falls linearly to zero with the load (a
        // lifting wheel); clamping at the lightest row would make the force jump to 0 at lift-off
        let fz_min = self.load_n[0];
        let f = if fz_n < fz_min {
            f * fz_n.max(0.0) / fz_min
        } else {
            f
        };
        (f, c || clamped_slip)
    }

    /// Slope dFy/dalpha (N/rad) of one tyre at small slip and load `fz_n` (central difference).
    pub fn cornering_stiffness_n_per_rad(&self, fz_n: f64) -> f64 {
        let h = 0.5;
        let (p, _) = self.lateral_force_n(h, fz_n);
        let (n, _) = self.lateral_force_n(-h, fz_n);
        (p - n) / (2.0 * h) * (180.0 / std::f64::consts::PI)
    }
}

/// Bilinear interpolation of `v[load][slip]` with the point clamped into the grid; (value, clamped).
fn interp2_of(
    v: &[Vec<f64>],
    slips: &[f64],
    loads: &[f64],
    slip_deg: f64,
    load_n: f64,
) -> (f64, bool) {
    let (i, ti, ci) = bracket(loads, load_n);
    let (j, tj, cj) = bracket(slips, slip_deg);
    let row = |r: usize| {
        if slips.len() == 1 {
            v[r][0]
        } else {
            v[r][j] * (1.0 - tj) + v[r][j + 1] * tj
        }
    };
    let val = if loads.len() == 1 {
        row(0)
    } else {
        row(i) * (1.0 - ti) + row(i + 1) * ti
    };
    (val, ci || cj)
}

/// Index i, fraction t in [0,1] and whether x was clamped, for x within sorted `v`.
fn bracket(v: &[f64], x: f64) -> (usize, f64, bool) {
    let n = v.len();
    if n == 1 {
        return (0, 0.0, x != v[0]);
    }
    if x <= v[0] {
        return (0, 0.0, x < v[0]);
    }
    if x >= v[n - 1] {
        return (n - 2, 1.0, x > v[n - 1]);
    }
    let i = v.partition_point(|&a| a <= x) - 1;
    let i = i.min(n - 2);
    (i, (x - v[i]) / (v[i + 1] - v[i]), false)
}

/// Pacejka Magic Formula (lateral): Fy = D sin(C atan(B a - E (B a - atan(B a)))), a in rad,
/// D = mu * Fz * (1 + load_sensitivity * (Fz - fz_nominal) / fz_nominal).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MagicFormula {
    pub b: f64,
    pub c: f64,
    pub mu: f64,
    pub e: f64,
    #[serde(default)]
    pub load_sensitivity: f64,
    pub fz_nominal_n: f64,
}

impl MagicFormula {
    pub fn lateral_force_n(&self, slip_rad: f64, fz_n: f64) -> f64 {
        let d = self.mu
            * fz_n
            * (1.0 + self.load_sensitivity * (fz_n - self.fz_nominal_n) / self.fz_nominal_n);
        let ba = self.b * slip_rad;
        d * m::sin(self.c * m::atan(ba - self.e * (ba - m::atan(ba))))
    }
}

/// The tyre model of a vehicle (the same tyre on all four wheels unless a rear table is given).
// one Tyre per vehicle, never in a collection: its size does not matter, and boxing the tables
// would add an indirection to every look-up in the right-hand side
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq)]
pub enum Tyre {
    /// cornering stiffness per axle (both tyres together), N/rad
    Linear {
        front_n_per_rad: f64,
        rear_n_per_rad: f64,
    },
    Table {
        front: TyreTable,
        rear: TyreTable,
    },
    Magic(MagicFormula),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axle {
    Front,
    Rear,
}

impl Tyre {
    /// Lateral force of ONE tyre on `axle`, N, at slip `slip_rad` and load `fz_n`; the flag says
    /// whether the point fell outside a table and was clamped.
    #[inline]
    pub fn wheel_force_n(&self, axle: Axle, slip_rad: f64, fz_n: f64) -> (f64, bool) {
        match self {
            Tyre::Linear {
                front_n_per_rad,
                rear_n_per_rad,
            } => {
                let c = if axle == Axle::Front {
                    *front_n_per_rad
                } else {
                    *rear_n_per_rad
                };
                (0.5 * c * slip_rad, false)
            }
            Tyre::Table { front, rear } => {
                let t = if axle == Axle::Front { front } else { rear };
                t.lateral_force_n(slip_rad.to_degrees(), fz_n)
            }
            Tyre::Magic(m) => (m.lateral_force_n(slip_rad, fz_n.max(0.0)), false),
        }
    }

    /// Cornering stiffness of one tyre (N/rad) at load `fz_n`, at zero slip.
    pub fn wheel_cornering_stiffness_n_per_rad(&self, axle: Axle, fz_n: f64) -> f64 {
        match self {
            Tyre::Table { front, rear } => {
                (if axle == Axle::Front { front } else { rear }).cornering_stiffness_n_per_rad(fz_n)
            }
            _ => {
                let h = 1e-4;
                (self.wheel_force_n(axle, h, fz_n).0 - self.wheel_force_n(axle, -h, fz_n).0)
                    / (2.0 * h)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> TyreTable {
        let f = TyreTableFile {
            name: "t".into(),
            notes: String::new(),
            quantity: TableQuantity::LateralForceN,
            slip_deg: vec![-2.0, 0.0, 2.0],
            load: vec![100.0, 200.0],
            load_unit: "n".into(),
            force_sign: -1.0,
            values: vec![vec![10.0, 1.0, -8.0], vec![30.0, 2.0, -26.0]],
        };
        TyreTable::from_file(&f, true).unwrap()
    }

    #[test]
    fn interp2_hand_values() {
        let t = table();
        // mirrored: row0 = [-10, -1, 8]; at slip 1, load 150: rows (-1+8)/2=3.5 and (-2+26)/2=12 -> 7.75
        let (v, c) = t.interp2(1.0, 150.0);
        assert!((v - 7.75).abs() < 1e-12 && !c);
        let (_, c) = t.interp2(1.0, 250.0);
        assert!(c);
    }

    #[test]
    fn odd_part_is_zero_at_zero_and_mirrors() {
        let t = table();
        assert_eq!(t.lateral_force_n(0.0, 150.0).0, 0.0);
        let (p, _) = t.lateral_force_n(1.3, 170.0);
        let (n, _) = t.lateral_force_n(-1.3, 170.0);
        assert_eq!(p, -n);
        // at 2 deg, load 100: odd part of [-10, ., 8] = (8 - (-10)) / 2 = 9
        assert!((t.lateral_force_n(2.0, 100.0).0 - 9.0).abs() < 1e-12);
    }

    #[test]
    fn magic_formula_peak() {
        let m = MagicFormula {
            b: 10.0,
            c: 1.3,
            mu: 1.0,
            e: 0.0,
            load_sensitivity: 0.0,
            fz_nominal_n: 1000.0,
        };
        let peak = (0..2000)
            .map(|i| m.lateral_force_n(i as f64 * 1e-3, 1000.0))
            .fold(0.0, f64::max);
        assert!((peak - 1000.0).abs() < 1e-3);
    }
}
