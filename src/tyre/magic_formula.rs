//! The Pacejka Magic Formula for the lateral force.

use crate::math as m;
use serde::{Deserialize, Serialize};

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
        self.peak_n(fz_n) * self.shape(slip_rad)
    }

    /// sin(C atan(B a - E (B a - atan(B a)))): the part that depends on the slip only
    pub fn shape(&self, slip_rad: f64) -> f64 {
        let ba = self.b * slip_rad;
        m::sin(self.c * m::atan(ba - self.e * (ba - m::atan(ba))))
    }

    /// D, the peak force, N
    pub fn peak_n(&self, fz_n: f64) -> f64 {
        self.mu
            * fz_n
            * (1.0 + self.load_sensitivity * (fz_n - self.fz_nominal_n) / self.fz_nominal_n)
    }

    /// dD/dFz
    pub fn peak_slope(&self, fz_n: f64) -> f64 {
        self.mu
            * (1.0 + self.load_sensitivity * (2.0 * fz_n - self.fz_nominal_n) / self.fz_nominal_n)
    }
}
