//! Per-stream health: the counters a decoder keeps, and the continuity
//! checks between consecutive good blocks of one board.

use serde::{Deserialize, Serialize};

use super::binary::FrameHeader;

/// Health counters of one board's stream. For ASCII streams `crc_failures`
/// counts lines whose `*HH` checksum is wrong and `header_rejects` lines that
/// do not parse (wrong field count, not a number, too long).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct StreamCounters {
    /// Bytes the decoder has consumed: in good frames, skipped, or status.
    pub bytes: u64,
    /// Good frames (binary) or data lines (ASCII).
    pub frames: u64,
    /// Samples per channel in good frames.
    pub samples: u64,
    pub crc_failures: u64,
    pub header_rejects: u64,
    /// ASCII `#` status lines (not data, not errors).
    pub status_lines: u64,
    /// Bytes passed over while looking for the next frame or line.
    pub bytes_skipped: u64,
    /// Frames missing according to the sequence numbers.
    pub frames_lost: u64,
    /// Frames whose sequence number repeats or goes back.
    pub frames_repeated: u64,
    /// Breaks in the sample index where samples are missing, and how many.
    pub index_gaps: u64,
    pub gap_samples: u64,
    /// Breaks where the sample index goes back (without a restart), and how far.
    pub index_overlaps: u64,
    pub overlap_samples: u64,
    /// Board power-ups or resets seen after the first frame.
    pub restarts: u64,
    /// Frames flagged as having a clipped channel.
    pub clipped_frames: u64,
    /// Frames flagged as following an overflow of the board's own buffer.
    pub overflow_frames: u64,
}

/// How a block continues the one before it in the same stream.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Continuity {
    /// The first good block of the stream.
    pub first: bool,
    /// The board restarted: its sample index starts again.
    pub restart: bool,
    /// Frames missing before this one (by sequence number).
    pub frames_lost: u64,
    /// The sequence number repeats or goes back.
    pub repeated: bool,
    /// Samples missing before this block (by sample index).
    pub gap_samples: u64,
    /// Samples this block repeats of earlier ones (index went back).
    pub overlap_samples: u64,
}

impl Continuity {
    /// True when this block follows the previous one sample for sample.
    pub fn is_contiguous(&self) -> bool {
        !self.first && !self.restart && self.gap_samples == 0 && self.overlap_samples == 0
    }
}

/// What the tracker remembers of the last good block.
#[derive(Debug, Clone, Copy)]
struct Last {
    boot_id: Option<u16>,
    seq: Option<u32>,
    next_index: u64,
}

/// Follows one stream's sequence numbers, sample indices and boot ids.
#[derive(Debug, Default, Clone)]
pub(crate) struct ContinuityTracker {
    last: Option<Last>,
}

impl ContinuityTracker {
    /// Checks a good binary frame against the previous one and counts.
    pub fn frame(&mut self, h: &FrameHeader, counters: &mut StreamCounters) -> Continuity {
        counters.clipped_frames += h.flags.clipped() as u64;
        counters.overflow_frames += h.flags.overflow() as u64;
        let restart = self
            .last
            .is_some_and(|l| h.flags.power_up() || l.boot_id != Some(h.boot_id));
        let c = self.step(
            Some(h.boot_id),
            Some(h.seq),
            h.first_index,
            h.samples_per_channel as u64,
            restart,
            counters,
        );
        counters.frames += 1;
        counters.samples += h.samples_per_channel as u64;
        c
    }

    /// Checks a good ASCII line. ASCII boards have no boot id: an index that
    /// falls back to 0 is taken as a restart.
    pub fn line(&mut self, index: u64, counters: &mut StreamCounters) -> Continuity {
        let restart = index == 0 && self.last.is_some_and(|l| l.next_index > 1);
        let c = self.step(None, None, index, 1, restart, counters);
        counters.frames += 1;
        counters.samples += 1;
        c
    }

    fn step(
        &mut self,
        boot_id: Option<u16>,
        seq: Option<u32>,
        first_index: u64,
        len: u64,
        restart: bool,
        counters: &mut StreamCounters,
    ) -> Continuity {
        let mut c = Continuity::default();
        match self.last {
            None => c.first = true,
            Some(_) if restart => {
                c.restart = true;
                counters.restarts += 1;
            }
            Some(last) => {
                if let (Some(prev), Some(seq)) = (last.seq, seq) {
                    let ahead = seq.wrapping_sub(prev.wrapping_add(1));
                    if ahead == 0 {
                    } else if ahead < 1 << 31 {
                        c.frames_lost = ahead as u64;
                        counters.frames_lost = counters.frames_lost.saturating_add(ahead as u64);
                    } else {
                        c.repeated = true;
                        counters.frames_repeated += 1;
                    }
                }
                if first_index > last.next_index {
                    c.gap_samples = first_index - last.next_index;
                    counters.index_gaps += 1;
                    counters.gap_samples = counters.gap_samples.saturating_add(c.gap_samples);
                } else if first_index < last.next_index {
                    c.overlap_samples = last.next_index - first_index;
                    counters.index_overlaps += 1;
                    counters.overlap_samples =
                        counters.overlap_samples.saturating_add(c.overlap_samples);
                }
            }
        }
        self.last = Some(Last {
            boot_id,
            seq,
            // An index near the end of u64 must not wrap to a small one.
            next_index: first_index.saturating_add(len),
        });
        c
    }
}
