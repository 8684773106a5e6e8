//! What an update says: per channel and band the PSD and each method's noise
//! (mean dB and RMS), SNR and coherence; each sensor's relative response and
//! stream health. One `Record` is one line of `estimates.jsonl`.

pub mod history;

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::ops::Range;

use serde::Serialize;

use crate::format::wire::StreamCounters;
use crate::pipeline::align::LaneHealth;
use crate::pipeline::estimate::{Estimates, Layout, RelativeResponse, coherence};
use crate::pipeline::{Pipeline, Snapshot};
pub use crate::source::link::{LinkHealth, LinkState};
use crate::time::utc;

#[derive(Debug, Clone, Serialize)]
pub struct Record {
    /// The config's `name`.
    pub config: Option<String>,
    /// The last record of a replay or run: the cumulative estimate.
    #[serde(rename = "final")]
    pub is_final: bool,
    /// Averaged since the start (true) or over the rolling window (false).
    pub cumulative: bool,
    /// The averaged data's first and last instant (UTC, RFC 3339), where
    /// the boards' time is known.
    pub window_start: Option<String>,
    pub window_end: Option<String>,
    /// The same, in seconds since the first aligned sample.
    pub window_start_s: f64,
    pub window_end_s: f64,
    pub segments: u64,
    /// Welch's equivalent number of independent segments.
    pub k_eff: f64,
    /// Both noise estimates are corrected for their finite-sample bias.
    pub bias_corrected: bool,
    /// Fewer than `spectra.min_segments` segments: read with care (early
    /// records of a run).
    pub provisional: bool,
    /// Segments dropped so far because they touched a gap.
    pub segments_dropped: u64,
    /// Segments left out so far as transients (`spectra.reject_transients`).
    pub segments_transient: u64,
    pub channels: Vec<ChannelRecord>,
    pub relative_response: Vec<SensorResponse>,
    pub health: Vec<SensorHealth>,
    /// Sensors left out of the estimates (data that cannot fit the config).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub excluded: Vec<crate::pipeline::Excluded>,
    /// The DataLink sink of a live run, when there is one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub datalink: Option<DatalinkHealth>,
    /// Before the first estimate (a daemon's latest.json from its first
    /// second): how far the data have come.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub waiting: Option<Waiting>,
}

/// How far a daemon is from its first estimate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Waiting {
    /// Seconds of data every sensor has delivered, aligned.
    pub aligned_s: f64,
    /// The first estimate comes after this many (`update_every_s`).
    pub first_estimate_after_s: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct ChannelRecord {
    /// `<sensor>.<channel>`.
    pub id: String,
    /// `NET.STA.LOC.CHA`, for sensors with a SEED id.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed_id: Option<String>,
    pub sensor: String,
    pub channel: String,
    pub unit: String,
    pub bands: Vec<BandRecord>,
}

#[derive(Debug, Clone, Serialize)]
pub struct BandRecord {
    pub band_hz: [f64; 2],
    /// FFT bins in the band (DC excluded).
    pub bins: usize,
    /// 10 log10 of the band mean, dB re 1 unit^2/Hz.
    pub psd_db: Option<f64>,
    /// RMS amplitude in the band, unit.
    pub psd_rms: Option<f64>,
    /// 90 % interval of `psd_db`, dB (see [`interval_db`]).
    pub psd_ci90_db: Option<[Option<f64>; 2]>,
    pub three_channel: Option<MethodBand>,
    /// Three-channel with the other sensors rotated onto this one by the
    /// estimated relative responses (as the USGS ASL suite does).
    pub three_channel_rotated: Option<MethodBand>,
    /// Where only two sensors share the channel: Holcomb's two-sensor
    /// estimate, an upper bound of the noise (no interval).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub two_sensor_upper_bound: Option<MethodBand>,
    pub multi_axis: Option<MethodBand>,
    /// Mean magnitude-squared coherence with the same channel of each other sensor.
    pub coherence: BTreeMap<String, f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct MethodBand {
    /// 10 log10 of `noise_mean`; missing where that mean is <= 0.
    pub noise_db: Option<f64>,
    /// Square root of the band integral of the same mean, unit.
    pub noise_rms: Option<f64>,
    /// `(S - N) / N` of the band means, dB.
    pub snr_db: Option<f64>,
    /// The mean over every bin of the band, negative ones included (bins
    /// where the estimate is undefined, NaN in spectra.csv, left out),
    /// unit^2/Hz: what `noise_db` and `noise_rms` are made of.
    pub noise_mean: Option<f64>,
    /// Bins whose estimate came out <= 0 (they count in the mean).
    pub nonpositive_bins: usize,
    /// 90 % interval of the band mean, dB; a bound <= 0 in linear units is
    /// null (the lower one, or both where the mean itself is <= 0).
    pub ci90_db: Option<[Option<f64>; 2]>,
    /// The floor follows the motion across the band (see [`motion_limit`]):
    /// it is set by how coherent the motion is between the sensors, not by
    /// this sensor, whose own noise is at most `noise_db`.
    pub coherence_limited: bool,
    /// Where coherence-limited: how far the floor sits below the PSD, dB.
    /// Motion whose coherence between the sensors is 1 - 10^(x/10) leaves
    /// a floor this far below it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub motion_incoherence_db: Option<f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct SensorResponse {
    pub sensor: String,
    /// Why the response is not given while it is ill-determined.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub withheld: Option<String>,
    #[serde(flatten)]
    pub response: Option<RelativeResponse>,
}

/// What records show of the DataLink sink (`daemon.datalink`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct DatalinkHealth {
    pub state: LinkState,
    /// Records acknowledged by the server.
    pub sent: u64,
    /// Records waiting in the spool.
    pub spooled: u64,
    /// Bytes the spool takes on disk (its bound is
    /// `daemon.datalink_spool_bytes`).
    pub spool_bytes: u64,
    /// Records dropped unsent, all reasons together (`dropped_why`).
    pub dropped: u64,
    pub dropped_why: DatalinkDropped,
    pub reconnects: u64,
}

/// Records the DataLink sink lost unsent, by why: an operator must be able
/// to tell a small spool from a failing disk from a refusing server.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct DatalinkDropped {
    /// The spool was full: its oldest unsent records made room.
    pub full: u64,
    /// The server refused them, or they cannot fit its packets.
    pub refused: u64,
    /// Entries found torn or corrupted in the spool.
    pub damaged: u64,
    /// Appends to the spool that failed (a full or failing disk).
    pub unwritable: u64,
}

impl DatalinkDropped {
    /// All of them.
    pub fn total(&self) -> u64 {
        self.full + self.refused + self.damaged + self.unwritable
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct SensorHealth {
    pub sensor: String,
    /// The serial link (live runs only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub link: Option<LinkHealth>,
    pub stream: StreamCounters,
    pub alignment: LaneHealth,
    /// Bins where the multi-axis solve was ill-conditioned.
    pub ill_conditioned_bins: usize,
}

fn db(x: f64) -> Option<f64> {
    (x > 0.0 && x.is_finite()).then(|| 10.0 * x.log10())
}

/// Band figures of one method's noise estimate: the mean over every
/// bin, so that bins that came out <= 0 pull the mean down as they should
/// (dropping them would leave only the upward errors: a floor far too low
/// made to look high).
fn method_band(
    psd: &[f64],
    noise: &[f64],
    var: &[f64],
    band: &BandBins,
    freqs: &[f64],
    layout: &Layout,
) -> MethodBand {
    let df = freqs.get(1).copied().unwrap_or(0.0);
    let all_defined = band.bins.iter().all(|&k| noise[k].is_finite());
    let defined: Cow<[usize]> = if all_defined {
        Cow::Borrowed(&band.bins)
    } else {
        Cow::Owned(
            band.bins
                .iter()
                .copied()
                .filter(|&k| noise[k].is_finite())
                .collect(),
        )
    };
    let nonpositive_bins = defined.iter().filter(|&&k| noise[k] <= 0.0).count();
    if defined.is_empty() {
        return MethodBand {
            noise_db: None,
            noise_rms: None,
            snr_db: None,
            noise_mean: None,
            nonpositive_bins,
            ci90_db: None,
            coherence_limited: false,
            motion_incoherence_db: None,
        };
    }
    let n_sum: f64 = defined.iter().map(|&k| noise[k]).sum();
    let s_sum: f64 = defined.iter().map(|&k| psd[k]).sum();
    let n_mean = n_sum / defined.len() as f64;
    let s_mean = s_sum / defined.len() as f64;
    let positive = n_mean > 0.0;
    let resolved = positive && s_mean >= MOTION_LIMIT_MIN_SNR * n_mean;
    let incoherence = resolved
        .then(|| {
            if all_defined {
                motion_limit(psd, noise, var, &defined, &band.groups, layout)
            } else {
                let groups = motion_groups(&defined, freqs);
                motion_limit(psd, noise, var, &defined, &groups, layout)
            }
        })
        .flatten();
    MethodBand {
        coherence_limited: incoherence.is_some(),
        motion_incoherence_db: incoherence,
        noise_db: db(n_mean),
        noise_rms: positive.then(|| (n_sum * df).sqrt()),
        snr_db: if positive {
            db((s_mean - n_mean) / n_mean)
        } else {
            None
        },
        noise_mean: Some(n_mean),
        nonpositive_bins,
        ci90_db: (var.len() == noise.len())
            .then(|| interval_db(n_mean, layout.sampling.band_mean_variance(&defined, var)))
            .flatten(),
    }
}

/// Only a floor this far below the PSD (10 dB) can be told to follow the
/// motion: nearer, the PSD is mostly the sensor's own noise, which then
/// follows the PSD trivially.
const MOTION_LIMIT_MIN_SNR: f64 = 10.0;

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
fn motion_limit(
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
fn motion_groups(bins: &[usize], freqs: &[f64]) -> Vec<Range<usize>> {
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

/// A band's bins, and their groups for [`motion_limit`]: the same for
/// every channel and method whose estimate is defined at all of them.
struct BandBins {
    bins: Vec<usize>,
    groups: Vec<Range<usize>>,
}

impl BandBins {
    fn new(freqs: &[f64], [lo, hi]: [f64; 2]) -> Self {
        let bins: Vec<usize> = (1..freqs.len())
            .filter(|&k| freqs[k] >= lo && freqs[k] <= hi)
            .collect();
        let groups = motion_groups(&bins, freqs);
        Self { bins, groups }
    }
}

/// "-140.5..-139.9": a 90 % interval in dB for tables ('-' for a bound
/// <= 0 in linear units).
pub fn ci_text(ci: Option<[Option<f64>; 2]>) -> String {
    match ci {
        Some([lo, hi]) => {
            let b = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.1}"));
            format!("{}..{}", b(lo), b(hi))
        }
        None => "-".into(),
    }
}

/// Why a relative response is not to be trusted yet, if it is not.
fn withheld_because(
    r: Option<&RelativeResponse>,
    segments: u64,
    min_segments: u64,
) -> Option<String> {
    if segments < min_segments {
        return Some(format!(
            "provisional: {segments} segments, fewer than min_segments = {min_segments}"
        ));
    }
    match r {
        None => Some(format!(
            "no motion-dominated bins (every channel of both sensors needs a multi-axis SNR of {} dB)",
            10.0 * crate::pipeline::estimate::RESPONSE_MIN_SNR.log10()
        )),
        Some(x) if x.bins < crate::pipeline::estimate::RESPONSE_MIN_BINS => Some(format!(
            "only {} motion-dominated bins (needs {})",
            x.bins,
            crate::pipeline::estimate::RESPONSE_MIN_BINS
        )),
        Some(_) => None,
    }
}

/// A 90 % interval in dB: bounds <= 0 in linear units are null.
pub fn interval_db(mean: f64, var: f64) -> Option<[Option<f64>; 2]> {
    crate::pipeline::estimate::ci90(mean, var).map(|[lo, hi]| [db(lo), db(hi)])
}

/// "3-chan: 692 of 820 bins <= 0" for each method whose band mean is
/// missing because of such bins.
pub fn missing_note(labels: [(&str, Option<&MethodBand>); 2], bins: usize) -> String {
    labels
        .iter()
        .filter_map(|(label, m)| {
            let m = (*m)?;
            (m.noise_db.is_none() && m.nonpositive_bins > 0)
                .then(|| format!("  {label}: {} of {bins} bins <= 0", m.nonpositive_bins))
        })
        .collect()
}

impl Record {
    /// latest.json before the first estimate: no channels yet, each
    /// sensor's health (its link added by the caller), and how far the
    /// data have come, so that a board that never came up shows at once.
    pub fn waiting(pipeline: &Pipeline, streams: &[StreamCounters]) -> Record {
        let config = pipeline.config();
        Record {
            config: config.name.clone(),
            is_final: false,
            cumulative: false,
            window_start: None,
            window_end: None,
            window_start_s: 0.0,
            window_end_s: 0.0,
            segments: 0,
            k_eff: 0.0,
            bias_corrected: false,
            provisional: true,
            segments_dropped: 0,
            segments_transient: 0,
            channels: Vec::new(),
            relative_response: Vec::new(),
            health: sensor_health(pipeline, streams, None),
            excluded: pipeline.excluded().to_vec(),
            datalink: None,
            waiting: Some(Waiting {
                aligned_s: pipeline.aligned_seconds(),
                first_estimate_after_s: config.spectra.update_every_s,
            }),
        }
    }

    pub fn new(
        pipeline: &Pipeline,
        snap: &Snapshot,
        streams: &[StreamCounters],
        is_final: bool,
    ) -> Record {
        let config = pipeline.config();
        let layout = pipeline.layout();
        let e = &snap.estimates;
        let fs = config.sample_rate_hz;
        let origin = pipeline.origin().unwrap_or(snap.start);
        Record {
            config: config.name.clone(),
            is_final,
            cumulative: snap.cumulative(),
            window_start: pipeline.position_time_ns(snap.start).map(utc),
            window_end: pipeline.position_time_ns(snap.end).map(utc),
            window_start_s: (snap.start - origin) as f64 / fs,
            window_end_s: (snap.end - origin) as f64 / fs,
            segments: e.segments,
            k_eff: e.k_eff,
            bias_corrected: e.bias_corrected,
            provisional: e.segments < config.spectra.min_segments,
            segments_dropped: snap.segments_dropped,
            segments_transient: snap.segments_transient,
            channels: channel_records(layout, e, &config.output.bands_hz),
            relative_response: layout
                .sensors
                .iter()
                .zip(&e.relative)
                .skip(1)
                // A single channel has no rotation to estimate: no entry,
                // rather than a message about a multi-axis SNR it cannot have.
                .filter(|(s, _)| s.channels.len() > 1)
                .map(|(s, r)| {
                    let withheld =
                        withheld_because(r.as_ref(), e.segments, config.spectra.min_segments);
                    SensorResponse {
                        sensor: s.name.clone(),
                        response: if withheld.is_some() { None } else { r.clone() },
                        withheld,
                    }
                })
                .collect(),
            health: sensor_health(pipeline, streams, Some(&e.ill_conditioned)),
            excluded: pipeline.excluded().to_vec(),
            datalink: None,
            waiting: None,
        }
    }
}

/// Each active sensor's health (links are added by the driver).
fn sensor_health(
    pipeline: &Pipeline,
    streams: &[StreamCounters],
    ill_conditioned: Option<&[Vec<bool>]>,
) -> Vec<SensorHealth> {
    (pipeline.layout().sensors.iter().enumerate())
        .map(|(i, s)| SensorHealth {
            sensor: s.name.clone(),
            link: None,
            stream: streams
                .get(pipeline.active()[i])
                .copied()
                .unwrap_or_default(),
            alignment: pipeline.lane_health(pipeline.active()[i]),
            ill_conditioned_bins: ill_conditioned
                .map_or(0, |ill| ill[i].iter().filter(|&&b| b).count()),
        })
        .collect()
}

pub(crate) fn channel_records(
    layout: &Layout,
    e: &Estimates,
    bands: &[[f64; 2]],
) -> Vec<ChannelRecord> {
    let df = e.freqs.get(1).copied().unwrap_or(0.0);
    let freqs = &e.freqs;
    let band_bins: Vec<BandBins> = bands.iter().map(|&b| BandBins::new(freqs, b)).collect();
    let mut out = Vec::new();
    for s in &layout.sensors {
        for (c, ch) in s.channels.iter().enumerate() {
            let a = s.offset + c;
            let psd = &e.psd[a];
            // The PSD's sampling variance per bin, for every band's interval.
            let psd_var: Vec<f64> = psd.iter().map(|p| p * p / e.k_eff).collect();
            let bands = bands
                .iter()
                .zip(&band_bins)
                .map(|(&[lo, hi], band)| {
                    let bins = &band.bins;
                    let p_sum: f64 = bins.iter().map(|&k| psd[k]).sum();
                    let coh = layout
                        .sensors
                        .iter()
                        .filter(|o| o.offset != s.offset && o.channels.len() > c)
                        .map(|o| {
                            let b = o.offset + c;
                            let mean = bins
                                .iter()
                                .map(|&k| coherence(&e.matrix, k, a, b))
                                .sum::<f64>()
                                / bins.len().max(1) as f64;
                            (o.name.clone(), mean)
                        })
                        .collect();
                    BandRecord {
                        band_hz: [lo, hi],
                        bins: bins.len(),
                        psd_db: db(p_sum / bins.len().max(1) as f64),
                        psd_rms: (!bins.is_empty()).then(|| (p_sum * df).sqrt()),
                        psd_ci90_db: {
                            let mean = p_sum / bins.len().max(1) as f64;
                            interval_db(mean, layout.sampling.band_mean_variance(bins, &psd_var))
                        },
                        three_channel: bins.iter().any(|&k| !e.three_channel[a][k].is_nan()).then(
                            || {
                                let v = &e.three_channel_var[a];
                                method_band(psd, &e.three_channel[a], v, band, freqs, layout)
                            },
                        ),
                        two_sensor_upper_bound: bins
                            .iter()
                            .any(|&k| !e.two_sensor[a][k].is_nan())
                            .then(|| method_band(psd, &e.two_sensor[a], &[], band, freqs, layout)),
                        three_channel_rotated: e.three_channel_rotated[a].as_ref().map(|n| {
                            let v = e.three_channel_rotated_var[a].as_deref().unwrap_or(&[]);
                            method_band(psd, n, v, band, freqs, layout)
                        }),
                        multi_axis: e.multi_axis[a].as_ref().map(|n| {
                            let v = e.multi_axis_var[a].as_deref().unwrap_or(&[]);
                            method_band(psd, n, v, band, freqs, layout)
                        }),
                        coherence: coh,
                    }
                })
                .collect();
            out.push(ChannelRecord {
                id: format!("{}.{ch}", s.name),
                seed_id: s.seed.then(|| format!("{}.{ch}", s.name)),
                sensor: s.name.clone(),
                channel: ch.clone(),
                unit: s.unit.clone(),
                bands,
            });
        }
    }
    out
}

/// A simulated fixture's truth.csv: each channel's true noise PSD.
pub struct Truth {
    pub freqs: Vec<f64>,
    pub columns: BTreeMap<String, Vec<f64>>,
}

impl Truth {
    /// Reads truth.csv, its first `freqs` bins; None when it is missing or
    /// has fewer.
    pub fn read(path: &std::path::Path, freqs: usize) -> Option<Truth> {
        let mut t = Self::read_all(path)?;
        // The spectra may keep only the first bins (`spectra_max_hz`).
        if t.freqs.len() < freqs {
            return None;
        }
        t.freqs.truncate(freqs);
        for c in t.columns.values_mut() {
            c.truncate(freqs);
        }
        Some(t)
    }

    /// Every row of a truth.csv.
    fn read_all(path: &std::path::Path) -> Option<Truth> {
        let text = std::fs::read_to_string(path).ok()?;
        let mut lines = text.lines();
        let names: Vec<&str> = lines.next()?.split(',').collect();
        let mut cols = vec![Vec::new(); names.len()];
        for line in lines {
            for (c, v) in line.split(',').enumerate() {
                cols.get_mut(c)?.push(v.parse::<f64>().ok()?);
            }
        }
        let freqs = cols.remove(0);
        Some(Truth {
            freqs,
            columns: names[1..].iter().map(|n| n.to_string()).zip(cols).collect(),
        })
    }

    /// The truth at each of `freqs` (a spectra.csv's, which may skip bins
    /// above the bands, see [`crate::pipeline::spectra::SpectraGrid`]): None unless
    /// every one is a bin of the truth's.
    pub fn read_at(path: &std::path::Path, freqs: &[f64]) -> Option<Truth> {
        let all = Self::read_all(path)?;
        let df = all.freqs.get(1)? - all.freqs[0];
        let rows: Vec<usize> = freqs
            .iter()
            .map(|&f| {
                let k = (f / df).round() as usize;
                let t = *all.freqs.get(k)?;
                ((t - f).abs() <= 1e-6 * df).then_some(k)
            })
            .collect::<Option<_>>()?;
        Some(Truth {
            freqs: rows.iter().map(|&k| all.freqs[k]).collect(),
            columns: all
                .columns
                .into_iter()
                .map(|(n, c)| (n, rows.iter().map(|&k| c[k]).collect()))
                .collect(),
        })
    }

    /// A channel's true noise per bin.
    pub fn column(&self, id: &str) -> Option<&[f64]> {
        self.columns.get(id).map(Vec::as_slice)
    }

    /// 10 log10 of the true noise's band mean.
    pub fn band_db(&self, id: &str, [lo, hi]: [f64; 2]) -> Option<f64> {
        let col = self.columns.get(id)?;
        let vals: Vec<f64> = (1..self.freqs.len())
            .filter(|&k| self.freqs[k] >= lo && self.freqs[k] <= hi)
            .map(|k| col[k])
            .collect();
        db(vals.iter().sum::<f64>() / vals.len().max(1) as f64)
    }
}

/// The table `replay` prints at the end, narrowed to `width` columns when
/// the full one (about 150) would not fit: the PSD, both noise floors, the
/// multi-axis interval and SNR, and the truth, without the three-channel
/// interval and SNR or the de-rotated floor.
pub fn table_for(record: &Record, truth: Option<&Truth>, width: Option<usize>) -> String {
    let full = table(record, truth);
    let widest = full.lines().map(|l| l.chars().count()).max().unwrap_or(0);
    match width {
        Some(w) if widest > w => narrow_table(record, truth, &full, w),
        _ => full,
    }
}

/// A unit squared as the PSDs' "dB re 1 ...^2/Hz" says it: `(m/s^2)^2`,
/// but `Pa^2`.
pub fn unit_squared(unit: &str) -> String {
    if unit.contains('/') {
        format!("({unit})^2")
    } else {
        format!("{unit}^2")
    }
}

/// Words of `text` in lines of at most `width` characters (a longer word
/// on a line of its own): wrapped, never cut.
pub fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line += word;
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// [`table_for`]'s narrow form, within `width` (80 at least) columns for
/// SEED ids: the table, then the full table's relative responses and
/// coherence notes, each wrapped.
fn narrow_table(record: &Record, truth: Option<&Truth>, full: &str, width: usize) -> String {
    let mut out = narrow_rows(record, truth);
    let sections = ["\nrelative to the first sensor:", "\ncoherence-limited"];
    if let Some(at) = sections.iter().filter_map(|s| full.find(s)).min() {
        for line in full[at..].lines() {
            for (i, part) in wrap(line, width.max(80) - 4).iter().enumerate() {
                out += &if i == 0 {
                    part.clone()
                } else {
                    format!("    {part}")
                };
                out.push('\n');
            }
            if line.is_empty() {
                out.push('\n');
            }
        }
    }
    out
}

/// The narrow table's rows and footnote.
fn narrow_rows(record: &Record, truth: Option<&Truth>) -> String {
    let f = |x: Option<f64>| x.map_or_else(|| "-".to_string(), |v| format!("{v:.1}"));
    let id_w = (record.channels.iter())
        .map(|c| c.id.chars().count())
        .max()
        .unwrap_or(7)
        .max(7);
    let mut out = format!(
        "{} segments ({} dropped), {:.0} s of data\n\n",
        record.segments,
        record.segments_dropped,
        record.window_end_s - record.window_start_s,
    );
    out += &format!(
        "{:<id_w$} {:>8} {:>7} {:>7} {:>7} {:>14} {:>4}{}\n",
        "channel",
        "band Hz",
        "PSD",
        "3-chan",
        "multi",
        "90 % CI",
        "SNR",
        if truth.is_some() { "   true" } else { "" }
    );
    for c in &record.channels {
        for b in &c.bands {
            let three = b.three_channel.as_ref();
            let multi = b.multi_axis.as_ref();
            let snr = multi
                .and_then(|m| m.snr_db)
                .or(three.and_then(|m| m.snr_db));
            out += &format!(
                "{:<id_w$} {:>8} {:>7} {:>7} {:>7} {:>14} {:>4}{}\n",
                c.id,
                format!("{}-{}", b.band_hz[0], b.band_hz[1]),
                f(b.psd_db),
                match (three, &b.two_sensor_upper_bound) {
                    (None, Some(h)) => h.noise_db.map_or("-".into(), |v| format!("<={v:.1}")),
                    _ => f(three.and_then(|m| m.noise_db)),
                },
                f(multi.and_then(|m| m.noise_db)),
                ci_text(multi.and_then(|m| m.ci90_db)),
                snr.map_or("-".into(), |x| format!("{x:.0}")),
                truth.map_or(String::new(), |t| format!(
                    " {:>6}",
                    f(t.band_db(&c.id, b.band_hz))
                )),
            );
        }
    }
    let unit = record.channels.first().map_or("unit", |c| c.unit.as_str());
    out += &format!(
        "\n(dB re 1 ({unit})^2/Hz, band means; the 90 % CI and SNR are the multi-axis\nfloor's, or the three-channel one's without it; '-' where a mean is <= 0;\nnarrowed to the terminal: --wide for every column)\n"
    );
    out
}

/// The short table `replay` prints at the end (with the true noise where
/// the fixture is simulated).
pub fn table(record: &Record, truth: Option<&Truth>) -> String {
    let f = |x: Option<f64>| x.map_or_else(|| "-".to_string(), |v| format!("{v:.1}"));
    let mut out = format!(
        "{} segments ({} dropped), {:.0} s of data{}\n\n",
        record.segments,
        record.segments_dropped,
        record.window_end_s - record.window_start_s,
        record
            .window_start
            .as_ref()
            .map(|s| format!(" from {s}"))
            .unwrap_or_default()
    );
    out.push_str(&format!(
        "{:<12} {:>13} {:>9} {:>12} {:>15} {:>9} {:>11} {:>12} {:>15} {:>9}{}\n",
        "channel",
        "band Hz",
        "PSD dB",
        "3-chan dB",
        "90 % CI",
        "SNR dB",
        "rotated dB",
        "multi dB",
        "90 % CI",
        "SNR dB",
        if truth.is_some() { "   truth dB" } else { "" }
    ));
    for c in &record.channels {
        for b in &c.bands {
            let three = b.three_channel.as_ref();
            let multi = b.multi_axis.as_ref();
            let true_db = truth.map(|t| format!(" {:>10}", f(t.band_db(&c.id, b.band_hz))));
            out.push_str(&format!(
                "{:<12} {:>13} {:>9} {:>12} {:>15} {:>9} {:>11} {:>12} {:>15} {:>9}{}{}\n",
                c.id,
                format!("{}-{}", b.band_hz[0], b.band_hz[1]),
                f(b.psd_db),
                match (three, &b.two_sensor_upper_bound) {
                    (None, Some(h)) => h.noise_db.map_or("-".into(), |v| format!("<= {v:.1}")),
                    _ => f(three.and_then(|m| m.noise_db)),
                },
                ci_text(three.and_then(|m| m.ci90_db)),
                f(three.and_then(|m| m.snr_db)),
                f(b.three_channel_rotated.as_ref().and_then(|m| m.noise_db)),
                f(multi.and_then(|m| m.noise_db)),
                ci_text(multi.and_then(|m| m.ci90_db)),
                f(multi.and_then(|m| m.snr_db)),
                true_db.unwrap_or_default(),
                missing_note([("3-chan", three), ("multi", multi)], b.bins),
            ));
        }
    }
    let unit = record.channels.first().map_or("unit", |c| c.unit.as_str());
    let squared = unit_squared(unit);
    out.push_str(&format!(
        "\n(noise floors in dB re 1 {squared}/Hz, means over every bin of the band, bias-corrected, with 90 % intervals; '-' where that mean is <= 0; '<=' a two-sensor upper bound where only two sensors have the channel)\n",
    ));
    if !record.relative_response.is_empty() {
        out.push_str("\nrelative to the first sensor:\n");
    }
    for r in &record.relative_response {
        match &r.response {
            Some(x) => out.push_str(&format!(
                "{:<10} rotation {:.3} deg ({}: yaw {:.3}, pitch {}, roll {}{}), gain [{}], time offset {:.6} s over {} bins{}\n",
                r.sensor,
                x.rotation_deg,
                x.frame,
                x.yaw_deg,
                x.pitch_deg.map_or("-".into(), |v| format!("{v:.3}")),
                x.roll_deg.map_or("-".into(), |v| format!("{v:.3}")),
                x.azimuth_deg
                    .map_or(String::new(), |v| format!("; azimuth {v:.3}")),
                x.gain.iter().map(|g| format!("{g:.4}")).collect::<Vec<_>>().join(", "),
                x.time_offset_s,
                x.bins,
                x.reversed_channel
                    .as_ref()
                    .map_or(String::new(), |c| format!("; {}.{c} reversed", r.sensor))
            )),
            None => out.push_str(&format!(
                "{:<10} withheld: {}\n",
                r.sensor,
                r.withheld.as_deref().unwrap_or("not estimated")
            )),
        }
    }
    let limited = coherence_notes(record);
    if !limited.is_empty() {
        out.push_str("\ncoherence-limited (the floor follows the motion: the sensor's own noise is at most the value shown):\n");
        out.push_str(&limited);
    }
    out
}

/// One line per channel, band and method whose floor follows the motion.
fn coherence_notes(record: &Record) -> String {
    let mut out = String::new();
    for ch in &record.channels {
        for b in &ch.bands {
            let methods = [
                ("multi-axis", &b.multi_axis),
                ("3-chan", &b.three_channel),
                ("3-chan rotated", &b.three_channel_rotated),
            ];
            for (label, m) in methods {
                let Some(m) = m else { continue };
                if let (true, Some(x), Some(n)) =
                    (m.coherence_limited, m.motion_incoherence_db, m.noise_db)
                {
                    out.push_str(&format!(
                        "{:<20} {:>6}-{:<6} {label}: <= {n:.1} dB, {:.1} dB below the PSD throughout\n",
                        ch.id, b.band_hz[0], b.band_hz[1], -x
                    ));
                }
            }
        }
    }
    out
}
