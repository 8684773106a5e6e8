//! The crate's error: every variant's message names the file (and where
//! known the line or byte offset) and what to do about it.

use std::io;
use std::path::{Path, PathBuf};

use crate::config::ConfigError;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error("{0}")]
    Config(#[from] ConfigError),
    #[error("{}: {source}", path.display())]
    Io { path: PathBuf, source: io::Error },
    /// Input that is readable but wrong; the message says where and the fix.
    #[error("{0}")]
    Invalid(String),
    /// A command-line mistake (exit 64, EX_USAGE).
    #[error("{0}")]
    Usage(String),
}

impl Error {
    pub fn io(path: &Path, source: io::Error) -> Self {
        Error::Io {
            path: path.to_owned(),
            source,
        }
    }

    /// The process exit status for this error (sysexits.h: 78 is EX_CONFIG,
    /// 65 EX_DATAERR, 74 EX_IOERR, 64 EX_USAGE).
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Config(_) => 78,
            Error::Io { .. } => 74,
            Error::Invalid(_) => 65,
            Error::Usage(_) => 64,
        }
    }
}

pub type Result<T> = std::result::Result<T, Error>;

/// Attaches a path to io errors.
pub trait IoContext<T> {
    fn at(self, path: &Path) -> Result<T>;
}

impl<T> IoContext<T> for io::Result<T> {
    fn at(self, path: &Path) -> Result<T> {
        self.map_err(|e| Error::io(path, e))
    }
}
