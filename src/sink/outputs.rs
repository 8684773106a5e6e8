//! Output sinks: `estimates.jsonl` (one complete line per update, flushed)
//! and `spectra.csv` (replaced atomically: written beside, then renamed, by
//! a thread of its own that always writes the newest spectra).

use std::fmt::Write as _;
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

use std::collections::VecDeque;
use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::error::{IoContext, Result};
use crate::pipeline::estimate::{
    Estimates, Fit, Layout, RelativeResponse, estimate_fitting, estimate_with,
};
use crate::pipeline::spectra::CsdMatrix;
use crate::report::Record;
use crate::report::history::{HISTORY_FILE, HistoryRecord};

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

    fn flush_pending(&mut self) -> Result<()> {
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
    pub fn post_spectra(&self, m: &Arc<CsdMatrix>, layout: &Layout) {
        self.spectra.post(Arc::clone(m), layout, None, false);
    }

    /// Hands the whole record's spectra to the writer thread, with the
    /// relative responses its final estimates fit over them: the writer
    /// need not fit them again (while everything else waits for it).
    pub fn post_final_spectra(&self, last: &Estimates, layout: &Layout) {
        let fitted = Some(last.relative.clone());
        self.spectra
            .post(Arc::clone(&last.matrix), layout, fitted, true);
    }

    /// Waits until the last spectra posted are written.
    pub fn finish(self) -> Result<SpectraStats> {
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
type Posted = (
    Arc<CsdMatrix>,
    Layout,
    Option<Vec<Option<RelativeResponse>>>,
);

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
        m: Arc<CsdMatrix>,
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

/// `freq_hz`, then per channel `.psd`, `.noise_three_channel` and (sensors
/// with 2-3 channels) `.noise_three_channel_rotated` and
/// `.noise_multi_axis`, in unit^2/Hz, each followed by
/// its 90 % interval (`_lo90`, `_hi90`); empty where a method has no
/// estimate (or a bound is undefined).
/// A quantity of spectra.csv, read at each row as it is written (a copy
/// of every column would be tens of MB at long segments).
enum Column<'a> {
    /// Its values alone.
    Plain(&'a [f64]),
    /// Its values and their 90 % interval, from the variances.
    Estimate(&'a [f64], Var<'a>),
}

/// The sampling variance of an estimate, per bin.
#[derive(Clone, Copy)]
enum Var<'a> {
    Of(&'a [f64]),
    /// A PSD's: its square over the equivalent number of segments.
    PsdOver(f64),
}

impl Var<'_> {
    fn at(self, value: f64, k: usize) -> f64 {
        match self {
            Var::Of(v) => v.get(k).copied().unwrap_or(f64::NAN),
            Var::PsdOver(k_eff) => value * value / k_eff,
        }
    }
}

/// Writes spectra.csv for `m`: an estimate at every bin, made and written a
/// chunk of rows at a time, so that neither the estimates nor the text of
/// every bin are in memory at once (tens of MB each at long segments). The
/// de-rotated three-channel rotates by the relative responses fit over the
/// bands, as the records do: `fitted`, when the caller has them for `m`,
/// else fit here.
pub fn write_spectra_csv(
    layout: &Layout,
    m: &Arc<CsdMatrix>,
    fitted: Option<Vec<Option<RelativeResponse>>>,
    out: &mut impl Write,
) -> std::io::Result<()> {
    let bands = &layout.band_bins;
    let relative =
        fitted.unwrap_or_else(|| estimate_fitting(Arc::clone(m), layout, bands, bands).relative);
    // The columns depend on the layout alone: an estimate of no bins names them.
    let named = estimate_with(Arc::clone(m), layout, &[], Fit::Given(relative.clone()));
    out.write_all(spectra_header(layout, &named).as_bytes())?;
    // Each chunk's halves are estimated and formatted on the two cores: the
    // final spectra of a replay are written while everything else waits.
    // A chunk's estimates and text are what each live rewrite adds to the
    // daemon's memory (some 10 MB at 2048 rows of nine channels).
    const CHUNK_ROWS: usize = 1024;
    let rows = |from: usize, to: usize| {
        let part = Arc::new(m.slice(from, to));
        let all: Vec<usize> = (0..to - from).collect();
        let e = estimate_with(part, layout, &all, Fit::Given(relative.clone()));
        spectra_rows(layout, &e)
    };
    let n = m.bins();
    for at in (0..n).step_by(CHUNK_ROWS) {
        let end = (at + CHUNK_ROWS).min(n);
        if end - at < 512 {
            out.write_all(rows(at, end).as_bytes())?;
            continue;
        }
        let mid = at + (end - at) / 2;
        let (first, second) = std::thread::scope(|s| {
            let second = s.spawn(|| rows(mid, end));
            let first = rows(at, mid);
            (first, second.join().expect("formatting rows cannot fail"))
        });
        out.write_all(first.as_bytes())?;
        out.write_all(second.as_bytes())?;
    }
    Ok(())
}

/// spectra.csv's columns for the estimates `e`, in order.
fn spectra_columns<'a>(layout: &Layout, e: &'a Estimates) -> Vec<(String, Column<'a>)> {
    let mut cols: Vec<(String, Column)> = Vec::new();
    for (i, s) in layout.sensors.iter().enumerate() {
        let multi = (2..=3).contains(&s.channels.len());
        for (c, ch) in s.channels.iter().enumerate() {
            let a = s.offset + c;
            let id = format!("{}.{ch}", s.name);
            let (psd, three) = (&e.psd[a], &e.three_channel[a]);
            let three_var = Var::Of(&e.three_channel_var[a]);
            cols.push((
                format!("{id}.psd"),
                Column::Estimate(psd, Var::PsdOver(e.k_eff)),
            ));
            let name = format!("{id}.noise_three_channel");
            cols.push((name, Column::Estimate(three, three_var)));
            if multi {
                let pairs = [
                    (
                        "three_channel_rotated",
                        &e.three_channel_rotated[a],
                        &e.three_channel_rotated_var[a],
                    ),
                    ("multi_axis", &e.multi_axis[a], &e.multi_axis_var[a]),
                ];
                for (method, m, v) in pairs {
                    let name = format!("{id}.noise_{method}");
                    let col = match (m, v) {
                        (Some(m), Some(v)) => Column::Estimate(m, Var::Of(v)),
                        _ => Column::Estimate(&[], Var::Of(&[])),
                    };
                    cols.push((name, col));
                }
            }
            if layout.has_two_sensor(i, c) {
                let name = format!("{id}.noise_two_sensor_upper_bound");
                cols.push((name, Column::Plain(&e.two_sensor[a])));
            }
        }
    }
    cols
}

/// spectra.csv's first line (the columns depend on the layout only; `e`
/// is any estimates of it).
fn spectra_header(layout: &Layout, e: &Estimates) -> String {
    let mut header = String::from("freq_hz");
    for (name, col) in &spectra_columns(layout, e) {
        match col {
            Column::Plain(_) => write!(header, ",{name}").unwrap(),
            Column::Estimate(..) => write!(header, ",{name},{name}_lo90,{name}_hi90").unwrap(),
        }
    }
    header.push('\n');
    header
}

/// Appends the shortest digits that read back as `x` (finite), written as
/// ryu writes them, `1e30` where zmij writes `1e+30`: zmij is twice as
/// fast on its own (21 against 46 ns for a spectra.csv number), and
/// spectra.csv stays byte for byte what it was.
fn push_shortest(out: &mut String, digits: &mut zmij::Buffer, x: f64) {
    let text = digits.format_finite(x);
    // A '+' is only ever an exponent's sign.
    match text.bytes().position(|c| c == b'+') {
        Some(at) => {
            out.push_str(&text[..at]);
            out.push_str(&text[at + 1..]);
        }
        None => out.push_str(text),
    }
}

/// spectra.csv's rows for every bin of `e`.
fn spectra_rows(layout: &Layout, e: &Estimates) -> String {
    let cols = spectra_columns(layout, e);
    // Shortest round-trip digits, several times faster than `{:e}`, which
    // matters when the file is rewritten at every update.
    let rows = |bins: std::ops::Range<usize>| {
        // Up to 24 bytes a field (a comma, a sign and 17 digits with an
        // exponent): grown by doubling, the text was copied three times.
        let fields: usize = (cols.iter())
            .map(|(_, c)| match c {
                Column::Plain(_) => 1,
                Column::Estimate(..) => 3,
            })
            .sum();
        let mut out = String::with_capacity(bins.len() * (fields + 1) * 24);
        let mut digits = zmij::Buffer::new();
        let mut field = |out: &mut String, x: Option<f64>| {
            out.push(',');
            if let Some(x) = x.filter(|x| x.is_finite()) {
                push_shortest(out, &mut digits, x);
            }
        };
        for k in bins {
            push_shortest(&mut out, &mut zmij::Buffer::new(), e.freqs[k]);
            for (_, col) in &cols {
                match *col {
                    Column::Plain(v) => field(&mut out, v.get(k).copied()),
                    Column::Estimate(v, var) => {
                        let x = v.get(k).copied();
                        let bounds =
                            x.and_then(|x| crate::pipeline::estimate::ci90(x, var.at(x, k)));
                        field(&mut out, x);
                        field(&mut out, bounds.map(|b| b[0]));
                        field(&mut out, bounds.map(|b| b[1]));
                    }
                }
            }
            out.push('\n');
        }
        out
    };
    rows(0..e.psd.first().map_or(0, Vec::len))
}

#[cfg(test)]
mod tests {
    use super::push_shortest;

    /// spectra.csv's numbers are the ones ryu wrote before (these are its
    /// outputs), and read back exactly.
    #[test]
    fn numbers_are_written_as_before_in_their_shortest_digits() {
        let cases = [
            (1e30, "1e30"),
            (-4.9911105725155504e135, "-4.9911105725155504e135"),
            (1.5e-7, "1.5e-7"),
            (0.0001, "0.0001"),
            (1e-5, "0.00001"),
            (123.25, "123.25"),
            (0.0, "0.0"),
            (5e-324, "5e-324"),
            (1e15, "1000000000000000.0"),
            (1e16, "1e16"),
            (2.5e-14, "2.5e-14"),
            (499.98779296875, "499.98779296875"),
        ];
        let mut digits = zmij::Buffer::new();
        for (x, want) in cases {
            let mut out = String::new();
            push_shortest(&mut out, &mut digits, x);
            assert_eq!(out, want);
            assert_eq!(out.parse::<f64>().unwrap(), x);
        }
    }
}
