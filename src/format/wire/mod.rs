//! The boards' wire formats (`docs/protocol.md`): binary frames and ASCII
//! lines, a streaming decoder that turns bytes in any chunking into blocks of
//! samples with per-stream health counters, and encoders for both formats.

pub mod ascii;
pub mod binary;
mod codec;
mod counters;

pub use codec::{BlockReader, BoardDecoder};
pub use counters::{Continuity, StreamCounters};

use serde::{Deserialize, Serialize};

/// Which of the two wire formats a board speaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum WireFormat {
    Binary,
    Ascii,
    /// miniSEED records (files in a config's `paths`), not a board's stream.
    Mseed,
    /// miniSEED records from a SeedLink server, live.
    Seedlink,
}

impl WireFormat {
    /// File extension of a capture in this format (fixture layout).
    pub fn capture_extension(self) -> &'static str {
        match self {
            WireFormat::Binary => "bin",
            WireFormat::Ascii => "txt",
            WireFormat::Mseed | WireFormat::Seedlink => "mseed",
        }
    }
}

impl std::fmt::Display for WireFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            WireFormat::Binary => "binary",
            WireFormat::Ascii => "ascii",
            WireFormat::Mseed => "mseed",
            WireFormat::Seedlink => "seedlink",
        })
    }
}

/// One decoded unit of a board's stream: a binary frame or an ASCII line,
/// with what the decoder learnt about its continuity with the one before.
#[derive(Debug, Clone, PartialEq)]
pub struct Block {
    pub record: Record,
    pub continuity: Continuity,
}

/// The decoded content of a block, by wire format.
#[derive(Debug, Clone, PartialEq)]
pub enum Record {
    Frame(binary::Frame),
    Line(ascii::Line),
    Series(Series),
}

/// Samples of a timed source (miniSEED records): one sensor's channels put
/// side by side on their common sample grid, with the time of the first.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub time_ns: i64,
    pub sample_rate_hz: f64,
    pub channels: usize,
    /// Grid position of the first sample (samples since 1970 at the rate).
    pub first_index: u64,
    /// In counts (or the records' float unit), sample-major.
    pub samples: Vec<f64>,
}

impl Block {
    /// Index of the block's first sample (samples per channel since power-up).
    pub fn first_index(&self) -> u64 {
        match &self.record {
            Record::Frame(f) => f.header.first_index,
            Record::Line(l) => l.sample_index,
            Record::Series(s) => s.first_index,
        }
    }

    /// Number of channels.
    pub fn channels(&self) -> usize {
        match &self.record {
            Record::Frame(f) => f.header.channels as usize,
            Record::Line(l) => l.values.len(),
            Record::Series(s) => s.channels,
        }
    }

    /// Samples in counts, sample-major (s0c0 s0c1 ... s1c0 ...).
    pub fn samples(&self) -> &[f64] {
        match &self.record {
            Record::Frame(f) => &f.samples,
            Record::Line(l) => &l.values,
            Record::Series(s) => &s.samples,
        }
    }

    /// Samples per channel.
    pub fn len(&self) -> usize {
        match &self.record {
            Record::Frame(f) => f.header.samples_per_channel as usize,
            Record::Line(_) => 1,
            Record::Series(s) => s.samples.len() / s.channels.max(1),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The frame header, for binary blocks.
    pub fn header(&self) -> Option<&binary::FrameHeader> {
        match &self.record {
            Record::Frame(f) => Some(&f.header),
            Record::Line(_) | Record::Series(_) => None,
        }
    }

    /// The sample rate the block states (binary frames and series).
    pub fn sample_rate_hz(&self) -> Option<f64> {
        match &self.record {
            Record::Frame(f) => Some(f.header.sample_rate_hz()),
            Record::Series(s) => Some(s.sample_rate_hz),
            Record::Line(_) => None,
        }
    }

    /// Board time of the first sample, when the board says its clock is valid.
    pub fn time_ns(&self) -> Option<i64> {
        if let Record::Series(s) = &self.record {
            return Some(s.time_ns);
        }
        self.header()
            .filter(|h| h.flags.time_valid())
            .map(|h| h.time_ns)
    }
}
