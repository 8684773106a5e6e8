//! The streaming decoder: bytes in any chunking -> blocks, with resync and
//! counting. One `tokio_util` `Decoder` serves serial ports (through
//! `FramedRead`) and files (through [`BlockReader`]) alike.

use std::io::{self, Read};

use bytes::{Buf, BytesMut};
use tokio_util::codec::Decoder;

use super::ascii::{self, LineError};
use super::binary::{self, HEADER_LEN, SYNC};
use super::counters::{ContinuityTracker, StreamCounters};
use super::{Block, Record, WireFormat};

/// Decodes one board's stream. It consumes junk as soon as it can tell it is
/// junk, so it never holds more than one largest legal frame (or line).
#[derive(Debug, Clone)]
pub struct BoardDecoder {
    format: WireFormat,
    /// Channels an ASCII line must have (ASCII lines do not say).
    ascii_channels: usize,
    counters: StreamCounters,
    continuity: ContinuityTracker,
    /// ASCII: inside an over-long line, skipping to its end.
    discarding_line: bool,
}

impl BoardDecoder {
    pub fn binary() -> Self {
        Self::new(WireFormat::Binary, 0)
    }

    pub fn ascii(channels: usize) -> Self {
        Self::new(WireFormat::Ascii, channels)
    }

    /// A decoder for `format`; `channels` matters only for ASCII.
    pub fn new(format: WireFormat, channels: usize) -> Self {
        Self {
            format,
            ascii_channels: channels,
            counters: StreamCounters::default(),
            continuity: ContinuityTracker::default(),
            discarding_line: false,
        }
    }

    pub fn format(&self) -> WireFormat {
        self.format
    }

    /// The stream's health so far.
    pub fn counters(&self) -> &StreamCounters {
        &self.counters
    }

    fn skip(&mut self, buf: &mut BytesMut, n: usize) {
        buf.advance(n);
        self.counters.bytes += n as u64;
        self.counters.bytes_skipped += n as u64;
    }

    fn decode_binary(&mut self, buf: &mut BytesMut) -> Option<Block> {
        loop {
            match buf.windows(2).position(|w| w == SYNC) {
                Some(p) => self.skip(buf, p),
                None => {
                    // Keep a trailing A5: it may be the first half of a sync.
                    let keep = (buf.last() == Some(&SYNC[0])) as usize;
                    self.skip(buf, buf.len() - keep);
                    return None;
                }
            }
            if buf.len() < HEADER_LEN {
                return None;
            }
            let header_bytes: &[u8; HEADER_LEN] = buf[..HEADER_LEN].try_into().unwrap();
            let header = match binary::parse_header(header_bytes) {
                Ok(h) => h,
                Err(_) => {
                    self.counters.header_rejects += 1;
                    self.skip(buf, 1);
                    continue;
                }
            };
            let len = header.frame_len();
            if buf.len() < len {
                buf.reserve(len - buf.len());
                return None;
            }
            if !binary::crc_matches(&buf[..len]) {
                self.counters.crc_failures += 1;
                self.skip(buf, 1);
                continue;
            }
            let samples = binary::decode_payload(&header, &buf[HEADER_LEN..len - 4]);
            buf.advance(len);
            self.counters.bytes += len as u64;
            let continuity = self.continuity.frame(&header, &mut self.counters);
            return Some(Block {
                record: Record::Frame(binary::Frame { header, samples }),
                continuity,
            });
        }
    }

    fn decode_ascii(&mut self, buf: &mut BytesMut) -> Option<Block> {
        loop {
            let Some(end) = buf.iter().position(|&b| b == b'\n') else {
                if self.discarding_line || buf.len() > ascii::MAX_LINE_LEN {
                    if !self.discarding_line {
                        self.counters.header_rejects += 1;
                    }
                    self.discarding_line = true;
                    self.skip(buf, buf.len());
                }
                return None;
            };
            if self.discarding_line {
                self.discarding_line = false;
                self.skip(buf, end + 1);
                continue;
            }
            let parsed = ascii::parse_line(&buf[..end], self.ascii_channels);
            match parsed {
                Ok(line) => {
                    buf.advance(end + 1);
                    self.counters.bytes += end as u64 + 1;
                    let continuity = self.continuity.line(line.sample_index, &mut self.counters);
                    return Some(Block {
                        record: Record::Line(line),
                        continuity,
                    });
                }
                Err(LineError::Status) => {
                    buf.advance(end + 1);
                    self.counters.bytes += end as u64 + 1;
                    self.counters.status_lines += 1;
                }
                Err(e) => {
                    match e {
                        LineError::Checksum { .. } => self.counters.crc_failures += 1,
                        LineError::Malformed(_) => self.counters.header_rejects += 1,
                        LineError::Empty | LineError::Status => {}
                    }
                    self.skip(buf, end + 1);
                }
            }
        }
    }
}

impl Decoder for BoardDecoder {
    type Item = Block;
    type Error = io::Error;

    fn decode(&mut self, buf: &mut BytesMut) -> io::Result<Option<Block>> {
        Ok(match self.format {
            WireFormat::Binary => self.decode_binary(buf),
            WireFormat::Ascii => self.decode_ascii(buf),
            WireFormat::Mseed | WireFormat::Seedlink => {
                return Err(io::Error::new(
                    io::ErrorKind::InvalidInput,
                    "miniSEED is read record by record (the miniSEED source), not as a board stream",
                ));
            }
        })
    }

    /// At the end of the stream a partial frame or line is junk: it is
    /// skipped (a binary one byte at a time, since a real frame may start
    /// inside what looked like a long frame's header).
    fn decode_eof(&mut self, buf: &mut BytesMut) -> io::Result<Option<Block>> {
        loop {
            if let Some(block) = self.decode(buf)? {
                return Ok(Some(block));
            }
            match (self.format, buf.is_empty()) {
                (_, true) => return Ok(None),
                (WireFormat::Binary, false) => self.skip(buf, 1),
                (WireFormat::Ascii | WireFormat::Mseed | WireFormat::Seedlink, false) => {
                    let n = buf.len();
                    self.skip(buf, n);
                }
            }
        }
    }
}

/// A byte source read in chunks through its board's decoder: the
/// synchronous counterpart of `FramedRead`, for captures and replays.
pub struct BlockReader<R> {
    reader: R,
    decoder: BoardDecoder,
    buf: BytesMut,
    eof: bool,
}

impl<R: Read> BlockReader<R> {
    const CHUNK: usize = 64 * 1024;

    pub fn new(reader: R, decoder: BoardDecoder) -> Self {
        Self {
            reader,
            decoder,
            buf: BytesMut::with_capacity(Self::CHUNK),
            eof: false,
        }
    }

    /// The stream's health so far.
    pub fn counters(&self) -> &StreamCounters {
        self.decoder.counters()
    }

    /// The next good block, or None at the end of the source.
    pub fn next_block(&mut self) -> io::Result<Option<Block>> {
        loop {
            let block = if self.eof {
                self.decoder.decode_eof(&mut self.buf)?
            } else {
                self.decoder.decode(&mut self.buf)?
            };
            if block.is_some() || self.eof {
                return Ok(block);
            }
            let len = self.buf.len();
            self.buf.resize(len + Self::CHUNK, 0);
            let n = loop {
                match self.reader.read(&mut self.buf[len..]) {
                    Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                    other => break other,
                }
            };
            self.buf.truncate(len + n.as_ref().copied().unwrap_or(0));
            self.eof = n? == 0;
        }
    }
}
