//! Which segments transients hit (an earthquake, footsteps near the pier, a
//! door): with `spectra.reject_transients`, they are left out of every
//! estimate, and counted.
//!
//! The rule: a segment is a transient when, for some channel, its energy
//! (the sum of |X_k|^2 over every bin but DC, after the window) exceeds
//! the median energy of that channel over the last [`RECENT`] segments by
//! `spectra.transient_threshold_db`. The median is of all recent segments,
//! transients included, so that it follows a lasting change of the
//! background (night to day) within half of [`RECENT`] segments, while a
//! transient shorter than that cannot raise it. Nothing is judged before
//! [`WARM_UP`] segments have been seen.
//!
//! Energy over all bins rather than per band: a transient that raises one
//! band raises the sum too when that band dominates, and a per-band rule
//! would leave different segments out of different bands, so that the
//! bands of one record would no longer describe one stretch of data.

use std::collections::VecDeque;

/// Segments the running median is taken over.
pub const RECENT: usize = 64;
/// Segments seen before any is judged.
pub const WARM_UP: usize = 16;

pub struct TransientGate {
    /// Energy ratio above the median that marks a transient.
    threshold: f64,
    channels: usize,
    /// Per recent segment, each channel's energy.
    recent: VecDeque<Vec<f64>>,
    scratch: Vec<f64>,
    /// Segments left out so far.
    pub rejected: u64,
}

impl TransientGate {
    pub fn new(threshold_db: f64, channels: usize) -> Self {
        Self {
            threshold: 10f64.powf(threshold_db / 10.0),
            channels,
            recent: VecDeque::with_capacity(RECENT + 1),
            scratch: Vec::with_capacity(RECENT),
            rejected: 0,
        }
    }

    /// Whether a segment with these channels' energies (see
    /// [`crate::pipeline::spectra::Transformer::energy`]) is a transient (then
    /// counted); it joins the running median either way.
    pub fn is_transient(&mut self, energy: Vec<f64>) -> bool {
        let transient = self.recent.len() >= WARM_UP
            && (0..self.channels).any(|c| {
                self.scratch.clear();
                self.scratch.extend(self.recent.iter().map(|e| e[c]));
                let mid = self.scratch.len() / 2;
                let (_, median, _) = self.scratch.select_nth_unstable_by(mid, f64::total_cmp);
                energy[c] > self.threshold * *median
            });
        if self.recent.len() == RECENT {
            self.recent.pop_front();
        }
        self.recent.push_back(energy);
        if transient {
            self.rejected += 1;
        }
        transient
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two channels' energies at a level of `level` in each of four bins.
    fn energy(level: f64) -> [f64; 2] {
        [4.0 * level * level; 2]
    }

    #[test]
    fn a_burst_in_one_channel_is_left_out_and_a_lasting_change_is_followed() {
        let mut gate = TransientGate::new(10.0, 2);
        for _ in 0..WARM_UP {
            assert!(!gate.is_transient(energy(1.0).to_vec()));
        }
        // 3.3x in amplitude is 10.4 dB in energy.
        let burst = [energy(1.0)[0], energy(3.3)[1]];
        assert!(gate.is_transient(burst.to_vec()));
        assert!(!gate.is_transient(energy(3.0).to_vec()), "9.5 dB is not");
        assert_eq!(gate.rejected, 1);
        // A background 20 dB louder for good: rejected until it is the median.
        let louder: Vec<bool> = (0..RECENT)
            .map(|_| gate.is_transient(energy(10.0).to_vec()))
            .collect();
        let first_kept = louder.iter().position(|t| !t).unwrap();
        assert!(first_kept <= RECENT / 2, "kept after {first_kept}");
        assert!(louder[first_kept..].iter().all(|t| !t));
    }
}
