//! Differential evolution, DE/rand/1/bin (Storn and Price 1997), F = 0.6, CR = 0.9.

use super::{Rng, Search, TuneOptions};

/// Differential evolution as a state that asks for batches of points to cost and is told
/// their costs: the CLI costs a batch on its cores, the page on its workers, between calls.
pub struct Evolution {
    lower: Vec<f64>,
    upper: Vec<f64>,
    budget: usize,
    rng: Rng,
    pop: Vec<Vec<f64>>,
    cost: Vec<f64>,
    /// the batch asked for and not yet told: the first population, then each generation's trials
    pending: Vec<Vec<f64>>,
    started: bool,
    evaluations: usize,
    cost_start: f64,
}

impl Evolution {
    /// From `x0` within the bounds, the first population scattered by `spread` around it.
    pub fn new(
        x0: &[f64],
        lower: &[f64],
        upper: &[f64],
        spread: &[f64],
        opts: &TuneOptions,
    ) -> Evolution {
        let d = x0.len();
        let np = if opts.population > 0 {
            opts.population
        } else {
            (10 + 2 * (d as f64).sqrt() as usize).min(40)
        }
        .max(4);
        let mut rng = Rng(opts.seed);
        // the start and points scattered around it
        let mut pop = vec![x0.to_vec()];
        while pop.len() < np {
            pop.push(
                (0..d)
                    .map(|j| {
                        (x0[j] + spread[j] * (2.0 * rng.unit() - 1.0)).clamp(lower[j], upper[j])
                    })
                    .collect(),
            );
        }
        let budget = opts.budget.max(1);
        pop.truncate(budget.min(np));
        Evolution {
            lower: lower.to_vec(),
            upper: upper.to_vec(),
            budget,
            rng,
            pending: pop,
            pop: Vec::new(),
            cost: Vec::new(),
            started: false,
            evaluations: 0,
            cost_start: f64::NAN,
        }
    }

    /// DE/rand/1/bin trials, one per member while the budget lasts.
    fn trials(&mut self) -> Vec<Vec<f64>> {
        let (f_weight, crossover) = (0.6, 0.9);
        if self.evaluations >= self.budget || self.pop.len() < 4 {
            return Vec::new();
        }
        let d = self.lower.len();
        let n = self.pop.len().min(self.budget - self.evaluations);
        let (pop, rng) = (&self.pop, &mut self.rng);
        (0..n)
            .map(|i| {
                let pick = |rng: &mut Rng, not: &[usize]| loop {
                    let k = rng.below(pop.len());
                    if !not.contains(&k) {
                        return k;
                    }
                };
                let a = pick(rng, &[i]);
                let b = pick(rng, &[i, a]);
                let c = pick(rng, &[i, a, b]);
                let forced = rng.below(d);
                (0..d)
                    .map(|j| {
                        if j == forced || rng.unit() < crossover {
                            (pop[a][j] + f_weight * (pop[b][j] - pop[c][j]))
                                .clamp(self.lower[j], self.upper[j])
                        } else {
                            pop[i][j]
                        }
                    })
                    .collect()
            })
            .collect()
    }
}

impl Search for Evolution {
    /// The next batch to cost; empty when the budget is spent.
    fn ask(&mut self) -> &[Vec<f64>] {
        if self.pending.is_empty() && self.started {
            self.pending = self.trials();
        }
        &self.pending
    }

    /// The costs of the last batch asked for, in its order; a trial replaces its member when
    /// it costs no more.
    fn tell(&mut self, costs: &[f64]) {
        let batch = std::mem::take(&mut self.pending);
        assert_eq!(costs.len(), batch.len(), "one cost per point asked for");
        self.evaluations += batch.len();
        if !self.started {
            self.started = true;
            self.cost_start = costs.first().copied().unwrap_or(f64::NAN);
            self.pop = batch;
            self.cost = costs.to_vec();
            return;
        }
        for (i, (t, &c)) in batch.into_iter().zip(costs).enumerate() {
            if c <= self.cost[i] {
                self.pop[i] = t;
                self.cost[i] = c;
            }
        }
    }

    /// The best point so far and its cost (None before the first batch is told).
    fn best(&self) -> Option<(&[f64], f64)> {
        self.cost
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))
            .map(|(i, &c)| (self.pop[i].as_slice(), c))
    }

    fn evaluations(&self) -> usize {
        self.evaluations
    }

    fn cost_start(&self) -> f64 {
        self.cost_start
    }
}
