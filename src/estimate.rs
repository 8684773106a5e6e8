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
use crate::spectra::CsdMatrix;

/// Above this (pivot-ratio estimate of the) condition number of `S_kj` a
/// multi-axis bin is flagged: the motion does not excite every axis there.
pub const ILL_CONDITIONED: f64 = 1e4;
/// Bins count as motion-dominated for the relative response when every
/// channel of both sensors has a multi-axis SNR of at least this (20 dB).
pub const RESPONSE_MIN_SNR: f64 = 100.0;

/// Where each sensor's channels sit among all channels.
#[derive(Debug, Clone)]
pub struct Layout {
    pub sensors: Vec<SensorSlot>,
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
                };
                offset += s.channels.len();
                slot
            })
            .collect();
        Self { sensors }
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
    /// Per channel (all sensors in order), per bin; unit^2/Hz.
    pub psd: Vec<Vec<f64>>,
    /// NaN where no two other sensors have the channel.
    pub three_channel: Vec<Vec<f64>>,
    /// None for channels of sensors the multi-axis method cannot serve.
    pub multi_axis: Vec<Option<Vec<f64>>>,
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
    /// Relative gain of each channel (row norms of A_i A_j^-1).
    pub gain: Vec<f64>,
    /// How much sensor i's record lags the reference's, seconds.
    pub time_offset_s: f64,
    /// Bins averaged (motion-dominated).
    pub bins: usize,
    /// `A_i A_j^-1` holds a reflection: a channel of reversed polarity (or
    /// too few segments yet); the rotation is the closest proper one.
    pub reflection: bool,
}

fn block<const N: usize>(m: &CsdMatrix, k: usize, a: usize, b: usize) -> SMatrix<Complex64, N, N> {
    SMatrix::from_fn(|r, c| m.get(k, a + r, b + c))
}

/// Multi-axis noise of the sensor at offset `oi` from the sensors at `oj`,
/// `ok`: the diagonal of `S_ii - S_ij S_kj^-1 S_ki`, and the condition
/// estimate of `S_kj`.
fn multi_axis_bin<const N: usize>(
    m: &CsdMatrix,
    k: usize,
    oi: usize,
    oj: usize,
    ok: usize,
) -> ([f64; N], f64)
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let lu = block::<N>(m, k, ok, oj).lu();
    let pivots: Vec<f64> = (0..N).map(|d| lu.u()[(d, d)].norm()).collect();
    let max = pivots.iter().cloned().fold(0.0, f64::max);
    let min = pivots.iter().cloned().fold(f64::INFINITY, f64::min);
    let cond = if min > 0.0 { max / min } else { f64::INFINITY };
    match lu.solve(&block::<N>(m, k, ok, oi)) {
        Some(x) => {
            let n = block::<N>(m, k, oi, oi) - block::<N>(m, k, oi, oj) * x;
            (std::array::from_fn(|d| n[(d, d)].re), cond)
        }
        None => ([f64::NAN; N], f64::INFINITY),
    }
}

/// `A_i A_j^-1` at bin k from `S_ik S_jk^-1`, solved as `S_jk^T X = S_ik^T`.
fn response_bin<const N: usize>(
    m: &CsdMatrix,
    k: usize,
    oi: usize,
    oj: usize,
    ok: usize,
) -> Option<SMatrix<Complex64, N, N>>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let x = block::<N>(m, k, oj, ok)
        .transpose()
        .lu()
        .solve(&block::<N>(m, k, oi, ok).transpose())?;
    Some(x.transpose())
}

/// Estimates at the bins `wanted` (NaN elsewhere): records need only the
/// bins of their bands, spectra.csv needs them all.
pub fn estimate(m: Arc<CsdMatrix>, layout: &Layout, wanted: &[usize]) -> Estimates {
    let bins = m.bins();
    let channels = layout.channels();
    let psd: Vec<Vec<f64>> = (0..channels)
        .map(|a| (0..bins).map(|k| m.psd(k, a)).collect())
        .collect();

    let mut three_channel = vec![vec![f64::NAN; bins]; channels];
    let mut multi_axis = vec![None; channels];
    let mut ill_conditioned = vec![vec![false; bins]; layout.sensors.len()];
    for (i, s) in layout.sensors.iter().enumerate() {
        for c in 0..s.channels.len() {
            let pairs = layout.other_pairs(i, |o| o.channels.len() > c);
            if pairs.is_empty() {
                continue;
            }
            let a = s.offset + c;
            for &k in wanted {
                let sum: f64 = pairs
                    .iter()
                    .map(|&(j, l)| {
                        let b = layout.sensors[j].offset + c;
                        let d = layout.sensors[l].offset + c;
                        (m.get(k, a, a) - m.get(k, a, b) * m.get(k, d, a) / m.get(k, d, b)).re
                    })
                    .sum();
                three_channel[a][k] = sum / pairs.len() as f64;
            }
        }
        let pairs = layout.multi_axis_pairs(i);
        if pairs.is_empty() {
            continue;
        }
        let n = s.channels.len();
        let mut est = vec![vec![f64::NAN; bins]; n];
        for &k in wanted {
            est.iter_mut().for_each(|e| e[k] = 0.0);
            for &(j, l) in &pairs {
                let (oj, ol) = (layout.sensors[j].offset, layout.sensors[l].offset);
                let (noise, cond): (Vec<f64>, f64) = match n {
                    2 => {
                        let (x, c) = multi_axis_bin::<2>(&m, k, s.offset, oj, ol);
                        (x.to_vec(), c)
                    }
                    _ => {
                        let (x, c) = multi_axis_bin::<3>(&m, k, s.offset, oj, ol);
                        (x.to_vec(), c)
                    }
                };
                ill_conditioned[i][k] |= cond.is_nan() || cond > ILL_CONDITIONED;
                for (c, v) in noise.iter().enumerate() {
                    est[c][k] += v / pairs.len() as f64;
                }
            }
        }
        for (c, e) in est.into_iter().enumerate() {
            multi_axis[s.offset + c] = Some(e);
        }
    }

    let relative = (0..layout.sensors.len())
        .map(|i| relative_response(&m, layout, i, wanted, &psd, &multi_axis))
        .collect();
    Estimates {
        freqs: m.freqs.clone(),
        segments: m.segments,
        psd,
        three_channel,
        multi_axis,
        ill_conditioned,
        relative,
        matrix: m,
    }
}

/// Sensor i against the first sensor, over the motion-dominated bins.
fn relative_response(
    m: &CsdMatrix,
    layout: &Layout,
    i: usize,
    wanted: &[usize],
    psd: &[Vec<f64>],
    noise: &[Option<Vec<f64>>],
) -> Option<RelativeResponse> {
    let j = 0;
    let (si, sj) = (&layout.sensors[i], &layout.sensors[j]);
    let n = si.channels.len();
    if i == j || n != sj.channels.len() || !(2..=3).contains(&n) {
        return None;
    }
    let thirds: Vec<usize> = (0..layout.sensors.len())
        .filter(|&k| k != i && k != j && layout.sensors[k].channels.len() == n)
        .collect();
    if thirds.is_empty() {
        return None;
    }
    let dominated = |k: usize| {
        let chans = (si.offset..si.offset + n).chain(sj.offset..sj.offset + n);
        k > 0
            && chans.into_iter().all(|a| match &noise[a] {
                Some(nz) => nz[k] > 0.0 && (psd[a][k] - nz[k]) >= RESPONSE_MIN_SNR * nz[k],
                None => false,
            })
    };
    // Per good bin, M(f) = A_i A_j^-1 e^{-2 pi i f tau}, as a 3x3 (zero-padded).
    let mut good: Vec<(usize, Matrix3<Complex64>)> = Vec::new();
    for &k in wanted.iter().filter(|&&k| dominated(k)) {
        let mut sum = Matrix3::<Complex64>::zeros();
        let mut ok = true;
        for &t in &thirds {
            let ot = layout.sensors[t].offset;
            match n {
                2 => match response_bin::<2>(m, k, si.offset, sj.offset, ot) {
                    Some(x) => {
                        let mut view = sum.fixed_view_mut::<2, 2>(0, 0);
                        view += x;
                    }
                    None => ok = false,
                },
                _ => match response_bin::<3>(m, k, si.offset, sj.offset, ot) {
                    Some(x) => sum += x,
                    None => ok = false,
                },
            }
        }
        if ok {
            good.push((k, sum / Complex64::new(thirds.len() as f64, 0.0)));
        }
    }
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
    let svd = normalised.svd(true, true);
    let (u, v_t) = (svd.u.unwrap(), svd.v_t.unwrap());
    // The closest proper rotation: a reflection (a channel of reversed
    // polarity, or too few segments) is reported, not passed off as a turn.
    let reflection = (u * v_t).determinant() < 0.0;
    let mut flip = Matrix3::identity();
    if reflection {
        let weakest = svd.singular_values.imin();
        flip[(weakest, weakest)] = -1.0;
    }
    let closest = u * flip * v_t;
    // M = Q_i Q_j^T maps j's readings to i's; i's orientation relative to
    // j is its transpose.
    let r = closest.transpose();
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
        reference: sj.name.clone(),
        rotation_deg,
        yaw_deg: yaw,
        pitch_deg: pitch,
        roll_deg: roll,
        gain,
        time_offset_s: tau,
        bins: good.len(),
        reflection,
    })
}

/// Magnitude-squared coherence of channels a and b at bin k.
pub fn coherence(m: &CsdMatrix, k: usize, a: usize, b: usize) -> f64 {
    let s = m.get(k, a, b);
    s.norm_sqr() / (m.psd(k, a) * m.psd(k, b))
}
