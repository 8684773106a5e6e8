//! The miniSEED archive of a live run (`daemon.mseed_dir`): every board's
//! decoded samples, at its own time stamps, in the SDS layout, next to the
//! byte-exact recording. On a thread of its own behind a bounded queue, so
//! a slow disk never reaches a reader; what is pending is written at least
//! every [`FLUSH_EVERY`] (as short records), and all of it on shutdown.
//! With `daemon.datalink`, every record is also appended to the DataLink
//! spool, which a thread of its own sends on.

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use super::datalink::sender::SharedDatalink;
use crate::config::Config;
use crate::format::mseed::SeedId;
use crate::format::wire::Record;
use crate::sink::sds::{SdsArchive, sensor_ids};
use crate::sink::spool::Spool;
use crate::source::link::{SensorBlock, SharedStatus};

pub const FLUSH_EVERY: Duration = Duration::from_secs(10);

struct Archiver {
    /// The SDS archive's root, if records go to disk.
    root: Option<PathBuf>,
    spool: Option<Arc<Spool>>,
    spool_failing: bool,
    ids: Vec<Vec<SeedId>>,
    archives: Vec<Option<SdsArchive>>,
    statuses: Vec<SharedStatus>,
    failing: bool,
}

impl Archiver {
    fn push(&mut self, item: SensorBlock) {
        let block = &item.block;
        let Some(t) = block.time_ns() else {
            return; // no valid board time: nothing to date a record by
        };
        let i = item.sensor;
        if self.archives[i].is_none() {
            let integer = match &block.record {
                Record::Frame(f) => f.header.format.is_integer(),
                _ => true,
            };
            let rate = block.sample_rate_hz().unwrap_or(0.0);
            let channels = self.ids[i].iter().map(|id| (id.clone(), integer)).collect();
            match SdsArchive::with_tap(self.root.as_deref(), channels, rate, self.spool.is_some()) {
                Ok(a) => self.archives[i] = Some(a),
                Err(e) => {
                    self.fail(&e.to_string());
                    self.count_lost(i);
                    return;
                }
            }
        }
        let archive = self.archives[i].as_mut().expect("made above");
        let result = archive.push(t, block.samples(), block.continuity.restart);
        self.settle(i, result);
        self.spool_packed(i);
    }

    /// Hands the records just packed to the DataLink spool.
    fn spool_packed(&mut self, i: usize) {
        let (Some(spool), Some(archive)) = (&self.spool, &mut self.archives[i]) else {
            return;
        };
        for record in archive.take_packed() {
            match spool.append(&record) {
                Ok(0) => {
                    if std::mem::take(&mut self.spool_failing) {
                        tracing::info!("the DataLink spool is written again");
                    }
                }
                Ok(dropped) => {
                    tracing::warn!(
                        dropped,
                        "the DataLink spool is full: its oldest records are dropped (counted)"
                    );
                }
                Err(e) => {
                    if !std::mem::replace(&mut self.spool_failing, true) {
                        tracing::error!(
                            "cannot write the DataLink spool: {e}; records are not sent (counted in datalink.dropped_why.unwritable)"
                        );
                    }
                }
            }
        }
    }

    /// Logs a failure once per episode, drops what was pending (memory
    /// stays bounded) and counts the block.
    fn settle(&mut self, i: usize, result: crate::error::Result<()>) {
        match result {
            Ok(()) => {
                if self.failing {
                    tracing::info!(dir = %self.dir(), "the miniSEED archive is written again");
                }
                self.failing = false;
            }
            Err(e) => {
                self.fail(&e.to_string());
                if let Some(a) = &mut self.archives[i] {
                    a.discard_pending();
                }
                self.count_lost(i);
            }
        }
    }

    fn count_lost(&self, i: usize) {
        self.statuses[i].lock().unwrap().link.blocks_not_archived += 1;
    }

    fn dir(&self) -> String {
        self.root
            .as_ref()
            .map_or("-".into(), |r| r.display().to_string())
    }

    fn fail(&mut self, why: &str) {
        if !self.failing {
            tracing::error!(dir = %self.dir(), "cannot archive miniSEED: {why}; blocks are counted as not archived");
        }
        self.failing = true;
    }

    fn flush(&mut self) {
        for i in 0..self.archives.len() {
            if let Some(a) = &mut self.archives[i] {
                let result = a.flush();
                self.settle(i, result);
                self.spool_packed(i);
            }
        }
    }
}

/// Starts the archiver (and, with `daemon.datalink`, the DataLink sender);
/// it ends, everything written, when the senders are gone.
pub fn spawn(
    config: &Config,
    group: &str,
    statuses: Vec<SharedStatus>,
    datalink: SharedDatalink,
    blocks: Receiver<SensorBlock>,
) -> JoinHandle<()> {
    let ids: Vec<Vec<SeedId>> = config
        .sensor
        .iter()
        .map(|s| sensor_ids(s, config.sample_rate_hz))
        .collect();
    let root = config.daemon.mseed_dir.clone();
    let d = &config.daemon;
    let spool_dir = d.state_dir.join(group).join("datalink-spool");
    let sender = d.datalink.as_ref().and_then(|server| {
        match Spool::open(&spool_dir, d.datalink_spool_bytes) {
            Ok(spool) => {
                let spool = Arc::new(spool);
                let closing = Arc::new(AtomicBool::new(false));
                let handle = super::datalink::sender::spawn(
                    server.clone(),
                    std::time::Duration::from_secs_f64(d.link_timeout_s),
                    Arc::clone(&spool),
                    datalink,
                    Arc::clone(&closing),
                );
                Some((spool, closing, handle))
            }
            Err(e) => {
                tracing::error!(dir = %spool_dir.display(), "cannot open the DataLink spool: {e}; nothing is sent to {server}");
                None
            }
        }
    });
    std::thread::Builder::new()
        .name("huddle-archiver".into())
        .spawn(move || {
            let (spool, sending) = match sender {
                Some((spool, closing, handle)) => (Some(spool), Some((closing, handle))),
                None => (None, None),
            };
            let mut a = Archiver {
                root,
                spool,
                spool_failing: false,
                archives: ids.iter().map(|_| None).collect(),
                ids,
                statuses,
                failing: false,
            };
            let mut last_flush = Instant::now();
            loop {
                let wait = FLUSH_EVERY.saturating_sub(last_flush.elapsed());
                match blocks.recv_timeout(wait) {
                    Ok(item) => a.push(item),
                    Err(RecvTimeoutError::Timeout) => {}
                    Err(RecvTimeoutError::Disconnected) => {
                        a.flush();
                        break;
                    }
                }
                if last_flush.elapsed() >= FLUSH_EVERY {
                    a.flush();
                    last_flush = Instant::now();
                }
            }
            if let Some((closing, handle)) = sending {
                closing.store(true, Ordering::Release);
                handle.join().expect("the DataLink thread ends cleanly");
            }
        })
        .expect("the archiver thread starts")
}
