//! A live link, board or SeedLink station, as the rest of the daemon sees
//! it: its state and health ([`LinkHealth`], shared under a mutex with the
//! task that reads it), and its feed, the bounded queue of blocks between
//! that task and the pipeline. The pipeline's end of a feed is a
//! [`LiveFeed`], a [`Source`] like any recording's, so that replay and the
//! daemon drive the pipeline the same way. A link never waits on the
//! feed: a full queue costs counted loss, never a stalled read.

use std::sync::mpsc::{Receiver, SyncSender, TryRecvError, sync_channel};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use serde::Serialize;

use super::{Next, Source};
use crate::error::Result;
use crate::format::wire::{Block, StreamCounters};

/// A live board's link: its state and what could not keep up.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct LinkHealth {
    pub state: LinkState,
    /// Times the port was opened again after being lost.
    pub reconnects: u64,
    /// Failed attempts to open the port.
    pub open_failures: u64,
    /// Bytes read but not recorded (recorder queue full or disk failing).
    pub bytes_not_recorded: u64,
    /// Blocks decoded but not processed (processing queue full).
    pub blocks_not_processed: u64,
    /// Blocks decoded but not archived as miniSEED (archive queue full or
    /// disk failing), with `daemon.mseed_dir`.
    pub blocks_not_archived: u64,
    /// SeedLink records set aside for a time far from now (more than
    /// [`FUTURE_LIMIT_NS`] ahead of the host's clock): they neither move
    /// the station's clock nor its saved state.
    pub records_quarantined: u64,
    /// SeedLink samples given up because another channel of the sensor
    /// sent nothing for longer than `daemon.max_stall_s` while they waited
    /// (a gap of the sensor, counted in `gap_samples` too).
    pub unmerged_samples: u64,
    /// While the link is not up: why its last open failed or it dropped,
    /// and when (UTC) it is tried again.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub last_error: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub next_retry: Option<String>,
}

/// How far ahead of the host's clock a live record's time may be: a
/// digitizer's clock may be off by seconds, a GPS week rollover or a
/// corrupt header by years.
pub const FUTURE_LIMIT_NS: i64 = 3_600_000_000_000;

/// Nanoseconds since 1970 by the host's clock.
pub fn now_ns() -> i64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos() as i64)
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum LinkState {
    /// Not opened yet, or being reopened.
    #[default]
    Connecting,
    Up,
    /// Lost or cannot be opened: retrying with backoff.
    Down,
}

impl std::fmt::Display for LinkState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            LinkState::Connecting => "connecting",
            LinkState::Up => "up",
            LinkState::Down => "down",
        })
    }
}

pub const BACKOFF_START: Duration = Duration::from_millis(500);
pub const BACKOFF_MAX: Duration = Duration::from_secs(30);

/// What the other threads see of a board.
#[derive(Debug, Default)]
pub struct BoardStatus {
    pub link: LinkHealth,
    pub counters: StreamCounters,
}

pub type SharedStatus = Arc<Mutex<BoardStatus>>;

/// A link's life as the health figures show it, for boards and SeedLink
/// stations alike: its state, failed opens, reconnects. It also tells a
/// steady link from one that drops soon after every open with nothing
/// delivered (a server that accepts and hangs up, a port that opens and
/// ends): such flapping backs off as failed opens do, and is logged at 1,
/// 2, 4, 8 ... drops in a row, not twice a second for good.
pub struct LinkLife {
    status: SharedStatus,
    ever_up: bool,
    connected_at: Option<std::time::Instant>,
    delivered: bool,
    flaps: u64,
}

/// A link up for less than this, with nothing delivered, when it drops
/// has flapped.
pub const STEADY: Duration = Duration::from_secs(10);

/// What to do about a link that dropped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dropped {
    /// Drops in a row, each within [`STEADY`] of its open (0: it was steady).
    pub flaps: u64,
    /// Whether to log this one.
    pub log: bool,
}

impl LinkLife {
    pub fn new(status: SharedStatus) -> Self {
        Self {
            status,
            ever_up: false,
            connected_at: None,
            delivered: false,
            flaps: 0,
        }
    }

    /// Sets the state; true if it changed.
    pub fn set(&self, state: LinkState) -> bool {
        let mut s = self.status.lock().unwrap();
        let changed = s.link.state != state;
        s.link.state = state;
        changed
    }

    /// An open that failed (`why`), tried again in `retry_in`; true if the
    /// link just went down (log it once).
    pub fn open_failed(&self, why: &str, retry_in: Duration) -> bool {
        {
            let mut s = self.status.lock().unwrap();
            s.link.open_failures += 1;
            s.link.last_error = Some(why.to_string());
        }
        self.retry_in(retry_in);
        self.set(LinkState::Down)
    }

    /// The next open is in `pause`: shown as `next_retry`.
    pub fn retry_in(&self, pause: Duration) {
        let at = now_ns().saturating_add(pause.as_nanos().min(i64::MAX as u128) as i64);
        self.status.lock().unwrap().link.next_retry = Some(crate::time::utc(at));
    }

    /// An open that worked (a reconnect, after the first); true if it is
    /// worth logging (not one more open of a flapping link).
    pub fn connected(&mut self) -> bool {
        if std::mem::replace(&mut self.ever_up, true) {
            self.status.lock().unwrap().link.reconnects += 1;
        }
        self.connected_at = Some(std::time::Instant::now());
        self.delivered = false;
        {
            let mut s = self.status.lock().unwrap();
            s.link.last_error = None;
            s.link.next_retry = None;
        }
        self.set(LinkState::Up);
        self.flaps == 0
    }

    /// The open link delivered data: whenever it drops, it was no flap.
    pub fn delivered(&mut self) {
        self.delivered = true;
    }

    /// The link dropped after an open, for `why`.
    pub fn dropped(&mut self, why: &str) -> Dropped {
        self.status.lock().unwrap().link.last_error = Some(why.to_string());
        self.set(LinkState::Down);
        let steady = self.delivered
            || self
                .connected_at
                .take()
                .is_none_or(|t| t.elapsed() >= STEADY);
        self.flaps = if steady { 0 } else { self.flaps + 1 };
        Dropped {
            flaps: self.flaps,
            log: self.flaps.is_power_of_two() || self.flaps == 0,
        }
    }
}

impl Dropped {
    /// The pause before the next open, and the backoff after it: a steady
    /// link reopens at once, a flapping one backs off as failed opens do.
    pub fn pause(&self, backoff: &mut Duration) -> Duration {
        if self.flaps == 0 {
            *backoff = BACKOFF_START;
            return BACKOFF_START;
        }
        let now = *backoff;
        *backoff = (*backoff * 2).min(BACKOFF_MAX);
        now
    }

    /// What a log line adds about flapping.
    pub fn note(&self) -> String {
        match self.flaps {
            0 => String::new(),
            n => format!(
                " (it has dropped within {}s of opening {n} times in a row; backing off, logged again at {} drops)",
                STEADY.as_secs(),
                2 * n
            ),
        }
    }
}

/// A decoded block of board `sensor`, for the pipeline.
pub struct SensorBlock {
    pub sensor: usize,
    pub block: Block,
}

/// The daemon's wake-up: every link of a group rings it after handing a
/// block on, and the processor waits on it between ticks. One pending ring
/// is enough, so it never fills.
#[derive(Clone)]
pub struct Doorbell(SyncSender<()>);

/// The processor's side of the [`Doorbell`].
pub struct Bell(Receiver<()>);

/// A group's doorbell and the processor's side of it.
pub fn doorbell() -> (Doorbell, Bell) {
    let (tx, rx) = sync_channel(1);
    (Doorbell(tx), Bell(rx))
}

impl Doorbell {
    fn ring(&self) {
        let _ = self.0.try_send(());
    }
}

impl Bell {
    /// Waits up to `timeout` for a ring; false once every link is gone.
    pub fn wait(&self, timeout: Duration) -> bool {
        use std::sync::mpsc::RecvTimeoutError;
        !matches!(
            self.0.recv_timeout(timeout),
            Err(RecvTimeoutError::Disconnected)
        )
    }
}

/// A link's end of its feed.
#[derive(Clone)]
pub struct FeedTx {
    blocks: SyncSender<Block>,
    bell: Doorbell,
}

/// A feed of `capacity` blocks for link `name`: the link's end, and the
/// pipeline's, which reads the link's health from `status`.
pub fn feed(
    name: &str,
    capacity: usize,
    bell: &Doorbell,
    status: SharedStatus,
) -> (FeedTx, LiveFeed) {
    let (tx, rx) = sync_channel(capacity);
    (
        FeedTx {
            blocks: tx,
            bell: bell.clone(),
        },
        LiveFeed {
            name: name.to_string(),
            blocks: rx,
            status,
        },
    )
}

/// The pipeline's end of a link's feed.
pub struct LiveFeed {
    name: String,
    blocks: Receiver<Block>,
    status: SharedStatus,
}

impl Source for LiveFeed {
    fn next(&mut self) -> Result<Next> {
        Ok(match self.blocks.try_recv() {
            Ok(b) => Next::Block(b),
            Err(TryRecvError::Empty) => Next::Pending,
            Err(TryRecvError::Disconnected) => Next::End,
        })
    }

    fn counters(&self) -> StreamCounters {
        self.status.lock().unwrap().counters
    }

    fn link(&self) -> Option<LinkHealth> {
        Some(self.status.lock().unwrap().link.clone())
    }

    fn describe(&self) -> String {
        self.name.clone()
    }

    fn abandon(&mut self) -> u64 {
        let n = self.blocks.try_iter().count() as u64;
        self.status.lock().unwrap().link.blocks_not_processed += n;
        n
    }
}

/// Hands sensor `sensor`'s block to its feed and a copy to the archive,
/// never waiting: returns (1, 0) or (0, 1) for a queue that was full, as
/// counts of blocks not processed and not archived.
pub fn hand_on(
    sensor: usize,
    block: Block,
    feed: &FeedTx,
    archive: Option<&SyncSender<SensorBlock>>,
) -> (u64, u64) {
    let mut not_archived = 0;
    if let Some(archive) = archive {
        let copy = SensorBlock {
            sensor,
            block: block.clone(),
        };
        if archive.try_send(copy).is_err() {
            not_archived = 1;
        }
    }
    let lost = u64::from(feed.blocks.try_send(block).is_err());
    feed.bell.ring();
    (lost, not_archived)
}
