//! Inference with the semantics of MATLAB's `evalfis` (type-1 Mamdani and Sugeno).
//!
//! Mamdani outputs are sampled on `points` equally spaced values over the output range
//! (MATLAB default 101) and defuzzified there. An output for which no rule fires gets the middle
//! of its range, and its bit in `EvalStatus::no_rule_fired` is set. Inputs outside their range are
//! evaluated as given (no clipping) and flagged in `EvalStatus::out_of_range`.
//!
//! Speed: the output sets are sampled once at construction; input memberships are evaluated once
//! per call; with max aggregation the rules are grouped by consequent (max_k imp(w_k, mu) ==
//! imp(max_k w_k, mu) exactly, since min and prod are monotone in w), so a call costs
//! O(rules + terms * points) and allocates nothing.

use super::fis::{AggMethod, Defuzz, Fis, FisType, ImpMethod};

/// What happened in one evaluation; bit j refers to output j (or input j), up to 64.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EvalStatus {
    pub no_rule_fired: u64,
    pub out_of_range: u64,
}
use super::aggregation::{output_sets, OutputSets};
use super::defuzz::defuzz;
use super::fuzzify::{InputTerms, TermIndex};
use super::rules::{clear_words, for_each_bit, max_num, CompiledRules, ConsRef, RulePlan};

pub struct Engine {
    pub(super) fis: Fis,
    pub(super) points: usize,
    /// per output: its sampled sets and the state of its last evaluation
    pub(super) outs: Vec<OutputSets>,
    // the rules compiled to flat arrays (built once): antecedent entries (index into `in_mu`;
    // a negated antecedent indexes the complement 1 - mu, stored after the memberships), each
    // rule's span of them in its `RulePlan`
    pub(super) ante: Vec<u32>,
    /// the same, every rule padded to `arity` entries with the index of a constant 1
    /// (1 * mu == mu and min(1, mu) == mu exactly, for mu in [0, 1])
    pub(super) ante_padded: Vec<u32>,
    pub(super) arity: usize,
    /// per rule: what its evaluation needs, in one place
    pub(super) plans: Vec<RulePlan>,
    pub(super) n_in_terms: usize,
    /// [rule * outputs + j]: the slot of the rule's consequent on output j (slot k is term k,
    /// slot terms + k its negation), NO_SLOT if none; and the consequents on the outputs
    /// `relevant` was built for (`cons_sel[plans[r].sel]`), where `fire_rules` raises their levels
    pub(super) cons_slot: Vec<u32>,
    pub(super) cons_sel: Vec<ConsRef>,
    // rule sets as bit masks of `words` u64 each: per input term, the rules that name it
    // (not negated); per input, the rules that do not name it or name it negated. A rule can
    // fire only if, on every input, it is in the mask of a term with membership != 0 or in
    // the free mask (AND rules: a factor 0 makes the product and the minimum exactly 0)
    pub(super) words: usize,
    pub(super) active: Vec<u64>,
    /// scratch: the rules that can fire on one input
    pub(super) can: Vec<u64>,
    /// per output: the rules with a consequent there
    pub(super) out_rules: Vec<u64>,
    /// per input: what its fuzzification needs (one struct per input, reached through one
    /// index)
    pub(super) inputs: Vec<InputTerms>,
    // scratch, reused every call
    pub(super) in_mu: Vec<f64>,
    pub(super) firing: Vec<f64>,
    /// per output (its part is `OutputSets::level` / `touched`): the largest firing strength
    /// of each consequent slot, and which slots the current call has set, as bits
    pub(super) level: Vec<f64>,
    pub(super) touched: Vec<u64>,
    pub(super) grouped: bool,
    /// the outputs `relevant` was built for, the rules with a consequent on one of them and
    /// the inputs those rules name (the others need not be evaluated for these outputs)
    pub(super) relevant_for: Option<u64>,
    pub(super) relevant: Vec<u64>,
    pub(super) relevant_inputs: u64,
}

impl Engine {
    /// `points` is the number of output samples (MATLAB's default is 101; at least 2).
    pub fn new(fis: Fis, points: usize) -> Result<Engine, String> {
        if points < 2 {
            return Err(format!("points must be >= 2, got {points}"));
        }
        if fis.inputs.len() > 64 || fis.outputs.len() > 64 {
            return Err("at most 64 inputs and 64 outputs".into());
        }
        let mut in_off = Vec::with_capacity(fis.inputs.len());
        let mut n_terms = 0;
        for v in &fis.inputs {
            in_off.push(n_terms);
            n_terms += v.terms.len();
        }
        // memberships 0 and their complements 1 until an evaluation sets them; the last entry
        // is the constant 1 of the padded rules
        let mut in_mu = vec![0.0; 2 * n_terms + 1];
        in_mu[n_terms..].fill(1.0);
        let rules = CompiledRules::of(&fis, &in_off, n_terms);
        let (outs, n_level, n_touched) = output_sets(&fis, points);
        let words = rules.words;
        let inputs = fis
            .inputs
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let (off, nt) = (in_off[i], v.terms.len());
                InputTerms {
                    range: v.range,
                    mfs: v.terms.iter().map(|t| t.mf.clone()).collect(),
                    off,
                    term_rules: rules.term_rules[off * words..(off + nt) * words].to_vec(),
                    free_rules: rules.free_rules[i * words..(i + 1) * words].to_vec(),
                    index: TermIndex::new(&v.terms),
                    live: 0,
                }
            })
            .collect();
        let grouped = fis.agg_method == AggMethod::Max;
        let firing = vec![0.0; fis.rules.len()];
        let active = vec![0u64; words];
        Ok(Engine {
            fis,
            points,
            outs,
            ante: rules.ante,
            ante_padded: rules.ante_padded,
            arity: rules.arity,
            plans: rules.plans,
            n_in_terms: n_terms,
            cons_sel: Vec::with_capacity(rules.cons_slot.len()),
            cons_slot: rules.cons_slot,
            words,
            can: active.clone(),
            active: active.clone(),
            out_rules: rules.out_rules,
            inputs,
            in_mu,
            firing,
            level: vec![0.0; n_level],
            touched: vec![0; n_touched],
            grouped,
            relevant_for: None,
            relevant: vec![0; words],
            relevant_inputs: 0,
        })
    }

    pub fn fis(&self) -> &Fis {
        &self.fis
    }
    pub fn points(&self) -> usize {
        self.points
    }
    /// Firing strength of every rule (weight applied) in the last evaluation (after
    /// `eval_outputs`, 0 for the rules with no consequent on the outputs asked for).
    pub fn last_firing(&self) -> &[f64] {
        &self.firing
    }
    /// The aggregated output set of output `j` in the last evaluation (Mamdani), with its
    /// abscissae. `&mut`: a set the evaluation left unsampled (one consequent fired) is
    /// sampled here.
    pub fn last_aggregated(&mut self, j: usize) -> (&[f64], &[f64]) {
        let o = &mut self.outs[j];
        if let Some((slot, w)) = o.single.take() {
            // the one consequent that fired, sampled as the aggregation would have (into
            // zeros: the call cleared the set and wrote nothing)
            let (a, b) = o.support[slot];
            for (g, &mu) in o.agg[a..b].iter_mut().zip(&o.samples[slot][a..b]) {
                *g = max_num(*g, w * mu);
            }
            o.dirty = (a, b);
        }
        (&o.grid, &o.agg)
    }

    /// Evaluates the system at `x` (one value per input) into `out` (one per output).
    pub fn eval(&mut self, x: &[f64], out: &mut [f64]) -> EvalStatus {
        self.eval_outputs(x, out, !0)
    }

    /// A Sugeno system's outputs in `wanted` (weighted average or sum of the rules' levels at
    /// the firing strengths of the last `fire_rules`); returns the outputs no rule fired for.
    fn sugeno_outputs(&self, x: &[f64], out: &mut [f64], wanted: u64) -> u64 {
        let mut no_rule = 0u64;
        for (j, o) in self.fis.outputs.iter().enumerate() {
            if wanted & (1 << j) == 0 {
                continue;
            }
            let (mut num, mut den) = (0.0, 0.0);
            for (r, rule) in self.fis.rules.iter().enumerate() {
                let c = rule.consequent[j];
                let w = self.firing[r];
                if c == 0 || w == 0.0 {
                    continue;
                }
                let z = o.terms[(c - 1) as usize].mf.sugeno_level(x);
                num += w * z;
                den += w;
            }
            out[j] = if den == 0.0 {
                no_rule |= 1 << j;
                0.5 * (o.range[0] + o.range[1])
            } else if self.fis.defuzz == Defuzz::WtSum {
                num
            } else {
                num / den
            };
        }
        no_rule
    }

    /// As `eval`, for the outputs whose bit is set in `wanted` only (bit j = output j); the
    /// others are left as they are in `out` (and in `last_aggregated`). Their bits in the
    /// status are 0.
    pub fn eval_outputs(&mut self, x: &[f64], out: &mut [f64], wanted: u64) -> EvalStatus {
        assert!(x.len() >= self.fis.inputs.len() && out.len() >= self.fis.outputs.len());
        let (out_of_range, fired_out) = self.fire_rules(x, wanted);
        let mut no_rule = 0u64;
        if self.fis.kind == FisType::Sugeno {
            return EvalStatus {
                no_rule_fired: self.sugeno_outputs(x, out, wanted),
                out_of_range,
            };
        }

        let imp_prod = self.fis.imp_method == ImpMethod::Prod;
        let imp = |w: f64, mu: f64| if imp_prod { w * mu } else { w.min(mu) };
        let (level_all, touched_all) = (&mut self.level, &mut self.touched);
        for (j, o) in self.outs.iter_mut().enumerate() {
            if wanted & (1 << j) == 0 {
                continue;
            }
            let agg = &mut o.agg;
            // only the part the last call wrote can be non-zero
            let (d0, d1) = o.dirty;
            // (nothing to clear after a call that took the single-consequent path: skip the
            // call to memset the compiler makes of this loop)
            if d0 < d1 {
                agg[d0..d1].iter_mut().for_each(|a| *a = 0.0);
            }
            o.single = None;
            let mut any = false;
            // the index range where the aggregate can be > 0 (the union of the fired sets'
            // supports); defuzzification sums over it only, which adds exactly the same terms
            // as the full grid (the others are 0)
            let (mut lo, mut hi) = (self.points, 0usize);
            if self.grouped {
                let level = &mut level_all[o.level.0..o.level.1];
                let touched = &mut touched_all[o.touched.0..o.touched.1];
                any = fired_out & (1 << j) != 0;
                let (samples, support) = (&o.samples, &o.support);
                let n_terms = samples.len();
                let points = self.points;
                // one consequent fired (a term, not a negation): with the product implication
                // the aggregate is w times the term's set, whose centroid is the term's own
                // (to rounding: the sums of w * mu divided agree with those of mu to a few
                // ulp); the set is sampled only if `last_aggregated` asks for it. Strengths
                // far below 1 keep the general path, where w * mu may underflow to an empty set
                let mut fired = (0usize, 0usize, 0.0f64);
                for_each_bit(touched, |slot| {
                    if level[slot] > 0.0 {
                        fired = (fired.0 + 1, slot, level[slot]);
                    }
                });
                let (n_fired, slot, w) = fired;
                let single = (n_fired == 1 && imp_prod && slot < n_terms && w >= 1e-100)
                    .then(|| o.term_centroid[slot])
                    .flatten();
                if let Some(c) = single {
                    for_each_bit(touched, |slot| level[slot] = 0.0);
                    clear_words(touched);
                    o.dirty = (0, 0);
                    o.single = Some((slot, w));
                    out[j] = c;
                    continue;
                }
                // the fired slots only (slot k: term k, slot n_terms + k: its negation); the
                // implication method is chosen outside the sample loops so that they
                // vectorise; f64::max equals the per-rule max here (all values finite)
                for_each_bit(touched, |slot| {
                    let w = std::mem::take(&mut level[slot]);
                    if w <= 0.0 {
                        return;
                    }
                    if slot < n_terms {
                        let (a, b) = support[slot];
                        if a < b {
                            lo = lo.min(a);
                            hi = hi.max(b);
                            let (agg, s) = (&mut agg[a..b], &samples[slot][a..b]);
                            if imp_prod {
                                agg.iter_mut()
                                    .zip(s)
                                    .for_each(|(a, &mu)| *a = max_num(*a, w * mu));
                            } else {
                                agg.iter_mut().zip(s).for_each(|(a, &mu)| {
                                    *a = max_num(*a, if mu < w { mu } else { w })
                                });
                            }
                        }
                    } else {
                        (lo, hi) = (0, points);
                        agg.iter_mut()
                            .zip(&samples[slot - n_terms])
                            .for_each(|(a, &mu)| *a = max_num(*a, imp(w, 1.0 - mu)));
                    }
                });
                clear_words(touched);
            } else {
                let probor = self.fis.agg_method == AggMethod::Probor;
                for (r, rule) in self.fis.rules.iter().enumerate() {
                    let c = rule.consequent[j];
                    let w = self.firing[r];
                    if c == 0 || w <= 0.0 {
                        continue;
                    }
                    any = true;
                    (lo, hi) = (0, self.points);
                    let s = &o.samples[(c.unsigned_abs() - 1) as usize];
                    for (a, &mu) in agg.iter_mut().zip(s) {
                        let mu = if c < 0 { 1.0 - mu } else { mu };
                        let v = imp(w, mu);
                        *a = if probor { *a + v - *a * v } else { *a + v };
                    }
                }
            }
            let hi = hi.max(lo);
            o.dirty = (lo.min(hi), hi);
            let mid = o.mid;
            out[j] = if !any {
                no_rule |= 1 << j;
                mid
            } else {
                match defuzz(self.fis.defuzz, &o.grid[lo..hi], &agg[lo..hi]) {
                    Some(v) => v,
                    None => {
                        no_rule |= 1 << j;
                        mid
                    }
                }
            };
        }
        EvalStatus {
            no_rule_fired: no_rule,
            out_of_range,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn d1() -> Engine {
        Engine::new(
            Fis::parse(include_str!("../../presets/fis/path-2dof.fis")).unwrap(),
            101,
        )
        .unwrap()
    }

    /// A negated consequent ("then y is not low") takes 1 - mu of its term (evalfis). Worked by
    /// hand on the 101 points y_i = i/100 of [0, 1]: low = trimf [0 0 1] is 1 - y, so the rule at
    /// full strength gives y itself, whose centroid is sum(i^2) / (100 sum(i)) = 338350 / 505000
    /// = 0.67 exactly; under every aggregation, one rule aggregates to itself.
    #[test]
    fn a_negated_consequent_takes_one_minus_its_term() {
        for agg in ["max", "sum", "probor"] {
            let text = format!(
                "[System]\nName='neg'\nType='mamdani'\nVersion=2.0\nNumInputs=1\nNumOutputs=1\n\
                 NumRules=1\nAndMethod='min'\nOrMethod='max'\nImpMethod='prod'\nAggMethod='{agg}'\n\
                 DefuzzMethod='centroid'\n\n[Input1]\nName='x'\nRange=[0 1]\nNumMFs=1\n\
                 MF1='all':'trapmf',[-1 0 1 2]\n\n[Output1]\nName='y'\nRange=[0 1]\nNumMFs=1\n\
                 MF1='low':'trimf',[0 0 1]\n\n[Rules]\n1, -1 (1) : 1\n"
            );
            let mut e = Engine::new(Fis::parse(&text).unwrap(), 101).unwrap();
            let mut o = [0.0];
            e.eval(&[0.5], &mut o);
            assert!((o[0] - 0.67).abs() < 1e-12, "{agg}: {}", o[0]);
        }
    }

    #[test]
    fn symmetric_and_no_rule() {
        let mut e = d1();
        let mut o = [0.0];
        // distance within 12 m and Error1 = Error2 = 0: rules need 'not all' or zero... check sign symmetry
        let s = e.eval(&[10.0, -4.0, 20.0], &mut o);
        assert_eq!(s.no_rule_fired, 0);
        let a = o[0];
        e.eval(&[-10.0, 4.0, 20.0], &mut o);
        assert!((a + o[0]).abs() < 1e-9, "{a} {}", o[0]);
        // far outside every MF: no rule fires -> middle of the range
        let s = e.eval(&[1000.0, 1000.0, -50.0], &mut o);
        assert_eq!(o[0], 0.0);
        assert_eq!(s.no_rule_fired, 1);
        assert_eq!(s.out_of_range, 0b111);
    }

    #[test]
    fn grouped_equals_rule_by_rule() {
        // the same system evaluated with the grouped path and with a per-rule max path
        let fis = Fis::parse(include_str!("../../presets/fis/path-2dof.fis")).unwrap();
        let mut a = Engine::new(fis.clone(), 101).unwrap();
        let mut b = Engine::new(fis, 101).unwrap();
        let mut o = [0.0];
        let x = [7.0, -15.0, 30.0];
        a.eval(&x, &mut o);
        // manual per-rule max aggregation
        b.fire_rules(&x, !0);
        let mut agg = vec![0.0; 101];
        for (r, rule) in b.fis.rules.iter().enumerate() {
            let c = rule.consequent[0];
            if c == 0 {
                continue;
            }
            for (i, m) in agg.iter_mut().enumerate() {
                *m = f64::max(*m, b.firing[r] * b.outs[0].samples[(c - 1) as usize][i]);
            }
        }
        let manual = defuzz(Defuzz::Centroid, &b.outs[0].grid, &agg).unwrap();
        assert_eq!(o[0], manual);
    }

    #[test]
    fn one_fired_consequent_is_the_centroid_of_its_set() {
        // D2 (six outputs, product implication) on the golden inputs: every output against
        // the set aggregated rule by rule from the firing strengths and the term samples, the
        // set bit for bit (asked for at every third call only, so that sets left unsampled by
        // one call must not leak into the next) and the output to rounding; also with the
        // consequents of every third rule negated (a negation is never the fast path)
        let d2 = Fis::parse(include_str!("../../presets/fis/yaw-control.fis")).unwrap();
        let mut negated = d2.clone();
        for rule in negated.rules.iter_mut().step_by(3) {
            rule.consequent.iter_mut().for_each(|c| *c = -*c);
        }
        for (fis, singles_at_least) in [(d2, 2000), (negated, 1000)] {
            one_fired_consequent_case(Engine::new(fis, 101).unwrap(), singles_at_least);
        }
    }

    fn one_fired_consequent_case(mut e: Engine, singles_at_least: usize) {
        let n_out = e.fis.outputs.len();
        let mut out = vec![0.0; n_out];
        let mut single = 0;
        let rows = include_str!("../../tests/golden/fis/yaw_control.csv");
        for (k, row) in rows.lines().skip(1).step_by(7).enumerate() {
            let x: Vec<f64> = row.split(',').take(6).map(|v| v.parse().unwrap()).collect();
            let status = e.eval(&x, &mut out);
            for (j, &y) in out.iter().enumerate() {
                let mut set = vec![0.0; 101];
                let mut fired = std::collections::BTreeSet::new();
                for (r, rule) in e.fis.rules.iter().enumerate() {
                    let (c, w) = (rule.consequent[j], e.firing[r]);
                    if c == 0 || w <= 0.0 {
                        continue;
                    }
                    fired.insert(c);
                    for (m, &mu) in set
                        .iter_mut()
                        .zip(&e.outs[j].samples[(c.abs() - 1) as usize])
                    {
                        let mu = if c < 0 { 1.0 - mu } else { mu };
                        *m = f64::max(*m, w * mu);
                    }
                }
                single += usize::from(fired.len() == 1 && fired.iter().all(|&c| c > 0));
                let want = defuzz(Defuzz::Centroid, &e.outs[j].grid, &set);
                assert_eq!(
                    want.is_none(),
                    status.no_rule_fired & (1 << j) != 0,
                    "{x:?}"
                );
                let range = e.fis.outputs[j].range;
                let want = want.unwrap_or(0.5 * (range[0] + range[1]));
                assert!(
                    (y - want).abs() <= 1e-12 * (range[1] - range[0]),
                    "{x:?} output {j}: {y} vs {want}"
                );
                if k % 3 == 0 {
                    assert_eq!(e.last_aggregated(j).1, &set[..], "{x:?} output {j}");
                }
            }
        }
        // the single-consequent case is the common one in D2 (the brake pressures)
        assert!(single >= singles_at_least, "{single}");
    }

    #[test]
    fn memberships_of_the_candidate_terms_only_equal_those_of_all_terms() {
        // after every call, each term's stored membership and complement are those of its
        // function at the input, bit for bit, whether or not the call evaluated it: on D1,
        // D2 and a system of touching, nested, degenerate and unbounded sets; at every cut,
        // beside it, between cuts, far out, at infinities, -0 and NaN, visited in an order
        // that jumps between distant intervals (so stale memberships would show)
        let odd = "[System]\nName='odd'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\n\
            NumRules=1\nAndMethod='prod'\nOrMethod='probor'\nImpMethod='prod'\n\
            AggMethod='max'\nDefuzzMethod='centroid'\n\n[Input1]\nName='x'\n\
            Range=[-10 10]\nNumMFs=7\nMF1='a':'trimf',[0 0 1]\nMF2='b':'trimf',[1 2 2]\n\
            MF3='c':'trapmf',[-1 3 -2 4]\nMF4='d':'trapmf',[2 2 2 2]\n\
            MF5='e':'gaussmf',[1 0]\nMF6='f':'trimf',[-3 -3 -3]\n\
            MF7='g':'trapmf',[-9 -9 9 9]\n\n[Output1]\nName='y'\nRange=[0 1]\n\
            NumMFs=1\nMF1='o':'trimf',[0 0.5 1]\n\n[Rules]\n1, 1 (1) : 1\n";
        let systems = [
            include_str!("../../presets/fis/path-2dof.fis"),
            include_str!("../../presets/fis/yaw-control.fis"),
            odd,
        ];
        for text in systems {
            let mut e = Engine::new(Fis::parse(text).unwrap(), 101).unwrap();
            let n_in = e.fis.inputs.len();
            let mut probes: Vec<f64> = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -0.0, 0.0];
            for ix in e.inputs.iter().map(|i| &i.index) {
                for &c in &ix.cuts {
                    probes.extend([c, c.next_up(), c.next_down(), c + 0.25, c - 0.25, -c]);
                }
            }
            // jump between far-apart values: sort, then interleave from both ends; then walk
            // the sorted values up and down, from each to its neighbour (where the term
            // index's guess, the last call's interval, is right or one off)
            probes.sort_by(f64::total_cmp);
            let mut order: Vec<f64> = (0..probes.len())
                .map(|k| {
                    probes[if k % 2 == 0 {
                        k / 2
                    } else {
                        probes.len() - 1 - k / 2
                    }]
                })
                .collect();
            order.extend(probes.iter().chain(probes.iter().rev()));
            for (step, &v) in order.iter().enumerate() {
                // each input gets a different probe, so the inputs move independently
                let x: Vec<f64> = (0..n_in)
                    .map(|i| order[(step + 7 * i) % order.len()].min(v.abs() + 1e300))
                    .collect();
                e.fire_rules(&x, !0);
                let n = e.n_in_terms;
                for (i, var) in e.fis.inputs.iter().enumerate() {
                    // (an input no rule names is not evaluated at all: D2's Speed)
                    if e.relevant_inputs & (1 << i) == 0 {
                        continue;
                    }
                    for (k, t) in var.terms.iter().enumerate() {
                        let (mu, want) = (e.in_mu[e.inputs[i].off + k], t.mf.eval(x[i]));
                        let not = e.in_mu[n + e.inputs[i].off + k];
                        assert!(
                            mu.to_bits() == want.to_bits()
                                && not.to_bits() == (1.0 - want).to_bits(),
                            "input {i} term {k} at {}: stored {mu} / {not}, function {want}",
                            x[i]
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn rule_masks_of_one_two_and_more_words_agree() {
        // D1's rules (105: 2-word masks) or 40 of them (1 word) after 128 rules of weight 0,
        // which never contribute, so that they sit in the third and fourth words: the same
        // outputs and status bit for bit, on a grid over the three inputs
        let d1 = Fis::parse(include_str!("../../presets/fis/path-2dof.fis")).unwrap();
        let after = |pad: usize, k: usize| {
            let mut f = d1.clone();
            let mut zero = d1.rules[0].clone();
            zero.weight = 0.0;
            f.rules = std::iter::repeat_n(zero, pad)
                .chain(d1.rules[..k].iter().cloned())
                .collect();
            Engine::new(f, 101).unwrap()
        };
        for k in [105, 40] {
            let (mut a, mut b) = (after(0, k), after(128, k));
            assert!(a.words < 3 && b.words >= 3);
            let (mut ya, mut yb) = ([0.0], [0.0]);
            let mut fired = 0;
            for e1 in (-40..=40).step_by(3) {
                for e2 in (-40..=40).step_by(3) {
                    for d in [0.0, 2.5, 6.0, 12.0, 30.0] {
                        let x = [e1 as f64, e2 as f64 * 1.37, d];
                        let (sa, sb) = (a.eval(&x, &mut ya), b.eval(&x, &mut yb));
                        assert_eq!((ya[0].to_bits(), sa), (yb[0].to_bits(), sb), "{x:?}");
                        fired += (sa.no_rule_fired == 0) as usize;
                    }
                }
            }
            assert!(fired > 500, "{k} rules: {fired} fired");
        }
    }
}
