//! Output sinks: `estimates.jsonl` (one complete line per update, flushed)
//! and `spectra.csv` (replaced atomically: written beside, then renamed, by
//! a thread of its own that always writes the newest spectra).

use std::fmt::Write as _;
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;

use crate::error::{IoContext, Result};
use crate::estimate::{Estimates, Layout, estimate};
use crate::history::{HISTORY_FILE, HistoryRecord};
use crate::report::Record;
use crate::spectra::CsdMatrix;

pub const ESTIMATES_FILE: &str = "estimates.jsonl";
pub const SPECTRA_FILE: &str = "spectra.csv";
/// The shortest time between two rewrites of spectra.csv (live updates come
/// every `update_every_s`, far slower).
pub const MIN_REWRITE: std::time::Duration = std::time::Duration::from_secs(1);

pub struct Outputs {
    dir: PathBuf,
    estimates: File,
    spectra: SpectraWriter,
    /// Also keep `latest.json`, the newest record (the daemon).
    latest: bool,
    /// noise-history.jsonl, when `output.history_every_s` asks for it.
    history: Option<File>,
}

pub const LATEST_FILE: &str = "latest.json";

impl Outputs {
    /// Opens the output directory; `fresh` starts a new estimates.jsonl
    /// (replay), otherwise records are appended (the daemon).
    pub fn open(dir: &Path, layout: &Layout, fresh: bool) -> Result<Outputs> {
        std::fs::create_dir_all(dir).at(dir)?;
        let estimates = open_lines(&dir.join(ESTIMATES_FILE), fresh)?;
        Ok(Outputs {
            dir: dir.to_owned(),
            estimates,
            spectra: SpectraWriter::spawn(dir.join(SPECTRA_FILE), layout.clone()),
            latest: false,
            history: None,
        })
    }

    /// Keeps noise-history.jsonl too: new (`fresh`) or appended to.
    pub fn with_history(mut self, fresh: bool) -> Result<Self> {
        let path = self.dir.join(HISTORY_FILE);
        self.history = Some(open_lines(&path, fresh)?);
        Ok(self)
    }

    /// Appends one history line, in one write.
    pub fn write_history(&mut self, record: &HistoryRecord) -> Result<()> {
        let Some(file) = &mut self.history else {
            return Ok(());
        };
        let mut line = serde_json::to_string(record).expect("history lines serialize");
        line.push('\n');
        let path = self.dir.join(HISTORY_FILE);
        file.write_all(line.as_bytes()).at(&path)?;
        file.flush().at(&path)
    }

    /// Keeps `latest.json` too: the newest record, replaced atomically.
    pub fn with_latest(mut self) -> Self {
        self.latest = true;
        self
    }

    /// Reopens estimates.jsonl and noise-history.jsonl (after logrotate
    /// moved them away).
    pub fn reopen(&mut self) -> Result<()> {
        self.estimates = open_lines(&self.dir.join(ESTIMATES_FILE), false)?;
        if self.history.is_some() {
            self.history = Some(open_lines(&self.dir.join(HISTORY_FILE), false)?);
        }
        Ok(())
    }

    /// Appends one record as one line, in one write.
    pub fn write_record(&mut self, record: &Record) -> Result<()> {
        let mut line = serde_json::to_string(record).expect("records serialize");
        line.push('\n');
        let path = self.dir.join(ESTIMATES_FILE);
        self.estimates.write_all(line.as_bytes()).at(&path)?;
        self.estimates.flush().at(&path)?;
        if self.latest {
            replace_atomically(&self.dir.join(LATEST_FILE), line.as_bytes(), false)?;
        }
        Ok(())
    }

    /// Hands the newest spectra to the writer thread (never waits on disk).
    pub fn post_spectra(&self, m: &Arc<CsdMatrix>) {
        self.spectra.post(Arc::clone(m));
    }

    /// Writes the last spectra and waits until they are on disk.
    pub fn finish(self, last: &Arc<CsdMatrix>) -> Result<SpectraStats> {
        self.spectra.finish(Arc::clone(last))
    }
}

/// A JSON-lines file: truncated (`fresh`) or appended to.
fn open_lines(path: &Path, fresh: bool) -> Result<File> {
    OpenOptions::new()
        .create(true)
        .append(!fresh)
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

#[derive(Default)]
struct Slot {
    latest: Option<Arc<CsdMatrix>>,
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
    fn spawn(path: PathBuf, layout: Layout) -> Self {
        let shared = Arc::new((Mutex::new(Slot::default()), Condvar::new()));
        let theirs = Arc::clone(&shared);
        let handle = std::thread::Builder::new()
            .name("huddle-spectra-csv".into())
            .spawn(move || {
                let (slot, ready) = &*theirs;
                // The first version waits too: a fast replay writes only its last.
                let mut last_write = std::time::Instant::now();
                loop {
                    let m = {
                        let mut s = slot.lock().unwrap();
                        loop {
                            let due = last_write + MIN_REWRITE;
                            let now = std::time::Instant::now();
                            match &s.latest {
                                _ if s.closing => break,
                                Some(_) if due <= now => break,
                                Some(_) => s = ready.wait_timeout(s, due - now).unwrap().0,
                                None => s = ready.wait(s).unwrap(),
                            }
                        }
                        match s.latest.take() {
                            Some(m) => m,
                            None => return Ok(()),
                        }
                    };
                    let wanted: Vec<usize> = (0..m.bins()).collect();
                    let e = estimate(m, &layout, &wanted);
                    replace_atomically(&path, spectra_csv(&layout, &e).as_bytes(), true)?;
                    last_write = std::time::Instant::now();
                    slot.lock().unwrap().stats.written += 1;
                }
            })
            .expect("the spectra writer thread starts");
        Self { shared, handle }
    }

    fn post(&self, m: Arc<CsdMatrix>) {
        let (slot, ready) = &*self.shared;
        let mut s = slot.lock().unwrap();
        if s.latest.replace(m).is_some() {
            s.stats.superseded += 1;
        }
        ready.notify_one();
    }

    fn finish(self, last: Arc<CsdMatrix>) -> Result<SpectraStats> {
        self.post(last);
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
    let tmp = path.with_extension("tmp");
    let mut f = File::create(&tmp).at(&tmp)?;
    f.write_all(bytes).at(&tmp)?;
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
pub fn spectra_csv(layout: &Layout, e: &Estimates) -> String {
    let bounds = |values: &[f64], var: &dyn Fn(usize) -> f64| -> [Vec<f64>; 2] {
        let mut lo = vec![f64::NAN; values.len()];
        let mut hi = vec![f64::NAN; values.len()];
        for (k, &v) in values.iter().enumerate() {
            if let Some([l, h]) = crate::estimate::ci90(v, var(k)) {
                (lo[k], hi[k]) = (l, h);
            }
        }
        [lo, hi]
    };
    let mut owned: Vec<(String, Vec<f64>)> = Vec::new();
    for s in &layout.sensors {
        let multi = (2..=3).contains(&s.channels.len());
        for (c, ch) in s.channels.iter().enumerate() {
            let a = s.offset + c;
            let id = format!("{}.{ch}", s.name);
            let mut push = |name: String, values: &[f64], var: &dyn Fn(usize) -> f64| {
                let [lo, hi] = bounds(values, var);
                owned.push((format!("{name}_lo90"), lo));
                owned.push((format!("{name}_hi90"), hi));
                let at = owned.len() - 2;
                owned.insert(at, (name, values.to_vec()));
            };
            let psd = &e.psd[a];
            push(format!("{id}.psd"), psd, &|k| psd[k] * psd[k] / e.k_eff);
            push(
                format!("{id}.noise_three_channel"),
                &e.three_channel[a],
                &|k| e.three_channel_var[a][k],
            );
            if multi {
                match (&e.three_channel_rotated[a], &e.three_channel_rotated_var[a]) {
                    (Some(m), Some(v)) => {
                        push(format!("{id}.noise_three_channel_rotated"), m, &|k| v[k])
                    }
                    _ => push(format!("{id}.noise_three_channel_rotated"), &[], &|_| {
                        f64::NAN
                    }),
                }
                match (&e.multi_axis[a], &e.multi_axis_var[a]) {
                    (Some(m), Some(v)) => push(format!("{id}.noise_multi_axis"), m, &|k| v[k]),
                    _ => push(format!("{id}.noise_multi_axis"), &[], &|_| f64::NAN),
                }
            }
            if e.two_sensor[a].iter().any(|v| !v.is_nan()) {
                owned.push((
                    format!("{id}.noise_two_sensor_upper_bound"),
                    e.two_sensor[a].clone(),
                ));
            }
        }
    }
    let cols: Vec<(&str, &[f64])> = owned
        .iter()
        .map(|(n, v)| (n.as_str(), v.as_slice()))
        .collect();
    let mut out = String::with_capacity(e.freqs.len() * (cols.len() + 1) * 24);
    out.push_str("freq_hz");
    for (name, _) in &cols {
        write!(out, ",{name}").unwrap();
    }
    out.push('\n');
    // ryu: shortest round-trip digits, several times faster than `{:e}`,
    // which matters when the file is rewritten at every update.
    let mut digits = ryu::Buffer::new();
    for (k, f) in e.freqs.iter().enumerate() {
        out.push_str(digits.format(*f));
        for (_, v) in &cols {
            out.push(',');
            if let Some(x) = v.get(k).filter(|x| x.is_finite()) {
                out.push_str(digits.format(*x));
            }
        }
        out.push('\n');
    }
    out
}
