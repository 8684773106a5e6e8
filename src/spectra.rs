//! Spectra: each Welch segment is detrended, windowed and transformed; the
//! outer products of the transforms are summed into the full Hermitian
//! cross-spectral matrix of all channels, per bin. f64 throughout: at 80 dB
//! SNR the noise is the difference of numbers 1e8 apart.
//!
//! Convention: `S_ab = E[X_a X_b*]`, one-sided, density scaling in
//! unit^2/Hz, i.e. `scipy.signal.csd(b, a, scaling="density")`
//! (scipy conjugates its first argument).

use std::collections::VecDeque;
use std::sync::Arc;

use realfft::{RealFftPlanner, RealToComplex};
use rustfft::num_complex::Complex64;

use crate::config::{Detrend, SpectraConfig, Window};
use crate::segment::Segment;

/// The window's samples (periodic, as scipy's `get_window` makes them for
/// spectral analysis).
pub fn window(kind: Window, len: usize) -> Vec<f64> {
    let tau = 2.0 * std::f64::consts::PI;
    (0..len)
        .map(|i| {
            let x = tau * i as f64 / len as f64;
            match kind {
                Window::Hann => 0.5 - 0.5 * x.cos(),
                Window::Hamming => 0.54 - 0.46 * x.cos(),
                Window::Rectangular => 1.0,
            }
        })
        .collect()
}

/// Removes the segment's mean or least-squares line, in place.
pub fn detrend(kind: Detrend, x: &mut [f64]) {
    let n = x.len() as f64;
    match kind {
        Detrend::None => {}
        Detrend::Mean => {
            let mean = x.iter().sum::<f64>() / n;
            x.iter_mut().for_each(|v| *v -= mean);
        }
        Detrend::Linear => {
            // Fit against t centred on 0, so slope and mean decouple.
            let mid = (n - 1.0) / 2.0;
            let mean = x.iter().sum::<f64>() / n;
            let (mut stt, mut sty) = (0.0, 0.0);
            for (i, v) in x.iter().enumerate() {
                let t = i as f64 - mid;
                stt += t * t;
                sty += t * v;
            }
            let slope = if stt > 0.0 { sty / stt } else { 0.0 };
            for (i, v) in x.iter_mut().enumerate() {
                *v -= mean + slope * (i as f64 - mid);
            }
        }
    }
}

/// Turns segments into per-bin transforms of every channel.
pub struct Transformer {
    channels: usize,
    window: Vec<f64>,
    detrend: Detrend,
    fft: Arc<dyn RealToComplex<f64>>,
    input: Vec<f64>,
    output: Vec<Complex64>,
    scratch: Vec<Complex64>,
    /// Density scale per bin: 1 / (fs sum w^2), doubled except DC and Nyquist.
    scale: Vec<f64>,
    freqs: Vec<f64>,
}

impl Transformer {
    pub fn new(spectra: &SpectraConfig, sample_rate_hz: f64, channels: usize) -> Self {
        let len = spectra.segment_len;
        let window = window(spectra.window, len);
        let fft = RealFftPlanner::<f64>::new().plan_fft_forward(len);
        let bins = len / 2 + 1;
        let u: f64 = window.iter().map(|w| w * w).sum();
        let scale = (0..bins)
            .map(|k| {
                let edge = k == 0 || (len % 2 == 0 && k == len / 2);
                (if edge { 1.0 } else { 2.0 }) / (sample_rate_hz * u)
            })
            .collect();
        Self {
            channels,
            input: fft.make_input_vec(),
            output: fft.make_output_vec(),
            scratch: fft.make_scratch_vec(),
            fft,
            window,
            detrend: spectra.detrend,
            scale,
            freqs: (0..bins)
                .map(|k| k as f64 * sample_rate_hz / len as f64)
                .collect(),
        }
    }

    pub fn bins(&self) -> usize {
        self.scale.len()
    }

    pub fn freqs(&self) -> &[f64] {
        &self.freqs
    }

    pub fn scale(&self) -> &[f64] {
        &self.scale
    }

    /// Transforms every channel of `seg` into `out`, bin-major
    /// (`out[k * channels + c]`).
    pub fn transform(&mut self, seg: &Segment, out: &mut Vec<Complex64>) {
        let c = self.channels;
        out.resize(self.bins() * c, Complex64::default());
        for ch in 0..c {
            for (i, v) in self.input.iter_mut().enumerate() {
                *v = seg.data[i * c + ch];
            }
            detrend(self.detrend, &mut self.input);
            for (v, w) in self.input.iter_mut().zip(&self.window) {
                *v *= w;
            }
            self.fft
                .process_with_scratch(&mut self.input, &mut self.output, &mut self.scratch)
                .expect("buffers are sized by the plan");
            for (k, x) in self.output.iter().enumerate() {
                out[k * c + ch] = *x;
            }
        }
    }
}

/// Index of pair (a, b), a <= b, in the packed upper triangle of `n` channels.
fn pair_index(n: usize, a: usize, b: usize) -> usize {
    a * n - a * (a + 1) / 2 + b
}

/// A running sum of segment outer products, per bin (upper triangle).
#[derive(Debug, Clone)]
pub struct CsdSum {
    channels: usize,
    pairs: usize,
    sum: Vec<Complex64>,
    count: u64,
}

impl CsdSum {
    pub fn new(bins: usize, channels: usize) -> Self {
        let pairs = channels * (channels + 1) / 2;
        Self {
            channels,
            pairs,
            sum: vec![Complex64::default(); bins * pairs],
            count: 0,
        }
    }

    pub fn count(&self) -> u64 {
        self.count
    }

    fn accumulate(&mut self, spectrum: &[Complex64], sign: f64) {
        let c = self.channels;
        for (x, acc) in spectrum
            .chunks_exact(c)
            .zip(self.sum.chunks_exact_mut(self.pairs))
        {
            let mut p = 0;
            for a in 0..c {
                let xa = x[a] * sign;
                for xb in &x[a..] {
                    acc[p] += xa * xb.conj();
                    p += 1;
                }
            }
        }
    }

    pub fn add(&mut self, spectrum: &[Complex64]) {
        self.accumulate(spectrum, 1.0);
        self.count += 1;
    }

    pub fn sub(&mut self, spectrum: &[Complex64]) {
        self.accumulate(spectrum, -1.0);
        self.count -= 1;
    }

    /// The averaged density matrix.
    pub fn density(&self, scale: &[f64], freqs: &[f64]) -> CsdMatrix {
        let n = self.count.max(1) as f64;
        let data = self
            .sum
            .chunks_exact(self.pairs)
            .zip(scale)
            .flat_map(|(acc, s)| acc.iter().map(move |v| v * (s / n)))
            .collect();
        CsdMatrix {
            channels: self.channels,
            pairs: self.pairs,
            data,
            freqs: freqs.to_vec(),
            segments: self.count,
        }
    }
}

/// The averaged cross-spectral density matrix of all channels, per bin.
#[derive(Debug, Clone)]
pub struct CsdMatrix {
    channels: usize,
    pairs: usize,
    data: Vec<Complex64>,
    pub freqs: Vec<f64>,
    pub segments: u64,
}

impl CsdMatrix {
    pub fn bins(&self) -> usize {
        self.freqs.len()
    }

    pub fn channels(&self) -> usize {
        self.channels
    }

    /// S_ab at bin k, unit^2/Hz.
    pub fn get(&self, k: usize, a: usize, b: usize) -> Complex64 {
        let row = &self.data[k * self.pairs..];
        if a <= b {
            row[pair_index(self.channels, a, b)]
        } else {
            row[pair_index(self.channels, b, a)].conj()
        }
    }

    /// The auto-spectrum (PSD) of channel a at bin k.
    pub fn psd(&self, k: usize, a: usize) -> f64 {
        self.get(k, a, a).re
    }
}

/// The rolling sum over the newest `capacity` segments: it keeps their
/// transforms (not their outer products, 10x smaller for nine channels) to
/// subtract each one as it leaves the window.
pub struct Rolling {
    capacity: usize,
    held: VecDeque<Vec<Complex64>>,
    sum: CsdSum,
}

impl Rolling {
    pub fn new(capacity: usize, bins: usize, channels: usize) -> Self {
        Self {
            capacity,
            held: VecDeque::with_capacity(capacity),
            sum: CsdSum::new(bins, channels),
        }
    }

    /// Adds a segment; returns the buffer of the one that left, for reuse.
    pub fn push(&mut self, spectrum: Vec<Complex64>) -> Option<Vec<Complex64>> {
        self.sum.add(&spectrum);
        self.held.push_back(spectrum);
        if self.held.len() > self.capacity {
            let old = self.held.pop_front().unwrap();
            self.sum.sub(&old);
            return Some(old);
        }
        None
    }

    pub fn capacity(&self) -> usize {
        self.capacity
    }

    pub fn sum(&self) -> &CsdSum {
        &self.sum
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

    #[test]
    fn linear_detrend_removes_a_line() {
        let mut x: Vec<f64> = (0..10).map(|i| 3.0 + 0.5 * i as f64).collect();
        detrend(Detrend::Linear, &mut x);
        assert!(x.iter().all(|v| v.abs() < 1e-12));
    }
}
