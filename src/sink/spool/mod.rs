//! The DataLink spool: records on their way to the server, on disk, in
//! order, bounded, and surviving its disk. Records are appended to
//! numbered segment files (`<n>.spool`); the sender takes the oldest not
//! yet acknowledged, and its place (`head`: segment, offset) is written
//! after every acknowledgement (whole, then renamed). So a restart of
//! huddle sends what was not acknowledged, and an acknowledged record is
//! never sent again unless the acknowledgement itself was lost.
//!
//! Nothing is lost uncounted. When the spool holds more than its bound,
//! the oldest segment goes and its unsent records are counted (`full`).
//! An append is all or nothing: written at the segment's known end, and
//! a write that fails (a full disk) is cut off again and counted
//! (`unwritable`). Entries are framed with a marker and a CRC
//! ([`entry`]), so a torn or corrupted entry, found at open or when the
//! sender meets it, is skipped by its framing and counted (`damaged`):
//! it never jams the sender and never costs the good entries after it.

mod entry;
mod load;

use std::collections::VecDeque;
use std::fs::{File, OpenOptions};
use std::io;
use std::os::unix::fs::FileExt;
use std::path::{Path, PathBuf};
use std::sync::{Condvar, Mutex};
use std::time::Duration;

use super::sds::PackedRecord;
pub use crate::report::DatalinkDropped as Lost;
use entry::{HEADER, MAX_BODY, Piece};
use load::{load, read_head};

struct Segment {
    number: u64,
    len: u64,
    entries: u64,
    /// Damaged stretches after the head that open counted already: the
    /// sender skips them without counting them again.
    known_damage: u64,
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
    lost: Lost,
    /// The head cannot be saved (logged once until it can again).
    head_failing: bool,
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
    /// Records lost unsent, by why.
    pub lost: Lost,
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
        // The head's segment; those before it were all sent. A head past
        // the last segment is not to be trusted: everything is sent again
        // rather than anything lost.
        let head = match (read_head(dir), numbers.last()) {
            (Some((seg, offset, before)), Some(&last)) if seg <= last => {
                Some((seg, offset, before))
            }
            (Some(h), Some(_)) => {
                tracing::warn!(dir = %dir.display(), "the spool's head ({} {} {}) is past its last segment: everything in it is sent again", h.0, h.1, h.2);
                None
            }
            _ => None,
        };
        let head_segment = head.map_or(0, |h| h.0);
        let mut segments = VecDeque::new();
        let (mut head_offset, mut head_entries) = (0, 0);
        let mut lost = Lost::default();
        for n in numbers {
            if n < head_segment {
                let _ = std::fs::remove_file(segment_path(dir, n));
                continue;
            }
            let here = head.filter(|h| h.0 == n).map(|h| (h.1, h.2));
            let Some(loaded) = load(dir, n, here)? else {
                continue;
            };
            if segments.is_empty() {
                (head_offset, head_entries) = loaded.head.unwrap_or((0, 0));
            }
            lost.damaged += loaded.lost;
            segments.push_back(loaded.segment);
        }
        let spool = Spool {
            dir: dir.to_owned(),
            max_bytes,
            segment_bytes: (max_bytes / 8).clamp(4096, 4 << 20),
            state: Mutex::new(State {
                segments,
                head_offset,
                head_entries,
                writer: None,
                reader: None,
                lost,
                head_failing: false,
            }),
            appended: Condvar::new(),
        };
        spool.save_head(&mut spool.state.lock().unwrap());
        Ok(spool)
    }

    pub fn stats(&self) -> SpoolStats {
        let s = self.state.lock().unwrap();
        SpoolStats {
            records: s.segments.iter().map(|g| g.entries).sum::<u64>() - s.head_entries,
            bytes: s.segments.iter().map(|g| g.len).sum(),
            lost: s.lost,
        }
    }

    /// Appends a record, all or nothing; returns how many old ones were
    /// dropped for room. A failed append is counted (`unwritable`).
    pub fn append(&self, record: &PackedRecord) -> io::Result<u64> {
        let entry = entry::encode(record);
        let mut s = self.state.lock().unwrap();
        if entry.len() > HEADER + MAX_BODY {
            s.lost.unwritable += 1;
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!(
                    "a record of {} bytes is larger than a spool entry can be",
                    record.bytes.len()
                ),
            ));
        }
        let result = self.write(&mut s, &entry);
        if result.is_err() {
            s.lost.unwritable += 1;
        }
        result
    }

    fn write(&self, s: &mut State, entry: &[u8]) -> io::Result<u64> {
        let mut dropped = 0;
        // Room first: the oldest segments go, sent or not.
        while s.segments.len() > 1
            && s.segments.iter().map(|g| g.len).sum::<u64>() + entry.len() as u64 > self.max_bytes
        {
            let unsent = s.segments[0].entries - s.head_entries;
            self.remove_oldest(s);
            dropped += unsent;
        }
        s.lost.full += dropped;
        if dropped > 0 {
            self.save_head(s);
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
                .write(true)
                .truncate(false)
                .open(segment_path(&self.dir, number))?;
            if new_segment {
                s.segments.push_back(Segment {
                    number,
                    len: 0,
                    entries: 0,
                    known_damage: 0,
                });
            }
            s.writer = Some(file);
        }
        // Written at the segment's known end: a write cut short is cut off
        // again, and the next append writes over whatever is left of it.
        let at = s.segments.back().expect("a segment").len;
        let file = s.writer.as_ref().expect("opened above");
        if let Err(e) = file.write_all_at(entry, at) {
            let _ = file.set_len(at);
            s.writer = None;
            return Err(e);
        }
        let last = s.segments.back_mut().expect("a segment");
        last.len += entry.len() as u64;
        last.entries += 1;
        self.appended.notify_all();
        Ok(dropped)
    }

    /// The oldest record not yet acknowledged, waiting up to `wait` for one.
    /// Damage on the way is skipped and counted.
    pub fn peek(&self, wait: Duration) -> io::Result<Option<(Place, PackedRecord)>> {
        let mut s = self.state.lock().unwrap();
        loop {
            // A finished segment that is not the last is all sent: it goes.
            while s.segments.len() > 1 && s.head_offset >= s.segments[0].len {
                self.remove_oldest(&mut s);
                self.save_head(&mut s);
            }
            if s.segments.front().is_some_and(|g| s.head_offset < g.len) {
                if let Some(found) = self.read_at_head(&mut s)? {
                    return Ok(Some(found));
                }
                continue;
            }
            let (next, timeout) = self.appended.wait_timeout(s, wait).unwrap();
            s = next;
            if timeout.timed_out() {
                return Ok(None);
            }
        }
    }

    /// The entry at the head, or `None` when the head was moved past
    /// damage (or past a segment that vanished).
    fn read_at_head(&self, s: &mut State) -> io::Result<Option<(Place, PackedRecord)>> {
        let (number, len) = (s.segments[0].number, s.segments[0].len);
        let path = segment_path(&self.dir, number);
        if s.reader.as_ref().is_none_or(|(n, _)| *n != number) {
            match File::open(&path) {
                Ok(f) => s.reader = Some((number, f)),
                Err(e) if e.kind() == io::ErrorKind::NotFound => {
                    let gone = s.segments[0].entries - s.head_entries;
                    tracing::error!(file = %path.display(), "a spool segment vanished: its {gone} records are counted as dropped (damaged)");
                    s.lost.damaged += gone;
                    s.segments[0].len = s.head_offset;
                    s.segments[0].entries = s.head_entries;
                    return Ok(None);
                }
                Err(e) => return Err(e),
            }
        }
        let offset = s.head_offset;
        let file = &s.reader.as_ref().expect("opened above").1;
        let mut header = [0u8; HEADER];
        let read = file.read_exact_at(&mut header, offset);
        if read.is_ok()
            && let Some(body_len) = entry::body_len(&header)
            && offset + (HEADER + body_len) as u64 <= len
        {
            let mut body = vec![0u8; body_len];
            if file
                .read_exact_at(&mut body, offset + HEADER as u64)
                .is_ok()
                && entry::body_ok(&header, &body)
                && let Some(record) = entry::decode(&body)
            {
                let place = Place {
                    segment: number,
                    offset,
                    next: offset + (HEADER + body_len) as u64,
                };
                return Ok(Some((place, record)));
            }
        }
        self.skip_damage(s)?;
        Ok(None)
    }

    /// Moves the head past the damage it is at, to the next good entry of
    /// its segment (or its end), and counts what was lost there.
    fn skip_damage(&self, s: &mut State) -> io::Result<()> {
        let (offset, len) = (s.head_offset, s.segments[0].len);
        let file = &s.reader.as_ref().expect("opened by the caller").1;
        let mut rest = vec![0u8; (len - offset) as usize];
        let got = crate::format::mseed::file::read_at_most(file, &mut rest, offset)?;
        rest.truncate(got);
        // Damage to the end of the segment costs every entry thought to be
        // left in it.
        let left = s.segments[0].entries - s.head_entries;
        let (skip, lost) = match entry::pieces(&rest).next() {
            Some(Piece::Entry { .. }) => return Ok(()), // good again: read it
            Some(Piece::Damaged { len, lost, .. }) => (len as u64, lost),
            Some(Piece::Tail { lost, .. }) => (len - offset, lost.max(left)),
            None => (len - offset, left.max(1)),
        };
        let g = &mut s.segments[0];
        if g.known_damage > 0 {
            g.known_damage -= 1;
        } else {
            tracing::error!(file = %segment_path(&self.dir, g.number).display(), "a damaged spool entry at byte {offset}: skipped by its framing, {lost} counted as dropped (damaged)");
            s.lost.damaged += lost;
            let g = &mut s.segments[0];
            g.entries = g.entries.saturating_sub(lost).max(s.head_entries);
        }
        s.head_offset += skip;
        self.save_head(s);
        Ok(())
    }

    /// Deletes the oldest segment; the head moves to the start of the next.
    fn remove_oldest(&self, s: &mut State) {
        let old = s.segments.pop_front().expect("a segment to remove");
        s.head_offset = 0;
        s.head_entries = 0;
        s.reader = None;
        let _ = std::fs::remove_file(segment_path(&self.dir, old.number));
    }

    /// Moves the head past a record the server acknowledged.
    pub fn ack(&self, place: Place) {
        let mut s = self.state.lock().unwrap();
        let at_head = s
            .segments
            .front()
            .is_some_and(|g| g.number == place.segment)
            && s.head_offset == place.offset;
        if at_head {
            s.head_offset = place.next;
            s.head_entries += 1;
            self.save_head(&mut s);
        }
    }

    /// Saves the head (whole, then renamed). A failure is logged once per
    /// episode: the head in memory goes on, and a restart before it is
    /// saved again sends some records twice, never loses one.
    fn save_head(&self, s: &mut State) {
        let number = s.segments.front().map_or(0, |g| g.number);
        let tmp = self.dir.join("head.tmp");
        let saved = std::fs::write(
            &tmp,
            format!("{number} {} {}\n", s.head_offset, s.head_entries),
        )
        .and_then(|()| std::fs::rename(&tmp, self.dir.join("head")));
        match saved {
            Ok(()) if s.head_failing => {
                s.head_failing = false;
                tracing::info!(dir = %self.dir.display(), "the DataLink spool's head is saved again");
            }
            Ok(()) => {}
            Err(e) if !s.head_failing => {
                s.head_failing = true;
                tracing::error!(dir = %self.dir.display(), "cannot save the DataLink spool's head: {e}; a restart before it is saved again sends some records twice");
            }
            Err(_) => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(i: i64) -> PackedRecord {
        entry::test_record(i, 512)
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
            spool.ack(place);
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
        std::io::Write::write_all(&mut f, &[0, 0, 2, 0, 1, 2, 3]).unwrap();
        let spool = Spool::open(dir.path(), 1 << 20).unwrap();
        assert_eq!(spool.stats().records, 30);
        assert_eq!(spool.stats().lost.damaged, 1, "the record being written");
        for i in 20..50 {
            let (place, r) = spool.peek(Duration::ZERO).unwrap().unwrap();
            assert_eq!(r, record(i));
            spool.ack(place);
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
        assert_eq!(stats.records + stats.lost.full, 1000);
        assert!(stats.lost.full > 800);
        // What is left is the newest, in order.
        let first = stats.lost.full as i64;
        for i in first..1000 {
            let (place, r) = spool.peek(Duration::ZERO).unwrap().unwrap();
            assert_eq!(r.start_ns, i);
            spool.ack(place);
        }
    }

    fn segments(dir: &Path) -> Vec<PathBuf> {
        let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
            .unwrap()
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "spool"))
            .collect();
        v.sort();
        v
    }

    fn drain(spool: &Spool) -> Vec<i64> {
        let mut out = Vec::new();
        while let Some((place, r)) = spool.peek(Duration::ZERO).unwrap() {
            out.push(r.start_ns);
            spool.ack(place);
        }
        out
    }

    /// Issue #22, finding 6: a bad id byte and a bad length field, made
    /// between runs, cost their own entries (counted), never the others,
    /// and never jam the reader.
    #[test]
    fn damage_between_runs_costs_only_the_damaged_entries_counted() {
        let dir = tempfile::tempdir().unwrap();
        let spool = Spool::open(dir.path(), 1 << 20).unwrap();
        for i in 0..40 {
            spool.append(&record(i)).unwrap();
        }
        for _ in 0..5 {
            let (place, _) = spool.peek(Duration::ZERO).unwrap().unwrap();
            spool.ack(place);
        }
        drop(spool);
        let path = &segments(dir.path())[0];
        let mut bytes = std::fs::read(path).unwrap();
        let one = entry::encode(&record(0)).len();
        bytes[10 * one + HEADER + 4] = b'?'; // an id byte
        bytes[20 * one + 4..20 * one + 8].copy_from_slice(&u32::MAX.to_be_bytes());
        std::fs::write(path, &bytes).unwrap();
        let spool = Spool::open(dir.path(), 1 << 20).unwrap();
        assert_eq!(spool.stats().records, 33);
        assert_eq!(spool.stats().lost.damaged, 2);
        let sent = drain(&spool);
        let want: Vec<i64> = (5..40).filter(|&i| i != 10 && i != 20).collect();
        assert_eq!(sent, want);
        assert_eq!(spool.stats().lost.damaged, 2, "counted once, at open");
    }

    /// Damage made while the spool is open is met by the reader, skipped
    /// and counted then.
    #[test]
    fn damage_under_a_running_spool_is_skipped_when_met() {
        let dir = tempfile::tempdir().unwrap();
        let spool = Spool::open(dir.path(), 1 << 20).unwrap();
        for i in 0..10 {
            spool.append(&record(i)).unwrap();
        }
        let path = &segments(dir.path())[0];
        let one = entry::encode(&record(0)).len() as u64;
        let f = OpenOptions::new().write(true).open(path).unwrap();
        f.write_all_at(b"XXXX", 3 * one).unwrap();
        let sent = drain(&spool);
        assert_eq!(sent, vec![0, 1, 2, 4, 5, 6, 7, 8, 9]);
        assert_eq!(spool.stats().lost.damaged, 1);
        assert_eq!(spool.stats().records, 0);
    }

    /// A segment of the framing before the marker is converted at open,
    /// and the head in it kept.
    #[test]
    fn a_spool_of_the_old_framing_is_converted_not_lost() {
        let dir = tempfile::tempdir().unwrap();
        let old: Vec<u8> = (0..6)
            .flat_map(|i| {
                let e = entry::encode(&record(i));
                let body = &e[HEADER..];
                let mut o = (body.len() as u32).to_be_bytes().to_vec();
                o.extend_from_slice(body);
                o
            })
            .collect();
        std::fs::write(segment_path(dir.path(), 0), &old).unwrap();
        let one_old = (old.len() / 6) as u64;
        std::fs::write(dir.path().join("head"), format!("0 {} 2\n", 2 * one_old)).unwrap();
        let spool = Spool::open(dir.path(), 1 << 20).unwrap();
        assert_eq!(drain(&spool), vec![2, 3, 4, 5]);
        assert_eq!(spool.stats().lost, Lost::default());
    }

    /// A head that points into the middle of an entry, or past the last
    /// segment, costs nothing: the reader goes on from the next entry, or
    /// sends everything again.
    #[test]
    fn a_bad_head_never_deletes_records() {
        let dir = tempfile::tempdir().unwrap();
        let spool = Spool::open(dir.path(), 1 << 20).unwrap();
        for i in 0..10 {
            spool.append(&record(i)).unwrap();
        }
        drop(spool);
        let one = entry::encode(&record(0)).len();
        std::fs::write(dir.path().join("head"), format!("0 {} 3\n", 3 * one + 5)).unwrap();
        let spool = Spool::open(dir.path(), 1 << 20).unwrap();
        assert_eq!(drain(&spool), (4..10).collect::<Vec<_>>());
        drop(spool);
        std::fs::write(dir.path().join("head"), "999999 0 0\n").unwrap();
        let spool = Spool::open(dir.path(), 1 << 20).unwrap();
        assert_eq!(spool.stats().records, 10);
    }
}
