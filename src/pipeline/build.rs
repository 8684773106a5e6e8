//! How a pipeline is put together from a config: its layout and
//! transformer, the rolling window (in memory or on disk), the spectral
//! worker on its thread and the channels between the two; and put together
//! again without a sensor that was left out. Apart from what the pipeline
//! does once built (`mod.rs`), which reads best without it.

use std::collections::VecDeque;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::AtomicUsize;
use std::sync::mpsc::sync_channel;

use super::align::{AlignedChunk, Aligner, all_present};
use super::estimate::Layout;
use super::presence::{PartialSums, max_partial_masks};
use super::rolling::Rolling;
use super::segment::Segmenter;
use super::spectra::Transformer;
use super::spill::Recompute;
use super::transient::TransientGate;
use super::worker::{Worker, WorkerLinks};
use super::{Excluded, MAX_PREPARED_BYTES, Pipeline, SpectraEvery, plan, spill};
use crate::config::Config;
use crate::format::response::ChannelResponses;

impl Pipeline {
    /// The pipeline for `config`'s sensors, all of them active.
    pub(super) fn build(
        config: &Config,
        responses: Option<ChannelResponses>,
        spectra: SpectraEvery,
        window_dir: Option<PathBuf>,
    ) -> Self {
        let mut layout = Layout::new(config);
        if let Some(r) = &responses {
            for s in &mut layout.sensors {
                s.unit = r.unit.to_string();
            }
        }
        let channels = layout.channels();
        let sensor_channels: Vec<usize> = layout.sensors.iter().map(|s| s.channels.len()).collect();
        let s = &config.spectra;
        let grid = plan::spectra_grid(config);
        let mut transformer = Transformer::new(s, config.sample_rate_hz, channels, grid);
        if s.reject_transients {
            transformer.measure_energy();
        }
        let bins = transformer.bins();
        // The transforms, and so every sum and matrix, are at the grid's
        // bins: so are the responses.
        let responses = responses.map(|r| ChannelResponses {
            inverse: r.inverse.iter().map(|h| grid.sample(h)).collect(),
            quantity: r.quantity,
            unit: r.unit,
            valid_until: r.valid_until,
        });
        let long = s.segment_len * channels * 8 > MAX_PREPARED_BYTES;
        let (window_bins, capacity) = (plan::record_bins(config), s.average_segments);
        let spilled = match (&window_dir, plan::window_on_disk(config)) {
            (Some(dir), true) => match spill::create(dir, channels, s.segment_len, capacity) {
                Ok(made) => Some(made),
                Err(e) => {
                    tracing::warn!(
                        "the rolling window's samples cannot be kept in {}: {e}; the window holds {:.0} MB of copies in memory instead",
                        dir.display(),
                        plan::window_bytes(config).0 / 1e6
                    );
                    None
                }
            },
            _ => None,
        };
        let (spill, rolling) = match spilled {
            Some((writer, reader)) => {
                let recompute =
                    Recompute::new(reader, transformer.clone(), sensor_channels.clone());
                let rolling = Rolling::on_disk(capacity, window_bins, bins, channels, recompute);
                (Some(writer), rolling)
            }
            // The window at the bins records and history lines read: a
            // grid dense throughout need not make it so.
            None => (
                None,
                Rolling::with_precision(
                    capacity,
                    window_bins,
                    bins,
                    channels,
                    plan::window_in_f32(config),
                ),
            ),
        };
        let full = all_present(layout.sensors.len());
        let worker = Worker {
            rolling,
            layout: layout.clone(),
            wanted: plan::band_bins(config),
            history_wanted: plan::history_bins(config),
            scale: transformer.scale().to_vec(),
            freqs: transformer.freqs().to_vec(),
            matrices: Vec::new(),
            totals: Vec::new(),
            spectra_every: spectra,
            responses,
            transformer: transformer.clone(),
            spectra: Vec::new(),
            keep_spectra: if long { 0 } else { 2 },
            partial: PartialSums::new(full, window_bins.min(bins), channels),
            full,
        };
        // A few segments in flight keep both cores busy; more only costs
        // memory. Long segments are each megabytes and all transformed
        // here: one at a time is handed over, and the worker keeps none.
        let (work_tx, work_rx) = sync_channel(if long { 1 } else { 4 });
        let (done_tx, done_rx) = sync_channel(64);
        // A transform reused is one not allocated and page-faulted in again.
        let (spare_tx, spare_rx) = sync_channel(8);
        let (spare_prepared_tx, spare_prepared_rx) = sync_channel(4);
        let links = WorkerLinks {
            work: work_rx,
            done: done_tx,
            spare: spare_tx,
            spare_prepared: spare_prepared_tx,
            backlog: Arc::new(AtomicUsize::new(0)),
        };
        let backlog = Arc::clone(&links.backlog);
        let handle = std::thread::Builder::new()
            .name("huddle-spectra".into())
            .spawn(move || worker.run(links))
            .expect("the spectral worker thread starts");
        Self {
            aligner: Aligner::new(config),
            chunk: AlignedChunk::default(),
            segmenter: Segmenter::new(s.segment_len, s.overlap, &sensor_channels),
            transformer,
            first_segment: None,
            last_segment: None,
            update_every: ((s.update_every_s * config.sample_rate_hz).round() as i64).max(1),
            next_update: None,
            time_base: None,
            aligned_end: None,
            work: Some(work_tx),
            done: done_rx,
            spare: spare_rx,
            spare_prepared: spare_prepared_rx,
            backlog,
            worker: Some(handle),
            outstanding: 0,
            ready: VecDeque::new(),
            requested: 0,
            history_every: (config.output.history_every_s * config.sample_rate_hz).round() as i64,
            next_history: None,
            interval: None,
            transients_before_interval: 0,
            transients: s
                .reject_transients
                .then(|| TransientGate::new(s.transient_threshold_db, channels)),
            layout,
            config: config.clone(),
            full: config.clone(),
            active: (0..config.sensor.len()).collect(),
            excluded: Vec::new(),
            all_responses: None,
            spectra,
            window_dir,
            spill,
            masks_seen: Vec::new(),
            most_masks: max_partial_masks(sensor_channels.iter().sum::<usize>().pow(2) * bins * 8),
            full_mask: full,
            sensor_channels,
            absent: Vec::new(),
            segments_unsummed: 0,
        }
    }

    /// Leaves config sensor `sensor` out from now on: the estimates start
    /// again with the others (a window of mixed layouts would mean nothing).
    pub(super) fn exclude(&mut self, sensor: usize, reason: String) {
        let active: Vec<usize> = self
            .active
            .iter()
            .copied()
            .filter(|&s| s != sensor)
            .collect();
        let mut reduced = self.full.clone();
        reduced.sensor = active
            .iter()
            .map(|&s| self.full.sensor[s].clone())
            .collect();
        let responses = self.all_responses.as_ref().map(|r| {
            let mut offset = 0;
            let mut keep = Vec::new();
            for (i, s) in self.full.sensor.iter().enumerate() {
                if active.contains(&i) {
                    keep.extend(r.inverse[offset..offset + s.channels.len()].iter().cloned());
                }
                offset += s.channels.len();
            }
            ChannelResponses {
                inverse: keep,
                quantity: r.quantity,
                unit: r.unit,
                valid_until: r.valid_until.clone(),
            }
        });
        let mut fresh = Self::build(&reduced, responses, self.spectra, self.window_dir.clone());
        fresh.full = std::mem::replace(&mut self.full, reduced);
        fresh.active = active;
        fresh.all_responses = self.all_responses.take();
        fresh.excluded = std::mem::take(&mut self.excluded);
        fresh.excluded.push(Excluded {
            sensor: fresh.full.sensor[sensor].label().to_string(),
            reason,
        });
        // The old worker ends when its queue closes; what it still had to
        // say was about the old layout.
        *self = fresh;
    }
}
