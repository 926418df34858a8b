//! A table reduced to one wheel load: the 2DOF car's tyres, whose loads never change.

use super::table::{
    lines_of, segment, segment_of_magnitude, Grid, SlipMode, Spacing, TableQuantity, TyreTable,
};

/// A tyre table reduced to one wheel load (`TyreTable::at_load`): force and aligning moment as
/// functions of the slip alone, for a model whose wheel loads never change (2DOF). A look-up
/// gives the reduced table's values to rounding (the same brackets and symmetry rules,
/// `SlipCurve::at` mirrors `TableSlip::lookup` for one load; each interval is held as its line,
/// `lines_of`) without the general look-up's load part and its dispatch, which makes a 2DOF
/// path run 28 % cheaper in instructions; the reference is `TyreTable`'s look-up; tests:
/// `reduced_to_one_load_matches_the_full_table`.
#[derive(Clone, Debug, PartialEq)]
pub struct SlipCurve {
    /// the table's slip grid, degrees, and its spacing
    slip_deg: Vec<f64>,
    slip_spacing: Spacing,
    /// the grid's first and last slip, degrees (read at every look-up)
    slip_range_deg: (f64, f64),
    mode: SlipMode,
    /// the values are cornering stiffness per degree (times the slip gives the force)
    per_deg: bool,
    /// the values on the slip grid at the load (in `Symmetric` mode the odd (force) or even
    /// (cornering stiffness) part, otherwise the table as printed), as the line
    /// `[intercept, slope]` of each interval (`lines_of`)
    force: Vec<[f64; 2]>,
    /// the aligning moment likewise (its odd part in `Symmetric` mode); None without one
    moment: Option<Vec<[f64; 2]>>,
    /// the load lies outside the original table: every look-up reports clamping
    load_clamped: bool,
    load_n: f64,
}

/// A `SlipCurve` look-up: one tyre's force and aligning moment (0 without a moment table).
#[derive(Clone, Copy, Debug)]
pub struct CurvePoint {
    pub force_n: f64,
    pub moment_nm: f64,
    /// the slip (or the table's load) was clamped into the table
    pub clamped: bool,
    /// the wheel load the curve holds, N
    pub fz_n: f64,
}

impl SlipCurve {
    /// The curve of `table` at wheel load `fz_n`, N.
    pub fn new(table: &TyreTable, fz_n: f64) -> SlipCurve {
        let t = table.at_load(fz_n);
        let mode = if t.sym_values.is_some() {
            SlipMode::Symmetric
        } else if t.odd_part {
            SlipMode::OddPart
        } else {
            SlipMode::AsPrinted
        };
        let row = |g: &Grid| lines_of(&g.data[..t.slip_deg.len()], &t.slip_deg, &t.slip_spacing);
        SlipCurve {
            force: row(t.sym_values.as_ref().unwrap_or(&t.grid)),
            // on a symmetric grid the odd part of the moment exists with the force's
            moment: t
                .moment
                .as_ref()
                .map(|(mv, odd)| row(odd.as_ref().unwrap_or(mv))),
            per_deg: t.quantity == TableQuantity::CorneringStiffnessNPerDeg,
            slip_spacing: t.slip_spacing.clone(),
            mode,
            load_clamped: t.load_clamped,
            load_n: t.load_n[0],
            slip_range_deg: (t.slip_deg[0], t.slip_deg[t.slip_deg.len() - 1]),
            slip_deg: t.slip_deg,
        }
    }

    /// The wheel load the curve holds, N.
    pub fn load_n(&self) -> f64 {
        self.load_n
    }

    pub fn has_moment(&self) -> bool {
        self.moment.is_some()
    }

    /// `at`, not inlined: for the general look-up path (`Tyre::at_slip`), where inlining it
    /// would grow the 4DOF right-hand side that never takes it (the 2DOF model calls `at`).
    #[inline(never)]
    pub fn at_outlined(&self, slip_deg: f64) -> CurvePoint {
        self.at(slip_deg)
    }

    /// Force and moment at slip `slip_deg`: `TableSlip`'s look-up on a table of one load,
    /// written out (its brackets and symmetry rules; its interpolation to rounding).
    #[inline(always)]
    pub fn at(&self, slip_deg: f64) -> CurvePoint {
        let g = &self.slip_deg;
        let (lo, hi) = self.slip_range_deg;
        let s = slip_deg.clamp(lo, hi);
        let mut clamped = s != slip_deg || self.load_clamped;
        // the interval's line at x: one product and one sum after the index, where the
        // interpolation between the interval's ends waits for its fraction (x - v[j]) / width
        // (the look-up is on the chain from one solver stage to the next: see `lines_of`)
        let lerp = |v: &[[f64; 2]], (j, x): (usize, f64)| v[j][0] + v[j][1] * x;
        let scaled = |v: f64, by: f64| if self.per_deg { v * by } else { v };
        let (force_n, moment_nm) = match self.mode {
            SlipMode::Symmetric => {
                // looked up at |slip| and signed, so left and right mirror exactly
                let a = s.abs();
                let at = (segment_of_magnitude(g, &self.slip_spacing, slip_deg, a), a);
                let signed = |v: f64| if s < 0.0 { -v } else { v };
                let f = lerp(&self.force, at);
                (
                    if self.per_deg { f * s } else { signed(f) },
                    self.moment.as_ref().map_or(0.0, |m| signed(lerp(m, at))),
                )
            }
            SlipMode::OddPart => {
                // the half difference of the look-ups at s and -s
                let neg = (-s).clamp(lo, hi);
                clamped |= neg != -s;
                let (at, neg_at) = (
                    (segment(g, &self.slip_spacing, s).0, s),
                    (segment(g, &self.slip_spacing, neg).0, neg),
                );
                let f = 0.5
                    * (scaled(lerp(&self.force, at), s) - scaled(lerp(&self.force, neg_at), -s));
                let m = self
                    .moment
                    .as_ref()
                    .map_or(0.0, |m| 0.5 * (lerp(m, at) - lerp(m, neg_at)));
                (f, m)
            }
            SlipMode::AsPrinted => {
                let at = (segment(g, &self.slip_spacing, s).0, s);
                (
                    scaled(lerp(&self.force, at), s),
                    self.moment.as_ref().map_or(0.0, |m| lerp(m, at)),
                )
            }
        };
        CurvePoint {
            force_n,
            moment_nm,
            clamped,
            fz_n: self.load_n,
        }
    }
}
