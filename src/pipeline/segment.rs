//! Welch segmentation: a ring buffer of the newest `segment_len` aligned
//! samples, cut into overlapping segments on a fixed grid that starts at the
//! first aligned sample. A fixed grid means a gap only removes the segments
//! that touch it: the others are the very segments of a gap-free record.

use crate::pipeline::align::AlignedChunk;

/// One segment: `len` positions of every channel, read in place from the
/// ring buffer (channel-major, each channel's oldest sample at `split`).
pub struct Segment<'a> {
    pub start: i64,
    len: usize,
    split: usize,
    ring: &'a [f64],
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
        }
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
    /// Grid origin: the first aligned position.
    origin: Option<i64>,
    /// Channel-major: `ring[c * len + (position mod len)]`.
    ring: Vec<f64>,
    /// Consecutive positions held, ending at `next - 1`.
    filled: usize,
    next: i64,
    /// Segments emitted so far.
    emitted: u64,
}

/// Samples from one segment's start to the next's.
pub fn hop(len: usize, overlap: f64) -> usize {
    (len - (overlap * len as f64).round() as usize).max(1)
}

impl Segmenter {
    pub fn new(len: usize, overlap: f64, channels: usize) -> Self {
        let hop = hop(len, overlap);
        Self {
            len,
            hop,
            channels,
            origin: None,
            ring: vec![0.0; len * channels],
            filled: 0,
            next: 0,
            emitted: 0,
        }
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
            self.filled = 0;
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
            self.filled = (self.filled + span).min(len);
            phase = (phase + span as i64) % hop;
            // The span's last sample ends a grid segment when it was at
            // phase 0 (the phase has moved on by one since).
            let start = chunk_start + s as i64 - len as i64;
            if span == to_phase + 1 && self.filled == len && start >= origin {
                // The oldest sample sits at the next slot.
                self.emitted += 1;
                on_segment(Segment {
                    start,
                    len,
                    split: slot,
                    ring: &self.ring,
                });
            }
        }
        self.next = chunk_start + rows as i64;
    }
}
