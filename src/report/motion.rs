//! Whether a band's noise floor follows the motion: a floor that keeps
//! the PSD's shape across the band is motion the sensors did not feel
//! alike, not their own noise. Apart from the band records (`mod.rs`),
//! which only ask it.

use std::ops::Range;

use crate::pipeline::estimate::Layout;

/// Only a floor this far below the PSD (10 dB) can be told to follow the
/// motion: nearer, the PSD is mostly the sensor's own noise, which then
/// follows the PSD trivially.
pub(super) const MOTION_LIMIT_MIN_SNR: f64 = 10.0;

/// Whether a floor follows the motion across a band, and if so how far
/// below the PSD it sits (dB).
///
/// Motion that is not fully coherent between the sensors (a wavefield that
/// changes over the pier, tilt, a loose sensor) leaves each sensor a floor
/// of `(1 - coherence)` times the motion it feels: a fixed fraction of the
/// PSD, with the PSD's shape. A sensor's own noise does not know the
/// motion's shape. So the band is cut into up to eight groups, equal in
/// log frequency, and the log of each group's mean floor is regressed on
/// the log of its mean PSD, weighted by the floor's sampling variance (and
/// a 0.4 dB model error). The floor follows the motion when the slope is
/// 0.5 or more and above 0 at 95 % confidence. It needs the PSD to vary by
/// 3 dB or more across the band, and four groups with a positive floor;
/// without them nothing can be told. A sensor noise whose shape is the
/// motion's cannot be told from it either.
pub(super) fn motion_limit(
    psd: &[f64],
    noise: &[f64],
    var: &[f64],
    bins: &[usize],
    groups: &[Range<usize>],
    layout: &Layout,
) -> Option<f64> {
    if var.len() != noise.len() || groups.is_empty() {
        return None;
    }
    // (ln S, ln N, weight) per group with a positive floor.
    let points: Vec<(f64, f64, f64)> = groups
        .iter()
        .map(|g| &bins[g.clone()])
        .filter_map(|m| {
            let s = m.iter().map(|&k| psd[k]).sum::<f64>() / m.len() as f64;
            let n = m.iter().map(|&k| noise[k]).sum::<f64>() / m.len() as f64;
            let v = layout.sampling.band_mean_variance(m, var);
            (n > 0.0 && s > 0.0 && v.is_finite())
                .then(|| (s.ln(), n.ln(), 1.0 / (v / (n * n) + 0.01)))
        })
        .collect();
    if points.len() < 4 {
        return None;
    }
    let (x_min, x_max) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.0), b.max(p.0))
        });
    if x_max - x_min < 0.3 * std::f64::consts::LN_10 {
        return None;
    }
    let w: f64 = points.iter().map(|p| p.2).sum();
    let x_bar = points.iter().map(|p| p.2 * p.0).sum::<f64>() / w;
    let y_bar = points.iter().map(|p| p.2 * p.1).sum::<f64>() / w;
    let sxx: f64 = points.iter().map(|p| p.2 * (p.0 - x_bar).powi(2)).sum();
    let sxy: f64 = points
        .iter()
        .map(|p| p.2 * (p.0 - x_bar) * (p.1 - y_bar))
        .sum();
    let slope = sxy / sxx;
    let se = sxx.sqrt().recip();
    (slope >= 0.5 && slope - 1.645 * se > 0.0).then(|| {
        let ratio = points.iter().map(|p| p.2 * (p.1 - p.0)).sum::<f64>() / w;
        10.0 * ratio / std::f64::consts::LN_10
    })
}

/// [`motion_limit`]'s groups of a band's bins (ascending): up to eight,
/// equal in log frequency, as ranges of `bins`; none for fewer than 16
/// bins. The bins ascend, so each group is a run of them.
pub(super) fn motion_groups(bins: &[usize], freqs: &[f64]) -> Vec<Range<usize>> {
    let (Some(&first), Some(&last)) = (bins.first(), bins.last()) else {
        return Vec::new();
    };
    let (lo, hi) = (freqs[first], freqs[last]);
    if bins.len() < 16 || lo <= 0.0 || hi <= lo {
        return Vec::new();
    }
    let groups = (bins.len() / 4).min(8);
    let group = |k: usize| {
        let g = (groups as f64 * (freqs[k] / lo).ln() / (hi / lo).ln()) as usize;
        g.min(groups - 1)
    };
    let mut runs = Vec::with_capacity(groups);
    let (mut start, mut current) = (0, group(first));
    for (at, &k) in bins.iter().enumerate().skip(1) {
        let g = group(k);
        if g != current {
            runs.push(start..at);
            (start, current) = (at, g);
        }
    }
    runs.push(start..bins.len());
    runs
}
