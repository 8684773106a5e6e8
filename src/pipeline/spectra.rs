//! Spectra: each Welch segment is detrended, windowed and transformed (the
//! outer products of the transforms are summed in `csd`). f64 throughout:
//! at 80 dB SNR the noise is the difference of numbers 1e8 apart.
//!
//! Convention: `S_ab = E[X_a X_b*]`, one-sided, density scaling in
//! unit^2/Hz, i.e. `scipy.signal.csd(b, a, scaling="density")`
//! (scipy conjugates its first argument).

use std::sync::Arc;

use realfft::{RealFftPlanner, RealToComplex};
use rustfft::num_complex::Complex64;

use super::fastsum::sum_fast;
use crate::config::{Detrend, SpectraConfig, Window};
use crate::pipeline::segment::Segment;

/// The window's samples (periodic, as scipy's `get_window` makes them for
/// spectral analysis; the cosine taper as ObsPy makes it).
pub fn window(kind: Window, len: usize) -> Vec<f64> {
    if kind == Window::CosineTaper {
        return cosine_taper(len, 0.2);
    }
    let tau = 2.0 * std::f64::consts::PI;
    (0..len)
        .map(|i| {
            let x = tau * i as f64 / len as f64;
            match kind {
                Window::Hann => 0.5 - 0.5 * x.cos(),
                Window::Hamming => 0.54 - 0.46 * x.cos(),
                Window::Rectangular => 1.0,
                Window::CosineTaper => unreachable!("made above"),
            }
        })
        .collect()
}

/// ObsPy's `cosine_taper(n, p)` with its defaults (a half cosine, not
/// SAC's taper), index for index as `obspy.signal.invsim` makes it: zero
/// at both ends, rising over the first `round(n p / 2)` samples, falling
/// over the last as many, one between.
pub fn cosine_taper(n: usize, p: f64) -> Vec<f64> {
    let frac = if p == 0.0 || p == 1.0 {
        (n as f64 * p / 2.0) as i64
    } else {
        (n as f64 * p / 2.0 + 0.5) as i64
    };
    let n_i = n as i64;
    let (i1, mut i2, mut i3, i4) = (0i64, frac - 1, n_i - frac, n_i - 1);
    if i1 == i2 {
        i2 += 1;
    }
    if i3 == i4 {
        i3 -= 1;
    }
    let pi = std::f64::consts::PI;
    let mut w = vec![0.0; n];
    let mut set = |from: i64, to: i64, f: &dyn Fn(i64) -> f64| {
        for i in from.max(0)..to.min(n_i) {
            w[i as usize] = f(i);
        }
    };
    set(i1, i2 + 1, &|i| {
        0.5 * (1.0 - (pi * (i - i1) as f64 / (i2 - i1) as f64).cos())
    });
    set(i2 + 1, i3, &|_| 1.0);
    set(i3, i4 + 1, &|i| {
        0.5 * (1.0 + (pi * (i3 - i) as f64 / (i4 - i3) as f64).cos())
    });
    w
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

/// One segment's transforms: channel-major, real and imaginary parts apart
/// (`re[c * bins + k]`), so the accumulation loops run over contiguous f64.
#[derive(Debug, Clone, Default)]
pub struct Spectrum {
    pub re: Vec<f64>,
    pub im: Vec<f64>,
}

impl Spectrum {
    /// The first `bins` bins of each of `channels` channels, into `out`.
    pub fn narrow_into(&self, channels: usize, bins: usize, out: &mut Spectrum) {
        let stride = self.re.len() / channels;
        out.re.clear();
        out.im.clear();
        // Exactly: grown by doubling, a window of copies would take twice
        // the memory it needs.
        out.re.reserve_exact(channels * bins);
        out.im.reserve_exact(channels * bins);
        for a in 0..channels {
            let (re, im) = channel_bins(self, a, stride, 0, bins);
            out.re.extend_from_slice(re);
            out.im.extend_from_slice(im);
        }
    }
}

/// Turns segments into per-bin transforms of every channel.
pub struct Transformer {
    channels: usize,
    window: Vec<f64>,
    detrend: Detrend,
    fft: Arc<dyn RealToComplex<f64>>,
    /// Prepared channels, reused.
    prepared: Vec<f64>,
    output: Vec<Complex64>,
    scratch: Vec<Complex64>,
    /// Density scale per bin of the grid: 1 / (fs sum w^2), doubled
    /// except DC and Nyquist.
    scale: Vec<f64>,
    freqs: Vec<f64>,
    grid: SpectraGrid,
    /// Per channel, the last transform's energy (see [`Self::measure_energy`]).
    energy: Option<Vec<f64>>,
}

impl Transformer {
    /// Transforms keeping the bins of `grid` (from DC; at most all of
    /// them): what the sums and outputs need, so that long segments with
    /// low bands cost only their bins' memory.
    pub fn new(
        spectra: &SpectraConfig,
        sample_rate_hz: f64,
        channels: usize,
        grid: SpectraGrid,
    ) -> Self {
        let len = spectra.segment_len;
        let window = window(spectra.window, len);
        let fft = RealFftPlanner::<f64>::new().plan_fft_forward(len);
        let all = len / 2 + 1;
        let grid = SpectraGrid::new(grid.dense.min(all), grid.kept.min(all), grid.step);
        let u: f64 = window.iter().map(|w| w * w).sum();
        let scale = grid
            .bins()
            .map(|k| {
                let edge = k == 0 || (len % 2 == 0 && k == len / 2);
                (if edge { 1.0 } else { 2.0 }) / (sample_rate_hz * u)
            })
            .collect();
        Self {
            channels,
            prepared: Vec::new(),
            output: fft.make_output_vec(),
            scratch: fft.make_scratch_vec(),
            fft,
            window,
            detrend: spectra.detrend,
            scale,
            freqs: grid
                .bins()
                .map(|k| k as f64 * sample_rate_hz / len as f64)
                .collect(),
            grid,
            energy: None,
        }
    }

    /// Each channel's energy over every kept bin but DC (its grid's or
    /// not), measured at each transform from now on: what the transient
    /// gate compares.
    pub fn measure_energy(&mut self) {
        self.energy = Some(vec![0.0; self.channels]);
    }

    /// The energies of the last transform, if measured.
    pub fn energy(&self) -> Option<&[f64]> {
        self.energy.as_deref()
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

    /// Transforms every channel of a segment into `out`, a channel at a
    /// time (one channel's buffer, not the segment's).
    pub fn transform(&mut self, seg: &Segment, out: &mut Spectrum) {
        let len = self.window.len();
        let mut prepared = std::mem::take(&mut self.prepared);
        prepared.resize(len, 0.0);
        self.size(out);
        for ch in 0..self.channels {
            self.prepare_channel(seg, ch, &mut prepared);
            self.transform_channel(&mut prepared, ch, out);
        }
        self.prepared = prepared;
    }

    /// Detrends and windows every channel of a segment into `out`
    /// (channel-major, `segment_len` per channel): all [`Self::transform_prepared`]
    /// needs, so that another thread can take the transform over.
    pub fn prepare(&self, seg: &Segment, out: &mut Vec<f64>) {
        let len = self.window.len();
        out.resize(len * self.channels, 0.0);
        for (ch, input) in out.chunks_exact_mut(len).enumerate() {
            self.prepare_channel(seg, ch, input);
        }
    }

    /// Detrends and windows channel `ch` of a segment into `input`
    /// (compiled for AVX2 where the CPU has it: the same operations on
    /// each sample, twice as wide).
    fn prepare_channel(&self, seg: &Segment, ch: usize, input: &mut [f64]) {
        // A sensor out of the segment: its channels' transforms are zeros,
        // which add nothing to any sum.
        if seg.is_absent(ch) {
            input.fill(0.0);
            return;
        }
        #[cfg(target_arch = "x86_64")]
        if wide_simd() {
            #[target_feature(enable = "avx2,fma")]
            fn wide(t: &Transformer, seg: &Segment, ch: usize, input: &mut [f64]) {
                t.prepare_channel_kernel(seg, ch, input)
            }
            // SAFETY: wide_simd() checked that the CPU has AVX2 and FMA.
            return unsafe { wide(self, seg, ch, input) };
        }
        self.prepare_channel_kernel(seg, ch, input)
    }

    #[inline(always)]
    fn prepare_channel_kernel(&self, seg: &Segment, ch: usize, input: &mut [f64]) {
        let len = self.window.len();
        let (older, newer) = seg.channel(ch);
        debug_assert_eq!(older.len() + newer.len(), len);
        if self.detrend == Detrend::Linear {
            input[..older.len()].copy_from_slice(older);
            input[older.len()..].copy_from_slice(newer);
            detrend(Detrend::Linear, input);
            for (v, w) in input.iter_mut().zip(&self.window) {
                *v *= w;
            }
        } else {
            // Mean removal and window in the one pass that copies.
            let mean = match self.detrend {
                Detrend::Mean => (sum_fast(older) + sum_fast(newer)) / len as f64,
                _ => 0.0,
            };
            let (head, tail) = input.split_at_mut(older.len());
            let (w_head, w_tail) = self.window.split_at(older.len());
            for (part, (src, w)) in [(head, (older, w_head)), (tail, (newer, w_tail))] {
                for ((v, x), w) in part.iter_mut().zip(src).zip(w) {
                    *v = (x - mean) * w;
                }
            }
        }
    }

    /// Transforms prepared channels (see [`Self::prepare`]; they are used
    /// as scratch) into `out`.
    pub fn transform_prepared(&mut self, prepared: &mut [f64], out: &mut Spectrum) {
        let len = self.window.len();
        self.size(out);
        for (ch, input) in prepared.chunks_exact_mut(len).enumerate() {
            self.transform_channel(input, ch, out);
        }
    }

    fn size(&self, out: &mut Spectrum) {
        let n = self.bins() * self.channels;
        out.re.resize(n, 0.0);
        out.im.resize(n, 0.0);
    }

    /// Transforms one prepared channel (used as scratch) into channel `ch`
    /// of `out`, at the grid's bins.
    fn transform_channel(&mut self, input: &mut [f64], ch: usize, out: &mut Spectrum) {
        let bins = self.bins();
        self.fft
            .process_with_scratch(input, &mut self.output, &mut self.scratch)
            .expect("buffers are sized by the plan");
        let re = &mut out.re[ch * bins..(ch + 1) * bins];
        let im = &mut out.im[ch * bins..(ch + 1) * bins];
        let energy = self.energy.as_mut().map(|e| &mut e[ch]);
        keep_bins(self.grid, &self.output, re, im, energy)
    }
}

dispatch!(
    /// [`keep_bins_kernel`], compiled for AVX2 where the CPU has it.
    keep_bins,
    keep_bins_wide,
    keep_bins_kernel,
    (
        grid: SpectraGrid,
        x: &[Complex64],
        re: &mut [f64],
        im: &mut [f64],
        energy: Option<&mut f64>
    )
);

/// The grid's bins of a transform `x`, split into their real and
/// imaginary parts; and its energy over every kept bin but DC, if asked.
#[inline(always)]
fn keep_bins_kernel(
    grid: SpectraGrid,
    x: &[Complex64],
    re: &mut [f64],
    im: &mut [f64],
    energy: Option<&mut f64>,
) {
    let SpectraGrid { dense, step, kept } = grid;
    let kept_bins = &x[..kept];
    // Contiguous bins in a loop that vectorises: a chained or
    // `step_by` iterator was a branch or a division per bin.
    let contiguous = if step == 1 { kept } else { dense };
    let (re_dense, re_stepped) = re.split_at_mut(contiguous);
    let (im_dense, im_stepped) = im.split_at_mut(contiguous);
    for ((r, i), x) in re_dense
        .iter_mut()
        .zip(im_dense)
        .zip(&kept_bins[..contiguous])
    {
        *r = x.re;
        *i = x.im;
    }
    let stepped = kept_bins[contiguous..].iter().step_by(step);
    for ((r, i), x) in re_stepped.iter_mut().zip(im_stepped).zip(stepped) {
        *r = x.re;
        *i = x.im;
    }
    if let Some(energy) = energy {
        *energy = kept_bins[1..]
            .iter()
            .map(|x| x.re * x.re + x.im * x.im)
            .sum();
    }
}

impl Clone for Transformer {
    /// Another transformer with the same plan, and buffers of its own.
    fn clone(&self) -> Self {
        Self {
            channels: self.channels,
            window: self.window.clone(),
            detrend: self.detrend,
            fft: Arc::clone(&self.fft),
            prepared: Vec::new(),
            output: self.fft.make_output_vec(),
            scratch: self.fft.make_scratch_vec(),
            scale: self.scale.clone(),
            freqs: self.freqs.clone(),
            grid: self.grid,
            energy: self.energy.clone(),
        }
    }
}

/// Whether to run the accumulation kernels compiled for AVX2 and FMA: they
/// are most of the work and vectorise twice as wide (checked once).
pub(crate) fn wide_simd() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        static WIDE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
        *WIDE.get_or_init(|| {
            std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")
        })
    }
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// Defines `$name` (with the doc comments given), which runs the
/// `#[inline(always)]` kernel `$kernel` compiled for AVX2+FMA when the CPU
/// has them, else for the baseline: the same operations either way, so
/// the same bits. Used here and by the estimators' four-lane kernels.
macro_rules! dispatch {
    ($(#[$doc:meta])* $name:ident, $wide:ident, $kernel:ident, ($($arg:ident: $ty:ty),*) $(-> $ret:ty)?) => {
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = "avx2,fma")]
        #[allow(clippy::too_many_arguments)]
        fn $wide($($arg: $ty),*) $(-> $ret)? {
            $kernel($($arg),*)
        }

        $(#[$doc])*
        #[allow(clippy::too_many_arguments)]
        pub(super) fn $name($($arg: $ty),*) $(-> $ret)? {
            #[cfg(target_arch = "x86_64")]
            if $crate::pipeline::spectra::wide_simd() {
                // SAFETY: wide_simd() checked that the CPU has AVX2 and FMA.
                return unsafe { $wide($($arg),*) };
            }
            $kernel($($arg),*)
        }
    };
}
pub(crate) use dispatch;

/// Channel `a`'s bins `from..to` of `x`, whose channels are `stride` bins
/// apart (a sum may cover fewer bins than the transforms keep).
#[inline(always)]
pub(super) fn channel_bins(
    x: &Spectrum,
    a: usize,
    stride: usize,
    from: usize,
    to: usize,
) -> (&[f64], &[f64]) {
    let r = a * stride + from..a * stride + to;
    (&x.re[r.clone()], &x.im[r])
}

/// The bins the transforms keep, the whole record is summed at, and
/// spectra.csv shows: every bin below `dense` (the rolling window's, where
/// the records are), then every `step`-th bin from `dense` up to the
/// `kept` ones. The transformer keeps these bins alone, so that what is
/// summed and handed between threads downstream is this grid's entries.
///
/// Long segments give far more bins above the bands than any plot of a
/// noise floor can use (65536 samples at 1 kHz: 29,000 bins from 50 to
/// 500 Hz), and at every one the whole record's sums alone take 24 MB for
/// nine channels, the daemon's copies for spectra.csv as much again each.
/// Every value on the grid is the very one a sum at every bin gives there.
/// (In flight, a transform of every bin was 4.7 MB at 65536 samples; one
/// of the grid is 1.2 MB.)
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SpectraGrid {
    pub dense: usize,
    pub step: usize,
    pub kept: usize,
}

/// spectra.csv's rows per octave just above the records' bins, at least,
/// when the step is not given (and more at higher octaves).
pub const SPECTRA_ROWS_PER_OCTAVE: usize = 512;

impl SpectraGrid {
    /// The grid for records up to bin `records` (exclusive) of `kept`
    /// bins: dense throughout where the records take more than half of
    /// them, as a stepped tail would then save less than it costs in rows.
    pub fn new(records: usize, kept: usize, step: usize) -> Self {
        let dense = if 2 * records > kept { kept } else { records };
        let step = if dense >= kept { 1 } else { step.max(1) };
        Self { dense, step, kept }
    }

    /// The step that keeps [`SPECTRA_ROWS_PER_OCTAVE`] rows per octave at
    /// the records' top (bin `records - 1`): 1 up to segments of about
    /// 16384 samples at 1 kHz with bands to 50 Hz.
    pub fn default_step(records: usize) -> usize {
        (records.saturating_sub(1) / SPECTRA_ROWS_PER_OCTAVE).max(1)
    }

    /// How many bins the grid has.
    pub fn len(&self) -> usize {
        self.dense + (self.kept - self.dense).div_ceil(self.step)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The FFT bin of each of the grid's entries, in order.
    pub fn bins(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.dense).chain((self.dense..self.kept).step_by(self.step))
    }

    /// `values` (one per kept bin) at the grid's bins.
    pub fn sample<T: Copy>(&self, values: &[T]) -> Vec<T> {
        self.bins().map(|k| values[k]).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `obspy.signal.invsim.cosine_taper(n, 0.2)`, ObsPy 1.5.2.
    #[test]
    fn the_cosine_taper_is_obspys() {
        let rising = [
            0.0,
            0.030153689607045786,
            0.116977778440511,
            0.24999999999999994,
            0.4131759111665348,
            0.5868240888334652,
            0.7499999999999999,
            0.883022221559489,
            0.9698463103929542,
        ];
        let w = cosine_taper(100, 0.2);
        for (i, want) in rising.iter().enumerate() {
            assert!((w[i] - want).abs() < 1e-15, "{i}: {} {want}", w[i]);
            assert!(
                (w[99 - i] - want).abs() < 1e-15,
                "{}: {}",
                99 - i,
                w[99 - i]
            );
        }
        assert!(w[9..91].iter().all(|&x| x == 1.0));
        let short = cosine_taper(16, 0.2);
        assert_eq!(
            (short[0], short[1], short[14], short[15]),
            (0.0, 1.0, 1.0, 0.0)
        );
        assert_eq!(window(Window::CosineTaper, 100), w);
    }

    /// A transformer on a stepped grid keeps the very values of the every-bin
    /// transform at the grid's bins, with their frequencies and scales.
    #[test]
    fn a_grid_transform_is_the_full_one_at_the_grids_bins() {
        let config = SpectraConfig {
            segment_len: 64,
            ..SpectraConfig::default()
        };
        let (channels, kept) = (2, 33);
        let input: Vec<f64> = (0..64 * channels)
            .map(|i| ((i * 7919) % 101) as f64 - 50.0)
            .collect();
        let run = |grid: SpectraGrid| {
            let mut t = Transformer::new(&config, 100.0, channels, grid);
            let mut out = Spectrum::default();
            t.transform_prepared(&mut input.clone(), &mut out);
            (t.freqs().to_vec(), t.scale().to_vec(), out)
        };
        let (f_all, s_all, all) = run(SpectraGrid::new(kept, kept, 1));
        for step in [1, 2, 5, 40] {
            let grid = SpectraGrid::new(6, kept, step);
            let (f, s, x) = run(grid);
            let at: Vec<usize> = grid.bins().collect();
            assert_eq!(at.len(), grid.len());
            assert_eq!(f, at.iter().map(|&k| f_all[k]).collect::<Vec<_>>());
            assert_eq!(s, at.iter().map(|&k| s_all[k]).collect::<Vec<_>>());
            for c in 0..channels {
                for (j, &k) in at.iter().enumerate() {
                    assert_eq!(x.re[c * at.len() + j], all.re[c * kept + k], "step {step}");
                    assert_eq!(x.im[c * at.len() + j], all.im[c * kept + k], "step {step}");
                }
            }
        }
    }

    #[test]
    fn the_default_grid_keeps_512_rows_per_octave_above_the_records() {
        // 65536 samples at 1 kHz, records to 50 Hz (bin 3277): every 6th
        // bin above, 0.092 Hz apart, 50 / 0.092 = 546 rows per octave.
        let grid = SpectraGrid::new(3278, 32769, SpectraGrid::default_step(3278));
        assert_eq!((grid.dense, grid.step), (3278, 6));
        assert_eq!(grid.len(), 3278 + 4916);
        assert_eq!(grid.bins().last(), Some(3278 + 4915 * 6));
        // 16384 samples: every bin.
        assert_eq!(SpectraGrid::default_step(820), 1);
        // A window over most bins covers every one, and so does the grid.
        let wide = SpectraGrid::new(1500, 2049, 6);
        assert_eq!((wide.dense, wide.step, wide.len()), (2049, 1, 2049));
    }

    #[test]
    fn linear_detrend_removes_a_line() {
        let mut x: Vec<f64> = (0..10).map(|i| 3.0 + 0.5 * i as f64).collect();
        detrend(Detrend::Linear, &mut x);
        assert!(x.iter().all(|v| v.abs() < 1e-12));
    }
}
