//! Membership functions with the exact semantics of MATLAB's Fuzzy Logic Toolbox
//! (trimf.m, trapmf.m, ... and fuzzy.c): degenerate parameters such as a shoulder with
//! `a == b` evaluate as MATLAB does, with no division by zero.

use crate::math::{exp, pow, sq};

/// One membership function (Mamdani) or output term (Sugeno `constant` / `linear`).
#[derive(Clone, Debug, PartialEq)]
pub enum MembershipFn {
    Tri {
        a: f64,
        b: f64,
        c: f64,
    },
    Trap {
        a: f64,
        b: f64,
        c: f64,
        d: f64,
    },
    Gauss {
        sigma: f64,
        c: f64,
    },
    Gauss2 {
        s1: f64,
        c1: f64,
        s2: f64,
        c2: f64,
    },
    Gbell {
        a: f64,
        b: f64,
        c: f64,
    },
    Sig {
        a: f64,
        c: f64,
    },
    Dsig {
        a1: f64,
        c1: f64,
        a2: f64,
        c2: f64,
    },
    Psig {
        a1: f64,
        c1: f64,
        a2: f64,
        c2: f64,
    },
    Pi {
        a: f64,
        b: f64,
        c: f64,
        d: f64,
    },
    S {
        a: f64,
        b: f64,
    },
    Z {
        a: f64,
        b: f64,
    },
    LinS {
        a: f64,
        b: f64,
    },
    LinZ {
        a: f64,
        b: f64,
    },
    /// Sugeno constant output.
    Constant {
        value: f64,
    },
    /// Sugeno linear output: `coeffs[0]*x1 + ... + coeffs[n-1]*xn + coeffs[n]`.
    Linear {
        coeffs: Vec<f64>,
    },
}

/// What a membership function's parameter is: where it sits on the variable's axis, how it
/// reacts when the axis is scaled, and whether the editor can drag it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamRole {
    /// a point on the axis (a break point or a centre): dragged, scales with the axis
    Position,
    /// a width or spread on the axis (gauss sigma, gbell a): scales with the axis
    Width,
    /// a pure number (gbell's exponent b): unchanged by scaling
    Shape,
    /// a slope per axis unit (sigmoids' a): divides by the axis scale
    Slope,
    /// a Sugeno output value (constant, or a linear term's coefficient): scales with the output
    Value,
}

impl ParamRole {
    pub fn name(self) -> &'static str {
        match self {
            ParamRole::Position => "position",
            ParamRole::Width => "width",
            ParamRole::Shape => "shape",
            ParamRole::Slope => "slope",
            ParamRole::Value => "value",
        }
    }
}

use ParamRole::{Position as P, Shape as H, Slope as L, Value as V, Width as W};

/// Every MATLAB type `MembershipFn::from_matlab` reads, with its parameters' roles (`linear`:
/// one Value per input plus the constant) and whether its break points are kept in increasing
/// order when edited or tuned.
pub const MF_TYPES: &[(&str, &[ParamRole], bool)] = &[
    ("trimf", &[P, P, P], true),
    ("trapmf", &[P, P, P, P], true),
    ("gaussmf", &[W, P], false),
    ("gauss2mf", &[W, P, W, P], false),
    ("gbellmf", &[W, H, P], false),
    ("sigmf", &[L, P], false),
    ("dsigmf", &[L, P, L, P], false),
    ("psigmf", &[L, P, L, P], false),
    ("pimf", &[P, P, P, P], true),
    ("smf", &[P, P], false),
    ("zmf", &[P, P], false),
    ("linsmf", &[P, P], false),
    ("linzmf", &[P, P], false),
    ("constant", &[V], false),
    ("linear", &[], false),
];

/// The roles of a type's parameters (`n_params` of them for `linear`), None for an unknown type.
pub fn param_roles(kind: &str, n_params: usize) -> Option<Vec<ParamRole>> {
    let (_, roles, _) = MF_TYPES.iter().find(|t| t.0 == kind)?;
    Some(if kind == "linear" {
        vec![ParamRole::Value; n_params]
    } else {
        roles.to_vec()
    })
}

/// Whether a type's parameters are break points kept in increasing order.
pub fn is_ordered(kind: &str) -> bool {
    MF_TYPES.iter().any(|t| t.0 == kind && t.2)
}

impl MembershipFn {
    /// The function on an axis scaled by `k` (> 0): μ'(k x) = μ(x) for a Mamdani term, the
    /// output times `k` for a Sugeno one.
    pub fn scaled(&self, k: f64) -> MembershipFn {
        let (kind, p) = self.to_matlab();
        let roles = param_roles(kind, p.len()).expect("a known type");
        let q: Vec<f64> = p
            .iter()
            .zip(&roles)
            .map(|(x, r)| match r {
                ParamRole::Position | ParamRole::Width | ParamRole::Value => x * k,
                ParamRole::Slope => x / k,
                ParamRole::Shape => *x,
            })
            .collect();
        let n_inputs = p.len().saturating_sub(1);
        MembershipFn::from_matlab(kind, &q, n_inputs).expect("scaling keeps a valid function")
    }
}

fn smf(x: f64, a: f64, b: f64) -> f64 {
    if a >= b {
        return if x >= (a + b) / 2.0 { 1.0 } else { 0.0 };
    }
    let m = (a + b) / 2.0;
    if x <= a {
        0.0
    } else if x <= m {
        2.0 * sq((x - a) / (b - a))
    } else if x <= b {
        1.0 - 2.0 * sq((b - x) / (b - a))
    } else {
        1.0
    }
}

fn zmf(x: f64, a: f64, b: f64) -> f64 {
    if a >= b {
        return if x <= (a + b) / 2.0 { 1.0 } else { 0.0 };
    }
    let m = (a + b) / 2.0;
    if x <= a {
        1.0
    } else if x <= m {
        1.0 - 2.0 * sq((x - a) / (b - a))
    } else if x <= b {
        2.0 * sq((b - x) / (b - a))
    } else {
        0.0
    }
}

fn sig(x: f64, a: f64, c: f64) -> f64 {
    1.0 / (1.0 + exp(-a * (x - c)))
}

fn gauss(x: f64, sigma: f64, c: f64) -> f64 {
    exp(-(x - c) * (x - c) / (2.0 * sigma * sigma))
}

impl MembershipFn {
    /// Builds a function from its MATLAB type name and parameter vector.
    /// `n_inputs` is needed for Sugeno `linear` terms (n_inputs + 1 coefficients).
    pub fn from_matlab(kind: &str, p: &[f64], n_inputs: usize) -> Result<Self, String> {
        let need = |n: usize| -> Result<(), String> {
            if p.len() == n {
                Ok(())
            } else {
                Err(format!("{kind} needs {n} parameters, got {}", p.len()))
            }
        };
        let mf = match kind {
            "trimf" => {
                need(3)?;
                if !(p[0] <= p[1] && p[1] <= p[2]) {
                    return Err(format!("trimf needs a <= b <= c, got {p:?}"));
                }
                MembershipFn::Tri {
                    a: p[0],
                    b: p[1],
                    c: p[2],
                }
            }
            "trapmf" => {
                need(4)?;
                if !(p[0] <= p[1] && p[2] <= p[3]) {
                    return Err(format!("trapmf needs a <= b and c <= d, got {p:?}"));
                }
                MembershipFn::Trap {
                    a: p[0],
                    b: p[1],
                    c: p[2],
                    d: p[3],
                }
            }
            "gaussmf" => {
                need(2)?;
                if p[0] == 0.0 {
                    return Err("gaussmf sigma must be non-zero".into());
                }
                MembershipFn::Gauss {
                    sigma: p[0],
                    c: p[1],
                }
            }
            "gauss2mf" => {
                need(4)?;
                if p[0] == 0.0 || p[2] == 0.0 {
                    return Err("gauss2mf sigmas must be non-zero".into());
                }
                MembershipFn::Gauss2 {
                    s1: p[0],
                    c1: p[1],
                    s2: p[2],
                    c2: p[3],
                }
            }
            "gbellmf" => {
                need(3)?;
                if p[0] == 0.0 {
                    return Err("gbellmf a must be non-zero".into());
                }
                MembershipFn::Gbell {
                    a: p[0],
                    b: p[1],
                    c: p[2],
                }
            }
            "sigmf" => {
                need(2)?;
                MembershipFn::Sig { a: p[0], c: p[1] }
            }
            "dsigmf" => {
                need(4)?;
                MembershipFn::Dsig {
                    a1: p[0],
                    c1: p[1],
                    a2: p[2],
                    c2: p[3],
                }
            }
            "psigmf" => {
                need(4)?;
                MembershipFn::Psig {
                    a1: p[0],
                    c1: p[1],
                    a2: p[2],
                    c2: p[3],
                }
            }
            "pimf" => {
                need(4)?;
                MembershipFn::Pi {
                    a: p[0],
                    b: p[1],
                    c: p[2],
                    d: p[3],
                }
            }
            "smf" => {
                need(2)?;
                MembershipFn::S { a: p[0], b: p[1] }
            }
            "zmf" => {
                need(2)?;
                MembershipFn::Z { a: p[0], b: p[1] }
            }
            "linsmf" => {
                need(2)?;
                MembershipFn::LinS { a: p[0], b: p[1] }
            }
            "linzmf" => {
                need(2)?;
                MembershipFn::LinZ { a: p[0], b: p[1] }
            }
            "constant" => {
                need(1)?;
                MembershipFn::Constant { value: p[0] }
            }
            "linear" => {
                need(n_inputs + 1)?;
                MembershipFn::Linear { coeffs: p.to_vec() }
            }
            _ => return Err(format!("unknown membership function type '{kind}'")),
        };
        Ok(mf)
    }

    /// MATLAB type name and parameters, as written in a `.fis` file.
    pub fn to_matlab(&self) -> (&'static str, Vec<f64>) {
        use MembershipFn::*;
        match self {
            Tri { a, b, c } => ("trimf", vec![*a, *b, *c]),
            Trap { a, b, c, d } => ("trapmf", vec![*a, *b, *c, *d]),
            Gauss { sigma, c } => ("gaussmf", vec![*sigma, *c]),
            Gauss2 { s1, c1, s2, c2 } => ("gauss2mf", vec![*s1, *c1, *s2, *c2]),
            Gbell { a, b, c } => ("gbellmf", vec![*a, *b, *c]),
            Sig { a, c } => ("sigmf", vec![*a, *c]),
            Dsig { a1, c1, a2, c2 } => ("dsigmf", vec![*a1, *c1, *a2, *c2]),
            Psig { a1, c1, a2, c2 } => ("psigmf", vec![*a1, *c1, *a2, *c2]),
            Pi { a, b, c, d } => ("pimf", vec![*a, *b, *c, *d]),
            S { a, b } => ("smf", vec![*a, *b]),
            Z { a, b } => ("zmf", vec![*a, *b]),
            LinS { a, b } => ("linsmf", vec![*a, *b]),
            LinZ { a, b } => ("linzmf", vec![*a, *b]),
            Constant { value } => ("constant", vec![*value]),
            Linear { coeffs } => ("linear", coeffs.clone()),
        }
    }

    /// A closed interval outside which `eval` is exactly 0, for the triangles and trapezoids
    /// with finite parameters (whatever their order: the least and the greatest parameter);
    /// None for the others (their support is unbounded or not worth bounding).
    pub fn support(&self) -> Option<(f64, f64)> {
        let p: &[f64] = match self {
            MembershipFn::Tri { a, b, c } => &[*a, *b, *c],
            MembershipFn::Trap { a, b, c, d } => &[*a, *b, *c, *d],
            _ => return None,
        };
        p.iter().all(|v| v.is_finite()).then(|| {
            p.iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                    (lo.min(v), hi.max(v))
                })
        })
    }

    /// Membership degree at `x` (for Sugeno terms: not defined, returns 0). The piecewise-linear
    /// sets that nearly every system uses are evaluated inline (a call per term was a sixth of
    /// an inference), the others out of line.
    #[inline(always)]
    pub fn eval(&self, x: f64) -> f64 {
        use MembershipFn::*;
        match *self {
            Tri { a, b, c } => {
                // trimf.m: zero outside (a, c), slopes where a != b / b != c, 1 at x == b.
                if x == b {
                    1.0
                } else if x <= a || x >= c {
                    0.0
                } else if x < b {
                    (x - a) / (b - a)
                } else {
                    (c - x) / (c - b)
                }
            }
            Trap { a, b, c, d } => {
                let y1 = if x >= b {
                    1.0
                } else if x < a {
                    0.0
                } else {
                    (x - a) / (b - a) // a <= x < b implies a != b
                };
                let y2 = if x <= c {
                    1.0
                } else if x > d {
                    0.0
                } else {
                    (d - x) / (d - c) // c < x <= d implies c != d
                };
                y1.min(y2)
            }
            _ => self.eval_curved(x),
        }
    }

    #[inline(never)]
    fn eval_curved(&self, x: f64) -> f64 {
        use MembershipFn::*;
        match *self {
            Gauss { sigma, c } => gauss(x, sigma, c),
            Gauss2 { s1, c1, s2, c2 } => {
                let l = if x <= c1 { gauss(x, s1, c1) } else { 1.0 };
                let r = if x >= c2 { gauss(x, s2, c2) } else { 1.0 };
                l * r
            }
            Gbell { a, b, c } => {
                let t = ((x - c) / a).abs();
                if t == 0.0 {
                    1.0
                } else {
                    1.0 / (1.0 + pow(t, 2.0 * b))
                }
            }
            Sig { a, c } => sig(x, a, c),
            Dsig { a1, c1, a2, c2 } => (sig(x, a1, c1) - sig(x, a2, c2)).abs(),
            Psig { a1, c1, a2, c2 } => sig(x, a1, c1) * sig(x, a2, c2),
            Pi { a, b, c, d } => smf(x, a, b) * zmf(x, c, d),
            S { a, b } => smf(x, a, b),
            Z { a, b } => zmf(x, a, b),
            LinS { a, b } => {
                if x < a {
                    0.0
                } else if x >= b {
                    1.0
                } else {
                    (x - a) / (b - a)
                }
            }
            LinZ { a, b } => {
                if x <= a {
                    1.0
                } else if x >= b {
                    0.0
                } else {
                    (b - x) / (b - a)
                }
            }
            // (triangles and trapezoids are evaluated by `eval` and never reach here)
            Constant { .. } | Linear { .. } | Tri { .. } | Trap { .. } => 0.0,
        }
    }

    /// Sugeno output level for the input vector (constant or linear); Mamdani sets give NaN.
    pub fn sugeno_level(&self, inputs: &[f64]) -> f64 {
        match self {
            MembershipFn::Constant { value } => *value,
            MembershipFn::Linear { coeffs } => {
                let n = coeffs.len() - 1;
                inputs
                    .iter()
                    .zip(&coeffs[..n])
                    .map(|(x, c)| x * c)
                    .sum::<f64>()
                    + coeffs[n]
            }
            _ => f64::NAN,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// smf with a >= b is MATLAB's step at the midpoint (smf.m: y = x >= (a + b)/2; zmf.m the
    /// mirror, x <= (a + b)/2): [3 3]
    /// steps at 3 and [5 1] at 3, with the S curve's halves elsewhere: 0.5 at the middle of
    /// [2 4], 2 (0.5/2)^2 = 0.125 a quarter of the way.
    #[test]
    fn smf_and_zmf_step_at_the_midpoint_when_their_ends_cross() {
        for (a, b) in [(3.0, 3.0), (5.0, 1.0)] {
            assert_eq!(smf(2.999, a, b), 0.0, "[{a} {b}]");
            assert_eq!(smf(3.0, a, b), 1.0, "[{a} {b}]");
            assert_eq!(smf(-10.0, a, b), 0.0, "[{a} {b}]");
        }
        assert_eq!(smf(3.0, 2.0, 4.0), 0.5);
        assert_eq!(smf(2.5, 2.0, 4.0), 0.125);
        assert_eq!(smf(3.5, 2.0, 4.0), 0.875);
        // zmf, its mirror: 1 - 2 (0.5/2)^2 = 0.875 a quarter of the way, 0.125 three quarters
        for (a, b) in [(3.0, 3.0), (5.0, 1.0)] {
            assert_eq!(zmf(3.0, a, b), 1.0, "[{a} {b}]");
            assert_eq!(zmf(3.001, a, b), 0.0, "[{a} {b}]");
        }
        assert_eq!(zmf(2.5, 2.0, 4.0), 0.875);
        assert_eq!(zmf(3.0, 2.0, 4.0), 0.5);
        assert_eq!(zmf(3.5, 2.0, 4.0), 0.125);
        assert_eq!((zmf(1.0, 2.0, 4.0), zmf(5.0, 2.0, 4.0)), (1.0, 0.0));
    }

    #[test]
    fn shoulders_as_matlab() {
        // 'all' of the thesis: trapmf [0 0 12 12] is 1 on [0, 12], 0 outside.
        let all = MembershipFn::Trap {
            a: 0.0,
            b: 0.0,
            c: 12.0,
            d: 12.0,
        };
        assert_eq!(all.eval(0.0), 1.0);
        assert_eq!(all.eval(12.0), 1.0);
        assert_eq!(all.eval(12.0001), 0.0);
        assert_eq!(all.eval(-0.1), 0.0);
        let low = MembershipFn::Tri {
            a: 0.0,
            b: 12.0,
            c: 12.0,
        };
        assert_eq!(low.eval(12.0), 1.0);
        assert_eq!(low.eval(6.0), 0.5);
        assert_eq!(low.eval(13.0), 0.0);
        let vl = MembershipFn::Tri {
            a: 0.0,
            b: 0.0,
            c: 12.0,
        };
        assert_eq!(vl.eval(0.0), 1.0);
        assert_eq!(vl.eval(3.0), 0.75);
    }

    #[test]
    fn smooth_functions_hand_values() {
        let g = MembershipFn::Gauss { sigma: 2.0, c: 5.0 };
        assert!((g.eval(7.0) - (-0.5f64).exp()).abs() < 1e-15);
        let b = MembershipFn::Gbell {
            a: 2.0,
            b: 4.0,
            c: 6.0,
        };
        assert!((b.eval(8.0) - 0.5).abs() < 1e-15);
        let s = MembershipFn::S { a: 1.0, b: 8.0 };
        assert_eq!(s.eval(4.5), 0.5);
        let z = MembershipFn::Z { a: 1.0, b: 8.0 };
        assert_eq!(z.eval(4.5), 0.5);
        let p = MembershipFn::Pi {
            a: 1.0,
            b: 4.0,
            c: 5.0,
            d: 10.0,
        };
        assert_eq!(p.eval(4.5), 1.0);
    }
}
