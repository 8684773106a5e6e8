//! A fuzzer that runs on stable Rust, with overflow checks and debug
//! assertions on (the dev profile): structure-aware inputs for the wire
//! decoders, the miniSEED reader, StationXML, the config and the whole
//! pipeline, and (`peers.rs`) for what peers and disks say: DataLink
//! replies, SeedLink lines and packets, miniSEED 3 headers behind a good
//! CRC, the DataLink spool. Each input runs under `catch_unwind`, with
//! its memory counted and its time taken: an input that panics, allocates
//! more than 64 MiB or takes more than 5 s is saved under
//! `target/fuzz-crashes/` and the run exits 1.
//!
//!   cargo run --example fuzz -- [--seconds N] [--seed S] [--target NAME]
//!
//! Targets: binary, ascii, mseed, mseed3, stationxml, config, datalink,
//! seedlink, spool, resp, record, pipeline (default: all, in turn). `.ci/run`
//! runs it for two minutes.

mod peers;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use std::io::Cursor;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use huddle::config::Config;
use huddle::format::wire::binary::{self, Flags, Frame, FrameHeader, SampleFormat};
use huddle::format::wire::{BlockReader, BoardDecoder, StreamCounters, ascii};
use huddle::pipeline::{Pipeline, SnapshotKind};

/// The system allocator, counting: bytes held now, and the most held
/// since the last reset, so an input that makes huddle reserve what a
/// header claims is caught even when the reservation succeeds.
struct Counting;

static HELD: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

fn held(more: usize) {
    let now = HELD.fetch_add(more, Ordering::Relaxed) + more;
    PEAK.fetch_max(now, Ordering::Relaxed);
}

// SAFETY: every call is passed to `System` unchanged; only counted.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        held(layout.size());
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        held(layout.size());
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        HELD.fetch_sub(layout.size(), Ordering::Relaxed);
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if new_size > layout.size() {
            held(new_size - layout.size());
        } else {
            HELD.fetch_sub(layout.size() - new_size, Ordering::Relaxed);
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The most one input may hold at once, beyond what was held before it.
const MEMORY_LIMIT: usize = 64 << 20;
/// The longest one input may take.
const TIME_LIMIT: Duration = Duration::from_secs(5);

/// xorshift64*: fast, seedable, no dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn chance(&mut self, one_in: usize) -> bool {
        self.below(one_in) == 0
    }
    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }
}

/// Byte-level mutations: flips, interesting bytes, inserts, deletes,
/// duplicated and truncated stretches.
fn mutate(rng: &mut Rng, data: &mut Vec<u8>) {
    for _ in 0..1 + rng.below(8) {
        if data.is_empty() {
            data.push(rng.next() as u8);
            continue;
        }
        let at = rng.below(data.len());
        match rng.below(7) {
            0 => data[at] ^= 1 << rng.below(8),
            1 => {
                data[at] = rng.pick(&[0x00, 0xFF, 0x7F, 0x80, 0xA5, 0x5A, b'\n', b'*', b'-', b'9'])
            }
            2 => data.insert(at, rng.next() as u8),
            3 => {
                data.remove(at);
            }
            4 => {
                let len = rng.below(64).min(data.len() - at);
                let piece: Vec<u8> = data[at..at + len].to_vec();
                let to = rng.below(data.len());
                data.splice(to..to, piece);
            }
            5 => data.truncate(at),
            _ => {
                let v = rng.next().to_le_bytes();
                let n = rng.below(8) + 1;
                for (i, b) in v.iter().take(n).enumerate() {
                    if at + i < data.len() {
                        data[at + i] = *b;
                    }
                }
            }
        }
    }
}

fn interesting_f64(rng: &mut Rng) -> f64 {
    rng.pick(&[
        0.0,
        -0.0,
        1.0,
        -1.0,
        1e11,
        3.4e38,
        -3.4e38,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::MIN_POSITIVE,
        8_388_607.0,
        -8_388_608.0,
        2_147_483_647.0,
    ])
}

const CHANNELS: u8 = 3;
const RATE_MHZ: u32 = 100_000;

/// A board's stream as frames: mostly well-formed and in order, with
/// faults drawn at random (time and index jumps to extremes, restarts,
/// lost frames, other rates and channel counts, odd values).
fn frames(rng: &mut Rng, start_ns: i64) -> Vec<Frame> {
    let mut out = Vec::new();
    let (mut seq, mut index, mut time, mut boot) = (0u32, 0u64, start_ns, 1u16);
    for _ in 0..rng.below(120) + 1 {
        let n = rng.pick(&[1usize, 10, 50, 100]);
        let mut header = FrameHeader {
            board_id: 1,
            channels: CHANNELS,
            format: rng.pick(&[SampleFormat::I24, SampleFormat::I32, SampleFormat::F32]),
            flags: Flags(Flags::TIME_VALID),
            samples_per_channel: n as u16,
            boot_id: boot,
            rate_mhz: RATE_MHZ,
            seq,
            first_index: index,
            time_ns: time,
        };
        if rng.chance(30) {
            header.time_ns = rng.pick(&[
                i64::MAX,
                i64::MIN,
                -1,
                0,
                time.wrapping_add(86_400_000_000_000),
                time.wrapping_sub(3_600_000_000_000),
            ]);
        }
        if rng.chance(40) {
            header.first_index =
                rng.pick(&[u64::MAX, 1 << 63, (1 << 63) - 1, 0, index + 1_000_000]);
        }
        if rng.chance(50) {
            header.rate_mhz = rng.pick(&[1, 200_000, u32::MAX]);
        }
        if rng.chance(60) {
            header.channels = rng.pick(&[1u8, 2, 16]);
        }
        if rng.chance(40) {
            boot = boot.wrapping_add(1);
            header.boot_id = boot;
            header.flags.0 |= Flags::POWER_UP;
            (seq, index) = (0, 0);
            header.seq = 0;
            header.first_index = 0;
        }
        if rng.chance(20) {
            header.flags.0 |= rng.pick(&[Flags::CLIPPED, Flags::OVERFLOW]);
        }
        if rng.chance(25) {
            header.flags.0 &= !Flags::TIME_VALID;
        }
        let count = n * header.channels as usize;
        let samples: Vec<f64> = (0..count)
            .map(|_| {
                if rng.chance(200) {
                    interesting_f64(rng)
                } else {
                    (rng.below(2001) as f64 - 1000.0) * 1000.0
                }
            })
            .collect();
        out.push(Frame { header, samples });
        seq = seq.wrapping_add(if rng.chance(30) { 2 } else { 1 });
        index = index.wrapping_add(n as u64);
        time = time.wrapping_add((n as i64) * 10_000_000);
    }
    out
}

fn small_config(rng: &mut Rng) -> Config {
    let align = rng.pick(&["time", "index"]);
    let text = format!(
        "sample_rate_hz = 100.0\nalign = \"{align}\"\nreanchor_frames = {}\n[spectra]\nsegment_len = 64\naverage_segments = {}\nupdate_every_s = 1.0\nmin_segments = 2\nreject_transients = {}\n[output]\nbands_hz = [[1.0, 10.0], [10.0, 40.0]]\nhistory_every_s = 5\n{}",
        rng.below(4) + 1,
        rng.below(12) + 1,
        rng.chance(2),
        (1..=3)
            .map(|i| format!("[[sensor]]\nname = \"s{i}\"\nchannels = [\"x\", \"y\", \"z\"]\ncounts_per_unit = 1.0e6\nunit = \"m/s^2\"\nformat = \"binary\"\n"))
            .collect::<String>()
    );
    Config::parse(&text, Path::new("fuzz.toml")).expect("the fuzz config is valid")
}

/// Three boards' streams, encoded, optionally damaged, decoded and run
/// through the pipeline, records and history lines built and serialized.
fn pipeline_case(rng: &mut Rng) -> Vec<u8> {
    let config = small_config(rng);
    let start = rng.pick(&[
        1_780_000_000_000_000_000i64,
        0,
        -1_000_000_000,
        i64::MAX - 1_000_000_000_000,
    ]);
    let mut streams: Vec<Vec<u8>> = (0..3)
        .map(|_| {
            let mut bytes = Vec::new();
            for f in frames(rng, start) {
                binary::encode(&f, &mut bytes);
            }
            if rng.chance(4) {
                mutate(rng, &mut bytes);
            }
            bytes
        })
        .collect();
    let mut saved = Vec::new();
    for s in &streams {
        saved.extend_from_slice(&(s.len() as u32).to_le_bytes());
        saved.extend_from_slice(s);
    }
    let mut readers: Vec<BlockReader<Cursor<Vec<u8>>>> = streams
        .iter_mut()
        .map(|s| BlockReader::new(Cursor::new(std::mem::take(s)), BoardDecoder::binary()))
        .collect();
    let mut pipeline = Pipeline::new(&config);
    let mut done = [false; 3];
    let mut records = 0usize;
    while !done.iter().all(|&d| d) {
        let i = rng.below(3);
        if done[i] {
            continue;
        }
        match readers[i].next_block() {
            Ok(Some(block)) => {
                let _ = pipeline.push(i, &block);
            }
            _ => {
                done[i] = true;
                pipeline.end_of(i);
            }
        }
        if rng.chance(10) {
            let _ = pipeline.release_stall(|_| 0.5);
        }
        let updates = pipeline.take_updates();
        records += serialize(&pipeline, updates, &readers);
    }
    let (rest, last) = pipeline.finish();
    records += serialize(&pipeline, rest, &readers);
    if let Some(l) = last {
        records += serialize(&pipeline, vec![l], &readers);
    }
    std::hint::black_box(records);
    saved
}

fn serialize(
    pipeline: &Pipeline,
    snaps: Vec<huddle::pipeline::Snapshot>,
    readers: &[BlockReader<Cursor<Vec<u8>>>],
) -> usize {
    let counters: Vec<StreamCounters> = readers.iter().map(|r| *r.counters()).collect();
    for snap in &snaps {
        let text = if snap.kind == SnapshotKind::Interval {
            serde_json::to_string(&huddle::report::history::HistoryRecord::new(pipeline, snap))
        } else {
            let r = huddle::report::Record::new(pipeline, snap, &counters, false);
            let _ = huddle::report::table::table(&r, None);
            serde_json::to_string(&r)
        };
        std::hint::black_box(text.expect("records serialize"));
    }
    snaps.len()
}

/// Seeds of each byte-level target, from the repository's own files.
fn corpus(target: &str) -> Vec<Vec<u8>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let read = |p: &str| std::fs::read(root.join(p)).unwrap_or_default();
    match target {
        "binary" => vec![read("fixtures/demo/s1.bin")[..4000].to_vec()],
        "ascii" => {
            let mut lines = Vec::new();
            for i in 0..40u64 {
                ascii::encode(
                    &ascii::Line {
                        sample_index: i,
                        values: vec![i as f64, -3.5, 1e3],
                    },
                    i % 2 == 0,
                    &mut lines,
                );
            }
            vec![lines]
        }
        "mseed" => std::fs::read_dir(root.join("tests/data/mseed/codec"))
            .into_iter()
            .flatten()
            .filter_map(|e| e.ok())
            .filter(|e| e.path().extension().is_some_and(|x| x == "mseed"))
            .map(|e| std::fs::read(e.path()).unwrap_or_default())
            .collect(),
        "stationxml" => vec![read("tests/data/mseed/huddle/station.xml")],
        "config" => vec![read("config/huddle.toml")],
        // Times as records carry them; what the mutations make of them goes
        // into a record's text fields (see `record_case`).
        "record" => [
            "2026-06-01T00:00:00.000000000Z",
            "2026-06-0\u{e9}T00:00:\u{e9}0Z",
            "1970",
        ]
        .iter()
        .map(|s| s.as_bytes().to_vec())
        .collect(),
        other => peers::corpus(other, root),
    }
}

/// Runs one byte-level input through `target`.
/// A record whose text fields (its window's times, a gap's and an out
/// sensor's, a band's edge) are `text`: parsed as times and drawn by the
/// tail, which slice them (issue #39: a byte slice cut a character).
fn record_case(text: &str) {
    std::hint::black_box(huddle::time::parse_time_ns(text));
    let base = include_str!("../../tests/data/tail-record.jsonl");
    let Ok(mut r) = serde_json::from_str::<serde_json::Value>(base.trim()) else {
        return;
    };
    for key in ["window_start", "window_end"] {
        r[key] = text.into();
    }
    r["health"][0]["out"] = serde_json::json!({"reason": text, "since": text, "since_s": 1.0});
    r["channels"][0]["bands"][0]["band_hz"][0] = text.into();
    for width in [80, 200] {
        let style = huddle::view::tail::Style {
            color: false,
            width,
            rows: Some(24),
        };
        std::hint::black_box(huddle::view::tail::render(&r, Some(5.0), 60.0, style));
    }
}

fn run_bytes(target: &str, data: &[u8]) {
    match target {
        "record" => record_case(&String::from_utf8_lossy(data)),
        "binary" | "ascii" => {
            let decoder = if target == "binary" {
                BoardDecoder::binary()
            } else {
                BoardDecoder::ascii(3)
            };
            let mut reader = BlockReader::new(Cursor::new(data.to_vec()), decoder);
            let mut blocks = 0u64;
            while let Ok(Some(b)) = reader.next_block() {
                blocks += 1;
                std::hint::black_box(b.time_ns());
            }
            let c = reader.counters();
            assert!(
                c.bytes <= data.len() as u64,
                "consumed more bytes than given"
            );
            std::hint::black_box(blocks);
        }
        "mseed" => {
            for s in huddle::format::mseed::parse::scan(data) {
                std::hint::black_box(&s);
            }
            let _ = huddle::format::mseed::parse::parse_record(data);
        }
        "stationxml" => {
            let text = String::from_utf8_lossy(data);
            if let Ok(epochs) = huddle::format::stationxml::parse(&text, Path::new("fuzz.xml")) {
                for e in epochs.iter().filter_map(|e| e.response.as_ref()) {
                    for f in [0.01, 1.0, 50.0] {
                        std::hint::black_box(huddle::format::response::evaluate(
                            e,
                            huddle::config::Quantity::Acceleration,
                            f,
                        ));
                    }
                }
            }
        }
        "config" => {
            let text = String::from_utf8_lossy(data);
            if let Ok(c) = Config::parse(&text, Path::new("fuzz.toml")) {
                let again = Config::parse(&c.to_toml(), Path::new("again.toml"));
                assert!(
                    again.is_ok(),
                    "a valid config serializes to a valid one: {again:?}"
                );
                std::hint::black_box(c.warnings());
                std::hint::black_box(huddle::pipeline::plan::memory_warnings(&c));
            }
        }
        other => peers::run(other, data),
    }
}

/// StationXML mutations that keep it XML-shaped: an element's opening tag
/// repeated (deep nesting), a stretch repeated (many epochs, stages), a
/// number swapped for an extreme; or bytes, as for any target.
fn mutate_xml(rng: &mut Rng, data: &mut Vec<u8>) {
    let opens: Vec<usize> = (0..data.len().saturating_sub(1))
        .filter(|&i| data[i] == b'<' && data[i + 1].is_ascii_alphabetic())
        .collect();
    if opens.is_empty() || rng.chance(3) {
        mutate(rng, data);
        return;
    }
    let at = rng.pick(&opens);
    let end = (at..data.len())
        .find(|&i| data[i] == b'>')
        .map_or(data.len(), |i| i + 1);
    match rng.below(3) {
        0 => {
            let tag = data[at..end].to_vec();
            let times = rng.pick(&[2, 100, 300, 1000]);
            let piece: Vec<u8> = tag
                .iter()
                .copied()
                .cycle()
                .take(tag.len() * times)
                .collect();
            data.splice(at..at, piece);
        }
        1 => {
            let to = (end + rng.below(4000)).min(data.len());
            let piece = data[at..to].to_vec();
            for _ in 0..rng.pick(&[1, 10, 50]) {
                data.splice(to..to, piece.iter().copied());
            }
        }
        _ => {
            let to = (end..data.len())
                .find(|&i| data[i] == b'<')
                .unwrap_or(data.len());
            let value = rng.pick(&[
                "0",
                "-0",
                "NaN",
                "inf",
                "1e308",
                "-1e-308",
                "",
                "99999999999999999999",
            ]);
            data.splice(end..to, value.bytes());
        }
    }
}

/// Config mutations that keep the TOML shape: numbers swapped for extremes.
fn mutate_config(rng: &mut Rng, data: &mut Vec<u8>) {
    let text = String::from_utf8_lossy(data).into_owned();
    let lines: Vec<&str> = text.lines().collect();
    let keys: Vec<usize> = (0..lines.len())
        .filter(|&i| lines[i].contains(" = ") && !lines[i].starts_with('#'))
        .collect();
    if keys.is_empty() || rng.chance(3) {
        mutate(rng, data);
        return;
    }
    let i = rng.pick(&keys);
    let key = lines[i].split(" = ").next().unwrap();
    let value = rng.pick(&[
        "0",
        "-1",
        "1e308",
        "nan",
        "inf",
        "9223372036854775807",
        "18446744073709551615",
        "4611686018427387904",
        "0.0001",
        "\"\"",
        "\"g\"",
        "[]",
        "[[0.0, 1e9]]",
        "\"x\"",
        "1e-300",
        "true",
    ]);
    let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    out[i] = format!("{key} = {value}");
    *data = out.join("\n").into_bytes();
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let arg = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let seconds: f64 = arg("--seconds")
        .and_then(|s| s.parse().ok())
        .unwrap_or(60.0);
    let seed: u64 = arg("--seed").and_then(|s| s.parse().ok()).unwrap_or(0x5EED);
    let all = [
        "binary",
        "ascii",
        "mseed",
        "mseed3",
        "stationxml",
        "config",
        "datalink",
        "seedlink",
        "spool",
        "resp",
        "record",
        "pipeline",
    ];
    let targets: Vec<&str> = match arg("--target") {
        Some(t) => all.iter().copied().filter(|&x| x == t).collect(),
        None => all.to_vec(),
    };
    if targets.is_empty() {
        eprintln!("fuzz: --target is one of {}", all.join(", "));
        std::process::exit(64);
    }
    // Panics are what we look for: keep their messages short.
    std::panic::set_hook(Box::new(|info| {
        eprintln!("fuzz: panic: {info}");
    }));
    let crashes = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fuzz-crashes");
    let mut found = 0;
    let per_target = Duration::from_secs_f64(seconds / targets.len() as f64);
    let mut total = 0u64;
    for (t, target) in targets.iter().enumerate() {
        let mut rng = Rng(seed ^ (t as u64 + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15));
        let seeds = corpus(target);
        let started = Instant::now();
        let mut runs = 0u64;
        while started.elapsed() < per_target {
            let (input, result) = if *target == "pipeline" {
                let mut saved = Vec::new();
                let r = catch_unwind(AssertUnwindSafe(|| saved = pipeline_case(&mut rng)));
                (saved, r)
            } else {
                let mut data = seeds[rng.below(seeds.len())].clone();
                if *target == "config" {
                    for _ in 0..1 + rng.below(3) {
                        mutate_config(&mut rng, &mut data);
                    }
                } else if *target == "stationxml" {
                    mutate_xml(&mut rng, &mut data);
                } else {
                    mutate(&mut rng, &mut data);
                }
                let before = HELD.load(Ordering::Relaxed);
                PEAK.store(before, Ordering::Relaxed);
                let t = Instant::now();
                let r = catch_unwind(AssertUnwindSafe(|| run_bytes(target, &data)));
                let (took, most) = (t.elapsed(), PEAK.load(Ordering::Relaxed) - before);
                let r = r.and_then(|()| {
                    if most > MEMORY_LIMIT || took > TIME_LIMIT {
                        eprintln!(
                            "fuzz: {target}: an input held {} MiB and took {took:?}",
                            most >> 20
                        );
                        Err(Box::new("over the limits") as Box<dyn std::any::Any + Send>)
                    } else {
                        Ok(())
                    }
                });
                (data, r)
            };
            runs += 1;
            if result.is_err() {
                found += 1;
                let _ = std::fs::create_dir_all(&crashes);
                let path = crashes.join(format!("{target}-{seed}-{runs}.bin"));
                let _ = std::fs::write(&path, &input);
                eprintln!("fuzz: {target}: input saved to {}", path.display());
                if found >= 20 {
                    break;
                }
            }
        }
        total += runs;
        println!(
            "fuzz: {target}: {runs} inputs in {:.1} s",
            started.elapsed().as_secs_f64()
        );
    }
    println!("fuzz: {total} inputs, {found} panics (seed {seed})");
    if found > 0 {
        std::process::exit(1);
    }
}
