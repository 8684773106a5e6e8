//! TCP links to the field's servers (SeedLink, DataLink): connected with
//! a bound on the connection and on every read and write, so a dead or
//! hung server is an error, never a hang.

use std::io;
use std::net::{TcpStream, ToSocketAddrs};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// The longest a link thread waits without looking at its stop flag:
/// SIGTERM ends every link within this (issue #39: a silent server held
/// the daemon's stop for 28-30 s, a `link_timeout_s` per wait).
pub const SLICE: Duration = Duration::from_millis(250);

/// As [`connect`], in attempts of [`SLICE`] that give up when `stop` is
/// set; reads and writes are then bounded by `timeout` (see
/// [`read_until_stopped`] for reads that look at `stop`).
pub fn connect_until(addr: &str, timeout: Duration, stop: &AtomicBool) -> io::Result<TcpStream> {
    let sock = addr
        .to_socket_addrs()?
        .next()
        .ok_or_else(|| io::Error::new(io::ErrorKind::NotFound, format!("{addr}: no address")))?;
    let started = Instant::now();
    let stream = loop {
        let left = timeout.saturating_sub(started.elapsed());
        match TcpStream::connect_timeout(&sock, left.min(SLICE).max(Duration::from_millis(1))) {
            Ok(s) => break s,
            Err(e) if e.kind() == io::ErrorKind::TimedOut && left > SLICE => {
                if stop.load(Ordering::Relaxed) {
                    return Err(stopping());
                }
            }
            Err(e) => return Err(e),
        }
    };
    stream.set_read_timeout(Some(timeout))?;
    stream.set_write_timeout(Some(timeout))?;
    stream.set_nodelay(true)?;
    Ok(stream)
}

/// The error of a wait given up because the link is stopping.
pub fn stopping() -> io::Error {
    io::Error::new(io::ErrorKind::Interrupted, "stopping")
}

/// How long one reply may still be waited for, read in waits of
/// [`SLICE`]: within `timeout` of its start, and for `grace` once `stop`
/// is set (0: not at all). What the SeedLink and DataLink clients share.
pub struct Patience<'a> {
    started: Instant,
    timeout: Duration,
    stop: &'a AtomicBool,
    grace: Duration,
    stop_seen: Option<Instant>,
}

impl<'a> Patience<'a> {
    pub fn new(timeout: Duration, stop: &'a AtomicBool, grace: Duration) -> Self {
        Self {
            started: Instant::now(),
            timeout,
            stop,
            grace,
            stop_seen: None,
        }
    }

    /// After a read that failed with `e`: Ok to read again (it timed out,
    /// and there is time left), else the error to give up with.
    pub fn again(&mut self, e: io::Error) -> io::Result<()> {
        if !timed_out(&e) {
            return Err(e);
        }
        if self.stop.load(Ordering::Relaxed)
            && self.stop_seen.get_or_insert_with(Instant::now).elapsed() >= self.grace
        {
            return Err(stopping());
        }
        if self.started.elapsed() >= self.timeout {
            return Err(e);
        }
        Ok(())
    }
}

/// Whether `e` is a read that timed out (nothing came within its wait).
pub fn timed_out(e: &io::Error) -> bool {
    matches!(
        e.kind(),
        io::ErrorKind::WouldBlock | io::ErrorKind::TimedOut
    )
}

/// Connects to `addr` (`host:port`) within `timeout`, which then bounds
/// each read and write too.
pub fn connect(addr: &str, timeout: Duration) -> io::Result<TcpStream> {
    let sock = addr
        .to_socket_addrs()?
        .next()
        .ok_or_else(|| io::Error::new(io::ErrorKind::NotFound, format!("{addr}: no address")))?;
    let stream = TcpStream::connect_timeout(&sock, timeout)?;
    stream.set_read_timeout(Some(timeout))?;
    stream.set_write_timeout(Some(timeout))?;
    stream.set_nodelay(true)?;
    Ok(stream)
}
