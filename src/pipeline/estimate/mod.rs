//! The estimators, per frequency bin, from the averaged cross-spectral
//! matrix of all channels (`docs/method.md`):
//! - three-channel (Sleeman et al. 2006): `N_a = Re(S_aa - S_ab S_da / S_db)`
//!   for channel a and the channels b, d at the same position in two others;
//! - multi-axis (Zhu, Au & Wang 2019): `N_i = S_ii - S_ij S_kj^-1 S_ki` with
//!   the sensors' 2x2 or 3x3 blocks, by a linear solve;
//! - relative response `S_ik S_jk^-1 = A_i A_j^-1`: rotation, gains, delay.
//!
//! With more than three sensors each estimate is the mean over all pairs
//! (j, k) of the other sensors that have the channel (three-channel) or the
//! same channel count (multi-axis, relative response).

mod bin_plan;
mod bins;
mod gapped;
mod groups;
mod kernels;
mod lanes;
mod quad;
mod response;
mod rotated;

use std::sync::Arc;

use nalgebra::Matrix3;
use rustfft::num_complex::Complex64;
use serde::Serialize;

use crate::config::Config;
use crate::format::wire::WireFormat;
use crate::pipeline::csd::CsdMatrix;
use crate::pipeline::frame::Frame;
use crate::pipeline::presence::Density;
use bin_plan::{BinPlan, MULTI, MULTI_PROD, ROW, THREE, THREE_PROD, TWO};
use bins::{over_chunks, pass_one};
use response::fit_response;
use rotated::rotated_three_channel;

/// Above this (pivot-ratio estimate of the) condition number of `S_kj` a
/// multi-axis bin is flagged: the motion does not excite every axis there.
pub const ILL_CONDITIONED: f64 = 1e4;
/// Bins count as motion-dominated for the relative response when every
/// channel of both sensors has a multi-axis SNR of at least this (20 dB).
pub const RESPONSE_MIN_SNR: f64 = 100.0;

/// Where each sensor's channels sit among all channels, and how estimates
/// from their spectra are corrected for the number of segments.
#[derive(Debug, Clone)]
pub struct Layout {
    pub sensors: Vec<SensorSlot>,
    pub sampling: Sampling,
    /// The bins inside the bands: where the records fit the sensors'
    /// relative responses, and spectra.csv rotates by the same ones.
    pub band_bins: Vec<usize>,
}

/// The estimators' finite-sample bias and its correction.
///
/// With K independent segments the averaged matrix is a complex Wishart
/// matrix over K. Its three-channel estimate comes out low by a factor
/// of about `1 - 1/K`, and its multi-axis estimate by `1 - n/K` (n channels per
/// sensor): the solve against `S_kj` uses up n degrees of freedom, as a
/// regression on n regressors does. Overlapping segments are not
/// independent; Welch's equivalent number is
/// `K_eff = K / (1 + 2 sum_m (1 - m/K) rho(m)^2)`, with `rho(m)` the
/// window's correlation with itself m hops on (0.167 for Hann at 50 %).
/// The correction multiplies by `K_eff / (K_eff - 1)` and
/// `K_eff / (K_eff - n)`. It is exact while the motion dominates (the
/// Monte Carlo tests check 13 to 350 segments); at an SNR near 0 dB with
/// fewer than about 20 segments the multi-axis estimate is biased less
/// than `n/K`, and the correction overshoots (+0.3 dB at 13 segments).
///
/// The same window statistics give the estimates' sampling variance (see
/// [`estimate`]): `K_eff` segments, and how strongly neighbouring bins are
/// correlated (`bin_corr`), which a band mean's variance needs.
#[derive(Debug, Clone, Default)]
pub struct Sampling {
    /// Correct the bias (`[spectra] bias_correction`).
    pub enabled: bool,
    /// `rho(m)^2` for m = 1, 2, ... while segments overlap.
    pub rho2: Vec<f64>,
    /// Correlation of the estimates d = 1, 2, ... bins apart:
    /// `|sum w^2 e^{-2 pi i d t / L}|^2 / (sum w^2)^2` (4/9 and 1/36 for Hann).
    pub bin_corr: Vec<f64>,
}

impl Sampling {
    pub fn new(spectra: &crate::config::SpectraConfig) -> Self {
        let w = crate::pipeline::spectra::window(spectra.window, spectra.segment_len);
        let hop = crate::pipeline::segment::hop(spectra.segment_len, spectra.overlap);
        let energy: f64 = w.iter().map(|x| x * x).sum();
        let rho2 = (1..)
            .map(|m| m * hop)
            .take_while(|&shift| shift < w.len())
            .map(|shift| {
                let r: f64 = w.iter().zip(&w[shift..]).map(|(a, b)| a * b).sum::<f64>() / energy;
                r * r
            })
            .collect();
        let len = w.len() as f64;
        let bin_corr = (1..)
            .map(|d: usize| {
                let (mut re, mut im) = (0.0, 0.0);
                for (t, x) in w.iter().enumerate() {
                    let a = -2.0 * std::f64::consts::PI * d as f64 * t as f64 / len;
                    re += x * x * a.cos();
                    im += x * x * a.sin();
                }
                (re * re + im * im) / (energy * energy)
            })
            .take_while(|&c| c > 1e-4)
            .take(16)
            .collect();
        Self {
            enabled: spectra.bias_correction,
            rho2,
            bin_corr,
        }
    }

    /// Variance of the mean of estimates with variances `var` at
    /// consecutive bins `bins`, neighbours correlated as `bin_corr` says.
    pub fn band_mean_variance(&self, bins: &[usize], var: &[f64]) -> f64 {
        let m = bins.len() as f64;
        let mut total = 0.0;
        for (x, &k) in bins.iter().enumerate() {
            total += var[k];
            for (d, c) in self.bin_corr.iter().enumerate() {
                if let Some(&k2) = bins.get(x + d + 1) {
                    if k2 == k + d + 1 {
                        total += 2.0 * c * (var[k] * var[k2]).sqrt();
                    }
                }
            }
        }
        total / (m * m)
    }

    /// Welch's equivalent number of independent segments among `k`.
    pub fn k_eff(&self, k: u64) -> f64 {
        let kf = k as f64;
        let sum: f64 = self
            .rho2
            .iter()
            .enumerate()
            .map(|(i, r2)| (1.0 + i as f64, r2))
            .take_while(|(m, _)| *m < kf)
            .map(|(m, r2)| (1.0 - m / kf) * r2)
            .sum();
        kf / (1.0 + 2.0 * sum)
    }

    /// The factor for an estimate that uses up `n` degrees of freedom, if
    /// the correction applies (enabled, and more than 2n segments' worth).
    pub fn factor(&self, k_eff: f64, n: usize) -> Option<f64> {
        (self.enabled && k_eff > 2.0 * n as f64).then(|| k_eff / (k_eff - n as f64))
    }
}

#[derive(Debug, Clone)]
pub struct SensorSlot {
    pub name: String,
    /// The name is a SEED `NET.STA.LOC` and the channels SEED codes.
    pub seed: bool,
    pub channels: Vec<String>,
    pub unit: String,
    /// Index of the sensor's first channel among all channels.
    pub offset: usize,
    /// The frame its orientation is told in: east-north-up for SEED data
    /// (miniSEED files, SeedLink), the channels' own for boards.
    pub frame: crate::pipeline::frame::Frame,
}

impl Layout {
    pub fn new(config: &Config) -> Self {
        let mut offset = 0;
        let sensors = config
            .sensor
            .iter()
            .map(|s| {
                let slot = SensorSlot {
                    name: s.label().to_string(),
                    seed: s.id.is_some(),
                    channels: s.channels.clone(),
                    unit: s.unit.clone(),
                    offset,
                    frame: match s.format {
                        WireFormat::Mseed | WireFormat::Seedlink => Frame::of_seed(&s.channels),
                        _ => Frame::Channels,
                    },
                };
                offset += s.channels.len();
                slot
            })
            .collect();
        Self {
            sensors,
            sampling: Sampling::new(&config.spectra),
            band_bins: crate::pipeline::plan::band_bins(config),
        }
    }

    pub fn channels(&self) -> usize {
        self.sensors.iter().map(|s| s.channels.len()).sum()
    }

    /// Whether the multi-axis method applies to sensor i (2-3 channels and
    /// two other sensors with the same count).
    pub fn multi_axis_pairs(&self, i: usize) -> Vec<(usize, usize)> {
        let n = self.sensors[i].channels.len();
        if !(2..=3).contains(&n) {
            return Vec::new();
        }
        self.other_pairs(i, |s| s.channels.len() == n)
    }

    /// Whether channel `c` of sensor `i` gets Holcomb's two-sensor bound:
    /// one other sensor alone has that channel (see `estimate_bin`).
    pub fn has_two_sensor(&self, i: usize, c: usize) -> bool {
        let has = |o: &SensorSlot| o.channels.len() > c;
        self.other_pairs(i, has).is_empty()
            && (0..self.sensors.len())
                .filter(|&o| o != i && has(&self.sensors[o]))
                .count()
                == 1
    }

    fn other_pairs(&self, i: usize, ok: impl Fn(&SensorSlot) -> bool) -> Vec<(usize, usize)> {
        let others: Vec<usize> = (0..self.sensors.len())
            .filter(|&j| j != i && ok(&self.sensors[j]))
            .collect();
        let mut pairs = Vec::new();
        for (x, &j) in others.iter().enumerate() {
            for &k in &others[x + 1..] {
                pairs.push((j, k));
            }
        }
        pairs
    }
}

/// Everything estimated from one averaged matrix.
#[derive(Debug, Clone)]
pub struct Estimates {
    pub freqs: Vec<f64>,
    pub segments: u64,
    /// Welch's equivalent number of independent segments.
    pub k_eff: f64,
    /// Per channel: the segments its noise estimates rest on (all of them
    /// but where its sensor, or every sensor it was paired with, was out),
    /// and their `k_eff`. Its PSD rests on the segments its sensor is in.
    pub channel_segments: Vec<u64>,
    pub channel_k_eff: Vec<f64>,
    /// Where some segments lack a sensor: per pair of sensors (i < j), the
    /// average over the segments both are in, for their coherence (else
    /// `matrix` serves every pair).
    pub pairs: Vec<(usize, usize, Arc<CsdMatrix>)>,
    /// Both noise estimates were corrected for `k_eff` (see [`Sampling`]).
    pub bias_corrected: bool,
    /// Per channel (all sensors in order), per bin; unit^2/Hz.
    pub psd: Vec<Vec<f64>>,
    /// NaN where no two other sensors have the channel.
    pub three_channel: Vec<Vec<f64>>,
    /// None for channels of sensors the multi-axis method cannot serve.
    pub multi_axis: Vec<Option<Vec<f64>>>,
    /// Sampling variances of the two estimates (same layout), from the
    /// delta method: see [`estimate`].
    pub three_channel_var: Vec<Vec<f64>>,
    pub multi_axis_var: Vec<Option<Vec<f64>>>,
    /// Where only one other sensor has the channel: the two-sensor
    /// (Holcomb) estimate `S_aa - |S_ab|`, an upper bound (gain mismatch,
    /// misalignment and incoherence only add to it); NaN elsewhere.
    pub two_sensor: Vec<Vec<f64>>,
    /// Three-channel with the other sensors rotated onto this one by the
    /// estimated relative responses (the USGS ASL "nine-input" way); None
    /// where a response is missing. And its variance.
    pub three_channel_rotated: Vec<Option<Vec<f64>>>,
    pub three_channel_rotated_var: Vec<Option<Vec<f64>>>,
    /// Per sensor, per bin: `S_kj` ill-conditioned for some pair.
    pub ill_conditioned: Vec<Vec<bool>>,
    /// Per sensor: its response relative to the first sensor (None for the
    /// first sensor itself, or where it cannot be estimated).
    pub relative: Vec<Option<RelativeResponse>>,
    /// Shared, not copied: the spectra writer takes it as it is.
    pub matrix: Arc<CsdMatrix>,
}

impl Estimates {
    /// The average over the segments sensors `i` and `j` (of the layout)
    /// are both in; None where they share none.
    pub fn pair_matrix(&self, i: usize, j: usize) -> Option<&CsdMatrix> {
        if self.pairs.is_empty() {
            return Some(&self.matrix);
        }
        let key = (i.min(j), i.max(j));
        (self.pairs.iter())
            .find(|(a, b, _)| (*a, *b) == key)
            .map(|(_, _, m)| &**m)
    }
}

/// Sensor i against the reference j: `A_i A_j^-1 = D R^T exp(-2 pi i f tau)`.
#[derive(Debug, Clone, Serialize)]
pub struct RelativeResponse {
    pub reference: String,
    /// Total rotation angle, degrees.
    pub rotation_deg: f64,
    /// R_i = R_j R_rel with R_rel = Rz(yaw) Ry(pitch) Rx(roll); for biaxial
    /// sensors only the yaw.
    pub yaw_deg: f64,
    pub pitch_deg: Option<f64>,
    pub roll_deg: Option<f64>,
    /// The frame yaw, pitch and roll are told in: "ENU" (east, north, up,
    /// from SEED orientation codes: yaw is about the vertical,
    /// counterclockwise seen from above) or "channels" (a board's x, y, z).
    pub frame: &'static str,
    /// In the ENU frame: how far the sensor's north axis is turned east of
    /// the reference's, clockwise seen from above (the seismological
    /// azimuth; minus the yaw).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub azimuth_deg: Option<f64>,
    /// Relative gain of each channel (row norms of A_i A_j^-1).
    pub gain: Vec<f64>,
    /// How much sensor i's record lags the reference's, seconds.
    pub time_offset_s: f64,
    /// Bins averaged (motion-dominated).
    pub bins: usize,
    /// `A_i A_j^-1` holds a reflection: a channel of reversed polarity (or
    /// too few segments yet).
    pub reflection: bool,
    /// The channel whose sign flip makes `A_i A_j^-1` a rotation, where a
    /// reflection was found; the rotation is then that of the flipped matrix.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reversed_channel: Option<String>,
    /// `A_i A_j^-1` with the delay taken out (real; for biaxial sensors the
    /// 2x2 block, padded with 1): what the de-rotated estimate rotates by.
    #[serde(skip)]
    pub matrix: Matrix3<f64>,
}

/// Motion-dominated bins below which a relative response is withheld.
pub const RESPONSE_MIN_BINS: usize = 10;

/// Estimates at the bins `wanted` (NaN elsewhere): records need only the
/// bins of their bands, spectra.csv needs them all.
pub fn estimate(m: Arc<CsdMatrix>, layout: &Layout, wanted: &[usize]) -> Estimates {
    estimate_fitting(m, layout, wanted, wanted)
}

/// As [`estimate`], with the relative responses fit over the bins of
/// `fit` (sorted) among `wanted`.
pub fn estimate_fitting(
    m: Arc<CsdMatrix>,
    layout: &Layout,
    wanted: &[usize],
    fit: &[usize],
) -> Estimates {
    estimate_with(m, layout, wanted, Fit::Over(fit))
}

/// Where the relative responses (for the de-rotated three-channel) come
/// from.
pub enum Fit<'a> {
    /// Fit over these bins (sorted) among those wanted.
    Over(&'a [usize]),
    /// Fit before, over other bins of the same record: a stretch of bins
    /// estimated on its own (spectra.csv a chunk at a time).
    Given(Vec<Option<RelativeResponse>>),
}

/// Estimates of a stretch of segments some of which may lack a sensor
/// (see [`gapped`]): with everyone in every segment, [`estimate_with`]'s.
pub fn estimate_density(d: &Density, layout: &Layout, wanted: &[usize], fit: Fit) -> Estimates {
    if d.partial.is_empty() {
        estimate_with(Arc::clone(&d.all), layout, wanted, fit)
    } else {
        gapped::estimate_gapped(d, layout, wanted, fit, true)
    }
}

/// As [`estimate`], with the relative responses from `fit`.
pub fn estimate_with(m: Arc<CsdMatrix>, layout: &Layout, wanted: &[usize], fit: Fit) -> Estimates {
    estimate_in(m, layout, wanted, fit, true)
}

/// [`estimate_with`], four neighbouring bins at a time where `groups`
/// (the same bits either way; the tests compare the two).
fn estimate_in(
    m: Arc<CsdMatrix>,
    layout: &Layout,
    wanted: &[usize],
    fit: Fit,
    groups: bool,
) -> Estimates {
    let fit_bins: &[usize] = match &fit {
        Fit::Over(bins) => bins,
        Fit::Given(_) => &[],
    };
    let plan = BinPlan::new(layout);
    let mut core = Core::new(&m, layout, &plan, wanted, fit_bins, groups);
    let relative: Vec<Option<RelativeResponse>> = match fit {
        Fit::Given(relative) => relative,
        Fit::Over(_) => core.relative(&m, layout, &plan),
    };
    let (three_channel_rotated, three_channel_rotated_var) = rotated_three_channel(
        &m,
        layout,
        wanted,
        &plan.multi_pairs,
        &relative,
        (core.k_eff, core.three_f),
    );
    let channels = layout.channels();
    Estimates {
        freqs: m.freqs.clone(),
        segments: m.segments,
        k_eff: core.k_eff,
        channel_segments: vec![m.segments; channels],
        channel_k_eff: vec![core.k_eff; channels],
        pairs: Vec::new(),
        bias_corrected: core.bias_corrected,
        psd: core.psd,
        three_channel: core.three_channel,
        multi_axis: core.multi_axis,
        three_channel_var: core.three_channel_var,
        multi_axis_var: core.multi_axis_var,
        three_channel_rotated,
        three_channel_rotated_var,
        two_sensor: core.two_sensor,
        ill_conditioned: core.ill_conditioned,
        relative,
        matrix: m,
    }
}

/// Both noise estimates, bias-corrected, with their variances, and the
/// relative responses' terms, from one matrix and the pairs `plan` names.
struct Core {
    psd: Vec<Vec<f64>>,
    three_channel: Vec<Vec<f64>>,
    two_sensor: Vec<Vec<f64>>,
    multi_axis: Vec<Option<Vec<f64>>>,
    three_channel_var: Vec<Vec<f64>>,
    multi_axis_var: Vec<Option<Vec<f64>>>,
    ill_conditioned: Vec<Vec<bool>>,
    /// Per response plan, its motion-dominated bins' terms.
    good: Vec<Vec<(usize, Matrix3<Complex64>)>>,
    k_eff: f64,
    bias_corrected: bool,
    /// The three-channel estimate's correction factor (1 where none).
    three_f: f64,
}

impl Core {
    fn new(
        m: &CsdMatrix,
        layout: &Layout,
        plan: &BinPlan,
        wanted: &[usize],
        fit_bins: &[usize],
        groups: bool,
    ) -> Self {
        // Up to the last bin asked for: the whole record's matrix keeps every
        // bin, and its records read only the bands'.
        let asked = wanted.iter().chain(fit_bins).max().map_or(0, |k| k + 1);
        let bins = m.bins().min(asked);
        let channels = layout.channels();
        let psd: Vec<Vec<f64>> = (0..channels)
            .map(|a| (0..bins).map(|k| m.psd(k, a)).collect())
            .collect();

        let mut three_channel = vec![vec![f64::NAN; bins]; channels];
        let mut two_sensor = vec![vec![f64::NAN; bins]; channels];
        let mut multi_axis: Vec<Option<Vec<f64>>> = vec![None; channels];
        // `Cov(u) Cov(v)` per channel and bin, for the variances.
        let mut three_prod = vec![vec![f64::NAN; bins]; channels];
        let mut multi_prod: Vec<Option<Vec<f64>>> = vec![None; channels];
        let mut ill_conditioned = vec![vec![false; bins]; layout.sensors.len()];
        for (a, has) in plan.has_multi.iter().enumerate() {
            if *has {
                multi_axis[a] = Some(vec![f64::NAN; bins]);
                multi_prod[a] = Some(vec![f64::NAN; bins]);
            }
        }
        let mut good: Vec<Vec<(usize, Matrix3<Complex64>)>> =
            plan.responses.iter().map(|_| Vec::new()).collect();
        let parts = over_chunks(wanted, plan.work(wanted.len()), |chunk, tile| {
            pass_one(m, layout, plan, &psd, fit_bins, chunk, tile, groups)
        });
        let sensors = layout.sensors.len();
        for (chunk, part) in parts {
            for (at, &k) in chunk.iter().enumerate() {
                let row = &part.rows[at * channels * ROW..(at + 1) * channels * ROW];
                for a in 0..channels {
                    let r = &row[a * ROW..(a + 1) * ROW];
                    three_channel[a][k] = r[THREE];
                    two_sensor[a][k] = r[TWO];
                    three_prod[a][k] = r[THREE_PROD];
                    if let (Some(v), Some(p)) = (&mut multi_axis[a], &mut multi_prod[a]) {
                        v[k] = r[MULTI];
                        p[k] = r[MULTI_PROD];
                    }
                }
                for (i, ill) in ill_conditioned.iter_mut().enumerate() {
                    ill[k] = part.ill[at * sensors + i];
                }
            }
            for (all, found) in good.iter_mut().zip(part.good) {
                all.extend(found);
            }
        }

        let k_eff = layout.sampling.k_eff(m.segments);
        let max_n = layout
            .sensors
            .iter()
            .map(|s| s.channels.len())
            .max()
            .unwrap_or(1);
        let bias_corrected = layout.sampling.factor(k_eff, max_n).is_some();
        // Delta method: per segment the estimate is Re(u_c v_c*), so its
        // variance is (Cov(u)_cc Cov(v)_cc + N_c^2) / (2 K), with the n degrees
        // of freedom the estimate uses up taken off K as for a regression's
        // residual variance: K_eff - n (1 for three-channel). A correction
        // factor f scales it by f^2.
        let variance = |n: f64, prod: f64, f: f64, used: usize| {
            (prod + n * n) * f * f / (2.0 * (k_eff - used as f64).max(1.0))
        };
        let three_f = layout
            .sampling
            .factor(k_eff, 1)
            .filter(|_| bias_corrected)
            .unwrap_or(1.0);
        let mut three_channel_var = vec![vec![f64::NAN; bins]; channels];
        for a in 0..channels {
            for k in 0..bins {
                let n = three_channel[a][k];
                three_channel_var[a][k] = variance(n, three_prod[a][k], three_f, 1);
                three_channel[a][k] = n * three_f;
            }
        }
        let mut multi_axis_var: Vec<Option<Vec<f64>>> = vec![None; channels];
        for s in &layout.sensors {
            let f = layout
                .sampling
                .factor(k_eff, s.channels.len())
                .filter(|_| bias_corrected)
                .unwrap_or(1.0);
            for c in 0..s.channels.len() {
                let a = s.offset + c;
                if let (Some(v), Some(prod)) = (&mut multi_axis[a], &multi_prod[a]) {
                    let used = s.channels.len();
                    multi_axis_var[a] = Some(
                        v.iter()
                            .zip(prod)
                            .map(|(&n, &p)| variance(n, p, f, used))
                            .collect(),
                    );
                    v.iter_mut().for_each(|x| *x *= f);
                }
            }
        }
        Core {
            psd,
            three_channel,
            two_sensor,
            multi_axis,
            three_channel_var,
            multi_axis_var,
            ill_conditioned,
            good,
            k_eff,
            bias_corrected,
            three_f,
        }
    }

    /// Each sensor's response relative to the first, fitted from the terms.
    /// (The terms are used up.)
    fn relative(
        &mut self,
        m: &CsdMatrix,
        layout: &Layout,
        plan: &BinPlan,
    ) -> Vec<Option<RelativeResponse>> {
        plan.responses
            .iter()
            .zip(&mut self.good)
            .enumerate()
            .map(|(i, (plan, good))| {
                let p = plan.as_ref()?;
                let good = std::mem::take(good);
                fit_response(m, &layout.sensors[0].name, &layout.sensors[i], p.n, good)
            })
            .collect()
    }
}

/// The 90 % interval of an estimate with this mean and sampling variance,
/// in the same unit: a scaled chi-square with `nu = 2 mean^2 / var`
/// degrees of freedom (Satterthwaite), as the PSD itself is. Where the
/// mean is <= 0 that model does not hold, and the normal one is used.
pub fn ci90(mean: f64, var: f64) -> Option<[f64; 2]> {
    if !(mean.is_finite() && var.is_finite() && var > 0.0) {
        return None;
    }
    if mean <= 0.0 {
        let sd = var.sqrt();
        return Some([mean - Z95 * sd, mean + Z95 * sd]);
    }
    let nu = 2.0 * mean * mean / var;
    Some([
        nu * mean / chi2_quantile(nu, Z95),
        nu * mean / chi2_quantile(nu, -Z95),
    ])
}

/// The 95th percentile of the standard normal.
const Z95: f64 = 1.644_853_626_951_472_2;

/// The chi-square quantile with `nu` degrees of freedom at the normal
/// quantile z (Wilson-Hilferty; within 1 % from nu = 3 on).
fn chi2_quantile(nu: f64, z: f64) -> f64 {
    let a = 2.0 / (9.0 * nu);
    nu * (1.0 - a + z * a.sqrt()).max(1e-3).powi(3)
}

/// Magnitude-squared coherence of channels a and b at bin k.
pub fn coherence(m: &CsdMatrix, k: usize, a: usize, b: usize) -> f64 {
    let s = m.get(k, a, b);
    s.norm_sqr() / (m.psd(k, a) * m.psd(k, b))
}
