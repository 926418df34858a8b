//! Fuzzification: each input's memberships in its terms, evaluated only for the terms that can
//! be non-zero at the input's value.

/// One input's terms for the fuzzification: its range, its membership functions, where its
/// memberships sit in `Engine::in_mu`, the rule masks (`words` u64 each) of its terms and of
/// the rules free on it, which terms can be != 0 where (`TermIndex`), and the terms whose
/// stored membership the last evaluation of the input set (the others hold 0, complement 1).
pub(super) struct InputTerms {
    pub(super) range: [f64; 2],
    pub(super) mfs: Vec<super::terms::MembershipFn>,
    pub(super) off: usize,
    pub(super) term_rules: Vec<u64>,
    pub(super) free_rules: Vec<u64>,
    pub(super) index: TermIndex,
    pub(super) live: u64,
}

/// One input's memberships (and their complements) into the `in_mu` slices, and the rules that
/// can fire on it (the rules free on it, and those naming a term != 0) ANDed into `active`.
/// Only the terms `index` says can be != 0 at the input's value are evaluated; those the last
/// evaluation set and this one does not are set to 0 (complement 1), which is what their
/// membership functions give there, so the slices hold every term's membership after the call.
/// `W` is the number of words of a rule mask, fixed at compile time for the usual sizes so
/// that the mask loops unroll into registers, or 0: `can.len()` (the scratch mask) at run time.
#[inline(always)]
pub(super) fn fuzzify_input<const W: usize>(
    inp: &mut InputTerms,
    xi: f64,
    (mu_pos, mu_neg): (&mut [f64], &mut [f64]),
    can: &mut [u64],
    active: &mut [u64],
) {
    let words = if W == 0 { can.len() } else { W };
    let (can, active) = (&mut can[..words], &mut active[..words]);
    can.copy_from_slice(&inp.free_rules[..words]);
    let (mfs, masks) = (&inp.mfs, &inp.term_rules);
    let mut set = |k: usize, mu: f64, can: &mut [u64]| {
        mu_pos[k] = mu;
        mu_neg[k] = 1.0 - mu;
        // a branch: in a closed loop the inputs move little between calls, so which terms
        // are 0 is predictable
        if mu != 0.0 {
            for (c, &r) in can.iter_mut().zip(&masks[k * words..(k + 1) * words]) {
                *c |= r;
            }
        }
    };
    match inp.index.candidates(xi) {
        Some(cand) => {
            let mut gone = inp.live & !cand;
            while gone != 0 {
                set(gone.trailing_zeros() as usize, 0.0, can);
                gone &= gone - 1;
            }
            inp.live = cand;
            let mut m = cand;
            while m != 0 {
                let k = m.trailing_zeros() as usize;
                set(k, mfs[k].eval(xi), can);
                m &= m - 1;
            }
        }
        None => {
            for (k, mf) in mfs.iter().enumerate() {
                set(k, mf.eval(xi), can);
            }
        }
    }
    for (a, &c) in active.iter_mut().zip(can.iter()) {
        *a &= c;
    }
}

/// Which terms of one input can have a membership != 0 at a value. An input's terms are
/// mostly triangles and trapezoids with bounded supports, of which few are != 0 at any value
/// (3.6 of D1's 17 on average in a closed loop): the ends of the supports cut the line into
/// open intervals and the cut points themselves, and each of those has, as bits, the terms
/// whose closed support (`MembershipFn::support`) meets it, plus every term without one.
/// Outside its support a term's membership is exactly 0, so evaluating the candidates only
/// gives the same memberships as evaluating all.
pub(super) struct TermIndex {
    /// the supports' ends, sorted, distinct
    pub(super) cuts: Vec<f64>,
    /// the candidates on (cuts[k - 1], cuts[k]), k in 0..=cuts.len() (unbounded at the ends)
    pub(super) open: Vec<u64>,
    /// the candidates at cuts[k]
    pub(super) at_cut: Vec<u64>,
    pub(super) all: u64,
    /// more than 64 terms: not indexed (every call evaluates them all)
    pub(super) indexed: bool,
    /// the interval the last value fell in (`candidates`' guess for the next)
    pub(super) last: usize,
}

impl TermIndex {
    pub(super) fn new(terms: &[super::fis::Term]) -> TermIndex {
        let n = terms.len();
        let all = if n >= 64 { !0 } else { (1u64 << n) - 1 };
        let sup: Vec<Option<(f64, f64)>> = terms.iter().map(|t| t.mf.support()).collect();
        let mut cuts: Vec<f64> = sup
            .iter()
            .flatten()
            .flat_map(|&(lo, hi)| [lo, hi])
            .collect();
        cuts.sort_by(f64::total_cmp);
        cuts.dedup_by(|a, b| a == b);
        let meets = |lo_ok: &dyn Fn(f64, f64) -> bool| -> u64 {
            sup.iter()
                .enumerate()
                .filter(|(_, s)| s.is_none_or(|(lo, hi)| lo_ok(lo, hi)))
                .fold(0, |m, (k, _)| m | 1 << k)
        };
        let edge = |k: usize| {
            (
                if k == 0 {
                    f64::NEG_INFINITY
                } else {
                    cuts[k - 1]
                },
                cuts.get(k).copied().unwrap_or(f64::INFINITY),
            )
        };
        let (open, at_cut) = if n <= 64 {
            (
                (0..=cuts.len())
                    .map(|k| {
                        let (l, r) = edge(k);
                        meets(&|lo, hi| lo < r && hi > l)
                    })
                    .collect(),
                cuts.iter()
                    .map(|&c| meets(&|lo, hi| lo <= c && c <= hi))
                    .collect(),
            )
        } else {
            (Vec::new(), Vec::new())
        };
        TermIndex {
            cuts,
            open,
            at_cut,
            all,
            indexed: n <= 64,
            last: 0,
        }
    }

    /// The terms that can be != 0 at `x` (every term for a NaN); None: not indexed.
    #[inline(always)]
    pub(super) fn candidates(&mut self, x: f64) -> Option<u64> {
        if !self.indexed {
            return None;
        }
        if x.is_nan() {
            return Some(self.all);
        }
        // k = the first cut >= x. In a closed loop an input moves little between calls, so
        // the last call's k is checked first (two compares) before the binary search, whose
        // chain of dependent loads and compares was a sixth of D1's evaluation time
        let cuts = &self.cuts;
        let k = self.last;
        let fits = (k == 0 || cuts[k - 1] < x) && cuts.get(k).is_none_or(|&c| c >= x);
        let k = if fits {
            k
        } else {
            cuts.partition_point(|&c| c < x)
        };
        self.last = k;
        Some(match self.cuts.get(k) {
            Some(&c) if c == x => self.at_cut[k],
            _ => self.open[k],
        })
    }
}
