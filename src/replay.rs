//! `huddle replay`: a fixture's captures through the same pipeline the
//! daemon runs, as fast as possible or paced like live hardware.

use std::fs::File;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::config::Config;
use crate::error::{Error, IoContext, Result};
use crate::fixture;
use crate::output::Outputs;
use crate::pipeline::Pipeline;
use crate::report::Record;
use crate::wire::{Block, BlockReader, BoardDecoder, StreamCounters};

/// How fast to replay.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Speed {
    Max,
    /// Times real time (1.0 paces like live hardware).
    Factor(f64),
}

/// One capture file, read in chunks through its board's decoder.
pub struct FileSource {
    path: PathBuf,
    reader: BlockReader<File>,
}

impl FileSource {
    pub fn open(path: &Path, decoder: BoardDecoder) -> Result<Self> {
        Ok(Self {
            path: path.to_owned(),
            reader: BlockReader::new(File::open(path).at(path)?, decoder),
        })
    }

    pub fn counters(&self) -> &StreamCounters {
        self.reader.counters()
    }

    /// The next good block, or None at the end of the file.
    pub fn next_block(&mut self) -> Result<Option<Block>> {
        self.reader.next_block().at(&self.path)
    }
}

/// What a replay ends with.
pub struct ReplayResult {
    pub final_record: Record,
    /// FFT bins of the spectra (segment_len / 2 + 1).
    pub bins: usize,
    pub updates: usize,
    pub out_dir: PathBuf,
}

/// Replays the fixture at `dir`.
pub fn replay(
    dir: &Path,
    config: Option<&Path>,
    out: Option<&Path>,
    speed: Speed,
) -> Result<ReplayResult> {
    let config = fixture::load_config(dir, config)?;
    let mut sources = open_sources(dir, &config)?;
    let out_dir = out.map_or_else(|| config.output.dir.clone(), Path::to_owned);
    let mut pipeline = Pipeline::new(&config);
    let mut outputs = Outputs::open(&out_dir, pipeline.layout(), true)?;
    let mut ended = vec![false; sources.len()];
    let started = Instant::now();
    let mut updates = 0;
    loop {
        // Read from the sensor furthest behind; stop when one has ended,
        // since nothing more can be aligned after that.
        if ended.iter().any(|&e| e) {
            break;
        }
        let next = (0..sources.len())
            .min_by_key(|&s| pipeline.buffered_end(s).unwrap_or(i64::MIN))
            .unwrap();
        let Some(block) = sources[next].next_block()? else {
            ended[next] = true;
            continue;
        };
        if let Err(m) = pipeline.push(next, &block) {
            let src = &sources[next];
            return Err(Error::Invalid(format!(
                "{}: near byte {}: {m}; {}",
                src.path.display(),
                src.counters().bytes,
                match m {
                    crate::align::Mismatch::Channels { .. } => format!(
                        "fix sensor {:?}'s channels in the config, or put the right capture in the fixture",
                        config.sensor[next].name
                    ),
                    crate::align::Mismatch::SampleRate { found, .. } => format!(
                        "set sample_rate_hz = {found} in the config if the boards run at that rate"
                    ),
                }
            )));
        }
        let snaps = pipeline.take_updates();
        updates += write_updates(&mut outputs, &pipeline, &snaps, &sources)?;
        if let Speed::Factor(x) = speed {
            let due = started + Duration::from_secs_f64(pipeline.aligned_seconds() / x);
            if let Some(wait) = due.checked_duration_since(Instant::now()) {
                std::thread::sleep(wait);
            }
        }
    }
    let (rest, cumulative) = pipeline.finish();
    updates += write_updates(&mut outputs, &pipeline, &rest, &sources)?;
    let Some(snap) = cumulative else {
        return Err(Error::Invalid(format!(
            "{}: too little aligned data for one segment: {} samples aligned across all sensors, spectra.segment_len is {}; record longer, check that the captures overlap in {}, or lower segment_len",
            dir.display(),
            pipeline.aligned_samples(),
            config.spectra.segment_len,
            match config.align {
                crate::config::Align::Time => "time",
                crate::config::Align::Index => "sample index",
            }
        )));
    };
    let counters: Vec<StreamCounters> = sources.iter().map(|s| *s.counters()).collect();
    let final_record = Record::new(&pipeline, &snap, &counters, true);
    outputs.write_record(&final_record)?;
    outputs.finish(&snap.estimates.matrix)?;
    Ok(ReplayResult {
        final_record,
        bins: config.spectra.segment_len / 2 + 1,
        updates: updates + 1,
        out_dir,
    })
}

/// Writes the records of `snaps` and hands their spectra to the writer.
fn write_updates(
    outputs: &mut Outputs,
    pipeline: &Pipeline,
    snaps: &[crate::pipeline::Snapshot],
    sources: &[FileSource],
) -> Result<usize> {
    if snaps.is_empty() {
        return Ok(0);
    }
    let counters: Vec<StreamCounters> = sources.iter().map(|s| *s.counters()).collect();
    for snap in snaps {
        outputs.write_record(&Record::new(pipeline, snap, &counters, false))?;
        outputs.post_spectra(&snap.estimates.matrix);
    }
    Ok(snaps.len())
}

/// Opens every sensor's capture; all missing ones are named at once.
fn open_sources(dir: &Path, config: &Config) -> Result<Vec<FileSource>> {
    let mut missing = Vec::new();
    let mut sources = Vec::new();
    for s in &config.sensor {
        let path = fixture::capture_path(dir, s);
        if !path.is_file() {
            missing.push(format!(
                "{} (sensor {:?}, format = \"{}\")",
                path.display(),
                s.name,
                s.format
            ));
            continue;
        }
        sources.push(FileSource::open(
            &path,
            BoardDecoder::new(s.format, s.channels.len()),
        )?);
    }
    if !missing.is_empty() {
        return Err(Error::Invalid(format!(
            "missing capture(s): {}; a fixture holds one capture per sensor named <sensor>.bin (binary) or <sensor>.txt (ascii)",
            missing.join(", ")
        )));
    }
    Ok(sources)
}
