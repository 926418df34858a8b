//! Aggregation: each output's sampled term sets and the aggregate set the fired rules make.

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
