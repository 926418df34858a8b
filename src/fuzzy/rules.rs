//! The rules: compiled to flat plans once, selected for the outputs asked for, and fired on
//! the inputs' memberships (AND by product or minimum, OR by probabilistic or plain maximum),
//! each consequent's level raised to its strongest rule.

use super::engine::Engine;
use super::fis::{AndMethod, Fis, FisType, OrMethod};
use super::fuzzify::fuzzify_input;

pub(super) const NO_SLOT: u32 = u32::MAX;

/// One rule as its evaluation reads it: its weight, whether it is an OR rule, its span of
/// `Engine::ante` (OR rules; AND rules read their `arity` padded entries), and its span of
/// `Engine::cons_sel` (its consequents on the outputs asked for).
#[derive(Clone, Copy, Debug)]
pub(super) struct RulePlan {
    pub(super) weight: f64,
    pub(super) ante: (u32, u32),
    pub(super) sel: (u32, u32),
    pub(super) or: bool,
}

/// One consequent of a rule on an output asked for: where its slot's level and touched bit
/// are (in `Engine::level` / `Engine::touched`), and the output.
#[derive(Clone, Copy, Debug)]
pub(super) struct ConsRef {
    pub(super) level: u32,
    pub(super) word: u32,
    pub(super) bit: u32,
    pub(super) out: u32,
}

impl Engine {
    /// The rules that can contribute to the outputs in `wanted`, and the inputs they name.
    pub(super) fn select_rules(&mut self, wanted: u64) {
        if self.relevant_for == Some(wanted) {
            return;
        }
        let (words, n_out) = (self.words, self.fis.outputs.len());
        all_rules(&mut self.relevant, self.fis.rules.len());
        if n_out < 64 && wanted & ((1u64 << n_out) - 1) != (1u64 << n_out) - 1 {
            for w in 0..words {
                self.relevant[w] = (0..n_out)
                    .filter(|j| wanted & (1 << j) != 0)
                    .fold(0, |m, j| m | self.out_rules[j * words + w]);
            }
        }
        self.relevant_inputs = 0;
        for (r, rule) in self.fis.rules.iter().enumerate() {
            if self.relevant[r / 64] & (1 << (r % 64)) != 0 {
                for (i, &a) in rule.antecedent.iter().enumerate() {
                    if a != 0 {
                        self.relevant_inputs |= 1 << i;
                    }
                }
            }
        }
        self.cons_sel.clear();
        let n_out = self.outs.len();
        for r in 0..self.plans.len() {
            let start = self.cons_sel.len() as u32;
            for (j, &slot) in self.cons_slot[r * n_out..(r + 1) * n_out]
                .iter()
                .enumerate()
            {
                if slot != NO_SLOT && wanted & (1 << j) != 0 {
                    let slot = slot as usize;
                    self.cons_sel.push(ConsRef {
                        level: (self.outs[j].level.0 + slot) as u32,
                        word: (self.outs[j].touched.0 + slot / 64) as u32,
                        bit: (slot % 64) as u32,
                        out: j as u32,
                    });
                }
            }
            self.plans[r].sel = (start, self.cons_sel.len() as u32);
        }
        self.relevant_for = Some(wanted);
    }

    /// Firing strengths of the rules that can contribute to the outputs in `wanted` (the
    /// others 0); returns the inputs out of their range and (Mamdani, max aggregation) the
    /// outputs with a strength > 0, as bits. With max aggregation each rule's strength also
    /// raises the level of its consequent's slot on every output asked for to the largest
    /// strength there (the levels are 0 between calls: `eval_outputs` resets the slots a call
    /// sets; strengths are >= 0, so the max keeps exactly the fired ones, and a NaN strength
    /// is dropped by f64::max); `touched` marks the slots set.
    pub(super) fn fire_rules(&mut self, x: &[f64], wanted: u64) -> (u64, u64) {
        self.select_rules(wanted);
        let mut oor = 0u64;
        let n = self.n_in_terms;
        let words = self.words;
        // only the rules the last call evaluated can have a strength != 0
        let firing = &mut self.firing;
        for_each_bit(&self.active, |r| firing[r] = 0.0);
        // per input: the memberships, and the rules that can fire on it (those that name a
        // term with membership != 0, or are free on the input); only they are evaluated, the
        // others are exactly 0 (an AND rule with a zero membership: the product and the
        // minimum are 0)
        copy_words(&mut self.active, &self.relevant);
        let (mu_pos, mu_neg) = self.in_mu.split_at_mut(n);
        for (i, (inp, &xi)) in self.inputs.iter_mut().zip(x).enumerate() {
            if xi < inp.range[0] || xi > inp.range[1] {
                oor |= 1 << i;
            }
            // an input no selected rule names: every selected rule is free on it
            if self.relevant_inputs & (1 << i) == 0 {
                continue;
            }
            let nt = inp.mfs.len();
            let mu = (
                &mut mu_pos[inp.off..inp.off + nt],
                &mut mu_neg[inp.off..inp.off + nt],
            );
            // the mask loops unrolled for the usual sizes (up to 128 rules)
            match words {
                1 => fuzzify_input::<1>(inp, xi, mu, &mut self.can, &mut self.active),
                2 => fuzzify_input::<2>(inp, xi, mu, &mut self.can, &mut self.active),
                _ => fuzzify_input::<0>(inp, xi, mu, &mut self.can, &mut self.active),
            }
        }
        let and_prod = self.fis.and_method == AndMethod::Prod;
        let or_probor = self.fis.or_method == OrMethod::Probor;
        let (mu, ante) = (&self.in_mu, &self.ante);
        let arity = self.arity;
        let plans = &self.plans;
        let levels = self.grouped && self.fis.kind == FisType::Mamdani;
        let cons = &self.cons_sel;
        let (level, touched) = (&mut self.level, &mut self.touched);
        let mut fired_out = 0u64;
        // each rule combines its antecedents in order; AND rules over the padded layout
        for_each_bit(&self.active, |r| {
            let plan = &plans[r];
            let acc = if plan.or {
                let (a, b) = plan.ante;
                ante[a as usize..b as usize].iter().fold(0.0f64, |acc, &i| {
                    let m = mu[i as usize];
                    if or_probor {
                        acc + m - acc * m
                    } else {
                        acc.max(m)
                    }
                })
            } else {
                let ix = &self.ante_padded[r * arity..(r + 1) * arity];
                if and_prod {
                    ix.iter().fold(1.0, |acc, &i| acc * mu[i as usize])
                } else {
                    ix.iter().fold(1.0f64, |acc, &i| acc.min(mu[i as usize]))
                }
            };
            let w = acc * plan.weight;
            self.firing[r] = w;
            if levels {
                let (a, b) = plan.sel;
                for c in &cons[a as usize..b as usize] {
                    let l = &mut level[c.level as usize];
                    // (the level is never NaN: a NaN strength is dropped, as f64::max drops it)
                    *l = max_num(*l, w);
                    touched[c.word as usize] |= 1 << c.bit;
                    if w > 0.0 {
                        fired_out |= 1 << c.out;
                    }
                }
            }
        });
        (oor, fired_out)
    }
}

/// max(a, b) for an `a` that is never NaN, written so that it compiles to the vector max
/// instruction (f64::max's NaN handling keeps loops scalar); a NaN `b` is dropped, as by f64::max.
#[inline(always)]
pub(super) fn max_num(a: f64, b: f64) -> f64 {
    if b > a {
        b
    } else {
        a
    }
}

/// Sets the words of a (usually one-word) bit set to 0, without a call to memset for one word.
#[inline(always)]
pub(super) fn clear_words(mask: &mut [u64]) {
    match mask {
        [w] => *w = 0,
        _ => mask.iter_mut().for_each(|w| *w = 0),
    }
}

/// `dst.copy_from_slice(src)` for the usual one- or two-word rule masks without a call to
/// memcpy.
#[inline(always)]
pub(super) fn copy_words(dst: &mut [u64], src: &[u64]) {
    match (dst, src) {
        ([d], [s]) => *d = *s,
        ([d0, d1], [s0, s1]) => (*d0, *d1) = (*s0, *s1),
        (dst, src) => dst.copy_from_slice(src),
    }
}

/// Sets the bits of rules 0..n.
pub(super) fn all_rules(mask: &mut [u64], n: usize) {
    for (w, m) in mask.iter_mut().enumerate() {
        let left = n.saturating_sub(w * 64);
        *m = if left >= 64 { !0 } else { (1u64 << left) - 1 };
    }
}

/// Calls `f` with the index of every set bit of `mask`, in increasing order.
#[inline]
pub(super) fn for_each_bit(mask: &[u64], mut f: impl FnMut(usize)) {
    for (w, &word) in mask.iter().enumerate() {
        let mut m = word;
        while m != 0 {
            f(w * 64 + m.trailing_zeros() as usize);
            m &= m - 1;
        }
    }
}

/// The rules compiled to flat arrays, built once (the `Engine` fields of the same names).
pub(super) struct CompiledRules {
    pub(super) ante: Vec<u32>,
    pub(super) ante_padded: Vec<u32>,
    pub(super) arity: usize,
    pub(super) plans: Vec<RulePlan>,
    pub(super) cons_slot: Vec<u32>,
    pub(super) words: usize,
    /// per input term, the rules that name it; per input, the rules free on it
    pub(super) term_rules: Vec<u64>,
    pub(super) free_rules: Vec<u64>,
    pub(super) out_rules: Vec<u64>,
}

impl CompiledRules {
    /// The rules of `fis`, whose input i's terms start at `in_off[i]` of `n_terms` in all.
    pub(super) fn of(fis: &Fis, in_off: &[usize], n_terms: usize) -> CompiledRules {
        let mut ante = Vec::new();
        let mut ante_span = Vec::with_capacity(fis.rules.len());
        for rule in &fis.rules {
            let start = ante.len() as u32;
            for (i, &ix) in rule.antecedent.iter().enumerate() {
                if ix != 0 {
                    let k = in_off[i] + (ix.unsigned_abs() - 1) as usize;
                    ante.push((if ix < 0 { n_terms + k } else { k }) as u32);
                }
            }
            ante_span.push((start, ante.len() as u32));
        }
        let arity = fis.inputs.len().max(1);
        let mut ante_padded = Vec::with_capacity(arity * fis.rules.len());
        for &(a, b) in &ante_span {
            ante_padded.extend_from_slice(&ante[a as usize..b as usize]);
            ante_padded.resize(
                ante_padded.len() + arity - (b - a) as usize,
                2 * n_terms as u32,
            );
        }
        let plans = fis
            .rules
            .iter()
            .zip(&ante_span)
            .map(|(r, &ante)| RulePlan {
                weight: r.weight,
                ante,
                sel: (0, 0),
                or: r.or,
            })
            .collect();
        let n_out = fis.outputs.len();
        // (see the field)
        let mut cons_slot = vec![NO_SLOT; fis.rules.len() * n_out];
        for (r, rule) in fis.rules.iter().enumerate() {
            for (j, o) in fis.outputs.iter().enumerate() {
                let c = rule.consequent[j];
                if c != 0 {
                    let k = (c.unsigned_abs() - 1) as usize;
                    cons_slot[r * n_out + j] = (if c > 0 { k } else { o.terms.len() + k }) as u32;
                }
            }
        }
        let words = fis.rules.len().div_ceil(64).max(1);
        let mut term_rules = vec![0u64; n_terms * words];
        let mut free_rules = vec![0u64; fis.inputs.len() * words];
        for (r, rule) in fis.rules.iter().enumerate() {
            let bit = 1u64 << (r % 64);
            for (i, &ix) in rule.antecedent.iter().enumerate() {
                // an OR rule can fire whatever one input does: free on every input
                if ix > 0 && !rule.or {
                    term_rules[(in_off[i] + ix as usize - 1) * words + r / 64] |= bit;
                } else {
                    free_rules[i * words + r / 64] |= bit;
                }
            }
        }
        let mut out_rules = vec![0u64; n_out * words];
        for (k, &slot) in cons_slot.iter().enumerate() {
            if slot != NO_SLOT {
                let (r, j) = (k / n_out, k % n_out);
                out_rules[j * words + r / 64] |= 1 << (r % 64);
            }
        }
        CompiledRules {
            ante,
            ante_padded,
            arity,
            plans,
            cons_slot,
            words,
            term_rules,
            free_rules,
            out_rules,
        }
    }
}
