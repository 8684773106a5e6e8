//! One sensor's channels, put side by side on the sample grid from their
//! records' times: what miniSEED files and SeedLink links share. Each
//! channel's samples are placed at `round(time × rate)`; a gap in any
//! channel is a gap of the sensor (never filled), samples a channel
//! already has are an overlap, dropped and counted.

use std::collections::VecDeque;

use crate::format::mseed::Samples;
use crate::format::wire::{Block, Continuity, Record, Series, StreamCounters};

/// One channel: contiguous stretches not yet emitted.
#[derive(Default)]
struct Lane {
    /// Grid position right after the last sample taken.
    expected: Option<i64>,
    /// Contiguous stretches: (first position, values).
    runs: VecDeque<(i64, Vec<f64>)>,
}

impl Lane {
    fn buffered(&self) -> usize {
        self.runs.iter().map(|(_, v)| v.len()).sum()
    }

    /// Drops what lies before grid position `start`.
    fn drop_before(&mut self, start: i64) -> u64 {
        let mut dropped = 0;
        while let Some((s, v)) = self.runs.front_mut() {
            let end = *s + v.len() as i64;
            if end <= start {
                dropped += v.len() as u64;
                self.runs.pop_front();
            } else {
                if *s < start {
                    dropped += (start - *s) as u64;
                    v.drain(..(start - *s) as usize);
                    *s = start;
                }
                break;
            }
        }
        dropped
    }
}

/// The channels of one sensor at one rate.
pub struct ChannelMerger {
    lanes: Vec<Lane>,
    rate: f64,
    rate_mhz: i128,
    /// Samples, records (as frames), gaps and overlaps so far.
    pub counters: StreamCounters,
    first: bool,
}

impl ChannelMerger {
    pub fn new(channels: usize, rate: f64) -> Self {
        Self {
            lanes: (0..channels).map(|_| Lane::default()).collect(),
            rate,
            rate_mhz: (rate * 1000.0).round() as i128,
            counters: StreamCounters::default(),
            first: true,
        }
    }

    /// The grid position of time `t_ns` (nearest sample).
    pub fn position(&self, t_ns: i64) -> i64 {
        let scaled = t_ns as i128 * self.rate_mhz;
        (scaled + 500_000_000_000).div_euclid(1_000_000_000_000) as i64
    }

    fn time_of(&self, pos: i64) -> i64 {
        (pos as i128 * 1_000_000_000_000 / self.rate_mhz) as i64
    }

    /// Samples of channel `lane` waiting to be emitted.
    pub fn buffered(&self, lane: usize) -> usize {
        self.lanes[lane].buffered()
    }

    /// The grid position after channel `lane`'s last sample, if any came.
    pub fn expected(&self, lane: usize) -> Option<i64> {
        self.lanes[lane].expected
    }

    /// Channel `lane` continues after `end_ns` (a link resumed): earlier
    /// samples are overlaps, later ones after a gap.
    pub fn resume(&mut self, lane: usize, end_ns: i64) {
        self.lanes[lane].expected = Some(self.position(end_ns));
    }

    /// Takes one record of channel `lane` starting at `start_ns`.
    pub fn push(&mut self, lane: usize, start_ns: i64, samples: &Samples) {
        self.counters.frames += 1;
        let pos = self.position(start_ns);
        let lane = &mut self.lanes[lane];
        let n = samples.len();
        let mut skip = 0;
        if let Some(exp) = lane.expected {
            if pos > exp {
                self.counters.index_gaps += 1;
                self.counters.gap_samples += (pos - exp) as u64;
            } else if pos < exp {
                skip = ((exp - pos) as usize).min(n);
                self.counters.index_overlaps += 1;
                self.counters.overlap_samples += skip as u64;
            }
        }
        if skip == n {
            return;
        }
        let start = pos + skip as i64;
        let end = pos + n as i64;
        lane.expected = Some(lane.expected.map_or(end, |x| x.max(end)));
        let run = match lane.runs.back_mut() {
            Some((s, v)) if *s + v.len() as i64 == start => v,
            _ => {
                lane.runs.push_back((start, Vec::with_capacity(n - skip)));
                &mut lane.runs.back_mut().expect("just pushed").1
            }
        };
        match samples {
            Samples::Int(v) => run.extend(v[skip..].iter().map(|&x| x as f64)),
            Samples::Float(v) => run.extend_from_slice(&v[skip..]),
        }
    }

    /// Bounds what waits for a silent channel: a channel holding more than
    /// `max` samples drops its oldest (counted as `gap_samples`; the
    /// sensor has nothing to put beside them). Returns how many.
    pub fn bound(&mut self, max: usize) -> u64 {
        let mut dropped = 0;
        for lane in &mut self.lanes {
            let held = lane.buffered();
            if held > max {
                let from = lane.runs[0].0;
                let mut cut = from;
                let mut excess = held - max;
                for (s, v) in &lane.runs {
                    if v.len() <= excess {
                        excess -= v.len();
                        cut = *s + v.len() as i64;
                    } else {
                        cut = *s + excess as i64;
                        break;
                    }
                }
                let n = lane.drop_before(cut);
                self.counters.gap_samples += n;
                self.counters.index_gaps += 1;
                dropped += n;
            }
        }
        dropped
    }

    /// The next stretch that every channel has, as one block.
    pub fn next_block(&mut self) -> Option<Block> {
        loop {
            if self.lanes.iter().any(|l| l.runs.is_empty()) {
                return None;
            }
            let start = self
                .lanes
                .iter()
                .map(|l| l.runs[0].0)
                .max()
                .expect("a channel");
            // Drop what lies before `start`; a channel left without the
            // start must wait for more.
            let mut wait = false;
            for lane in &mut self.lanes {
                lane.drop_before(start);
                wait |= lane.runs.is_empty() || lane.runs[0].0 > start;
            }
            if wait {
                continue;
            }
            let end = self
                .lanes
                .iter()
                .map(|l| l.runs[0].0 + l.runs[0].1.len() as i64)
                .min()
                .expect("a channel");
            let len = (end - start) as usize;
            let c = self.lanes.len();
            let mut samples = vec![0.0; len * c];
            for (ch, lane) in self.lanes.iter_mut().enumerate() {
                let (s, v) = lane.runs.front_mut().expect("checked above");
                for (i, x) in v.drain(..len).enumerate() {
                    samples[i * c + ch] = x;
                }
                *s += len as i64;
                if v.is_empty() {
                    lane.runs.pop_front();
                }
            }
            self.counters.samples += len as u64;
            let first = std::mem::replace(&mut self.first, false);
            return Some(Block {
                record: Record::Series(Series {
                    time_ns: self.time_of(start),
                    sample_rate_hz: self.rate,
                    channels: c,
                    first_index: start.max(0) as u64,
                    samples,
                }),
                continuity: Continuity {
                    first,
                    ..Default::default()
                },
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ints(from: i32, n: usize) -> Samples {
        Samples::Int((from..from + n as i32).collect())
    }

    #[test]
    fn channels_meet_on_the_grid_and_overlaps_are_dropped() {
        let mut m = ChannelMerger::new(2, 10.0);
        m.push(0, 0, &ints(0, 10));
        assert!(m.next_block().is_none(), "channel 1 has nothing yet");
        // Channel 1 starts 0.3 s later and overlaps itself by 2 samples.
        m.push(1, 300_000_000, &ints(103, 5));
        m.push(1, 600_000_000, &ints(106, 4));
        let b = m.next_block().expect("both have 3..10");
        let Record::Series(s) = &b.record else {
            panic!()
        };
        assert_eq!(s.first_index, 3);
        assert_eq!(s.samples.len(), 14);
        assert_eq!(&s.samples[..4], &[3.0, 103.0, 4.0, 104.0]);
        assert_eq!(s.samples[13], 109.0);
        assert_eq!(m.counters.overlap_samples, 2);
        assert_eq!(m.counters.samples, 7);
    }

    #[test]
    fn a_silent_channel_costs_the_others_only_their_oldest_samples() {
        let mut m = ChannelMerger::new(2, 10.0);
        for r in 0..10 {
            m.push(0, r * 1_000_000_000, &ints(r as i32 * 10, 10));
        }
        m.bound(25);
        assert_eq!(m.buffered(0), 25);
        assert_eq!(m.counters.gap_samples, 75);
        m.push(1, 8_000_000_000, &ints(0, 20));
        let b = m.next_block().expect("the last 2 s");
        assert_eq!(b.first_index(), 80);
    }
}
