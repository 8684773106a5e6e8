//! Noise over time: every `output.history_every_s` of data, the estimates of
//! that interval's segments alone (not the rolling window), one line of
//! `noise-history.jsonl` each. A line holds each channel's band figures,
//! as in estimates.jsonl, and its floor and PSD on a grid of 1/8 octave
//! (each point the linear mean of the bins within half an octave), which
//! `huddle plot --history` turns into PPSD-style probability densities.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Error, IoContext, Result};
use crate::pipeline::estimate::Estimates;
use crate::pipeline::{Pipeline, Snapshot};
use crate::report::{BandRecord, channel_records};
use crate::time::utc;

pub const HISTORY_FILE: &str = "noise-history.jsonl";

/// Grid points per octave, and the width each averages (octaves).
const PER_OCTAVE: f64 = 8.0;
const AVERAGED_OCTAVES: f64 = 0.5;

#[derive(Debug, Clone, Serialize)]
pub struct HistoryRecord {
    pub config: Option<String>,
    /// The interval's first and last instant (UTC, RFC 3339), where the
    /// boards' time is known, and in seconds since the first aligned sample.
    pub start: Option<String>,
    pub end: Option<String>,
    pub start_s: f64,
    pub end_s: f64,
    pub segments: u64,
    pub k_eff: f64,
    /// Fewer than `spectra.min_segments` segments (a short last interval).
    pub provisional: bool,
    /// Segments of the interval left out as transients.
    pub segments_transient: u64,
    /// Grid frequencies of `noise_db` and `psd_db`.
    pub freqs_hz: Vec<f64>,
    pub channels: Vec<HistoryChannel>,
}

#[derive(Debug, Clone, Serialize)]
pub struct HistoryChannel {
    pub id: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed_id: Option<String>,
    pub unit: String,
    /// Which estimate `noise_db` is: "multi_axis" where it applies, else
    /// "three_channel".
    pub method: &'static str,
    /// dB re 1 unit^2/Hz per grid point; null where the mean is <= 0.
    pub noise_db: Vec<Option<f64>>,
    pub psd_db: Vec<Option<f64>>,
    pub bands: Vec<BandRecord>,
}

/// Grid points (centre, bins averaged) over `bins`: every 1/8 octave from
/// the lowest, each the bins within a quarter octave either side.
fn grid(freqs: &[f64], bins: &[usize]) -> Vec<(f64, Vec<usize>)> {
    let (Some(&first), Some(&last)) = (bins.first(), bins.last()) else {
        return Vec::new();
    };
    let (lo, hi) = (freqs[first], freqs[last]);
    if lo <= 0.0 {
        return Vec::new();
    }
    let half = 2f64.powf(AVERAGED_OCTAVES / 2.0);
    let points = ((hi / lo).log2() * PER_OCTAVE).floor() as usize + 1;
    (0..points)
        .filter_map(|i| {
            let f = lo * 2f64.powf(i as f64 / PER_OCTAVE);
            let inside: Vec<usize> = bins
                .iter()
                .copied()
                .filter(|&k| freqs[k] >= f / half && freqs[k] < f * half)
                .collect();
            (!inside.is_empty()).then_some((f, inside))
        })
        .collect()
}

fn mean_db(values: &[f64], bins: &[usize]) -> Option<f64> {
    let (sum, n) = bins
        .iter()
        .map(|&k| values[k])
        .filter(|v| v.is_finite())
        .fold((0.0, 0usize), |(s, n), v| (s + v, n + 1));
    (n > 0 && sum > 0.0).then(|| 10.0 * (sum / n as f64).log10())
}

impl HistoryRecord {
    pub fn new(pipeline: &Pipeline, snap: &Snapshot) -> HistoryRecord {
        let config = pipeline.config();
        let layout = pipeline.layout();
        let e: &Estimates = &snap.estimates;
        let fs = config.sample_rate_hz;
        let origin = pipeline.origin().unwrap_or(snap.start);
        let points = grid(&e.freqs, &crate::pipeline::plan::history_bins(config));
        let bands = channel_records(
            layout,
            e,
            &config.output.bands_hz,
            config.spectra.min_segments,
        );
        let mut channels = Vec::new();
        for (s, band_records) in layout
            .sensors
            .iter()
            .flat_map(|s| (0..s.channels.len()).map(move |c| (s, c)))
            .zip(bands)
        {
            let (sensor, c) = s;
            let a = sensor.offset + c;
            let (method, noise) = match &e.multi_axis[a] {
                Some(n) => ("multi_axis", n),
                None => ("three_channel", &e.three_channel[a]),
            };
            channels.push(HistoryChannel {
                id: band_records.id,
                seed_id: band_records.seed_id,
                unit: band_records.unit,
                method,
                noise_db: points.iter().map(|(_, b)| mean_db(noise, b)).collect(),
                psd_db: points.iter().map(|(_, b)| mean_db(&e.psd[a], b)).collect(),
                bands: band_records.bands,
            });
        }
        HistoryRecord {
            config: config.name.clone(),
            start: pipeline.position_time_ns(snap.start).map(utc),
            end: pipeline.position_time_ns(snap.end).map(utc),
            start_s: (snap.start - origin) as f64 / fs,
            end_s: (snap.end - origin) as f64 / fs,
            segments: e.segments,
            k_eff: e.k_eff,
            provisional: e.segments < config.spectra.min_segments,
            segments_transient: snap.segments_transient,
            freqs_hz: points.iter().map(|p| p.0).collect(),
            channels,
        }
    }
}

/// A history line as `huddle plot --history` reads it.
#[derive(Debug, Clone, Deserialize)]
pub struct HistoryLine {
    pub config: Option<String>,
    pub start: Option<String>,
    pub start_s: f64,
    pub end_s: f64,
    pub segments: u64,
    pub provisional: bool,
    pub freqs_hz: Vec<f64>,
    pub channels: Vec<HistoryLineChannel>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct HistoryLineChannel {
    pub id: String,
    pub unit: String,
    pub noise_db: Vec<Option<f64>>,
    pub bands: Vec<HistoryLineBand>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct HistoryLineBand {
    pub band_hz: [f64; 2],
    pub multi_axis: Option<HistoryLineMethod>,
    pub three_channel: Option<HistoryLineMethod>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct HistoryLineMethod {
    pub noise_db: Option<f64>,
}

impl HistoryLineBand {
    /// The band's floor by the method the grid uses.
    pub fn noise_db(&self) -> Option<f64> {
        match &self.multi_axis {
            Some(m) => m.noise_db,
            None => self.three_channel.as_ref().and_then(|m| m.noise_db),
        }
    }
}

/// Reads noise-history.jsonl (a file, or the one in a directory); a line
/// that does not parse is an error naming it.
pub fn load(input: &Path) -> Result<Vec<HistoryLine>> {
    let path = if input.is_dir() {
        input.join(HISTORY_FILE)
    } else {
        input.to_owned()
    };
    let text = std::fs::read_to_string(&path).at(&path)?;
    parse(&text, &path, 0)
}

/// The history lines of `text`, read from `path` from its line
/// `first_line` + 1 on (a tail of it, for the web view).
pub fn parse(text: &str, path: &Path, first_line: usize) -> Result<Vec<HistoryLine>> {
    let mut lines = Vec::new();
    for (n, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let parsed: HistoryLine = serde_json::from_str(line).map_err(|e| {
            Error::Invalid(format!(
                "{}: line {}: not a huddle history line ({e}); a line cut short by a crash can be deleted",
                path.display(),
                first_line + n + 1
            ))
        })?;
        lines.push(parsed);
    }
    if lines.is_empty() {
        return Err(Error::Invalid(format!(
            "{}: no history lines yet: one is written every output.history_every_s of data",
            path.display()
        )));
    }
    Ok(lines)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_points_are_an_eighth_of_an_octave_apart_and_average_half_an_octave() {
        let freqs: Vec<f64> = (0..=512).map(|k| k as f64 * 0.1).collect();
        let bins: Vec<usize> = (10..=400).collect();
        let g = grid(&freqs, &bins);
        assert!((g[0].0 - 1.0).abs() < 1e-12);
        assert!((g[8].0 - 2.0).abs() < 1e-12);
        // 2 Hz averages 2/2^0.25 = 1.68 Hz .. 2 * 2^0.25 = 2.38 Hz.
        assert_eq!(g[8].1.first(), Some(&17));
        assert_eq!(g[8].1.last(), Some(&23));
        assert!(g.last().unwrap().0 <= 40.0);
    }
}
