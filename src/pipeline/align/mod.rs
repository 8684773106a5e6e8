//! Alignment: puts the sensors' streams side by side on one sample grid, by
//! board time stamps or by sample index. Data are pushed per sensor as they
//! come; aligned chunks come out for positions every sensor has either
//! covered or is known to have no data for (a gap in its stream, a stream
//! that ended, or a board left out after a stall), each chunk saying which
//! sensors it holds: a gap costs only the sensor that has it, and is never
//! zero-filled (an absent sensor's channels are zeros the segmenter leaves
//! out).

use std::collections::VecDeque;

use crate::config::{Align, Config};
use crate::format::wire::Block;

mod lane;

pub use lane::LaneHealth;
use lane::{AtCursor, Lane, Run};

/// A stretch of consecutive grid positions with every channel of every
/// sensor, in units, channel-major (channel `c`'s `len` values at
/// `data[c * len..]`): the layout the segmenter's ring and the transforms
/// read, so that a chunk is copied on as whole slices. The channels of a
/// sensor not in `present` are zeros.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct AlignedChunk {
    pub start: i64,
    pub len: usize,
    pub data: Vec<f64>,
    /// Bit s: sensor s has data at every position of the chunk.
    pub present: u64,
}

/// The most sensors one pipeline takes: which are present is a bit each
/// of a `u64` (see [`AlignedChunk::present`]).
pub const MAX_SENSORS: usize = 64;

/// Every sensor of `n` present.
pub fn all_present(n: usize) -> u64 {
    if n >= 64 { u64::MAX } else { (1u64 << n) - 1 }
}

impl AlignedChunk {
    /// Channel `ch`'s values, oldest first.
    pub fn channel(&self, ch: usize) -> &[f64] {
        &self.data[ch * self.len..(ch + 1) * self.len]
    }
}

/// Why a block cannot be used at all: a config/data mismatch to report.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Mismatch {
    #[error("a frame has {found} channels, the config gives {expected}")]
    Channels { expected: usize, found: usize },
    #[error("a frame says {found} Hz, the config's sample_rate_hz is {expected} Hz")]
    SampleRate { expected: f64, found: f64 },
}

/// The highest grid position taken: far beyond any real index or time
/// (2^62 samples is 146 years at 1 MHz), and far from overflow.
const MAX_POSITION: i64 = 1 << 62;

/// Whether the stream itself explains a discontinuity: frames lost by
/// sequence number, the board's own overflow, the stream's first block,
/// or a timed source's record times (miniSEED), which are the reference.
fn explained(block: &Block) -> bool {
    let c = &block.continuity;
    c.first
        || c.frames_lost > 0
        || block
            .header()
            .is_some_and(|h| h.flags.0 & crate::format::wire::binary::Flags::OVERFLOW != 0)
        || matches!(block.record, crate::format::wire::Record::Series(_))
}

/// Whether every value is finite. x * 0 is NaN exactly for NaN and
/// infinities, so one sum of them tells (in eight running sums: a single
/// one waits on each addition).
fn all_finite(x: &[f64]) -> bool {
    super::fastsum::sum_fast_of(x, |v| v * 0.0) == 0.0
}

/// The merger of all sensors' streams.
#[derive(Debug)]
pub struct Aligner {
    mode: Align,
    rate_mhz: i128,
    sample_rate_hz: f64,
    lanes: Vec<Lane>,
    /// Next position to emit, once every lane has had data.
    cursor: Option<i64>,
    channels: usize,
    reanchor_frames: usize,
}

impl Aligner {
    pub fn new(config: &Config) -> Self {
        let lanes: Vec<Lane> = config
            .sensor
            .iter()
            .map(|s| Lane {
                channels: s.channels.len(),
                scale: s.counts_per_unit.iter().map(|c| 1.0 / c).collect(),
                runs: VecDeque::new(),
                health: LaneHealth::default(),
                expected: None,
                pending: Vec::new(),
                offset: 0,
                spare: Vec::new(),
                absent_until: i64::MIN,
                left: false,
                ended: false,
            })
            .collect();
        Self {
            reanchor_frames: config.reanchor_frames.max(1),
            mode: config.align,
            rate_mhz: (config.sample_rate_hz * 1000.0).round() as i128,
            sample_rate_hz: config.sample_rate_hz,
            channels: lanes.iter().map(|l| l.channels).sum(),
            lanes,
            cursor: None,
        }
    }

    /// Channels of all sensors together.
    pub fn channels(&self) -> usize {
        self.channels
    }

    pub fn health(&self, sensor: usize) -> LaneHealth {
        self.lanes[sensor].health
    }

    /// Grid position of a board time: samples since 1970 at the config's rate.
    pub fn time_to_position(&self, time_ns: i64) -> (i64, f64) {
        let scaled = time_ns as i128 * self.rate_mhz; // samples x 1e12
        let pos = (scaled + 500_000_000_000).div_euclid(1_000_000_000_000);
        let frac = (scaled - pos * 1_000_000_000_000) as f64 / 1e12;
        (pos as i64, frac)
    }

    /// The board time of a grid position (time alignment).
    pub fn position_to_time_ns(&self, pos: i64) -> i64 {
        (pos as i128 * 1_000_000_000_000 / self.rate_mhz) as i64
    }

    /// The end of what `sensor` has delivered (its newest position + 1), or
    /// None before its first block: replay reads the sensor furthest behind.
    pub fn buffered_end(&self, sensor: usize) -> Option<i64> {
        let lane = &self.lanes[sensor];
        lane.runs
            .back()
            .map(|r| r.end(lane.channels))
            .or(self.cursor)
    }

    /// Adds a decoded block of `sensor`.
    pub fn push(&mut self, sensor: usize, block: &Block) -> Result<(), Mismatch> {
        let timed = match (self.mode, block.time_ns()) {
            (Align::Time, Some(t)) => Some(self.time_to_position(t)),
            _ => None,
        };
        let lane = &mut self.lanes[sensor];
        if block.channels() != lane.channels {
            return Err(Mismatch::Channels {
                expected: lane.channels,
                found: block.channels(),
            });
        }
        if let Some(rate) = block.sample_rate_hz() {
            if (rate * 1000.0).round() as i128 != self.rate_mhz {
                return Err(Mismatch::SampleRate {
                    expected: self.sample_rate_hz,
                    found: rate,
                });
            }
        }
        let len = block.len();
        let start = match self.mode {
            Align::Index => {
                let index = block.first_index().min(MAX_POSITION as u64) as i64;
                let lane = &mut self.lanes[sensor];
                // Boards on one clock: a restart, or an index that jumps
                // with no frames lost, continues where the board left off.
                if let Some(e) = lane.expected {
                    let jumped = index.saturating_add(lane.offset).saturating_sub(e).abs()
                        > (len as i64).max(2);
                    if block.continuity.restart || (jumped && !explained(block)) {
                        lane.offset = e - index;
                        lane.health.reanchors += 1;
                        if !block.continuity.restart {
                            lane.health.time_jumps += 1;
                        }
                    }
                }
                index.saturating_add(lane.offset).clamp(0, MAX_POSITION)
            }
            Align::Time => match timed {
                Some((pos, frac)) => {
                    let h = &mut self.lanes[sensor].health;
                    h.offset_sum += frac;
                    h.offset_count += 1;
                    h.mean_time_offset_samples = h.offset_sum / h.offset_count as f64;
                    if frac.abs() > h.max_time_offset_samples.abs() {
                        h.max_time_offset_samples = frac;
                    }
                    pos.clamp(-MAX_POSITION, MAX_POSITION)
                }
                None => {
                    self.lanes[sensor].health.untimed_samples += len as u64;
                    return Ok(());
                }
            },
        };
        if self.mode == Align::Time {
            return self.place_timed(sensor, block, start);
        }
        self.place(sensor, start, block.samples());
        Ok(())
    }

    /// Time alignment: a block whose stamps jump by more than a frame, with
    /// nothing in the stream to explain it, waits until `reanchor_frames`
    /// blocks agree on the new times; if the old times come back first, the
    /// odd blocks go where their sample count puts them.
    fn place_timed(&mut self, sensor: usize, block: &Block, start: i64) -> Result<(), Mismatch> {
        let len = block.len() as i64;
        let lane = &mut self.lanes[sensor];
        let near = |a: i64, b: i64| (a - b).abs() <= len.max(2);
        let Some(expected) = lane.expected else {
            self.place(sensor, start, block.samples());
            return Ok(());
        };
        let held: i64 = lane
            .pending
            .iter()
            .map(|(_, v)| (v.len() / lane.channels) as i64)
            .sum();
        if !lane.pending.is_empty() {
            let (p_start, _) = lane.pending[0];
            if near(start, expected + held) {
                // The old times go on: the odd blocks were mis-stamped.
                lane.health.misstamped_samples += held as u64;
                let pending = std::mem::take(&mut lane.pending);
                let mut at = expected;
                for (_, v) in pending {
                    let n = (v.len() / self.lanes[sensor].channels) as i64;
                    self.place(sensor, at, &v);
                    at += n;
                }
                self.place(sensor, start, block.samples());
                return Ok(());
            }
            if near(start, p_start + held) {
                lane.pending.push((start, block.samples().to_vec()));
                if lane.pending.len() >= self.reanchor_frames {
                    lane.health.reanchors += 1;
                    for (at, v) in std::mem::take(&mut lane.pending) {
                        self.place(sensor, at, &v);
                    }
                }
                return Ok(());
            }
            // Neither: what waited is given up; this block starts over.
            lane.health.unplaced_samples += held as u64;
            lane.pending.clear();
        }
        if near(start, expected) || explained(block) {
            self.place(sensor, start, block.samples());
        } else {
            lane.health.time_jumps += 1;
            lane.pending.push((start, block.samples().to_vec()));
            if self.reanchor_frames == 1 {
                lane.health.reanchors += 1;
                let (at, v) = lane.pending.pop().unwrap();
                self.place(sensor, at, &v);
            }
        }
        Ok(())
    }

    /// Puts `samples` (counts, sample-major) of `sensor` at `start`: late
    /// positions are dropped, non-finite rows are a gap, the rest is
    /// scaled to units and joins or starts a run.
    fn place(&mut self, sensor: usize, mut start: i64, mut samples: &[f64]) {
        let lane = &mut self.lanes[sensor];
        let c = lane.channels;
        let len = samples.len() / c;
        lane.expected = Some(start + len as i64);
        // Positions already emitted or already held are late: dropped.
        let held = lane
            .runs
            .back()
            .map(|r| r.end(c))
            .into_iter()
            .chain(self.cursor)
            .max();
        if let Some(held) = held {
            if start < held {
                let late = (held - start).min(len as i64) as usize;
                lane.health.late_samples += late as u64;
                samples = &samples[late * c..];
                start += late as i64;
            }
        }
        let rows = samples.len() / c;
        if rows > 0 {
            // Data again: no longer left out (what the others sent
            // meanwhile went on without it; what of this was older is late).
            lane.absent_until = i64::MIN;
            lane.left = false;
        }
        let all_finite = all_finite(samples);
        let mut first = 0;
        while first < rows {
            // Rows up to the next one with a NaN or infinite value join a run.
            let i = if all_finite {
                rows
            } else {
                samples[first * c..rows * c]
                    .iter()
                    .position(|v| !v.is_finite())
                    .map_or(rows, |at| first + at / c)
            };
            if i == first {
                lane.health.nonfinite_samples += 1;
                first += 1;
                continue;
            }
            let run_start = start + first as i64;
            let run = match lane.runs.back_mut() {
                Some(run) if run.end(c) == run_start => run,
                _ => {
                    let data = lane.buffer((i - first) * c);
                    lane.runs.push_back(Run {
                        start: run_start,
                        data,
                        consumed: 0,
                    });
                    lane.runs.back_mut().unwrap()
                }
            };
            let part = &samples[first * c..i * c];
            match lane.scale.split_first() {
                // One scale for every channel (the usual case): one pass.
                Some((&k, rest)) if rest.iter().all(|&x| x == k) => {
                    run.data.extend(part.iter().map(|v| v * k));
                }
                _ => {
                    let from = run.data.len();
                    run.data.extend_from_slice(part);
                    for row in run.data[from..].chunks_exact_mut(c) {
                        for (v, s) in row.iter_mut().zip(&lane.scale) {
                            *v *= s;
                        }
                    }
                }
            }
            first = i;
        }
    }

    /// Bounds what a stalled board costs: when a sensor has nothing
    /// buffered and another holds data more than `max_samples` past it,
    /// the stalled sensor is left out up to `max_samples` before the
    /// newest data, so that the others go on without it (their data are
    /// kept, never given up) and at most `max_samples` stay buffered.
    /// Called again, it moves that mark on; the sensor's own data, when
    /// they come, rejoin from where they are. `max_samples` says, per
    /// sensor, how far behind it may be. Returns how far (positions) the
    /// furthest mark moved.
    pub fn release_stall(&mut self, max_samples: impl Fn(usize) -> i64) -> i64 {
        let Some(newest) = self
            .lanes
            .iter()
            .filter_map(|l| l.runs.back().map(|r| r.end(l.channels)))
            .max()
        else {
            return 0;
        };
        let cursor = self.cursor.unwrap_or(i64::MIN);
        let mut moved = 0;
        for (i, lane) in self.lanes.iter_mut().enumerate() {
            if !lane.runs.is_empty() || lane.ended {
                continue;
            }
            let floor = newest - max_samples(i).max(1);
            let from = lane.absent_until.max(cursor);
            if floor <= from {
                continue;
            }
            if !lane.left {
                lane.health.stalls += 1;
            }
            lane.left = true;
            lane.absent_until = floor;
            moved = moved.max(if from == i64::MIN { 0 } else { floor - from });
        }
        moved
    }

    /// The stream of `sensor` has ended: the others go on without it.
    pub fn end(&mut self, sensor: usize) {
        self.lanes[sensor].ended = true;
    }

    /// Whether the stream of `sensor` has ended.
    pub fn ended(&self, sensor: usize) -> bool {
        self.lanes[sensor].ended
    }

    /// Whether `sensor` has nothing buffered and counts as absent: left
    /// out after a stall, or ended.
    pub fn left_out(&self, sensor: usize) -> bool {
        let lane = &self.lanes[sensor];
        lane.runs.is_empty() && (lane.ended || lane.left)
    }

    /// The next aligned chunk, if every sensor either has data for it or
    /// is known to have none, into `chunk` (its memory reused: a chunk is
    /// a frame's worth, thousands of times an hour). The chunk starts at
    /// the first position any sensor has (the grid's origin is the first
    /// data of all) and ends where some sensor's data begin or end. False,
    /// and `chunk` untouched, if there is none yet.
    pub fn pop_into(&mut self, chunk: &mut AlignedChunk) -> bool {
        loop {
            let cursor = match self.cursor {
                Some(c) => c,
                None => {
                    // The first position: every sensor has data or is out.
                    if self
                        .lanes
                        .iter()
                        .any(|l| l.at(i64::MIN) == AtCursor::Unknown)
                    {
                        return false;
                    }
                    let Some(c) = self
                        .lanes
                        .iter()
                        .filter_map(|l| l.runs.front().map(Run::first))
                        .min()
                    else {
                        return false;
                    };
                    self.cursor = Some(c);
                    c
                }
            };
            // Drop what lies before the cursor.
            for lane in &mut self.lanes {
                while let Some(run) = lane.runs.front_mut() {
                    if run.end(lane.channels) <= cursor {
                        lane.retire_front();
                    } else {
                        if run.first() < cursor {
                            run.consumed = (cursor - run.start) as usize;
                        }
                        break;
                    }
                }
            }
            let (mut present, mut end, mut next_data) = (0u64, i64::MAX, i64::MAX);
            for (i, lane) in self.lanes.iter().enumerate() {
                match lane.at(cursor) {
                    AtCursor::Unknown => return false,
                    AtCursor::Data(e) => {
                        present |= 1 << i;
                        end = end.min(e);
                    }
                    AtCursor::Absent(until) => {
                        end = end.min(until);
                        if !lane.runs.is_empty() {
                            next_data = next_data.min(until);
                        }
                    }
                }
            }
            if present == 0 {
                // Nobody has data here: on to where somebody's begin (a
                // gap of all), or wait.
                if next_data == i64::MAX {
                    return false;
                }
                self.cursor = Some(next_data);
                continue;
            }
            let len = (end - cursor) as usize;
            chunk.data.clear();
            chunk.data.reserve(len * self.channels);
            for (i, lane) in self.lanes.iter_mut().enumerate() {
                let c = lane.channels;
                if present & (1 << i) == 0 {
                    chunk.data.resize(chunk.data.len() + len * c, 0.0);
                    continue;
                }
                let run = &mut lane.runs[0];
                let src = &run.data[run.consumed * c..(run.consumed + len) * c];
                gather_channels(src, c, &mut chunk.data);
                run.consumed += len;
                if run.consumed * c == run.data.len() {
                    lane.retire_front();
                } else if run.consumed > 4096 && run.consumed * c * 2 > run.data.len() {
                    // A long contiguous run: free what has been emitted.
                    run.data.drain(..run.consumed * c);
                    run.start += run.consumed as i64;
                    run.consumed = 0;
                }
            }
            self.cursor = Some(end);
            chunk.start = cursor;
            chunk.len = len;
            chunk.present = present;
            return true;
        }
    }
}

/// Appends each channel of `rows` (`c` values a row) in turn to `out`. A
/// triaxial sensor's rows go in one pass that writes the three channels
/// side by side (a pass per channel, through `extend`, stored the
/// vector's length at every value: a tenth of the main thread); other
/// counts channel by channel.
fn gather_channels(rows: &[f64], c: usize, out: &mut Vec<f64>) {
    if c != 3 {
        for ch in 0..c {
            out.extend(rows.chunks_exact(c).map(|row| row[ch]));
        }
        return;
    }
    let len = rows.len() / 3;
    let from = out.len();
    out.resize(from + 3 * len, 0.0);
    let (x, rest) = out[from..].split_at_mut(len);
    let (y, z) = rest.split_at_mut(len);
    for (((row, x), y), z) in rows.chunks_exact(3).zip(x).zip(y).zip(z) {
        *x = row[0];
        *y = row[1];
        *z = row[2];
    }
}

#[cfg(test)]
mod tests {
    use super::gather_channels;

    /// Every channel count gives each channel's values in turn, appended
    /// after what the chunk held.
    #[test]
    fn channels_are_gathered_in_turn() {
        for c in 1..=5 {
            let rows: Vec<f64> = (0..7 * c).map(|v| v as f64).collect();
            let mut out = vec![-1.0];
            gather_channels(&rows, c, &mut out);
            let mut want = vec![-1.0];
            for ch in 0..c {
                want.extend((0..7).map(|r| (r * c + ch) as f64));
            }
            assert_eq!(out, want, "{c} channels");
        }
    }
}
