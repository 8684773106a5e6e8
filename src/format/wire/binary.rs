//! Binary frames (`protocol.md` section 1): header layout, validation,
//! payload decoding and encoding. Pure functions over byte slices; the
//! streaming and resync logic lives in the codec.

use serde::{Deserialize, Serialize};

/// The two sync bytes that open every frame.
pub const SYNC: [u8; 2] = [0xA5, 0x5A];
/// Bytes before the payload.
pub const HEADER_LEN: usize = 36;
/// Bytes of the trailing CRC-32.
pub const CRC_LEN: usize = 4;
/// Largest legal payload.
pub const MAX_PAYLOAD: usize = 65_536;
/// Largest legal frame: the most a decoder ever needs to hold.
pub const MAX_FRAME_LEN: usize = HEADER_LEN + MAX_PAYLOAD + CRC_LEN;
/// Largest channel count and samples per channel in one frame.
pub const MAX_CHANNELS: u8 = 16;
pub const MAX_SAMPLES_PER_CHANNEL: u16 = 4096;

/// How samples are packed in the payload.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SampleFormat {
    /// 3-byte two's complement.
    I24,
    I32,
    F32,
}

impl SampleFormat {
    pub fn from_code(code: u8) -> Option<Self> {
        match code {
            1 => Some(Self::I24),
            2 => Some(Self::I32),
            3 => Some(Self::F32),
            _ => None,
        }
    }

    pub fn code(self) -> u8 {
        match self {
            Self::I24 => 1,
            Self::I32 => 2,
            Self::F32 => 3,
        }
    }

    pub fn bytes(self) -> usize {
        match self {
            Self::I24 => 3,
            Self::I32 | Self::F32 => 4,
        }
    }

    /// The representable range in counts (f32 is unbounded for our purposes).
    pub fn range(self) -> (f64, f64) {
        match self {
            Self::I24 => (-8_388_608.0, 8_388_607.0),
            Self::I32 => (i32::MIN as f64, i32::MAX as f64),
            Self::F32 => (f32::MIN as f64, f32::MAX as f64),
        }
    }

    pub fn is_integer(self) -> bool {
        !matches!(self, Self::F32)
    }
}

impl std::fmt::Display for SampleFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::I24 => "i24",
            Self::I32 => "i32",
            Self::F32 => "f32",
        })
    }
}

/// The flags byte.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Flags(pub u8);

impl Flags {
    pub const TIME_VALID: u8 = 1 << 0;
    pub const CLIPPED: u8 = 1 << 1;
    pub const POWER_UP: u8 = 1 << 2;
    pub const OVERFLOW: u8 = 1 << 3;
    const KNOWN: u8 = 0x0F;

    pub fn time_valid(self) -> bool {
        self.0 & Self::TIME_VALID != 0
    }
    pub fn clipped(self) -> bool {
        self.0 & Self::CLIPPED != 0
    }
    pub fn power_up(self) -> bool {
        self.0 & Self::POWER_UP != 0
    }
    pub fn overflow(self) -> bool {
        self.0 & Self::OVERFLOW != 0
    }
}

/// Everything a frame says about itself besides its samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct FrameHeader {
    pub board_id: u8,
    pub channels: u8,
    pub format: SampleFormat,
    pub flags: Flags,
    pub samples_per_channel: u16,
    pub boot_id: u16,
    /// Nominal sample rate in millihertz.
    pub rate_mhz: u32,
    pub seq: u32,
    pub first_index: u64,
    /// Nanoseconds since 1970 UTC; meaningful only when `flags.time_valid()`.
    pub time_ns: i64,
}

impl FrameHeader {
    pub fn payload_len(&self) -> usize {
        self.samples_per_channel as usize * self.channels as usize * self.format.bytes()
    }

    pub fn frame_len(&self) -> usize {
        HEADER_LEN + self.payload_len() + CRC_LEN
    }

    pub fn sample_rate_hz(&self) -> f64 {
        self.rate_mhz as f64 / 1000.0
    }
}

/// A whole frame: header and samples in counts, sample-major.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub header: FrameHeader,
    pub samples: Vec<f64>,
}

/// Why a header was rejected.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum HeaderError {
    #[error("no sync bytes A5 5A")]
    NoSync,
    #[error("version {0}, expected 1")]
    Version(u8),
    #[error("channel count {0}, allowed 1-16")]
    Channels(u8),
    #[error("sample format code {0}, allowed 1-3")]
    Format(u8),
    #[error("flags {0:#04x} set undefined bits")]
    Flags(u8),
    #[error("reserved byte {0}, expected 0")]
    Reserved(u8),
    #[error("samples per channel {0}, allowed 1-4096")]
    Samples(u16),
    #[error("payload of {0} bytes exceeds 65536")]
    Payload(usize),
    #[error("sample rate 0")]
    Rate,
}

fn u16_at(b: &[u8], at: usize) -> u16 {
    u16::from_le_bytes([b[at], b[at + 1]])
}
fn u32_at(b: &[u8], at: usize) -> u32 {
    u32::from_le_bytes(b[at..at + 4].try_into().unwrap())
}
fn u64_at(b: &[u8], at: usize) -> u64 {
    u64::from_le_bytes(b[at..at + 8].try_into().unwrap())
}

/// Parses and range-checks the 36 header bytes (sync included).
pub fn parse_header(b: &[u8; HEADER_LEN]) -> Result<FrameHeader, HeaderError> {
    if b[0..2] != SYNC {
        return Err(HeaderError::NoSync);
    }
    if b[2] != 1 {
        return Err(HeaderError::Version(b[2]));
    }
    let channels = b[4];
    if channels == 0 || channels > MAX_CHANNELS {
        return Err(HeaderError::Channels(channels));
    }
    let format = SampleFormat::from_code(b[5]).ok_or(HeaderError::Format(b[5]))?;
    if b[6] & !Flags::KNOWN != 0 {
        return Err(HeaderError::Flags(b[6]));
    }
    if b[7] != 0 {
        return Err(HeaderError::Reserved(b[7]));
    }
    let samples_per_channel = u16_at(b, 8);
    if samples_per_channel == 0 || samples_per_channel > MAX_SAMPLES_PER_CHANNEL {
        return Err(HeaderError::Samples(samples_per_channel));
    }
    let header = FrameHeader {
        board_id: b[3],
        channels,
        format,
        flags: Flags(b[6]),
        samples_per_channel,
        boot_id: u16_at(b, 10),
        rate_mhz: u32_at(b, 12),
        seq: u32_at(b, 16),
        first_index: u64_at(b, 20),
        time_ns: u64_at(b, 28) as i64,
    };
    if header.payload_len() > MAX_PAYLOAD {
        return Err(HeaderError::Payload(header.payload_len()));
    }
    if header.rate_mhz == 0 {
        return Err(HeaderError::Rate);
    }
    Ok(header)
}

/// CRC-32 of a whole frame as the spec defines it: everything after the sync
/// and before the CRC.
pub fn frame_crc(frame_without_crc: &[u8]) -> u32 {
    crc32fast::hash(&frame_without_crc[2..])
}

/// Checks the CRC of a complete frame (`bytes.len() == header.frame_len()`).
pub fn crc_matches(bytes: &[u8]) -> bool {
    let body = bytes.len() - CRC_LEN;
    frame_crc(&bytes[..body]) == u32_at(bytes, body)
}

/// Decodes the payload of a complete, CRC-checked frame.
pub fn decode_payload(header: &FrameHeader, payload: &[u8]) -> Vec<f64> {
    let n = header.samples_per_channel as usize * header.channels as usize;
    let mut out = Vec::with_capacity(n);
    match header.format {
        SampleFormat::I24 => decode_i24(payload, &mut out),
        SampleFormat::I32 => out.extend(
            payload
                .chunks_exact(4)
                .map(|c| i32::from_le_bytes(c.try_into().unwrap()) as f64),
        ),
        SampleFormat::F32 => out.extend(
            payload
                .chunks_exact(4)
                .map(|c| f32::from_le_bytes(c.try_into().unwrap()) as f64),
        ),
    }
    out
}

/// Appends the 24-bit little-endian samples of `payload` to `out`, as
/// f64 (exactly: every i24 is an f64). Four at a time with AVX2 where the
/// CPU has it (the scalar loop was a tenth of a replay's main thread), the
/// rest one by one.
fn decode_i24(payload: &[u8], out: &mut Vec<f64>) {
    let mut done = 0;
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, checked just above.
        done = unsafe { decode_i24_avx2(payload, out) };
    }
    out.extend(
        payload[done..]
            .chunks_exact(3)
            .map(|c| (i32::from_le_bytes([0, c[0], c[1], c[2]]) >> 8) as f64),
    );
}

/// [`decode_i24`]'s samples four at a time: each 3-byte sample moved to
/// the top of a 32-bit lane, shifted down with its sign, and converted.
/// Returns the bytes decoded: a whole number of samples, and never a load
/// past the payload's end (each reads 16 bytes to use 12).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn decode_i24_avx2(payload: &[u8], out: &mut Vec<f64>) -> usize {
    use std::arch::x86_64::*;
    // Byte i of a lane from payload byte `m`, 0x80 for a zero byte.
    let spread = _mm_setr_epi8(-128, 0, 1, 2, -128, 3, 4, 5, -128, 6, 7, 8, -128, 9, 10, 11);
    let mut at = 0;
    let mut four = [0.0f64; 4];
    while at + 16 <= payload.len() {
        // SAFETY: `at + 16 <= payload.len()`, so the 16 bytes read are the
        // payload's; `four` holds the four f64 written.
        unsafe {
            let bytes = _mm_loadu_si128(payload.as_ptr().add(at) as *const __m128i);
            let lanes = _mm_srai_epi32::<8>(_mm_shuffle_epi8(bytes, spread));
            _mm256_storeu_pd(four.as_mut_ptr(), _mm256_cvtepi32_pd(lanes));
        }
        out.extend_from_slice(&four);
        at += 12;
    }
    at
}

/// Appends the encoded frame to `out`. Integer formats round and saturate to
/// their range: callers clip (and set the clipped flag) before.
pub fn encode(frame: &Frame, out: &mut Vec<u8>) {
    let h = &frame.header;
    debug_assert_eq!(
        frame.samples.len(),
        h.samples_per_channel as usize * h.channels as usize
    );
    let start = out.len();
    out.extend_from_slice(&SYNC);
    out.extend_from_slice(&[1, h.board_id, h.channels, h.format.code(), h.flags.0, 0]);
    out.extend_from_slice(&h.samples_per_channel.to_le_bytes());
    out.extend_from_slice(&h.boot_id.to_le_bytes());
    out.extend_from_slice(&h.rate_mhz.to_le_bytes());
    out.extend_from_slice(&h.seq.to_le_bytes());
    out.extend_from_slice(&h.first_index.to_le_bytes());
    out.extend_from_slice(&h.time_ns.to_le_bytes());
    let (lo, hi) = h.format.range();
    for &v in &frame.samples {
        match h.format {
            SampleFormat::I24 => {
                let c = v.round().clamp(lo, hi) as i32;
                out.extend_from_slice(&c.to_le_bytes()[..3]);
            }
            SampleFormat::I32 => {
                out.extend_from_slice(&(v.round().clamp(lo, hi) as i32).to_le_bytes())
            }
            SampleFormat::F32 => out.extend_from_slice(&(v as f32).to_le_bytes()),
        }
    }
    let crc = frame_crc(&out[start..]);
    out.extend_from_slice(&crc.to_le_bytes());
}

#[cfg(test)]
mod tests {
    use super::decode_i24;
    use rand::{RngExt, SeedableRng};

    /// Four at a time or one by one, every sample is its i24 value: the
    /// extremes, zero, and pseudo-random ones, at every payload length
    /// from 0 to 40 samples (so that every tail comes up).
    #[test]
    fn i24_samples_decode_to_their_values() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(24);
        let mut values: Vec<i32> = vec![-8_388_608, 8_388_607, 0, -1, 1];
        while values.len() < 40 {
            values.push(rng.random_range(-8_388_608..=8_388_607));
        }
        for n in 0..=values.len() {
            let payload: Vec<u8> = values[..n]
                .iter()
                .flat_map(|v| v.to_le_bytes()[..3].to_vec())
                .collect();
            let mut out = vec![7.0];
            decode_i24(&payload, &mut out);
            let want: Vec<f64> = std::iter::once(7.0)
                .chain(values[..n].iter().map(|&v| v as f64))
                .collect();
            assert_eq!(out, want, "{n} samples");
        }
    }
}
