//! The sums a pipeline keeps as segments come and go: the rolling window,
//! the history interval and the whole record. Apart from the transforms
//! (`spectra`) because what the window holds, and in what precision, is
//! where memory goes at long segments.

use std::collections::VecDeque;

use super::copy32::{Copy32, fold_copies};
use super::csd::{CsdSum, add_products, fold_products, pair_index};
use super::spectra::Spectrum;
use super::spill::{Recompute, SpillAt};

/// The sums a pipeline keeps over its segments:
/// - the rolling window over the newest `capacity` segments, at the
///   records' bins (what its snapshots estimate);
/// - the current history interval, at the same bins;
/// - the total since the start, at every kept bin (the whole record's
///   spectra, and spectra.csv).
///
/// It keeps the window's transforms at the window's bins only (10x
/// smaller than their outer products for nine channels, and a tenth of
/// the bins at the default bands and long segments); a leaving segment's
/// products are taken out of the window. One pass over the window's bins
/// rolls the window and adds to the interval and the total; the total's
/// further bins are added in a pass of their own, by the same arithmetic.
///
/// Taking a segment out cancels what adding it put in, exactly only in
/// exact arithmetic: a segment a million times louder than the window
/// (a spike) leaves rounding errors of 1e-16 of itself, which are 1e-10 of
/// what stays. So when a segment leaves whose power in some bin exceeds
/// the window's by [`RESUM_RATIO`], the window is summed afresh from the
/// transforms it holds.
pub struct Rolling {
    capacity: usize,
    /// The transforms themselves when the window has every kept bin, else
    /// copies of its bins.
    held: VecDeque<Spectrum>,
    window: CsdSum,
    interval: CsdSum,
    total: CsdSum,
    /// A copy that left the window, for the next one.
    spare_copy: Option<Spectrum>,
    /// With `f32_copies`, the window's copies in f32 (and `held` empty).
    held32: VecDeque<Copy32>,
    spare32: Option<Copy32>,
    f32_copies: bool,
    /// With the window's samples on disk (`spectra.window_store`): where
    /// its segments are (and `held` empty), and how to transform them
    /// again.
    on_disk: Option<Recompute>,
    spilled: VecDeque<SpillAt>,
    /// The window's segments' starts, oldest first.
    starts: VecDeque<i64>,
    /// Times the window was summed afresh.
    pub resums: u64,
    /// Times the window started again, empty, in memory: its samples on
    /// disk could not be written or read.
    pub restarts: u64,
}

/// A leaving segment this much louder than the window, in any bin, makes
/// the window be summed afresh.
pub const RESUM_RATIO: f64 = 1e5;

/// Whether a leaving segment's power in some bin of some channel
/// (`power(a, k)`) exceeds `window`'s by [`RESUM_RATIO`].
fn outweighs(window: &CsdSum, power: impl Fn(usize, usize) -> f64) -> bool {
    let (c, bins) = (window.channels, window.bins);
    (0..c).any(|a| {
        let p = pair_index(c, a, a) * bins;
        let w = &window.re[p..p + bins];
        (0..bins).any(|k| power(a, k) > RESUM_RATIO * w[k].abs())
    })
}

impl Rolling {
    /// A window (and interval) over `window_bins` (at most `kept`) of
    /// transforms of `kept` bins.
    pub fn new(capacity: usize, window_bins: usize, kept: usize, channels: usize) -> Self {
        Self::with_precision(capacity, window_bins, kept, channels, false)
    }

    /// As [`Rolling::new`], with the window's copies in f32 if asked (see
    /// [`Copy32`]; a window at every kept bin holds the transforms
    /// themselves, in f64, whatever is asked).
    pub fn with_precision(
        capacity: usize,
        window_bins: usize,
        kept: usize,
        channels: usize,
        f32_copies: bool,
    ) -> Self {
        let window_bins = Self::window_bins(window_bins, kept);
        Self {
            capacity,
            held32: VecDeque::new(),
            spare32: None,
            f32_copies: f32_copies && window_bins < kept,
            held: VecDeque::with_capacity(capacity + 1),
            window: CsdSum::new(window_bins, channels),
            interval: CsdSum::new(window_bins, channels),
            total: CsdSum::new(kept, channels),
            spare_copy: None,
            on_disk: None,
            spilled: VecDeque::new(),
            starts: VecDeque::with_capacity(capacity + 1),
            resums: 0,
            restarts: 0,
        }
    }

    /// As [`Rolling::new`], holding no transforms: a leaving segment's is
    /// made again from its samples on disk, by `recompute`.
    pub fn on_disk(
        capacity: usize,
        window_bins: usize,
        kept: usize,
        channels: usize,
        recompute: Recompute,
    ) -> Self {
        let mut rolling = Self::new(capacity, window_bins, kept, channels);
        rolling.on_disk = Some(recompute);
        rolling.held = VecDeque::new();
        rolling
    }

    /// The bins a window asked for `wanted` of `kept` covers: those asked,
    /// in copies of the transforms' first bins, unless that is every bin
    /// (then the transforms themselves are held). Covering every bin once
    /// more than half were asked saved a pass over the total's bins, but
    /// cost the window a third more memory at 1 kHz with bands to 100 Hz
    /// (issue #25): memory stays flat in the highest band.
    fn window_bins(wanted: usize, kept: usize) -> usize {
        wanted.min(kept)
    }

    /// Bytes a window of these dimensions takes: its transforms (or
    /// copies, in f32 with `f32_copies`), and the total.
    pub fn footprint(
        capacity: usize,
        window_bins: usize,
        kept: usize,
        channels: usize,
        f32_copies: bool,
    ) -> (usize, usize) {
        let bins = Self::window_bins(window_bins, kept);
        let per_value = if f32_copies && bins < kept { 8 } else { 16 };
        let window = capacity * channels * bins * per_value;
        let total = channels * (channels + 1) / 2 * kept * 16;
        (window, total)
    }

    /// Adds the segment at `start` (its samples at `spilled`, for a window
    /// on disk); returns the transforms done with, for reuse. A window on
    /// disk given a segment that is not there (it could not be written)
    /// starts again in memory.
    pub fn push_at(
        &mut self,
        spectrum: Spectrum,
        start: i64,
        spilled: Option<SpillAt>,
    ) -> Option<Spectrum> {
        let given_back = match (self.on_disk.is_some(), spilled) {
            (true, Some(at)) => match self.push_disk(spectrum, at) {
                Ok(given_back) => given_back,
                Err((spectrum, e)) => {
                    self.restart_in_memory(&e);
                    self.push(spectrum)
                }
            },
            (true, None) => {
                let e = std::io::Error::other("the newest segment's samples could not be written");
                self.restart_in_memory(&e);
                self.push(spectrum)
            }
            (false, _) => self.push(spectrum),
        };
        self.starts.push_back(start);
        while self.starts.len() as u64 > self.window.count {
            self.starts.pop_front();
        }
        given_back
    }

    /// The first position of the window's oldest segment (as given to
    /// [`Self::push_at`]).
    pub fn oldest_start(&self) -> Option<i64> {
        self.starts.front().copied()
    }

    /// [`Rolling::push_at`] for a window on disk: the leaving segment's
    /// transform made again. On an error, the segment is given back
    /// unused, and the window as it was before.
    fn push_disk(
        &mut self,
        spectrum: Spectrum,
        at: SpillAt,
    ) -> Result<Option<Spectrum>, (Spectrum, std::io::Error)> {
        let (bins, every_bin) = (self.window.bins, self.window.bins == self.total.bins);
        let full = self.spilled.len() == self.capacity;
        let disk = self.on_disk.as_mut().expect("a window on disk");
        let old = if full {
            match disk.transform(self.spilled[0]) {
                Ok(old) => Some(old),
                Err(e) => return Err((spectrum, e)),
            }
        } else {
            None
        };
        let (w, i, t) = (&mut self.window, &mut self.interval, &mut self.total);
        fold_products(&spectrum, old, w, i, t);
        if !every_bin {
            add_products(t, &spectrum, bins);
        }
        let outweighs = old.is_some_and(|old| {
            let stride = old.re.len() / self.window.channels;
            outweighs(&self.window, |a, k| {
                let (re, im) = (old.re[a * stride + k], old.im[a * stride + k]);
                re * re + im * im
            })
        });
        if full {
            self.spilled.pop_front();
        } else {
            self.window.count += 1;
        }
        self.spilled.push_back(at);
        self.interval.count += 1;
        self.total.count += 1;
        if outweighs {
            if let Err(e) = self.resum_disk() {
                self.restart_in_memory(&e);
            }
        }
        Ok(Some(spectrum))
    }

    /// Sums a window on disk afresh from its segments' samples.
    fn resum_disk(&mut self) -> std::io::Result<()> {
        let disk = self.on_disk.as_mut().expect("a window on disk");
        let mut fresh = CsdSum::new(self.window.bins, self.window.channels);
        for &at in &self.spilled {
            fresh.add(disk.transform(at)?);
        }
        fresh.count = self.window.count;
        self.window = fresh;
        self.resums += 1;
        Ok(())
    }

    /// Lets a window on disk go: it starts again, empty, holding copies in
    /// memory (the whole record's sums and the interval's go on).
    fn restart_in_memory(&mut self, why: &std::io::Error) {
        tracing::warn!(
            "the rolling window's samples on disk: {why}; the window starts again, empty, in memory"
        );
        self.on_disk = None;
        self.spilled.clear();
        self.window = CsdSum::new(self.window.bins, self.window.channels);
        self.starts.clear();
        self.restarts += 1;
    }

    /// Adds a segment; returns the transforms done with, for reuse.
    pub fn push(&mut self, spectrum: Spectrum) -> Option<Spectrum> {
        if self.f32_copies {
            return Some(self.push32(spectrum));
        }
        let (c, bins) = (self.window.channels, self.window.bins);
        let every_bin = bins == self.total.bins;
        let full = self.held.len() == self.capacity;
        let old = full.then(|| self.held.pop_front().unwrap());
        let (w, i, t) = (&mut self.window, &mut self.interval, &mut self.total);
        let given_back = if every_bin {
            fold_products(&spectrum, old.as_ref(), w, i, t);
            self.held.push_back(spectrum);
            None
        } else {
            let mut copy = self.spare_copy.take().unwrap_or_default();
            spectrum.narrow_into(c, bins, &mut copy);
            fold_products(&copy, old.as_ref(), w, i, t);
            add_products(t, &spectrum, bins);
            self.held.push_back(copy);
            Some(spectrum)
        };
        if old.is_none() {
            self.window.count += 1;
        }
        self.interval.count += 1;
        self.total.count += 1;
        let Some(old) = old else {
            return given_back;
        };
        let stride = old.re.len() / self.window.channels;
        if self.outweighs_window(|a, k| {
            let (re, im) = (old.re[a * stride + k], old.im[a * stride + k]);
            re * re + im * im
        }) {
            self.resum();
        }
        match given_back {
            // A copy left: kept for the next.
            Some(spectrum) => {
                self.spare_copy = Some(old);
                Some(spectrum)
            }
            None => Some(old),
        }
    }

    /// Whether a leaving segment's power in some bin of some channel
    /// (`power(a, k)`, from its transform or its copy) exceeds the
    /// window's by [`RESUM_RATIO`].
    fn outweighs_window(&self, power: impl Fn(usize, usize) -> f64) -> bool {
        outweighs(&self.window, power)
    }

    /// [`Rolling::push`] with f32 copies: the window and interval from the
    /// copy, the total from the transform itself at every bin.
    fn push32(&mut self, spectrum: Spectrum) -> Spectrum {
        let (c, bins) = (self.window.channels, self.window.bins);
        let full = self.held32.len() == self.capacity;
        let old = full.then(|| self.held32.pop_front().unwrap());
        let mut copy = self.spare32.take().unwrap_or_default();
        copy.narrow_from(&spectrum, c, bins);
        fold_copies(
            &copy,
            old.as_ref(),
            &mut self.window,
            Some(&mut self.interval),
        );
        add_products(&mut self.total, &spectrum, 0);
        self.held32.push_back(copy);
        if old.is_none() {
            self.window.count += 1;
        }
        self.interval.count += 1;
        self.total.count += 1;
        if let Some(old) = old {
            if self.outweighs_window(|a, k| old.power(bins, a, k)) {
                self.resum();
            }
            self.spare32 = Some(old);
        }
        spectrum
    }

    /// Sums the window afresh from the transforms (or copies) it holds.
    fn resum(&mut self) {
        let mut fresh = CsdSum::new(self.window.bins, self.window.channels);
        for x in &self.held {
            fresh.add(x);
        }
        for x in &self.held32 {
            fold_copies(x, None, &mut fresh, None);
        }
        fresh.count = self.window.count;
        self.window = fresh;
        self.resums += 1;
    }

    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// The sum over the window.
    pub fn window(&self) -> &CsdSum {
        &self.window
    }

    /// The sum over every segment so far, at every kept bin.
    pub fn total(&self) -> &CsdSum {
        &self.total
    }

    /// The total, for the end of the record: the window's transforms are
    /// let go first, so that the final spectra have their memory.
    pub fn into_total(self) -> CsdSum {
        self.total
    }

    /// Ends the current history interval: its sum (the window's bins).
    pub fn take_interval(&mut self) -> CsdSum {
        let fresh = CsdSum::new(self.interval.bins, self.interval.channels);
        std::mem::replace(&mut self.interval, fresh)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rolling sums equal plain sums over the window and over everything.
    #[test]
    fn a_spike_that_leaves_the_window_leaves_no_error_behind() {
        let (bins, channels, capacity) = (64, 3, 10);
        // The window at every bin (the transforms held), and at all but the
        // last 4 in copies, in f64 and in f32 (then against the direct sum
        // of the rounded transforms).
        let kept = bins + 4;
        let rounded = |x: Spectrum| Spectrum {
            re: x.re.iter().map(|&v| v as f32 as f64).collect(),
            im: x.im.iter().map(|&v| v as f32 as f64).collect(),
        };
        let cases = [(kept, false), (bins, false), (bins, true)];
        for ((window_bins, f32_copies), spike) in cases
            .into_iter()
            .flat_map(|c| [(c, 1e11), (c, 3e38f64.sqrt() * 1e-3)])
        {
            let spectrum = |seed: usize, scale: f64| {
                let v =
                    |i: usize| (((seed * 7919 + i * 104_729) % 1000) as f64 / 500.0 - 1.0) * scale;
                Spectrum {
                    re: (0..kept * channels).map(v).collect(),
                    im: (0..kept * channels).map(|i| v(i + 7)).collect(),
                }
            };
            let mut rolling =
                Rolling::with_precision(capacity, window_bins, kept, channels, f32_copies);
            for n in 0..40 {
                rolling.push(spectrum(n, if n == 5 { spike } else { 1.0 }));
            }
            let mut direct = CsdSum::new(window_bins, channels);
            for n in 30..40 {
                let x = spectrum(n, 1.0);
                direct.add(&if f32_copies { rounded(x) } else { x });
            }
            let w = rolling.window();
            for (x, y) in
                w.re.iter()
                    .zip(&direct.re)
                    .chain(w.im.iter().zip(&direct.im))
            {
                assert!((x - y).abs() <= 1e-9 * y.abs().max(1e-3), "{x} vs {y}");
            }
            assert_eq!(rolling.resums, 1);
        }
    }

    #[test]
    fn history_intervals_partition_the_cumulative_sum() {
        let (bins, channels) = (4, 2);
        let spectrum = |seed: usize| Spectrum {
            re: (0..bins * channels).map(|i| (seed + i) as f64).collect(),
            im: (0..bins * channels)
                .map(|i| (seed * i) as f64 * 0.5)
                .collect(),
        };
        let mut rolling = Rolling::new(3, bins, bins, channels);
        let mut intervals = Vec::new();
        for n in 0..20 {
            rolling.push(spectrum(n));
            if n % 7 == 6 {
                intervals.push(rolling.take_interval());
            }
        }
        assert_eq!(
            intervals.iter().map(|i| i.count).collect::<Vec<_>>(),
            [7, 7]
        );
        let mut second = CsdSum::new(bins, channels);
        (7..14).for_each(|n| second.add(&spectrum(n)));
        assert_eq!(intervals[1].re, second.re);
        assert_eq!(rolling.total().count, 20);
    }

    #[test]
    fn rolling_window_and_cumulative_match_direct_sums() {
        let (bins, channels) = (5, 3);
        let spectrum = |seed: usize| {
            let v = |i: usize| ((seed * 31 + i * 17) % 23) as f64 - 11.0;
            Spectrum {
                re: (0..bins * channels).map(v).collect(),
                im: (0..bins * channels).map(|i| v(i + 100)).collect(),
            }
        };
        // Pair p's first `n` bins of a sum.
        let head = |s: &CsdSum, n: usize| -> Vec<(f64, f64)> {
            let pairs = channels * (channels + 1) / 2;
            (0..pairs)
                .flat_map(|p| (0..n).map(move |k| (p, k)))
                .map(|(p, k)| (s.re[p * s.bins + k], s.im[p * s.bins + k]))
                .collect()
        };
        for window_bins in [bins, 2] {
            for capacity in [1, 3, 8, 20] {
                let mut rolling = Rolling::new(capacity, window_bins, bins, channels);
                for n in 1..=30 {
                    rolling.push(spectrum(n));
                    let mut window = CsdSum::new(bins, channels);
                    let mut all = CsdSum::new(bins, channels);
                    for m in 1..=n {
                        all.add(&spectrum(m));
                        if m + capacity > n {
                            window.add(&spectrum(m));
                        }
                    }
                    let w = rolling.window();
                    assert_eq!((w.count, w.bins), (window.count, window_bins));
                    assert_eq!(head(w, window_bins), head(&window, window_bins));
                    // Bit for bit: a window over fewer bins must not change
                    // the whole-record sums.
                    let c = rolling.total();
                    assert_eq!((c.count, &c.re, &c.im), (all.count, &all.re, &all.im));
                }
            }
        }
    }

    /// With f32 copies the window is the sum over its segments of their
    /// transforms rounded to f32, the products in f64; the total is the
    /// f64 one, bit for bit.
    #[test]
    fn an_f32_window_sums_its_rounded_copies_and_the_total_stays_f64() {
        let (bins, window_bins, channels, capacity) = (9, 4, 3, 5);
        let spectrum = |seed: usize| {
            let v = |i: usize| ((seed * 7919 + i * 104_729) % 1000) as f64 / 333.0 - 1.5 + 1e-9;
            Spectrum {
                re: (0..bins * channels).map(v).collect(),
                im: (0..bins * channels).map(|i| v(i + 3)).collect(),
            }
        };
        let rounded = |x: &Spectrum| Spectrum {
            re: x.re.iter().map(|&v| v as f32 as f64).collect(),
            im: x.im.iter().map(|&v| v as f32 as f64).collect(),
        };
        let mut rolling = Rolling::with_precision(capacity, window_bins, bins, channels, true);
        for n in 0..23 {
            rolling.push(spectrum(n));
        }
        let mut direct = CsdSum::new(bins, channels);
        let mut all = CsdSum::new(bins, channels);
        for n in 0..23 {
            all.add(&spectrum(n));
            if n >= 23 - capacity {
                direct.add(&rounded(&spectrum(n)));
            }
        }
        let w = rolling.window();
        assert_eq!((w.count, w.bins), (capacity as u64, window_bins));
        let pairs = channels * (channels + 1) / 2;
        let mut moved = false;
        for p in 0..pairs {
            for k in 0..window_bins {
                let (x, y) = (w.re[p * window_bins + k], direct.re[p * bins + k]);
                assert!((x - y).abs() <= 1e-12 * y.abs().max(1.0), "{x} vs {y}");
                let exact = {
                    let mut e = CsdSum::new(bins, channels);
                    (23 - capacity..23).for_each(|n| e.add(&spectrum(n)));
                    e.re[p * bins + k]
                };
                moved |= x != exact;
            }
        }
        assert!(moved, "the copies were rounded");
        let t = rolling.total();
        assert_eq!((t.count, &t.re, &t.im), (all.count, &all.re, &all.im));
    }
}
