//! Sums that do not wait on each addition: eight running partial sums, so
//! that the adds pipeline. An ordered sum was a fifth of the transform's
//! time; the detrend's mean and the aligner's finite check both use these.

/// The sum of `x` with eight running partial sums: an ordered sum waits
/// on each addition, and was a fifth of the transform's time.
pub(crate) fn sum_fast(x: &[f64]) -> f64 {
    sum_fast_of(x, |v| v)
}

/// The sum of `f(v)` over `x`, with eight running partial sums.
#[inline(always)]
pub(crate) fn sum_fast_of(x: &[f64], f: impl Fn(f64) -> f64) -> f64 {
    let mut acc = [0.0; 8];
    let chunks = x.chunks_exact(8);
    let rest: f64 = chunks.remainder().iter().map(|&v| f(v)).sum();
    for c in chunks {
        for (a, &v) in acc.iter_mut().zip(c) {
            *a += f(v);
        }
    }
    acc.iter().sum::<f64>() + rest
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_partial_sums_add_up_to_the_sum() {
        let x: Vec<f64> = (0..37).map(|i| i as f64 * 0.5).collect();
        assert_eq!(sum_fast(&x), x.iter().sum::<f64>());
        assert_eq!(sum_fast_of(&x, |v| 2.0 * v), 2.0 * x.iter().sum::<f64>());
        assert_eq!(sum_fast(&[]), 0.0);
        assert!(sum_fast_of(&[1.0, f64::NAN], |v| v * 0.0).is_nan());
    }
}
