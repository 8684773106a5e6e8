//! Reading an inventory, whatever its form: FDSN StationXML or RESP
//! files, one file or a directory of them. A dataless SEED volume is
//! refused with the one-line ObsPy command that converts it, since a
//! field engineer given one by a network operator should not be stuck.

use std::path::Path;

use super::stationxml::ChannelEpoch;
use crate::error::{Error, IoContext, Result};

/// The largest inventory file read (StationXML of a large network is tens
/// of megabytes).
const MAX_FILE_BYTES: u64 = 256 << 20;

/// Every channel epoch of the inventory at `path`.
pub fn read(path: &Path) -> Result<Vec<ChannelEpoch>> {
    let meta = std::fs::metadata(path).at(path)?;
    if !meta.is_dir() {
        return read_file(path, meta.len());
    }
    let mut files: Vec<_> = std::fs::read_dir(path)
        .at(path)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| !n.starts_with('.'))
        })
        .collect();
    files.sort();
    let mut out = Vec::new();
    for f in files {
        match std::fs::metadata(&f) {
            Ok(m) if m.is_file() => out.extend(read_file(&f, m.len())?),
            _ => continue,
        }
    }
    if out.is_empty() {
        return Err(Error::Invalid(format!(
            "{}: no StationXML or RESP file in this directory",
            path.display()
        )));
    }
    Ok(out)
}

fn read_file(path: &Path, len: u64) -> Result<Vec<ChannelEpoch>> {
    if len > MAX_FILE_BYTES {
        return Err(Error::Invalid(format!(
            "{}: {len} bytes, more than an inventory of {MAX_FILE_BYTES} is read; give the stations of the huddle only",
            path.display()
        )));
    }
    let bytes = std::fs::read(path).at(path)?;
    if bytes.len() >= 8 && bytes[..6].iter().all(u8::is_ascii_digit) && bytes[6] == b'V' {
        let p = path.display();
        return Err(Error::Invalid(format!(
            "{p}: a dataless SEED volume, which huddle does not read; convert it with ObsPy: python3 -c \"from obspy import read_inventory; read_inventory('{p}').write('{p}.xml', 'STATIONXML')\""
        )));
    }
    let text = String::from_utf8_lossy(&bytes);
    if super::resp::looks_like_resp(&text) {
        super::resp::parse(&text, path)
    } else {
        super::stationxml::parse(&text, path)
    }
}
