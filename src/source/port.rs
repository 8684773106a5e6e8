//! Byte sources: what a board reader reads from. Serial ports in the field,
//! files or anything else in tests, behind one small trait.

use std::future::Future;
use std::io;
use std::path::PathBuf;

use tokio::io::AsyncRead;

pub trait ByteSource: Send + 'static {
    type Stream: AsyncRead + Unpin + Send;
    /// Opens (or reopens) the source.
    fn open(&mut self) -> impl Future<Output = io::Result<Self::Stream>> + Send;
    /// For log lines: the port or path.
    fn describe(&self) -> String;
}

/// A board on a serial port: raw 8N1 at `baud`, no flow control. The path
/// may be a symlink (`/dev/serial/by-id/...`); it is resolved at each open.
pub struct SerialPort {
    pub path: PathBuf,
    pub baud: u32,
}

impl ByteSource for SerialPort {
    type Stream = tokio_serial::SerialStream;

    fn open(&mut self) -> impl Future<Output = io::Result<Self::Stream>> + Send {
        let path = self.path.to_string_lossy().into_owned();
        let baud = self.baud;
        async move {
            let builder = tokio_serial::new(path, baud)
                .data_bits(tokio_serial::DataBits::Eight)
                .parity(tokio_serial::Parity::None)
                .stop_bits(tokio_serial::StopBits::One)
                .flow_control(tokio_serial::FlowControl::None);
            tokio_serial::SerialStream::open(&builder).map_err(io::Error::from)
        }
    }

    fn describe(&self) -> String {
        self.path.display().to_string()
    }
}

/// A file read once to its end (then "unplugged"): recorded captures.
pub struct FileBytes {
    pub path: PathBuf,
}

impl ByteSource for FileBytes {
    type Stream = tokio::fs::File;

    fn open(&mut self) -> impl Future<Output = io::Result<Self::Stream>> + Send {
        tokio::fs::File::open(self.path.clone())
    }

    fn describe(&self) -> String {
        self.path.display().to_string()
    }
}
