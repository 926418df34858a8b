//! Aggregation: each output's sampled term sets and the aggregate set the fired rules make.

use super::defuzz::defuzz;
use super::fis::{Defuzz, Fis, FisType};

/// One output's sampled sets and what its last evaluation left (one struct per output, so
/// that an evaluation reaches all of it through one index).
pub(super) struct OutputSets {
    /// sample abscissae
    pub(super) grid: Vec<f64>,
    /// per term: membership at the grid (Mamdani)
    pub(super) samples: Vec<Vec<f64>>,
    /// per term: the index range where the sampled set is > 0 (outside it a positive
    /// consequent adds nothing to a max or sum aggregate)
    pub(super) support: Vec<(usize, usize)>,
    /// per term: the centroid of the term's sampled set (None if the set is empty or the
    /// method is not a weighted average). With the product implication it is also the
    /// centroid of w times the set, for any w > 0: the output when that term is the only
    /// consequent that fired, as it is for D2's four brake pressures at nearly every step
    pub(super) term_centroid: Vec<Option<f64>>,
    /// the aggregate set, and the index range of it that may be non-zero
    pub(super) agg: Vec<f64>,
    pub(super) dirty: (usize, usize),
    /// the aggregate the last call did not sample because one consequent fired (its slot and
    /// strength); `last_aggregated` samples it when asked
    pub(super) single: Option<(usize, f64)>,
    /// this output's part of `Engine::level` and of `Engine::touched`
    pub(super) level: (usize, usize),
    pub(super) touched: (usize, usize),
    /// the middle of the range (the output when no rule fires)
    pub(super) mid: f64,
}

/// Each output's sampled term sets (Mamdani; empty for Sugeno), their supports and centroids,
/// and its spans of the consequent slots; with the number of level and touched slots in all.
pub(super) fn output_sets(fis: &Fis, points: usize) -> (Vec<OutputSets>, usize, usize) {
    let mamdani = fis.kind == FisType::Mamdani;
    let grid: Vec<Vec<f64>> = fis
        .outputs
        .iter()
        .map(|o| {
            let (lo, hi) = (o.range[0], o.range[1]);
            let step = (hi - lo) / (points - 1) as f64;
            (0..points)
                .map(|i| {
                    if i == points - 1 {
                        hi
                    } else {
                        lo + step * i as f64
                    }
                })
                .collect()
        })
        .collect();
    let samples: Vec<Vec<Vec<f64>>> = fis
        .outputs
        .iter()
        .zip(&grid)
        .map(|(o, g)| {
            o.terms
                .iter()
                .map(|t| {
                    if mamdani {
                        g.iter().map(|&x| t.mf.eval(x)).collect()
                    } else {
                        Vec::new()
                    }
                })
                .collect()
        })
        .collect();
    let support: Vec<Vec<(usize, usize)>> = samples
        .iter()
        .map(|terms| {
            terms
                .iter()
                .map(|mu| {
                    let lo = mu.iter().position(|&v| v > 0.0);
                    let hi = mu.iter().rposition(|&v| v > 0.0);
                    match (lo, hi) {
                        (Some(lo), Some(hi)) => (lo, hi + 1),
                        _ => (0, 0),
                    }
                })
                .collect()
        })
        .collect();
    // per output two slots per term (the term, its negation); the touched bits likewise
    let (mut level_span, mut touched_span) = (Vec::new(), Vec::new());
    let (mut n_level, mut n_touched) = (0, 0);
    for o in &fis.outputs {
        let slots = 2 * o.terms.len();
        level_span.push((n_level, n_level + slots));
        touched_span.push((n_touched, n_touched + slots.div_ceil(64)));
        (n_level, n_touched) = (n_level + slots, n_touched + slots.div_ceil(64));
    }
    let weighted = matches!(
        fis.defuzz,
        Defuzz::Centroid | Defuzz::WtAver | Defuzz::WtSum
    );
    let outs: Vec<OutputSets> = samples
        .into_iter()
        .zip(support)
        .zip(grid)
        .enumerate()
        .map(|(j, ((samples, support), grid))| OutputSets {
            term_centroid: samples
                .iter()
                .zip(&support)
                .map(|(mu, &(a, b))| {
                    (weighted && mamdani && a < b)
                        .then(|| defuzz(fis.defuzz, &grid[a..b], &mu[a..b]))
                        .flatten()
                })
                .collect(),
            agg: vec![0.0; if mamdani { points } else { 0 }],
            dirty: (0, points),
            single: None,
            level: level_span[j],
            touched: touched_span[j],
            mid: 0.5 * (fis.outputs[j].range[0] + fis.outputs[j].range[1]),
            grid,
            samples,
            support,
        })
        .collect();
    (outs, n_level, n_touched)
}
