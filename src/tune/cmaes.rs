//! CMA-ES, the (μ/μ_w, λ) evolution strategy with cumulative step-size adaptation and rank-one
//! and rank-μ covariance updates, with the default parameters of Hansen 2016 ("The CMA
//! Evolution Strategy: A Tutorial", arXiv:1604.00772, table 1 and figure 6).

use super::{Rng, Search, TuneOptions};
use nalgebra::{DMatrix, DVector};

/// CMA-ES (Hansen 2016, "The CMA Evolution Strategy: A Tutorial", the (μ/μ_w, λ) strategy with
/// rank-one and rank-μ updates and step-size control) as a state that asks for batches and is
/// told their costs, like `Evolution`. It searches in coordinates scaled by `spread` around the
/// start, so a first step of 1 is a move of one spread; points are clamped into the bounds
/// before they are costed.
pub struct Cmaes {
    x0: Vec<f64>,
    lower: Vec<f64>,
    upper: Vec<f64>,
    scale: Vec<f64>,
    budget: usize,
    rng: Rng,
    lambda: usize,
    weights: Vec<f64>,
    mu_eff: f64,
    c_sigma: f64,
    d_sigma: f64,
    c_c: f64,
    c_1: f64,
    c_mu: f64,
    chi_n: f64,
    mean: DVector<f64>,
    sigma: f64,
    c: DMatrix<f64>,
    /// C = B diag(d²) Bᵀ, refreshed every few generations
    b: DMatrix<f64>,
    d: DVector<f64>,
    eigen_at: usize,
    p_sigma: DVector<f64>,
    p_c: DVector<f64>,
    generation: usize,
    /// the batch asked for and not yet told: its points in scaled coordinates, and clamped
    pending_y: Vec<DVector<f64>>,
    pending: Vec<Vec<f64>>,
    best: Option<(Vec<f64>, f64)>,
    evaluations: usize,
    cost_start: f64,
}

impl Cmaes {
    pub fn new(
        x0: &[f64],
        lower: &[f64],
        upper: &[f64],
        spread: &[f64],
        opts: &TuneOptions,
    ) -> Cmaes {
        let n = x0.len();
        let nf = n as f64;
        let lambda = if opts.population > 0 {
            opts.population
        } else {
            4 + (3.0 * nf.ln()).floor() as usize
        }
        .max(4);
        let mu = lambda / 2;
        let raw: Vec<f64> = (0..mu)
            .map(|i| (mu as f64 + 0.5).ln() - ((i + 1) as f64).ln())
            .collect();
        let sum: f64 = raw.iter().sum();
        let weights: Vec<f64> = raw.iter().map(|w| w / sum).collect();
        let mu_eff = 1.0 / weights.iter().map(|w| w * w).sum::<f64>();
        let c_sigma = (mu_eff + 2.0) / (nf + mu_eff + 5.0);
        let d_sigma = 1.0 + 2.0 * (((mu_eff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + c_sigma;
        let c_c = (4.0 + mu_eff / nf) / (nf + 4.0 + 2.0 * mu_eff / nf);
        let c_1 = 2.0 / ((nf + 1.3).powi(2) + mu_eff);
        let c_mu =
            (1.0 - c_1).min(2.0 * (mu_eff - 2.0 + 1.0 / mu_eff) / ((nf + 2.0).powi(2) + mu_eff));
        let chi_n = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
        let mut s = Cmaes {
            x0: x0.to_vec(),
            lower: lower.to_vec(),
            upper: upper.to_vec(),
            scale: spread
                .iter()
                .map(|s| if *s > 0.0 { *s } else { 1.0 })
                .collect(),
            budget: opts.budget.max(1),
            rng: Rng(opts.seed),
            lambda,
            weights,
            mu_eff,
            c_sigma,
            d_sigma,
            c_c,
            c_1,
            c_mu,
            chi_n,
            mean: DVector::zeros(n),
            sigma: 1.0,
            c: DMatrix::identity(n, n),
            b: DMatrix::identity(n, n),
            d: DVector::from_element(n, 1.0),
            eigen_at: 0,
            p_sigma: DVector::zeros(n),
            p_c: DVector::zeros(n),
            generation: 0,
            pending_y: Vec::new(),
            pending: Vec::new(),
            best: None,
            evaluations: 0,
            cost_start: f64::NAN,
        };
        // the start is costed first, alone
        let y = DVector::zeros(n);
        s.pending = vec![s.point(&y)];
        s.pending_y = vec![y];
        s
    }

    /// The point at scaled coordinates `y`, clamped into the bounds.
    fn point(&self, y: &DVector<f64>) -> Vec<f64> {
        (0..self.x0.len())
            .map(|j| (self.x0[j] + self.scale[j] * y[j]).clamp(self.lower[j], self.upper[j]))
            .collect()
    }

    /// One generation's update from its points `ys` (scaled coordinates) and their costs.
    fn update(&mut self, ys: &[DVector<f64>], costs: &[f64]) {
        let n = self.x0.len();
        let mut order: Vec<usize> = (0..ys.len()).collect();
        order.sort_by(|&a, &b| costs[a].total_cmp(&costs[b]));
        let old = self.mean.clone();
        let mut mean = DVector::zeros(n);
        for (w, &i) in self.weights.iter().zip(&order) {
            mean += &ys[i] * *w;
        }
        let shift = (&mean - &old) / self.sigma;
        // C^(-1/2) shift = B D^(-1) Bᵀ shift
        let bt_shift = self.b.transpose() * &shift;
        let whitened = &self.b * bt_shift.component_div(&self.d);
        let cs = self.c_sigma;
        self.p_sigma =
            &self.p_sigma * (1.0 - cs) + whitened * (cs * (2.0 - cs) * self.mu_eff).sqrt();
        self.generation += 1;
        let norm_ps = self.p_sigma.norm();
        let h_sigma =
            norm_ps / (1.0 - (1.0 - cs).powi(2 * self.generation as i32)).sqrt() / self.chi_n
                < 1.4 + 2.0 / (n as f64 + 1.0);
        let cc = self.c_c;
        self.p_c = &self.p_c * (1.0 - cc)
            + &shift
                * if h_sigma {
                    (cc * (2.0 - cc) * self.mu_eff).sqrt()
                } else {
                    0.0
                };
        let mut rank_mu = DMatrix::zeros(n, n);
        for (w, &i) in self.weights.iter().zip(&order) {
            let yi = (&ys[i] - &old) / self.sigma;
            rank_mu += &yi * yi.transpose() * *w;
        }
        let lost = if h_sigma { 0.0 } else { cc * (2.0 - cc) };
        self.c = &self.c * (1.0 - self.c_1 - self.c_mu + self.c_1 * lost)
            + &self.p_c * self.p_c.transpose() * self.c_1
            + rank_mu * self.c_mu;
        self.sigma *= ((cs / self.d_sigma) * (norm_ps / self.chi_n - 1.0)).exp();
        self.mean = mean;
        // the decomposition is refreshed about every n / (10 λ (c_1 + c_μ)) generations
        let every = ((n as f64) / (10.0 * self.lambda as f64 * (self.c_1 + self.c_mu))).max(1.0);
        if (self.evaluations - self.eigen_at) as f64 >= every * self.lambda as f64 {
            self.eigen_at = self.evaluations;
            let c = (&self.c + self.c.transpose()) * 0.5;
            let e = nalgebra::SymmetricEigen::new(c);
            self.d = e.eigenvalues.map(|v| v.max(1e-20).sqrt());
            self.b = e.eigenvectors;
        }
    }
}

impl Search for Cmaes {
    fn ask(&mut self) -> &[Vec<f64>] {
        if self.pending.is_empty() && self.evaluations > 0 && self.evaluations < self.budget {
            let n = self.x0.len();
            let k = self.lambda.min(self.budget - self.evaluations);
            for _ in 0..k {
                let z = DVector::from_fn(n, |_, _| self.rng.normal());
                let y = &self.mean + (&self.b * z.component_mul(&self.d)) * self.sigma;
                self.pending.push(self.point(&y));
                self.pending_y.push(y);
            }
        }
        &self.pending
    }

    fn tell(&mut self, costs: &[f64]) {
        let batch = std::mem::take(&mut self.pending);
        let ys = std::mem::take(&mut self.pending_y);
        assert_eq!(costs.len(), batch.len(), "one cost per point asked for");
        let first = self.evaluations == 0;
        self.evaluations += batch.len();
        for (x, &c) in batch.into_iter().zip(costs) {
            if self.best.as_ref().is_none_or(|b| c < b.1) {
                self.best = Some((x, c));
            }
        }
        if first {
            self.cost_start = costs.first().copied().unwrap_or(f64::NAN);
            return;
        }
        // a short last batch (the budget's end) updates nothing
        if ys.len() == self.lambda {
            self.update(&ys, costs);
        }
    }

    fn best(&self) -> Option<(&[f64], f64)> {
        self.best.as_ref().map(|(x, c)| (x.as_slice(), *c))
    }

    fn evaluations(&self) -> usize {
        self.evaluations
    }

    fn cost_start(&self) -> f64 {
        self.cost_start
    }
}
