//! The recording: every byte read from every board, appended to a fixture
//! directory (`huddle.toml`, `<sensor>.bin` or `.txt`) under `record_dir`,
//! a new one every `record_rotate`, flushed at least once a second and on
//! shutdown. On a thread of its own, so a slow disk never reaches a reader.

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use crate::config::Config;
use crate::source::board::Chunk;
use crate::source::fixture;
use crate::source::link::SharedStatus;

const FLUSH_EVERY: Duration = Duration::from_secs(1);

struct Period {
    dir: PathBuf,
    /// Seconds since 1970 at which the next period starts.
    ends_at: f64,
    /// Per sensor, its file and the bytes taken and not yet written: kept
    /// here, not in a `BufWriter`, so that what a failing write loses is
    /// known and counted (a `BufWriter`'s 8 KiB per board were neither
    /// recorded nor counted, issue #39).
    files: Vec<(File, Vec<u8>)>,
}

/// Bytes a sensor's buffer takes before it is written out (besides once
/// a second).
const BUFFER: usize = 64 << 10;

struct Recorder {
    config: Config,
    statuses: Vec<SharedStatus>,
    period: Option<Period>,
    failing: bool,
    /// While no period can be opened: when to try again, and the next wait.
    retry_at: Option<Instant>,
    backoff: Duration,
}

/// The longest wait between two attempts to open a recording period.
const MAX_BACKOFF: Duration = Duration::from_secs(60);

fn now_s() -> f64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .unwrap_or_default()
        .as_secs_f64()
}

/// `20261213T083000Z`: a period's directory name, its UTC start.
fn dir_name(at_s: f64) -> String {
    let t = UNIX_EPOCH + Duration::from_secs(at_s as u64);
    humantime::format_rfc3339_seconds(t)
        .to_string()
        .replace(['-', ':'], "")
}

impl Recorder {
    fn open_period(&self) -> std::io::Result<Period> {
        let now = now_s();
        let rotate = self.config.daemon.record_rotate_s;
        let root = &self.config.daemon.record_dir;
        let base = dir_name(now);
        let mut dir = root.join(&base);
        let mut n = 2;
        while dir.exists() {
            dir = root.join(format!("{base}-{n}"));
            n += 1;
        }
        std::fs::create_dir_all(&dir)?;
        let header = "# Recorded by `huddle run`: the config this recording was made with.\n";
        let files = std::fs::write(
            dir.join(fixture::CONFIG_FILE),
            header.to_string() + &self.config.to_toml(),
        )
        .and_then(|()| {
            self.config
                .sensor
                .iter()
                .map(|s| File::create(fixture::capture_path(&dir, s)).map(|f| (f, Vec::new())))
                .collect::<std::io::Result<Vec<_>>>()
        });
        let files = match files {
            Ok(f) => f,
            Err(e) => {
                // Leave no empty directory behind for each attempt.
                let _ = std::fs::remove_dir_all(&dir);
                return Err(e);
            }
        };
        tracing::info!(dir = %dir.display(), "recording");
        prune(root, &dir, &self.config.daemon);
        Ok(Period {
            dir,
            ends_at: ((now / rotate).floor() + 1.0) * rotate,
            files,
        })
    }

    fn write(&mut self, chunk: Chunk) {
        let rotate = self.period.as_ref().is_none_or(|p| now_s() >= p.ends_at);
        let waiting = self.period.is_none() && self.retry_at.is_some_and(|t| Instant::now() < t);
        if rotate && !waiting {
            self.flush();
            self.period = match self.open_period() {
                Ok(p) => {
                    self.retry_at = None;
                    self.backoff = Duration::from_secs(1);
                    Some(p)
                }
                Err(e) => {
                    self.fail(&self.config.daemon.record_dir.clone(), &e);
                    // Tried again later, not for every chunk.
                    self.retry_at = Some(Instant::now() + self.backoff);
                    self.backoff = (self.backoff * 2).min(MAX_BACKOFF);
                    None
                }
            };
        }
        let full = match &mut self.period {
            Some(p) => {
                let buf = &mut p.files[chunk.sensor].1;
                buf.extend_from_slice(&chunk.bytes);
                buf.len() >= BUFFER
            }
            None => {
                let e = std::io::Error::other("no recording directory");
                self.fail(&self.config.daemon.record_dir.clone(), &e);
                self.not_recorded(chunk.sensor, chunk.bytes.len());
                false
            }
        };
        if full {
            self.write_out(chunk.sensor);
        }
    }

    /// Writes sensor `i`'s buffer to its file; what cannot be written is
    /// counted as not recorded (and dropped: it is never counted twice).
    fn write_out(&mut self, i: usize) {
        let Some(p) = &mut self.period else { return };
        let (file, buf) = &mut p.files[i];
        if buf.is_empty() {
            return;
        }
        let result = file.write_all(buf);
        let n = buf.len();
        buf.clear();
        match result {
            Ok(()) => {
                if self.failing {
                    tracing::info!("recording again");
                }
                self.failing = false;
            }
            Err(e) => {
                let dir = p.dir.clone();
                self.fail(&dir, &e);
                self.not_recorded(i, n);
            }
        }
    }

    /// Counts `n` bytes of sensor `i` as not recorded.
    fn not_recorded(&self, i: usize, n: usize) {
        self.statuses[i].lock().unwrap().link.bytes_not_recorded += n as u64;
    }

    /// Logs a failing disk once per episode.
    fn fail(&mut self, dir: &Path, e: &std::io::Error) {
        if !self.failing {
            tracing::error!(dir = %dir.display(), "cannot record: {e}; bytes are counted as not recorded");
        }
        self.failing = true;
    }

    /// Writes every sensor's buffer out (a failing disk logged once per
    /// episode, as any failed write).
    fn flush(&mut self) {
        let n = self.period.as_ref().map_or(0, |p| p.files.len());
        for i in 0..n {
            self.write_out(i);
        }
    }
}

/// Starts the recorder; it ends (flushed) when every sender is gone.
pub fn spawn(
    config: Config,
    statuses: Vec<SharedStatus>,
    chunks: Receiver<Chunk>,
) -> JoinHandle<()> {
    std::thread::Builder::new()
        .name("huddle-recorder".into())
        .spawn(move || {
            let mut r = Recorder {
                config,
                statuses,
                period: None,
                failing: false,
                retry_at: None,
                backoff: Duration::from_secs(1),
            };
            let mut last_flush = Instant::now();
            loop {
                let wait = FLUSH_EVERY.saturating_sub(last_flush.elapsed());
                match chunks.recv_timeout(wait) {
                    Ok(chunk) => r.write(chunk),
                    Err(RecvTimeoutError::Timeout) => {}
                    Err(RecvTimeoutError::Disconnected) => {
                        r.flush();
                        return;
                    }
                }
                if last_flush.elapsed() >= FLUSH_EVERY {
                    r.flush();
                    last_flush = Instant::now();
                }
            }
        })
        .expect("the recorder thread starts")
}

/// Deletes the oldest recording periods under `root` (never `current`)
/// that are older than `record_keep_days`, or while all of them together
/// exceed `record_max_bytes`. Period names are their UTC start, so their
/// order is their age.
fn prune(root: &Path, current: &Path, d: &crate::config::DaemonConfig) {
    if d.record_keep_days == 0.0 && d.record_max_bytes == 0 {
        return;
    }
    let Ok(entries) = std::fs::read_dir(root) else {
        return;
    };
    let mut periods: Vec<(std::path::PathBuf, u64)> = entries
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.is_dir() && p != current)
        .map(|p| {
            let size = std::fs::read_dir(&p)
                .into_iter()
                .flatten()
                .filter_map(|e| e.ok()?.metadata().ok())
                .map(|m| m.len())
                .sum();
            (p, size)
        })
        .collect();
    periods.sort();
    let mut total: u64 = periods.iter().map(|p| p.1).sum();
    let oldest_kept = now_s() - d.record_keep_days * 86_400.0;
    for (path, size) in periods {
        let too_old = d.record_keep_days > 0.0
            && std::fs::metadata(&path)
                .and_then(|m| m.modified())
                .ok()
                .and_then(|t| t.duration_since(UNIX_EPOCH).ok())
                .is_some_and(|t| t.as_secs_f64() < oldest_kept);
        let too_big = d.record_max_bytes > 0 && total > d.record_max_bytes;
        if !(too_old || too_big) {
            continue;
        }
        match std::fs::remove_dir_all(&path) {
            Ok(()) => {
                total -= size;
                tracing::info!(dir = %path.display(), bytes = size, "old recording deleted (record_keep_days / record_max_bytes)");
            }
            Err(e) => tracing::warn!(dir = %path.display(), "cannot delete an old recording: {e}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue #39, defect 15: every byte taken while the disk is full is
    /// counted as not recorded, those still buffered included, and the
    /// failure is one episode.
    #[test]
    fn every_byte_a_full_disk_refuses_is_counted() {
        let statuses: Vec<SharedStatus> = (0..2).map(|_| SharedStatus::default()).collect();
        let full = || {
            (
                File::options().write(true).open("/dev/full").unwrap(),
                Vec::new(),
            )
        };
        let mut r = Recorder {
            config: Config::parse(
                "name = \"t\"\nsample_rate_hz = 100.0\n[[sensor]]\nname = \"a\"\nchannels = [\"x\"]\nformat = \"binary\"\nport = \"/dev/null\"\n[[sensor]]\nname = \"b\"\nchannels = [\"x\"]\nformat = \"binary\"\nport = \"/dev/null\"\n",
                Path::new("t.toml"),
            )
            .unwrap(),
            statuses: statuses.clone(),
            period: Some(Period {
                dir: PathBuf::from("/dev"),
                ends_at: f64::INFINITY,
                files: vec![full(), full()],
            }),
            failing: false,
            retry_at: None,
            backoff: Duration::from_secs(1),
        };
        let sizes = [3000usize, 5000, 70_000, 100];
        for (i, &n) in sizes.iter().enumerate() {
            r.write(Chunk {
                sensor: i % 2,
                bytes: bytes::Bytes::from(vec![7u8; n]),
            });
        }
        r.flush();
        let lost: Vec<u64> = statuses
            .iter()
            .map(|s| s.lock().unwrap().link.bytes_not_recorded)
            .collect();
        assert_eq!(lost, [3000 + 70_000, 5000 + 100]);
        assert!(r.failing);
    }

    #[test]
    fn the_oldest_periods_go_first_and_the_current_one_never() {
        let root = std::env::temp_dir().join(format!("huddle-prune-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        for (name, bytes) in [
            ("20260101T000000Z", 600_000),
            ("20260101T010000Z", 600_000),
            ("20260101T020000Z", 600_000),
        ] {
            std::fs::create_dir_all(root.join(name)).unwrap();
            std::fs::write(root.join(name).join("s1.bin"), vec![0u8; bytes]).unwrap();
        }
        let current = root.join("20260101T030000Z");
        std::fs::create_dir_all(&current).unwrap();
        std::fs::write(current.join("s1.bin"), vec![0u8; 2_000_000]).unwrap();
        let d = crate::config::DaemonConfig {
            record_max_bytes: 1 << 20,
            ..Default::default()
        };
        prune(&root, &current, &d);
        let left: Vec<String> = {
            let mut v: Vec<String> = std::fs::read_dir(&root)
                .unwrap()
                .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect();
            v.sort();
            v
        };
        // 1.8 MB of old periods over a 1 MiB limit: the two oldest go.
        assert_eq!(left, ["20260101T020000Z", "20260101T030000Z"]);
        std::fs::remove_dir_all(&root).unwrap();
    }
}
