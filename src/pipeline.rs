//! The processing pipeline both `replay` and the daemon drive:
//! blocks -> align -> segments -> spectra -> rolling and cumulative sums ->
//! estimates at every update. Memory is bounded by the rolling window.

use std::collections::VecDeque;

use rustfft::num_complex::Complex64;

use crate::align::{Aligner, LaneHealth, Mismatch};
use crate::config::{Align, Config};
use crate::estimate::{Estimates, Layout, estimate};
use crate::segment::Segmenter;
use crate::spectra::{CsdSum, Rolling, Transformer};
use crate::wire::Block;

/// An estimate and the stretch of data it covers.
#[derive(Debug, Clone)]
pub struct Snapshot {
    pub estimates: Estimates,
    /// Grid positions [start, end) covered by the averaged segments.
    pub start: i64,
    pub end: i64,
    /// Since the start of the record.
    pub cumulative: bool,
    /// Segments dropped so far because they touched a gap.
    pub segments_dropped: u64,
}

pub struct Pipeline {
    config: Config,
    layout: Layout,
    aligner: Aligner,
    segmenter: Segmenter,
    transformer: Transformer,
    rolling: Rolling,
    /// Start positions of the segments in the rolling window.
    rolling_starts: VecDeque<i64>,
    cumulative: CsdSum,
    first_segment: Option<i64>,
    last_segment: Option<i64>,
    spare: Option<Vec<Complex64>>,
    update_every: i64,
    next_update: Option<i64>,
    /// Index alignment: a (position, board time) pair to date positions by.
    time_base: Option<(i64, i64)>,
    /// End of the newest aligned chunk.
    aligned_end: Option<i64>,
    pending: Vec<Snapshot>,
}

impl Pipeline {
    pub fn new(config: &Config) -> Self {
        let layout = Layout::new(config);
        let channels = layout.channels();
        let s = &config.spectra;
        let transformer = Transformer::new(s, config.sample_rate_hz, channels);
        let bins = transformer.bins();
        Self {
            aligner: Aligner::new(config),
            segmenter: Segmenter::new(s.segment_len, s.overlap, channels),
            rolling: Rolling::new(s.average_segments, bins, channels),
            rolling_starts: VecDeque::new(),
            cumulative: CsdSum::new(bins, channels),
            transformer,
            first_segment: None,
            last_segment: None,
            spare: None,
            update_every: ((s.update_every_s * config.sample_rate_hz).round() as i64).max(1),
            next_update: None,
            time_base: None,
            aligned_end: None,
            pending: Vec::new(),
            layout,
            config: config.clone(),
        }
    }

    pub fn config(&self) -> &Config {
        &self.config
    }

    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    pub fn lane_health(&self, sensor: usize) -> LaneHealth {
        self.aligner.health(sensor)
    }

    /// Where `sensor`'s data end so far (replay feeds the one furthest behind).
    pub fn buffered_end(&self, sensor: usize) -> Option<i64> {
        self.aligner.buffered_end(sensor)
    }

    /// Segments formed so far.
    pub fn segments(&self) -> u64 {
        self.segmenter.emitted()
    }

    /// Aligned positions seen, from the first to the newest.
    pub fn aligned_samples(&self) -> i64 {
        match (self.segmenter.origin(), self.aligned_end) {
            (Some(o), Some(e)) => e - o,
            _ => 0,
        }
    }

    /// Seconds of aligned data since the first aligned sample.
    pub fn aligned_seconds(&self) -> f64 {
        self.aligned_samples() as f64 / self.config.sample_rate_hz
    }

    /// The grid origin (first aligned position), once known.
    pub fn origin(&self) -> Option<i64> {
        self.segmenter.origin()
    }

    /// Board time (ns since 1970) of a grid position, where known.
    pub fn position_time_ns(&self, pos: i64) -> Option<i64> {
        match self.config.align {
            Align::Time => Some(self.aligner.position_to_time_ns(pos)),
            Align::Index => self.time_base.map(|(p0, t0)| {
                t0 + ((pos - p0) as f64 * 1e9 / self.config.sample_rate_hz).round() as i64
            }),
        }
    }

    /// Adds a decoded block of `sensor` and processes whatever becomes
    /// aligned; updates that fall due are queued for [`Self::take_updates`].
    pub fn push(&mut self, sensor: usize, block: &Block) -> Result<(), Mismatch> {
        if self.time_base.is_none() && self.config.align == Align::Index && sensor == 0 {
            self.time_base = block.time_ns().map(|t| (block.first_index() as i64, t));
        }
        self.aligner.push(sensor, block)?;
        while let Some(chunk) = self.aligner.pop() {
            let Self {
                segmenter,
                transformer,
                rolling,
                rolling_starts,
                cumulative,
                spare,
                first_segment,
                last_segment,
                ..
            } = self;
            segmenter.push(&chunk, |seg| {
                let mut spectrum = spare.take().unwrap_or_default();
                transformer.transform(&seg, &mut spectrum);
                cumulative.add(&spectrum);
                *spare = rolling.push(spectrum);
                rolling_starts.push_back(seg.start);
                if rolling_starts.len() > rolling.capacity() {
                    rolling_starts.pop_front();
                }
                first_segment.get_or_insert(seg.start);
                *last_segment = Some(seg.start);
            });
            let end = chunk.start + chunk.len as i64;
            self.aligned_end = Some(end);
            let origin = self.segmenter.origin().unwrap_or(chunk.start);
            let next = *self.next_update.get_or_insert(origin + self.update_every);
            if end >= next {
                while self.next_update.unwrap() <= end {
                    *self.next_update.as_mut().unwrap() += self.update_every;
                }
                if let Some(snap) = self.rolling_snapshot() {
                    self.pending.push(snap);
                }
            }
        }
        Ok(())
    }

    /// Updates that fell due since the last call.
    pub fn take_updates(&mut self) -> Vec<Snapshot> {
        std::mem::take(&mut self.pending)
    }

    fn snapshot(&self, sum: &CsdSum, start: i64, end: i64, cumulative: bool) -> Snapshot {
        let m = sum.density(self.transformer.scale(), self.transformer.freqs());
        Snapshot {
            estimates: estimate(m, &self.layout),
            start,
            end,
            cumulative,
            segments_dropped: self.segmenter.dropped(),
        }
    }

    /// The estimate over the rolling window, if it holds a segment.
    pub fn rolling_snapshot(&self) -> Option<Snapshot> {
        let first = *self.rolling_starts.front()?;
        let last = *self.rolling_starts.back()?;
        let len = self.config.spectra.segment_len as i64;
        Some(self.snapshot(self.rolling.sum(), first, last + len, false))
    }

    /// The estimate over every segment since the start, if there is one.
    pub fn cumulative_snapshot(&self) -> Option<Snapshot> {
        let len = self.config.spectra.segment_len as i64;
        Some(self.snapshot(
            &self.cumulative,
            self.first_segment?,
            self.last_segment? + len,
            true,
        ))
    }
}
