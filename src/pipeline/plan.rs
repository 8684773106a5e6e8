//! What a config costs the pipeline, derived here rather than in the
//! config (which is plain data): which FFT bins the records, the history
//! and spectra.csv use, and the memory the spectra will take. `check-config`
//! asks these, as the pipeline itself does.

use crate::config::{AUTO_DISK_WINDOW_BYTES, Config, WindowStore};
use crate::pipeline::rolling::Rolling;
use crate::pipeline::spectra::SpectraGrid;
use crate::pipeline::spill;

/// FFT bins inside any configured band (DC excluded): what records report.
pub fn band_bins(config: &Config) -> Vec<usize> {
    let len = config.spectra.segment_len;
    (1..=len / 2)
        .filter(|&k| {
            let f = k as f64 * config.sample_rate_hz / len as f64;
            config
                .output
                .bands_hz
                .iter()
                .any(|&[lo, hi]| f >= lo && f <= hi)
        })
        .collect()
}

/// Every bin from the lowest band's start to the highest band's end: what
/// a history line estimates, for its spectra over the whole range.
pub fn history_bins(config: &Config) -> Vec<usize> {
    let bands = &config.output.bands_hz;
    let lo = bands.iter().map(|b| b[0]).fold(f64::INFINITY, f64::min);
    let hi = bands.iter().map(|b| b[1]).fold(0.0, f64::max);
    let len = config.spectra.segment_len;
    (1..=len / 2)
        .filter(|&k| {
            let f = k as f64 * config.sample_rate_hz / len as f64;
            f >= lo && f <= hi
        })
        .collect()
}

/// The bins records and history lines read, from DC: up to the highest
/// band's top.
pub fn record_bins(config: &Config) -> usize {
    let band = band_bins(config).last().copied();
    let history = history_bins(config).last().copied();
    band.max(history).map_or(1, |k| k + 1)
}

/// The FFT bins the spectra keep, from DC: up to `spectra_max_hz` or the
/// highest band's top, whichever is higher (all of them without
/// `spectra_max_hz`). Records and history use bins within the bands.
pub fn kept_bins(config: &Config) -> usize {
    let len = config.spectra.segment_len;
    let all = len / 2 + 1;
    let Some(max) = config.output.spectra_max_hz else {
        return all;
    };
    let top = config
        .output
        .bands_hz
        .iter()
        .map(|b| b[1])
        .fold(max, f64::max);
    ((top * len as f64 / config.sample_rate_hz).floor() as usize + 1).min(all)
}

/// The bins the whole record is summed at, and spectra.csv shows: see
/// [`SpectraGrid`].
pub fn spectra_grid(config: &Config) -> SpectraGrid {
    let records = record_bins(config);
    let kept = kept_bins(config);
    let step = config
        .output
        .spectra_step
        .unwrap_or_else(|| SpectraGrid::default_step(records));
    SpectraGrid::new(records, kept, step)
}

/// Bytes the rolling window's transforms of the records' bins take, and
/// bytes of the whole record's sums (at the bins of [`spectra_grid`]).
pub fn window_bytes(config: &Config) -> (f64, f64) {
    let (window, total) = window_bytes_in_memory(config);
    (if window_on_disk(config) { 0.0 } else { window }, total)
}

/// [`window_bytes`] for the window held in memory.
fn window_bytes_in_memory(config: &Config) -> (f64, f64) {
    let channels: usize = config.sensor.iter().map(|s| s.channels.len()).sum();
    let grid = spectra_grid(config);
    let (window, total) = Rolling::footprint(
        config.spectra.average_segments,
        record_bins(config),
        grid.len(),
        channels,
        window_in_f32(config),
    );
    (window as f64, total as f64)
}

/// Whether the rolling window keeps its segments' samples on disk, in the
/// output directory, rather than copies of their transforms in memory
/// (`spectra.window_store`): asked, or, by default, when the copies
/// would take more than [`AUTO_DISK_WINDOW_BYTES`] in f64.
pub fn window_on_disk(config: &Config) -> bool {
    match config.spectra.window_store {
        WindowStore::Memory => false,
        WindowStore::Disk => true,
        WindowStore::Auto => {
            !window_in_f32(config) && window_bytes_in_memory(config).0 > AUTO_DISK_WINDOW_BYTES
        }
    }
}

/// Bytes a window on disk takes there, at most (see [`spill::ring_bytes`]).
pub fn window_disk_bytes(config: &Config) -> f64 {
    let channels: usize = config.sensor.iter().map(|s| s.channels.len()).sum();
    spill::ring_bytes(
        config.spectra.average_segments,
        config.spectra.segment_len,
        channels,
    ) as f64
}

/// Whether the rolling window holds its copies in f32.
pub fn window_in_f32(config: &Config) -> bool {
    config.spectra.window_precision == crate::config::WindowPrecision::F32
}

/// Bytes the spectra take at once: the window and the whole record's
/// sums, plus what is in flight (measured: two transforms, and the
/// segmenter's samples).
fn spectra_bytes(c: &Config) -> f64 {
    let (window, total) = window_bytes(c);
    let channels: usize = c.sensor.iter().map(|s| s.channels.len()).sum();
    let in_flight = (2 * spectra_grid(c).len() * 16 + c.spectra.segment_len * 8) * channels;
    window + total + in_flight as f64
}

/// What `check-config` can foresee of the memory: spectra over 80 MB, with
/// what `output.spectra_max_hz` or the default `spectra_step` would keep.
pub fn memory_warnings(config: &Config) -> Vec<String> {
    let mut out = Vec::new();
    let top = config
        .output
        .bands_hz
        .iter()
        .map(|b| b[1])
        .fold(0.0, f64::max);
    if spectra_bytes(config) > 80e6 && config.output.spectra_max_hz.is_none() {
        let mut cut = config.clone();
        cut.output.spectra_max_hz = Some(top);
        let mut stepped = config.clone();
        stepped.output.spectra_step = None;
        let step = spectra_grid(&stepped).step;
        let default_step = if step > spectra_grid(config).step {
            format!(
                "; the default output.spectra_step ({step}) keeps {:.0} MB",
                spectra_bytes(&stepped) / 1e6
            )
        } else {
            String::new()
        };
        out.push(format!(
            "the spectra take about {:.0} MB (the rolling window, the whole record's sums and the transforms in flight; the process takes some 10 to 20 MB more); output.spectra_max_hz = {top} (the bands' top) keeps {:.0} MB, with the same records{default_step}",
            spectra_bytes(config) / 1e6,
            spectra_bytes(&cut) / 1e6
        ));
    }
    let (window, _) = window_bytes(config);
    if spectra_bytes(config) > 80e6 && window > 40e6 && !window_in_f32(config) {
        let mut f32 = config.clone();
        f32.spectra.window_precision = crate::config::WindowPrecision::F32;
        out.push(format!(
            "the rolling window holds {:.0} MB; spectra.window_store = \"disk\" keeps its samples on disk instead, with the same outputs; spectra.window_precision = \"f32\" halves it, to {:.0} MB, and moves the rolling records' multi-axis floors by about 1e-5 of themselves at SNRs near 60 dB and 6e-4 near 90 dB, their 90 % bounds more (see docs/performance.md; spectra.csv is unchanged)",
            window / 1e6,
            window_bytes(&f32).0 / 1e6
        ));
    }
    out
}
