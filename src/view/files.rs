//! How the views open the outputs they read: regular files only, never
//! through a symlink at the last step and never waiting on a FIFO, and
//! read within a bound. An output directory may be anyone's (`huddle
//! serve DIR`): a FIFO named latest.json hung every route, a symlink to
//! /dev/zero aborted the server, and a symlink out of the directory was
//! served (issue #39); and estimates.jsonl grows for weeks, so a view
//! reads its tail, not all of it.

use std::fs::File;
use std::io::{self, Read, Seek, SeekFrom};
use std::os::unix::fs::OpenOptionsExt;
use std::path::Path;

/// The most of a file a view reads: the tail of estimates.jsonl for its
/// last record, the tail of the history, a whole latest.json.
pub(crate) const MAX_READ: u64 = 16 << 20;

/// Opens `path` for reading if it is a regular file: not through a symlink
/// (`O_NOFOLLOW`), and without waiting for a writer if it is a FIFO
/// (`O_NONBLOCK`, then refused as not regular).
pub(crate) fn open_regular(path: &Path) -> io::Result<File> {
    let file = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NOFOLLOW | libc::O_NONBLOCK)
        .open(path)?;
    if !file.metadata()?.is_file() {
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("{}: not a regular file", path.display()),
        ));
    }
    Ok(file)
}

/// A whole file of at most [`MAX_READ`] bytes.
pub(crate) fn read_bounded(path: &Path) -> io::Result<String> {
    let mut text = String::new();
    open_regular(path)?
        .take(MAX_READ)
        .read_to_string(&mut text)?;
    Ok(text)
}

/// The last [`MAX_READ`] bytes of a file, as text (a cut character at
/// the start is dropped).
pub(crate) fn read_tail(path: &Path) -> io::Result<String> {
    let mut file = open_regular(path)?;
    let len = file.metadata()?.len();
    file.seek(SeekFrom::Start(len.saturating_sub(MAX_READ)))?;
    let mut bytes = Vec::new();
    file.take(MAX_READ).read_to_end(&mut bytes)?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

/// The last complete record of estimates.jsonl at `path`, read from its
/// tail.
pub(crate) fn last_record(path: &Path) -> Option<(serde_json::Value, String)> {
    let text = read_tail(path).ok()?;
    text.lines()
        .rev()
        .find_map(|l| crate::view::tail::parse_record(l).map(|v| (v, format!("{l}\n"))))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A FIFO and a symlink are refused at once (no wait for a writer),
    /// a regular file is read, and a long one only to its bound.
    #[test]
    fn only_regular_files_are_read_and_never_waited_for() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("latest.json");
        let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
        // SAFETY: a valid, NUL-terminated path.
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
        assert!(read_bounded(&fifo).is_err());
        let link = dir.path().join("spectra.csv");
        std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
        assert!(read_bounded(&link).is_err());
        let real = dir.path().join("estimates.jsonl");
        std::fs::write(&real, "x".repeat(MAX_READ as usize + 10)).unwrap();
        assert_eq!(read_tail(&real).unwrap().len() as u64, MAX_READ);
    }
}
