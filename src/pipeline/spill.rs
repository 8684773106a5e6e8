//! The rolling window's segments kept as samples in a file, not as
//! transforms in memory.
//!
//! A segment leaving the window is taken out of its sums by the very
//! products it put in, so the window must be able to give its transform
//! back. Copies of the transforms at the records' bins are most of the
//! memory at long segments: a one-hour window of nine channels at 1 kHz,
//! segments of 65536 and bands to 100 Hz holds 104 MB of them. Its samples,
//! read back and transformed by the same code, give the same bits, so the
//! same outputs, from a file that no memory holds.
//!
//! The file is a ring of frames (one f64 per channel per position), written
//! in order as segments are accepted; a segment that overlaps the one before
//! adds only its new positions. It is removed from its directory as soon as
//! it is open, so a crash leaves nothing behind and its space is freed when
//! the pipeline ends.

use std::fs::{File, OpenOptions};
use std::io;
use std::os::unix::fs::FileExt;
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use super::segment::{Segment, absent_channels};
use super::spectra::{Spectrum, Transformer};

/// Segments the pipeline may run ahead of the spectral worker, beyond its
/// window, before the ring would overwrite samples the worker still needs.
/// The pipeline hands over each segment as it is cut and the worker's
/// queue holds at most four, so six would do; a read finds out if not.
pub const LEAD_SEGMENTS: usize = 16;

/// Where a segment's samples are in the ring.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SpillAt {
    /// Its first position on the aligned grid.
    pub start: i64,
    /// Frames written before its first one, since the file was made.
    frame: u64,
    /// The sensors the segment holds (see [`Segment::mask`]): the others'
    /// channels are left out of its transform again.
    mask: u64,
}

/// Bytes the ring of a window of `segments` of `len` positions of
/// `channels` takes on disk, at most (every segment apart from the one
/// before, as after gaps; overlapping ones take less).
pub fn ring_bytes(segments: usize, len: usize, channels: usize) -> u64 {
    (segments as u64)
        .saturating_add(LEAD_SEGMENTS as u64)
        .saturating_mul(len as u64)
        .saturating_mul(channels as u64 * 8)
}

/// Bytes free for us in the file system of `dir`, if it says.
fn free_bytes(dir: &Path) -> Option<u64> {
    use std::os::unix::ffi::OsStrExt;
    let path = std::ffi::CString::new(dir.as_os_str().as_bytes()).ok()?;
    // SAFETY: an all-zero statvfs is a valid value, and statvfs only
    // writes into it, given a NUL-terminated path that outlives the call.
    let (r, st) = unsafe {
        let mut st: libc::statvfs = std::mem::zeroed();
        (libc::statvfs(path.as_ptr(), &mut st), st)
    };
    // fsblkcnt_t and c_ulong are narrower than u64 on some targets.
    #[allow(clippy::unnecessary_cast)]
    (r == 0).then(|| (st.f_bavail as u64).saturating_mul(st.f_frsize as u64))
}

/// Why a ring of `needed` bytes should not go where `free` are left: it
/// would fill the disk the outputs are written to.
fn too_little_room(needed: u64, free: Option<u64>) -> Option<String> {
    let free = free?;
    // The ring, and as much again for the outputs and everything else.
    (free < needed.saturating_mul(2)).then(|| {
        format!(
            "{:.0} MB free, and the window's samples take up to {:.0} MB",
            free as f64 / 1e6,
            needed as f64 / 1e6
        )
    })
}

/// The pipeline's end: writes each accepted segment's new samples.
pub struct SpillWriter {
    file: Arc<File>,
    channels: usize,
    /// The ring's length, in frames.
    frames: u64,
    /// Frames written so far; the reader's copy is set before each write.
    head: u64,
    shared_head: Arc<AtomicU64>,
    /// The position after the last one written.
    written_end: Option<i64>,
    bytes: Vec<u8>,
}

/// The spectral worker's end: reads a segment's samples back.
pub struct SpillReader {
    file: Arc<File>,
    channels: usize,
    frames: u64,
    len: usize,
    shared_head: Arc<AtomicU64>,
    bytes: Vec<u8>,
}

/// Makes the ring for a window of `segments` of `len` positions of
/// `channels`, in `dir` (made if missing).
pub fn create(
    dir: &Path,
    channels: usize,
    len: usize,
    segments: usize,
) -> io::Result<(SpillWriter, SpillReader)> {
    static MADE: AtomicU64 = AtomicU64::new(0);
    std::fs::create_dir_all(dir)?;
    if let Some(why) = too_little_room(ring_bytes(segments, len, channels), free_bytes(dir)) {
        return Err(io::Error::new(io::ErrorKind::StorageFull, why));
    }
    let n = MADE.fetch_add(1, Ordering::Relaxed);
    let path = dir.join(format!(".huddle-window-{}-{n}.samples", std::process::id()));
    let file = OpenOptions::new()
        .read(true)
        .write(true)
        .create_new(true)
        .open(&path)?;
    // Open, it needs no name: nothing is left if the process dies.
    let _ = std::fs::remove_file(&path);
    let file = Arc::new(file);
    let frames = ring_bytes(segments, len, channels) / (channels * 8) as u64;
    let shared_head = Arc::new(AtomicU64::new(0));
    let writer = SpillWriter {
        file: Arc::clone(&file),
        channels,
        frames,
        head: 0,
        shared_head: Arc::clone(&shared_head),
        written_end: None,
        bytes: Vec::new(),
    };
    let reader = SpillReader {
        file,
        channels,
        frames,
        len,
        shared_head,
        bytes: Vec::new(),
    };
    Ok((writer, reader))
}

impl SpillWriter {
    /// The file, for tests that break it.
    #[cfg(test)]
    fn file(&self) -> &File {
        &self.file
    }

    /// Writes the positions of `seg` not written yet; where it is.
    pub fn write(&mut self, seg: &Segment) -> io::Result<SpillAt> {
        let (c, len) = (self.channels, seg.positions());
        let end = seg.start + len as i64;
        // Overlapping the last segment written, it goes on from there.
        let (skip, frame) = match self.written_end {
            Some(e) if seg.start < e && e <= end => {
                ((e - seg.start) as usize, self.head - (e - seg.start) as u64)
            }
            _ => (0, self.head),
        };
        self.bytes.clear();
        self.bytes.reserve((len - skip) * c * 8);
        // Every channel is split into its older and newer slice at the
        // same place: the frames from each, in turn.
        let (older, newer): (Vec<&[f64]>, Vec<&[f64]>) = (0..c).map(|ch| seg.channel(ch)).unzip();
        let split = older[0].len();
        for (slices, rows) in [
            (&older, skip.min(split)..split),
            (&newer, skip.saturating_sub(split)..len - split),
        ] {
            for i in rows {
                for s in slices.iter() {
                    self.bytes.extend_from_slice(&s[i].to_le_bytes());
                }
            }
        }
        let head = self.head + (len - skip) as u64;
        // Before the write: a reader that sees this head knows what the
        // write may have overwritten.
        self.shared_head.store(head, Ordering::Release);
        ring_io(self.frames, c, self.head, self.bytes.len(), |at, range| {
            self.file.write_all_at(&self.bytes[range], at)
        })?;
        self.head = head;
        self.written_end = Some(end);
        Ok(SpillAt {
            start: seg.start,
            frame,
            mask: seg.mask,
        })
    }
}

impl SpillReader {
    /// Reads the segment at `at` into `out`, laid out as the segmenter's
    /// ring holds it (see [`Segment::in_ring`]).
    pub fn read(&mut self, at: SpillAt, out: &mut Vec<f64>) -> io::Result<()> {
        let (c, len) = (self.channels, self.len);
        self.bytes.resize(len * c * 8, 0);
        let bytes = &mut self.bytes;
        ring_io(self.frames, c, at.frame, bytes.len(), |offset, range| {
            self.file.read_exact_at(&mut bytes[range], offset)
        })?;
        // After the read: a write begun since that reached this segment's
        // frames would show in the head.
        let head = self.shared_head.load(Ordering::Acquire);
        if head > at.frame + self.frames || head < at.frame + len as u64 {
            return Err(io::Error::other(format!(
                "the samples of the segment at {} were not in the ring when read (the pipeline ran more than {LEAD_SEGMENTS} segments ahead)",
                at.start
            )));
        }
        out.resize(len * c, 0.0);
        let mut slot = at.start.rem_euclid(len as i64) as usize;
        for frame in self.bytes.chunks_exact(c * 8) {
            for (ch, v) in frame.chunks_exact(8).enumerate() {
                out[ch * len + slot] = f64::from_le_bytes(v.try_into().expect("8 bytes"));
            }
            slot += 1;
            if slot == len {
                slot = 0;
            }
        }
        Ok(())
    }
}

/// Runs `io(file offset, byte range)` over `bytes` bytes of frames from
/// frame `from` of a ring of `frames`, in one piece or two at its end.
fn ring_io(
    frames: u64,
    channels: usize,
    from: u64,
    bytes: usize,
    mut io: impl FnMut(u64, std::ops::Range<usize>) -> io::Result<()>,
) -> io::Result<()> {
    let frame_bytes = (channels * 8) as u64;
    let first = from % frames;
    let to_end = ((frames - first) * frame_bytes) as usize;
    let split = bytes.min(to_end);
    io(first * frame_bytes, 0..split)?;
    if split < bytes {
        io(0, split..bytes)?;
    }
    Ok(())
}

/// What a window on disk keeps in memory: a reader of its samples and a
/// transformer to make their transforms again.
pub struct Recompute {
    reader: SpillReader,
    transformer: Transformer,
    samples: Vec<f64>,
    spectrum: Spectrum,
    /// Per sensor, its channels; and per channel whether it is out of the
    /// segment read (see [`Segment::leaving_out`]).
    sensors: Vec<usize>,
    absent: Vec<bool>,
}

impl Recompute {
    /// `transformer` must be a clone of the one that made the transforms,
    /// of sensors with these channel counts.
    pub fn new(reader: SpillReader, transformer: Transformer, sensors: Vec<usize>) -> Self {
        Self {
            reader,
            transformer,
            samples: Vec::new(),
            spectrum: Spectrum::default(),
            sensors,
            absent: Vec::new(),
        }
    }

    /// The transform of the segment at `at`, bit for bit the one made when
    /// it was cut: the same samples, in the same two slices, through the
    /// same code.
    pub fn transform(&mut self, at: SpillAt) -> io::Result<&Spectrum> {
        self.reader.read(at, &mut self.samples)?;
        absent_channels(&self.sensors, at.mask, &mut self.absent);
        let seg = Segment::in_ring(at.start, self.reader.len, &self.samples)
            .leaving_out(at.mask, &self.absent);
        self.transformer.transform(&seg, &mut self.spectrum);
        Ok(&self.spectrum)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::align::AlignedChunk;
    use crate::pipeline::segment::Segmenter;

    /// Segments cut from chunks, written, and read back: the same samples
    /// in the same slices, across the ring's end and after a gap.
    #[test]
    fn segments_read_back_are_the_segments_written() {
        let (len, channels, window) = (8, 2, 3);
        let dir = std::env::temp_dir().join(format!("huddle-spill-{}", std::process::id()));
        let (mut writer, mut reader) = create(&dir, channels, len, window).unwrap();
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0, "unlinked");
        let mut segmenter = Segmenter::new(len, 0.5, &[channels]);
        let value = |ch: usize, p: i64| (p * 10 + ch as i64) as f64 + 0.25;
        let mut written = Vec::new();
        // 40 rows a chunk, then a gap of 13.
        for start in [0i64, 40, 80, 133, 173, 213, 253] {
            let rows = 40;
            let chunk = AlignedChunk {
                start,
                len: rows,
                data: (0..channels)
                    .flat_map(|ch| (0..rows as i64).map(move |i| value(ch, start + i)))
                    .collect(),
                present: 1,
            };
            segmenter.push(&chunk, |seg| {
                let halves: Vec<Vec<f64>> = (0..channels)
                    .flat_map(|ch| {
                        let (a, b) = seg.channel(ch);
                        [a.to_vec(), b.to_vec()]
                    })
                    .collect();
                written.push((writer.write(&seg).unwrap(), halves));
            });
            // The newest window's segments (and a few more) can be read.
            let recent = written.len().saturating_sub(window + 4);
            for (at, halves) in &written[recent..] {
                let mut out = Vec::new();
                reader.read(*at, &mut out).unwrap();
                let seg = Segment::in_ring(at.start, len, &out);
                let back: Vec<Vec<f64>> = (0..channels)
                    .flat_map(|ch| {
                        let (a, b) = seg.channel(ch);
                        [a.to_vec(), b.to_vec()]
                    })
                    .collect();
                assert_eq!(&back, halves, "segment at {}", at.start);
            }
        }
        assert!(written.len() > 40);
        // Long overwritten: said, not read wrong.
        let mut out = Vec::new();
        let err = reader.read(written[0].0, &mut out).unwrap_err();
        assert!(err.to_string().contains("not in the ring"), "{err}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// A ring goes on disk only where it leaves as much room again.
    #[test]
    fn a_ring_goes_where_there_is_room_for_it_twice() {
        assert!(free_bytes(&std::env::temp_dir()).is_some_and(|b| b > 0));
        assert_eq!(free_bytes(Path::new("/no/such/dir")), None);
        assert_eq!(too_little_room(100, Some(200)), None);
        assert_eq!(too_little_room(100, None), None);
        let why = too_little_room(600e6 as u64, Some(900e6 as u64)).unwrap();
        assert_eq!(
            why,
            "900 MB free, and the window's samples take up to 600 MB"
        );
        assert_eq!(ring_bytes(usize::MAX, usize::MAX, 9), u64::MAX);
    }

    /// A window on disk sums what a window of copies sums, bit for bit,
    /// through a spike that leaves (the window summed afresh from disk);
    /// when its file fails it starts again, empty, in memory, and the
    /// whole record's sums go on.
    #[test]
    fn a_window_on_disk_gives_the_sums_of_one_in_memory_and_survives_its_file() {
        use crate::config::SpectraConfig;
        use crate::pipeline::csd::CsdSum;
        use crate::pipeline::rolling::Rolling;
        use crate::pipeline::spectra::SpectraGrid;
        let (len, channels, capacity) = (32, 3, 6);
        let spectra = SpectraConfig {
            segment_len: len,
            ..SpectraConfig::default()
        };
        // The window at 9 of 17 bins: the total's others added apart.
        let (window_bins, kept) = (9, 17);
        let grid = SpectraGrid::new(kept, kept, 1);
        let mut transformer = Transformer::new(&spectra, 100.0, channels, grid);
        let dir = std::env::temp_dir().join(format!("huddle-spill-w-{}", std::process::id()));
        let (mut writer, reader) = create(&dir, channels, len, capacity).unwrap();
        let recompute = Recompute::new(reader, transformer.clone(), vec![channels]);
        let mut memory = Rolling::new(capacity, window_bins, kept, channels);
        let mut disk = Rolling::on_disk(capacity, window_bins, kept, channels, recompute);
        let mut segmenter = Segmenter::new(len, 0.5, &[channels]);
        let value = |ch: usize, p: i64| {
            let x = ((p * 7919 + ch as i64 * 104_729) % 1000) as f64 / 500.0 - 1.0;
            // One spike, a million times the rest in power.
            if (200..204).contains(&p) { x * 1e3 } else { x }
        };
        let same = |a: &CsdSum, b: &CsdSum| {
            assert_eq!((a.count, &a.re, &a.im), (b.count, &b.re, &b.im));
        };
        let mut pushed = 0;
        for start in (0..600).step_by(50) {
            let chunk = AlignedChunk {
                start,
                len: 50,
                data: (0..channels)
                    .flat_map(|ch| (0..50).map(move |i| value(ch, start + i)))
                    .collect(),
                present: 1,
            };
            segmenter.push(&chunk, |seg| {
                let mut spectrum = Spectrum::default();
                transformer.transform(&seg, &mut spectrum);
                let at = writer.write(&seg).unwrap();
                memory.push(spectrum.clone());
                disk.push_at(spectrum, seg.start, Some(at));
                pushed += 1;
            });
            same(memory.window(), disk.window());
            same(memory.total(), disk.total());
        }
        assert!(pushed > 3 * capacity, "{pushed}");
        assert_eq!((memory.resums, disk.resums), (1, 1), "the spike left");
        same(&memory.take_interval(), &disk.take_interval());
        // The file fails: the window starts again with the next segment.
        let mut last = Spectrum::default();
        let chunk = AlignedChunk {
            start: 600,
            len: 16,
            data: (0..channels)
                .flat_map(|ch| (0..16).map(move |i| value(ch, 600 + i)))
                .collect(),
            present: 1,
        };
        segmenter.push(&chunk, |seg| {
            transformer.transform(&seg, &mut last);
            let at = writer.write(&seg).unwrap();
            writer.file().set_len(0).unwrap();
            disk.push_at(last.clone(), seg.start, Some(at));
            memory.push(last.clone());
        });
        assert_eq!(disk.restarts, 1);
        assert_eq!(disk.oldest_start(), Some(576));
        let mut alone = CsdSum::new(window_bins, channels);
        alone.add(&last);
        same(disk.window(), &alone);
        same(memory.total(), disk.total());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
