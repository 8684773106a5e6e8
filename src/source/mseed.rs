//! miniSEED files as sensors. A [`Catalog`] indexes every record of the
//! files given (headers only, so a day of data costs little memory), by
//! channel and in time order whatever their order in the files. Each
//! sensor (`NET.STA.LOC`) is then read as an [`MseedSensor`]: its channels'
//! records decoded in time order and put side by side on the sample grid.
//! Gaps and overlaps follow from the record times; a gap in any channel is
//! a gap of the sensor (never filled), an overlap is dropped and counted.

use std::collections::BTreeMap;
use std::fs::File;
use std::os::unix::fs::FileExt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::merge::ChannelMerger;
use super::{Next, Source};
use crate::error::{Error, IoContext, Result};
use crate::format::mseed::file::{WINDOW, scan_file};
use crate::format::mseed::{RecordError, SeedId, parse_record};
use crate::format::wire::StreamCounters;
use crate::time::utc;

/// A record that could not be used: where, and why.
#[derive(Debug, Clone)]
pub struct Problem {
    pub path: PathBuf,
    pub offset: u64,
    pub message: String,
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}: byte {}: {}",
            self.path.display(),
            self.offset,
            self.message
        )
    }
}

/// Where one record is, and what its header said.
#[derive(Debug, Clone, Copy)]
struct Entry {
    file: usize,
    offset: u64,
    length: usize,
    start_ns: i64,
    samples: usize,
    rate: f64,
}

/// Every record of a set of miniSEED files, by channel.
pub struct Catalog {
    files: Arc<Vec<PathBuf>>,
    channels: BTreeMap<SeedId, Vec<Entry>>,
    /// Records refused while indexing (bad header, CRC, truncation, junk).
    pub problems: Vec<Problem>,
    /// Per channel: how many of `problems` it could be blamed on.
    refused: BTreeMap<SeedId, u64>,
}

/// A sensor found in a catalog: its `NET.STA.LOC` and channels, ordered by
/// component (Z, then N or 1, then E or 2), so that the same position is
/// the same component in every sensor.
#[derive(Debug, Clone, PartialEq)]
pub struct SensorGroup {
    pub name: String,
    pub channels: Vec<SeedId>,
}

/// The sensors a catalog holds, and the channels left out of them.
#[derive(Debug, Clone, PartialEq)]
pub struct Grouping {
    pub sensors: Vec<SensorGroup>,
    pub ignored: Vec<LeftOut>,
}

/// A channel left out of the sensors, and why: an operator whose files give
/// no sensor must see what was found and what to give instead.
#[derive(Debug, Clone, PartialEq)]
pub struct LeftOut {
    pub id: SeedId,
    pub why: &'static str,
}

impl std::fmt::Display for LeftOut {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} ({})", self.id, self.why)
    }
}

/// Whether a channel is a pressure sensor's (SEED instrument code D:
/// infrasound, barometers, hydrophones): one channel each, grouped into
/// sensors where no seismic channel is present.
pub fn is_pressure(channel: &str) -> bool {
    let c: Vec<char> = channel.chars().collect();
    c.len() == 3 && c[1] == 'D'
}

/// Whether a channel can be a seismic sensor's component: a SEED code with
/// instrument code H, L (seismometers), N (accelerometer), G (gravimeter)
/// or P (geophone) and orientation Z, N, E, 1, 2, 3, U, V or W; or a name
/// that is not a three-letter SEED code at all (e.g. `x`), which is kept.
pub fn is_seismic(channel: &str) -> bool {
    let c: Vec<char> = channel.chars().collect();
    c.len() != 3 || ("HLNGP".contains(c[1]) && "ZNE123UVW".contains(c[2]))
}

fn component_rank(channel: &str) -> (u8, String) {
    let rank = match channel.chars().last() {
        Some('Z') => 0,
        Some('N' | '1') => 1,
        Some('E' | '2') => 2,
        _ => 3,
    };
    (rank, channel.to_string())
}

/// Lists the files under `paths`: files as given; directories walked,
/// keeping the regular files that start with a miniSEED record. Named
/// pipes, devices and sockets are passed over (opening a FIFO would wait
/// for a writer for good), and a directory met again through a symlink is
/// walked once.
fn expand(paths: &[PathBuf]) -> Result<Vec<PathBuf>> {
    use std::os::unix::fs::MetadataExt;
    let mut out = Vec::new();
    let mut walked = std::collections::HashSet::new();
    for p in paths {
        let meta = std::fs::metadata(p).at(p)?;
        if meta.is_dir() {
            let mut stack = vec![p.clone()];
            while let Some(dir) = stack.pop() {
                let Ok(m) = std::fs::metadata(&dir) else {
                    continue;
                };
                if !walked.insert((m.dev(), m.ino())) {
                    continue;
                }
                let mut entries: Vec<PathBuf> = std::fs::read_dir(&dir)
                    .at(&dir)?
                    .filter_map(|e| e.ok().map(|e| e.path()))
                    .collect();
                entries.sort();
                for e in entries {
                    let Ok(m) = std::fs::metadata(&e) else {
                        continue;
                    };
                    if m.is_dir() {
                        stack.push(e);
                    } else if m.is_file() && starts_with_record(&e) {
                        out.push(e);
                    }
                }
            }
        } else if meta.is_file() {
            out.push(p.clone());
        } else {
            return Err(Error::Invalid(format!(
                "{}: not a regular file (a pipe, device or socket); give miniSEED files or directories",
                p.display()
            )));
        }
    }
    Ok(out)
}

/// Whether the file at `path` starts with a miniSEED record (also what
/// `inspect` checks before it calls a file no board capture).
pub fn starts_with_record(path: &Path) -> bool {
    let mut head = [0u8; 64];
    File::open(path)
        .and_then(|f| f.read_at(&mut head, 0))
        .is_ok_and(|n| {
            matches!(
                crate::format::mseed::parse_header(&head[..n]),
                Ok(_) | Err(RecordError::Truncated { .. })
            )
        })
}

impl Catalog {
    /// Indexes the records of every file under `paths`.
    pub fn scan(paths: &[PathBuf]) -> Result<Catalog> {
        let files = expand(paths)?;
        let mut channels: BTreeMap<SeedId, Vec<Entry>> = BTreeMap::new();
        let mut problems = Vec::new();
        let mut refused = BTreeMap::new();
        let (mut usable, mut unusable) = (0, None);
        for (fi, path) in files.iter().enumerate() {
            let file = File::open(path).at(path)?;
            let mut good = 0;
            let len = scan_file(&file, WINDOW, |s| {
                match s.result {
                    Ok(h) => {
                        good += 1;
                        if h.samples == 0 || h.sample_rate_hz <= 0.0 {
                            return; // log or empty records: no samples to use
                        }
                        channels.entry(h.id).or_default().push(Entry {
                            file: fi,
                            offset: s.offset as u64,
                            length: h.length,
                            start_ns: h.start_ns,
                            samples: h.samples,
                            rate: h.sample_rate_hz,
                        });
                    }
                    Err(e) => {
                        if let RecordError::Corrupt { id: Some(id), .. } = &e {
                            *refused.entry((**id).clone()).or_insert(0) += 1;
                        }
                        problems.push(Problem {
                            path: path.clone(),
                            offset: s.offset as u64,
                            message: e.to_string(),
                        });
                    }
                }
            })
            .at(path)?;
            if good == 0 {
                // A file without one record costs only itself, unless no
                // file has any: then it is most likely not miniSEED at all.
                let why = format!(
                    "{}: no miniSEED record in {len} bytes{}; give miniSEED files (2.4 or 3) or directories of them",
                    path.display(),
                    problems
                        .last()
                        .filter(|p| p.path == *path)
                        .map(|p| format!(" (at byte {}: {})", p.offset, p.message))
                        .unwrap_or_default()
                );
                unusable.get_or_insert(why);
            } else {
                usable += 1;
            }
        }
        if let (0, Some(why)) = (usable, unusable) {
            return Err(Error::Invalid(why));
        }
        for entries in channels.values_mut() {
            entries.sort_by_key(|e| (e.start_ns, e.file, e.offset));
            // An index of a day's records is megabytes: no growth slack.
            entries.shrink_to_fit();
        }
        Ok(Catalog {
            files: Arc::new(files),
            channels,
            problems,
            refused,
        })
    }

    pub fn files(&self) -> &[PathBuf] {
        &self.files
    }

    pub fn channel_ids(&self) -> impl Iterator<Item = &SeedId> {
        self.channels.keys()
    }

    /// One sensor per `NET.STA.LOC`, with its channels in component order;
    /// channels that are not seismic components (state of health, mass
    /// positions) or are a slower stream of the same instrument are left
    /// out and listed.
    pub fn sensors(&self) -> Result<Grouping> {
        let mut by_location: BTreeMap<String, Vec<SeedId>> = BTreeMap::new();
        let mut ignored = Vec::new();
        // Pressure channels make the sensors of a huddle of pressure
        // sensors; beside seismic ones they are left out (and said so).
        let seismic = self.channels.keys().any(|id| is_seismic(&id.channel));
        for id in self.channels.keys() {
            let why = if is_seismic(&id.channel) || (!seismic && is_pressure(&id.channel)) {
                by_location.entry(id.sensor()).or_default().push(id.clone());
                continue;
            } else if is_pressure(&id.channel) {
                "a pressure channel: used where no seismic channel is given"
            } else {
                "not a sensor's component: state of health, mass position or other"
            };
            ignored.push(LeftOut {
                id: id.clone(),
                why,
            });
        }
        let mut sensors = Vec::new();
        for (name, channels) in by_location {
            // Instruments by band + instrument code (e.g. "HN" of "HNZ").
            let mut streams: BTreeMap<String, Vec<SeedId>> = BTreeMap::new();
            for c in channels {
                let prefix: String = c.channel.chars().take(2).collect();
                let prefix = if c.channel.chars().count() == 3 {
                    prefix
                } else {
                    String::new()
                };
                streams.entry(prefix).or_default().push(c);
            }
            let instruments: std::collections::BTreeSet<char> =
                streams.keys().filter_map(|p| p.chars().nth(1)).collect();
            if instruments.len() > 1 {
                return Err(Error::Invalid(format!(
                    "{name} has channels of more than one instrument ({}); give the files of one instrument per location (e.g. only the {}? files), or a config that names the sensors",
                    streams
                        .keys()
                        .map(|p| format!("{p}?"))
                        .collect::<Vec<_>>()
                        .join(", "),
                    streams.keys().next().map(String::as_str).unwrap_or("")
                )));
            }
            // One instrument at several rates (BH? and LH?): the fastest.
            let rate = |p: &Vec<SeedId>| {
                self.channels
                    .get(&p[0])
                    .and_then(|e| e.first())
                    .map_or(0.0, |e| e.rate)
            };
            let best = streams
                .iter()
                .max_by(|a, b| rate(a.1).total_cmp(&rate(b.1)))
                .map(|(p, _)| p.clone())
                .expect("a location has channels");
            for (p, mut chans) in streams {
                if p == best {
                    chans.sort_by_key(|c| component_rank(&c.channel));
                    sensors.push(SensorGroup {
                        name: name.clone(),
                        channels: chans,
                    });
                } else {
                    ignored.extend(chans.into_iter().map(|id| LeftOut {
                        id,
                        why: "a slower stream of the same instrument",
                    }));
                }
            }
        }
        Ok(Grouping { sensors, ignored })
    }

    /// The one sample rate of `ids`, or an error naming where another starts.
    pub fn sample_rate(&self, ids: &[SeedId]) -> Result<f64> {
        let mut first: Option<(f64, &SeedId, &Entry)> = None;
        for id in ids {
            let Some(entries) = self.channels.get(id) else {
                return Err(Error::Invalid(format!(
                    "no records of {id} in {}; the files hold {}",
                    self.describe_files(),
                    self.channels
                        .keys()
                        .map(|k| k.to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                )));
            };
            for e in entries {
                match first {
                    None => first = Some((e.rate, id, e)),
                    Some((r, fid, fe)) if (e.rate - r).abs() > 1e-9 * r => {
                        return Err(Error::Invalid(format!(
                            "{id}: records at {} Hz from {} ({}, byte {}), but {fid} has {r} Hz from {} ({}, byte {}); one sensor needs one rate: give only the files of one rate (or resample them first)",
                            e.rate,
                            utc(e.start_ns),
                            self.files[e.file].display(),
                            e.offset,
                            utc(fe.start_ns),
                            self.files[fe.file].display(),
                            fe.offset
                        )));
                    }
                    _ => {}
                }
            }
        }
        first
            .map(|(r, ..)| r)
            .ok_or_else(|| Error::Invalid("no channels given".into()))
    }

    /// First and last instants (ns) of `ids`' records.
    pub fn span(&self, ids: &[SeedId]) -> Option<(i64, i64)> {
        let mut span: Option<(i64, i64)> = None;
        for e in ids.iter().filter_map(|id| self.channels.get(id)).flatten() {
            let end = e.start_ns + (e.samples as f64 * 1e9 / e.rate) as i64;
            span = Some(span.map_or((e.start_ns, end), |(a, b)| (a.min(e.start_ns), b.max(end))));
        }
        span
    }

    /// The earliest start of the latest-starting channel to the earliest
    /// end of the earliest-ending one: the stretch every channel covers.
    pub fn common_span(&self, ids: &[SeedId]) -> Option<(i64, i64)> {
        let spans: Vec<(i64, i64)> = ids
            .iter()
            .map(|id| self.span(std::slice::from_ref(id)))
            .collect::<Option<_>>()?;
        let start = spans.iter().map(|s| s.0).max()?;
        let end = spans.iter().map(|s| s.1).min()?;
        (end > start).then_some((start, end))
    }

    fn describe_files(&self) -> String {
        match self.files.len() {
            1 => self.files[0].display().to_string(),
            n => format!("{n} files"),
        }
    }

    /// Opens sensor `channels` for reading at `rate`. Their records' index
    /// moves to the sensor (a channel is one sensor's: ids are unique).
    pub fn open(&mut self, name: &str, channels: &[SeedId], rate: f64) -> MseedSensor {
        let refused: u64 = channels.iter().filter_map(|c| self.refused.get(c)).sum();
        let mut merger = ChannelMerger::new(channels.len(), rate);
        merger.counters.crc_failures = refused;
        MseedSensor {
            name: name.to_string(),
            files: Arc::clone(&self.files),
            lanes: channels
                .iter()
                .map(|id| Lane {
                    id: id.clone(),
                    entries: self.channels.remove(id).unwrap_or_default(),
                    next: 0,
                    open: None,
                })
                .collect(),
            merger,
            problems: Vec::new(),
            buf: Vec::new(),
        }
    }
}

/// One channel's records, and the next to decode.
struct Lane {
    id: SeedId,
    entries: Vec<Entry>,
    next: usize,
    /// The file this lane reads now (index, handle): one per lane, so a
    /// day in 15,000 small files costs a few descriptors, not 15,000.
    open: Option<(usize, File)>,
}

/// Samples each channel is decoded ahead of what has been emitted.
const AHEAD: usize = 4096;

/// A sensor's channels from miniSEED records, as blocks on the sample grid.
pub struct MseedSensor {
    name: String,
    files: Arc<Vec<PathBuf>>,
    lanes: Vec<Lane>,
    merger: ChannelMerger,
    /// Records that failed to decode (also counted as `crc_failures`).
    pub problems: Vec<Problem>,
    buf: Vec<u8>,
}

impl MseedSensor {
    /// Decodes lane `l`'s next record into the merger; false at its end.
    fn decode_next(&mut self, l: usize) -> Result<bool> {
        let Some(&e) = self.lanes[l].entries.get(self.lanes[l].next) else {
            return Ok(false);
        };
        self.lanes[l].next += 1;
        let path = &self.files[e.file];
        let lane = &mut self.lanes[l];
        if lane.open.as_ref().is_none_or(|(i, _)| *i != e.file) {
            lane.open = Some((e.file, File::open(path).at(path)?));
        }
        let file = &lane.open.as_ref().expect("opened above").1;
        self.buf.resize(e.length, 0);
        file.read_exact_at(&mut self.buf, e.offset).at(path)?;
        self.merger.counters.bytes += e.length as u64;
        match parse_record(&self.buf) {
            Ok(record) => self.merger.push(l, record.header.start_ns, &record.samples),
            Err(err) => {
                self.merger.counters.crc_failures += 1;
                if self.problems.len() < 100 {
                    self.problems.push(Problem {
                        path: path.clone(),
                        offset: e.offset,
                        message: format!("{}: {err}", self.lanes[l].id),
                    });
                }
            }
        }
        Ok(true)
    }
}

impl Source for MseedSensor {
    fn next(&mut self) -> Result<Next> {
        loop {
            // Every channel needs data before anything can be put side by side.
            // Decoding a few records ahead makes long blocks: the channels'
            // records end at different samples, and every block costs the
            // stages after it the same.
            let mut ended = false;
            for l in 0..self.lanes.len() {
                while self.merger.buffered(l) < AHEAD {
                    if !self.decode_next(l)? {
                        ended |= self.merger.buffered(l) == 0;
                        break;
                    }
                }
            }
            if ended {
                return Ok(Next::End);
            }
            if let Some(block) = self.merger.next_block() {
                return Ok(Next::Block(block));
            }
        }
    }

    fn counters(&self) -> StreamCounters {
        self.merger.counters
    }

    fn describe(&self) -> String {
        format!(
            "{} ({})",
            self.name,
            self.lanes
                .iter()
                .map(|l| l.id.channel.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        )
    }
}
