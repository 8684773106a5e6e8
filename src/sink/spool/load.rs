//! Opening a spool: each segment file read and walked by its framing,
//! torn tails cut off, damage after the head counted, a segment of the
//! framing before the marker converted, and the saved head checked
//! against the entries it claims to point at.

use std::fs::OpenOptions;
use std::io;
use std::path::Path;

use super::entry::{self, MAX_BODY, Piece};
use super::{Segment, segment_path};

/// The largest segment file read: segments are cut at 4 MiB, plus one
/// entry. A larger file is not one of ours; it is moved aside, unread.
const SEGMENT_READ_LIMIT: u64 = (4 << 20) + (2 * MAX_BODY as u64);

/// The head as saved: segment, offset, and entries before it.
pub(super) fn read_head(dir: &Path) -> Option<(u64, u64, u64)> {
    let text = std::fs::read_to_string(dir.join("head")).ok()?;
    let v: Vec<u64> = text
        .split_whitespace()
        .filter_map(|x| x.parse().ok())
        .collect();
    match v[..] {
        [seg, offset, entries] => Some((seg, offset, entries)),
        _ => None,
    }
}

/// A segment as open found it.
pub(super) struct Loaded {
    pub(super) segment: Segment,
    /// Where the head is, if it is in this segment: offset, entries before.
    pub(super) head: Option<(u64, u64)>,
    pub(super) lost: u64,
}

/// Reads segment `n`; `head` is the saved head if it is in this segment
/// (offset, entries before it). `None`: the file is not one of ours.
pub(super) fn load(dir: &Path, n: u64, head: Option<(u64, u64)>) -> io::Result<Option<Loaded>> {
    let path = segment_path(dir, n);
    let meta = std::fs::metadata(&path)?;
    if !meta.is_file() || meta.len() > SEGMENT_READ_LIMIT {
        let aside = path.with_extension("spool.aside");
        tracing::error!(file = %path.display(), "a spool segment that is not a regular file of at most {SEGMENT_READ_LIMIT} bytes is not one of huddle's: moved aside to {}, unread", aside.display());
        std::fs::rename(&path, &aside)?;
        return Ok(None);
    }
    let mut bytes = std::fs::read(&path)?;
    let mut head = head;
    if !bytes.is_empty() && !bytes.starts_with(entry::MARKER) {
        if let Some(records) = entry::legacy_entries(&bytes) {
            // The framing before the marker: converted whole, and a head
            // in it kept by its count of entries before it.
            let encoded: Vec<Vec<u8>> = records.iter().map(entry::encode).collect();
            if let Some((_, before)) = head {
                let k = (before as usize).min(encoded.len());
                let offset = encoded[..k].iter().map(|e| e.len() as u64).sum();
                head = Some((offset, k as u64));
            }
            bytes = encoded.concat();
            let tmp = path.with_extension("spool.new");
            std::fs::write(&tmp, &bytes)?;
            std::fs::rename(&tmp, &path)?;
            tracing::info!(file = %path.display(), records = records.len(), "a spool segment of the framing before huddle 0.9 converted");
        }
    }
    let h = head.map(|(offset, _)| offset);
    let (mut entries, mut whole) = (0u64, bytes.len());
    let (mut at_head, mut known_damage, mut lost) = (None, 0u64, 0u64);
    let mut damaged: Option<(usize, u64)> = None;
    for piece in entry::pieces(&bytes) {
        let (at, len, l) = match piece {
            Piece::Entry { at, .. } => {
                if at_head.is_none() && h.is_some_and(|h| at as u64 >= h) {
                    at_head = Some((at as u64, entries));
                }
                entries += 1;
                continue;
            }
            Piece::Damaged { at, len, lost } => (at, len, lost),
            Piece::Tail { at, lost } => {
                whole = at;
                (at, bytes.len() - at, lost)
            }
        };
        // Damage wholly before the head was met (and counted) by the sender
        // of an earlier run; damage at or after it is counted now.
        if h.is_none_or(|h| (at + len) as u64 > h) {
            lost += l;
            let d = damaged.get_or_insert((at, 0));
            d.1 += l;
            if h.is_none_or(|h| at as u64 >= h) && whole == bytes.len() {
                known_damage += 1;
            }
        }
    }
    if let Some((first, n)) = damaged {
        tracing::error!(file = %path.display(), "{n} damaged spool entries (the first at byte {first}): skipped by their framing, counted as dropped (damaged)");
    }
    if let Some(h) = h {
        let (offset, _) = *at_head.get_or_insert((whole as u64, entries));
        if offset != h {
            tracing::warn!(file = %path.display(), "the spool's head pointed at byte {h}, not at an entry: it goes on from byte {offset}");
        }
    }
    if whole < bytes.len() {
        tracing::warn!(file = %path.display(), "a torn spool entry at byte {whole} (a write cut short, or damage): cut off, counted as dropped (damaged)");
        if let Err(e) = OpenOptions::new()
            .write(true)
            .open(&path)?
            .set_len(whole as u64)
        {
            tracing::warn!(file = %path.display(), "cannot cut the torn entry off: {e}; it is passed over");
        }
    }
    Ok(Some(Loaded {
        segment: Segment {
            number: n,
            len: whole as u64,
            entries,
            known_damage,
        },
        head: at_head,
        lost,
    }))
}
