//! The cross-spectral sums and matrices: the running sums of the
//! segments' outer products `X_a X_b*` (pair-major, the packed upper
//! triangle), the kernels that add to them, and the averaged density
//! matrix the estimators read. Apart from the transforms (`spectra`),
//! since what is summed and how is most of a replay's arithmetic, and
//! reads best on its own.

use rustfft::num_complex::Complex64;

use crate::pipeline::spectra::{Spectrum, channel_bins, dispatch};

/// Index of pair (a, b), a <= b, in the packed upper triangle of `n` channels.
pub(super) fn pair_index(n: usize, a: usize, b: usize) -> usize {
    a * n - a * (a + 1) / 2 + b
}

/// Where each pair (a, b) of `c` channels starts in a packed sum of `bins`
/// bins per pair, for every a and b.
fn pair_offsets(c: usize, bins: usize) -> Vec<usize> {
    (0..c * c)
        .map(|ab| {
            let (a, b) = (ab / c, ab % c);
            pair_index(c, a.min(b), a.max(b)) * bins
        })
        .collect()
}

/// A running sum of segment outer products `X_a X_b*`, pair-major
/// (`re[p * bins + k]`, upper triangle).
#[derive(Debug, Clone)]
pub struct CsdSum {
    pub(super) channels: usize,
    pub(super) bins: usize,
    pub(super) re: Vec<f64>,
    pub(super) im: Vec<f64>,
    pub(super) count: u64,
}

dispatch!(add_products, add_products_wide, add_products_kernel, (sum: &mut CsdSum, x: &Spectrum, from: usize));
dispatch!(fold_products, fold_products_wide, fold_products_kernel, (new: &Spectrum, old: Option<&Spectrum>, window: &mut CsdSum, interval: &mut CsdSum, total: &mut CsdSum));

/// Pair `p`'s bins `from..to` of `sum`.
#[inline(always)]
pub(super) fn pair_bins(
    sum: &mut CsdSum,
    p: usize,
    from: usize,
    to: usize,
) -> (&mut [f64], &mut [f64]) {
    let r = p * sum.bins + from..p * sum.bins + to;
    (&mut sum.re[r.clone()], &mut sum.im[r])
}

/// One pass over the window's bins: `window += P(new) - P(old)` (only
/// `+ P(new)` while the window fills), `interval += P(new)` and
/// `total += P(new)`, P the outer products. The total's further bins are
/// [`add_products`]'.
#[inline(always)]
fn fold_products_kernel(
    new: &Spectrum,
    old: Option<&Spectrum>,
    window: &mut CsdSum,
    interval: &mut CsdSum,
    total: &mut CsdSum,
) {
    let (c, bins) = (window.channels, window.bins);
    let stride = new.re.len() / c;
    let mut p = 0;
    for a in 0..c {
        let (nar, nai) = channel_bins(new, a, stride, 0, bins);
        for b in a..c {
            let (nbr, nbi) = channel_bins(new, b, stride, 0, bins);
            let (wr, wi) = pair_bins(window, p, 0, bins);
            let (ir, ii) = pair_bins(interval, p, 0, bins);
            let (tr, ti) = pair_bins(total, p, 0, bins);
            match old {
                Some(old) => {
                    let (oar, oai) = channel_bins(old, a, stride, 0, bins);
                    let (obr, obi) = channel_bins(old, b, stride, 0, bins);
                    for k in 0..bins {
                        let nr = nar[k] * nbr[k] + nai[k] * nbi[k];
                        let ni = nai[k] * nbr[k] - nar[k] * nbi[k];
                        wr[k] += nr - (oar[k] * obr[k] + oai[k] * obi[k]);
                        wi[k] += ni - (oai[k] * obr[k] - oar[k] * obi[k]);
                        ir[k] += nr;
                        ii[k] += ni;
                        tr[k] += nr;
                        ti[k] += ni;
                    }
                }
                None => {
                    for k in 0..bins {
                        let nr = nar[k] * nbr[k] + nai[k] * nbi[k];
                        let ni = nai[k] * nbr[k] - nar[k] * nbi[k];
                        wr[k] += nr;
                        wi[k] += ni;
                        ir[k] += nr;
                        ii[k] += ni;
                        tr[k] += nr;
                        ti[k] += ni;
                    }
                }
            }
            p += 1;
        }
    }
}

/// `sum += X_a X_b*` for every pair at bins `from..` of one segment: the
/// very arithmetic of [`fold_products_kernel`], so that either gives the
/// same sums.
#[inline(always)]
fn add_products_kernel(sum: &mut CsdSum, x: &Spectrum, from: usize) {
    let (c, bins) = (sum.channels, sum.bins);
    let stride = x.re.len() / c;
    let mut p = 0;
    for a in 0..c {
        let (ar, ai) = channel_bins(x, a, stride, from, bins);
        for b in a..c {
            let (br, bi) = channel_bins(x, b, stride, from, bins);
            let (sr, si) = pair_bins(sum, p, from, bins);
            for k in 0..bins - from {
                sr[k] += ar[k] * br[k] + ai[k] * bi[k];
                si[k] += ai[k] * br[k] - ar[k] * bi[k];
            }
            p += 1;
        }
    }
}

impl CsdSum {
    pub fn new(bins: usize, channels: usize) -> Self {
        let n = bins * channels * (channels + 1) / 2;
        Self {
            channels,
            bins,
            re: vec![0.0; n],
            im: vec![0.0; n],
            count: 0,
        }
    }

    pub fn count(&self) -> u64 {
        self.count
    }

    pub fn add(&mut self, x: &Spectrum) {
        add_products(self, x, 0);
        self.count += 1;
    }

    /// The averaged density matrix, written into `out` when it has this
    /// shape (reusing its memory), else into a new one.
    pub fn density_into(&self, scale: &[f64], freqs: &[f64], out: &mut CsdMatrix) {
        if out.re.len() != self.re.len() || out.channels != self.channels {
            *out = self.density(scale, freqs);
            return;
        }
        let n = self.count.max(1) as f64;
        for (dst, src) in [(&mut out.re, &self.re), (&mut out.im, &self.im)] {
            for (d, s) in dst
                .chunks_exact_mut(self.bins)
                .zip(src.chunks_exact(self.bins))
            {
                for ((d, s), f) in d.iter_mut().zip(s).zip(scale) {
                    *d = s * (f / n);
                }
            }
        }
        out.segments = self.count;
    }

    /// The averaged density matrix, in this sum's own memory (the whole
    /// record's at every bin is the largest thing a long segment keeps).
    pub fn into_density(mut self, scale: &[f64], freqs: &[f64]) -> CsdMatrix {
        let n = self.count.max(1) as f64;
        let factor: Vec<f64> = scale.iter().map(|s| s / n).collect();
        for v in [&mut self.re, &mut self.im] {
            for row in v.chunks_exact_mut(self.bins) {
                row.iter_mut().zip(&factor).for_each(|(x, f)| *x *= f);
            }
        }
        let c = self.channels;
        CsdMatrix {
            channels: c,
            bins: self.bins,
            offsets: pair_offsets(c, self.bins),
            re: self.re,
            im: self.im,
            freqs: freqs.to_vec(),
            segments: self.count,
        }
    }

    /// The averaged density matrix.
    pub fn density(&self, scale: &[f64], freqs: &[f64]) -> CsdMatrix {
        let n = self.count.max(1) as f64;
        let factor: Vec<f64> = scale.iter().map(|s| s / n).collect();
        let apply = |v: &[f64]| -> Vec<f64> {
            let mut out = Vec::with_capacity(v.len());
            for row in v.chunks_exact(self.bins) {
                out.extend(row.iter().zip(&factor).map(|(x, f)| x * f));
            }
            out
        };
        let c = self.channels;
        CsdMatrix {
            channels: c,
            bins: self.bins,
            offsets: pair_offsets(c, self.bins),
            re: apply(&self.re),
            im: apply(&self.im),
            freqs: freqs.to_vec(),
            segments: self.count,
        }
    }
}

/// The averaged cross-spectral density matrix of all channels, per bin.
#[derive(Debug, Clone)]
pub struct CsdMatrix {
    channels: usize,
    bins: usize,
    /// Start of pair (a, b)'s bins, for every a and b.
    offsets: Vec<usize>,
    re: Vec<f64>,
    im: Vec<f64>,
    pub freqs: Vec<f64>,
    pub segments: u64,
}

impl CsdMatrix {
    /// Divides out each channel's response: `S_ab * inv_a * conj(inv_b)`
    /// with `inv` = 1/H per channel and bin.
    pub fn remove_response(&mut self, inv: &[Vec<Complex64>]) {
        let c = self.channels;
        for a in 0..c {
            for b in a..c {
                let at = pair_index(c, a, b) * self.bins;
                let (re, im) = (
                    &mut self.re[at..at + self.bins],
                    &mut self.im[at..at + self.bins],
                );
                for (((r, i), ha), hb) in re.iter_mut().zip(im.iter_mut()).zip(&inv[a]).zip(&inv[b])
                {
                    let v = Complex64::new(*r, *i) * ha * hb.conj();
                    (*r, *i) = (v.re, v.im);
                }
            }
        }
    }

    pub fn bins(&self) -> usize {
        self.bins
    }

    /// Takes the segments `part` averages out of this average (they must
    /// be among them, at the same bins): `(n S - m P) / (n - m)`.
    pub fn take_away(&mut self, part: &CsdMatrix) {
        debug_assert_eq!((self.re.len(), self.bins), (part.re.len(), part.bins));
        let (n, m) = (self.segments as f64, part.segments as f64);
        let left = self.segments.saturating_sub(part.segments);
        let scale = if left == 0 { 0.0 } else { 1.0 / left as f64 };
        for (dst, src) in [(&mut self.re, &part.re), (&mut self.im, &part.im)] {
            for (d, s) in dst.iter_mut().zip(src) {
                *d = (n * *d - m * s) * scale;
            }
        }
        self.segments = left;
    }

    /// Bins `from..to` alone, as a matrix of their own (bin 0 is `from`).
    pub fn slice(&self, from: usize, to: usize) -> CsdMatrix {
        let c = self.channels;
        let pairs = c * (c + 1) / 2;
        let n = to - from;
        let part = |v: &[f64]| -> Vec<f64> {
            let mut out = Vec::with_capacity(pairs * n);
            for p in 0..pairs {
                out.extend_from_slice(&v[p * self.bins + from..p * self.bins + to]);
            }
            out
        };
        CsdMatrix {
            channels: c,
            bins: n,
            offsets: pair_offsets(c, n),
            re: part(&self.re),
            im: part(&self.im),
            freqs: self.freqs[from..to].to_vec(),
            segments: self.segments,
        }
    }

    pub fn channels(&self) -> usize {
        self.channels
    }

    /// Bins `k0 .. k0 + len` as full Hermitian matrices, bin-major:
    /// `out[(k - k0) * c * c + a * c + b] = S_ab(k)`. Each pair's bins are
    /// read in order, so estimating from the copy streams through memory
    /// instead of jumping between ~c^2 arrays at every bin.
    pub fn gather(&self, k0: usize, len: usize, out: &mut Vec<Complex64>) {
        let c = self.channels;
        let cc = c * c;
        out.clear();
        out.resize(len * cc, Complex64::default());
        for a in 0..c {
            for b in a..c {
                let at = pair_index(c, a, b) * self.bins + k0;
                let (re, im) = (&self.re[at..at + len], &self.im[at..at + len]);
                for (t, (&r, &i)) in re.iter().zip(im).enumerate() {
                    out[t * cc + a * c + b] = Complex64::new(r, i);
                    out[t * cc + b * c + a] = Complex64::new(r, -i);
                }
            }
        }
    }

    /// S_ab (a <= b) at bins `k .. k + 4`, real and imaginary parts: a
    /// group of neighbouring bins for the estimators' four-lane kernels.
    #[inline(always)]
    pub(crate) fn lanes(&self, k: usize, a: usize, b: usize) -> ([f64; 4], [f64; 4]) {
        debug_assert!(a <= b);
        let i = self.offsets[a * self.channels + b] + k;
        let four = |v: &[f64]| -> [f64; 4] {
            let v = &v[i..i + 4];
            [v[0], v[1], v[2], v[3]]
        };
        (four(&self.re), four(&self.im))
    }

    /// S_ab at bin k, unit^2/Hz.
    #[inline]
    pub fn get(&self, k: usize, a: usize, b: usize) -> Complex64 {
        let i = self.offsets[a * self.channels + b] + k;
        let im = if a <= b { self.im[i] } else { -self.im[i] };
        Complex64::new(self.re[i], im)
    }

    /// The auto-spectrum (PSD) of channel a at bin k.
    #[inline]
    pub fn psd(&self, k: usize, a: usize) -> f64 {
        self.re[self.offsets[a * self.channels + a] + k]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pair_index_packs_the_upper_triangle() {
        let n = 5;
        let mut expect = 0;
        for a in 0..n {
            for b in a..n {
                assert_eq!(pair_index(n, a, b), expect);
                expect += 1;
            }
        }
    }
}
