//! How a spool entry is framed on disk, and how a segment file is walked
//! when some of it is damaged. Every entry begins with a marker, its
//! length and a CRC of its body, so a reader can tell a good entry from a
//! torn or corrupted one and find the next good entry after the damage:
//! one bad byte costs the entries it touches (counted), never the ones
//! after it, and never jams the reader.
//!
//! An entry: the marker `HSP2`, u32 length of the body, u32 CRC-32C of
//! the body, then the body: u16 id length, the SEED id, i64 first and
//! last sample times (ns), and the record. Integers are big-endian.
//!
//! The spool of huddle 0.x before this framing had no marker and no CRC
//! (u32 length, then the body); [`legacy_entries`] reads such a segment
//! once so its records are converted, not lost.

use crate::format::mseed::{SeedId, crc32c};
use crate::sink::sds::PackedRecord;

/// The marker at the start of every entry.
pub(crate) const MARKER: &[u8; 4] = b"HSP2";
/// Marker, body length and CRC.
pub(crate) const HEADER: usize = 12;
/// The smallest body: an id of one byte and the two times.
const MIN_BODY: usize = 2 + 1 + 16;
/// The largest body accepted: a miniSEED record is at most 64 KiB, and
/// a length beyond this bound is damage, never an allocation.
pub(crate) const MAX_BODY: usize = 1 << 20;

/// Frames a record as one entry.
pub(crate) fn encode(r: &PackedRecord) -> Vec<u8> {
    let id = r.id.to_string();
    let mut body = Vec::with_capacity(2 + id.len() + 16 + r.bytes.len());
    body.extend_from_slice(&(id.len() as u16).to_be_bytes());
    body.extend_from_slice(id.as_bytes());
    body.extend_from_slice(&r.start_ns.to_be_bytes());
    body.extend_from_slice(&r.last_ns.to_be_bytes());
    body.extend_from_slice(&r.bytes);
    let mut out = Vec::with_capacity(HEADER + body.len());
    out.extend_from_slice(MARKER);
    out.extend_from_slice(&(body.len() as u32).to_be_bytes());
    out.extend_from_slice(&crc32c(&body).to_be_bytes());
    out.extend_from_slice(&body);
    out
}

/// The record in a body, if the body is well formed.
pub(crate) fn decode(body: &[u8]) -> Option<PackedRecord> {
    let id_len = u16::from_be_bytes(body.get(..2)?.try_into().ok()?) as usize;
    let id = std::str::from_utf8(body.get(2..2 + id_len)?).ok()?;
    let at = 2 + id_len;
    let start_ns = i64::from_be_bytes(body.get(at..at + 8)?.try_into().ok()?);
    let last_ns = i64::from_be_bytes(body.get(at + 8..at + 16)?.try_into().ok()?);
    Some(PackedRecord {
        id: SeedId::parse(id)?,
        start_ns,
        last_ns,
        bytes: body.get(at + 16..)?.to_vec(),
    })
}

/// The body length a header states, if the header is one of ours and the
/// length is within bounds (the body itself not yet checked).
pub(crate) fn body_len(header: &[u8]) -> Option<usize> {
    if header.len() < HEADER || &header[..4] != MARKER {
        return None;
    }
    let len = u32::from_be_bytes(header[4..8].try_into().ok()?) as usize;
    (MIN_BODY..=MAX_BODY).contains(&len).then_some(len)
}

/// Whether `body` is what the header's CRC says, and decodes.
pub(crate) fn body_ok(header: &[u8], body: &[u8]) -> bool {
    let crc = u32::from_be_bytes(header[8..12].try_into().expect("a header"));
    crc32c(body) == crc && decode(body).is_some()
}

/// The length of the whole entry starting at `bytes[at..]`, if it is good.
fn entry_at(bytes: &[u8], at: usize) -> Option<usize> {
    let header = bytes.get(at..at + HEADER)?;
    let len = body_len(header)?;
    let body = bytes.get(at + HEADER..at + HEADER + len)?;
    body_ok(header, body).then_some(HEADER + len)
}

/// What a walk of a segment meets, in order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Piece {
    /// A good entry: where, and its whole length.
    Entry { at: usize, len: usize },
    /// Bytes that are no good entry, with a good entry after them: `lost`
    /// is how many entries they held, as their markers tell (at least 1).
    Damaged { at: usize, len: usize, lost: u64 },
    /// Bytes to the end with no good entry in them: a write cut short, or
    /// damage at the end (`lost` as for `Damaged`).
    Tail { at: usize, lost: u64 },
}

/// Walks `bytes` (a segment, or the rest of one from an entry's start)
/// into good entries and damage. The CRC work is bounded, so a file made
/// of markers cannot make the walk take more than a few passes over it.
pub(crate) fn pieces(bytes: &[u8]) -> impl Iterator<Item = Piece> + '_ {
    let mut at = 0usize;
    let mut budget = bytes.len().saturating_mul(8).max(1 << 20);
    std::iter::from_fn(move || {
        if at >= bytes.len() {
            return None;
        }
        if let Some(len) = entry_at(bytes, at) {
            let piece = Piece::Entry { at, len };
            at += len;
            return Some(piece);
        }
        let start = at;
        let mut next = None;
        let mut q = start + 1;
        while let Some(off) = find_marker(&bytes[q.min(bytes.len())..]) {
            q += off;
            let cost = body_len(&bytes[q..]).unwrap_or(0);
            if budget < cost {
                break;
            }
            budget -= cost;
            if entry_at(bytes, q).is_some() {
                next = Some(q);
                break;
            }
            q += 1;
        }
        let end = next.unwrap_or(bytes.len());
        let lost = markers(&bytes[start..end]).max(1);
        at = end;
        Some(match next {
            Some(_) => Piece::Damaged {
                at: start,
                len: end - start,
                lost,
            },
            None => Piece::Tail { at: start, lost },
        })
    })
}

fn find_marker(bytes: &[u8]) -> Option<usize> {
    bytes.windows(4).position(|w| w == MARKER)
}

fn markers(bytes: &[u8]) -> u64 {
    bytes.windows(4).filter(|w| w == MARKER).count() as u64
}

/// The records of a segment in the framing before the marker, if all of
/// `bytes` is such entries (and there is at least one).
pub(crate) fn legacy_entries(bytes: &[u8]) -> Option<Vec<PackedRecord>> {
    let mut out = Vec::new();
    let mut at = 0usize;
    while at < bytes.len() {
        let len = u32::from_be_bytes(bytes.get(at..at + 4)?.try_into().ok()?) as usize;
        if !(18..=MAX_BODY).contains(&len) {
            return None;
        }
        out.push(decode(bytes.get(at + 4..at + 4 + len)?)?);
        at += 4 + len;
    }
    (!out.is_empty()).then_some(out)
}

/// A record for the tests: `len` bytes of `i`, times from `i`.
#[cfg(test)]
pub(super) fn test_record(i: i64, len: usize) -> PackedRecord {
    PackedRecord {
        id: SeedId::parse("XX.A.00.HHZ").unwrap(),
        start_ns: i,
        last_ns: i + 9,
        bytes: vec![i as u8; len],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(i: i64) -> PackedRecord {
        test_record(i, 100)
    }

    fn segment(n: i64) -> Vec<u8> {
        (0..n).flat_map(|i| encode(&record(i))).collect()
    }

    #[test]
    fn a_good_segment_is_all_entries() {
        let bytes = segment(5);
        let p: Vec<Piece> = pieces(&bytes).collect();
        assert_eq!(p.len(), 5);
        assert!(p.iter().all(|p| matches!(p, Piece::Entry { .. })));
    }

    #[test]
    fn one_bad_byte_costs_one_entry_and_the_walk_goes_on() {
        let mut bytes = segment(5);
        let one = encode(&record(0)).len();
        // A bad id byte (the body) of the second entry, then a bad length
        // field of the fourth.
        bytes[one + HEADER + 3] ^= 0x55;
        bytes[3 * one + 5] = 0xFF;
        let p: Vec<Piece> = pieces(&bytes).collect();
        assert_eq!(
            p,
            vec![
                Piece::Entry { at: 0, len: one },
                Piece::Damaged {
                    at: one,
                    len: one,
                    lost: 1
                },
                Piece::Entry {
                    at: 2 * one,
                    len: one
                },
                Piece::Damaged {
                    at: 3 * one,
                    len: one,
                    lost: 1
                },
                Piece::Entry {
                    at: 4 * one,
                    len: one
                },
            ]
        );
    }

    #[test]
    fn a_torn_end_is_a_tail_and_garbage_counts_at_least_one() {
        let mut bytes = segment(3);
        let one = encode(&record(0)).len();
        bytes.truncate(3 * one - 7);
        let p: Vec<Piece> = pieces(&bytes).collect();
        assert_eq!(
            p[2],
            Piece::Tail {
                at: 2 * one,
                lost: 1
            }
        );
        let noise = vec![0xA5u8; 5000];
        assert_eq!(
            pieces(&noise).collect::<Vec<_>>(),
            vec![Piece::Tail { at: 0, lost: 1 }]
        );
    }

    #[test]
    fn a_file_of_markers_is_walked_in_bounded_time() {
        let mut bytes = Vec::new();
        for _ in 0..200_000 {
            bytes.extend_from_slice(MARKER);
            bytes.extend_from_slice(&(MAX_BODY as u32).to_be_bytes());
        }
        let t = std::time::Instant::now();
        let p: Vec<Piece> = pieces(&bytes).collect();
        assert!(t.elapsed() < std::time::Duration::from_secs(20));
        assert!(matches!(p[..], [Piece::Tail { at: 0, .. }]));
    }

    #[test]
    fn the_framing_before_the_marker_is_read_back() {
        let old: Vec<u8> = (0..3)
            .flat_map(|i| {
                let e = encode(&record(i));
                let body = &e[HEADER..];
                let mut o = (body.len() as u32).to_be_bytes().to_vec();
                o.extend_from_slice(body);
                o
            })
            .collect();
        assert_eq!(
            legacy_entries(&old).unwrap(),
            (0..3).map(record).collect::<Vec<_>>()
        );
        assert!(legacy_entries(&segment(3)).is_none());
    }
}
