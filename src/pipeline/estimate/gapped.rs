//! Estimates from segments that some sensors are out of: each sensor
//! triple's estimate from the segments its three sensors are all in, each
//! pair's and each sensor's likewise, then each channel's mean over the
//! triples it is in, weighted by their segments. So a sensor's gap costs
//! only the estimates that involve it: with four sensors and one out for
//! an hour, the triple of the other three keeps every segment, and the
//! triples with the fourth keep theirs.
//!
//! Triples that lack the same segments share one matrix and one pass of
//! the estimators (with the plan of those triples alone); with everyone
//! present there is one such group, and [`super::estimate_with`] serves.

use std::sync::Arc;

use super::bin_plan::BinPlan;
use super::rotated::rotated_three_channel;
use super::{Core, Estimates, Fit, Layout, RelativeResponse};
use crate::pipeline::csd::CsdMatrix;
use crate::pipeline::presence::{Density, MaskSet};

/// The triples that lack the same segments, and what they give.
struct Group {
    set: MaskSet,
    m: Arc<CsdMatrix>,
    plan: BinPlan,
    core: Core,
    relative: Vec<Option<RelativeResponse>>,
}

/// A weighted mean per bin of estimates from groups of segments. Their
/// variance takes two groups' estimates as correlated by the share of
/// segments they have in common (`n_gh / sqrt(n_g n_h)`, as for sample
/// means): fully for one group, not at all for disjoint ones.
struct Mean<'a> {
    bins: usize,
    parts: Vec<Part<'a>>,
}

/// One group's part in a [`Mean`]: its weight, the masks it leaves out,
/// its estimates and their variances.
struct Part<'a>(f64, MaskSet, &'a [f64], Option<&'a [f64]>);

impl<'a> Mean<'a> {
    fn new(bins: usize) -> Self {
        Self {
            bins,
            parts: Vec::new(),
        }
    }

    fn add(&mut self, est: &'a [f64], var: Option<&'a [f64]>, w: f64, set: MaskSet) {
        if w > 0.0 {
            self.parts.push(Part(w, set, est, var));
        }
    }

    fn used(&self) -> bool {
        !self.parts.is_empty()
    }

    /// The means and variances (NaN where no group has an estimate), with
    /// the segments two groups share from `d`.
    fn finish(&self, d: &Density) -> (Vec<f64>, Vec<f64>) {
        let n = |set: MaskSet| d.segments_without(set) as f64;
        let p = &self.parts;
        let rho: Vec<Vec<f64>> = (p.iter())
            .map(|g| {
                (p.iter())
                    .map(|h| n(g.1 | h.1) / (n(g.1) * n(h.1)).sqrt().max(1.0))
                    .collect()
            })
            .collect();
        let (mut mean, mut var) = (vec![f64::NAN; self.bins], vec![f64::NAN; self.bins]);
        for k in 0..self.bins {
            let ok = |g: &Part| g.2.get(k).is_some_and(|v| v.is_finite());
            let weight: f64 = p.iter().filter(|g| ok(g)).map(|g| g.0).sum();
            if weight == 0.0 {
                continue;
            }
            mean[k] = p
                .iter()
                .filter(|g| ok(g))
                .map(|g| g.0 * g.2[k])
                .sum::<f64>()
                / weight;
            let sd = |g: &Part| g.3.map_or(f64::NAN, |v| v[k].max(0.0).sqrt());
            let mut v = 0.0;
            for (x, g) in p.iter().enumerate().filter(|(_, g)| ok(g)) {
                for (y, h) in p.iter().enumerate().filter(|(_, h)| ok(h)) {
                    v += g.0 * h.0 * rho[x][y] * sd(g) * sd(h);
                }
            }
            var[k] = v / (weight * weight);
        }
        (mean, var)
    }
}

/// The estimates of `d`, whose segments lack some sensor: see the module.
pub(super) fn estimate_gapped(
    d: &Density,
    layout: &Layout,
    wanted: &[usize],
    fit: Fit,
    groups: bool,
) -> Estimates {
    let n = layout.sensors.len();
    let channels = layout.channels();
    let bit = |i: usize| 1u64 << i;
    let fit_bins: &[usize] = match &fit {
        Fit::Over(bins) => bins,
        Fit::Given(_) => &[],
    };
    let asked = wanted.iter().chain(fit_bins).max().map_or(0, |k| k + 1);
    let bins = d.all.bins().min(asked);
    // The matrices asked for, by the masks they leave out.
    let mut matrices: Vec<(MaskSet, Arc<CsdMatrix>)> = Vec::new();
    let mut matrix = |set: MaskSet| -> Arc<CsdMatrix> {
        if let Some((_, m)) = matrices.iter().find(|(s, _)| *s == set) {
            return Arc::clone(m);
        }
        let m = d.without(set);
        matrices.push((set, Arc::clone(&m)));
        m
    };

    // The triples, grouped by the segments they lack.
    let mut sets: Vec<(MaskSet, Vec<u64>)> = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let t = bit(i) | bit(j) | bit(k);
                let set = d.lacking(t);
                if d.segments_without(set) == 0 {
                    continue;
                }
                match sets.iter_mut().find(|(s, _)| *s == set) {
                    Some((_, ts)) => ts.push(t),
                    None => sets.push((set, vec![t])),
                }
            }
        }
    }
    let mut found: Vec<Group> = sets
        .into_iter()
        .map(|(set, triples)| {
            let m = matrix(set);
            let allowed =
                |i: usize, j: usize, k: usize| triples.contains(&(bit(i) | bit(j) | bit(k)));
            let plan = BinPlan::among(layout, Some(&allowed));
            let mut core = Core::new(&m, layout, &plan, wanted, fit_bins, groups);
            let relative = match fit {
                Fit::Over(_) => core.relative(&m, layout, &plan),
                Fit::Given(_) => vec![None; n],
            };
            Group {
                set,
                m,
                plan,
                core,
                relative,
            }
        })
        .collect();

    // Each sensor's response from the group with the most segments that
    // gives one.
    let relative: Vec<Option<RelativeResponse>> = match fit {
        Fit::Given(given) => given,
        Fit::Over(_) => (0..n)
            .map(|i| {
                (found.iter())
                    .filter(|g| g.relative[i].is_some())
                    .max_by_key(|g| (g.m.segments, std::cmp::Reverse(g.set)))
                    .and_then(|g| g.relative[i].clone())
            })
            .collect(),
    };

    let mut three = Vec::with_capacity(channels);
    let mut three_var = Vec::with_capacity(channels);
    let mut multi = Vec::with_capacity(channels);
    let mut multi_var = Vec::with_capacity(channels);
    let mut rotated = Vec::with_capacity(channels);
    let mut rotated_var = Vec::with_capacity(channels);
    let mut two = Vec::with_capacity(channels);
    let mut psd = Vec::with_capacity(channels);
    let mut channel_segments = Vec::with_capacity(channels);
    let mut ill_conditioned = vec![vec![false; bins]; n];
    let turned: Vec<_> = (found.iter_mut())
        .map(|g| {
            rotated_three_channel(
                &g.m,
                layout,
                wanted,
                &g.plan.multi_pairs,
                &relative,
                (g.core.k_eff, g.core.three_f),
            )
        })
        .collect();
    let mut bias_corrected = !found.is_empty();
    for (i, s) in layout.sensors.iter().enumerate() {
        for c in 0..s.channels.len() {
            let a = s.offset + c;
            let (mut t, mut m, mut r) = (Mean::new(bins), Mean::new(bins), Mean::new(bins));
            let mut has_multi = false;
            let mut has_rotated = false;
            // The segments every group used leaves out.
            let mut left_out: MaskSet = MaskSet::MAX;
            for (g, (rot, rot_var)) in found.iter().zip(&turned) {
                let k = g.m.segments as f64;
                let three_pairs = g.plan.three_pairs[i][c].len() as f64;
                let multi_pairs = g.plan.multi_pairs[i].len() as f64;
                if three_pairs == 0.0 && multi_pairs == 0.0 {
                    continue;
                }
                left_out &= g.set;
                bias_corrected &= g.core.bias_corrected;
                if three_pairs > 0.0 {
                    let var = &g.core.three_channel_var[a];
                    t.add(&g.core.three_channel[a], Some(var), k * three_pairs, g.set);
                }
                if let (Some(v), Some(var)) = (&g.core.multi_axis[a], &g.core.multi_axis_var[a]) {
                    has_multi = true;
                    m.add(v, Some(var), k * multi_pairs, g.set);
                }
                if let (Some(v), Some(var)) = (&rot[a], &rot_var[a]) {
                    has_rotated = true;
                    r.add(v, Some(var), k * multi_pairs, g.set);
                }
                for (x, ill) in ill_conditioned[i].iter_mut().enumerate() {
                    *ill |= g.core.ill_conditioned[i].get(x).copied().unwrap_or(false);
                }
            }
            // No triple with this channel: Holcomb's bound from each other
            // sensor that has it, over the segments the two share.
            let mut bounds: Vec<(f64, MaskSet, Vec<f64>)> = Vec::new();
            if !t.used() {
                for (o, other) in layout.sensors.iter().enumerate() {
                    if o == i || other.channels.len() <= c {
                        continue;
                    }
                    let set = d.lacking(bit(i) | bit(o));
                    let segments = d.segments_without(set);
                    if segments == 0 {
                        continue;
                    }
                    let pm = matrix(set);
                    let b = other.offset + c;
                    let bound: Vec<f64> = (0..bins)
                        .map(|k| pm.psd(k, a) - pm.get(k, a, b).norm())
                        .collect();
                    bounds.push((segments as f64, set, bound));
                    left_out &= set;
                }
            }
            let mut holcomb = Mean::new(bins);
            for (w, set, bound) in &bounds {
                holcomb.add(bound, None, *w, *set);
            }
            let own = matrix(d.lacking(bit(i)));
            psd.push((0..bins).map(|k| own.psd(k, a)).collect::<Vec<f64>>());
            channel_segments.push(if left_out == MaskSet::MAX {
                0
            } else {
                d.segments_without(left_out)
            });
            let (v, var) = t.finish(d);
            three.push(v);
            three_var.push(var);
            let (v, var) = m.finish(d);
            multi.push(has_multi.then_some(v));
            multi_var.push(has_multi.then_some(var));
            let (v, var) = r.finish(d);
            rotated.push(has_rotated.then_some(v));
            rotated_var.push(has_rotated.then_some(var));
            two.push(holcomb.finish(d).0);
        }
    }
    let pairs = (0..n)
        .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
        .filter_map(|(i, j)| {
            let set = d.lacking(bit(i) | bit(j));
            (d.segments_without(set) > 0).then(|| (i, j, matrix(set)))
        })
        .collect();
    let sampling = &layout.sampling;
    Estimates {
        freqs: d.all.freqs.clone(),
        segments: d.segments(),
        k_eff: sampling.k_eff(d.segments()),
        channel_k_eff: channel_segments
            .iter()
            .map(|&k| sampling.k_eff(k))
            .collect(),
        channel_segments,
        pairs,
        bias_corrected,
        psd,
        three_channel: three,
        multi_axis: multi,
        three_channel_var: three_var,
        multi_axis_var: multi_var,
        three_channel_rotated: rotated,
        three_channel_rotated_var: rotated_var,
        two_sensor: two,
        ill_conditioned,
        relative,
        matrix: Arc::clone(&d.all),
    }
}

#[cfg(test)]
mod tests {
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};

    use super::super::groups::tests::layout;
    use super::super::{Fit, ci90, estimate_density};
    use crate::pipeline::csd::CsdSum;
    use crate::pipeline::presence::{Density, PartialDensity};
    use crate::pipeline::spectra::Spectrum;
    use std::sync::Arc;

    /// Monte Carlo: four co-aligned triaxial sensors under isotropic
    /// motion 20 dB above their unequal noises, 40 independent segments,
    /// the fourth sensor in the last `40 - from` only. Its estimates, from
    /// 15 segments, keep their bias correction (mean ratio to the truth 1
    /// within 3 %, where uncorrected it would be 0.80 for the multi-axis
    /// and 0.93 for the three-channel), and their 90 % band intervals
    /// cover the truth as often as the same sensors' with no gap (within
    /// 2.5 points; four sensors' intervals are a little wide either way,
    /// 94-95 %: the mean over three pairs scatters less than one pair);
    /// so do the first sensor's, whose pairs rest on 40 and 15 segments.
    #[test]
    fn estimates_from_fewer_segments_keep_their_correction_and_coverage() {
        let gapped = monte_carlo(25);
        let whole = monte_carlo(0);
        for ((what, mean, coverage), (_, _, want)) in gapped.iter().zip(&whole) {
            println!(
                "{what}: mean ratio {mean:.3}, band coverage {coverage:.3} (no gap: {want:.3})"
            );
            assert!((mean - 1.0).abs() < 0.03, "{what}: mean {mean}");
            assert!(
                (coverage - want).abs() < 0.025,
                "{what}: {coverage} against {want}"
            );
            assert!((0.86..=0.97).contains(coverage), "{what}: {coverage}");
        }
    }

    /// The test above with the fourth sensor out of the first `from`
    /// segments: per sensor (the first, the fourth) and method, the mean
    /// ratio of the estimate to the truth and its bands' coverage.
    fn monte_carlo(from: usize) -> Vec<(String, f64, f64)> {
        let mut layout = layout(&[3, 3, 3, 3]);
        layout.sampling.rho2.clear();
        layout.sampling.bin_corr.clear();
        layout.sampling.enabled = true;
        let (bins, channels, segments) = (49, 12, 40);
        let noise = [1.0, 2.0, 0.5, 1.5];
        let gain = [1.0, 1.02, 0.97, 1.05];
        let motion = 100.0;
        let wanted: Vec<usize> = (1..bins).collect();
        let bands: Vec<Vec<usize>> = wanted.chunks(16).map(|c| c.to_vec()).collect();
        let freqs: Vec<f64> = (0..bins).map(|k| k as f64).collect();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(38);
        let mut normal = |var: f64| -> (f64, f64) {
            let s = (var / 2.0).sqrt();
            let (a, b): (f64, f64) = (
                StandardNormal.sample(&mut rng),
                StandardNormal.sample(&mut rng),
            );
            (a * s, b * s)
        };
        let mut ratios = [[0.0f64; 2]; 2];
        let mut covered = [[0usize; 2]; 2];
        let (realizations, mut estimates, mut intervals) = (150, 0, 0);
        for _ in 0..realizations {
            let mut all = CsdSum::new(bins, channels);
            let mut partial = CsdSum::new(bins, channels);
            let mut x = Spectrum {
                re: vec![0.0; channels * bins],
                im: vec![0.0; channels * bins],
            };
            for m in 0..segments {
                for k in 0..bins {
                    let z: [(f64, f64); 3] = std::array::from_fn(|_| normal(motion));
                    for a in 0..channels {
                        let (s, c) = (a / 3, a % 3);
                        let e = normal(noise[s]);
                        let at = a * bins + k;
                        x.re[at] = gain[s] * z[c].0 + e.0;
                        x.im[at] = gain[s] * z[c].1 + e.1;
                        if s == 3 && m < from {
                            (x.re[at], x.im[at]) = (0.0, 0.0);
                        }
                    }
                }
                all.add(&x);
                if m < from {
                    partial.add(&x);
                }
            }
            let scale = vec![1.0; bins];
            let mut d = Density::whole(Arc::new(all.density(&scale, &freqs)));
            if from > 0 {
                d.partial.push(PartialDensity {
                    mask: 0b0111,
                    matrix: Arc::new(partial.density(&scale, &freqs)),
                });
            }
            let e = estimate_density(&d, &layout, &wanted, Fit::Over(&[]));
            assert_eq!(e.channel_segments[9], (segments - from) as u64);
            assert_eq!(e.channel_segments[0], segments as u64);
            assert!(e.bias_corrected);
            estimates += 3 * wanted.len();
            intervals += 3 * bands.len();
            for (x, s) in [0, 3].into_iter().enumerate() {
                for c in 0..3 {
                    let a = 3 * s + c;
                    let methods = [
                        (
                            e.multi_axis[a].as_ref().unwrap(),
                            e.multi_axis_var[a].as_ref().unwrap(),
                        ),
                        (&e.three_channel[a], &e.three_channel_var[a]),
                    ];
                    for (y, (est, var)) in methods.into_iter().enumerate() {
                        ratios[x][y] += wanted.iter().map(|&k| est[k] / noise[s]).sum::<f64>();
                        for band in &bands {
                            let n = band.len() as f64;
                            let mean = band.iter().map(|&k| est[k]).sum::<f64>() / n;
                            let v = layout.sampling.band_mean_variance(band, var);
                            let [lo, hi] = ci90(mean, v).unwrap();
                            covered[x][y] += usize::from(lo <= noise[s] && noise[s] <= hi);
                        }
                    }
                }
            }
        }
        let mut out = Vec::new();
        for (x, sensor) in ["s0", "s3"].iter().enumerate() {
            for (y, method) in ["multi-axis", "three-channel"].iter().enumerate() {
                out.push((
                    format!("{sensor} {method}"),
                    ratios[x][y] / estimates as f64,
                    covered[x][y] as f64 / intervals as f64,
                ));
            }
        }
        out
    }
}
