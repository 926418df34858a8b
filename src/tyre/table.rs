//! Tyre tables (appendix A): read from their files, interpolated bilinearly like MATLAB's
//! `interp2` with the point clamped into the table, and split into a slip part and a load part
//! for the 4DOF model's load passes.

use super::G_MPS2;
use serde::{Deserialize, Serialize};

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
    /// `values[i][j]`: at `load[i]` and `slip_deg[j]`
    pub values: Vec<Vec<f64>>,
    /// optional self-aligning moment, N m, on the same grid (Dunlop D8, appendix A1); its sign is
    /// flipped with the force's (`force_sign`), so that it keeps opposing the slip
    #[serde(default)]
    pub aligning_moment_nm: Option<Vec<Vec<f64>>>,
}
fn one() -> f64 {
    1.0
}

/// A table's values row after row (rows = loads, columns = slip angles) in one flat array: one
/// indirection per look-up instead of two.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    pub(super) data: Vec<f64>,
    pub(super) cols: usize,
}

impl Grid {
    fn from_rows(rows: &[Vec<f64>]) -> Grid {
        Grid {
            data: rows.iter().flatten().copied().collect(),
            cols: rows.first().map_or(0, |r| r.len()),
        }
    }
    #[inline(always)]
    fn at(&self, r: usize, j: usize) -> f64 {
        self.data[r * self.cols + j]
    }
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
    pub(super) sym_values: Option<Grid>,
    /// `values` as a flat grid (the look-ups use this)
    pub(super) grid: Grid,
    /// the spacing of the slip and load grids (for their brackets)
    pub(super) slip_spacing: Spacing,
    pub(super) load_spacing: Spacing,
    /// the aligning-moment table (ISO sign: opposing the slip), and its odd part on a symmetric
    /// grid; None where the table has none or the vehicle does not use it
    pub moment: Option<(Grid, Option<Grid>)>,
    /// set on a table reduced to one load (`at_load`) whose load lies outside the original
    /// table: every look-up reports clamping, as the original's would
    pub(super) load_clamped: bool,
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
        let moment = match &f.aligning_moment_nm {
            None => None,
            Some(m) => {
                if m.len() != f.load.len() || m.iter().any(|r| r.len() != n) {
                    return Err(format!(
                        "aligning_moment_nm must have {} rows (loads) of {n} numbers (slip angles)",
                        f.load.len()
                    ));
                }
                if m.iter().flatten().any(|x| !x.is_finite()) {
                    return Err("aligning_moment_nm contains a non-finite number".into());
                }
                let mv: Vec<Vec<f64>> = m
                    .iter()
                    .map(|r| r.iter().map(|v| v * f.force_sign).collect())
                    .collect();
                let odd = (odd_part && symmetric_grid).then(|| symmetric_part(&mv, -1.0));
                Some((Grid::from_rows(&mv), odd))
            }
        };
        let sym_values = (odd_part && symmetric_grid).then(|| {
            // forces are odd in the slip, cornering stiffnesses (force / slip) even
            let s = if f.quantity == TableQuantity::LateralForceN {
                -1.0
            } else {
                1.0
            };
            symmetric_part(&values, s)
        });
        Ok(TyreTable {
            name: f.name.clone(),
            quantity: f.quantity,
            slip_deg: f.slip_deg.clone(),
            load_n: f.load.iter().map(|l| l * scale).collect(),
            grid: Grid::from_rows(&values),
            values,
            load_clamped: false,
            odd_part,
            sym_values,
            slip_spacing: Spacing::of(&f.slip_deg),
            load_spacing: Spacing::of(&f.load.iter().map(|l| l * scale).collect::<Vec<_>>()),
            moment,
        })
    }

    /// The table reduced to the one load `fz_n` (N): every grid interpolated along the load once,
    /// the light-load rule folded in. For a model whose loads never change (2DOF), a look-up is
    /// then linear in the slip only; the values agree with the full table's to rounding
    /// (interpolating along the load first instead of the slip first).
    pub fn at_load(&self, fz_n: f64) -> TyreTable {
        let cols = self.slip_deg.len();
        let fz_min = self.load_n[0];
        let light = if fz_n < fz_min {
            fz_n.max(0.0) / fz_min
        } else {
            1.0
        };
        let mut clamped = false;
        let row_of = |g: &Grid, clamped: &mut bool| -> Vec<f64> {
            (0..cols)
                .map(|j| {
                    // the slip grid point j itself: (j, 0) or, at the last point, (j - 1, 1)
                    let at = if j + 1 < cols { (j, 0.0) } else { (j - 1, 1.0) };
                    let (val, c) = interp_load(g, self, at, fz_n);
                    *clamped |= c;
                    val * light
                })
                .collect()
        };
        let grid_row = row_of(&self.grid, &mut clamped);
        let one = |g: &Grid| Grid::from_rows(&[row_of(g, &mut false)]);
        TyreTable {
            name: self.name.clone(),
            quantity: self.quantity,
            slip_deg: self.slip_deg.clone(),
            load_n: vec![fz_n],
            values: vec![grid_row.clone()],
            odd_part: self.odd_part,
            sym_values: self.sym_values.as_ref().map(one),
            grid: Grid::from_rows(&[grid_row]),
            slip_spacing: self.slip_spacing.clone(),
            load_spacing: Spacing::of(&[fz_n]),
            moment: self
                .moment
                .as_ref()
                .map(|(mv, odd)| (one(mv), odd.as_ref().map(one))),
            load_clamped: self.load_clamped || clamped,
        }
    }

    /// Bilinear interpolation as interp2 (linear), with the point clamped into the table.
    /// Returns (value, clamped).
    pub fn interp2(&self, slip_deg: f64, load_n: f64) -> (f64, bool) {
        let (j, tj, cj) = bracket(&self.slip_deg, &self.slip_spacing, slip_deg);
        let (val, ci) = interp_load(&self.grid, self, (j, tj), load_n);
        (val, ci || cj)
    }

    /// Lateral force of one tyre in N at slip angle `slip_deg` and vertical load `fz_n`.
    pub fn lateral_force_n(&self, slip_deg: f64, fz_n: f64) -> (f64, bool) {
        self.at_slip(slip_deg).force_n(self, fz_n)
    }

    /// The part of a look-up that depends on the slip angle only (its brackets), so that the
    /// load passes of the 4DOF model, where only the loads change, repeat just the load part.
    #[inline]
    pub fn at_slip(&self, slip_deg: f64) -> TableSlip {
        // (a symmetric part needs >= 2 slip angles, which every table has: symmetric tables
        // all take this branch)
        let (Some(_), &[lo, .., hi]) = (&self.sym_values, self.slip_deg.as_slice()) else {
            return self.at_slip_asymmetric(slip_deg);
        };
        // the usual table, inline (the 4DOF model takes two sections per evaluation, and a
        // call returned its 48 bytes through memory): looked up at |slip| and signed, so left
        // and right mirror exactly
        let s = slip_deg.clamp(lo, hi);
        let (j, tj, c) = bracket(&self.slip_deg, &self.slip_spacing, s.abs());
        TableSlip {
            slip_deg: s,
            at: (j, tj),
            neg_at: (0, 0.0),
            mode: SlipMode::Symmetric,
            clamped: s != slip_deg || c || self.load_clamped,
        }
    }

    /// `at_slip` on a table without a symmetric part: the odd part from two brackets, or the
    /// table as printed.
    #[inline(never)]
    fn at_slip_asymmetric(&self, slip_deg: f64) -> TableSlip {
        let lo = self.slip_deg[0];
        let hi = *self.slip_deg.last().unwrap();
        let s = slip_deg.clamp(lo, hi);
        let mode = if self.odd_part {
            SlipMode::OddPart
        } else {
            SlipMode::AsPrinted
        };
        let (j, tj, c) = bracket(&self.slip_deg, &self.slip_spacing, s);
        let neg = if mode == SlipMode::OddPart {
            bracket(&self.slip_deg, &self.slip_spacing, -s)
        } else {
            (0, 0.0, false)
        };
        TableSlip {
            slip_deg: s,
            at: (j, tj),
            neg_at: (neg.0, neg.1),
            mode,
            clamped: s != slip_deg || c || neg.2 || self.load_clamped,
        }
    }

    /// Slope dFy/dalpha (N/rad) of one tyre at small slip and load `fz_n` (central difference).
    pub fn cornering_stiffness_n_per_rad(&self, fz_n: f64) -> f64 {
        slope_at_zero_slip(|a| self.lateral_force_n(a, fz_n).0)
    }
}

/// dF/dalpha (N/rad) at zero slip of a tabulated force `f(slip_deg)`: the central difference
/// over +-0.5 deg (a table's grid is about 1 deg).
pub(super) fn slope_at_zero_slip(f: impl Fn(f64) -> f64) -> f64 {
    let h = 0.5;
    (f(h) - f(-h)) / (2.0 * h) * (180.0 / std::f64::consts::PI)
}

/// The linear interpolation of `values` on the sorted grid `v` as one line per interval,
/// `[intercept, slope]`: the value at x in interval j is `intercept + slope * x`. The same
/// function as interpolating between the interval's ends, to rounding (it meets the tabulated
/// values at the points within a few ulp). Used where the look-up sits on a run's critical
/// path: a 2DOF solver stage's slip -> force -> derivative -> next stage chain; there the
/// interpolation's fraction, (x - v[j]) / width, waited for the load of v[j] after the index.
/// Lengthening that chain by about 20 cycles slowed the FS 45 km/h 2DOF run by 5.2 %.
pub(super) fn lines_of(values: &[f64], v: &[f64], sp: &Spacing) -> Vec<[f64; 2]> {
    (0..v.len() - 1)
        .map(|j| {
            let slope = (values[j + 1] - values[j]) * sp.inv_width[j];
            [values[j] - slope * v[j], slope]
        })
        .collect()
}

/// `bracket` for an `x` known to lie within the sorted grid `v` (`sp` its `Spacing`): the
/// index i with v[i] <= x < v[i+1] (n - 2 at the last point) and the fraction, the same
/// values `bracket` gives, without its end cases. The index is guessed as if the grid were
/// uniform (tyre tables nearly always are), then corrected by walking, so any sorted grid
/// gives the index a search would.
#[inline(always)]
pub(super) fn segment(v: &[f64], sp: &Spacing, x: f64) -> (usize, f64) {
    let scale = sp.scale;
    let n = v.len();
    // (x - v[0]) * scale lies in [0, n - 1]: converted through u32, which needs none of the
    // saturation steps of a 64-bit conversion (the same integer)
    let i = settle(v, (((x - v[0]) * scale) as u32 as usize).min(n - 2), x);
    // times the interval's reciprocal width, not divided by the width: a division's latency
    // sat in every look-up's chain (slip -> bracket -> force -> derivative)
    (i, (x - v[i]) * sp.inv_width[i])
}

/// `segment(v, sp, a).0` on a grid symmetric about 0, for `a` = |x| clamped into the grid,
/// with the guess made from x itself: |x| times the scale, plus the half grid's offset, and
/// the saturating conversion and the `min` do the clamping. The guess (and the look-up's
/// chain) then need neither the clamp nor the shift by the grid's first point, while the walk
/// still tests the guess against `a`, so the index is `segment`'s.
#[inline(always)]
pub(super) fn segment_of_magnitude(v: &[f64], sp: &Spacing, x: f64, a: f64) -> usize {
    let n = v.len();
    // (x - v[0]) * scale with v[0] = -v[n-1]: |x| * scale + (n - 1) / 2; for an even n the
    // guess may be one short, and the walk below steps it on
    let half = (n - 1) / 2;
    settle(
        v,
        ((x.abs() * sp.scale) as u32 as usize).min(n - 2 - half) + half,
        a,
    )
}

/// The interval of the sorted grid `v` that holds `x` (v[i] <= x < v[i+1]; n - 2 at the last
/// point), from a guess `i` <= n - 2. The guess is right nearly always: one test of both ends
/// instead of the walks' four comparisons; the walks run only when it misses.
#[inline(always)]
fn settle(v: &[f64], mut i: usize, x: f64) -> usize {
    let n = v.len();
    let hit = matches!(v.get(i..i + 2), Some(&[a, b]) if a <= x && x < b);
    if !hit {
        while i > 0 && v[i] > x {
            i -= 1;
        }
        while i < n - 2 && v[i + 1] <= x {
            i += 1;
        }
    }
    i
}

/// Bilinear interpolation of `v[load][slip]` with the point clamped into the grid; (value, clamped).
/// Second half of a bilinear look-up: the slip bracket `(j, tj)` is given, the load is not.
#[inline(always)]
fn interp_load(v: &Grid, t: &TyreTable, at: (usize, f64), load_n: f64) -> (f64, bool) {
    let l = interp_load_line::<false>(v, t, at, load_n);
    (l.force_n, l.clamped)
}

/// `interp_load` as the straight line it is between two tabulated loads (flat outside them).
/// (`LINE` false: the value only, as cheap as `interp_load` can be; slope 0, no range.)
#[inline(always)]
fn interp_load_line<const LINE: bool>(
    v: &Grid,
    t: &TyreTable,
    (j, tj): (usize, f64),
    load_n: f64,
) -> ForceLine {
    let loads = &t.load_n;
    let n = loads.len();
    let row = |r: usize| v.at(r, j) * (1.0 - tj) + v.at(r, j + 1) * tj;
    if !LINE {
        let (i, ti, ci) = bracket(loads, &t.load_spacing, load_n);
        let value = if n == 1 {
            row(0)
        } else {
            row(i) * (1.0 - ti) + row(i + 1) * ti
        };
        return ForceLine {
            force_n: value,
            slope: 0.0,
            fz_n: load_n,
            lo_n: load_n,
            hi_n: load_n,
            clamped: ci,
        };
    }
    // `bracket`'s end cases, each once: flat beyond the table's loads
    let flat = |value: f64, lo_n: f64, hi_n: f64, clamped: bool| ForceLine {
        force_n: value,
        slope: 0.0,
        fz_n: load_n,
        lo_n,
        hi_n,
        clamped,
    };
    if n == 1 {
        return flat(row(0), f64::NEG_INFINITY, f64::INFINITY, load_n != loads[0]);
    }
    if load_n <= loads[0] {
        return flat(row(0), f64::NEG_INFINITY, loads[0], load_n < loads[0]);
    }
    if load_n >= loads[n - 1] {
        return flat(
            row(n - 1),
            loads[n - 1],
            f64::INFINITY,
            load_n > loads[n - 1],
        );
    }
    let (i, ti) = segment(loads, &t.load_spacing, load_n);
    let (r0, r1) = (row(i), row(i + 1));
    ForceLine {
        force_n: r0 * (1.0 - ti) + r1 * ti,
        slope: (r1 - r0) * t.load_spacing.inv_width[i],
        fz_n: load_n,
        lo_n: loads[i],
        hi_n: loads[i + 1],
        clamped: false,
    }
}

/// A tyre's force near one load `fz_n`: exactly `force_n + slope (fz - fz_n)` for loads `fz` in
/// `[lo_n, hi_n]` (a table's force is piecewise linear in the load), so that the 4DOF model can
/// solve its load-transfer loop on the pieces (`lo_n == hi_n`: the tangent, exact at `fz_n` only).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceLine {
    pub force_n: f64,
    /// dF/dFz, N per N
    pub slope: f64,
    pub fz_n: f64,
    pub lo_n: f64,
    pub hi_n: f64,
    /// the point was clamped into a table
    pub clamped: bool,
}

impl ForceLine {
    /// A lifted wheel (load `fz_n` <= 0): no force while the load stays <= 0.
    pub fn lifted(fz_n: f64) -> ForceLine {
        ForceLine {
            force_n: 0.0,
            slope: 0.0,
            fz_n,
            lo_n: f64::NEG_INFINITY,
            hi_n: 0.0,
            clamped: false,
        }
    }
    /// Whether the line is exact at load `fz_n`.
    #[inline]
    pub fn covers(&self, fz_n: f64) -> bool {
        self.lo_n <= fz_n && fz_n <= self.hi_n
    }
    /// The force on the line at load `fz_n`.
    #[inline]
    pub fn at(&self, fz_n: f64) -> f64 {
        self.force_n + self.slope * (fz_n - self.fz_n)
    }
    #[inline]
    fn scaled(self, k: f64) -> ForceLine {
        ForceLine {
            force_n: self.force_n * k,
            slope: self.slope * k,
            ..self
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum SlipMode {
    Symmetric,
    OddPart,
    AsPrinted,
}

/// A table look-up with the slip angle fixed (from `TyreTable::at_slip`).
#[derive(Clone, Copy, Debug)]
pub struct TableSlip {
    /// the slip angle clamped into the table, degrees
    slip_deg: f64,
    at: (usize, f64),
    neg_at: (usize, f64),
    mode: SlipMode,
    clamped: bool,
}

impl TableSlip {
    /// Self-aligning moment of one tyre at load `fz_n`, N m (0 without a moment table), with
    /// the slip brackets of the force look-up; same symmetry and light-load rules as the force.
    #[inline]
    pub fn moment_nm(&self, t: &TyreTable, fz_n: f64) -> f64 {
        match &t.moment {
            Some((mv, odd)) => {
                self.lookup::<false>(t, mv, odd.as_ref(), false, fz_n)
                    .force_n
            }
            None => 0.0,
        }
    }

    /// Force of one tyre at load `fz_n` (N) and whether the point was clamped into `t`, the
    /// table this section was taken from.
    #[inline]
    pub fn force_n(&self, t: &TyreTable, fz_n: f64) -> (f64, bool) {
        let l = self.force_at::<false>(t, fz_n);
        (l.force_n, l.clamped)
    }

    /// The force at load `fz_n` with the straight line it lies on (see `ForceLine`).
    #[inline]
    pub fn force_line(&self, t: &TyreTable, fz_n: f64) -> ForceLine {
        self.force_at::<true>(t, fz_n)
    }

    #[inline(always)]
    fn force_at<const LINE: bool>(&self, t: &TyreTable, fz_n: f64) -> ForceLine {
        let per_deg = t.quantity == TableQuantity::CorneringStiffnessNPerDeg;
        let mut l = self.lookup::<LINE>(t, &t.grid, t.sym_values.as_ref(), per_deg, fz_n);
        l.clamped |= self.clamped;
        l
    }

    /// One quantity of table `t` (its `grid`, and `sym`, its odd or even part on a symmetric
    /// slip grid) at this slip and load `fz_n`; `per_deg`: the values are per degree of slip.
    #[inline(always)]
    fn lookup<const LINE: bool>(
        &self,
        t: &TyreTable,
        grid: &Grid,
        sym: Option<&Grid>,
        per_deg: bool,
        fz_n: f64,
    ) -> ForceLine {
        let s = self.slip_deg;
        let l = match (self.mode, sym) {
            (SlipMode::Symmetric, Some(sym)) => {
                let l = interp_load_line::<LINE>(sym, t, self.at, fz_n);
                if per_deg {
                    l.scaled(s)
                } else if s < 0.0 {
                    l.scaled(-1.0)
                } else {
                    l
                }
            }
            (SlipMode::OddPart, _) => {
                // the two look-ups share the load bracket, so their half difference is one line
                let p = interp_load_line::<LINE>(grid, t, self.at, fz_n);
                let n = interp_load_line::<LINE>(grid, t, self.neg_at, fz_n);
                let (p, n) = if per_deg {
                    (p.scaled(s), n.scaled(-s))
                } else {
                    (p, n)
                };
                ForceLine {
                    force_n: 0.5 * (p.force_n - n.force_n),
                    slope: 0.5 * (p.slope - n.slope),
                    clamped: p.clamped || n.clamped,
                    ..p
                }
            }
            _ => {
                let l = interp_load_line::<LINE>(grid, t, self.at, fz_n);
                if per_deg {
                    l.scaled(s)
                } else {
                    l
                }
            }
        };
        // below the lightest tabulated load the value falls linearly to zero with the load (a
        // lifting wheel); clamping at the lightest row would make it jump to 0 at lift-off
        let fz_min = t.load_n[0];
        if fz_n < fz_min {
            let k = l.force_n / fz_min;
            let lifted = fz_n < 0.0;
            ForceLine {
                force_n: k * fz_n.max(0.0),
                slope: if lifted { 0.0 } else { k },
                lo_n: if lifted { f64::NEG_INFINITY } else { 0.0 },
                hi_n: if lifted { 0.0 } else { fz_min },
                ..l
            }
        } else {
            l
        }
    }
}

/// The odd (`s` = -1) or even (`s` = 1) part in the slip of `rows` (one row per load) on a slip
/// grid symmetric about 0: (T(a) + s T(-a)) / 2.
fn symmetric_part(rows: &[Vec<f64>], s: f64) -> Grid {
    let parts: Vec<Vec<f64>> = rows
        .iter()
        .map(|r| {
            let n = r.len();
            (0..n).map(|j| 0.5 * (r[j] + s * r[n - 1 - j])).collect()
        })
        .collect();
    Grid::from_rows(&parts)
}

/// What a bracket needs of a sorted grid besides its points.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Spacing {
    /// (n - 1) / (last - first): multiplies x - first into a first guess of the bracket index
    pub(super) scale: f64,
    /// 1 / (v[i+1] - v[i]) of every interval
    pub(super) inv_width: Vec<f64>,
}

impl Spacing {
    fn of(v: &[f64]) -> Spacing {
        Spacing {
            scale: match v {
                [a, .., b] if b > a => (v.len() - 1) as f64 / (b - a),
                _ => 0.0,
            },
            inv_width: v.windows(2).map(|w| 1.0 / (w[1] - w[0])).collect(),
        }
    }
}

/// Index i, fraction t in [0,1] and whether x was clamped, for x within sorted `v`
/// (`sp` its `Spacing`).
#[inline(always)]
fn bracket(v: &[f64], sp: &Spacing, x: f64) -> (usize, f64, bool) {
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
    // v[0] < x < v[n-1] here
    let (i, t) = segment(v, sp, x);
    (i, t, false)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tyre::{MagicFormula, SlipCurve};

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
            aligning_moment_nm: Some(vec![vec![3.0, 0.5, -2.0], vec![5.0, 1.0, -4.0]]),
        };
        TyreTable::from_file(&f, true).unwrap()
    }

    /// `segment` finds the interval a search finds (the last v[i] <= x, at most n - 2), with the
    /// fraction through it, on uniform, nearly uniform, uneven and two-point grids, at every
    /// grid point, the floats either side of it, between points, at the ends and for NaN.
    #[test]
    fn segment_is_the_searched_interval() {
        let grids: [Vec<f64>; 5] = [
            (-10..=10).map(f64::from).collect(),
            (0..=16).map(|i| -8.0 + 0.5 * f64::from(i)).collect(),
            // tenths: not representable, so the guess from the spacing can miss by one
            (0..=30).map(|i| -1.5 + 0.1 * f64::from(i)).collect(),
            vec![-10.0, -4.0, -3.5, -1.0, 0.0, 0.25, 2.0, 9.0, 10.0],
            vec![1.0, 3.0],
        ];
        for v in &grids {
            let sp = Spacing::of(v);
            let n = v.len();
            let mut xs = vec![f64::NAN];
            for w in v.windows(2) {
                for x in [w[0], w[0].next_up(), w[1].next_down(), 0.5 * (w[0] + w[1])] {
                    xs.push(x);
                }
                xs.extend((1..10).map(|k| w[0] + (w[1] - w[0]) * f64::from(k) / 10.0));
            }
            xs.push(v[n - 1]);
            for x in xs {
                let (i, t) = segment(v, &sp, x);
                let want = if x.is_nan() {
                    0
                } else {
                    v.partition_point(|&g| g <= x).saturating_sub(1).min(n - 2)
                };
                assert_eq!(i, want, "grid {v:?}, x = {x:e}");
                if !x.is_nan() {
                    assert_eq!(t, (x - v[i]) * sp.inv_width[i], "x = {x:e}");
                    assert!((0.0..=1.0 + 1e-15).contains(&t), "x = {x:e}: t = {t}");
                }
            }
        }
    }

    /// On grids symmetric about 0 (integer degrees, an even number of points without 0,
    /// tenths, uneven spacing), `segment_of_magnitude` finds the interval `segment` finds at
    /// the clamped magnitude, for slips inside, on, beside and beyond the grid, +-0 and +-inf.
    #[test]
    fn segment_of_magnitude_is_segment_at_the_clamped_magnitude() {
        let grids: [Vec<f64>; 5] = [
            (-10..=10).map(f64::from).collect(),
            (0..8).map(|i| -3.5 + f64::from(i)).collect(),
            (0..=30).map(|i| 0.1 * f64::from(i - 15)).collect(),
            vec![-9.0, -2.0, -0.5, 0.0, 0.5, 2.0, 9.0],
            vec![-1.0, 1.0],
        ];
        for v in &grids {
            let (sp, n) = (Spacing::of(v), v.len());
            assert!((0..n).all(|i| v[i] == -v[n - 1 - i]), "{v:?} is symmetric");
            let (lo, hi) = (v[0], v[n - 1]);
            let mut xs = vec![
                0.0,
                -0.0,
                f64::INFINITY,
                f64::NEG_INFINITY,
                2.0 * hi,
                -3.0 * hi,
            ];
            for &g in v {
                xs.extend([g, g.next_up(), g.next_down()]);
            }
            for w in v.windows(2) {
                xs.extend((1..10).map(|k| w[0] + (w[1] - w[0]) * f64::from(k) / 10.0));
            }
            for x in xs {
                let a = x.clamp(lo, hi).abs();
                assert_eq!(
                    segment_of_magnitude(v, &sp, x, a),
                    segment(v, &sp, a).0,
                    "grid {v:?}, x = {x:e}"
                );
            }
        }
    }

    /// `lines_of` is the linear interpolation between the grid's values: at the points and
    /// between them, to rounding (relative to the values' size).
    #[test]
    fn lines_of_is_the_interpolation() {
        let v: Vec<f64> = (0..=30).map(|i| 0.1 * f64::from(i - 15)).collect();
        let u = [-10.0, -4.0, -3.5, -1.0, 0.0, 0.25, 2.0, 9.0, 10.0];
        for grid in [&v[..], &u[..]] {
            let sp = Spacing::of(grid);
            let values: Vec<f64> = grid
                .iter()
                .map(|g| 1500.0 * (0.3 * g).sin() + 7.0)
                .collect();
            let size = values.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let lines = lines_of(&values, grid, &sp);
            assert_eq!(lines.len(), grid.len() - 1);
            for (j, w) in grid.windows(2).enumerate() {
                let [c0, c1] = lines[j];
                for k in 0..=10 {
                    let t = f64::from(k) / 10.0;
                    let x = if k == 10 {
                        w[1]
                    } else {
                        w[0] + (w[1] - w[0]) * t
                    };
                    let t = (x - w[0]) / (w[1] - w[0]);
                    let want = values[j] * (1.0 - t) + values[j + 1] * t;
                    let got = c0 + c1 * x;
                    assert!(
                        (got - want).abs() <= 1e-14 * size,
                        "interval {j}, x = {x}: {got} vs {want}"
                    );
                }
            }
        }
    }

    /// A table reduced to one load gives the full table's force and moment at that load (to
    /// rounding), with its clamping, and so does its `SlipCurve`, for loads inside, below and above the table, in all three
    /// slip modes (symmetric odd part, odd part on an asymmetric grid, as printed).
    #[test]
    fn reduced_to_one_load_matches_the_full_table() {
        let sym = table();
        let mut f = TyreTableFile {
            name: "a".into(),
            notes: String::new(),
            quantity: TableQuantity::CorneringStiffnessNPerDeg,
            slip_deg: vec![-3.0, 0.5, 2.0, 6.0],
            load: vec![100.0, 200.0, 400.0],
            load_unit: "n".into(),
            force_sign: 1.0,
            values: vec![
                vec![9.0, 10.0, 9.5, 8.0],
                vec![15.0, 17.0, 16.0, 13.0],
                vec![22.0, 25.0, 24.0, 19.0],
            ],
            aligning_moment_nm: None,
        };
        let odd = TyreTable::from_file(&f, true).unwrap();
        f.quantity = TableQuantity::LateralForceN;
        let printed = TyreTable::from_file(&f, false).unwrap();
        for t in [&sym, &odd, &printed] {
            for fz in [60.0, 100.0, 137.0, 200.0, 333.0, 450.0] {
                let r = t.at_load(fz);
                for k in 0..=80 {
                    let slip = -8.0 + 0.2 * k as f64;
                    let (a, ca) = t.lateral_force_n(slip, fz);
                    let (b, cb) = r.lateral_force_n(slip, fz);
                    assert!(
                        (a - b).abs() <= 1e-12 * (1.0 + a.abs()),
                        "{} fz {fz} slip {slip}: {a} vs {b}",
                        t.name
                    );
                    assert_eq!(ca, cb, "{} fz {fz} slip {slip}: clamped", t.name);
                    let (ma, mb) = (
                        t.at_slip(slip).moment_nm(t, fz),
                        r.at_slip(slip).moment_nm(&r, fz),
                    );
                    assert!((ma - mb).abs() <= 1e-12 * (1.0 + ma.abs()));
                    // the curve the 2DOF model uses gives the reduced table's values (to
                    // rounding: its intervals are lines, see `lines_of`) and clamps alike
                    let p = SlipCurve::new(t, fz).at(slip);
                    assert!(
                        (p.force_n - b).abs() <= 1e-12 * (1.0 + b.abs()),
                        "{} fz {fz} slip {slip}: {} vs {b}",
                        t.name,
                        p.force_n
                    );
                    assert_eq!(p.clamped, cb, "{} fz {fz} slip {slip}: clamped", t.name);
                    assert!(
                        (p.moment_nm - mb).abs() <= 1e-12 * (1.0 + mb.abs()),
                        "{} fz {fz} slip {slip}: moment",
                        t.name
                    );
                }
            }
        }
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
    fn aligning_moment_odd_part_mirrors_with_the_force() {
        let t = table();
        let m = |a: f64, fz: f64| t.at_slip(a).moment_nm(&t, fz);
        // mirrored with force_sign -1: rows [-3, -0.5, 2] and [-5, -1, 4]; odd part at 2 deg:
        // (2 - (-3)) / 2 = 2.5 and (4 - (-5)) / 2 = 4.5
        assert!((m(2.0, 100.0) - 2.5).abs() < 1e-12);
        assert!((m(2.0, 150.0) - 3.5).abs() < 1e-12);
        assert_eq!(m(-1.3, 170.0), -m(1.3, 170.0));
        assert_eq!(m(0.0, 170.0), 0.0);
        // below the lightest load it falls to zero with the load, like the force
        assert!((m(2.0, 50.0) - 1.25).abs() < 1e-12);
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
