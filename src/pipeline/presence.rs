//! Segments that some sensors are out of (a gap, a board left out after a
//! stall, a recording that ended early): which sensors each segment holds,
//! the sums of the segments that lack someone, and the densities the
//! estimates combine from them. Apart from the rolling sums, which stay
//! what they were for a huddle with everyone present: every segment goes
//! into them as it always did (an absent sensor's channels are zeros), and
//! the segments that lack someone are summed here besides, by the sensors
//! they hold, so that an estimate can take out the segments its sensors
//! were not all in.

use std::collections::VecDeque;
use std::sync::Arc;

use super::csd::{CsdMatrix, CsdSum};
use super::spectra::Spectrum;

/// A set of the partial masks of a [`Density`], a bit per index of
/// [`Density::partial`].
pub type MaskSet = u64;

/// The averaged matrix of some segments that lack a sensor: all those of
/// one mask (the sensors they hold).
#[derive(Debug, Clone)]
pub struct PartialDensity {
    pub mask: u64,
    pub matrix: Arc<CsdMatrix>,
}

/// What the estimates of a stretch of segments are made of: the average
/// over all of them (the channels of a sensor out of a segment count as
/// zeros there), and the averages of those that lack a sensor, by mask.
/// Without partial masks it is the one matrix a huddle with everyone
/// present always had.
#[derive(Debug, Clone)]
pub struct Density {
    pub all: Arc<CsdMatrix>,
    pub partial: Vec<PartialDensity>,
}

impl Density {
    /// Every segment held every sensor.
    pub fn whole(all: Arc<CsdMatrix>) -> Self {
        Self {
            all,
            partial: Vec::new(),
        }
    }

    /// Segments averaged in all.
    pub fn segments(&self) -> u64 {
        self.all.segments
    }

    /// The partial masks that do not hold every sensor of `sensors` (a
    /// bit per sensor): the segments an estimate from those sensors must
    /// leave out.
    pub fn lacking(&self, sensors: u64) -> MaskSet {
        (self.partial.iter().enumerate())
            .filter(|(_, p)| p.mask & sensors != sensors)
            .fold(0, |set, (i, _)| set | 1 << i)
    }

    /// Segments left once those of the masks in `set` are taken out.
    pub fn segments_without(&self, set: MaskSet) -> u64 {
        let out: u64 = (self.partial.iter().enumerate())
            .filter(|(i, _)| set & (1 << i) != 0)
            .map(|(_, p)| p.matrix.segments)
            .sum();
        self.all.segments.saturating_sub(out)
    }

    /// The average over the segments but those of the masks in `set`.
    pub fn without(&self, set: MaskSet) -> Arc<CsdMatrix> {
        if set == 0 {
            return Arc::clone(&self.all);
        }
        let mut m = (*self.all).clone();
        for (i, p) in self.partial.iter().enumerate() {
            if set & (1 << i) != 0 {
                m.take_away(&p.matrix);
            }
        }
        Arc::new(m)
    }

    /// Bins `from..to` of each matrix, as [`CsdMatrix::slice`].
    pub fn slice(&self, from: usize, to: usize) -> Density {
        Density {
            all: Arc::new(self.all.slice(from, to)),
            partial: (self.partial.iter())
                .map(|p| PartialDensity {
                    mask: p.mask,
                    matrix: Arc::new(p.matrix.slice(from, to)),
                })
                .collect(),
        }
    }
}

/// The partial masks a pipeline sums apart at most, so that their
/// whole-record sums (every kept bin) stay within [`PARTIAL_BYTES`].
pub fn max_partial_masks(total_bytes: usize) -> usize {
    (PARTIAL_BYTES / total_bytes.max(1)).clamp(1, MAX_PARTIAL_MASKS)
}

/// The bound of [`max_partial_masks`]: 64 MB of whole-record sums, and
/// 16 masks (four sensors out one at a time and in pairs are 10).
const PARTIAL_BYTES: usize = 64 << 20;
const MAX_PARTIAL_MASKS: usize = 16;

/// The mask a segment holding the sensors of `mask` is summed under, given
/// the partial masks seen so far (`seen`, at most `most` of them, which it
/// may join): its own, or once `most` are taken the largest seen that it
/// holds (the segment then leaves out the sensors the two differ in), or
/// None when it holds none of them (the segment is then dropped, counted).
pub fn admit(seen: &mut Vec<u64>, full: u64, mask: u64, most: usize) -> Option<u64> {
    if mask == full || seen.contains(&mask) {
        return Some(mask);
    }
    if seen.len() < most {
        seen.push(mask);
        return Some(mask);
    }
    seen.iter()
        .copied()
        .filter(|&m| m & mask == m && m.count_ones() >= 2)
        .max_by_key(|m| m.count_ones())
}

/// Sums of one partial mask: the history interval's (at the window's
/// bins) and the whole record's (at every kept bin).
struct MaskSums {
    mask: u64,
    interval: CsdSum,
    total: CsdSum,
}

/// What the spectral worker keeps of the segments that lack a sensor,
/// beside the rolling sums (which hold every segment): a copy of each one
/// in the window, at the window's bins, for the window's sums by mask at
/// each update; and the interval's and whole record's sums by mask.
pub(super) struct PartialSums {
    full: u64,
    window_bins: usize,
    channels: usize,
    /// The window's segments, oldest first: their mask, and a copy of
    /// those that lack a sensor.
    held: VecDeque<(u64, Option<Spectrum>)>,
    sums: Vec<MaskSums>,
    /// The segment [`Self::add`] took, for [`Self::note`].
    added: Option<(u64, Spectrum)>,
}

impl PartialSums {
    pub(super) fn new(full: u64, window_bins: usize, channels: usize) -> Self {
        Self {
            full,
            window_bins,
            channels,
            held: VecDeque::new(),
            sums: Vec::new(),
            added: None,
        }
    }

    /// Adds a segment that lacks a sensor (before the rolling sums take
    /// its transform), to be noted by [`Self::note`].
    pub(super) fn add(&mut self, mask: u64, spectrum: &Spectrum) {
        let kept = spectrum.re.len() / self.channels;
        let sums = match self.sums.iter().position(|s| s.mask == mask) {
            Some(i) => &mut self.sums[i],
            None => {
                self.sums.push(MaskSums {
                    mask,
                    interval: CsdSum::new(self.window_bins, self.channels),
                    total: CsdSum::new(kept, self.channels),
                });
                self.sums.last_mut().unwrap()
            }
        };
        sums.total.add(spectrum);
        let mut copy = Spectrum::default();
        spectrum.narrow_into(self.channels, self.window_bins, &mut copy);
        sums.interval.add(&copy);
        self.added = Some((mask, copy));
    }

    /// Notes the segment just given the rolling sums (`partial`: the one
    /// [`Self::add`] took), which now hold their window's newest
    /// `window_count` segments (fewer than before when a window on disk
    /// started again).
    pub(super) fn note(&mut self, partial: bool, window_count: u64) {
        let held = match (partial, self.added.take()) {
            (true, Some((mask, copy))) => (mask, Some(copy)),
            _ => (self.full, None),
        };
        self.held.push_back(held);
        while self.held.len() as u64 > window_count {
            self.held.pop_front();
        }
    }

    /// Whether a segment of the window lacks a sensor.
    pub(super) fn window_is_partial(&self) -> bool {
        self.held.iter().any(|(_, c)| c.is_some())
    }

    /// The window's sums by partial mask, in the order first seen.
    pub(super) fn window(&self) -> Vec<(u64, CsdSum)> {
        let mut out: Vec<(u64, CsdSum)> = Vec::new();
        for s in &self.sums {
            let mut sum = CsdSum::new(self.window_bins, self.channels);
            for (mask, copy) in &self.held {
                if let (true, Some(copy)) = (*mask == s.mask, copy) {
                    sum.add(copy);
                }
            }
            if sum.count() > 0 {
                out.push((s.mask, sum));
            }
        }
        out
    }

    /// Ends the history interval: its sums by partial mask.
    pub(super) fn take_interval(&mut self) -> Vec<(u64, CsdSum)> {
        let bins = self.window_bins;
        (self.sums.iter_mut())
            .filter(|s| s.interval.count() > 0)
            .map(|s| {
                let fresh = CsdSum::new(bins, s.interval.channels);
                (s.mask, std::mem::replace(&mut s.interval, fresh))
            })
            .collect()
    }

    /// The whole record's sums by partial mask.
    pub(super) fn totals(&self) -> Vec<(u64, &CsdSum)> {
        self.sums.iter().map(|s| (s.mask, &s.total)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A segment of a mask not seen joins the seen ones while there is
    /// room; then the largest seen that it holds, or none.
    #[test]
    fn masks_past_the_bound_join_the_largest_they_hold() {
        let full = 0b1111;
        let mut seen = Vec::new();
        assert_eq!(admit(&mut seen, full, full, 2), Some(full));
        assert_eq!(admit(&mut seen, full, 0b0111, 2), Some(0b0111));
        assert_eq!(admit(&mut seen, full, 0b0011, 2), Some(0b0011));
        assert_eq!(seen, [0b0111, 0b0011]);
        // Full: 0b1011 holds 0b0011 but not 0b0111.
        assert_eq!(admit(&mut seen, full, 0b1011, 2), Some(0b0011));
        assert_eq!(admit(&mut seen, full, 0b1100, 2), None);
        assert_eq!(admit(&mut seen, full, 0b0111, 2), Some(0b0111));
    }
}
