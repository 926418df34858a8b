//! Defuzzification of a sampled output set.

use super::fis::Defuzz;

/// Defuzzifies a sampled set as MATLAB's defuzz.m / fuzzy.c; None when the set's area is zero.
pub fn defuzz(method: Defuzz, x: &[f64], mu: &[f64]) -> Option<f64> {
    if matches!(method, Defuzz::Centroid | Defuzz::WtAver | Defuzz::WtSum) {
        // MATLAB: sum(x .* mu) / sum(mu) (not trapz)
        let total: f64 = mu.iter().sum();
        let num: f64 = x.iter().zip(mu).map(|(a, b)| a * b).sum();
        return (total > 0.0).then(|| num / total);
    }
    let total: f64 = mu.iter().sum();
    if total <= 0.0 {
        return None;
    }
    Some(match method {
        Defuzz::Bisector => {
            let mut acc = 0.0;
            let mut k = 0;
            for (i, &m) in mu.iter().enumerate() {
                acc += m;
                k = i;
                if acc >= total / 2.0 {
                    break;
                }
            }
            x[k]
        }
        // mom, som, lom (the weighted averages returned above)
        _ => {
            let max = mu.iter().cloned().fold(f64::MIN, f64::max);
            let at_max = x.iter().zip(mu).filter(|(_, &m)| m == max).map(|(&a, _)| a);
            match method {
                Defuzz::Mom => {
                    let (s, n) = at_max.fold((0.0, 0usize), |(s, n), a| (s + a, n + 1));
                    s / n as f64
                }
                // defuzz.m: smallest / largest of maximum by absolute value
                Defuzz::Som => at_max.fold(f64::NAN, |b, a| {
                    if b.is_nan() || a.abs() < b.abs() {
                        a
                    } else {
                        b
                    }
                }),
                _ => at_max.fold(f64::NAN, |b, a| {
                    if b.is_nan() || a.abs() > b.abs() {
                        a
                    } else {
                        b
                    }
                }),
            }
        }
    })
}
