//! ODE solvers on fixed-size states: adaptive Dormand-Prince 5(4) with error control and
//! dense output (the method of MATLAB's ode45), and classical fixed-step RK4.
//!
//! Written here rather than taken from `ode_solvers`: the simulation loop integrates short
//! intervals between controller samples and needs the stepper state (step size, FSAL
//! derivative) to persist across them, with no allocation per step; `ode_solvers` owns the
//! whole integration and stores every step in Vec-backed outputs.

use crate::math as m;
use crate::models::{State, StateSpan, NX, N_BODY};

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Method {
    Dopri5 { rel_tol: f64, abs_tol: f64 },
    Rk4 { step_s: f64 },
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    pub steps: u64,
    pub rejected: u64,
    pub rhs_evals: u64,
}

// Dormand-Prince coefficients (Hairer, Norsett, Wanner; dopri5).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// y + h * sum(c * k) over the `terms` (c, k), state by state, for the first `L` states (the
/// others a model does not move: they stay as they are).
#[inline]
fn comb<const L: usize>(y: &State, h: f64, terms: &[(f64, &State)]) -> State {
    let mut out = *y;
    for &(c, k) in terms {
        for i in 0..L {
            out[i] += h * c * k[i];
        }
    }
    out
}

/// Dense output of the last accepted step (4th-order continuous extension of dopri5).
#[derive(Clone, Copy, Debug)]
pub struct Dense {
    pub t0: f64,
    pub h: f64,
    r: [State; 5],
}

impl Dense {
    /// State at t in [t0, t0 + h].
    pub fn at(&self, t: f64) -> State {
        let th = (t - self.t0) / self.h;
        let th1 = 1.0 - th;
        std::array::from_fn(|i| {
            let r = &self.r;
            r[0][i] + th * (r[1][i] + th1 * (r[2][i] + th * (r[3][i] + th1 * r[4][i])))
        })
    }
}

/// An integrator that keeps its state between calls to `advance` / `advance_to`.
pub struct Integrator {
    pub method: Method,
    pub stats: Stats,
    h: f64,
    /// the step to try first after an input change: what the first step after the last one
    /// proposed (0: none yet). The transient an input change starts needs smaller steps than
    /// the motion before it: trying the step the motion had reached was rejected at nearly
    /// every controller sample in slow curves (6,321 of 33,856 step attempts at 10 km/h)
    h_restart: f64,
    /// the next step is the first after an input change
    after_change: bool,
    k1: Option<State>,
    pub h_max: f64,
    /// the states the model moves: the steps integrate the first `span.len` (the loops are
    /// compiled for each length the models have: 8, 12 and 16), and the error norm's mean is
    /// over the `span.moved` of them that move (the others stay 0 and add nothing to the sum)
    pub span: StateSpan,
    // the state `advance_to` integrates (set by `start`): time, state, last accepted step
    t: f64,
    y: State,
    dense: Option<Dense>,
}

/// Outcome of an `advance`.
#[derive(Debug, PartialEq)]
pub enum Advance {
    Ok,
    /// the step size fell below the resolvable minimum or the state became non-finite
    Failed(String),
}

impl Integrator {
    pub fn new(method: Method, h_max: f64) -> Self {
        Integrator {
            method,
            stats: Stats::default(),
            h: 0.0,
            h_restart: 0.0,
            after_change: false,
            k1: None,
            h_max,
            span: StateSpan { len: NX, moved: NX },
            t: 0.0,
            y: [0.0; NX],
            dense: None,
        }
    }

    /// Forget the FSAL derivative (call when the inputs change discontinuously).
    pub fn inputs_changed(&mut self) {
        self.k1 = None;
        self.after_change = true;
    }

    /// Sets the state that `advance_to` integrates.
    pub fn start(&mut self, t0: f64, y0: State) {
        self.t = t0;
        self.y = y0;
        self.k1 = None;
        self.dense = None;
    }

    /// Time of the state `advance_to` has reached (it may lie past the last output time).
    pub fn time(&self) -> f64 {
        self.t
    }

    /// `k` is the right-hand side at (`t`, the current state) with the current inputs; used as
    /// the first stage of the next step if `t` is where the integration stands (saves one
    /// evaluation per step after an input change).
    pub fn offer_derivative(&mut self, t: f64, k: State) {
        if t == self.t {
            self.k1 = Some(k);
        }
    }

    /// Integrates until `t_out` is covered and returns the state there. Steps never cross
    /// `t_stop` (>= `t_out`; the next time the inputs change): with dopri5 the integration
    /// may run ahead of `t_out`, which is then read from the dense output as ode45 does (RK4
    /// stops at `t_out`).
    pub fn advance_to<F: FnMut(f64, &State) -> State>(
        &mut self,
        f: &mut F,
        t_out: f64,
        t_stop: f64,
    ) -> Result<State, String> {
        if let Method::Rk4 { .. } = self.method {
            let mut y = self.y;
            if let Advance::Failed(m) = self.advance(f, self.t, t_out, &mut y, |_| {}) {
                return Err(m);
            }
            self.t = t_out;
            self.y = y;
            return Ok(y);
        }
        let t_stop = t_stop.max(t_out);
        let span = (t_stop - self.t).abs().max(1.0);
        while t_out - self.t > 1e-12 * span {
            let (t, y) = (self.t, self.y);
            // the dense output only of a step that ends past t_out (the only one read)
            let (t1, y1) = self.dopri5_step(f, t, &y, t_stop, span, t_out)?;
            self.t = t1;
            self.y = y1;
        }
        Ok(match &self.dense {
            Some(d) if t_out < self.t && t_out >= d.t0 => d.at(t_out),
            _ => self.y,
        })
    }

    /// Integrates `y` from `t0` to `t1` in place. `f(t, y)` is the right-hand side; `on_step`
    /// receives the dense output of every accepted step (for output samples inside the interval).
    pub fn advance<F: FnMut(f64, &State) -> State, O: FnMut(&Dense)>(
        &mut self,
        f: &mut F,
        t0: f64,
        t1: f64,
        y: &mut State,
        mut on_step: O,
    ) -> Advance {
        match self.method {
            Method::Rk4 { step_s } => {
                let n = ((t1 - t0) / step_s).round().max(1.0) as usize;
                let h = (t1 - t0) / n as f64;
                for s in 0..n {
                    let t = t0 + s as f64 * h;
                    let k1 = f(t, y);
                    let k2 = f(t + h / 2.0, &comb::<NX>(y, h, &[(0.5, &k1)]));
                    let k3 = f(t + h / 2.0, &comb::<NX>(y, h, &[(0.5, &k2)]));
                    let k4 = f(t + h, &comb::<NX>(y, h, &[(1.0, &k3)]));
                    *y = comb::<NX>(
                        y,
                        h,
                        &[
                            (1.0 / 6.0, &k1),
                            (1.0 / 3.0, &k2),
                            (1.0 / 3.0, &k3),
                            (1.0 / 6.0, &k4),
                        ],
                    );
                    self.stats.steps += 1;
                    self.stats.rhs_evals += 4;
                    if y.iter().any(|v| !v.is_finite()) {
                        return Advance::Failed(format!(
                            "state became non-finite at t = {:.3} s",
                            t + h
                        ));
                    }
                }
                Advance::Ok
            }
            Method::Dopri5 { .. } => {
                let span = (t1 - t0).max(1.0);
                let mut t = t0;
                while t1 - t > 1e-12 * span {
                    match self.dopri5_step(f, t, y, t1, span, f64::NEG_INFINITY) {
                        Ok((tn, yn)) => {
                            if let Some(d) = &self.dense {
                                on_step(d);
                            }
                            t = tn;
                            *y = yn;
                        }
                        Err(m) => return Advance::Failed(m),
                    }
                }
                Advance::Ok
            }
        }
    }

    /// One accepted dopri5 step from (t, y), ending at `t_stop` at the latest (exactly there
    /// if the step reaches it). Keeps the step size and the FSAL derivative for the next step.
    /// Its dense output (`self.dense`) is built only if the step ends after `dense_after` (a
    /// controller's steps end on the samples: nothing is read inside them); it is written in
    /// place, as moving a result that holds it copied its 320 bytes at every step.
    fn dopri5_step<F: FnMut(f64, &State) -> State>(
        &mut self,
        f: &mut F,
        t: f64,
        y: &State,
        t_stop: f64,
        span: f64,
        dense_after: f64,
    ) -> Result<(f64, State), String> {
        match self.span.len {
            N_BODY => self.dopri5_step_n::<N_BODY, F>(f, t, y, t_stop, span, dense_after),
            12 => self.dopri5_step_n::<12, F>(f, t, y, t_stop, span, dense_after),
            _ => self.dopri5_step_n::<NX, F>(f, t, y, t_stop, span, dense_after),
        }
    }

    /// `dopri5_step` over the first `L` states.
    fn dopri5_step_n<const L: usize, F: FnMut(f64, &State) -> State>(
        &mut self,
        f: &mut F,
        t: f64,
        y: &State,
        t_stop: f64,
        span: f64,
        dense_after: f64,
    ) -> Result<(f64, State), String> {
        let Method::Dopri5 {
            rel_tol: rtol,
            abs_tol: atol,
        } = self.method
        else {
            return Err("dopri5_step called for a fixed-step method".into());
        };
        let k1 = match self.k1 {
            Some(k) => k,
            None => {
                self.stats.rhs_evals += 1;
                f(t, y)
            }
        };
        if self.h <= 0.0 {
            self.h = initial_step(y, &k1, rtol, atol).min(self.h_max);
        }
        let first_after_change = std::mem::take(&mut self.after_change);
        if first_after_change && self.h_restart > 0.0 {
            self.h = self.h.min(self.h_restart);
        }
        let mut rejected_last = false;
        loop {
            let remaining = t_stop - t;
            let last = 1.1 * self.h >= remaining || remaining <= 1e-12 * span;
            // the last two steps before `t_stop` of equal size: a
            // controller that changes the inputs every 10 ms with a natural step of 5.1 ms
            // would otherwise get steps of 5.1, 4.8 and a 0.1 ms sliver (a whole step's six
            // evaluations for nothing) in every sample; ode45 stretches the last step by up to
            // 10 % for the same reason, and so do we (the 0.9 safety factor leaves room)
            let h = if last {
                remaining
            } else if remaining <= 2.0 * self.h {
                0.5 * remaining
            } else {
                self.h
            };
            if !(h >= 1e-12) {
                // also catches a NaN step (a non-finite right-hand side)
                return Err(format!(
                    "step size underflow at t = {t:.4} s (the model may be diverging)"
                ));
            }
            let k2 = f(t + C2 * h, &comb::<L>(y, h, &[(A21, &k1)]));
            let k3 = f(t + C3 * h, &comb::<L>(y, h, &[(A31, &k1), (A32, &k2)]));
            let k4 = f(
                t + C4 * h,
                &comb::<L>(y, h, &[(A41, &k1), (A42, &k2), (A43, &k3)]),
            );
            let k5 = f(
                t + C5 * h,
                &comb::<L>(y, h, &[(A51, &k1), (A52, &k2), (A53, &k3), (A54, &k4)]),
            );
            let k6 = f(
                t + h,
                &comb::<L>(
                    y,
                    h,
                    &[(A61, &k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)],
                ),
            );
            let y1 = comb::<L>(
                y,
                h,
                &[(A71, &k1), (A73, &k3), (A74, &k4), (A75, &k5), (A76, &k6)],
            );
            let k7 = f(t + h, &y1);
            self.stats.rhs_evals += 6;
            let mut err = 0.0;
            for i in 0..L {
                let e = h
                    * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
                let sc = atol + rtol * y[i].abs().max(y1[i].abs());
                err += m::sq(e / sc);
            }
            let err = (err / self.span.moved as f64).sqrt();
            if !err.is_finite() {
                self.stats.rejected += 1;
                self.h = h * 0.2;
                rejected_last = true;
                continue;
            }
            if err <= 1.0 {
                let t_end = if last { t_stop } else { t + h };
                self.dense = (t_end > dense_after)
                    .then(|| dense(t, h, y, &y1, [&k1, &k3, &k4, &k5, &k6, &k7]));
                self.k1 = Some(k7);
                self.stats.steps += 1;
                let fac_free = (0.9 * m::inv_fifth_root(err.max(1e-10))).clamp(0.2, 10.0);
                // no growth right after a rejection (within this step's retries)
                let fac = if rejected_last {
                    fac_free.min(1.0)
                } else {
                    fac_free
                };
                // keep the natural step (not the clipped last one) for the next interval
                let hn = if last && h < self.h {
                    self.h.max(h * fac)
                } else {
                    h * fac
                };
                self.h = hn.min(self.h_max);
                if first_after_change {
                    // 5 % over the proposal (which carries the 0.9 safety factor): a proposal
                    // just short of the sample then reaches it by the 10 % stretch instead of
                    // two half steps (fewest evaluations over the FS sweeps; more rejects above)
                    self.h_restart = h * fac_free * 1.05;
                }
                return Ok((t_end, y1));
            } else {
                self.stats.rejected += 1;
                self.h = h * (0.9 * m::inv_fifth_root(err)).max(0.2);
                rejected_last = true;
            }
        }
    }
}

/// Hairer's simple estimate of a first step from (y, y' = k1).
fn initial_step(y: &State, k1: &State, rtol: f64, atol: f64) -> f64 {
    let sc = |i: usize| atol + rtol * y[i].abs();
    let d0 = (0..NX).map(|i| m::sq(y[i] / sc(i))).sum::<f64>().sqrt();
    let d1 = (0..NX).map(|i| m::sq(k1[i] / sc(i))).sum::<f64>().sqrt();
    if d0 < 1e-5 || d1 < 1e-5 || !d1.is_finite() {
        1e-6
    } else {
        0.01 * d0 / d1
    }
}

/// The 4th-order continuous extension of the dopri5 step from (t, y) over h to y1, with its
/// stages k1, k3, k4, k5, k6, k7.
fn dense(t: f64, h: f64, y: &State, y1: &State, [k1, k3, k4, k5, k6, k7]: [&State; 6]) -> Dense {
    let ydiff: State = std::array::from_fn(|i| y1[i] - y[i]);
    let bspl: State = std::array::from_fn(|i| h * k1[i] - ydiff[i]);
    Dense {
        t0: t,
        h,
        r: [
            *y,
            ydiff,
            bspl,
            std::array::from_fn(|i| ydiff[i] - h * k7[i] - bspl[i]),
            std::array::from_fn(|i| {
                h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i])
            }),
        ],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decay(_t: f64, y: &State) -> State {
        std::array::from_fn(|i| -(i as f64 + 1.0) * 0.3 * y[i])
    }

    #[test]
    fn dopri5_matches_exponential_and_dense_output() {
        let mut integ = Integrator::new(
            Method::Dopri5 {
                rel_tol: 1e-9,
                abs_tol: 1e-12,
            },
            1.0,
        );
        let mut y = [1.0; NX];
        let mut worst_dense: f64 = 0.0;
        integ.advance(&mut decay, 0.0, 3.0, &mut y, |d| {
            let tm = d.t0 + 0.37 * d.h;
            let ym = d.at(tm);
            for (i, v) in ym.iter().enumerate() {
                worst_dense = worst_dense.max((v - (-(i as f64 + 1.0) * 0.3 * tm).exp()).abs());
            }
        });
        for (i, v) in y.iter().enumerate() {
            let exact = (-(i as f64 + 1.0) * 0.3 * 3.0).exp();
            assert!((v - exact).abs() < 1e-8, "{i}: {v} vs {exact}");
        }
        assert!(worst_dense < 1e-7, "dense output error {worst_dense}");
    }

    /// A fast first-order lag driven by an input held for 10 ms at a time (a controller's zero-
    /// order hold, each sample a new value): every sample restarts the transient. The first step
    /// after each change starts from what the last first step proposed, so the steps are not
    /// rejected sample after sample (with the step the motion had grown to, every one of these
    /// samples began with a rejection: 400 in 400; now 26, under a tenth), and the state stays
    /// on the exact solution.
    #[test]
    fn input_changes_do_not_cost_a_rejection_each() {
        let lambda = 300.0;
        let input = |k: usize| (0.03 * k as f64).sin();
        let mut integ = Integrator::new(
            Method::Dopri5 {
                rel_tol: 1e-6,
                abs_tol: 1e-9,
            },
            1.0,
        );
        let (mut t, mut exact) = (0.0, 0.0f64);
        integ.start(0.0, [0.0; NX]);
        let samples = 400u64;
        let mut worst: f64 = 0.0;
        for k in 0..samples as usize {
            let u = input(k);
            let mut f = |_: f64, y: &State| {
                let mut d = [0.0; NX];
                d[0] = -lambda * (y[0] - u);
                d
            };
            integ.inputs_changed();
            let t1 = t + 0.01;
            let y = integ.advance_to(&mut f, t1, t1).unwrap();
            exact = u + (exact - u) * (-lambda * 0.01f64).exp();
            worst = worst.max((y[0] - exact).abs());
            t = t1;
        }
        let s = integ.stats;
        assert!(
            s.rejected * 10 < samples,
            "{} rejected steps in {samples} samples ({} steps)",
            s.rejected,
            s.steps
        );
        assert!(worst < 1e-5, "worst error {worst}");
    }

    #[test]
    fn rk4_fourth_order() {
        let err = |h: f64| {
            let mut integ = Integrator::new(Method::Rk4 { step_s: h }, 1.0);
            let mut y = [1.0; NX];
            integ.advance(&mut decay, 0.0, 1.0, &mut y, |_| {});
            (y[7] - (-2.4f64).exp()).abs()
        };
        let ratio = err(0.1) / err(0.05);
        assert!((ratio - 16.0).abs() < 2.0, "ratio {ratio}");
    }
}
