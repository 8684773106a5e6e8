//! A DataLink client that writes miniSEED records to a ringserver, each
//! acknowledged. A DataLink packet is `DL`, a header length byte, the
//! header (`WRITE <streamid> <start µs> <end µs> A <size>`) and the data;
//! the server answers `OK <value>` or `ERROR <value> <size>` and a message.
//! The server's `ID` reply names its packet size (`PACKETSIZE:512`): larger
//! records are split into records of that size before they are sent.

pub mod sender;

use std::io::{self, Read, Write};
use std::net::TcpStream;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Duration;

use crate::format::mseed::pack::{ChannelSpec, SampleSlice, pack_record};
use crate::format::mseed::{Samples, SeedId, parse_record};

/// What a server takes when its ID reply names no packet size.
pub const DEFAULT_PACKET_SIZE: usize = 512;

/// The longest OK or ERROR message taken from a server: ringserver's are
/// a line of text. A reply that claims more is refused unread (libdali
/// reads replies into a fixed buffer), never allocated.
pub const MAX_REPLY_MESSAGE: usize = 4096;

/// The packet sizes a server's ID may name: miniSEED records of 128 bytes
/// to 64 KiB; anything else is refused.
const PACKET_SIZES: std::ops::RangeInclusive<usize> = 128..=65536;

/// Why a record was not written.
#[derive(Debug)]
pub enum WriteError {
    /// The server answered ERROR for this record: the link itself is fine,
    /// and sending the record again would be refused again.
    Refused(String),
    /// The link failed (or the server broke the protocol): reconnect.
    Link(io::Error),
}

impl std::fmt::Display for WriteError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            WriteError::Refused(why) => write!(f, "the server refused the record: {why}"),
            WriteError::Link(e) => e.fmt(f),
        }
    }
}

pub struct DataLink {
    stream: TcpStream,
    /// How long a reply may take; the flag that gives it up, and for how
    /// long after it is set a reply is still waited for (0 during the
    /// handshake: a stopping daemon connects nothing; then the time a
    /// closing sender goes on sending).
    timeout: Duration,
    stop: Arc<AtomicBool>,
    pub grace: Duration,
    /// The server's ID reply, e.g. "ID DataLink 2018.078 :: DLPROTO:1.0 PACKETSIZE:512 WRITE".
    pub server: String,
    pub packet_size: usize,
}

fn protocol_error(what: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidData, what)
}

/// The stream ID ringserver files miniSEED 2 records under.
pub fn stream_id(id: &SeedId) -> String {
    format!(
        "{}_{}_{}_{}/MSEED",
        id.network, id.station, id.location, id.channel
    )
}

impl DataLink {
    /// Connects and identifies; `timeout` bounds the connection and every
    /// reply.
    pub fn connect(addr: &str, timeout: Duration) -> io::Result<DataLink> {
        Self::connect_until(addr, timeout, Arc::new(AtomicBool::new(false)))
    }

    /// As [`Self::connect`]; every wait looks at `stop` each
    /// [`crate::net::SLICE`], so a silent server never holds up a stopping
    /// daemon (issue #39: 30 s, a `link_timeout_s`, past systemd's 10 s).
    pub fn connect_until(
        addr: &str,
        timeout: Duration,
        stop: Arc<AtomicBool>,
    ) -> io::Result<DataLink> {
        let stream = crate::net::connect_until(addr, timeout, &stop)?;
        stream.set_read_timeout(Some(timeout.min(crate::net::SLICE)))?;
        let mut link = DataLink {
            stream,
            timeout,
            stop,
            grace: Duration::ZERO,
            server: String::new(),
            packet_size: DEFAULT_PACKET_SIZE,
        };
        let id = format!(
            "ID huddle:huddle:{}:{}",
            std::process::id(),
            std::env::consts::ARCH
        );
        link.send(&id, &[])?;
        let (header, _) = link.reply()?;
        if !header.starts_with("ID ") {
            return Err(protocol_error(format!(
                "the server answered {header:?} to ID"
            )));
        }
        if let Some(size) = header
            .split_whitespace()
            .find_map(|w| w.strip_prefix("PACKETSIZE:"))
            .and_then(|s| s.parse::<usize>().ok())
        {
            if !PACKET_SIZES.contains(&size) {
                return Err(protocol_error(format!(
                    "the server's ID names PACKETSIZE:{size}; a miniSEED record is {} to {} bytes",
                    PACKET_SIZES.start(),
                    PACKET_SIZES.end()
                )));
            }
            link.packet_size = size;
        }
        if !header.split_whitespace().any(|w| w == "WRITE") {
            return Err(protocol_error(format!(
                "the server does not let this host write ({header:?}); allow it (ringserver: WriteIP)"
            )));
        }
        link.server = header;
        Ok(link)
    }

    fn send(&mut self, header: &str, data: &[u8]) -> io::Result<()> {
        let len = u8::try_from(header.len())
            .map_err(|_| protocol_error(format!("a DataLink header of {} bytes", header.len())))?;
        let mut packet = Vec::with_capacity(3 + header.len() + data.len());
        packet.extend_from_slice(b"DL");
        packet.push(len);
        packet.extend_from_slice(header.as_bytes());
        packet.extend_from_slice(data);
        self.stream.write_all(&packet)
    }

    /// Fills `buf` from the server, in waits of a slice: within `timeout`
    /// in all, and given up `grace` after `stop` is set.
    fn read_full(&mut self, buf: &mut [u8]) -> io::Result<()> {
        let mut patience = crate::net::Patience::new(self.timeout, &self.stop, self.grace);
        let mut at = 0;
        while at < buf.len() {
            match self.stream.read(&mut buf[at..]) {
                Ok(0) => {
                    return Err(io::Error::new(
                        io::ErrorKind::UnexpectedEof,
                        "the server closed the link",
                    ));
                }
                Ok(n) => at += n,
                Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
                Err(e) => patience.again(e)?,
            }
        }
        Ok(())
    }

    /// One packet from the server: its header and data.
    fn reply(&mut self) -> io::Result<(String, Vec<u8>)> {
        let mut pre = [0u8; 3];
        self.read_full(&mut pre)?;
        if &pre[..2] != b"DL" {
            return Err(protocol_error(format!(
                "a reply starting {:?}, not \"DL\"",
                String::from_utf8_lossy(&pre[..2])
            )));
        }
        let mut header = vec![0u8; pre[2] as usize];
        self.read_full(&mut header)?;
        let header = String::from_utf8_lossy(&header).into_owned();
        // OK/ERROR replies carry a message of the size they state last.
        let mut data = Vec::new();
        let words: Vec<&str> = header.split_whitespace().collect();
        if matches!(words.first(), Some(&"OK") | Some(&"ERROR")) && words.len() >= 3 {
            let size: usize = words[2]
                .parse()
                .map_err(|_| protocol_error(format!("a reply {header:?}")))?;
            if size > MAX_REPLY_MESSAGE {
                return Err(protocol_error(format!(
                    "a reply {header:?} claims a message of {size} bytes, more than the {MAX_REPLY_MESSAGE} taken: not a DataLink server"
                )));
            }
            data.resize(size, 0);
            self.read_full(&mut data)?;
        }
        Ok((header, data))
    }

    /// Writes one record and waits for its acknowledgement. `start_ns` and
    /// `last_ns` are the times of its first and last samples.
    pub fn write(
        &mut self,
        id: &SeedId,
        start_ns: i64,
        last_ns: i64,
        record: &[u8],
    ) -> Result<(), WriteError> {
        let header = format!(
            "WRITE {} {} {} A {}",
            stream_id(id),
            start_ns.div_euclid(1000),
            last_ns.div_euclid(1000),
            record.len()
        );
        self.send(&header, record).map_err(WriteError::Link)?;
        let (reply, message) = self.reply().map_err(WriteError::Link)?;
        if reply.starts_with("OK") {
            Ok(())
        } else if reply.starts_with("ERROR") {
            Err(WriteError::Refused(format!(
                "{reply} {}",
                String::from_utf8_lossy(&message).trim()
            )))
        } else {
            Err(WriteError::Link(protocol_error(format!(
                "the server answered {reply:?} to a WRITE of {id}"
            ))))
        }
    }
}

/// A record as records of at most `size` bytes (a power of two from 128):
/// itself when it fits, else its samples packed again.
pub fn fit_records(record: &[u8], size: usize) -> Result<Vec<(i64, i64, Vec<u8>)>, String> {
    let parsed = parse_record(record).map_err(|e| e.to_string())?;
    let h = &parsed.header;
    let rate = h.sample_rate_hz;
    let last = |start: i64, n: usize| start + ((n.max(1) - 1) as f64 * 1e9 / rate).round() as i64;
    if record.len() <= size {
        return Ok(vec![(
            h.start_ns,
            last(h.start_ns, h.samples),
            record.to_vec(),
        )]);
    }
    let len = if size >= 128 {
        1usize << (usize::BITS - 1 - size.leading_zeros())
    } else {
        return Err(format!(
            "the server takes packets of {size} bytes, less than a 128-byte record"
        ));
    };
    let spec = ChannelSpec {
        id: h.id.clone(),
        sample_rate_hz: rate,
        record_len: len,
    };
    let mut out = Vec::new();
    let mut start = h.start_ns;
    let mut from = 0;
    let mut sequence = 1;
    while from < parsed.samples.len() {
        let (slice, previous) = match &parsed.samples {
            Samples::Int(v) => (
                SampleSlice::Int(&v[from..]),
                from.checked_sub(1).map(|i| v[i]),
            ),
            Samples::Float(v) => (SampleSlice::Float(&v[from..]), None),
        };
        let (bytes, used) = pack_record(&spec, sequence, start, slice, previous)
            .ok_or_else(|| format!("{}: cannot pack a {len}-byte record", h.id))?;
        out.push((start, last(start, used), bytes));
        from += used;
        start += (used as f64 * 1e9 / rate).round() as i64;
        sequence += 1;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_record_larger_than_the_servers_packets_is_split_without_a_sample_lost() {
        let id = SeedId::parse("XX.STA.00.HHZ").unwrap();
        let spec = ChannelSpec {
            id: id.clone(),
            sample_rate_hz: 100.0,
            record_len: 4096,
        };
        let samples: Vec<i32> = (0..3000).map(|i| (i * 7919 % 20011) - 10000).collect();
        let (big, used) =
            pack_record(&spec, 1, 1_000_000_000, SampleSlice::Int(&samples), None).unwrap();
        let parts = fit_records(&big, 512).unwrap();
        assert!(parts.len() > 1 && parts.iter().all(|(_, _, b)| b.len() == 512));
        let mut back = Vec::new();
        let mut next = 1_000_000_000;
        for (start, last, b) in &parts {
            let r = parse_record(b).unwrap();
            assert_eq!(r.header.start_ns, *start);
            assert_eq!(*start, next, "contiguous");
            let Samples::Int(v) = r.samples else { panic!() };
            assert_eq!(*last, start + (v.len() as i64 - 1) * 10_000_000);
            next = start + v.len() as i64 * 10_000_000;
            back.extend(v);
        }
        assert_eq!(back, samples[..used]);
        assert_eq!(fit_records(&big, 8192).unwrap().len(), 1);
        assert!(fit_records(&big, 64).is_err());
    }
}
