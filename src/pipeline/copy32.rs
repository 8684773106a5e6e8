//! The rolling window's copies of its transforms in f32, when asked
//! (`spectra.window_precision = "f32"`): half the memory of f64, at a
//! cost in the rolling records that `docs/performance.md` measures. Apart
//! from the window, which holds them, because their arithmetic is their
//! own.

use super::csd::{CsdSum, pair_bins};
use super::spectra::{Spectrum, channel_bins};

/// A copy of a segment's transforms at the window's bins in f32: half the
/// memory of f64. Its products are summed in f64, and the window takes
/// out the very products it put in, so the window is the exact sum over
/// its segments of slightly rounded transforms. Rounding each to f32 moves
/// it by 2^-24 of itself, and a noise floor far below the motion by more:
/// at 61 dB SNR the multi-axis floors by 1e-5 of themselves, their 90 %
/// bounds by 4e-4 (`tests/integration/precision.rs`; more at higher SNRs,
/// see `docs/performance.md`). So it is asked for, never the default.
#[derive(Debug, Clone, Default)]
pub(super) struct Copy32 {
    re: Vec<f32>,
    im: Vec<f32>,
}

impl Copy32 {
    /// Channel `a`'s power at bin `k`, in f64, for a copy of `bins` bins.
    pub(super) fn power(&self, bins: usize, a: usize, k: usize) -> f64 {
        let (re, im) = (self.re[a * bins + k] as f64, self.im[a * bins + k] as f64);
        re * re + im * im
    }

    /// Rounds the first `bins` bins of each of `channels` channels of `x`
    /// into this copy (its memory reused).
    pub(super) fn narrow_from(&mut self, x: &Spectrum, channels: usize, bins: usize) {
        let stride = x.re.len() / channels;
        self.re.clear();
        self.im.clear();
        self.re.reserve_exact(channels * bins);
        self.im.reserve_exact(channels * bins);
        for a in 0..channels {
            let (re, im) = channel_bins(x, a, stride, 0, bins);
            self.re.extend(re.iter().map(|&v| v as f32));
            self.im.extend(im.iter().map(|&v| v as f32));
        }
    }
}

/// `window += P(new) - P(old)` (only `+ P(new)` while it fills) and
/// `interval += P(new)` if given, P the outer products of f32 copies, in
/// f64.
pub(super) fn fold_copies(
    new: &Copy32,
    old: Option<&Copy32>,
    window: &mut CsdSum,
    mut interval: Option<&mut CsdSum>,
) {
    let (c, bins) = (window.channels, window.bins);
    let f = |x: &[f32], k: usize| x[k] as f64;
    let mut p = 0;
    for a in 0..c {
        let ra = a * bins..(a + 1) * bins;
        let (nar, nai) = (&new.re[ra.clone()], &new.im[ra.clone()]);
        for b in a..c {
            let rb = b * bins..(b + 1) * bins;
            let (nbr, nbi) = (&new.re[rb.clone()], &new.im[rb.clone()]);
            let (wr, wi) = pair_bins(window, p, 0, bins);
            let mut int = interval.as_deref_mut().map(|i| pair_bins(i, p, 0, bins));
            let old = old.map(|o| {
                let (a, b) = (ra.clone(), rb.clone());
                (&o.re[a.clone()], &o.im[a], &o.re[b.clone()], &o.im[b])
            });
            for k in 0..bins {
                let nr = f(nar, k) * f(nbr, k) + f(nai, k) * f(nbi, k);
                let ni = f(nai, k) * f(nbr, k) - f(nar, k) * f(nbi, k);
                if let Some((ir, ii)) = &mut int {
                    ir[k] += nr;
                    ii[k] += ni;
                }
                match old {
                    Some((oar, oai, obr, obi)) => {
                        wr[k] += nr - (f(oar, k) * f(obr, k) + f(oai, k) * f(obi, k));
                        wi[k] += ni - (f(oai, k) * f(obr, k) - f(oar, k) * f(obi, k));
                    }
                    None => {
                        wr[k] += nr;
                        wi[k] += ni;
                    }
                }
            }
            p += 1;
        }
    }
}
