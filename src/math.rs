//! Transcendental functions from the `libm` crate (a Rust port of musl's libm) on every
//! target, so that the native CLI and the wasm build compute bit-identical results: the
//! platform `f64::sin` etc. are glibc on Linux and a different implementation in wasm, and
//! the closed loop amplifies their last-ulp differences. sqrt, abs and rounding are exact
//! everywhere and stay as the std methods.
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}
#[inline]
pub fn atan(x: f64) -> f64 {
    libm::atan(x)
}
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}
#[inline]
pub fn pow(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}
/// A point where sine and cosine are known, from which `sin_cos_near` reaches the angles
/// close to it by the angle-addition formula.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SinCosAnchor {
    pub x: f64,
    pub sin: f64,
    pub cos: f64,
}

impl SinCosAnchor {
    pub fn at(x: f64) -> SinCosAnchor {
        let (sin, cos) = sin_cos(x);
        SinCosAnchor { x, sin, cos }
    }
}

/// How far from its anchor `sin_cos_near` uses the series (rad): there the first omitted
/// terms, d^9/9! and d^10/10!, are below 6e-18.
pub const SIN_COS_NEAR_RAD: f64 = 0.05;

/// (sin x, cos x) within 2.2e-16 (an ulp of 1) of `sin_cos(x)`, cheaply for x within `SIN_COS_NEAR_RAD` of the
/// anchor: sin(a + d) = sin a cos d + cos a sin d with d's sine and cosine from their Taylor
/// series (~25 instructions; libm's sincos with its argument reduction costs ~100, 10 % of a
/// run where it is the heading of every right-hand-side evaluation, which moves by less than
/// 0.03 rad within a controller sample). Farther away: `sin_cos`.
#[inline]
pub fn sin_cos_near(x: f64, anchor: &SinCosAnchor) -> (f64, f64) {
    let d = x - anchor.x;
    if !(d.abs() <= SIN_COS_NEAR_RAD) {
        return sin_cos(x);
    }
    let d2 = d * d;
    let sd = d * (1.0 + d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0 + d2 * (-1.0 / 5040.0))));
    let cd = 1.0 + d2 * (-0.5 + d2 * (1.0 / 24.0 + d2 * (-1.0 / 720.0 + d2 * (1.0 / 40320.0))));
    (
        anchor.sin * cd + anchor.cos * sd,
        anchor.cos * cd - anchor.sin * sd,
    )
}

/// x^(-1/5) for the step-size control: within 4 ulp of `pow(x, -0.2)` for x in [1e-12, 1e12],
/// within 1e-14 relative from 1e-300 up to f64::MAX; not for subnormals (the control passes
/// errors of at least 1e-10).
/// Written here rather than `pow`: libm's pow costs ~210 instructions, 4 % of a closed-loop
/// run (one or two per solver step), where this takes ~40. An initial guess from the exponent
/// bits (within 8 %) and five Newton steps y <- y (6 - x y^5) / 5 (quadratic: 1.8e-2, 9e-4,
/// 2.6e-6, 2e-11, 7e-16); plain IEEE arithmetic, so the same on every target.
#[inline]
pub fn inv_fifth_root(x: f64) -> f64 {
    // 6/5 of the bits of 1.0: log2(y) = -log2(x) / 5 read off the biased exponents
    const ONE_BITS_6_5: u64 = 5_528_618_902_560_020_890;
    let mut y = f64::from_bits(ONE_BITS_6_5.wrapping_sub(x.to_bits() / 5));
    for _ in 0..5 {
        let y2 = y * y;
        y = y * (6.0 - x * (y2 * y2 * y)) * 0.2;
    }
    y
}
#[inline]
pub fn sq(x: f64) -> f64 {
    x * x
}

#[cfg(test)]
mod tests {
    #[test]
    fn sin_cos_near_its_anchor_is_sin_cos() {
        let mut worst = 0.0f64;
        for i in 0..2001 {
            let a = super::SinCosAnchor::at(-20.0 + 0.02 * i as f64 + 1e-3 * (i % 7) as f64);
            for j in 0..=100 {
                let x = a.x + super::SIN_COS_NEAR_RAD * (j as f64 / 50.0 - 1.0);
                let (s, c) = super::sin_cos_near(x, &a);
                let (s0, c0) = super::sin_cos(x);
                worst = worst.max((s - s0).abs()).max((c - c0).abs());
            }
        }
        assert!(worst <= f64::EPSILON, "error {worst:e}");
        // farther away, and NaN: libm itself
        let a = super::SinCosAnchor::at(1.0);
        assert_eq!(super::sin_cos_near(1.2, &a), super::sin_cos(1.2));
        assert!(super::sin_cos_near(f64::NAN, &a).0.is_nan());
    }

    #[test]
    fn inv_fifth_root_is_pow_minus_a_fifth() {
        // over the step control's whole range and beyond, 1e-12 .. 1e12
        let mut x = 1e-12f64;
        let mut worst = 0.0f64;
        while x < 1e12 {
            let want = super::pow(x, -0.2);
            worst = worst.max(((super::inv_fifth_root(x) - want) / want).abs());
            x *= 1.000_37;
        }
        assert!(worst <= 4.0 * f64::EPSILON, "relative error {worst:e}");
    }
}
