//! The DataLink spool: records on their way to the server, on disk, in
//! order, bounded. Records are appended to numbered segment files
//! (`<n>.spool`); the sender takes the oldest not yet acknowledged, and
//! its place (`head`: segment, offset) is written after every
//! acknowledgement (whole, then renamed). So a restart of huddle sends
//! what was not acknowledged, and an acknowledged record is never sent
//! again unless the acknowledgement itself was lost. When the spool holds
//! more than its bound, the oldest segment is deleted and its unsent
//! records are counted as dropped. A torn last entry (power cut in the
//! middle of a write) is cut off at open.
//!
//! An entry: u32 length of the rest, then u16 id length, the SEED id,
//! i64 first and last sample times (ns), and the record.

use std::collections::VecDeque;
use std::fs::{File, OpenOptions};
use std::io::{self, Write};
use std::os::unix::fs::FileExt;
use std::path::{Path, PathBuf};
use std::sync::{Condvar, Mutex};
use std::time::Duration;

use super::sds::PackedRecord;
use crate::format::mseed::SeedId;

struct Segment {
    number: u64,
    len: u64,
    entries: u64,
}

struct State {
    /// Oldest first; the last is the one written to.
    segments: VecDeque<Segment>,
    /// The next entry to send: offset in the first segment, and how many
    /// of its entries are before it.
    head_offset: u64,
    head_entries: u64,
    writer: Option<File>,
    reader: Option<(u64, File)>,
    dropped: u64,
}

/// Where a peeked entry is: acknowledging it moves the head past it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Place {
    segment: u64,
    offset: u64,
    next: u64,
}

/// What the spool holds.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SpoolStats {
    /// Records not yet acknowledged.
    pub records: u64,
    /// Bytes of the segment files.
    pub bytes: u64,
    /// Records dropped unsent because the spool was full.
    pub dropped: u64,
}

pub struct Spool {
    dir: PathBuf,
    max_bytes: u64,
    segment_bytes: u64,
    state: Mutex<State>,
    appended: Condvar,
}

fn segment_path(dir: &Path, n: u64) -> PathBuf {
    dir.join(format!("{n:012}.spool"))
}

/// Entries of a segment file: how many, and the length of the whole ones.
fn scan(bytes: &[u8]) -> (u64, u64) {
    let (mut at, mut n) = (0usize, 0u64);
    while at + 4 <= bytes.len() {
        let len = u32::from_be_bytes(bytes[at..at + 4].try_into().expect("4 bytes")) as usize;
        if at + 4 + len > bytes.len() || len < 18 {
            break;
        }
        at += 4 + len;
        n += 1;
    }
    (n, at as u64)
}

fn encode(r: &PackedRecord) -> Vec<u8> {
    let id = r.id.to_string();
    let len = 2 + id.len() + 16 + r.bytes.len();
    let mut out = Vec::with_capacity(4 + len);
    out.extend_from_slice(&(len as u32).to_be_bytes());
    out.extend_from_slice(&(id.len() as u16).to_be_bytes());
    out.extend_from_slice(id.as_bytes());
    out.extend_from_slice(&r.start_ns.to_be_bytes());
    out.extend_from_slice(&r.last_ns.to_be_bytes());
    out.extend_from_slice(&r.bytes);
    out
}

fn decode(body: &[u8]) -> Option<PackedRecord> {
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

impl Spool {
    /// Opens (or makes) the spool in `dir`, holding at most `max_bytes`.
    pub fn open(dir: &Path, max_bytes: u64) -> io::Result<Spool> {
        std::fs::create_dir_all(dir)?;
        let mut numbers: Vec<u64> = std::fs::read_dir(dir)?
            .filter_map(|e| {
                let name = e.ok()?.file_name();
                name.to_str()?.strip_suffix(".spool")?.parse().ok()
            })
            .collect();
        numbers.sort_unstable();
        let mut segments = VecDeque::new();
        for n in numbers {
            let path = segment_path(dir, n);
            let bytes = std::fs::read(&path)?;
            let (entries, whole) = scan(&bytes);
            if whole < bytes.len() as u64 {
                tracing::warn!(file = %path.display(), "a torn entry at byte {whole} (a write cut short): cut off");
                OpenOptions::new().write(true).open(&path)?.set_len(whole)?;
            }
            segments.push_back(Segment {
                number: n,
                len: whole,
                entries,
            });
        }
        let (mut head_offset, mut head_entries) = (0, 0);
        if let Ok(text) = std::fs::read_to_string(dir.join("head")) {
            let v: Vec<u64> = text
                .split_whitespace()
                .filter_map(|x| x.parse().ok())
                .collect();
            if let [seg, offset, entries] = v[..] {
                // Segments before the head's were all sent.
                while segments.front().is_some_and(|s| s.number < seg) {
                    let s = segments.pop_front().expect("checked");
                    let _ = std::fs::remove_file(segment_path(dir, s.number));
                }
                if segments
                    .front()
                    .is_some_and(|s| s.number == seg && offset <= s.len)
                {
                    (head_offset, head_entries) = (offset, entries);
                }
            }
        }
        Ok(Spool {
            dir: dir.to_owned(),
            max_bytes,
            segment_bytes: (max_bytes / 8).clamp(4096, 4 << 20),
            state: Mutex::new(State {
                segments,
                head_offset,
                head_entries,
                writer: None,
                reader: None,
                dropped: 0,
            }),
            appended: Condvar::new(),
        })
    }

    pub fn stats(&self) -> SpoolStats {
        let s = self.state.lock().unwrap();
        SpoolStats {
            records: s.segments.iter().map(|g| g.entries).sum::<u64>() - s.head_entries,
            bytes: s.segments.iter().map(|g| g.len).sum(),
            dropped: s.dropped,
        }
    }

    /// Appends a record; returns how many old ones were dropped for room.
    pub fn append(&self, record: &PackedRecord) -> io::Result<u64> {
        let entry = encode(record);
        let mut s = self.state.lock().unwrap();
        let mut dropped = 0;
        // Room first: the oldest segments go, sent or not.
        while s.segments.len() > 1
            && s.segments.iter().map(|g| g.len).sum::<u64>() + entry.len() as u64 > self.max_bytes
        {
            let old = s.segments.pop_front().expect("more than one");
            dropped += old.entries - s.head_entries;
            s.head_offset = 0;
            s.head_entries = 0;
            s.reader = None;
            let _ = std::fs::remove_file(segment_path(&self.dir, old.number));
        }
        let new_segment = s
            .segments
            .back()
            .is_none_or(|g| g.len + entry.len() as u64 > self.segment_bytes && g.len > 0);
        if new_segment || s.writer.is_none() {
            let number = match s.segments.back() {
                Some(g) if !new_segment => g.number,
                Some(g) => g.number + 1,
                None => 0,
            };
            let file = OpenOptions::new()
                .create(true)
                .append(true)
                .open(segment_path(&self.dir, number))?;
            if new_segment {
                s.segments.push_back(Segment {
                    number,
                    len: 0,
                    entries: 0,
                });
            }
            s.writer = Some(file);
        }
        s.writer
            .as_mut()
            .expect("opened above")
            .write_all(&entry)
            .inspect_err(|_| s.writer = None)?;
        let last = s.segments.back_mut().expect("a segment");
        last.len += entry.len() as u64;
        last.entries += 1;
        s.dropped += dropped;
        if dropped > 0 {
            self.save_head(&s)?;
        }
        self.appended.notify_all();
        Ok(dropped)
    }

    /// The oldest record not yet acknowledged, waiting up to `wait` for one.
    pub fn peek(&self, wait: Duration) -> io::Result<Option<(Place, PackedRecord)>> {
        let mut s = self.state.lock().unwrap();
        loop {
            // A finished segment that is not the last is all sent: it goes.
            while s.segments.len() > 1 && s.head_offset >= s.segments[0].len {
                let old = s.segments.pop_front().expect("more than one");
                s.head_offset = 0;
                s.head_entries = 0;
                s.reader = None;
                let _ = std::fs::remove_file(segment_path(&self.dir, old.number));
                self.save_head(&s)?;
            }
            match s.segments.front() {
                Some(g) if s.head_offset < g.len => break,
                _ => {}
            }
            let (next, timeout) = self.appended.wait_timeout(s, wait).unwrap();
            s = next;
            if timeout.timed_out() {
                return Ok(None);
            }
        }
        let number = s.segments[0].number;
        let offset = s.head_offset;
        if s.reader.as_ref().is_none_or(|(n, _)| *n != number) {
            s.reader = Some((number, File::open(segment_path(&self.dir, number))?));
        }
        let file = &s.reader.as_ref().expect("opened above").1;
        let mut len = [0u8; 4];
        file.read_exact_at(&mut len, offset)?;
        let mut body = vec![0u8; u32::from_be_bytes(len) as usize];
        file.read_exact_at(&mut body, offset + 4)?;
        let record = decode(&body).ok_or_else(|| {
            io::Error::new(
                io::ErrorKind::InvalidData,
                format!(
                    "{}: a bad entry at byte {offset}",
                    segment_path(&self.dir, number).display()
                ),
            )
        })?;
        let place = Place {
            segment: number,
            offset,
            next: offset + 4 + body.len() as u64,
        };
        Ok(Some((place, record)))
    }

    /// Moves the head past a record the server acknowledged.
    pub fn ack(&self, place: Place) -> io::Result<()> {
        let mut s = self.state.lock().unwrap();
        let at_head = s
            .segments
            .front()
            .is_some_and(|g| g.number == place.segment)
            && s.head_offset == place.offset;
        if at_head {
            s.head_offset = place.next;
            s.head_entries += 1;
            self.save_head(&s)?;
        }
        Ok(())
    }

    fn save_head(&self, s: &State) -> io::Result<()> {
        let number = s.segments.front().map_or(0, |g| g.number);
        let tmp = self.dir.join("head.tmp");
        std::fs::write(
            &tmp,
            format!("{number} {} {}\n", s.head_offset, s.head_entries),
        )?;
        std::fs::rename(tmp, self.dir.join("head"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(i: i64) -> PackedRecord {
        PackedRecord {
            id: SeedId::parse("XX.A.00.HHZ").unwrap(),
            start_ns: i,
            last_ns: i + 9,
            bytes: vec![i as u8; 512],
        }
    }

    #[test]
    fn records_come_out_in_order_across_a_reopen_and_a_torn_tail() {
        let dir = tempfile::tempdir().unwrap();
        let spool = Spool::open(dir.path(), 1 << 20).unwrap();
        for i in 0..50 {
            spool.append(&record(i)).unwrap();
        }
        for i in 0..20 {
            let (place, r) = spool.peek(Duration::ZERO).unwrap().unwrap();
            assert_eq!(r, record(i));
            spool.ack(place).unwrap();
        }
        drop(spool);
        // A write cut short at a power loss.
        let last = std::fs::read_dir(dir.path())
            .unwrap()
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "spool"))
            .max()
            .unwrap();
        let mut f = OpenOptions::new().append(true).open(&last).unwrap();
        f.write_all(&[0, 0, 2, 0, 1, 2, 3]).unwrap();
        let spool = Spool::open(dir.path(), 1 << 20).unwrap();
        assert_eq!(spool.stats().records, 30);
        for i in 20..50 {
            let (place, r) = spool.peek(Duration::ZERO).unwrap().unwrap();
            assert_eq!(r, record(i));
            spool.ack(place).unwrap();
        }
        assert!(spool.peek(Duration::from_millis(10)).unwrap().is_none());
        spool.append(&record(50)).unwrap();
        assert_eq!(spool.peek(Duration::ZERO).unwrap().unwrap().1, record(50));
    }

    #[test]
    fn a_full_spool_drops_its_oldest_records_and_counts_them() {
        let dir = tempfile::tempdir().unwrap();
        let spool = Spool::open(dir.path(), 64 << 10).unwrap();
        for i in 0..1000 {
            spool.append(&record(i)).unwrap();
        }
        let stats = spool.stats();
        assert!(stats.bytes <= 64 << 10, "{stats:?}");
        assert_eq!(stats.records + stats.dropped, 1000);
        assert!(stats.dropped > 800);
        // What is left is the newest, in order.
        let first = stats.dropped as i64;
        for i in first..1000 {
            let (place, r) = spool.peek(Duration::ZERO).unwrap().unwrap();
            assert_eq!(r.start_ns, i);
            spool.ack(place).unwrap();
        }
    }
}
