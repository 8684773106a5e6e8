//! One sensor's lane of the alignment: the runs of samples it has sent
//! that the others have not yet covered, the buffers kept for the next
//! runs, and the lane's health figures. Apart from the aligner, which
//! decides where each block goes, because a lane is only what one sensor
//! holds.

use std::collections::VecDeque;

use serde::Serialize;

/// Per-sensor alignment figures, part of the stream health.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct LaneHealth {
    /// Samples that arrived for positions already passed (overlaps, late data).
    pub late_samples: u64,
    /// Samples without a valid time stamp under `align = "time"`.
    pub untimed_samples: u64,
    /// Samples of this board given up because another board stalled (no
    /// longer done: since issue #38 the others go on without a stalled
    /// board, and this stays 0; kept for readers of older records).
    pub stall_dropped_samples: u64,
    /// Times this board stalled: sent nothing for `max_stall_s` while the
    /// others did, and was left out until its data came again.
    pub stalls: u64,
    /// Mean and largest offset of the board's time stamps from the sample
    /// grid, in samples (time alignment only).
    pub mean_time_offset_samples: f64,
    pub max_time_offset_samples: f64,
    /// Times the board's stamps (or index) jumped by more than a frame
    /// with no lost frames to explain it.
    pub time_jumps: u64,
    /// New timelines taken up: after `reanchor_frames` frames agreed on
    /// the jumped times, or (index alignment) after a restart.
    pub reanchors: u64,
    /// Samples of mis-stamped frames, put where their sample count says.
    pub misstamped_samples: u64,
    /// Samples of frames that agreed with no timeline, given up.
    pub unplaced_samples: u64,
    /// Samples with a NaN or infinite value: a gap.
    pub nonfinite_samples: u64,
    #[serde(skip)]
    pub(super) offset_sum: f64,
    #[serde(skip)]
    pub(super) offset_count: u64,
}

/// A stretch of one sensor's samples at consecutive positions, waiting
/// for the other sensors to cover them.
#[derive(Debug)]
pub(super) struct Run {
    pub(super) start: i64,
    /// Sample-major values of this sensor's channels, from `start + consumed`.
    pub(super) data: Vec<f64>,
    pub(super) consumed: usize,
}

impl Run {
    pub(super) fn end(&self, channels: usize) -> i64 {
        self.start + (self.data.len() / channels) as i64
    }
    pub(super) fn first(&self) -> i64 {
        self.start + self.consumed as i64
    }
}

/// One sensor's side of the alignment: its runs waiting, its health, and
/// where its next block should start.
#[derive(Debug)]
pub(super) struct Lane {
    pub(super) channels: usize,
    /// Units per count, per channel.
    pub(super) scale: Vec<f64>,
    pub(super) runs: VecDeque<Run>,
    pub(super) health: LaneHealth,
    /// The position the next block should start at.
    pub(super) expected: Option<i64>,
    /// Frames after a jump, awaiting agreement: (start, samples in counts).
    pub(super) pending: Vec<(i64, Vec<f64>)>,
    /// Index alignment: added to the board's index (moved on a restart).
    pub(super) offset: i64,
    /// Runs' buffers emptied, for the next runs: a run is a block or a
    /// few, and each was allocated and freed again (the main thread's
    /// allocations are a twentieth of its time).
    pub(super) spare: Vec<Vec<f64>>,
    /// Left out after a stall: with nothing buffered, the lane counts as
    /// having no data before this position instead of being waited for
    /// (`i64::MIN`: not left out). Any data placed clears it.
    pub(super) absent_until: i64,
    /// Left out after a stall, until its data come again.
    pub(super) left: bool,
    /// The stream has ended (a recording's end): no data from here on.
    pub(super) ended: bool,
}

/// What a lane has at the aligner's cursor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum AtCursor {
    /// Data, up to (not including) this position.
    Data(i64),
    /// No data, up to this position (`i64::MAX`: for good).
    Absent(i64),
    /// Nothing buffered, and not known to be absent: wait for it.
    Unknown,
}

/// Buffers kept for reuse per lane, and the largest (values) kept: 256 kB
/// a lane at most, whatever runs a catch-up made (a frame of 100 rows of
/// three channels is 300 values).
const SPARE_RUNS: usize = 4;
const SPARE_RUN_VALUES: usize = 1 << 13;

impl Lane {
    /// What the lane holds at `cursor`, its runs before it retired.
    pub(super) fn at(&self, cursor: i64) -> AtCursor {
        match self.runs.front() {
            Some(run) if run.first() <= cursor => AtCursor::Data(run.end(self.channels)),
            Some(run) => AtCursor::Absent(run.first()),
            None if self.ended => AtCursor::Absent(i64::MAX),
            None if self.absent_until > cursor => AtCursor::Absent(self.absent_until),
            None => AtCursor::Unknown,
        }
    }

    /// Drops the oldest run, keeping its buffer for a later one.
    pub(super) fn retire_front(&mut self) {
        if let Some(run) = self.runs.pop_front() {
            if self.spare.len() < SPARE_RUNS && run.data.capacity() <= SPARE_RUN_VALUES {
                self.spare.push(run.data);
            }
        }
    }

    /// An empty buffer for a run of `values` values.
    pub(super) fn buffer(&mut self, values: usize) -> Vec<f64> {
        match self.spare.pop() {
            Some(mut v) => {
                v.clear();
                v.reserve(values);
                v
            }
            None => Vec::with_capacity(values),
        }
    }
}
