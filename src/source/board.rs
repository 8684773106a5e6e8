//! One task per board: open its port (again and again, with backoff),
//! read, hand every byte to the recorder and every decoded block to the
//! board's feed (see [`super::link`]). It never waits on either: their queues are bounded and a full
//! one costs counted, logged loss, never a stalled read.

use std::sync::Arc;
use std::sync::mpsc::{SyncSender, TrySendError};

use bytes::{Bytes, BytesMut};
use tokio::io::AsyncReadExt;
use tokio::sync::watch;
use tokio_util::codec::Decoder;

use super::link::{
    BACKOFF_MAX, BACKOFF_START, FeedTx, LinkLife, SensorBlock, SharedStatus, hand_on,
};
use super::port::ByteSource;
use crate::format::wire::BoardDecoder;

/// Raw bytes of board `sensor`, for the recording.
pub struct Chunk {
    pub sensor: usize,
    pub bytes: Bytes,
}

pub struct Reader<S> {
    pub sensor: usize,
    pub name: String,
    pub source: S,
    pub decoder: BoardDecoder,
    pub status: SharedStatus,
    pub recorder: SyncSender<Chunk>,
    pub feed: FeedTx,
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
                    let why = open_error(&e);
                    if life.open_failed(&why, backoff) {
                        tracing::warn!(sensor = %self.name, port = %self.source.describe(), "cannot open the board: {why}; retrying, every {:?} at most", BACKOFF_MAX);
                    }
                    tokio::select! {
                        _ = stop.changed() => return,
                        _ = tokio::time::sleep(backoff) => {}
                    }
                    backoff = (backoff * 2).min(BACKOFF_MAX);
                    continue;
                }
            };
            if life.connected() {
                tracing::info!(sensor = %self.name, port = %self.source.describe(), "board connected");
            } else {
                tracing::debug!(sensor = %self.name, port = %self.source.describe(), "board connected");
            }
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
                    Ok(n) => {
                        life.delivered();
                        self.take(&read[..n], &mut buf)
                    }
                }
            };
            let dropped = life.dropped(&why);
            if dropped.log {
                tracing::warn!(sensor = %self.name, port = %self.source.describe(), "board lost ({why}); reopening{}", dropped.note());
            }
            let pause = dropped.pause(&mut backoff);
            life.retry_in(pause);
            tokio::select! {
                _ = stop.changed() => return,
                _ = tokio::time::sleep(pause) => {}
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
            let (lost, unarchived) = hand_on(self.sensor, block, &self.feed, self.archive.as_ref());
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

/// Why a port did not open, with the usual fix of the first day in the
/// field: a wrong device name, or a user not yet in the port's group.
fn open_error(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => format!(
            "{e}: no such device (check the port's name, e.g. under /dev/serial/by-id/, and that the board is plugged in)"
        ),
        std::io::ErrorKind::PermissionDenied => format!(
            "{e}: permission denied (add the user to the port's group, e.g. `usermod -aG dialout huddle`, or check the udev rule)"
        ),
        _ => e.to_string(),
    }
}
