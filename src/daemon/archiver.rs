//! The miniSEED archive of a live run (`daemon.mseed_dir`): every board's
//! decoded samples, at its own time stamps, in the SDS layout, next to the
//! byte-exact recording. On a thread of its own behind a bounded queue, so
//! a slow disk never reaches a reader; what is pending is written at least
//! every [`FLUSH_EVERY`] (as short records), and all of it on shutdown.

use std::path::PathBuf;
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use super::reader::{SensorBlock, SharedStatus};
use crate::config::Config;
use crate::mseed::SeedId;
use crate::sink::sds::{SdsArchive, sensor_ids};
use crate::wire::Record;

pub const FLUSH_EVERY: Duration = Duration::from_secs(10);

struct Archiver {
    root: PathBuf,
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
            match SdsArchive::new(&self.root, channels, rate) {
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
    }

    /// Logs a failure once per episode, drops what was pending (memory
    /// stays bounded) and counts the block.
    fn settle(&mut self, i: usize, result: crate::error::Result<()>) {
        match result {
            Ok(()) => {
                if self.failing {
                    tracing::info!(dir = %self.root.display(), "the miniSEED archive is written again");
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

    fn fail(&mut self, why: &str) {
        if !self.failing {
            tracing::error!(dir = %self.root.display(), "cannot archive miniSEED: {why}; blocks are counted as not archived");
        }
        self.failing = true;
    }

    fn flush(&mut self) {
        for i in 0..self.archives.len() {
            if let Some(a) = &mut self.archives[i] {
                let result = a.flush();
                self.settle(i, result);
            }
        }
    }
}

/// Starts the archiver; it ends, everything written, when the senders are gone.
pub fn spawn(
    config: &Config,
    root: PathBuf,
    statuses: Vec<SharedStatus>,
    blocks: Receiver<SensorBlock>,
) -> JoinHandle<()> {
    let ids: Vec<Vec<SeedId>> = config.sensor.iter().map(sensor_ids).collect();
    std::thread::Builder::new()
        .name("huddle-archiver".into())
        .spawn(move || {
            let mut a = Archiver {
                root,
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
                        return;
                    }
                }
                if last_flush.elapsed() >= FLUSH_EVERY {
                    a.flush();
                    last_flush = Instant::now();
                }
            }
        })
        .expect("the archiver thread starts")
}
