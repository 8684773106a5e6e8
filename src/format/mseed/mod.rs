//! miniSEED, the seismic data format: records of one channel's samples with
//! a SEED identifier, a start time and a rate. Versions 2.4 (fixed header,
//! blockettes 100/1000/1001) and 3 (FDSN 2023, CRC-32C); Steim-1, Steim-2,
//! int16, int32, float32 and float64 payloads.
//!
//! Written here rather than taken from a crate: the bindings to libmseed
//! need libclang at build time, and the pure-Rust crate panics on corrupt
//! records and ignores the v2 time correction. Every length and offset read
//! from a record is checked, so bad bytes give an error, never a panic.
//! ObsPy (libmseed) writes the test fixtures this reader is checked on.

pub mod file;
pub mod pack;
pub mod parse;
pub mod steim;

pub use parse::{RecordError, Scanned, parse_header, parse_record, scan};

/// Byte order of a record's header or payload.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ByteOrder {
    Big,
    Little,
}

/// Payload encodings this reader decodes (SEED codes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Encoding {
    Int16,
    Int32,
    Float32,
    Float64,
    Steim1,
    Steim2,
}

impl Encoding {
    pub fn from_code(code: u8) -> Option<Self> {
        Some(match code {
            1 => Encoding::Int16,
            3 => Encoding::Int32,
            4 => Encoding::Float32,
            5 => Encoding::Float64,
            10 => Encoding::Steim1,
            11 => Encoding::Steim2,
            _ => return None,
        })
    }

    pub fn code(self) -> u8 {
        match self {
            Encoding::Int16 => 1,
            Encoding::Int32 => 3,
            Encoding::Float32 => 4,
            Encoding::Float64 => 5,
            Encoding::Steim1 => 10,
            Encoding::Steim2 => 11,
        }
    }
}

/// A channel's SEED identifier: network, station, location, channel codes.
/// Blank network or location codes are kept as empty strings.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct SeedId {
    pub network: String,
    pub station: String,
    pub location: String,
    pub channel: String,
}

/// Whether `code` can be one code of a SEED id as huddle writes and names
/// them: at most 8 letters, digits or '-' (FDSN source identifiers allow
/// no more). A dot, space or '/' would make `NET.STA.LOC.CHA` ambiguous,
/// or a file name unsafe.
pub fn is_seed_code(code: &str) -> bool {
    code.len() <= 8 && code.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'-')
}

impl SeedId {
    /// Whether every code is one (`is_seed_code`), with a station and a
    /// channel: the only ids a record may give.
    pub fn is_valid(&self) -> bool {
        [&self.network, &self.station, &self.location, &self.channel]
            .iter()
            .all(|c| is_seed_code(c))
            && !self.station.is_empty()
            && !self.channel.is_empty()
    }

    /// `NET.STA.LOC`: the sensor a channel belongs to.
    pub fn sensor(&self) -> String {
        format!("{}.{}.{}", self.network, self.station, self.location)
    }

    /// Parses `NET.STA.LOC.CHA` (blank codes allowed).
    pub fn parse(s: &str) -> Option<SeedId> {
        let parts: Vec<&str> = s.split('.').collect();
        let [n, st, l, c] = parts[..] else {
            return None;
        };
        Some(SeedId {
            network: n.into(),
            station: st.into(),
            location: l.into(),
            channel: c.into(),
        })
    }
}

impl std::fmt::Display for SeedId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}.{}.{}.{}",
            self.network, self.station, self.location, self.channel
        )
    }
}

/// What a record's header says, before its payload is decoded.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordHeader {
    pub id: SeedId,
    /// First sample, ns since 1970 (time correction and B1001 applied).
    pub start_ns: i64,
    /// Samples per second (0 for records without samples).
    pub sample_rate_hz: f64,
    pub samples: usize,
    pub encoding: Option<Encoding>,
    /// Length of the whole record in bytes.
    pub length: usize,
    pub version: u8,
    /// v2: the sequence number field.
    pub sequence: u32,
}

impl RecordHeader {
    /// The time just after the last sample.
    pub fn end_ns(&self) -> i64 {
        if self.sample_rate_hz > 0.0 {
            self.start_ns + (self.samples as f64 * 1e9 / self.sample_rate_hz).round() as i64
        } else {
            self.start_ns
        }
    }
}

/// Decoded samples: integers stay integers (counts), floats stay floats.
#[derive(Debug, Clone, PartialEq)]
pub enum Samples {
    Int(Vec<i32>),
    Float(Vec<f64>),
}

impl Samples {
    pub fn len(&self) -> usize {
        match self {
            Samples::Int(v) => v.len(),
            Samples::Float(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Appends the samples as f64 to `out`.
    pub fn extend_f64(&self, out: &mut Vec<f64>) {
        match self {
            Samples::Int(v) => out.extend(v.iter().map(|&x| x as f64)),
            Samples::Float(v) => out.extend_from_slice(v),
        }
    }
}

/// A whole decoded record.
#[derive(Debug, Clone, PartialEq)]
pub struct DataRecord {
    pub header: RecordHeader,
    pub samples: Samples,
}

/// CRC-32C (Castagnoli), as miniSEED 3 uses.
pub fn crc32c(data: &[u8]) -> u32 {
    crc32c_parts(&[data])
}

/// CRC-32C of the concatenation of `parts`.
pub fn crc32c_parts(parts: &[&[u8]]) -> u32 {
    static TABLE: std::sync::OnceLock<[u32; 256]> = std::sync::OnceLock::new();
    let table = TABLE.get_or_init(|| {
        let mut t = [0u32; 256];
        for (i, e) in t.iter_mut().enumerate() {
            let mut c = i as u32;
            for _ in 0..8 {
                c = if c & 1 != 0 {
                    0x82F6_3B78 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
            *e = c;
        }
        t
    });
    !parts.iter().flat_map(|p| p.iter()).fold(!0u32, |c, &b| {
        table[((c ^ b as u32) & 0xFF) as usize] ^ (c >> 8)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crc32c_check_value() {
        assert_eq!(crc32c(b"123456789"), 0xE306_9283);
    }
}
