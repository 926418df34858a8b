//! Tuning a fuzzy system by a derivative-free search (`handsim tune`): the membership
//! functions' parameters (each function's break points kept in order) and optionally the rule
//! weights and output gains form one vector; a search (`Method`: differential evolution or
//! CMA-ES) minimises a cost the caller gives over it, usually closed-loop (`drive_cost`).
//!
//! Both searches are written here (`evolution`, `cmaes`): the optimisation crates at hand
//! bring threads or randomness sources that do not build for the page's wasm32 target. Their
//! random numbers come from a seeded SplitMix64, so that a seed reproduces a tuning exactly.

mod cmaes;
mod evolution;
pub use cmaes::Cmaes;
pub use evolution::Evolution;

use crate::fuzzy::fis::Fis;
use crate::fuzzy::terms::{MembershipFn, ParamRole};
use crate::run::{run_keeping, Keep};
use crate::scenario::{DriverKind, Scenario};
use std::sync::Arc;

/// What is tuned, and how hard.
#[derive(Clone, Copy, Debug)]
pub struct TuneOptions {
    /// cost evaluations at most (the starting system counts as one)
    pub budget: usize,
    pub seed: u64,
    pub membership_functions: bool,
    pub rule_weights: bool,
    /// one factor per output that scales its axis (a Mamdani output's terms and range, a
    /// Sugeno output's values): the controller's output gain
    pub output_scale: bool,
    /// population size; 0: the method's default (DE: 10 + 2·√dimension, at most 40; CMA-ES:
    /// 4 + 3 ln dimension)
    pub population: usize,
    pub method: Method,
}

/// A system's tunable numbers: where each comes from and its bounds.
#[derive(Clone, Debug)]
pub struct Encoding {
    template: Fis,
    /// (variable index counting inputs then outputs, term index, parameter index) or a rule
    slots: Vec<Slot>,
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
    /// how far the first population spreads each number: a tenth of the typical gap between
    /// its variable's break points (a variable's range can be far wider than where its terms
    /// are), 0.1 for a weight
    pub spread: Vec<f64>,
}

#[derive(Clone, Copy, Debug)]
enum Slot {
    Mf {
        var: usize,
        term: usize,
        param: usize,
    },
    Weight {
        rule: usize,
    },
    OutputScale {
        output: usize,
    },
}

/// The output gain's bounds and first spread.
const OUTPUT_SCALE: (f64, f64, f64) = (0.25, 4.0, 0.05);

impl Encoding {
    pub fn new(fis: &Fis, opts: &TuneOptions) -> Encoding {
        let mut e = Encoding {
            template: fis.clone(),
            slots: Vec::new(),
            lower: Vec::new(),
            upper: Vec::new(),
            spread: Vec::new(),
        };
        if opts.membership_functions {
            for (vi, v) in fis.inputs.iter().chain(&fis.outputs).enumerate() {
                let w = v.range[1] - v.range[0];
                let gap = typical_gap(v).unwrap_or(w / 10.0);
                for (ti, t) in v.terms.iter().enumerate() {
                    let (_, p) = t.mf.to_matlab();
                    for pi in 0..p.len() {
                        e.slots.push(Slot::Mf {
                            var: vi,
                            term: ti,
                            param: pi,
                        });
                        // a term may reach a range's width beyond it (a shoulder)
                        e.lower.push(v.range[0] - w);
                        e.upper.push(v.range[1] + w);
                        e.spread.push(0.1 * gap);
                    }
                }
            }
        }
        if opts.rule_weights {
            for ri in 0..fis.rules.len() {
                e.slots.push(Slot::Weight { rule: ri });
                e.lower.push(0.0);
                e.upper.push(1.0);
                e.spread.push(0.1);
            }
        }
        if opts.output_scale {
            for output in 0..fis.outputs.len() {
                e.slots.push(Slot::OutputScale { output });
                e.lower.push(OUTPUT_SCALE.0);
                e.upper.push(OUTPUT_SCALE.1);
                e.spread.push(OUTPUT_SCALE.2);
            }
        }
        e
    }

    pub fn dim(&self) -> usize {
        self.slots.len()
    }

    /// The template's own numbers.
    pub fn start(&self) -> Vec<f64> {
        let vars: Vec<_> = self
            .template
            .inputs
            .iter()
            .chain(&self.template.outputs)
            .collect();
        self.slots
            .iter()
            .map(|s| match *s {
                Slot::Mf { var, term, param } => vars[var].terms[term].mf.to_matlab().1[param],
                Slot::Weight { rule } => self.template.rules[rule].weight,
                Slot::OutputScale { .. } => 1.0,
            })
            .collect()
    }

    /// The system with the numbers `x`: each ordered function's break points sorted, widths
    /// and spreads kept positive.
    pub fn decode(&self, x: &[f64]) -> Fis {
        let mut f = self.template.clone();
        let n_in = f.inputs.len();
        let mut params: Vec<Vec<Vec<f64>>> = f
            .inputs
            .iter()
            .chain(&f.outputs)
            .map(|v| v.terms.iter().map(|t| t.mf.to_matlab().1).collect())
            .collect();
        let mut scale = vec![1.0; f.outputs.len()];
        for (s, &v) in self.slots.iter().zip(x) {
            match *s {
                Slot::Mf { var, term, param } => params[var][term][param] = v,
                Slot::Weight { rule } => f.rules[rule].weight = v.clamp(0.0, 1.0),
                Slot::OutputScale { output } => {
                    scale[output] = v.clamp(OUTPUT_SCALE.0, OUTPUT_SCALE.1)
                }
            }
        }
        for (vi, var) in f.inputs.iter_mut().chain(f.outputs.iter_mut()).enumerate() {
            for (ti, t) in var.terms.iter_mut().enumerate() {
                let (kind, _) = t.mf.to_matlab();
                let mut p = std::mem::take(&mut params[vi][ti]);
                if crate::fuzzy::terms::is_ordered(kind) {
                    p.sort_by(f64::total_cmp);
                }
                // the widths and shapes of the smooth functions stay positive
                let roles = crate::fuzzy::terms::param_roles(kind, p.len()).unwrap_or_default();
                for (x, r) in p.iter_mut().zip(roles) {
                    if matches!(r, ParamRole::Width | ParamRole::Shape) {
                        *x = x.abs().max(1e-9);
                    }
                }
                if let Ok(mf) = MembershipFn::from_matlab(kind, &p, n_in) {
                    t.mf = mf;
                }
            }
        }
        for (v, &k) in f.outputs.iter_mut().zip(&scale) {
            if k != 1.0 {
                v.range = [v.range[0] * k, v.range[1] * k];
                for t in &mut v.terms {
                    t.mf = t.mf.scaled(k);
                }
            }
        }
        f
    }
}

/// The median gap between a variable's distinct break points (None for fewer than two).
fn typical_gap(v: &crate::fuzzy::fis::Variable) -> Option<f64> {
    let mut pts: Vec<f64> = v
        .terms
        .iter()
        .flat_map(|t| t.mf.to_matlab().1)
        .filter(|x| x.is_finite())
        .collect();
    pts.sort_by(f64::total_cmp);
    pts.dedup();
    let mut gaps: Vec<f64> = pts
        .windows(2)
        .map(|w| w[1] - w[0])
        .filter(|g| *g > 0.0)
        .collect();
    gaps.sort_by(f64::total_cmp);
    gaps.get(gaps.len() / 2).copied()
}

/// SplitMix64 (Steele, Lea, Flood 2014): a seeded stream of uniform numbers.
pub(crate) struct Rng(pub(crate) u64);
impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// uniform in [0, 1)
    pub(crate) fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// standard normal (Box-Muller)
    pub(crate) fn normal(&mut self) -> f64 {
        let u = 1.0 - self.unit();
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * self.unit()).cos()
    }
    pub(crate) fn below(&mut self, n: usize) -> usize {
        (self.unit() * n as f64) as usize % n.max(1)
    }
}

/// What a tuning found.
#[derive(Clone, Debug)]
pub struct Tuned {
    pub best: Vec<f64>,
    pub cost_start: f64,
    pub cost_best: f64,
    pub evaluations: usize,
}

/// A search that asks for batches of points to cost and is told their costs: the CLI costs a
/// batch on its cores, the page on its workers, between calls.
pub trait Search {
    /// The next batch to cost; empty when the budget is spent.
    fn ask(&mut self) -> &[Vec<f64>];
    /// The costs of the last batch asked for, in its order.
    fn tell(&mut self, costs: &[f64]);
    /// The best point so far and its cost (None before the first batch is told).
    fn best(&self) -> Option<(&[f64], f64)>;
    fn evaluations(&self) -> usize;
    /// The starting point's cost.
    fn cost_start(&self) -> f64;
    /// What has been found so far.
    fn result(&self) -> Tuned {
        let (best, cost_best) = self.best().expect("a told batch");
        Tuned {
            best: best.to_vec(),
            cost_start: self.cost_start(),
            cost_best,
            evaluations: self.evaluations(),
        }
    }
}

/// Which search `handsim tune` and the page run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Method {
    /// DE/rand/1/bin (Storn and Price 1997)
    #[default]
    DifferentialEvolution,
    /// CMA-ES (Hansen 2016)
    Cmaes,
}

impl Method {
    pub const ALL: [Method; 2] = [Method::DifferentialEvolution, Method::Cmaes];

    /// The name `--method` and the page take.
    pub fn name(self) -> &'static str {
        match self {
            Method::DifferentialEvolution => "de",
            Method::Cmaes => "cmaes",
        }
    }

    /// What the page calls it.
    pub fn label(self) -> &'static str {
        match self {
            Method::DifferentialEvolution => "differential evolution",
            Method::Cmaes => "CMA-ES",
        }
    }

    pub fn from_name(name: &str) -> Option<Method> {
        Method::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// The search `opts.method` names, from `x0` within the bounds, its first steps about `spread`.
pub fn new_search(
    x0: &[f64],
    lower: &[f64],
    upper: &[f64],
    spread: &[f64],
    opts: &TuneOptions,
) -> Box<dyn Search + Send> {
    match opts.method {
        Method::DifferentialEvolution => Box::new(Evolution::new(x0, lower, upper, spread, opts)),
        Method::Cmaes => Box::new(Cmaes::new(x0, lower, upper, spread, opts)),
    }
}

/// The search `opts.method` names, asked and told until the budget is spent; `costs`
/// evaluates a batch of points (in parallel if it likes); `progress(evaluations, best cost)`
/// after every batch.
pub fn search(
    x0: &[f64],
    lower: &[f64],
    upper: &[f64],
    spread: &[f64],
    opts: &TuneOptions,
    costs: &dyn Fn(&[Vec<f64>]) -> Vec<f64>,
    progress: &mut dyn FnMut(usize, f64),
) -> Tuned {
    let mut s = new_search(x0, lower, upper, spread, opts);
    loop {
        let batch = s.ask();
        if batch.is_empty() {
            break;
        }
        let c = costs(batch);
        s.tell(&c);
        progress(s.evaluations(), s.best().map_or(f64::INFINITY, |b| b.1));
    }
    s.result()
}

/// The default penalty per metre of miss beyond the hit radius, s/m.
pub const MISS_PENALTY_S_PER_M: f64 = 100.0;
/// Penalty for a run that loses control or does not finish the path, s.
pub const UNFINISHED_PENALTY_S: f64 = 1000.0;

/// The closed-loop cost of driving `scenarios` (path runs with the Fuzzy Pilot) with `fis`:
/// for each, the time to complete, plus `miss_penalty_s_per_m` per metre of every miss beyond
/// the hit radius, plus `UNFINISHED_PENALTY_S` if the run loses control or ends before the
/// last target.
pub fn drive_cost(fis: &Fis, scenarios: &[Scenario], miss_penalty_s_per_m: f64) -> f64 {
    let shared = Arc::new(fis.clone());
    scenarios
        .iter()
        .map(|base| {
            let mut sc = base.clone();
            if let Some(DriverKind::FuzzyPilot(f)) = sc.driver.as_mut().map(|d| &mut d.kind) {
                f.fis = shared.clone();
            }
            let s = run_keeping(&sc, &|| 0.0, Keep::Summary).summary;
            let hit = sc.driver.as_ref().map_or(1.0, |d| d.hit_radius_m);
            let misses: f64 = s.miss_m.iter().map(|m| (m - hit).max(0.0)).sum();
            let unfinished = s.lost_control || !s.completed;
            s.time_s
                + miss_penalty_s_per_m * misses
                + if unfinished {
                    UNFINISHED_PENALTY_S
                } else {
                    0.0
                }
        })
        .sum()
}

/// Checks that every scenario is a path driven by the Fuzzy Pilot (what `drive_cost` tunes).
pub fn check_scenarios(scenarios: &[Scenario], names: &[String]) -> Result<(), String> {
    for (sc, n) in scenarios.iter().zip(names) {
        match sc.driver.as_ref().map(|d| &d.kind) {
            Some(DriverKind::FuzzyPilot(_)) => {}
            _ => return Err(format!("{n}: tuning needs a path scenario driven by the Fuzzy Pilot (driver.kind \"fuzzy_pilot\")")),
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A Sugeno system fitted to the line y = 2x + 1 on [0, 1]: one rule, a linear output
    /// term y = p x + q; the tuner finds p = 2, q = 1 to 1e-6, and a seed repeats itself.
    #[test]
    fn finds_a_sugeno_line() {
        let text = "[System]\nName='line'\nType='sugeno'\nVersion=2.0\nNumInputs=1\nNumOutputs=1\nNumRules=1\nAndMethod='prod'\nOrMethod='probor'\nImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='wtaver'\n\n[Input1]\nName='x'\nRange=[0 1]\nNumMFs=1\nMF1='all':'trapmf',[-1 -0.5 1.5 2]\n\n[Output1]\nName='y'\nRange=[0 4]\nNumMFs=1\nMF1='line':'linear',[0.3 0.2]\n\n[Rules]\n1, 1 (1) : 1\n";
        let fis = Fis::parse(text).unwrap();
        let mut e = Encoding::new(
            &fis,
            &TuneOptions {
                budget: 0,
                seed: 0,
                membership_functions: true,
                rule_weights: false,
                output_scale: false,
                population: 0,
                method: Method::DifferentialEvolution,
            },
        );
        // tune the output's two coefficients only: the input's trapezoid stays put
        let keep: Vec<usize> = (0..e.dim())
            .filter(|&i| matches!(e.slots[i], Slot::Mf { var: 1, .. }))
            .collect();
        e.slots = keep.iter().map(|&i| e.slots[i]).collect();
        e.lower = vec![-10.0; 2];
        e.upper = vec![10.0; 2];
        e.spread = vec![1.0; 2];
        let xs: Vec<f64> = (0..=20).map(|i| f64::from(i) / 20.0).collect();
        let cost = |x: &[f64]| {
            let mut eng = crate::fuzzy::Engine::new(e.decode(x), 101).unwrap();
            xs.iter()
                .map(|&v| {
                    let mut y = [0.0];
                    eng.eval(&[v], &mut y);
                    (y[0] - (2.0 * v + 1.0)).powi(2)
                })
                .sum::<f64>()
        };
        let batch = |pts: &[Vec<f64>]| pts.iter().map(|p| cost(p)).collect::<Vec<_>>();
        for (method, population) in [(Method::DifferentialEvolution, 12), (Method::Cmaes, 0)] {
            let opts = TuneOptions {
                budget: 4000,
                seed: 7,
                membership_functions: true,
                rule_weights: false,
                output_scale: false,
                population,
                method,
            };
            let run = || {
                search(
                    &e.start(),
                    &e.lower,
                    &e.upper,
                    &e.spread,
                    &opts,
                    &batch,
                    &mut |_, _| {},
                )
            };
            let t = run();
            assert!(
                (t.best[0] - 2.0).abs() < 1e-6 && (t.best[1] - 1.0).abs() < 1e-6,
                "{method:?}: {:?}",
                t.best
            );
            assert!(t.cost_best <= t.cost_start && t.evaluations <= 4000);
            assert_eq!(run().best, t.best);
        }
    }

    /// CMA-ES at population 40 on a rotated ellipsoid of condition 1e6 in 10 dimensions (its
    /// axes along a Householder reflection of the coordinates, so no coordinate search can
    /// follow them): the covariance has to learn the axes to reach the optimum at 0 to 1e-6.
    #[test]
    fn cmaes_learns_a_rotated_ellipsoid() {
        let n = 10;
        let v: Vec<f64> = (0..n).map(|i| 1.0 + i as f64).collect();
        let vv: f64 = v.iter().map(|x| x * x).sum();
        let ellipsoid = |x: &[f64]| {
            // y = (I - 2 v vᵀ / vᵀv) x
            let vx: f64 = v.iter().zip(x).map(|(a, b)| a * b).sum();
            (0..n)
                .map(|i| {
                    let y = x[i] - 2.0 * v[i] * vx / vv;
                    1e6f64.powf(i as f64 / (n - 1) as f64) * y * y
                })
                .sum::<f64>()
        };
        let best = cmaes_minimum(&ellipsoid, &vec![1.0; n], 40, 12000, 5);
        assert!(best.iter().all(|x| x.abs() < 1e-6), "{best:?}");
    }

    /// CMA-ES on the 10-dimensional Rosenbrock function from the origin, the benchmark of
    /// Hansen 2016 (its figure 7 solves it to 1e-10 in about 6000 evaluations at the default
    /// population): it reaches the optimum at (1, ..., 1) to 1e-6 in 8000.
    #[test]
    fn cmaes_solves_rosenbrock() {
        let n = 10;
        let rosen = |x: &[f64]| {
            x.windows(2)
                .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
                .sum::<f64>()
        };
        let best = cmaes_minimum(&rosen, &vec![0.0; n], 0, 8000, 3);
        assert!(best.iter().all(|x| (x - 1.0).abs() < 1e-6), "{best:?}");
    }

    /// The best point CMA-ES finds for `f` from `x0` within ±5, first steps 0.5.
    fn cmaes_minimum(
        f: &dyn Fn(&[f64]) -> f64,
        x0: &[f64],
        population: usize,
        budget: usize,
        seed: u64,
    ) -> Vec<f64> {
        let n = x0.len();
        let opts = TuneOptions {
            budget,
            seed,
            membership_functions: true,
            rule_weights: false,
            output_scale: false,
            population,
            method: Method::Cmaes,
        };
        let bounds = (vec![-5.0; n], vec![5.0; n]);
        search(
            x0,
            &bounds.0,
            &bounds.1,
            &vec![0.5; n],
            &opts,
            &|pts| pts.iter().map(|p| f(p)).collect(),
            &mut |_, _| {},
        )
        .best
    }

    #[test]
    fn decode_keeps_break_points_in_order_and_round_trips() {
        let fis = Fis::parse(crate::presets::get("fis", "path-2dof").unwrap()).unwrap();
        let e = Encoding::new(
            &fis,
            &TuneOptions {
                budget: 0,
                seed: 0,
                membership_functions: true,
                rule_weights: true,
                output_scale: false,
                population: 0,
                method: Method::DifferentialEvolution,
            },
        );
        assert_eq!(e.decode(&e.start()), fis);
        let mut x = e.start();
        x.reverse();
        let f = e.decode(&x);
        for v in f.inputs.iter().chain(&f.outputs) {
            for t in &v.terms {
                let (kind, p) = t.mf.to_matlab();
                if crate::fuzzy::terms::is_ordered(kind) {
                    assert!(p.windows(2).all(|w| w[0] <= w[1]), "{kind} {p:?}");
                }
            }
        }
    }

    /// The output gain scales what the system puts out: D1's steer (Mamdani, centroid over its
    /// scaled range) and a Sugeno line's value, times the factor, at any inputs.
    #[test]
    fn the_output_scale_multiplies_the_output() {
        let opts = TuneOptions {
            budget: 0,
            seed: 0,
            membership_functions: false,
            rule_weights: false,
            output_scale: true,
            population: 0,
            method: Method::DifferentialEvolution,
        };
        let sugeno = "[System]\nName='line'\nType='sugeno'\nVersion=2.0\nNumInputs=1\nNumOutputs=1\nNumRules=1\nAndMethod='prod'\nOrMethod='probor'\nImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='wtaver'\n\n[Input1]\nName='x'\nRange=[0 1]\nNumMFs=1\nMF1='all':'trapmf',[-1 -0.5 1.5 2]\n\n[Output1]\nName='y'\nRange=[0 4]\nNumMFs=1\nMF1='line':'linear',[0.3 0.2]\n\n[Rules]\n1, 1 (1) : 1\n";
        for (text, x) in [
            (
                crate::presets::get("fis", "path-2dof").unwrap(),
                vec![7.0, -3.0, 20.0],
            ),
            (sugeno, vec![0.7]),
        ] {
            let fis = Fis::parse(text).unwrap();
            let e = Encoding::new(&fis, &opts);
            assert_eq!(e.dim(), fis.outputs.len());
            let eval = |f: Fis| {
                let mut eng = crate::fuzzy::Engine::new(f, 1001).unwrap();
                let mut y = vec![0.0; 1];
                eng.eval(&x, &mut y);
                y[0]
            };
            let (y1, y15) = (eval(e.decode(&[1.0])), eval(e.decode(&[1.5])));
            assert!(y1.abs() > 1e-3, "{y1}");
            assert!(
                (y15 - 1.5 * y1).abs() < 1e-9 * y1.abs().max(1.0),
                "{y15} against 1.5 x {y1}"
            );
        }
    }
}
