//! The processing pipeline both `replay` and the daemon drive:
//! blocks -> align -> segments -> spectra -> rolling and cumulative sums ->
//! estimates at every update. Memory is bounded by the rolling window.
//!
//! Two stages on two threads: this one aligns, cuts and transforms
//! segments; a spectral worker keeps the sums and computes the estimates,
//! so the two cores share the work. Updates come back in order.

pub mod align;
mod build;
mod copy32;
pub mod csd;
pub mod estimate;
mod fastsum;
pub mod frame;
pub mod plan;
pub mod presence;
pub mod rolling;
pub mod segment;
mod snapshot;
pub mod spectra;
pub mod spill;
pub mod transient;
mod worker;

use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError, SyncSender, TrySendError};
use std::thread::JoinHandle;
use std::time::Duration;

use crate::config::{Align, Config};
use crate::format::response::ChannelResponses;
use crate::format::wire::Block;
use crate::pipeline::align::{AlignedChunk, Aligner, LaneHealth, Mismatch};
use crate::pipeline::estimate::Layout;
use crate::pipeline::segment::Segmenter;
use crate::pipeline::spectra::{Spectrum, Transformer};
use crate::pipeline::spill::SpillWriter;
use crate::pipeline::transient::TransientGate;
use crate::pipeline::worker::{Placed, Request, Work};

pub use snapshot::{OutReason, SensorPresence, Snapshot, SnapshotKind, SpectraEvery};

/// The first of `next`, `next + every`, ... after `end`, in one step: the
/// data may jump far ahead (a board's index), and a loop would spin.
fn next_after(next: i64, end: i64, every: i64) -> i64 {
    let steps = (end - next) / every + 1;
    next.saturating_add(steps.saturating_mul(every))
}

/// The largest segment (all channels, in bytes) the worker is handed to
/// transform: longer ones are transformed where they are cut, so that the
/// buffers in flight stay small.
const MAX_PREPARED_BYTES: usize = 2 << 20;

/// A segment is handed to the worker to transform while fewer work items
/// than this wait for it, else transformed here. Of the queue's four, 3
/// was the fastest: the 1-h replay took 0.149 s, against 0.158 s when
/// every other segment was handed over (0.164 s at 1, 0.160 s at 5).
const HAND_OVER_BELOW: usize = 3;

pub struct Pipeline {
    config: Config,
    layout: Layout,
    aligner: Aligner,
    /// The aligned chunk being segmented, its memory reused.
    chunk: AlignedChunk,
    segmenter: Segmenter,
    transformer: Transformer,
    first_segment: Option<i64>,
    last_segment: Option<i64>,
    update_every: i64,
    next_update: Option<i64>,
    /// Index alignment: a (position, board time) pair to date positions by.
    time_base: Option<(i64, i64)>,
    /// End of the newest aligned chunk.
    aligned_end: Option<i64>,
    work: Option<SyncSender<Work>>,
    done: Receiver<Snapshot>,
    spare: Receiver<Spectrum>,
    spare_prepared: Receiver<Vec<f64>>,
    /// Work items sent to the worker and not yet done: a segment is handed
    /// over untransformed only when the worker is idle or about to be, so
    /// that the transforms go to whichever core has time for them.
    backlog: Arc<AtomicUsize>,
    worker: Option<JoinHandle<()>>,
    /// Snapshots asked for and not yet taken.
    outstanding: usize,
    /// Snapshots taken from the worker while waiting to send it work, for
    /// [`Self::take_updates`], in order.
    ready: VecDeque<Snapshot>,
    /// Snapshots asked of the worker so far, of every kind: a driver pairs
    /// each with what it knew when it was asked (see [`Self::requested`]).
    requested: u64,
    /// `output.history_every_s` in samples (0: no history).
    history_every: i64,
    next_history: Option<i64>,
    /// First segment start and last segment end of the current interval.
    interval: Option<(i64, i64)>,
    transients: Option<TransientGate>,
    transients_before_interval: u64,
    /// The config as given, and which of its sensors the pipeline uses
    /// (all but those excluded for data that cannot fit, see [`Self::push`]).
    full: Config,
    active: Vec<usize>,
    excluded: Vec<Excluded>,
    all_responses: Option<ChannelResponses>,
    spectra: SpectraEvery,
    /// Where a window on disk keeps its samples (the output directory).
    window_dir: Option<PathBuf>,
    /// The window's samples, written as segments are accepted, when they
    /// are kept on disk (see [`spill`]).
    spill: Option<SpillWriter>,
    /// The masks of segments that lacked a sensor so far, summed apart (at
    /// most `most_masks`, see [`presence::admit`]), and the mask of all.
    masks_seen: Vec<u64>,
    most_masks: usize,
    full_mask: u64,
    /// Per sensor its channels; and per channel whether it is out of a
    /// segment whose mask was narrowed.
    sensor_channels: Vec<usize>,
    absent: Vec<bool>,
    /// Segments that fit none of the masks summed apart: dropped, counted
    /// with the segments that touched a gap.
    segments_unsummed: u64,
}

/// A sensor left out of the estimates, and why.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Excluded {
    pub sensor: String,
    pub reason: String,
}

/// The fewest sensors estimates need.
pub const MIN_SENSORS: usize = 3;

impl Pipeline {
    pub fn new(config: &Config) -> Self {
        Self::with_responses(config, None, SpectraEvery::Update)
    }

    /// A pipeline whose spectra have `responses` removed (physical units).
    pub fn with_responses(
        config: &Config,
        responses: Option<ChannelResponses>,
        spectra: SpectraEvery,
    ) -> Self {
        Self::writing_in(config, responses, spectra, None)
    }

    /// As [`Self::with_responses`]; a window whose samples go on disk
    /// (`spectra.window_store`, see [`plan::window_on_disk`]) keeps them
    /// in `window_dir`, else it stays in memory.
    pub fn writing_in(
        config: &Config,
        responses: Option<ChannelResponses>,
        spectra: SpectraEvery,
        window_dir: Option<&Path>,
    ) -> Self {
        let window_dir = window_dir.map(Path::to_path_buf);
        let mut p = Self::build(config, responses.clone(), spectra, window_dir);
        p.all_responses = responses;
        p
    }

    /// Whether config sensor `sensor` has been left out.
    pub fn lane_is_excluded(&self, sensor: usize) -> bool {
        self.lane(sensor).is_none()
    }

    /// Sensors left out of the estimates so far.
    pub fn excluded(&self) -> &[Excluded] {
        &self.excluded
    }

    /// The config sensor of each sensor of the layout.
    pub fn active(&self) -> &[usize] {
        &self.active
    }

    /// The lane of config sensor `sensor`, if it is active.
    fn lane(&self, sensor: usize) -> Option<usize> {
        self.active.iter().position(|&s| s == sensor)
    }

    pub fn config(&self) -> &Config {
        &self.config
    }

    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// Alignment figures of config sensor `sensor` (none once excluded).
    pub fn lane_health(&self, sensor: usize) -> LaneHealth {
        self.lane(sensor)
            .map_or_else(LaneHealth::default, |l| self.aligner.health(l))
    }

    /// Where config sensor `sensor`'s data end so far (replay feeds the one
    /// furthest behind); an excluded sensor is never waited for.
    pub fn buffered_end(&self, sensor: usize) -> Option<i64> {
        match self.lane(sensor) {
            Some(l) => self.aligner.buffered_end(l),
            None => Some(i64::MAX),
        }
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
                t0.saturating_add(
                    (pos.saturating_sub(p0) as f64 * 1e9 / self.config.sample_rate_hz).round()
                        as i64,
                )
            }),
        }
    }

    fn send(&mut self, work: Work) {
        if matches!(work, Work::Snapshot(_)) {
            self.requested += 1;
        }
        self.backlog.fetch_add(1, Ordering::Relaxed);
        let queue = self.work.as_ref().expect("the pipeline is not finished");
        let mut work = work;
        // The worker may be waiting to hand back a snapshot nobody has
        // taken yet (a catch-up pushes minutes of data between two looks
        // at the updates): take its snapshots while waiting for room, or
        // the two threads would wait on each other for good.
        loop {
            match queue.try_send(work) {
                Ok(()) => return,
                Err(TrySendError::Full(w)) => {
                    work = w;
                    match self.done.recv_timeout(Duration::from_millis(1)) {
                        Ok(snap) => {
                            self.outstanding -= 1;
                            self.ready.push_back(snap);
                        }
                        Err(RecvTimeoutError::Timeout) => {}
                        Err(RecvTimeoutError::Disconnected) => panic!("the spectral worker runs"),
                    }
                }
                Err(TrySendError::Disconnected(_)) => panic!("the spectral worker runs"),
            }
        }
    }

    /// Adds a decoded block of config sensor `sensor` and processes
    /// whatever becomes aligned; updates that fall due are collected by
    /// [`Self::take_updates`]. A block that cannot fit the config (channel
    /// count, rate) is refused; its sensor is then left out, if enough
    /// others remain, so that one bad board does not stop the rest.
    pub fn push(&mut self, sensor: usize, block: &Block) -> Result<(), Mismatch> {
        let Some(lane) = self.lane(sensor) else {
            return Ok(());
        };
        if self.time_base.is_none() && self.config.align == Align::Index && lane == 0 {
            self.time_base = block
                .time_ns()
                .map(|t| (block.first_index().min(1 << 62) as i64, t));
        }
        if let Err(m) = self.aligner.push(lane, block) {
            if self.active.len() > MIN_SENSORS {
                self.exclude(sensor, m.to_string());
            }
            return Err(m);
        }
        self.align_more();
        Ok(())
    }

    /// Cuts and hands on whatever the aligner can give now.
    fn align_more(&mut self) {
        let mut chunk = std::mem::take(&mut self.chunk);
        while self.aligner.pop_into(&mut chunk) {
            // A window on disk is given each segment as it is cut, so that
            // the pipeline never runs more than a few segments ahead of it
            // (see `spill::LEAD_SEGMENTS`); the rows of a chunk in pieces
            // give the same segments.
            let piece = match self.spill {
                Some(_) => self.segmenter.hop(),
                None => chunk.len,
            };
            let mut from = 0;
            loop {
                let to = (from + piece).min(chunk.len);
                self.segment_rows(&chunk, from..to);
                from = to;
                if from >= chunk.len {
                    break;
                }
            }
            let end = chunk.start + chunk.len as i64;
            self.aligned_end = Some(end);
            let origin = self.segmenter.origin().unwrap_or(chunk.start);
            let next = *self.next_update.get_or_insert(origin + self.update_every);
            if end >= next {
                self.next_update = Some(next_after(next, end, self.update_every));
                self.request_rolling();
            }
            if self.history_every > 0 {
                let next = *self.next_history.get_or_insert(origin + self.history_every);
                if end >= next {
                    self.next_history = Some(next_after(next, end, self.history_every));
                    self.request_interval();
                }
            }
        }
        self.chunk = chunk;
    }

    /// Config sensor `sensor`'s stream has ended (a recording's end): the
    /// others go on without it.
    pub fn end_of(&mut self, sensor: usize) {
        if let Some(lane) = self.lane(sensor) {
            self.aligner.end(lane);
            self.align_more();
        }
    }

    /// Cuts, transforms and hands over the segments rows `rows` of
    /// `chunk` complete.
    fn segment_rows(&mut self, chunk: &AlignedChunk, rows: std::ops::Range<usize>) {
        let mut segments = Vec::new();
        let (transformer, spare, spare_prepared) =
            (&mut self.transformer, &self.spare, &self.spare_prepared);
        let (transients, spill) = (&mut self.transients, &mut self.spill);
        // The transient gate needs every transform here, in order.
        let shared = transients.is_none()
            && self.config.spectra.segment_len * self.layout.channels() * 8 <= MAX_PREPARED_BYTES;
        let backlog = &self.backlog;
        let mut spill_failed = None;
        let (seen, full, most) = (&mut self.masks_seen, self.full_mask, self.most_masks);
        let (sensor_channels, absent) = (&self.sensor_channels, &mut self.absent);
        let unsummed = &mut self.segments_unsummed;
        self.segmenter.push_rows(chunk, rows, |seg| {
            // A segment that lacks a sensor is summed apart by the sensors
            // it holds, as one of a bounded number of masks.
            let mask = match presence::admit(seen, full, seg.mask, most) {
                Some(m) => m,
                None => {
                    *unsummed += 1;
                    return;
                }
            };
            let seg = if mask == seg.mask {
                seg
            } else {
                segment::absent_channels(sensor_channels, mask, absent);
                seg.leaving_out(mask, absent)
            };
            let mut make = |placed| {
                if shared && backlog.load(Ordering::Relaxed) < HAND_OVER_BELOW {
                    let mut prepared = spare_prepared.try_recv().unwrap_or_default();
                    transformer.prepare(&seg, &mut prepared);
                    return Some(Work::Prepared(prepared, placed));
                }
                let mut spectrum = spare.try_recv().unwrap_or_default();
                transformer.transform(&seg, &mut spectrum);
                if let (Some(gate), Some(energy)) = (transients.as_mut(), transformer.energy()) {
                    if gate.is_transient(energy.to_vec()) {
                        return None;
                    }
                }
                Some(Work::Segment(spectrum, placed))
            };
            let placed = Placed {
                start: seg.start,
                spilled: None,
                mask: if seg.partial() { seg.mask } else { full },
            };
            let Some(mut work) = make(placed) else {
                return;
            };
            // Only an accepted segment's samples are kept.
            if let Some(writer) = spill.as_mut() {
                match writer.write(&seg) {
                    Ok(at) => match &mut work {
                        Work::Segment(_, p) | Work::Prepared(_, p) => p.spilled = Some(at),
                        Work::Snapshot(_) => {}
                    },
                    Err(e) => {
                        spill_failed = Some(e);
                        *spill = None;
                    }
                }
            }
            segments.push((seg.start, work));
        });
        if let Some(e) = spill_failed {
            tracing::warn!(
                "the rolling window's samples cannot be written: {e}; the window starts again, in memory"
            );
        }
        let len = self.config.spectra.segment_len as i64;
        for (start, work) in segments {
            self.send(work);
            let interval = self.interval.get_or_insert((start, start + len));
            interval.1 = start + len;
            self.first_segment.get_or_insert(start);
            self.last_segment = Some(start);
        }
    }

    /// Grid segments that touch positions `[start, end)`.
    pub fn segments_touching(&self, start: i64, end: i64) -> u64 {
        self.segmenter.touching(start, end)
    }

    /// Each sensor of the layout's part in the segments so far.
    fn presence(&self) -> Vec<SensorPresence> {
        let expected = self.segmenter.expected(self.aligned_end.unwrap_or(0));
        (0..self.layout.sensors.len())
            .map(|l| {
                let gaps = self.segmenter.gaps(l);
                let open = gaps
                    .open
                    .then(|| gaps.newest.back().map(|g| g.start))
                    .flatten();
                let here = self.aligned_end.unwrap_or(0);
                // Out while the others go on (a stream that ended with the
                // rest is not out).
                let (ended, left_out) = (self.aligner.ended(l), self.aligner.left_out(l));
                let out = match open {
                    Some(at) if ended => Some((OutReason::Ended, at)),
                    Some(at) if left_out => Some((OutReason::Stalled, at)),
                    Some(at) => Some((OutReason::NoData, at)),
                    None if left_out && !ended => Some((OutReason::Stalled, here)),
                    None => None,
                };
                SensorPresence {
                    segments_in: self.segmenter.emitted_with(l),
                    segments_missing: expected.saturating_sub(self.segmenter.emitted_with(l)),
                    gaps: gaps.newest.iter().copied().collect(),
                    gaps_earlier: gaps.earlier,
                    out,
                }
            })
            .collect()
    }

    /// Segments not formed so far: they touched a gap of all but one
    /// sensor, or fit no mask summed apart.
    fn segments_dropped(&self) -> u64 {
        self.segmenter.dropped() + self.segments_unsummed
    }

    /// Segments left out as transients so far.
    fn transients(&self) -> u64 {
        self.transients.as_ref().map_or(0, |g| g.rejected)
    }

    /// Asks for the estimate of the segments since the last interval.
    fn request_interval(&mut self) {
        let Some((start, end)) = self.interval.take() else {
            return;
        };
        let transients = self.transients();
        self.send(Work::Snapshot(Request {
            start,
            end,
            kind: SnapshotKind::Interval,
            segments_dropped: self.segments_dropped(),
            segments_transient: transients - self.transients_before_interval,
            presence: self.presence(),
        }));
        self.transients_before_interval = transients;
        self.outstanding += 1;
    }

    fn request_rolling(&mut self) {
        let Some(last) = self.last_segment else {
            return;
        };
        let len = self.config.spectra.segment_len as i64;
        self.send(Work::Snapshot(Request {
            // The worker, which holds the window, knows its first segment.
            start: last,
            end: last + len,
            kind: SnapshotKind::Rolling,
            segments_dropped: self.segments_dropped(),
            segments_transient: self.transients(),
            presence: self.presence(),
        }));
        self.outstanding += 1;
    }

    /// Lets the other sensors go on without one that has stalled for
    /// more than `max_stall_s(config sensor)` of their data (see
    /// [`Aligner::release_stall`]).
    pub fn release_stall(&mut self, max_stall_s: impl Fn(usize) -> f64) -> i64 {
        let fs = self.config.sample_rate_hz;
        let active = &self.active;
        let released = self
            .aligner
            .release_stall(|l| (max_stall_s(active[l]) * fs).round() as i64);
        if released > 0 {
            self.align_more();
        }
        released
    }

    /// Whether config sensor `sensor` is left out now: nothing buffered,
    /// and stalled past `max_stall_s` or ended.
    pub fn left_out(&self, sensor: usize) -> bool {
        self.lane(sensor).is_some_and(|l| self.aligner.left_out(l))
    }

    /// Snapshots asked for so far, of every kind, counting the ones
    /// [`Self::finish`] asks: they come back in this order. A driver that
    /// notes its sources' counters whenever this grows reports each update
    /// with the counters of the moment its window closed, not of the
    /// moment the worker was done, which would depend on the threads'
    /// timing.
    pub fn requested(&self) -> u64 {
        self.requested
    }

    /// Updates that are ready, oldest first (never waits).
    pub fn take_updates(&mut self) -> Vec<Snapshot> {
        let done: Vec<Snapshot> = self.done.try_iter().collect();
        self.outstanding -= done.len();
        let mut ready: Vec<Snapshot> = self.ready.drain(..).collect();
        ready.extend(done);
        ready
    }

    /// Ends the record: every update still coming (with the history of the
    /// last, partial interval), then the cumulative estimate since the
    /// start (None if no segment was formed).
    pub fn finish(&mut self) -> (Vec<Snapshot>, Option<Snapshot>) {
        if self.history_every > 0 {
            self.request_interval();
        }
        let len = self.config.spectra.segment_len as i64;
        let cumulative = match (self.first_segment, self.last_segment) {
            (Some(first), Some(last)) => {
                self.send(Work::Snapshot(Request {
                    start: first,
                    end: last + len,
                    kind: SnapshotKind::Cumulative,
                    segments_dropped: self.segments_dropped(),
                    segments_transient: self.transients(),
                    presence: self.presence(),
                }));
                true
            }
            _ => false,
        };
        let mut updates: Vec<Snapshot> = self.ready.drain(..).collect();
        updates.extend(
            (0..self.outstanding).map(|_| self.done.recv().expect("the spectral worker answers")),
        );
        self.outstanding = 0;
        let last = if cumulative {
            Some(self.done.recv().expect("the spectral worker answers"))
        } else {
            None
        };
        self.work = None;
        if let Some(h) = self.worker.take() {
            h.join().expect("the spectral worker ends cleanly");
        }
        // The transforms given back are done with: their memory is the
        // final spectra's.
        while self.spare.try_recv().is_ok() {}
        while self.spare_prepared.try_recv().is_ok() {}
        updates.retain(|s| !s.cumulative());
        (updates, last)
    }
}
