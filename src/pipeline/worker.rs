//! The spectral stage, on a thread of its own: the rolling, interval and
//! whole-record sums, and the estimates at every update. Apart from the
//! pipeline that feeds it, because what crosses between the two threads
//! (the work items, the transforms given back) is the whole of their
//! contract, and reads best on its own.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, SyncSender};

use crate::format::response::ChannelResponses;
use crate::pipeline::csd::{CsdMatrix, CsdSum};
use crate::pipeline::estimate::{Fit, Layout, estimate_density};
use crate::pipeline::presence::{Density, PartialDensity, PartialSums};
use crate::pipeline::rolling::Rolling;
use crate::pipeline::snapshot::{SensorPresence, Snapshot, SnapshotKind, SpectraEvery};
use crate::pipeline::spectra::{Spectrum, Transformer};
use crate::pipeline::spill::SpillAt;

/// What the worker is asked to do, in order.
pub(super) enum Work {
    /// A segment's transforms.
    Segment(Spectrum, Placed),
    /// A segment detrended and windowed, for the worker to transform: every
    /// other segment, so that both cores share the transforms.
    Prepared(Vec<f64>, Placed),
    Snapshot(Request),
}

/// Where a segment is: its first position, and its samples' place on
/// disk for a window there.
#[derive(Debug, Clone, Copy)]
pub(super) struct Placed {
    pub(super) start: i64,
    pub(super) spilled: Option<SpillAt>,
    /// The sensors it holds (see `Segment::mask`).
    pub(super) mask: u64,
}

/// A snapshot asked for, with what the pipeline knew when it asked.
#[derive(Debug, Clone)]
pub(super) struct Request {
    pub(super) start: i64,
    pub(super) end: i64,
    pub(super) kind: SnapshotKind,
    pub(super) segments_dropped: u64,
    pub(super) segments_transient: u64,
    pub(super) presence: Vec<SensorPresence>,
}

/// The spectral stage: rolling and cumulative sums, estimates.
pub(super) struct Worker {
    pub(super) rolling: Rolling,
    pub(super) layout: Layout,
    pub(super) wanted: Vec<usize>,
    pub(super) history_wanted: Vec<usize>,
    pub(super) scale: Vec<f64>,
    pub(super) freqs: Vec<f64>,
    /// Matrices handed out before: one nobody holds any more is refilled
    /// rather than allocating (and page-faulting) megabytes per update.
    pub(super) matrices: Vec<Arc<CsdMatrix>>,
    /// The same for the whole record's at every kept bin.
    pub(super) totals: Vec<Arc<CsdMatrix>>,
    pub(super) spectra_every: SpectraEvery,
    /// 1/H per channel and bin, when responses are removed.
    pub(super) responses: Option<ChannelResponses>,
    /// For the [`Work::Prepared`] segments.
    pub(super) transformer: Transformer,
    /// Transforms to write them into, from those the window gave back;
    /// at most `keep_spectra` (none when it is given no segments to
    /// transform).
    pub(super) spectra: Vec<Spectrum>,
    pub(super) keep_spectra: usize,
    /// The segments that lack a sensor, summed apart besides.
    pub(super) partial: PartialSums,
    pub(super) full: u64,
}

/// The channels between the pipeline and its worker.
pub(super) struct WorkerLinks {
    pub(super) work: Receiver<Work>,
    pub(super) done: SyncSender<Snapshot>,
    pub(super) spare: SyncSender<Spectrum>,
    pub(super) spare_prepared: SyncSender<Vec<f64>>,
    /// Work items sent and not yet done (see the pipeline's `backlog`).
    pub(super) backlog: Arc<AtomicUsize>,
}

impl Worker {
    pub(super) fn run(mut self, links: WorkerLinks) {
        for item in links.work.iter() {
            let go_on = self.handle(item, &links);
            links.backlog.fetch_sub(1, Ordering::Relaxed);
            if !go_on {
                return;
            }
        }
    }

    /// Does one work item; false once the pipeline is gone.
    fn handle(&mut self, item: Work, links: &WorkerLinks) -> bool {
        match item {
            Work::Segment(spectrum, placed) => self.push(spectrum, placed, &links.spare),
            Work::Prepared(mut prepared, placed) => {
                let mut spectrum = self.spectra.pop().unwrap_or_default();
                self.transformer
                    .transform_prepared(&mut prepared, &mut spectrum);
                let _ = links.spare_prepared.try_send(prepared);
                self.push(spectrum, placed, &links.spare);
            }
            Work::Snapshot(r) => {
                let (d, spectra, history) = match r.kind {
                    SnapshotKind::Interval => (self.interval_density(), None, true),
                    SnapshotKind::Rolling => {
                        let d = self.window_density();
                        let spectra = match self.spectra_every {
                            SpectraEvery::Update => self.total_density(),
                            SpectraEvery::End => None,
                        };
                        (d, spectra, false)
                    }
                    SnapshotKind::Cumulative => {
                        let d = self.final_density();
                        (d.clone(), Some(d), false)
                    }
                };
                let wanted = if history {
                    &self.history_wanted
                } else {
                    &self.wanted
                };
                let estimates = estimate_density(&d, &self.layout, wanted, Fit::Over(wanted));
                // The window's own oldest segment (the pipeline does not
                // keep the window's starts: a window on disk that had to
                // start again holds fewer than it sent).
                let start = match r.kind {
                    SnapshotKind::Rolling => self.rolling.oldest_start().unwrap_or(r.start),
                    _ => r.start,
                };
                let snap = Snapshot {
                    estimates,
                    spectra,
                    start,
                    end: r.end,
                    kind: r.kind,
                    segments_dropped: r.segments_dropped,
                    segments_transient: r.segments_transient,
                    presence: r.presence,
                };
                if links.done.send(snap).is_err() {
                    return false;
                }
            }
        }
        true
    }

    /// Adds a segment to the sums; the transforms given back are kept for
    /// the worker's own, or sent back for reuse.
    fn push(&mut self, spectrum: Spectrum, placed: Placed, spare: &SyncSender<Spectrum>) {
        if placed.mask != self.full {
            self.partial.add(placed.mask, &spectrum);
        }
        let given_back = self.rolling.push_at(spectrum, placed.start, placed.spilled);
        self.partial
            .note(placed.mask != self.full, self.rolling.window().count());
        if let Some(old) = given_back {
            if self.spectra.len() < self.keep_spectra {
                self.spectra.push(old);
            } else {
                let _ = spare.try_send(old);
            }
        }
    }

    /// The density of the segments since the last history interval, in
    /// the interval's own sums (at every bin they are tens of MB).
    fn interval_density(&mut self) -> Density {
        let sum = self.rolling.take_interval();
        let mut m = sum.into_density(&self.scale, &self.freqs);
        in_units(&mut m, &self.responses);
        let partial = self.partial.take_interval();
        self.with_partial(Arc::new(m), partial.iter().map(|(mask, s)| (*mask, s)))
    }

    /// `all` with the densities of the partial masks' sums `partial`.
    fn with_partial<'a>(
        &self,
        all: Arc<CsdMatrix>,
        partial: impl Iterator<Item = (u64, &'a CsdSum)>,
    ) -> Density {
        let partial = partial
            .filter(|(_, sum)| sum.count() > 0)
            .map(|(mask, sum)| {
                let mut m = sum.density(&self.scale, &self.freqs);
                in_units(&mut m, &self.responses);
                PartialDensity {
                    mask,
                    matrix: Arc::new(m),
                }
            })
            .collect();
        Density { all, partial }
    }

    /// The density of the rolling window.
    fn window_density(&mut self) -> Density {
        let sum = self.rolling.window();
        let all = refill(
            &mut self.matrices,
            3,
            sum,
            &self.scale,
            &self.freqs,
            &self.responses,
        );
        if !self.partial.window_is_partial() {
            return Density::whole(all);
        }
        let partial = self.partial.window();
        self.with_partial(all, partial.iter().map(|(mask, s)| (*mask, s)))
    }

    /// The density of the whole record, at its end (the last thing asked):
    /// made in the total's own memory once everything else is let go.
    fn final_density(&mut self) -> Density {
        let empty = Rolling::new(0, 0, 0, self.layout.channels());
        let total = std::mem::replace(&mut self.rolling, empty).into_total();
        self.matrices.clear();
        self.totals.clear();
        self.spectra.clear();
        let mut m = total.into_density(&self.scale, &self.freqs);
        in_units(&mut m, &self.responses);
        let totals = self.partial.totals();
        self.with_partial(Arc::new(m), totals.into_iter())
    }

    /// The density of the whole record so far at every kept bin; None when
    /// the spectra writer still holds both of the last two (it is behind,
    /// and would skip this version anyway): at long segments each is tens
    /// of MB.
    fn total_density(&mut self) -> Option<Density> {
        const MOST: usize = 2;
        let held = |m: &Arc<CsdMatrix>| Arc::strong_count(m) > 1;
        if self.totals.len() >= MOST && self.totals.iter().all(held) {
            return None;
        }
        let sum = self.rolling.total();
        let all = refill(
            &mut self.totals,
            MOST,
            sum,
            &self.scale,
            &self.freqs,
            &self.responses,
        );
        let totals = self.partial.totals();
        Some(self.with_partial(all, totals.into_iter()))
    }
}

/// Divides out the channels' responses, when removed (physical units).
fn in_units(m: &mut CsdMatrix, responses: &Option<ChannelResponses>) {
    if let Some(r) = responses {
        m.remove_response(&r.inverse);
    }
}

/// The density of `sum`, in a matrix of `pool` nobody holds any more, else
/// in a new one (kept in the pool while it holds fewer than `most`).
fn refill(
    pool: &mut Vec<Arc<CsdMatrix>>,
    most: usize,
    sum: &CsdSum,
    scale: &[f64],
    freqs: &[f64],
    responses: &Option<ChannelResponses>,
) -> Arc<CsdMatrix> {
    // The matrix written is the one returned: another thread may let go of
    // an older one between two looks at the pool, and that one holds the
    // previous density.
    for m in pool.iter_mut() {
        if let Some(free) = Arc::get_mut(m) {
            sum.density_into(scale, freqs, free);
            in_units(free, responses);
            return Arc::clone(m);
        }
    }
    let mut fresh = sum.density(scale, freqs);
    in_units(&mut fresh, responses);
    let m = Arc::new(fresh);
    if pool.len() < most {
        pool.push(Arc::clone(&m));
    }
    m
}
