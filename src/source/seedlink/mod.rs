//! A SeedLink 3 client, the protocol's wire layer: the handshake, a
//! station's selection, and the packets that follow (an 8-byte header of
//! "SL" and a 6-digit hex sequence number, then one 512-byte miniSEED
//! record). Blocking, with timeouts, over a `TcpStream`: one link per
//! thread. Resuming asks for the packet after the last one kept (checked
//! against ringserver: nothing again, nothing lost).
//!
//! A read that times out mid-packet keeps what it has: the next read
//! continues it. `INFO ID` is the keepalive; its answers (SLINFO packets)
//! show the server is there and are otherwise skipped.

mod channels;
pub mod link;
mod position;

use std::io::{self, BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

/// A SeedLink 3 data packet's record length.
pub const RECORD_LEN: usize = 512;
/// "SL" and six hex digits.
const HEADER_LEN: usize = 8;
/// Sequence numbers are 24 bits: they wrap after 0xFFFFFF.
pub const SEQUENCE_MODULUS: u32 = 1 << 24;

/// One data packet.
#[derive(Debug, Clone, PartialEq)]
pub struct Packet {
    pub sequence: u32,
    pub record: Vec<u8>,
}

/// What to ask a server for: one station's channels.
#[derive(Debug, Clone, PartialEq)]
pub struct Selection {
    pub network: String,
    pub station: String,
    /// SeedLink selectors, `LLCCC.T` with `?` wildcards (e.g. "10BH?.D"),
    /// or channel codes alone.
    pub selectors: Vec<String>,
}

/// Where to begin: after a sequence number kept earlier, at a time, or
/// with the next packet the server receives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    Next,
    /// After a packet taken earlier: its sequence number, and the data
    /// start of its record if known.
    After(u32, Option<i64>),
    /// ns since 1970.
    Time(i64),
}

pub struct Client {
    reader: BufReader<TcpStream>,
    /// The server's two HELLO lines (software and organisation).
    pub server: [String; 2],
    /// A packet read in part (a read timed out in the middle of it).
    partial: Vec<u8>,
    /// When the server last sent anything.
    heard: Instant,
    /// How long a reply may take, and the flag that gives it up.
    reply_wait: (Duration, Arc<AtomicBool>),
}

/// The longest reply line taken from a server (HELLO's two lines, OK,
/// ERROR): SeedLink's are a few dozen bytes.
pub const MAX_LINE: usize = 1024;

fn protocol_error(what: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidData, what)
}

/// `YYYY,MM,DD,hh,mm,ss`, SeedLink's time form.
fn seedlink_time(ns: i64) -> String {
    let t = crate::time::utc(ns);
    // 2026-06-01T00:00:00.000000000Z
    format!(
        "{},{},{},{},{},{}",
        &t[0..4],
        &t[5..7],
        &t[8..10],
        &t[11..13],
        &t[14..16],
        &t[17..19]
    )
}

impl Client {
    /// Connects and says HELLO; `timeout` bounds the connection, every
    /// reply and every wait for data.
    pub fn connect(addr: &str, timeout: Duration) -> io::Result<Client> {
        Self::connect_until(addr, timeout, Arc::new(AtomicBool::new(false)))
    }

    /// As [`Self::connect`]; until the data flow every wait looks at
    /// `stop` each [`crate::net::SLICE`], so a silent server never holds
    /// up a stopping daemon.
    pub fn connect_until(
        addr: &str,
        timeout: Duration,
        stop: Arc<AtomicBool>,
    ) -> io::Result<Client> {
        let stream = crate::net::connect_until(addr, timeout, &stop)?;
        stream.set_read_timeout(Some(timeout.min(crate::net::SLICE)))?;
        let mut client = Client {
            reader: BufReader::new(stream),
            server: [String::new(), String::new()],
            partial: Vec::with_capacity(HEADER_LEN + RECORD_LEN),
            heard: Instant::now(),
            reply_wait: (timeout, stop),
        };
        client.send("HELLO")?;
        client.server = [client.line()?, client.line()?];
        Ok(client)
    }

    fn send(&mut self, command: &str) -> io::Result<()> {
        let stream = self.reader.get_mut();
        stream.write_all(command.as_bytes())?;
        stream.write_all(b"\r\n")
    }

    /// One line of the server's, at most [`MAX_LINE`] bytes: a server
    /// that sends more with no end of line is refused, never read on
    /// without bound (libslink reads its replies into a fixed buffer too).
    fn line(&mut self) -> io::Result<String> {
        let mut line = Vec::new();
        let mut patience =
            crate::net::Patience::new(self.reply_wait.0, &self.reply_wait.1, Duration::ZERO);
        // Reads in waits of a slice (set at connect): what came of the
        // line stays in `line` across them.
        let n = loop {
            let room = (MAX_LINE as u64 + 1).saturating_sub(line.len() as u64);
            match (&mut self.reader).take(room).read_until(b'\n', &mut line) {
                Ok(_) => break line.len(),
                Err(e) => patience.again(e)?,
            }
        };
        if n == 0 {
            return Err(io::Error::new(
                io::ErrorKind::UnexpectedEof,
                "the server closed the link",
            ));
        }
        if line.last() != Some(&b'\n') && line.len() > MAX_LINE {
            return Err(protocol_error(format!(
                "a reply line of more than {MAX_LINE} bytes with no end, starting {:?}: not a SeedLink server",
                String::from_utf8_lossy(&line[..line.len().min(40)])
            )));
        }
        Ok(String::from_utf8_lossy(&line).trim_end().to_string())
    }

    /// Sends `command` and expects "OK".
    fn command(&mut self, command: &str) -> io::Result<()> {
        self.send(command)?;
        match self.line()?.as_str() {
            "OK" => Ok(()),
            other => Err(protocol_error(format!(
                "the server answered {other:?} to {command:?}"
            ))),
        }
    }

    /// Selects one station's channels and starts the data flow.
    pub fn subscribe(&mut self, selection: &Selection, start: Start) -> io::Result<()> {
        self.command(&format!(
            "STATION {} {}",
            selection.station, selection.network
        ))?;
        for s in &selection.selectors {
            self.command(&format!("SELECT {s}"))?;
        }
        match start {
            Start::Next => self.command("DATA")?,
            // DATA names the next packet wanted (ringserver starts with
            // it, as libslink expects): the one after the last kept.
            // With the data start of that packet too (as libslink sends
            // it), ringserver checks that its packet `seq` is still the one
            // we took; if not (its ring was discarded and numbered anew) it
            // starts from that time instead of from a stranger's packet.
            Start::After(seq, start_ns) => {
                let next = (seq + 1) % SEQUENCE_MODULUS;
                match start_ns {
                    Some(t) => self.command(&format!("DATA {next:06X} {}", seedlink_time(t)))?,
                    None => self.command(&format!("DATA {next:06X}"))?,
                }
            }
            Start::Time(ns) => self.command(&format!("TIME {}", seedlink_time(ns)))?,
        }
        self.send("END")
    }

    /// How long each wait for data may take from now on (short waits let
    /// a link thread look up to see if it should stop).
    pub fn set_wait(&mut self, wait: Duration) -> io::Result<()> {
        self.reader.get_ref().set_read_timeout(Some(wait))
    }

    /// Time since the server last sent anything.
    pub fn silent_for(&self) -> Duration {
        self.heard.elapsed()
    }

    /// The link is being held back on purpose (not read, so TCP stops the
    /// server): the silence so far is ours, not the server's.
    pub fn hold(&mut self) {
        self.heard = Instant::now();
    }

    /// Asks the server to say something (`INFO ID`): the keepalive of a
    /// quiet link.
    pub fn ping(&mut self) -> io::Result<()> {
        self.send("INFO ID")
    }

    /// The next data packet. A read timeout is `ErrorKind::WouldBlock` or
    /// `TimedOut`: nothing came within the timeout, the link may be fine,
    /// and what was read of a packet is kept for the next call.
    pub fn next_packet(&mut self) -> io::Result<Packet> {
        loop {
            let want = HEADER_LEN + RECORD_LEN;
            while self.partial.len() < want {
                let have = self.partial.len();
                self.partial.resize(want, 0);
                let n = match self.reader.read(&mut self.partial[have..]) {
                    Ok(n) => n,
                    Err(e) => {
                        self.partial.truncate(have);
                        return Err(e);
                    }
                };
                self.partial.truncate(have + n);
                if n == 0 {
                    return Err(io::Error::new(
                        io::ErrorKind::UnexpectedEof,
                        "the server closed the link",
                    ));
                }
                self.heard = Instant::now();
            }
            let header = &self.partial[..HEADER_LEN];
            if header.starts_with(b"SLINFO") {
                self.partial.clear();
                continue;
            }
            if &header[..2] != b"SL" {
                return Err(protocol_error(format!(
                    "a packet header {:?}, not \"SL\" and a sequence number",
                    String::from_utf8_lossy(header)
                )));
            }
            let hex = std::str::from_utf8(&header[2..]).unwrap_or("");
            let sequence = u32::from_str_radix(hex, 16).map_err(|_| {
                protocol_error(format!("a packet sequence number {hex:?} is not hex"))
            })?;
            let record = self.partial[HEADER_LEN..].to_vec();
            self.partial.clear();
            return Ok(Packet { sequence, record });
        }
    }
}

/// Packets between sequence number `from` (exclusive) and `to`, allowing
/// for the 24-bit wrap: what a resumed link should not see again, or how
/// many were missed.
pub fn sequence_distance(from: u32, to: u32) -> u32 {
    to.wrapping_sub(from) % SEQUENCE_MODULUS
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sequence_numbers_wrap_at_24_bits() {
        assert_eq!(sequence_distance(5, 9), 4);
        assert_eq!(sequence_distance(0xFF_FFFE, 1), 3);
        assert_eq!(
            seedlink_time(1_780_272_000_000_000_000),
            "2026,06,01,00,00,00"
        );
    }
}
