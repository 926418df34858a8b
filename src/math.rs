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
#[inline]
pub fn sq(x: f64) -> f64 {
    x * x
}
