//! Walking a miniSEED file in bounded pieces. [`super::scan`] walks bytes
//! in memory; a file of 2 GiB read whole would cost 2 GiB. Here the file
//! is read a window at a time, a record cut by the window's end is read
//! again at the start of the next, and junk that runs across a window's
//! end is reported once, so the walk gives what `scan` of the whole file
//! would, in memory of the window (or of the longest record).

use std::fs::File;
use std::io;
use std::os::unix::fs::FileExt;

use super::parse::{RecordError, Scanned, scan};

/// The window a file is read in.
pub const WINDOW: usize = 4 << 20;
/// The longest record a window grows to hold; a longer one (that the file
/// does hold) is reported as truncated where it starts, and the walk goes
/// on after its first byte: the one place where the walk in pieces
/// differs from the walk of the whole.
const MAX_RECORD: usize = 64 << 20;
/// How far back of a window's end junk is looked at again: a record start
/// needs up to this many bytes to be told from junk.
const OVERLAP: u64 = 256;

/// Calls `each` with every record (or problem) of `file`, offsets from the
/// file's start, reading `window` bytes at a time. Returns the file's
/// length.
pub fn scan_file(file: &File, window: usize, mut each: impl FnMut(Scanned)) -> io::Result<u64> {
    let len = file.metadata()?.len();
    let (mut base, mut window_now) = (0u64, window.max(2 * OVERLAP as usize));
    let mut junk: Option<usize> = None;
    let mut buf = Vec::new();
    while base < len {
        buf.resize(window_now.min((len - base) as usize), 0);
        let got = read_at_most(file, &mut buf, base)?;
        buf.truncate(got);
        if got == 0 {
            break; // the file shrank under the walk
        }
        let end = base + got as u64;
        let at_end = end >= len;
        let mut next = end;
        window_now = window.max(2 * OVERLAP as usize);
        let items: Vec<Scanned> = scan(&buf).collect();
        let last = items.len().saturating_sub(1);
        for (k, s) in items.into_iter().enumerate() {
            let offset = base as usize + s.offset;
            match s.result {
                Err(RecordError::Truncated { need, .. }) if !at_end && need <= MAX_RECORD => {
                    if s.offset == 0 {
                        window_now = need; // a record longer than the window
                    }
                    next = offset as u64;
                    break;
                }
                Err(RecordError::NotARecord) if k == last && !at_end => {
                    // Junk to the window's end: it may go on in the next.
                    // Its last OVERLAP bytes had too few after them to be
                    // told from a record's start: they are looked at again.
                    let resume = (offset as u64).max(end - OVERLAP);
                    if resume > offset as u64 {
                        junk.get_or_insert(offset);
                    }
                    next = resume;
                    break;
                }
                Err(RecordError::NotARecord) if s.offset == 0 && junk.is_some() => {
                    continue; // more of the junk already begun
                }
                Err(RecordError::Truncated { need, .. })
                    if !at_end && (offset + need) as u64 <= len =>
                {
                    // Longer than any window grows: refused where it
                    // starts, and the walk goes on after its first byte.
                    next = offset as u64 + 1;
                }
                Err(RecordError::Truncated { .. }) => {
                    // Cut short by the file's end: the walk ends, as the
                    // walk of the whole file does.
                    next = len;
                }
                _ => {}
            }
            if let Some(j) = junk.take() {
                each(Scanned {
                    offset: j,
                    result: Err(RecordError::NotARecord),
                });
            }
            each(Scanned { offset, ..s });
        }
        base = next;
    }
    if let Some(j) = junk {
        each(Scanned {
            offset: j,
            result: Err(RecordError::NotARecord),
        });
    }
    Ok(len)
}

/// Reads `buf.len()` bytes at `at`, or as many as the file has there:
/// how many were read.
pub fn read_at_most(file: &File, buf: &mut [u8], at: u64) -> io::Result<usize> {
    let mut got = 0;
    while got < buf.len() {
        match file.read_at(&mut buf[got..], at + got as u64) {
            Ok(0) => break,
            Ok(n) => got += n,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(got)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn walk(bytes: &[u8], window: usize) -> Vec<(usize, String)> {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("f.mseed");
        std::fs::write(&path, bytes).unwrap();
        let mut out = Vec::new();
        scan_file(&File::open(&path).unwrap(), window, |s| {
            out.push((s.offset, format!("{:?}", s.result.map(|h| h.start_ns))))
        })
        .unwrap();
        out
    }

    fn whole(bytes: &[u8]) -> Vec<(usize, String)> {
        scan(bytes)
            .map(|s| (s.offset, format!("{:?}", s.result.map(|h| h.start_ns))))
            .collect()
    }

    /// Any window gives what a walk of the whole file gives: records cut
    /// by a window's end, junk across one, a corrupt record, a torn tail.
    #[test]
    fn a_walk_in_pieces_is_the_walk_of_the_whole() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data/mseed/codec/v3-steim2-512.mseed");
        let good = std::fs::read(path).unwrap();
        let mut bytes = good.clone();
        bytes.extend_from_slice(&[0x55; 1000]);
        bytes.extend_from_slice(&good);
        let mut bad = good.clone();
        bad[100] ^= 0xFF; // a CRC failure: corrupt, skipped whole
        bytes.extend_from_slice(&bad);
        bytes.extend_from_slice(&good[..good.len() / 3]);
        let want = whole(&bytes);
        assert!(want.len() > 10, "{want:?}");
        // Every window from 512 to 1600 bytes: so every record start and
        // every junk byte falls at some window's end (the fuzzer found a
        // record start one byte before a window's end taken for junk).
        for window in (512..1600).chain([4096, 1 << 20]) {
            assert_eq!(walk(&bytes, window), want, "window {window}");
        }
    }
}
