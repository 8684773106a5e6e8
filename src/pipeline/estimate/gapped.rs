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

/// A weighted mean per bin: the estimates, their weights, and the
/// weighted standard deviations (the estimates of one channel from
/// different triples share its own spectrum: their errors are taken as
/// fully correlated, so the standard deviations average).
struct Mean {
    sum: Vec<f64>,
    weight: Vec<f64>,
    sd: Vec<f64>,
}

impl Mean {
    fn new(bins: usize) -> Self {
        Self {
            sum: vec![0.0; bins],
            weight: vec![0.0; bins],
            sd: vec![0.0; bins],
        }
    }

    fn add(&mut self, est: &[f64], var: Option<&[f64]>, w: f64) {
        for k in 0..self.sum.len().min(est.len()) {
            if est[k].is_finite() && w > 0.0 {
                self.sum[k] += w * est[k];
                self.weight[k] += w;
                if let Some(v) = var {
                    self.sd[k] += w * v[k].max(0.0).sqrt();
                }
            }
        }
    }

    fn used(&self) -> bool {
        self.weight.iter().any(|&w| w > 0.0)
    }

    /// The means and variances (NaN where nothing was added).
    fn finish(self) -> (Vec<f64>, Vec<f64>) {
        let mean = (self.sum.iter().zip(&self.weight))
            .map(|(s, &w)| if w > 0.0 { s / w } else { f64::NAN })
            .collect();
        let var = (self.sd.iter().zip(&self.weight))
            .map(|(s, &w)| if w > 0.0 { (s / w).powi(2) } else { f64::NAN })
            .collect();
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
                    t.add(&g.core.three_channel[a], Some(var), k * three_pairs);
                }
                if let (Some(v), Some(var)) = (&g.core.multi_axis[a], &g.core.multi_axis_var[a]) {
                    has_multi = true;
                    m.add(v, Some(var), k * multi_pairs);
                }
                if let (Some(v), Some(var)) = (&rot[a], &rot_var[a]) {
                    has_rotated = true;
                    r.add(v, Some(var), k * multi_pairs);
                }
                for (x, ill) in ill_conditioned[i].iter_mut().enumerate() {
                    *ill |= g.core.ill_conditioned[i].get(x).copied().unwrap_or(false);
                }
            }
            // No triple with this channel: Holcomb's bound from each other
            // sensor that has it, over the segments the two share.
            let mut holcomb = Mean::new(bins);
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
                    holcomb.add(&bound, None, segments as f64);
                    left_out &= set;
                }
            }
            let own = matrix(d.lacking(bit(i)));
            psd.push((0..bins).map(|k| own.psd(k, a)).collect::<Vec<f64>>());
            channel_segments.push(if left_out == MaskSet::MAX {
                0
            } else {
                d.segments_without(left_out)
            });
            let (v, var) = t.finish();
            three.push(v);
            three_var.push(var);
            let (v, var) = m.finish();
            multi.push(has_multi.then_some(v));
            multi_var.push(has_multi.then_some(var));
            let (v, var) = r.finish();
            rotated.push(has_rotated.then_some(v));
            rotated_var.push(has_rotated.then_some(var));
            two.push(holcomb.finish().0);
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
    drop(found);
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
        sensor_offsets: layout.sensors.iter().map(|s| s.offset).collect(),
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
