//! One task per board: open its source (again and again, with backoff),
//! read, hand every byte to the recorder and every decoded block to the
//! processor. It never waits on either: their queues are bounded and a full
//! one costs counted, logged loss, never a stalled read.

use std::sync::mpsc::{SyncSender, TrySendError};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use bytes::{Bytes, BytesMut};
use tokio::io::AsyncReadExt;
use tokio::sync::watch;
use tokio_util::codec::Decoder;

use super::source::ByteSource;
use crate::report::{LinkHealth, LinkState};
use crate::wire::{Block, BoardDecoder, StreamCounters};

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
/// stations alike: its state, failed opens, reconnects.
pub struct LinkLife {
    status: SharedStatus,
    ever_up: bool,
}

impl LinkLife {
    pub fn new(status: SharedStatus) -> Self {
        Self {
            status,
            ever_up: false,
        }
    }

    /// Sets the state; true if it changed.
    pub fn set(&self, state: LinkState) -> bool {
        let mut s = self.status.lock().unwrap();
        let changed = s.link.state != state;
        s.link.state = state;
        changed
    }

    /// An open that failed; true if the link just went down (log it once).
    pub fn open_failed(&self) -> bool {
        self.status.lock().unwrap().link.open_failures += 1;
        self.set(LinkState::Down)
    }

    /// An open that worked (a reconnect, after the first).
    pub fn connected(&mut self) {
        if std::mem::replace(&mut self.ever_up, true) {
            self.status.lock().unwrap().link.reconnects += 1;
        }
        self.set(LinkState::Up);
    }
}

/// Raw bytes of board `sensor`, for the recording.
pub struct Chunk {
    pub sensor: usize,
    pub bytes: Bytes,
}

/// A decoded block of board `sensor`, for the pipeline.
pub struct SensorBlock {
    pub sensor: usize,
    pub block: Block,
}

pub struct Reader<S> {
    pub sensor: usize,
    pub name: String,
    pub source: S,
    pub decoder: BoardDecoder,
    pub status: SharedStatus,
    pub recorder: SyncSender<Chunk>,
    pub processor: SyncSender<SensorBlock>,
    /// The miniSEED archive, when `daemon.mseed_dir` is set.
    pub archive: Option<SyncSender<SensorBlock>>,
}

impl<S: ByteSource> Reader<S> {
    /// Runs until `stop` turns true.
    pub async fn run(mut self, mut stop: watch::Receiver<bool>) {
        let mut backoff = BACKOFF_START;
        let mut buf = BytesMut::with_capacity(64 * 1024);
        let mut read = vec![0u8; 16 * 1024];
        let mut life = LinkLife::new(Arc::clone(&self.status));
        loop {
            if *stop.borrow() {
                return;
            }
            let opened = tokio::select! {
                _ = stop.changed() => return,
                r = self.source.open() => r,
            };
            let mut stream = match opened {
                Ok(s) => s,
                Err(e) => {
                    if life.open_failed() {
                        tracing::warn!(sensor = %self.name, port = %self.source.describe(), "cannot open the board: {e}; retrying, every {:?} at most", BACKOFF_MAX);
                    }
                    tokio::select! {
                        _ = stop.changed() => return,
                        _ = tokio::time::sleep(backoff) => {}
                    }
                    backoff = (backoff * 2).min(BACKOFF_MAX);
                    continue;
                }
            };
            life.connected();
            tracing::info!(sensor = %self.name, port = %self.source.describe(), "board connected");
            backoff = BACKOFF_START;
            // A partial frame from before the break is junk now.
            buf.clear();
            let why = loop {
                let n = tokio::select! {
                    _ = stop.changed() => return,
                    n = stream.read(&mut read) => n,
                };
                match n {
                    Ok(0) => break "end of stream".to_string(),
                    Err(e) => break e.to_string(),
                    Ok(n) => self.take(&read[..n], &mut buf),
                }
            };
            life.set(LinkState::Down);
            tracing::warn!(sensor = %self.name, port = %self.source.describe(), "board lost ({why}); reopening");
            tokio::select! {
                _ = stop.changed() => return,
                _ = tokio::time::sleep(BACKOFF_START) => {}
            }
        }
    }

    /// Hands over what was read: to the recorder as is, to the processor
    /// decoded.
    fn take(&mut self, bytes: &[u8], buf: &mut BytesMut) {
        let chunk = Chunk {
            sensor: self.sensor,
            bytes: Bytes::copy_from_slice(bytes),
        };
        let mut lost_bytes = 0;
        if let Err(TrySendError::Full(c) | TrySendError::Disconnected(c)) =
            self.recorder.try_send(chunk)
        {
            lost_bytes = c.bytes.len() as u64;
        }
        buf.extend_from_slice(bytes);
        let (mut lost_blocks, mut not_archived) = (0, 0);
        while let Ok(Some(block)) = self.decoder.decode(buf) {
            let (lost, unarchived) =
                hand_on(self.sensor, block, &self.processor, self.archive.as_ref());
            lost_blocks += lost;
            not_archived += unarchived;
        }
        let mut s = self.status.lock().unwrap();
        s.counters = *self.decoder.counters();
        if not_archived > 0 {
            if s.link.blocks_not_archived == 0 {
                tracing::error!(sensor = %self.name, "the miniSEED archive cannot keep up: blocks are not archived (counted)");
            }
            s.link.blocks_not_archived += not_archived;
        }
        if lost_bytes > 0 || lost_blocks > 0 {
            if s.link.bytes_not_recorded + s.link.blocks_not_processed == 0 {
                tracing::error!(sensor = %self.name, "a queue is full: data are being lost (counted in the health figures)");
            }
            s.link.bytes_not_recorded += lost_bytes;
            s.link.blocks_not_processed += lost_blocks;
        }
    }
}

/// Hands sensor `sensor`'s block to the processor and a copy to the
/// archive, never waiting: returns (1, 0) or (0, 1) for a queue that was
/// full, as counts of blocks not processed and not archived.
pub fn hand_on(
    sensor: usize,
    block: Block,
    processor: &SyncSender<SensorBlock>,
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
    let lost = u64::from(processor.try_send(SensorBlock { sensor, block }).is_err());
    (lost, not_archived)
}
