//! Welch segmentation: a ring buffer of the newest `segment_len` aligned
//! samples, cut into overlapping segments on a fixed grid that starts at the
//! first aligned sample. A fixed grid means a gap only removes the segments
//! that touch it: the others are the very segments of a gap-free record.
//! And a gap is a sensor's own: a segment is cut wherever two or more
//! sensors have all of it, and says which (`Segment::mask`), so that one
//! sensor's gap removes its segments only.

use crate::pipeline::align::AlignedChunk;

/// One segment: `len` positions of every channel, read in place from the
/// ring buffer (channel-major, each channel's oldest sample at `split`).
pub struct Segment<'a> {
    pub start: i64,
    len: usize,
    split: usize,
    ring: &'a [f64],
    /// Bit s: sensor s has every sample of the segment.
    pub mask: u64,
    /// Per channel, whether its sensor is not in `mask` (its values are
    /// left out: zeros in the transform); empty when every sensor is.
    absent: &'a [bool],
}

impl<'a> Segment<'a> {
    /// The segment at `start` in `ring`, laid out as the segmenter's ring
    /// holds it: channel-major, position p at `p mod len`. The same samples
    /// in the same two slices give the same transform, bit for bit (the
    /// mean is summed over each slice).
    pub fn in_ring(start: i64, len: usize, ring: &'a [f64]) -> Self {
        Segment {
            start,
            len,
            split: start.rem_euclid(len as i64) as usize,
            ring,
            mask: u64::MAX,
            absent: &[],
        }
    }

    /// The same segment without the sensors not in `mask`, whose
    /// channels `absent` marks (see [`absent_channels`]).
    pub fn leaving_out(mut self, mask: u64, absent: &'a [bool]) -> Self {
        self.mask = mask;
        self.absent = absent;
        self
    }

    /// Whether channel `ch`'s sensor is left out of this segment.
    pub fn is_absent(&self, ch: usize) -> bool {
        self.absent.get(ch).copied().unwrap_or(false)
    }

    /// Whether some sensor is left out of this segment.
    pub fn partial(&self) -> bool {
        !self.absent.is_empty()
    }

    /// Positions in the segment (never none).
    pub fn positions(&self) -> usize {
        self.len
    }

    /// Channel `ch` in time order, as two slices (older part first).
    pub fn channel(&self, ch: usize) -> (&[f64], &[f64]) {
        let ring = &self.ring[ch * self.len..(ch + 1) * self.len];
        (&ring[self.split..], &ring[..self.split])
    }
}

pub struct Segmenter {
    len: usize,
    hop: usize,
    channels: usize,
    /// Per sensor, its channels.
    sensors: Vec<usize>,
    /// Grid origin: the first aligned position.
    origin: Option<i64>,
    /// Channel-major: `ring[c * len + (position mod len)]`.
    ring: Vec<f64>,
    /// Per sensor, consecutive positions held, ending at `next - 1`.
    filled: Vec<usize>,
    next: i64,
    /// Segments emitted so far, and per sensor those it is in.
    emitted: u64,
    with: Vec<u64>,
    /// Per sensor, its gaps while others had data (the newest
    /// [`MAX_GAPS`]; the last one still open if `open`), and how many older
    /// ones were let go.
    gaps: Vec<Gaps>,
    /// Per channel, whether its sensor is out of the segment being cut.
    absent: Vec<bool>,
}

/// Into `out`, per channel of sensors with these channel counts, whether
/// its sensor is not in `mask`; nothing when every sensor is.
pub fn absent_channels(sensors: &[usize], mask: u64, out: &mut Vec<bool>) {
    out.clear();
    if (0..sensors.len()).all(|i| mask & (1 << i) != 0) {
        return;
    }
    for (i, &c) in sensors.iter().enumerate() {
        out.extend(std::iter::repeat_n(mask & (1 << i) == 0, c));
    }
}

/// Gaps kept per sensor: a record shows where the newest are.
pub const MAX_GAPS: usize = 32;

/// A stretch of grid positions `[start, end)` in which one sensor had no
/// data while another had.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Gap {
    pub start: i64,
    pub end: i64,
}

/// One sensor's gaps.
#[derive(Debug, Clone, Default)]
pub struct Gaps {
    pub newest: std::collections::VecDeque<Gap>,
    /// The newest gap goes on (the sensor is out now).
    pub open: bool,
    /// Gaps older than the newest [`MAX_GAPS`].
    pub earlier: u64,
}

impl Gaps {
    /// Notes that the sensor had no data at `[start, end)`.
    fn absent(&mut self, start: i64, end: i64) {
        match self.newest.back_mut() {
            Some(g) if self.open => g.end = end,
            _ => {
                if self.newest.len() == MAX_GAPS {
                    self.newest.pop_front();
                    self.earlier += 1;
                }
                self.newest.push_back(Gap { start, end });
                self.open = true;
            }
        }
    }
}

/// Samples from one segment's start to the next's.
pub fn hop(len: usize, overlap: f64) -> usize {
    (len - (overlap * len as f64).round() as usize).max(1)
}

impl Segmenter {
    /// Segments of `len` every `hop(len, overlap)` of sensors with these
    /// channel counts.
    pub fn new(len: usize, overlap: f64, sensors: &[usize]) -> Self {
        let hop = hop(len, overlap);
        let channels = sensors.iter().sum();
        Self {
            len,
            hop,
            channels,
            sensors: sensors.to_vec(),
            origin: None,
            ring: vec![0.0; len * channels],
            filled: vec![0; sensors.len()],
            next: 0,
            emitted: 0,
            with: vec![0; sensors.len()],
            gaps: vec![Gaps::default(); sensors.len()],
            absent: Vec::with_capacity(channels),
        }
    }

    /// Segments emitted with sensor `s` in them.
    pub fn emitted_with(&self, s: usize) -> u64 {
        self.with[s]
    }

    /// Sensor `s`'s gaps so far.
    pub fn gaps(&self, s: usize) -> &Gaps {
        &self.gaps[s]
    }

    /// Grid segments that touch positions `[start, end)`.
    pub fn touching(&self, start: i64, end: i64) -> u64 {
        let Some(o) = self.origin else { return 0 };
        let (len, hop) = (self.len as i64, self.hop as i64);
        let first = (start - len + 1 - o).div_euclid(hop)
            + i64::from((start - len + 1 - o).rem_euclid(hop) != 0);
        let last = (end - 1 - o).div_euclid(hop);
        (last - first.max(0) + 1).max(0) as u64
    }

    pub fn origin(&self) -> Option<i64> {
        self.origin
    }

    pub fn emitted(&self) -> u64 {
        self.emitted
    }

    /// Grid segments that end at or before `end` (exclusive), whether or not
    /// they could be formed: the difference to `emitted` is what gaps cost.
    pub fn expected(&self, end: i64) -> u64 {
        match self.origin {
            Some(o) if end - o >= self.len as i64 => {
                ((end - o - self.len as i64) / self.hop as i64) as u64 + 1
            }
            _ => 0,
        }
    }

    /// Segments dropped because they touched a gap, up to the newest position.
    pub fn dropped(&self) -> u64 {
        self.expected(self.next) - self.emitted
    }

    /// The positions from one segment's start to the next's.
    pub fn hop(&self) -> usize {
        self.hop
    }

    /// Feeds a chunk; calls `on_segment` for every complete grid segment.
    pub fn push(&mut self, chunk: &AlignedChunk, on_segment: impl FnMut(Segment)) {
        self.push_rows(chunk, 0..chunk.len, on_segment);
    }

    /// Feeds rows `rows` of a chunk, as if they were a chunk of their own:
    /// the rows of a chunk fed in pieces, in order, give the segments the
    /// whole chunk gives.
    pub fn push_rows(
        &mut self,
        chunk: &AlignedChunk,
        rows: std::ops::Range<usize>,
        mut on_segment: impl FnMut(Segment),
    ) {
        let first = rows.start;
        let chunk_start = chunk.start + first as i64;
        let origin = *self.origin.get_or_insert(chunk_start);
        if chunk_start != self.next {
            self.filled.iter_mut().for_each(|f| *f = 0);
        }
        let present = chunk.present;
        let sensors = self.sensors.len();
        let need = sensors.min(2);
        for (i, gaps) in self.gaps.iter_mut().enumerate() {
            if present & (1 << i) == 0 {
                gaps.absent(chunk_start, chunk_start + rows.len() as i64);
            } else {
                gaps.open = false;
            }
        }
        let (c, len, hop) = (self.channels, self.len, self.hop as i64);
        // The ring slot and the grid phase move on by one per sample: two
        // divisions per sample were most of this loop's time.
        let mut slot = chunk_start.rem_euclid(len as i64) as usize;
        // (segment start - origin) mod hop, for the segment ending here.
        let mut phase = (chunk_start + 1 - len as i64 - origin).rem_euclid(hop);
        let rows = rows.len();
        let mut s = 0;
        while s < rows {
            // A span of samples up to the ring's end or the next sample
            // that may end a segment, copied a channel at a time.
            let to_phase = ((hop - phase) % hop) as usize;
            let span = (len - slot).min(to_phase + 1).min(rows - s);
            for ch in 0..c {
                let dst = &mut self.ring[ch * len + slot..ch * len + slot + span];
                dst.copy_from_slice(&chunk.channel(ch)[first + s..first + s + span]);
            }
            s += span;
            slot += span;
            if slot == len {
                slot = 0;
            }
            for (i, f) in self.filled.iter_mut().enumerate() {
                *f = if present & (1 << i) != 0 {
                    (*f + span).min(len)
                } else {
                    0
                };
            }
            phase = (phase + span as i64) % hop;
            // The span's last sample ends a grid segment when it was at
            // phase 0 (the phase has moved on by one since).
            let start = chunk_start + s as i64 - len as i64;
            if span == to_phase + 1 && start >= origin {
                let mut mask = 0u64;
                for (i, &f) in self.filled.iter().enumerate() {
                    if f == len {
                        mask |= 1 << i;
                    }
                }
                if (mask.count_ones() as usize) < need {
                    continue;
                }
                absent_channels(&self.sensors, mask, &mut self.absent);
                for (i, w) in self.with.iter_mut().enumerate() {
                    *w += u64::from(mask & (1 << i) != 0);
                }
                // The oldest sample sits at the next slot.
                self.emitted += 1;
                on_segment(Segment {
                    start,
                    len,
                    split: slot,
                    ring: &self.ring,
                    mask,
                    absent: &self.absent,
                });
            }
        }
        self.next = chunk_start + rows as i64;
    }
}
