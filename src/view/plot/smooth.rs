//! Fractional-octave smoothing of a spectrum for its plot: the mean power,
//! or the median, of the bins within a band around each frequency, as
//! ObsPy's PPSD and most noise plots draw them. Apart from the drawing
//! (`mod.rs`), which only asks for it.

/// The median of the finite values within f / 2^(w/2) .. f 2^(w/2).
pub(super) fn smooth_median(freqs: &[f64], values: &[f64], width_octaves: f64) -> Vec<f64> {
    let half = 2f64.powf(width_octaves / 2.0);
    freqs
        .iter()
        .map(|&f| {
            let mut inside: Vec<f64> = within(freqs, values, f, half).collect();
            if inside.is_empty() {
                return f64::NAN;
            }
            inside.sort_by(f64::total_cmp);
            inside[inside.len() / 2]
        })
        .collect()
}

/// Fractional-octave smoothing: the mean power within f / 2^(w/2) .. f 2^(w/2).
pub(super) fn smooth(freqs: &[f64], values: &[f64], width_octaves: f64) -> Vec<f64> {
    let half = 2f64.powf(width_octaves / 2.0);
    freqs
        .iter()
        .map(|&f| {
            // Linear mean of every bin (negative ones too), then the log
            // is taken by the caller: a mean <= 0 is not drawn.
            let (sum, n) =
                within(freqs, values, f, half).fold((0.0, 0), |(s, n), v| (s + v, n + 1));
            if n > 0 && sum > 0.0 {
                sum / n as f64
            } else {
                f64::NAN
            }
        })
        .collect()
}

/// The finite values at the frequencies within f / half .. f half, in
/// order.
fn within<'a>(
    freqs: &'a [f64],
    values: &'a [f64],
    f: f64,
    half: f64,
) -> impl Iterator<Item = f64> + 'a {
    let (lo, hi) = (f / half, f * half);
    freqs
        .iter()
        .zip(values)
        .filter(move |&(&g, v)| g >= lo && g <= hi && v.is_finite())
        .map(|(_, &v)| v)
}

#[cfg(test)]
mod tests {
    use super::{smooth, smooth_median};

    /// A third of an octave around each bin: the mean spreads a spike over
    /// the bins within it, the median ignores it, and both skip NaN.
    #[test]
    fn smoothing_averages_within_the_band_and_the_median_ignores_a_spike() {
        let freqs: Vec<f64> = (0..64).map(|k| 10.0 + k as f64 * 0.1).collect();
        let mut values = vec![1.0; 64];
        values[32] = 101.0;
        values[10] = f64::NAN;
        let w = 1.0 / 3.0;
        let half = 2f64.powf(w / 2.0);
        let inside = |f: f64| {
            freqs
                .iter()
                .filter(move |&&g| g >= f / half && g <= f * half)
        };
        let mean = smooth(&freqs, &values, w);
        let n = inside(freqs[32]).count() as f64;
        assert!((mean[32] - (n + 100.0) / n).abs() < 1e-12, "{}", mean[32]);
        assert_eq!(mean[0], 1.0);
        assert!(mean.iter().all(|v| v.is_finite()));
        let median = smooth_median(&freqs, &values, w);
        assert!(median.iter().all(|&v| v == 1.0));
    }
}
