//! Resolved vehicle parameters in SI units, and the derived quantities of the suspension
//! (thesis 6.5, 6.14, 6.15, Tables 6.1/6.3) and of brakes and traction (3.4-3.7, 7.1, 7.2).
use crate::math as m;
use crate::tyre::{Tyre, G_MPS2};

/// Roll stiffness and damping of one axle, derived from springs, dampers and motion ratios.
#[derive(Clone, Debug, PartialEq)]
pub struct AxleRoll {
    pub stiffness_nm_per_rad: f64,
    pub damping_nms_per_rad: f64,
}

/// How the rear axle's roll stiffness and damping depend on the roll angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RearRollLaw {
    /// constant: `Vehicle::roll_rear`
    Constant,
    /// the ch. 4.3 code (seed 927-931), with its roll-angle-dependent motion ratios of the rear
    /// mechanism: K = 2 Ks (phi^2 / (1.6158 phi^2 + 0.387))^2,
    /// C = 2 c (phi / (1.6158 phi^2 + 0.387))^2 + 2 c_aux (phi / (3.8788 phi^2 + 0.2574))^2,
    /// phi in rad. Both vanish at zero roll: the mechanism only takes load as the body rolls.
    Ch43 {
        spring_n_per_m: f64,
        damper_ns_per_m: f64,
        aux_damper_ns_per_m: f64,
    },
}

/// How the rear-wheel-drive force is made (thesis 3.6-3.7 or 7.1-7.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DriveModel {
    /// F = drive_gain_nm * throttle / wheel_radius (3.6, 3.7)
    Gain { drive_gain_nm: f64 },
    /// F = throttle * F_max, F_max of a rear-wheel-drive car (7.1)
    TractionLimit,
}

/// The pitch and heave suspension of the 6DOF model: each axle's vertical stiffness and
/// damping at the wheels, and the share of the longitudinal load transfer its links carry.
#[derive(Clone, Debug, PartialEq)]
pub struct PitchSuspension {
    /// pitch moment of inertia of the sprung mass, kg m^2
    pub iyy_kgm2: f64,
    /// vertical stiffness of the front and rear axle (both wheels), N/m
    pub ride_rate_n_per_m: [f64; 2],
    /// vertical damping of the front and rear axle (both wheels), N s/m
    pub ride_damping_ns_per_m: [f64; 2],
    /// share (0..1) of the sprung mass's load transfer under braking that the links carry
    /// instead of the springs
    pub anti_dive: f64,
    /// the same under traction
    pub anti_squat: f64,
    /// the body neither pitches nor heaves: the whole longitudinal load transfer is immediate
    pub rigid: bool,
}

/// The wheels' spin as states: slip ratios, and brake and drive torques on the wheels.
#[derive(Clone, Debug, PartialEq)]
pub struct WheelSpin {
    /// rotational inertia of one wheel, kg m^2
    pub wheel_inertia_kgm2: f64,
    /// longitudinal slip stiffness per unit load, 1 per unit slip ratio: dFx/dkappa = this * Fz
    pub slip_stiffness_per_load: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Vehicle {
    pub mass_kg: f64,
    pub izz_kgm2: f64,
    pub ixx_kgm2: f64,
    pub a_m: f64,
    pub b_m: f64,
    pub track_front_m: f64,
    pub track_rear_m: f64,
    pub cg_height_m: f64,
    pub roll_centre_front_m: f64,
    pub roll_centre_rear_m: f64,
    pub unsprung_mass_front_kg: f64,
    pub unsprung_mass_rear_kg: f64,
    pub unsprung_cg_height_m: f64,
    pub steering_ratio: f64,
    pub tyre: Tyre,
    pub roll_front: AxleRoll,
    pub roll_rear: AxleRoll,
    pub rear_roll_law: RearRollLaw,
    pub wheel_radius_m: f64,
    /// brake torque per unit line pressure, N m per Pa (each wheel)
    pub brake_gain_nm_per_pa: f64,
    /// share of a common brake pressure that acts on the front wheels' torque (0..1), 0.5 = equal
    pub brake_balance_front: f64,
    pub max_brake_pressure_pa: f64,
    pub drive: DriveModel,
    pub road_friction: f64,
    pub rolling_resistance_coeff: f64,
    /// aerodynamic drag: F = 0.5 * rho * CdA * U^2 with rho = 1.2 kg/m^3
    pub drag_area_m2: f64,
    /// the friction ellipse limits lateral force by longitudinal force (off by default)
    pub friction_ellipse: bool,
    /// roll steer of the front and rear wheels, rad of road-wheel steer per rad of roll
    /// (positive = to the left for positive roll, which a left turn gives): a negative front or a
    /// positive rear value is roll understeer. 4DOF; 0 by default
    pub roll_steer: [f64; 2],
    /// camber of the front and rear wheels per rad of roll (camber positive = the top of the
    /// wheel leaning left); a wheel that leans with the body has -1. 4DOF; 0 by default
    pub camber_with_roll: [f64; 2],
    /// camber force coefficient per axle (both tyres), N/rad, force = coefficient * camber,
    /// to the side the wheel leans; 0 by default
    pub camber_stiffness_n_per_rad: [f64; 2],
    /// the 6DOF model's pitch and heave
    pub pitch: PitchSuspension,
    /// wheel spin (6DOF); None: brake and drive forces act on the tyres directly
    pub wheel_spin: Option<WheelSpin>,
}

impl Vehicle {
    pub fn wheelbase_m(&self) -> f64 {
        self.a_m + self.b_m
    }
    /// Static axle loads (front, rear), N.
    pub fn static_axle_loads_n(&self) -> (f64, f64) {
        let l = self.wheelbase_m();
        let w = self.mass_kg * G_MPS2;
        (w * self.b_m / l, w * self.a_m / l)
    }
    pub fn sprung_mass_kg(&self) -> f64 {
        self.mass_kg - self.unsprung_mass_front_kg - self.unsprung_mass_rear_kg
    }
    /// Sprung mass carried by each axle (front, rear), kg.
    pub fn sprung_axle_masses_kg(&self) -> (f64, f64) {
        let ms = self.sprung_mass_kg();
        let l = self.wheelbase_m();
        (ms * self.b_m / l, ms * self.a_m / l)
    }
    /// Height of the roll axis under the CG, m.
    pub fn roll_axis_height_at_cg_m(&self) -> f64 {
        let l = self.wheelbase_m();
        (self.roll_centre_front_m * self.b_m + self.roll_centre_rear_m * self.a_m) / l
    }
    /// d: CG height above the roll axis (roll moment arm), m.
    pub fn roll_arm_m(&self) -> f64 {
        self.cg_height_m - self.roll_axis_height_at_cg_m()
    }
    /// Height of the sprung mass's centre of gravity, m: the whole car's less the unsprung
    /// masses' share (m h = m_s h_s + m_u h_u).
    pub fn sprung_cg_height_m(&self) -> f64 {
        let mu = self.unsprung_mass_front_kg + self.unsprung_mass_rear_kg;
        (self.mass_kg * self.cg_height_m - mu * self.unsprung_cg_height_m) / self.sprung_mass_kg()
    }
    pub fn roll_stiffness_total_nm_per_rad(&self) -> f64 {
        self.roll_front.stiffness_nm_per_rad + self.roll_rear.stiffness_nm_per_rad
    }
    /// Rear roll stiffness (N m/rad) and damping (N m s/rad) at roll angle `phi_rad`.
    #[inline]
    pub fn rear_roll_at(&self, phi_rad: f64) -> (f64, f64) {
        match self.rear_roll_law {
            RearRollLaw::Constant => (
                self.roll_rear.stiffness_nm_per_rad,
                self.roll_rear.damping_nms_per_rad,
            ),
            RearRollLaw::Ch43 {
                spring_n_per_m,
                damper_ns_per_m,
                aux_damper_ns_per_m,
            } => {
                let p2 = phi_rad * phi_rad;
                let d1 = 1.6158 * p2 + 0.387;
                let d2 = 3.8788 * p2 + 0.2574;
                (
                    2.0 * spring_n_per_m * m::sq(p2 / d1),
                    2.0 * damper_ns_per_m * m::sq(phi_rad / d1)
                        + 2.0 * aux_damper_ns_per_m * m::sq(phi_rad / d2),
                )
            }
        }
    }
    pub fn roll_damping_total_nms_per_rad(&self) -> f64 {
        self.roll_front.damping_nms_per_rad + self.roll_rear.damping_nms_per_rad
    }
    /// Brake force at one wheel, N, for line pressure `p_pa` (3.4, 3.5), pressure limited.
    pub fn brake_force_n(&self, p_pa: f64, front: bool) -> f64 {
        let p = p_pa.clamp(0.0, self.max_brake_pressure_pa);
        let share = if front {
            self.brake_balance_front
        } else {
            1.0 - self.brake_balance_front
        };
        // balance 0.5 -> gain as given at every wheel
        self.brake_gain_nm_per_pa * p * 2.0 * share / self.wheel_radius_m
    }
    /// Maximum traction force of a rear-wheel-drive car (7.1), N.
    pub fn max_traction_force_n(&self) -> f64 {
        let l = self.wheelbase_m();
        let w = self.mass_kg * G_MPS2;
        let mu = self.road_friction;
        mu * w * (self.a_m - self.rolling_resistance_coeff * self.cg_height_m)
            / l
            / (1.0 - mu * self.cg_height_m / l)
    }
    /// Total rear drive force, N, for throttle 0..1.
    pub fn drive_force_n(&self, throttle: f64) -> f64 {
        let th = throttle.clamp(0.0, 1.0);
        match self.drive {
            DriveModel::Gain { drive_gain_nm } => drive_gain_nm * th / self.wheel_radius_m,
            DriveModel::TractionLimit => th * self.max_traction_force_n(),
        }
    }
    /// Understeer gradient K (rad per m/s^2) of the linearised car at static loads:
    /// K = m/L * (b/Cf - a/Cr), Cf, Cr per axle.
    pub fn understeer_gradient_rad_per_mps2(&self) -> f64 {
        let (cf, cr) = self.axle_cornering_stiffness_n_per_rad();
        self.mass_kg / self.wheelbase_m() * (self.b_m / cf - self.a_m / cr)
    }
    /// The default lateral-acceleration limit of a speed plan, m/s²: 0.85 g times the lower
    /// axle's peak lateral friction (peak force over load at the static loads, slip 0-30 deg);
    /// 8 for a linear tyre, which has no peak.
    pub fn lateral_acc_limit_mps2(&self) -> f64 {
        use crate::tyre::Axle;
        if matches!(self.tyre, Tyre::Linear { .. }) {
            return 8.0;
        }
        let (wf, wr) = self.static_axle_loads_n();
        let peak = |axle: Axle, fz: f64| {
            (0..=300)
                .map(|i| {
                    let slip = (f64::from(i) * 0.1).to_radians();
                    self.tyre.wheel_force_n(axle, slip, fz).0.abs() / fz
                })
                .fold(0.0, f64::max)
        };
        let mu = peak(Axle::Front, wf / 2.0).min(peak(Axle::Rear, wr / 2.0));
        0.85 * G_MPS2 * mu
    }
    /// Axle cornering stiffness (both tyres) at static load, N/rad.
    pub fn axle_cornering_stiffness_n_per_rad(&self) -> (f64, f64) {
        use crate::tyre::Axle;
        let (wf, wr) = self.static_axle_loads_n();
        (
            2.0 * self
                .tyre
                .wheel_cornering_stiffness_n_per_rad(Axle::Front, wf / 2.0),
            2.0 * self
                .tyre
                .wheel_cornering_stiffness_n_per_rad(Axle::Rear, wr / 2.0),
        )
    }
}

/// Roll stiffness and damping of an axle from its suspension (6.5, 6.14, 6.15):
/// K_phi = coeff * K_spring + K_antiroll, C_phi = coeff * C_damper + aux_coeff * C_aux,
/// with coeff = track^2 / 2 (6.5, springs at the wheels) unless a motion-ratio coefficient
/// (2 n_phi^2, m^2, Tables 6.1/6.3) is given.
pub fn axle_roll(
    spring_n_per_m: f64,
    damper_ns_per_m: f64,
    coeff_m2: f64,
    anti_roll_nm_per_rad: f64,
    aux_damper_ns_per_m: f64,
    aux_coeff_m2: f64,
) -> AxleRoll {
    AxleRoll {
        stiffness_nm_per_rad: coeff_m2 * spring_n_per_m + anti_roll_nm_per_rad,
        damping_nms_per_rad: coeff_m2 * damper_ns_per_m + aux_coeff_m2 * aux_damper_ns_per_m,
    }
}

/// n_phi of the rear load-transfer rockers of ch. 6.6 (m): original, rocker A, rocker B.
pub fn rocker_n_phi_m(name: &str) -> Option<f64> {
    match name {
        "original" => Some(0.3537),
        "a" | "rocker-a" => Some(0.564),
        "b" | "rocker-b" => Some(0.716),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rockers' n_φ as ch. 6.6 prints them (seed 1899, 1936) and the factors it derives
    /// from them against the original 0.3537 m: 2.54 for rocker A and 4.096 for rocker B.
    /// Tolerance: n_φ printed to 3 digits (±0.0005) moves a factor by 2 n/n0² × 0.0005 (0.0045
    /// for A, 0.0057 for B), plus half the last printed digit of the factor.
    #[test]
    fn the_rockers_give_the_thesis_damping_factors() {
        let n = |r: &str| rocker_n_phi_m(r).unwrap();
        assert_eq!((n("original"), n("a"), n("b")), (0.3537, 0.564, 0.716));
        let n0 = n("original");
        for (r, printed, digit) in [("a", 2.54, 0.01), ("b", 4.096, 0.001)] {
            let tol = 2.0 * n(r) / (n0 * n0) * 0.0005 + digit / 2.0;
            let f = (n(r) / n0).powi(2);
            assert!((f - printed).abs() <= tol, "rocker {r}: {f} vs {printed}");
        }
        // Table 6.4 (seed 1952-1956): an original-design rate and its rocker A and B
        // equivalents, rate / factor; tolerance: the printed whole newton-seconds per metre and
        // n_phi's rounding (a relative 2 x 0.0005 / n)
        for (orig, a, b) in [
            (750.0, 295.0, 183.0),
            (1500.0, 589.0, 366.0),
            (3000.0, 1179.0, 732.0),
            (6000.0, 2358.0, 1464.0),
            (10000.0, 3930.0, 2441.0),
        ] {
            for (r, printed) in [("a", a), ("b", b)] {
                let ours = orig / (n(r) / n0).powi(2);
                let tol = 0.5 + printed * 2.0 * 0.0005 / n(r);
                assert!(
                    (ours - printed).abs() <= tol,
                    "{orig} as rocker {r}: {ours} vs {printed}"
                );
            }
        }
        assert_eq!(rocker_n_phi_m("rocker-b"), rocker_n_phi_m("b"));
        assert_eq!(rocker_n_phi_m("c"), None);
    }
}
