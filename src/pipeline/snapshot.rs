//! What the pipeline hands its driver: a snapshot of the estimates over
//! some stretch of segments, and which snapshots carry the whole record's
//! spectra. Apart from the pipeline and its worker, which both need them,
//! so that neither imports the other for them.

use crate::pipeline::estimate::Estimates;
use crate::pipeline::presence::Density;
use crate::pipeline::segment::Gap;

/// An estimate and the stretch of data it covers.
#[derive(Debug, Clone)]
pub struct Snapshot {
    /// Estimated at the bins of the configured bands (see [`super::plan::band_bins`]).
    /// `estimates.matrix` holds the records' bins (see [`super::plan::record_bins`]),
    /// and every kept bin for the cumulative snapshot.
    pub estimates: Estimates,
    /// The whole record so far at every kept bin, for spectra.csv: on the
    /// cumulative snapshot, and on rolling ones with
    /// [`SpectraEvery::Update`] (unless the writer still holds the last).
    pub spectra: Option<Density>,
    /// Grid positions [start, end) covered by the averaged segments.
    pub start: i64,
    pub end: i64,
    pub kind: SnapshotKind,
    /// Segments dropped so far because they touched a gap.
    pub segments_dropped: u64,
    /// Segments left out as transients (`spectra.reject_transients`): so
    /// far, or in the interval for [`SnapshotKind::Interval`].
    pub segments_transient: u64,
    /// Per sensor of the layout, its segments and gaps so far, and whether
    /// it is out, as they were when the snapshot was asked for.
    pub presence: Vec<SensorPresence>,
}

/// One sensor's part in the segments so far.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SensorPresence {
    /// Segments cut with this sensor in them.
    pub segments_in: u64,
    /// Grid segments it is not in (its own gaps, and gaps of all).
    pub segments_missing: u64,
    /// Its newest gaps while others had data (positions), and how many
    /// older ones there were.
    pub gaps: Vec<Gap>,
    pub gaps_earlier: u64,
    /// Out now: why, and from which position.
    pub out: Option<(OutReason, i64)>,
}

/// Why a sensor is out of the newest segments.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutReason {
    /// Its data have a gap here (a recording's, or a board's lost frames).
    NoData,
    /// It has sent nothing for `daemon.max_stall_s` while the others did:
    /// left out, the others go on.
    Stalled,
    /// Its stream has ended.
    Ended,
}

impl OutReason {
    /// As records and views say it.
    pub fn as_str(self) -> &'static str {
        match self {
            OutReason::NoData => "no data",
            OutReason::Stalled => "stalled",
            OutReason::Ended => "ended",
        }
    }
}

/// What a snapshot averages.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SnapshotKind {
    /// The rolling window: a line of estimates.jsonl.
    Rolling,
    /// The segments of one `output.history_every_s` interval only: a line
    /// of noise-history.jsonl.
    Interval,
    /// Every segment since the start: the final record.
    Cumulative,
}

impl Snapshot {
    /// Since the start of the record.
    pub fn cumulative(&self) -> bool {
        self.kind == SnapshotKind::Cumulative
    }
}

/// Which snapshots carry the spectra at every kept bin (for spectra.csv,
/// which shows the whole record so far).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpectraEvery {
    /// Every update (the daemon, a replay at a set speed).
    Update,
    /// The final, cumulative snapshot only: a replay at full speed writes
    /// spectra.csv once, at the end.
    End,
}
