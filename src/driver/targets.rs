//! Target points and the Fuzzy Pilot's geometric inputs (thesis 5.3.1-5.3.2, eqs 5.4-5.7).
//!
//! All angles in degrees at this edge (the fuzzy systems are written in degrees); positions in
//! metres, earth-fixed; yaw `psi_rad` positive to the left.

use crate::math as m;

/// Target `(x, y)` in body axes of a car at `(x_m, y_m)` with yaw `psi_rad` (5.4, 5.5).
#[inline]
pub fn to_body(p: [f64; 2], x_m: f64, y_m: f64, psi_rad: f64) -> (f64, f64) {
    to_body_at(p, x_m, y_m, m::sin_cos(psi_rad))
}

/// `to_body` with the yaw given by its (sine, cosine).
#[inline]
fn to_body_at(p: [f64; 2], x_m: f64, y_m: f64, (s, c): (f64, f64)) -> (f64, f64) {
    let (dx, dy) = (p[0] - x_m, p[1] - y_m);
    (dx * c + dy * s, dy * c - dx * s)
}

/// Wraps an angle in degrees to (-180, 180].
#[inline]
pub fn wrap_deg(a: f64) -> f64 {
    // `%` is a call to fmod (~35 instructions), and the error angles are nearly always within
    // one turn, where it returns `a` itself (-0 included; NaN takes the call)
    let mut w = if a.abs() < 360.0 { a } else { a % 360.0 };
    if w > 180.0 {
        w -= 360.0;
    } else if w <= -180.0 {
        w += 360.0;
    }
    w
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PilotInputs {
    pub error1_deg: f64,
    pub error2_deg: f64,
    pub distance_m: f64,
    /// x' of the first target (negative = passed)
    pub x1_body_m: f64,
}

/// Error1, Error2 and Distance for the first target `points[k]`; the second target is
/// `points[k+1]`, or for the last target the continuation of the last segment (so the pilot
/// aims to pass straight through it).
pub fn pilot_inputs(
    points: &[[f64; 2]],
    k: usize,
    x_m: f64,
    y_m: f64,
    psi_rad: f64,
    wrap: bool,
    error2_sign: f64,
) -> PilotInputs {
    let yaw = m::sin_cos(psi_rad);
    pilot_inputs_at(points, k, x_m, y_m, yaw, wrap, error2_sign)
}

/// `pilot_inputs` with the yaw given by its (sine, cosine) (the simulation has them already).
pub fn pilot_inputs_at(
    points: &[[f64; 2]],
    k: usize,
    x_m: f64,
    y_m: f64,
    yaw_sin_cos: (f64, f64),
    wrap: bool,
    error2_sign: f64,
) -> PilotInputs {
    let p1 = points[k];
    let p2 = if k + 1 < points.len() {
        points[k + 1]
    } else {
        let p0 = points[k - 1];
        [2.0 * p1[0] - p0[0], 2.0 * p1[1] - p0[1]]
    };
    let (x1, y1) = to_body_at(p1, x_m, y_m, yaw_sin_cos);
    let (x2, y2) = to_body_at(p2, x_m, y_m, yaw_sin_cos);
    let e1 = m::atan2(y1, x1).to_degrees();
    let seg = m::atan2(y2 - y1, x2 - x1).to_degrees();
    let e2 = error2_sign * (e1 - seg);
    PilotInputs {
        error1_deg: e1,
        error2_deg: if wrap { wrap_deg(e2) } else { e2 },
        distance_m: m::hypot(x1, y1),
        x1_body_m: x1,
    }
}

/// Square of the shortest distance from point `q` to the segment `a`-`b` (the callers compare
/// squares and take one root at the end).
pub fn point_segment_distance_sq(q: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let t = if l2 > 0.0 {
        (((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    m::sq(q[0] - a[0] - t * dx) + m::sq(q[1] - a[1] - t * dy)
}

#[cfg(test)]
mod tests {
    use super::*;
    const EPS: f64 = 1e-12;

    #[test]
    fn body_axes_hand_computed() {
        // car at (10, 5) heading 90 deg (along +Y): a point at (10, 15) is 10 m straight ahead
        let (x, y) = to_body([10.0, 15.0], 10.0, 5.0, std::f64::consts::FRAC_PI_2);
        assert!((x - 10.0).abs() < EPS && y.abs() < EPS);
        // and (0, 5) is 10 m to its left
        let (x, y) = to_body([0.0, 5.0], 10.0, 5.0, std::f64::consts::FRAC_PI_2);
        assert!(x.abs() < EPS && (y - 10.0).abs() < EPS);
    }

    #[test]
    fn four_quadrants_and_wrap() {
        let pts = |p: [f64; 2]| vec![[0.0, 0.0], p, [p[0] * 2.0, p[1] * 2.0]];
        for (p, e1) in [
            ([10.0, 10.0], 45.0),
            ([-10.0, 10.0], 135.0),
            ([-10.0, -10.0], -135.0),
            ([10.0, -10.0], -45.0),
        ] {
            let r = pilot_inputs(&pts(p), 1, 0.0, 0.0, 0.0, true, 1.0);
            assert!((r.error1_deg - e1).abs() < 1e-9, "{p:?}: {}", r.error1_deg);
            // second target straight on: Error2 = 0
            assert!(r.error2_deg.abs() < 1e-9);
            assert!((r.distance_m - 200f64.sqrt()).abs() < 1e-9);
        }
        // first target ahead-left at 170 deg, next segment pointing at -170 deg: raw Error2 = 340 -> -20
        let a = 170f64.to_radians();
        let p1 = [10.0 * a.cos(), 10.0 * a.sin()];
        let b = (-170f64).to_radians();
        let p2 = [p1[0] + 5.0 * b.cos(), p1[1] + 5.0 * b.sin()];
        let r = pilot_inputs(&[[0.0, 0.0], p1, p2], 1, 0.0, 0.0, 0.0, true, 1.0);
        assert!((r.error2_deg + 20.0).abs() < 1e-9, "{}", r.error2_deg);
        let r = pilot_inputs(&[[0.0, 0.0], p1, p2], 1, 0.0, 0.0, 0.0, false, 1.0);
        assert!((r.error2_deg - 340.0).abs() < 1e-9);
        assert_eq!(wrap_deg(180.0), 180.0);
        assert_eq!(wrap_deg(-180.0), 180.0);
        assert_eq!(wrap_deg(540.0), 180.0);
    }

    /// The shortcut inside one turn gives what the remainder gives, at and around +-360 and 0.
    #[test]
    fn wrap_deg_is_the_remainder_wrapped() {
        let reference = |a: f64| {
            let w = a % 360.0;
            if w > 180.0 {
                w - 360.0
            } else if w <= -180.0 {
                w + 360.0
            } else {
                w
            }
        };
        let mut angles = vec![0.0, -0.0, 180.0, -180.0, 359.0, 720.5, -1e6, f64::INFINITY];
        for a in [360.0f64, -360.0, 180.0, -180.0] {
            angles.extend([a, a.next_up(), a.next_down()]);
        }
        angles.extend((-2000..=2000).map(|i| f64::from(i) * 0.37));
        for a in angles {
            let (got, want) = (wrap_deg(a), reference(a));
            assert!(
                got.to_bits() == want.to_bits() || got.is_nan() && want.is_nan(),
                "{a}"
            );
        }
        assert!(wrap_deg(f64::NAN).is_nan());
    }

    #[test]
    fn error2_sign_of_a_left_turn_after_the_target() {
        // heading +x, target 1 straight ahead at (10,0), target 2 up-left at (20,10): the path
        // turns left by 45 deg after the target -> Error1 = 0, Error2 = 0 - 45 = -45
        let r = pilot_inputs(
            &[[0.0, 0.0], [10.0, 0.0], [20.0, 10.0]],
            1,
            0.0,
            0.0,
            0.0,
            true,
            1.0,
        );
        assert!(r.error1_deg.abs() < 1e-12 && (r.error2_deg + 45.0).abs() < 1e-9);
    }
}
