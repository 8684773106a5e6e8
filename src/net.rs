//! TCP links to the field's servers (SeedLink, DataLink): connected with
//! a bound on the connection and on every read and write, so a dead or
//! hung server is an error, never a hang.

use std::io;
use std::net::{TcpStream, ToSocketAddrs};
use std::time::Duration;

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
