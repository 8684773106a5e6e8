//! Captures: the raw bytes of one board's serial stream, as files. Reading
//! one through the decoder gives its summary (`huddle inspect`) and samples.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use serde::Serialize;

use crate::error::{Error, IoContext, Result};
use crate::format::wire::binary::SampleFormat;
use crate::format::wire::{Block, BlockReader, BoardDecoder, StreamCounters, WireFormat, ascii};

/// What `huddle inspect` reports of a capture.
#[derive(Debug, Clone, Serialize)]
pub struct CaptureSummary {
    pub path: String,
    pub format: WireFormat,
    /// Binary only: the sample format(s) seen.
    pub sample_formats: Vec<SampleFormat>,
    /// Binary only: board ids seen (one, unless captures were mixed up).
    pub board_ids: Vec<u8>,
    /// Channel counts seen (one, for a sane capture).
    pub channels: Vec<usize>,
    /// From the frames (binary) or `--sample-rate` (ASCII).
    pub sample_rate_hz: Option<f64>,
    pub first_index: u64,
    pub last_index: u64,
    pub first_time_ns: Option<i64>,
    pub last_time_ns: Option<i64>,
    pub first_time_utc: Option<String>,
    pub last_time_utc: Option<String>,
    /// Samples per channel decoded.
    pub samples: u64,
    /// Samples / sample rate.
    pub duration_s: Option<f64>,
    pub counters: StreamCounters,
}

/// How to read a capture.
#[derive(Debug, Clone, Copy)]
pub struct ReadOptions {
    pub format: WireFormat,
    /// Channels per ASCII line.
    pub ascii_channels: usize,
    /// Sample rate for ASCII captures, which carry none.
    pub sample_rate_hz: Option<f64>,
}

/// Time of sample `s` of a block, when the block's time is valid.
pub fn sample_time_ns(block: &Block, s: usize) -> Option<i64> {
    let h = block.header()?;
    let t0 = block.time_ns()?;
    Some(t0 + (s as f64 * 1e9 / h.sample_rate_hz()).round() as i64)
}

/// Decodes a whole capture, calling `on_block` for every good block, and
/// returns the stream's counters.
pub fn decode_file(
    path: &Path,
    opts: &ReadOptions,
    mut on_block: impl FnMut(Block),
) -> Result<StreamCounters> {
    let file = File::open(path).at(path)?;
    let mut reader = BlockReader::new(file, BoardDecoder::new(opts.format, opts.ascii_channels));
    while let Some(block) = reader.next_block().at(path)? {
        on_block(block);
    }
    Ok(*reader.counters())
}

/// Reads a capture and summarises it; optionally writes its samples as CSV
/// (`index,time_ns,ch0,...`). A file with no good frame is an error that
/// says what the file looks like instead.
pub fn inspect(
    path: &Path,
    opts: &ReadOptions,
    samples_csv: Option<&Path>,
) -> Result<CaptureSummary> {
    let mut csv = match samples_csv {
        Some(p) => Some((BufWriter::new(File::create(p).at(p)?), p)),
        None => None,
    };
    let mut csv_error = None;
    let mut s = CaptureSummary {
        path: path.display().to_string(),
        format: opts.format,
        sample_formats: Vec::new(),
        board_ids: Vec::new(),
        channels: Vec::new(),
        sample_rate_hz: opts.sample_rate_hz,
        first_index: 0,
        last_index: 0,
        first_time_ns: None,
        last_time_ns: None,
        first_time_utc: None,
        last_time_utc: None,
        samples: 0,
        duration_s: None,
        counters: StreamCounters::default(),
    };
    let mut first = true;
    let counters = decode_file(path, opts, |block| {
        if let Some(h) = block.header() {
            push_new(&mut s.sample_formats, h.format);
            push_new(&mut s.board_ids, h.board_id);
            s.sample_rate_hz.get_or_insert(h.sample_rate_hz());
        }
        push_new(&mut s.channels, block.channels());
        if first {
            s.first_index = block.first_index();
            s.first_time_ns = sample_time_ns(&block, 0);
            first = false;
        }
        s.last_index = block.first_index() + block.len() as u64 - 1;
        s.last_time_ns = sample_time_ns(&block, block.len() - 1);
        if let (Some((w, p)), None) = (&mut csv, &csv_error) {
            if let Err(e) = write_samples(w, &block) {
                csv_error = Some(Error::io(p, e));
            }
        }
    })?;
    if let Some(e) = csv_error {
        return Err(e);
    }
    if let Some((mut w, p)) = csv {
        w.flush().at(p)?;
    }
    s.counters = counters;
    if s.counters.frames == 0 {
        return Err(Error::Invalid(not_a_capture(path, opts, &s.counters)));
    }
    s.samples = s.counters.samples;
    s.duration_s = s.sample_rate_hz.map(|r| s.samples as f64 / r);
    s.first_time_utc = s.first_time_ns.map(crate::time::utc);
    s.last_time_utc = s.last_time_ns.map(crate::time::utc);
    Ok(s)
}

fn push_new<T: PartialEq>(v: &mut Vec<T>, x: T) {
    if !v.contains(&x) {
        v.push(x);
    }
}

fn write_samples(w: &mut impl Write, block: &Block) -> std::io::Result<()> {
    let ch = block.channels();
    for (s, row) in block.samples().chunks_exact(ch).enumerate() {
        write!(w, "{},", block.first_index() + s as u64)?;
        if let Some(t) = sample_time_ns(block, s) {
            write!(w, "{t}")?;
        }
        for v in row {
            write!(w, ",{v}")?;
        }
        writeln!(w)?;
    }
    Ok(())
}

/// Explains a file in which no good frame or line was found.
fn not_a_capture(path: &Path, opts: &ReadOptions, c: &StreamCounters) -> String {
    let p = path.display();
    if c.bytes == 0 {
        return format!("{p}: the file is empty; a capture holds the bytes a board sent");
    }
    match opts.format {
        WireFormat::Mseed | WireFormat::Seedlink => {
            format!("{p}: miniSEED is not a board capture; replay it with `huddle replay {p}`")
        }
        WireFormat::Binary => {
            let hint = ascii_channel_guess(path)
                .map(|n| {
                    format!(
                        "; it looks like an ASCII capture with {n} channels: try --format ascii --channels {n}"
                    )
                })
                .unwrap_or_else(|| {
                    "; is it a capture of a board's serial stream? (ASCII captures need --format ascii --channels N)".into()
                });
            format!(
                "{p}: no valid binary frame in {} bytes ({} CRC failures, {} header rejects){hint}",
                c.bytes, c.crc_failures, c.header_rejects
            )
        }
        WireFormat::Ascii => {
            let hint = match ascii_channel_guess(path) {
                Some(n) if n != opts.ascii_channels => {
                    format!("; its lines have {n} channels: try --channels {n}")
                }
                _ => "; lines are <index>,<ch0>,...[*HH]".into(),
            };
            format!(
                "{p}: no valid ASCII data line with {} channels in {} bytes ({} checksum failures, {} malformed lines){hint}",
                opts.ascii_channels, c.bytes, c.crc_failures, c.header_rejects
            )
        }
    }
}

/// The channel count of the first ASCII data line in the file's first bytes
/// that parses, if any.
fn ascii_channel_guess(path: &Path) -> Option<usize> {
    let mut head = vec![0u8; 64 * 1024];
    let n = std::io::Read::read(&mut File::open(path).ok()?, &mut head).ok()?;
    head[..n].split(|&b| b == b'\n').find_map(|line| {
        let fields = line.split(|&b| b == b',').count();
        (fields >= 2)
            .then(|| ascii::parse_line(line, fields - 1).ok())
            .flatten()
            .map(|l| l.values.len())
    })
}
