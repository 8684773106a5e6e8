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

use std::sync::Arc;

use nalgebra::{Const, DimMin, Matrix3, SMatrix};
use rustfft::num_complex::Complex64;
use serde::Serialize;

use crate::config::Config;
use crate::format::wire::WireFormat;
use crate::pipeline::frame::Frame;
use crate::pipeline::spectra::CsdMatrix;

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

/// One bin's full cross-spectral matrix (row-major), from a gathered tile.
#[derive(Clone, Copy)]
struct Bin<'a> {
    c: usize,
    s: &'a [Complex64],
}

impl Bin<'_> {
    #[inline]
    fn get(&self, a: usize, b: usize) -> Complex64 {
        self.s[a * self.c + b]
    }
}

fn block<const N: usize>(m: Bin, a: usize, b: usize) -> SMatrix<Complex64, N, N> {
    SMatrix::from_fn(|r, c| m.get(a + r, b + c))
}

/// Multi-axis noise of the sensor at offset `oi` from the sensors at `oj`,
/// `ok`: the diagonal of `S_ii - S_ij S_kj^-1 S_ki`; per channel the
/// product `Cov(u)_cc Cov(v)_cc` its sampling variance needs (see
/// [`estimate`]); and the condition estimate of `S_kj`.
fn multi_axis_bin<const N: usize>(
    m: Bin,
    oi: usize,
    oj: usize,
    ok: usize,
) -> ([f64; N], [f64; N], f64)
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let skj = block::<N>(m, ok, oj);
    let lu = skj.lu();
    let u = lu.u();
    let pivots: [f64; N] = std::array::from_fn(|d| u[(d, d)].norm());
    let max = pivots.iter().cloned().fold(0.0, f64::max);
    let min = pivots.iter().cloned().fold(f64::INFINITY, f64::min);
    let cond = if min > 0.0 { max / min } else { f64::INFINITY };
    let failed = ([f64::NAN; N], [f64::NAN; N], f64::INFINITY);
    let Some(inv) = lu.try_inverse() else {
        return failed;
    };
    let (sii, sij, ski) = (
        block::<N>(m, oi, oi),
        block::<N>(m, oi, oj),
        block::<N>(m, ok, oi),
    );
    // P = S_kj^-1 S_ki and Q = S_ij S_kj^-1; N = S_ii - S_ij P.
    let p = inv * ski;
    let q = sij * inv;
    let (sik, skk) = (block::<N>(m, oi, ok), block::<N>(m, ok, ok));
    let sjj = block::<N>(m, oj, oj);
    let mut noise = [0.0; N];
    let mut uv = [0.0; N];
    for d in 0..N {
        // Only the diagonals are used: row d of Q, column d of P.
        let (qr, pc) = (q.row(d), p.column(d));
        let n_dd = sii[(d, d)] - (sij.row(d) * pc)[0];
        // Cov(u) = S_ii - S_ik Q^H - Q S_ki + Q S_kk Q^H, at (d, d).
        let cov_u =
            sii[(d, d)] - 2.0 * (sik.row(d) * qr.adjoint())[0].re + (qr * skk * qr.adjoint())[0].re;
        // Cov(v) = S_ii - S_ij P - P^H S_ji + P^H S_jj P, at (d, d).
        let cov_v =
            sii[(d, d)].re - 2.0 * (sij.row(d) * pc)[0].re + (pc.adjoint() * sjj * pc)[0].re;
        noise[d] = n_dd.re;
        uv[d] = cov_u.re * cov_v;
    }
    (noise, uv, cond)
}

/// `A_i A_j^-1` at one bin from `S_ik S_jk^-1`, solved as `S_jk^T X = S_ik^T`.
fn response_bin<const N: usize>(
    m: Bin,
    oi: usize,
    oj: usize,
    ok: usize,
) -> Option<SMatrix<Complex64, N, N>>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let x = block::<N>(m, oj, ok)
        .transpose()
        .lu()
        .solve(&block::<N>(m, oi, ok).transpose())?;
    Some(x.transpose())
}

/// Bins gathered at a time: a tile of 9 channels fits in L2.
const TILE_BINS: usize = 128;

thread_local! {
    /// The gathered tile of [`estimate_with`], kept for the thread's next.
    static TILE: std::cell::Cell<Vec<Complex64>> = const { std::cell::Cell::new(Vec::new()) };
}

/// Calls `f` for each bin of `wanted` (ascending) with its full matrix,
/// gathered a tile at a time so that the reads stream through memory.
fn for_each_bin(
    m: &CsdMatrix,
    wanted: &[usize],
    tile: &mut Vec<Complex64>,
    mut f: impl FnMut(Bin, usize),
) {
    let channels = m.channels();
    let cc = channels * channels;
    let mut at = 0;
    while at < wanted.len() {
        let k0 = wanted[at];
        let mut end = at;
        while end < wanted.len() && wanted[end] < k0 + TILE_BINS {
            end += 1;
        }
        m.gather(k0, wanted[end - 1] - k0 + 1, tile);
        for &k in &wanted[at..end] {
            let bin = Bin {
                c: channels,
                s: &tile[(k - k0) * cc..(k - k0 + 1) * cc],
            };
            f(bin, k);
        }
        at = end;
    }
}

/// What the relative response of sensor i against the first needs.
struct ResponsePlan {
    n: usize,
    oi: usize,
    oj: usize,
    /// The sensors k whose `S_ik S_jk^-1` are averaged: every third
    /// sensor of i's channel count; with none, j and i themselves (see
    /// [`response_plan`]).
    thirds: Vec<usize>,
    /// Two sensors only: `thirds` are j and i.
    pair_only: bool,
}

/// The plan of sensor i's response relative to the first sensor's. With
/// a third sensor k, `S_ik S_jk^-1 = A_i A_j^-1` exactly (k's noise is in
/// neither). With two sensors only, it is the mean of `S_ij S_jj^-1` (low
/// by j's noise-to-motion ratio) and `S_ii S_ji^-1` (high by i's): fit only
/// where the motion dominates both, it errs by half the difference of
/// those ratios (at most 1/(2 RESPONSE_MIN_SNR)).
fn response_plan(layout: &Layout, i: usize) -> Option<ResponsePlan> {
    let j = 0;
    let (si, sj) = (&layout.sensors[i], &layout.sensors[j]);
    let n = si.channels.len();
    if i == j || n != sj.channels.len() || !(2..=3).contains(&n) {
        return None;
    }
    let mut thirds: Vec<usize> = (0..layout.sensors.len())
        .filter(|&k| k != i && k != j && layout.sensors[k].channels.len() == n)
        .map(|k| layout.sensors[k].offset)
        .collect();
    let pair_only = thirds.is_empty() && layout.sensors.len() == 2;
    if pair_only {
        thirds = vec![sj.offset, si.offset];
    }
    (!thirds.is_empty()).then_some(ResponsePlan {
        pair_only,
        n,
        oi: si.offset,
        oj: sj.offset,
        thirds,
    })
}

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

/// As [`estimate`], with the relative responses from `fit`.
pub fn estimate_with(m: Arc<CsdMatrix>, layout: &Layout, wanted: &[usize], fit: Fit) -> Estimates {
    let fit_bins: &[usize] = match &fit {
        Fit::Over(bins) => bins,
        Fit::Given(_) => &[],
    };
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
    let three_pairs: Vec<Vec<Vec<(usize, usize)>>> = layout
        .sensors
        .iter()
        .enumerate()
        .map(|(i, s)| {
            (0..s.channels.len())
                .map(|c| layout.other_pairs(i, |o| o.channels.len() > c))
                .collect()
        })
        .collect();
    let multi_pairs: Vec<Vec<(usize, usize)>> = (0..layout.sensors.len())
        .map(|i| layout.multi_axis_pairs(i))
        .collect();
    for (s, pairs) in layout.sensors.iter().zip(&multi_pairs) {
        if !pairs.is_empty() {
            for c in 0..s.channels.len() {
                multi_axis[s.offset + c] = Some(vec![f64::NAN; bins]);
                multi_prod[s.offset + c] = Some(vec![f64::NAN; bins]);
            }
        }
    }
    let plans: Vec<Option<ResponsePlan>> = (0..layout.sensors.len())
        .map(|i| response_plan(layout, i))
        .collect();
    let mut good: Vec<Vec<(usize, Matrix3<Complex64>)>> =
        plans.iter().map(|_| Vec::new()).collect();

    // One tile for both passes over the bins, and for the thread's next
    // estimate: it is a few hundred kB, and each fresh one was mapped and
    // page-faulted in (the worker estimates at every update).
    let mut tile = TILE.take();
    for_each_bin(&m, wanted, &mut tile, |bin, k| {
        estimate_bin(
            bin,
            k,
            layout,
            &three_pairs,
            &multi_pairs,
            Outputs {
                three_channel: &mut three_channel,
                two_sensor: &mut two_sensor,
                three_prod: &mut three_prod,
                multi_axis: &mut multi_axis,
                multi_prod: &mut multi_prod,
                ill_conditioned: &mut ill_conditioned,
            },
        );
        for (plan, good) in plans.iter().zip(&mut good) {
            if let Some(p) = plan {
                if fit_bins.binary_search(&k).is_err() {
                    continue;
                }
                if let Some(x) = response_terms(bin, k, p, &psd, &multi_axis) {
                    good.push((k, x));
                }
            }
        }
    });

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

    let relative: Vec<Option<RelativeResponse>> = match fit {
        Fit::Given(relative) => relative,
        Fit::Over(_) => plans
            .iter()
            .zip(good)
            .enumerate()
            .map(|(i, (plan, good))| {
                let p = plan.as_ref()?;
                fit_response(&m, &layout.sensors[0].name, &layout.sensors[i], p.n, good)
            })
            .collect(),
    };
    let (three_channel_rotated, three_channel_rotated_var) = rotated_three_channel(
        &m,
        layout,
        wanted,
        &multi_pairs,
        &relative,
        k_eff,
        three_f,
        &mut tile,
    );
    TILE.set(tile);
    Estimates {
        freqs: m.freqs.clone(),
        segments: m.segments,
        k_eff,
        bias_corrected,
        psd,
        three_channel,
        multi_axis,
        three_channel_var,
        multi_axis_var,
        three_channel_rotated,
        three_channel_rotated_var,
        two_sensor,
        ill_conditioned,
        relative,
        matrix: m,
    }
}

/// Sleeman's estimate for channel a from channels b and d, `Re(S_aa - S_ab
/// S_da / S_db)`, and the product `Var(u) Var(v)` its variance needs: the
/// estimate is `E[u v*]` with u = x_a - q x_d, v = x_a - p x_b.
fn sleeman(s: impl Fn(usize, usize) -> Complex64, a: usize, b: usize, d: usize) -> (f64, f64) {
    let inv_db = s(d, b).inv();
    let q = s(a, b) * inv_db;
    let n = (s(a, a) - q * s(d, a)).re;
    let p = (s(d, a) * inv_db).conj();
    let var_u = (s(a, a) - q.conj() * s(a, d) - q * s(d, a) + q.norm_sqr() * s(d, d)).re;
    let var_v = (s(a, a) - p.conj() * s(a, b) - p * s(b, a) + p.norm_sqr() * s(b, b)).re;
    (n, var_u * var_v)
}

/// The three-channel estimate of every channel of sensor i with the
/// others rotated onto it (`T_j = M_i M_j^-1`), averaged over pairs, and
/// what its variance needs; at one bin.
fn rotated_bin(
    bin: Bin,
    layout: &Layout,
    i: usize,
    pairs: &[(usize, usize)],
    turn: &[Matrix3<f64>],
) -> ([f64; 3], [f64; 3]) {
    let n = layout.sensors[i].channels.len();
    let offset = |x: usize| layout.sensors[x].offset;
    let oi = offset(i);
    let (mut est, mut prod) = ([0.0; 3], [0.0; 3]);
    for &(j, k) in pairs {
        let (oj, ok) = (offset(j), offset(k));
        for c in 0..n {
            // Row c of T_j and T_k (real): channel c of the rotated sensors.
            // Multi-axis partners have the same channel count, and a
            // biaxial sensor's T is block-diagonal, so n axes suffice.
            let (tj, tk) = (turn[j].row(c), turn[k].row(c));
            let zero = Complex64::default();
            let (mut a_b, mut d_a, mut d_b, mut d_d, mut b_b) = (zero, zero, zero, zero, zero);
            for q in 0..n {
                a_b += bin.get(oi + c, oj + q) * tj[q]; // [S_ij T_j^T]_cc
                d_a += bin.get(ok + q, oi + c) * tk[q]; // [T_k S_ki]_cc
                for r in 0..n {
                    d_b += bin.get(ok + q, oj + r) * (tk[q] * tj[r]);
                    d_d += bin.get(ok + q, ok + r) * (tk[q] * tk[r]);
                    b_b += bin.get(oj + q, oj + r) * (tj[q] * tj[r]);
                }
            }
            let a_a = bin.get(oi + c, oi + c);
            // Channels 0 = a (sensor i), 1 = b (j rotated), 2 = d (k rotated).
            let get = |x: usize, y: usize| match (x, y) {
                (0, 0) => a_a,
                (0, 1) => a_b,
                (1, 0) => a_b.conj(),
                (2, 0) => d_a,
                (0, 2) => d_a.conj(),
                (2, 1) => d_b,
                (1, 2) => d_b.conj(),
                (2, 2) => d_d,
                _ => b_b,
            };
            let (v, p) = sleeman(get, 0, 1, 2);
            est[c] += v / pairs.len() as f64;
            prod[c] += p / pairs.len() as f64;
        }
    }
    (est, prod)
}

/// The de-rotated three-channel estimate at the bins `wanted`, for every
/// sensor whose multi-axis partners all have a relative response (the
/// first sensor's is the identity), bias-corrected by `factor` like the
/// three-channel one; and its variance.
#[allow(clippy::type_complexity, clippy::too_many_arguments)]
fn rotated_three_channel(
    m: &CsdMatrix,
    layout: &Layout,
    wanted: &[usize],
    multi_pairs: &[Vec<(usize, usize)>],
    relative: &[Option<RelativeResponse>],
    k_eff: f64,
    factor: f64,
    tile: &mut Vec<Complex64>,
) -> (Vec<Option<Vec<f64>>>, Vec<Option<Vec<f64>>>) {
    let channels = layout.channels();
    let bins = m.bins().min(wanted.iter().max().map_or(0, |k| k + 1));
    let (mut est, mut var) = (vec![None; channels], vec![None; channels]);
    let turn: Vec<Option<Matrix3<f64>>> = relative
        .iter()
        .enumerate()
        .map(|(i, r)| {
            if i == 0 {
                Some(Matrix3::identity())
            } else {
                r.as_ref().map(|r| r.matrix)
            }
        })
        .collect();
    // T_j = M_i M_j^-1 for each sensor i, from M = A A_0^-1.
    let inverse: Vec<Option<Matrix3<f64>>> = turn
        .iter()
        .map(|t| t.and_then(|t| t.try_inverse()))
        .collect();
    /// A sensor to estimate: its index, rotations, and estimate and
    /// variance per channel and bin.
    struct Rotated {
        i: usize,
        t: Vec<Matrix3<f64>>,
        e: Vec<Vec<f64>>,
        p: Vec<Vec<f64>>,
    }
    let mut sensors: Vec<Rotated> = Vec::new();
    for (i, s) in layout.sensors.iter().enumerate() {
        let pairs = &multi_pairs[i];
        let needed = std::iter::once(i).chain(pairs.iter().flat_map(|&(j, k)| [j, k]));
        if pairs.is_empty()
            || needed
                .clone()
                .any(|x| turn[x].is_none() || inverse[x].is_none())
        {
            continue;
        }
        let mi = turn[i].expect("checked");
        let t: Vec<Matrix3<f64>> = (0..layout.sensors.len())
            .map(|x| inverse[x].map_or(Matrix3::zeros(), |inv| mi * inv))
            .collect();
        let n = s.channels.len();
        sensors.push(Rotated {
            i,
            t,
            e: vec![vec![f64::NAN; bins]; n],
            p: vec![vec![f64::NAN; bins]; n],
        });
    }
    if sensors.is_empty() {
        return (est, var);
    }
    // Every sensor in one pass over the bins: gathering them is a third of
    // the cost of a pass.
    for_each_bin(m, wanted, tile, |bin, k| {
        for r in &mut sensors {
            let (v, q) = rotated_bin(bin, layout, r.i, &multi_pairs[r.i], &r.t);
            for c in 0..r.e.len() {
                r.e[c][k] = v[c] * factor;
                r.p[c][k] = (q[c] + v[c] * v[c]) * factor * factor / (2.0 * (k_eff - 1.0).max(1.0));
            }
        }
    });
    for r in sensors {
        let offset = layout.sensors[r.i].offset;
        for (c, (ec, pc)) in r.e.into_iter().zip(r.p).enumerate() {
            est[offset + c] = Some(ec);
            var[offset + c] = Some(pc);
        }
    }
    (est, var)
}

/// Where [`estimate_bin`] writes.
struct Outputs<'a> {
    three_channel: &'a mut [Vec<f64>],
    two_sensor: &'a mut [Vec<f64>],
    three_prod: &'a mut [Vec<f64>],
    multi_axis: &'a mut [Option<Vec<f64>>],
    multi_prod: &'a mut [Option<Vec<f64>>],
    ill_conditioned: &'a mut [Vec<bool>],
}

/// Both noise estimates of every channel at bin k (uncorrected), with what
/// their variances need.
fn estimate_bin(
    bin: Bin,
    k: usize,
    layout: &Layout,
    three_pairs: &[Vec<Vec<(usize, usize)>>],
    multi_pairs: &[Vec<(usize, usize)>],
    out: Outputs,
) {
    for (i, s) in layout.sensors.iter().enumerate() {
        for (c, pairs) in three_pairs[i].iter().enumerate() {
            let a = s.offset + c;
            if pairs.is_empty() {
                // One other sensor with this channel: Holcomb's two-sensor
                // estimate, an upper bound.
                let partners: Vec<usize> = (0..layout.sensors.len())
                    .filter(|&o| o != i && layout.sensors[o].channels.len() > c)
                    .collect();
                if let [o] = partners[..] {
                    let b = layout.sensors[o].offset + c;
                    out.two_sensor[a][k] = bin.get(a, a).re - bin.get(a, b).norm();
                }
                continue;
            }
            let (mut sum, mut prod) = (0.0, 0.0);
            for &(j, l) in pairs {
                let b = layout.sensors[j].offset + c;
                let d = layout.sensors[l].offset + c;
                let (n, p) = sleeman(|x, y| bin.get(x, y), a, b, d);
                sum += n;
                prod += p;
            }
            out.three_channel[a][k] = sum / pairs.len() as f64;
            out.three_prod[a][k] = prod / pairs.len() as f64;
        }
        let pairs = &multi_pairs[i];
        if pairs.is_empty() {
            continue;
        }
        let n = s.channels.len();
        let (mut est, mut prod) = ([0.0f64; 3], [0.0f64; 3]);
        for &(j, l) in pairs {
            let (oj, ol) = (layout.sensors[j].offset, layout.sensors[l].offset);
            let (noise, uv, cond): ([f64; 3], [f64; 3], f64) = match n {
                2 => {
                    let (x, p, c) = multi_axis_bin::<2>(bin, s.offset, oj, ol);
                    ([x[0], x[1], 0.0], [p[0], p[1], 0.0], c)
                }
                _ => multi_axis_bin::<3>(bin, s.offset, oj, ol),
            };
            out.ill_conditioned[i][k] |= cond.is_nan() || cond > ILL_CONDITIONED;
            for c in 0..n {
                est[c] += noise[c] / pairs.len() as f64;
                prod[c] += uv[c] / pairs.len() as f64;
            }
        }
        for c in 0..n {
            if let Some(v) = &mut out.multi_axis[s.offset + c] {
                v[k] = est[c];
            }
            if let Some(v) = &mut out.multi_prod[s.offset + c] {
                v[k] = prod[c];
            }
        }
    }
}

/// `M(f) = A_i A_j^-1 e^{-2 pi i f tau}` at bin k (as a 3x3, zero-padded
/// for biaxial sensors), where the motion dominates both sensors' noise.
fn response_terms(
    bin: Bin,
    k: usize,
    p: &ResponsePlan,
    psd: &[Vec<f64>],
    noise: &[Option<Vec<f64>>],
) -> Option<Matrix3<Complex64>> {
    let low = |a: usize, nz: f64| nz > 0.0 && (psd[a][k] - nz) >= RESPONSE_MIN_SNR * nz;
    let dominated = k > 0
        && if p.pair_only {
            // Two sensors: what of each the other's channels do not
            // explain, `S_ii - S_ij S_jj^-1 S_ji`, is its own noise plus the
            // other's seen through the relative response: an upper bound
            // on both noises, whatever the turn or the gains.
            let residual = |a: usize, b: usize| -> [f64; 3] {
                match p.n {
                    2 => {
                        let [x, y] = multi_axis_bin::<2>(bin, a, b, b).0;
                        [x, y, 0.0]
                    }
                    _ => multi_axis_bin::<3>(bin, a, b, b).0,
                }
            };
            let (ri, rj) = (residual(p.oi, p.oj), residual(p.oj, p.oi));
            (0..p.n).all(|c| low(p.oi + c, ri[c]) && low(p.oj + c, rj[c]))
        } else {
            let chans = (p.oi..p.oi + p.n).chain(p.oj..p.oj + p.n);
            chans.into_iter().all(|a| match &noise[a] {
                Some(nz) => low(a, nz[k]),
                None => false,
            })
        };
    if !dominated {
        return None;
    }
    let mut sum = Matrix3::<Complex64>::zeros();
    for &ot in &p.thirds {
        match p.n {
            2 => {
                let x = response_bin::<2>(bin, p.oi, p.oj, ot)?;
                let mut view = sum.fixed_view_mut::<2, 2>(0, 0);
                view += x;
            }
            _ => sum += response_bin::<3>(bin, p.oi, p.oj, ot)?,
        }
    }
    Some(sum / Complex64::new(p.thirds.len() as f64, 0.0))
}

/// Rotation, gains and timing from the motion-dominated bins' `M(f)`.
fn fit_response(
    m: &CsdMatrix,
    reference: &str,
    sensor: &SensorSlot,
    n: usize,
    good: Vec<(usize, Matrix3<Complex64>)>,
) -> Option<RelativeResponse> {
    if good.is_empty() {
        return None;
    }
    let df = m.freqs[1] - m.freqs[0];
    // Coarse delay from the phase step between neighbouring bins (no wrapping
    // for |tau| < 1 / (2 df)), then a least-squares fit of what is left.
    let mut step = Complex64::default();
    for w in good.windows(2) {
        if w[1].0 == w[0].0 + 1 {
            step += w[1].1.zip_fold(&w[0].1, Complex64::default(), |acc, a, b| {
                acc + a * b.conj()
            });
        }
    }
    let coarse = if step.norm() > 0.0 {
        -step.arg() / (2.0 * std::f64::consts::PI * df)
    } else {
        0.0
    };
    let derotated = |tau: f64| -> Matrix3<f64> {
        let mut acc = Matrix3::<f64>::zeros();
        for (k, mk) in &good {
            let turn = Complex64::from_polar(1.0, 2.0 * std::f64::consts::PI * m.freqs[*k] * tau);
            acc += (mk * turn).map(|v| v.re);
        }
        acc / good.len() as f64
    };
    let first = derotated(coarse);
    let (mut sfp, mut sff) = (0.0, 0.0);
    for (k, mk) in &good {
        let f = m.freqs[*k];
        let turn = Complex64::from_polar(1.0, 2.0 * std::f64::consts::PI * f * coarse);
        let c = (mk * turn).zip_fold(&first, Complex64::default(), |acc, a, b| acc + a * b);
        sfp += f * c.arg();
        sff += f * f;
    }
    let tau = coarse - sfp / sff / (2.0 * std::f64::consts::PI);
    let mreal = derotated(tau);

    let gain: Vec<f64> = (0..n).map(|r| mreal.row(r).norm()).collect();
    let mut normalised = mreal;
    for (r, g) in gain.iter().enumerate() {
        normalised.row_mut(r).scale_mut(1.0 / g);
    }
    if n == 2 {
        normalised[(2, 2)] = 1.0;
    }
    let proper = |x: &Matrix3<f64>| {
        let svd = x.svd(true, true);
        let (u, v_t) = (svd.u.unwrap(), svd.v_t.unwrap());
        ((u * v_t).determinant() > 0.0, u, v_t, svd.singular_values)
    };
    let (is_rotation, u, v_t, singular) = proper(&normalised);
    // A reflection (a channel of reversed polarity, or too few segments) is
    // reported, not passed off as a turn: the channel whose sign flip makes
    // the matrix most nearly a rotation is named, and its rotation reported.
    let reflection = !is_rotation;
    let mut reversed_channel = None;
    let mut closest = u * v_t;
    if reflection {
        // Flipping one channel or another differs by a half turn (reversed
        // x is reversed y turned 180 degrees about z): sensors in a huddle
        // stand nearly aligned, so the flip giving the smallest turn wins.
        let best = (0..n)
            .filter_map(|c| {
                let mut flipped = normalised;
                flipped.row_mut(c).neg_mut();
                let (ok, u, v_t, _) = proper(&flipped);
                let rotation = u * v_t;
                ok.then(|| (-rotation.trace(), c, rotation))
            })
            .min_by(|a, b| a.0.total_cmp(&b.0));
        match best {
            Some((_, c, rotation)) => {
                reversed_channel = sensor.channels.get(c).cloned();
                closest = rotation;
            }
            None => {
                let mut flip = Matrix3::identity();
                let weakest = singular.imin();
                flip[(weakest, weakest)] = -1.0;
                closest = u * flip * v_t;
            }
        }
    }
    // M = Q_i Q_j^T maps j's readings to i's; i's orientation relative to
    // j is its transpose, told in the sensor's frame.
    let r = sensor.frame.apply(&closest.transpose());
    let rotation_deg = ((r.trace() - 1.0) / 2.0)
        .clamp(-1.0, 1.0)
        .acos()
        .to_degrees();
    let yaw = r[(1, 0)].atan2(r[(0, 0)]).to_degrees();
    let (pitch, roll) = if n == 3 {
        (
            Some((-r[(2, 0)]).clamp(-1.0, 1.0).asin().to_degrees()),
            Some(r[(2, 1)].atan2(r[(2, 2)]).to_degrees()),
        )
    } else {
        (None, None)
    };
    Some(RelativeResponse {
        reference: reference.to_string(),
        rotation_deg,
        yaw_deg: yaw,
        pitch_deg: pitch,
        roll_deg: roll,
        frame: sensor.frame.name(),
        azimuth_deg: matches!(sensor.frame, Frame::Enu(_)).then_some(-yaw),
        gain,
        time_offset_s: tau,
        bins: good.len(),
        reflection,
        reversed_channel,
        matrix: {
            let mut m = mreal;
            if n == 2 {
                m[(2, 2)] = 1.0;
            }
            m
        },
    })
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
