//! Output sinks: `estimates.jsonl` (one complete line per update, flushed)
//! and `spectra.csv` (replaced atomically: written beside, then renamed, by
//! a thread of its own that always writes the newest spectra).

use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

use std::collections::VecDeque;
use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::error::{IoContext, Result};
use crate::pipeline::estimate::{Estimates, Layout, RelativeResponse};
use crate::pipeline::presence::Density;
use crate::report::Record;
use crate::report::history::{HISTORY_FILE, HistoryRecord};
use crate::sink::spectra_csv::write_spectra_csv;

pub const ESTIMATES_FILE: &str = "estimates.jsonl";
pub const SPECTRA_FILE: &str = "spectra.csv";
/// The shortest time between two rewrites of spectra.csv (live updates come
/// every `update_every_s`, far slower).
pub const MIN_REWRITE: std::time::Duration = std::time::Duration::from_secs(1);

pub struct Outputs {
    dir: PathBuf,
    estimates: JsonLines,
    spectra: SpectraWriter,
    /// Also keep `latest.json`, the newest record (the daemon).
    latest: bool,
    /// noise-history.jsonl, when `output.history_every_s` asks for it.
    history: Option<JsonLines>,
    /// Absorb write failures (the daemon) rather than return them (replay).
    resilient: bool,
    latest_failing: bool,
}

pub const LATEST_FILE: &str = "latest.json";

/// Lines kept in memory per file while it cannot be written.
pub const MAX_PENDING_BYTES: usize = 64 << 20;
/// The longest wait between two attempts at a failing output.
pub const MAX_BACKOFF: Duration = Duration::from_secs(60);

/// A JSON-lines file written one whole line at a time. A line that fails
/// is cut off again (a torn tail is cut at the next open too), so readers
/// never see half a line. When `resilient`, failures are logged once per
/// episode, lines wait in memory (the oldest dropped past
/// [`MAX_PENDING_BYTES`], counted) and are written when the disk takes
/// them again, tried with backoff.
struct JsonLines {
    path: PathBuf,
    file: Option<File>,
    fresh: bool,
    resilient: bool,
    pending: VecDeque<String>,
    pending_bytes: usize,
    dropped: u64,
    retry_at: Option<Instant>,
    backoff: Duration,
}

impl JsonLines {
    fn open(path: PathBuf, fresh: bool, resilient: bool) -> Result<JsonLines> {
        let mut lines = JsonLines {
            path,
            file: None,
            fresh,
            resilient,
            pending: VecDeque::new(),
            pending_bytes: 0,
            dropped: 0,
            retry_at: None,
            backoff: Duration::from_secs(1),
        };
        if let Err(e) = lines.reopen() {
            if !resilient {
                return Err(e);
            }
            lines.failed(&e);
        }
        Ok(lines)
    }

    /// Opens the file again (first open, logrotate, or after a failure),
    /// cutting a torn last line.
    fn reopen(&mut self) -> Result<()> {
        self.file = None;
        if let Some(dir) = self.path.parent() {
            std::fs::create_dir_all(dir).at(dir)?;
        }
        let file = open_lines(&self.path, self.fresh)?;
        self.fresh = false;
        cut_torn_tail(&file).at(&self.path)?;
        self.file = Some(file);
        Ok(())
    }

    fn failed(&mut self, e: &crate::error::Error) {
        if self.retry_at.is_none() {
            tracing::error!("{e}: estimates are kept in memory and written when it works again");
        }
        self.file = None;
        self.retry_at = Some(Instant::now() + self.backoff);
        self.backoff = (self.backoff * 2).min(MAX_BACKOFF);
    }

    /// Writes `line` (and whatever waits before it), or keeps it.
    fn append(&mut self, mut line: String) -> Result<()> {
        line.push('\n');
        self.pending_bytes += line.len();
        self.pending.push_back(line);
        while self.pending_bytes > MAX_PENDING_BYTES {
            let old = self.pending.pop_front().expect("bytes are pending");
            self.pending_bytes -= old.len();
            self.dropped += 1;
        }
        if self.retry_at.is_some_and(|t| Instant::now() < t) {
            return Ok(());
        }
        match self.flush_pending() {
            Ok(()) => {
                if self.retry_at.take().is_some() {
                    tracing::info!(
                        "{}: writable again; caught up{}",
                        self.path.display(),
                        if self.dropped > 0 {
                            format!(", {} lines lost while it was not", self.dropped)
                        } else {
                            String::new()
                        }
                    );
                    self.backoff = Duration::from_secs(1);
                }
                Ok(())
            }
            Err(e) if self.resilient => {
                self.failed(&e);
                Ok(())
            }
            Err(e) => Err(e),
        }
    }

    /// At the end: one last try at the lines that wait, whatever the
    /// backoff (the disk may have room again since the last try); what
    /// still cannot be written is logged and counted in `dropped`.
    fn close(&mut self) {
        if self.pending.is_empty() {
            return;
        }
        match self.flush_pending() {
            Ok(()) => {
                if self.retry_at.take().is_some() {
                    tracing::info!(
                        "{}: writable again at the end; caught up",
                        self.path.display()
                    );
                }
            }
            Err(e) => {
                let n = self.pending.len() as u64;
                self.dropped += n;
                self.pending.clear();
                self.pending_bytes = 0;
                tracing::error!(
                    "{e}: {n} lines kept in memory could not be written at the end and are lost ({} lost in all)",
                    self.dropped
                );
            }
        }
    }

    /// Whether the open file was deleted (itself or its directory): lines
    /// written to it would be lost. (A file renamed, as logrotate does, is
    /// still linked: it is reopened at SIGHUP, and logrotate makes the new
    /// one.)
    fn gone(&self) -> bool {
        use std::os::unix::fs::MetadataExt;
        let Some(file) = &self.file else { return false };
        file.metadata().map_or(true, |m| m.nlink() == 0)
    }

    fn flush_pending(&mut self) -> Result<()> {
        if self.gone() {
            tracing::warn!(
                "{}: the file or its directory was deleted; made again",
                self.path.display()
            );
            self.file = None;
        }
        if self.file.is_none() {
            self.reopen()?;
        }
        let file = self.file.as_mut().expect("just opened");
        while let Some(line) = self.pending.front() {
            let before = file.metadata().at(&self.path)?.len();
            if let Err(e) = file.write_all(line.as_bytes()).and_then(|_| file.flush()) {
                // All or nothing: take back what part of the line went in.
                let _ = file.set_len(before);
                return Err(e).at(&self.path);
            }
            let line = self.pending.pop_front().expect("a line is pending");
            self.pending_bytes -= line.len();
        }
        Ok(())
    }
}

/// Cuts `file` after its last newline: a line torn by a crash or a full
/// disk is not left for readers, nor joined to the next one.
fn cut_torn_tail(file: &File) -> std::io::Result<()> {
    use std::io::{Read, Seek, SeekFrom};
    let len = file.metadata()?.len();
    if len == 0 {
        return Ok(());
    }
    let mut f = file;
    let mut back = 0u64;
    let mut buf = [0u8; 4096];
    loop {
        let step = (buf.len() as u64).min(len - back);
        if step == 0 {
            break;
        }
        f.seek(SeekFrom::Start(len - back - step))?;
        f.read_exact(&mut buf[..step as usize])?;
        if let Some(i) = buf[..step as usize].iter().rposition(|&b| b == b'\n') {
            let keep = len - back - step + i as u64 + 1;
            if keep < len {
                file.set_len(keep)?;
            }
            return Ok(());
        }
        back += step;
    }
    file.set_len(0)
}

impl Outputs {
    /// Opens the output directory; `fresh` starts a new estimates.jsonl
    /// (replay), otherwise records are appended (the daemon).
    pub fn open(dir: &Path, fresh: bool) -> Result<Outputs> {
        std::fs::create_dir_all(dir).at(dir)?;
        Self::build(dir, fresh, false)
    }

    /// The daemon's outputs: nothing that fails to write stops it (see
    /// [`JsonLines`]); the directory may not even exist yet.
    pub fn open_resilient(dir: &Path) -> Result<Outputs> {
        Self::build(dir, false, true)
    }

    fn build(dir: &Path, fresh: bool, resilient: bool) -> Result<Outputs> {
        let estimates = JsonLines::open(dir.join(ESTIMATES_FILE), fresh, resilient)?;
        Ok(Outputs {
            dir: dir.to_owned(),
            estimates,
            // A replay's outputs are remade by running it again; the
            // daemon's must outlive a power cut.
            spectra: SpectraWriter::spawn(dir.join(SPECTRA_FILE), resilient),
            latest: false,
            history: None,
            resilient,
            latest_failing: false,
        })
    }

    /// The output directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Keeps `latest.json` too: the newest record, replaced atomically.
    pub fn with_latest(mut self) -> Self {
        self.latest = true;
        self
    }

    /// Keeps noise-history.jsonl too: new (`fresh`) or appended to.
    pub fn with_history(mut self, fresh: bool) -> Result<Self> {
        let path = self.dir.join(HISTORY_FILE);
        self.history = Some(JsonLines::open(path, fresh, self.resilient)?);
        Ok(self)
    }

    /// Appends one history line, in one write.
    pub fn write_history(&mut self, record: &HistoryRecord) -> Result<()> {
        match &mut self.history {
            Some(h) => h.append(serde_json::to_string(record).expect("history lines serialize")),
            None => Ok(()),
        }
    }

    /// Reopens estimates.jsonl and noise-history.jsonl (after logrotate
    /// moved them away).
    pub fn reopen(&mut self) -> Result<()> {
        for lines in std::iter::once(&mut self.estimates).chain(self.history.as_mut()) {
            if let Err(e) = lines.reopen() {
                if !self.resilient {
                    return Err(e);
                }
                lines.failed(&e);
            }
        }
        Ok(())
    }

    /// Appends one record as one line, in one write.
    pub fn write_record(&mut self, record: &Record) -> Result<()> {
        let line = serde_json::to_string(record).expect("records serialize");
        if self.latest {
            self.replace_latest(&line)?;
        }
        self.estimates.append(line)
    }

    /// Rewrites latest.json alone (a board's link changed between updates).
    pub fn write_latest(&mut self, record: &Record) {
        if self.latest {
            let line = serde_json::to_string(record).expect("records serialize");
            let _ = self.replace_latest(&line);
        }
    }

    fn replace_latest(&mut self, line: &str) -> Result<()> {
        let path = self.dir.join(LATEST_FILE);
        match replace_atomically(&path, format!("{line}\n").as_bytes(), false) {
            Ok(()) => self.latest_failing = false,
            Err(e) if self.resilient => {
                if !self.latest_failing {
                    tracing::error!("{e}: latest.json is not up to date");
                }
                self.latest_failing = true;
            }
            Err(e) => return Err(e),
        }
        Ok(())
    }

    /// Lines lost while estimates.jsonl could not be written.
    pub fn lines_dropped(&self) -> u64 {
        self.estimates.dropped
    }

    /// Hands the newest spectra to the writer thread (never waits on disk).
    pub fn post_spectra(&self, d: &Density, layout: &Layout) {
        self.spectra.post(d.clone(), layout, None, false);
    }

    /// Hands the whole record's spectra to the writer thread, with the
    /// relative responses its final estimates fit over them: the writer
    /// need not fit them again (while everything else waits for it).
    pub fn post_final_spectra(&self, d: &Density, last: &Estimates, layout: &Layout) {
        let fitted = Some(last.relative.clone());
        self.spectra.post(d.clone(), layout, fitted, true);
    }

    /// Waits until the last spectra posted are written.
    /// (What the estimate files still keep in memory, after a failing
    /// disk, gets one last try, whatever the backoff, and what cannot be
    /// written is logged and counted.)
    pub fn finish(mut self) -> Result<SpectraStats> {
        self.estimates.close();
        if let Some(h) = &mut self.history {
            h.close();
        }
        self.spectra.finish()
    }
}

/// A JSON-lines file: truncated (`fresh`) or appended to.
fn open_lines(path: &Path, fresh: bool) -> Result<File> {
    OpenOptions::new()
        .create(true)
        .append(!fresh)
        .read(true)
        .write(true)
        .truncate(fresh)
        .open(path)
        .at(path)
}

/// How many spectra.csv versions were written, and how many were replaced
/// by a newer one before the writer got to them.
#[derive(Debug, Clone, Copy, Default)]
pub struct SpectraStats {
    pub written: u64,
    pub superseded: u64,
}

/// Spectra to write: the matrix, its layout, and the relative responses
/// fit over its bands if known.
type Posted = (Density, Layout, Option<Vec<Option<RelativeResponse>>>);

#[derive(Default)]
struct Slot {
    latest: Option<Posted>,
    /// The whole record's spectra are posted: written at once.
    last: bool,
    closing: bool,
    stats: SpectraStats,
}

/// Writes spectra.csv on its own thread. Only the newest matrix matters (the
/// file is replaced each time), so a slow disk makes it skip versions, never
/// holds up processing; and it writes at most once per [`MIN_REWRITE`], so
/// a replay at full speed spends its cores on the estimates.
struct SpectraWriter {
    shared: Arc<(Mutex<Slot>, Condvar)>,
    handle: JoinHandle<Result<()>>,
}

impl SpectraWriter {
    fn spawn(path: PathBuf, durable: bool) -> Self {
        let shared = Arc::new((Mutex::new(Slot::default()), Condvar::new()));
        let theirs = Arc::clone(&shared);
        let handle = std::thread::Builder::new()
            .name("huddle-spectra-csv".into())
            .spawn(move || {
                let (slot, ready) = &*theirs;
                // The first version waits too: a fast replay writes only its last.
                let mut last_write = std::time::Instant::now();
                let mut final_error: Result<()> = Ok(());
                loop {
                    let (m, layout, fitted) = {
                        let mut s = slot.lock().unwrap();
                        loop {
                            let due = last_write + MIN_REWRITE;
                            let now = std::time::Instant::now();
                            match &s.latest {
                                _ if s.closing => break,
                                Some(_) if due <= now || s.last => break,
                                Some(_) => s = ready.wait_timeout(s, due - now).unwrap().0,
                                None => s = ready.wait(s).unwrap(),
                            }
                        }
                        let closing = s.closing;
                        match s.latest.take() {
                            Some(m) => m,
                            None if closing => return final_error,
                            None => continue,
                        }
                    };
                    last_write = std::time::Instant::now();
                    // A failing disk skips this version; the next is tried
                    // (the file is whole either way, old or new).
                    let csv = |f: &mut File| write_spectra_csv(&layout, &m, fitted, f);
                    match replace_atomically_with(&path, durable, csv) {
                        Ok(()) => {
                            if final_error.is_err() {
                                tracing::info!("{}: written again", path.display());
                            }
                            final_error = Ok(());
                            slot.lock().unwrap().stats.written += 1;
                        }
                        Err(e) => {
                            if final_error.is_ok() {
                                tracing::error!("{e}: spectra.csv is not up to date");
                            }
                            final_error = Err(e);
                        }
                    }
                }
            })
            .expect("the spectra writer thread starts");
        Self { shared, handle }
    }

    fn post(
        &self,
        m: Density,
        layout: &Layout,
        fitted: Option<Vec<Option<RelativeResponse>>>,
        last: bool,
    ) {
        let (slot, ready) = &*self.shared;
        let mut s = slot.lock().unwrap();
        s.last |= last;
        if s.latest.replace((m, layout.clone(), fitted)).is_some() {
            s.stats.superseded += 1;
        }
        ready.notify_one();
    }

    fn finish(self) -> Result<SpectraStats> {
        self.shared.0.lock().unwrap().closing = true;
        self.shared.1.notify_one();
        self.handle
            .join()
            .expect("the spectra writer ends cleanly")?;
        let stats = self.shared.0.lock().unwrap().stats;
        Ok(stats)
    }
}

/// Writes `bytes` to a temporary file beside `path`, then renames it over
/// `path`, so a reader sees the old file or the new one, never half of one;
/// `durable` syncs the data first, so a power cut cannot leave it empty.
pub fn replace_atomically(path: &Path, bytes: &[u8], durable: bool) -> Result<()> {
    replace_atomically_with(path, durable, |f| f.write_all(bytes))
}

/// [`replace_atomically`], the contents written by `write` as they come.
pub fn replace_atomically_with(
    path: &Path,
    durable: bool,
    write: impl FnOnce(&mut File) -> std::io::Result<()>,
) -> Result<()> {
    let tmp = path.with_extension("tmp");
    let mut f = File::create(&tmp).at(&tmp)?;
    write(&mut f).at(&tmp)?;
    if durable {
        f.sync_data().at(&tmp)?;
    }
    std::fs::rename(&tmp, path).at(path)
}
