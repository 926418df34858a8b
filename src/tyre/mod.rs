//! Tyre lateral force models: linear (cornering stiffness per axle), tables interpolated
//! bilinearly like MATLAB's `interp2` (thesis 3.1-3.3, appendix A), and a Pacejka Magic Formula;
//! a table reduced to one load serves a car whose wheel loads never change.
//!
//! Sign convention (ISO, GUIDE): a positive slip angle gives a positive (leftward) force. Tables
//! printed with the opposite convention (Dunlop D8) are mirrored when loaded.

mod fixed_load;
mod magic_formula;
mod table;

pub use fixed_load::{CurvePoint, SlipCurve};
pub use magic_formula::MagicFormula;
use table::slope_at_zero_slip;
pub use table::{ForceLine, Grid, TableQuantity, TableSlip, TyreTable, TyreTableFile};

pub const G_MPS2: f64 = 9.81;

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
    /// tables reduced to fixed wheel loads (`Tyre::at_fixed_loads`), one curve per axle
    FixedLoad {
        front: SlipCurve,
        rear: SlipCurve,
    },
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axle {
    Front,
    Rear,
}

/// A wheel's slip fixed, its load not yet (from `Tyre::at_slip`).
#[derive(Clone, Copy, Debug)]
pub enum WheelSlip<'a> {
    /// linear tyre: the force does not depend on the load
    Force(f64),
    Table(&'a TyreTable, TableSlip),
    /// Magic Formula shape factor (times the peak force D(Fz))
    Shape(&'a MagicFormula, f64),
    /// a tyre at its fixed load: force and moment there (asked at another load, the same)
    Fixed(CurvePoint),
}

impl WheelSlip<'_> {
    /// Self-aligning moment of one tyre at load `fz_n`, N m (tables with moments only).
    #[inline]
    pub fn moment_nm(&self, fz_n: f64) -> f64 {
        match self {
            WheelSlip::Table(t, s) => s.moment_nm(t, fz_n),
            WheelSlip::Fixed(p) => {
                debug_assert_eq!(fz_n, p.fz_n, "a fixed-load tyre asked at another load");
                p.moment_nm
            }
            _ => 0.0,
        }
    }

    /// Force of one tyre at load `fz_n`, and whether the point was clamped into a table.
    #[inline]
    pub fn force_n(&self, fz_n: f64) -> (f64, bool) {
        match self {
            WheelSlip::Force(f) => (*f, false),
            WheelSlip::Table(t, s) => s.force_n(t, fz_n),
            WheelSlip::Shape(m, k) => (m.peak_n(fz_n.max(0.0)) * k, false),
            WheelSlip::Fixed(p) => {
                debug_assert_eq!(fz_n, p.fz_n, "a fixed-load tyre asked at another load");
                (p.force_n, p.clamped)
            }
        }
    }

    /// `force_n` with the line it lies on in the load (`ForceLine`). (Always inlined: it is in
    /// the load loop of the 4DOF and 6DOF models, each of which would otherwise call it.)
    #[inline(always)]
    pub fn force_line(&self, fz_n: f64) -> ForceLine {
        match self {
            WheelSlip::Force(f) => ForceLine {
                force_n: *f,
                slope: 0.0,
                fz_n,
                lo_n: f64::NEG_INFINITY,
                hi_n: f64::INFINITY,
                clamped: false,
            },
            WheelSlip::Table(t, s) => s.force_line(t, fz_n),
            // exact at the fixed load only (the models that solve for loads never hold one)
            WheelSlip::Fixed(p) => ForceLine {
                force_n: p.force_n,
                slope: 0.0,
                fz_n,
                lo_n: p.fz_n,
                hi_n: p.fz_n,
                clamped: p.clamped,
            },
            // D(Fz) is quadratic in the load: its tangent, exact at fz_n only
            WheelSlip::Shape(m, k) => {
                let fz = fz_n.max(0.0);
                ForceLine {
                    force_n: m.peak_n(fz) * k,
                    slope: if fz_n > 0.0 {
                        m.peak_slope(fz) * k
                    } else {
                        0.0
                    },
                    fz_n,
                    lo_n: fz_n,
                    hi_n: fz_n,
                    clamped: false,
                }
            }
        }
    }
}

impl Tyre {
    /// Lateral force of ONE tyre on `axle`, N, at slip `slip_rad` and load `fz_n`; the flag says
    /// whether the point fell outside a table and was clamped.
    #[inline]
    pub fn wheel_force_n(&self, axle: Axle, slip_rad: f64, fz_n: f64) -> (f64, bool) {
        self.at_slip(axle, slip_rad).force_n(fz_n)
    }

    /// Whether the tyres have aligning moments (a table with moments that the vehicle uses).
    #[inline]
    pub fn has_aligning_moment(&self) -> bool {
        match self {
            Tyre::Table { front, rear } => front.moment.is_some() || rear.moment.is_some(),
            Tyre::FixedLoad { front, rear } => front.has_moment() || rear.has_moment(),
            _ => false,
        }
    }

    /// This tyre with its tables reduced to fixed wheel loads (front, rear; N), for a model
    /// whose loads never change (see `TyreTable::at_load`); other kinds are returned as they are.
    pub fn at_fixed_loads(&self, front_n: f64, rear_n: f64) -> Tyre {
        match self {
            Tyre::Table { front, rear } => Tyre::FixedLoad {
                front: SlipCurve::new(front, front_n),
                rear: SlipCurve::new(rear, rear_n),
            },
            other => other.clone(),
        }
    }

    /// The slip-only part of `wheel_force_n`, for repeated look-ups at changing loads.
    #[inline]
    pub fn at_slip(&self, axle: Axle, slip_rad: f64) -> WheelSlip<'_> {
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
                WheelSlip::Force(0.5 * c * slip_rad)
            }
            Tyre::Table { front, rear } => {
                let t = if axle == Axle::Front { front } else { rear };
                WheelSlip::Table(t, t.at_slip(slip_rad.to_degrees()))
            }
            Tyre::Magic(m) => WheelSlip::Shape(m, m.shape(slip_rad)),
            Tyre::FixedLoad { front, rear } => WheelSlip::Fixed(
                (if axle == Axle::Front { front } else { rear }).at_outlined(slip_rad.to_degrees()),
            ),
        }
    }

    /// Cornering stiffness of one tyre (N/rad) at load `fz_n`, at zero slip.
    pub fn wheel_cornering_stiffness_n_per_rad(&self, axle: Axle, fz_n: f64) -> f64 {
        match self {
            Tyre::Table { front, rear } => {
                (if axle == Axle::Front { front } else { rear }).cornering_stiffness_n_per_rad(fz_n)
            }
            Tyre::FixedLoad { front, rear } => {
                let c = if axle == Axle::Front { front } else { rear };
                debug_assert_eq!(fz_n, c.load_n(), "a fixed-load tyre asked at another load");
                slope_at_zero_slip(|a| c.at(a).force_n)
            }
            _ => {
                let h = 1e-4;
                (self.wheel_force_n(axle, h, fz_n).0 - self.wheel_force_n(axle, -h, fz_n).0)
                    / (2.0 * h)
            }
        }
    }
}
