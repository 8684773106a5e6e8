//! Output sinks: `estimates.jsonl` (one complete line per update, flushed)
//! and `spectra.csv` (replaced atomically: written beside, then renamed).

use std::fmt::Write as _;
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::{IoContext, Result};
use crate::estimate::{Estimates, Layout};
use crate::report::Record;

pub const ESTIMATES_FILE: &str = "estimates.jsonl";
pub const SPECTRA_FILE: &str = "spectra.csv";

pub struct Outputs {
    dir: PathBuf,
    estimates: File,
}

impl Outputs {
    /// Opens the output directory; `fresh` starts a new estimates.jsonl
    /// (replay), otherwise records are appended (the daemon).
    pub fn open(dir: &Path, fresh: bool) -> Result<Outputs> {
        std::fs::create_dir_all(dir).at(dir)?;
        let path = dir.join(ESTIMATES_FILE);
        let estimates = OpenOptions::new()
            .create(true)
            .append(!fresh)
            .write(true)
            .truncate(fresh)
            .open(&path)
            .at(&path)?;
        Ok(Outputs {
            dir: dir.to_owned(),
            estimates,
        })
    }

    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Appends one record as one line, in one write.
    pub fn write_record(&mut self, record: &Record) -> Result<()> {
        let mut line = serde_json::to_string(record).expect("records serialize");
        line.push('\n');
        let path = self.dir.join(ESTIMATES_FILE);
        self.estimates.write_all(line.as_bytes()).at(&path)?;
        self.estimates.flush().at(&path)
    }

    /// Replaces spectra.csv with these estimates.
    pub fn write_spectra(&self, layout: &Layout, e: &Estimates) -> Result<()> {
        replace_atomically(
            &self.dir.join(SPECTRA_FILE),
            spectra_csv(layout, e).as_bytes(),
        )
    }
}

/// Writes `bytes` to a temporary file beside `path`, then renames it over
/// `path`, so a reader sees the old file or the new one, never half of one.
pub fn replace_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = path.with_extension("tmp");
    let mut f = File::create(&tmp).at(&tmp)?;
    f.write_all(bytes).at(&tmp)?;
    f.sync_data().at(&tmp)?;
    std::fs::rename(&tmp, path).at(path)
}

/// `freq_hz`, then per channel `.psd`, `.noise_three_channel` and (sensors
/// with 2-3 channels) `.noise_multi_axis`, in unit^2/Hz; empty where a
/// method has no estimate.
pub fn spectra_csv(layout: &Layout, e: &Estimates) -> String {
    let mut cols: Vec<(String, &[f64])> = Vec::new();
    let empty: &[f64] = &[];
    for s in &layout.sensors {
        let multi = (2..=3).contains(&s.channels.len());
        for (c, ch) in s.channels.iter().enumerate() {
            let a = s.offset + c;
            let id = format!("{}.{ch}", s.name);
            cols.push((format!("{id}.psd"), &e.psd[a]));
            cols.push((format!("{id}.noise_three_channel"), &e.three_channel[a]));
            if multi {
                let m = e.multi_axis[a].as_deref().unwrap_or(empty);
                cols.push((format!("{id}.noise_multi_axis"), m));
            }
        }
    }
    let mut out = String::from("freq_hz");
    for (name, _) in &cols {
        write!(out, ",{name}").unwrap();
    }
    out.push('\n');
    for (k, f) in e.freqs.iter().enumerate() {
        write!(out, "{f:e}").unwrap();
        for (_, v) in &cols {
            match v.get(k) {
                Some(x) if x.is_finite() => write!(out, ",{x:e}").unwrap(),
                _ => out.push(','),
            }
        }
        out.push('\n');
    }
    out
}
