//! What an update says: per channel and band the PSD and each method's noise
//! (mean dB and RMS), SNR and coherence; each sensor's relative response and
//! stream health. One `Record` is one line of `estimates.jsonl`.

pub mod history;
mod motion;
pub mod table;

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::ops::Range;

use serde::Serialize;

use crate::format::wire::StreamCounters;
use crate::pipeline::align::LaneHealth;
use crate::pipeline::estimate::{Estimates, Layout, RelativeResponse, coherence};
use crate::pipeline::{Pipeline, SensorPresence, Snapshot};
pub use crate::source::link::{LinkHealth, LinkState};
use crate::time::utc;
use motion::{MOTION_LIMIT_MIN_SNR, motion_groups, motion_limit};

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
    /// The sensors this record's estimates rest on: those in at least one
    /// of its segments (with another sensor).
    pub sensors_used: Vec<String>,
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
    /// The segments this channel's noise estimates rest on (its sensor's
    /// gaps, and its partners', cost it some), and their `k_eff`.
    pub segments: u64,
    pub k_eff: f64,
    /// Fewer than `spectra.min_segments` of them.
    pub provisional: bool,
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
    /// Segments cut with this sensor in them so far, and grid segments
    /// without it (its own gaps, and gaps of all).
    pub segments: u64,
    pub segments_missing: u64,
    /// Out of the newest segments: since when, and why.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub out: Option<SensorOut>,
    /// Its newest gaps while the others had data (at most
    /// `segment::MAX_GAPS`), and how many older ones there were.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub gaps: Vec<GapRecord>,
    #[serde(skip_serializing_if = "is_zero")]
    pub gaps_earlier: u64,
}

fn is_zero(x: &u64) -> bool {
    *x == 0
}

/// A sensor out of the newest segments.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct SensorOut {
    /// "no data" (a gap in its data), "stalled" (it sent nothing for
    /// `daemon.max_stall_s` while the others did), "link down" (its
    /// board or server cannot be reached), "ended" (its stream ended).
    pub reason: &'static str,
    /// Its last data (UTC, where the boards' time is known), and seconds
    /// since the first aligned sample.
    pub since: Option<String>,
    pub since_s: f64,
}

/// A stretch in which one sensor had no data while others had.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct GapRecord {
    pub start: Option<String>,
    pub end: Option<String>,
    pub start_s: f64,
    pub end_s: f64,
    /// Grid segments that touch it (this sensor's estimates lack them).
    pub segments: u64,
}

pub(crate) fn db(x: f64) -> Option<f64> {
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
            sensors_used: Vec::new(),
            channels: Vec::new(),
            relative_response: Vec::new(),
            health: sensor_health(pipeline, streams, None, &[]),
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
            sensors_used: (layout.sensors.iter())
                .filter(|s| {
                    (s.offset..s.offset + s.channels.len()).any(|a| e.channel_segments[a] > 0)
                })
                .map(|s| s.name.clone())
                .collect(),
            channels: channel_records(
                layout,
                e,
                &config.output.bands_hz,
                config.spectra.min_segments,
            ),
            relative_response: layout
                .sensors
                .iter()
                .zip(&e.relative)
                .skip(1)
                // A single channel has no rotation to estimate: no entry,
                // rather than a message about a multi-axis SNR it cannot have.
                .filter(|(s, _)| s.channels.len() > 1)
                .map(|(s, r)| {
                    let segments = e.channel_segments[s.offset];
                    let withheld =
                        withheld_because(r.as_ref(), segments, config.spectra.min_segments);
                    SensorResponse {
                        sensor: s.name.clone(),
                        response: if withheld.is_some() { None } else { r.clone() },
                        withheld,
                    }
                })
                .collect(),
            health: sensor_health(pipeline, streams, Some(&e.ill_conditioned), &snap.presence),
            excluded: pipeline.excluded().to_vec(),
            datalink: None,
            waiting: None,
        }
    }
}

/// Each active sensor's health (links are added by the driver), with its
/// part in the segments as `presence` says (none before the first).
fn sensor_health(
    pipeline: &Pipeline,
    streams: &[StreamCounters],
    ill_conditioned: Option<&[Vec<bool>]>,
    presence: &[SensorPresence],
) -> Vec<SensorHealth> {
    let fs = pipeline.config().sample_rate_hz;
    let origin = pipeline.origin().unwrap_or(0);
    let seconds = |pos: i64| (pos - origin) as f64 / fs;
    let at = |pos: i64| pipeline.position_time_ns(pos).map(utc);
    (pipeline.layout().sensors.iter().enumerate())
        .map(|(i, s)| {
            let p = presence.get(i).cloned().unwrap_or_default();
            SensorHealth {
                sensor: s.name.clone(),
                link: None,
                stream: streams
                    .get(pipeline.active()[i])
                    .copied()
                    .unwrap_or_default(),
                alignment: pipeline.lane_health(pipeline.active()[i]),
                ill_conditioned_bins: ill_conditioned
                    .map_or(0, |ill| ill[i].iter().filter(|&&b| b).count()),
                segments: p.segments_in,
                segments_missing: p.segments_missing,
                out: p.out.map(|(why, from)| SensorOut {
                    reason: why.as_str(),
                    since: at(from),
                    since_s: seconds(from),
                }),
                gaps: (p.gaps.iter())
                    .map(|g| GapRecord {
                        start: at(g.start),
                        end: at(g.end),
                        start_s: seconds(g.start),
                        end_s: seconds(g.end),
                        segments: pipeline.segments_touching(g.start, g.end),
                    })
                    .collect(),
                gaps_earlier: p.gaps_earlier,
            }
        })
        .collect()
}

pub(crate) fn channel_records(
    layout: &Layout,
    e: &Estimates,
    bands: &[[f64; 2]],
    min_segments: u64,
) -> Vec<ChannelRecord> {
    let df = e.freqs.get(1).copied().unwrap_or(0.0);
    let freqs = &e.freqs;
    let band_bins: Vec<BandBins> = bands.iter().map(|&b| BandBins::new(freqs, b)).collect();
    let mut out = Vec::new();
    for (i, s) in layout.sensors.iter().enumerate() {
        for (c, ch) in s.channels.iter().enumerate() {
            let a = s.offset + c;
            let psd = &e.psd[a];
            // The PSD's sampling variance per bin, for every band's interval.
            let psd_var: Vec<f64> = psd.iter().map(|p| p * p / e.channel_k_eff[a]).collect();
            let bands = bands
                .iter()
                .zip(&band_bins)
                .map(|(&[lo, hi], band)| {
                    let bins = &band.bins;
                    let p_sum: f64 = bins.iter().map(|&k| psd[k]).sum();
                    let coh = (layout.sensors.iter().enumerate())
                        .filter(|(j, o)| *j != i && o.channels.len() > c)
                        .filter_map(|(j, o)| {
                            let b = o.offset + c;
                            let m = e.pair_matrix(i, j)?;
                            let mean = bins.iter().map(|&k| coherence(m, k, a, b)).sum::<f64>()
                                / bins.len().max(1) as f64;
                            Some((o.name.clone(), mean))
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
                segments: e.channel_segments[a],
                k_eff: e.channel_k_eff[a],
                provisional: e.channel_segments[a] < min_segments,
                bands,
            });
        }
    }
    out
}
