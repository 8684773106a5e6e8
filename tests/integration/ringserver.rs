//! Against a real SeedLink server, EarthScope's ringserver 4.5.3 (built by
//! `.ci/build-ringserver`, its path in `HUDDLE_RINGSERVER`). Ignored by a
//! plain `cargo test`; `.ci/run` runs them with
//! `cargo test --test integration -- --ignored ringserver`.

use std::time::{Duration, Instant};

use crate::common::ringserver::Ringserver;

use huddle::format::mseed::pack::{ChannelSpec, SampleSlice, pack_record};
use huddle::format::mseed::{Samples, SeedId};
use huddle::source::seedlink::{Client, Selection, Start, sequence_distance};

const START_NS: i64 = 1_780_272_000_000_000_000; // 2026-06-01

/// `records` 512-byte Steim-2 records of each of three channels at 100 Hz,
/// interleaved by time: (channel, start, samples, bytes) each.
fn records(per_channel: usize) -> Vec<(String, i64, Vec<i32>, Vec<u8>)> {
    let mut out = Vec::new();
    for c in ["HHZ", "HH1", "HH2"] {
        let spec = ChannelSpec {
            id: SeedId::parse(&format!("XX.HUD.00.{c}")).unwrap(),
            sample_rate_hz: 100.0,
            record_len: 512,
        };
        let samples: Vec<i32> = (0..per_channel * 400)
            .map(|i| ((i as f64 * 0.05).sin() * 5e4) as i32 + (i as i32 * 7919 % 301) - 150)
            .collect();
        let (mut at, mut seq) = (0usize, 1u32);
        while out
            .iter()
            .filter(|r: &&(String, i64, Vec<i32>, Vec<u8>)| r.0 == c)
            .count()
            < per_channel
        {
            let start = START_NS + (at as i64) * 10_000_000;
            let prev = at.checked_sub(1).map(|p| samples[p]);
            let (bytes, n) =
                pack_record(&spec, seq, start, SampleSlice::Int(&samples[at..]), prev).unwrap();
            out.push((c.to_string(), start, samples[at..at + n].to_vec(), bytes));
            at += n;
            seq += 1;
        }
    }
    out.sort_by_key(|r| (r.1, r.0.clone()));
    out
}

fn receive(client: &mut Client, n: usize) -> Vec<(u32, Vec<u8>)> {
    let t = Instant::now();
    let mut got = Vec::new();
    while got.len() < n {
        assert!(
            t.elapsed() < Duration::from_secs(20),
            "only {} of {n} packets: {:?}",
            got.len(),
            got.iter().map(|g: &(u32, Vec<u8>)| g.0).collect::<Vec<_>>()
        );
        match client.next_packet() {
            Ok(p) => got.push((p.sequence, p.record)),
            Err(e)
                if matches!(
                    e.kind(),
                    std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
                ) => {}
            Err(e) => panic!("{e}"),
        }
    }
    got
}

#[test]
#[ignore = "needs ringserver: HUDDLE_RINGSERVER"]
fn ringserver_seedlink_delivers_every_record_and_resumes_after_a_sequence_number() {
    let tmp = tempfile::tempdir().unwrap();
    let server = Ringserver::start(tmp.path());
    let written = records(20);
    let selection = Selection {
        network: "XX".into(),
        station: "HUD".into(),
        selectors: vec!["00HH?.D".into()],
    };
    // Subscribed first: the records stream as the server takes them in.
    let mut client = Client::connect(&server.addr(), Duration::from_millis(500)).unwrap();
    assert!(
        client.server[0].to_lowercase().contains("seedlink"),
        "{:?}",
        client.server
    );
    client.subscribe(&selection, Start::Next).unwrap();
    let bytes: Vec<u8> = written.iter().flat_map(|r| r.3.clone()).collect();
    // Into the scanned directory whole, as a file that appears.
    let part = tmp.path().join("XX.HUD.mseed.part");
    std::fs::write(&part, &bytes).unwrap();
    std::fs::rename(&part, server.scan.join("XX.HUD.mseed")).unwrap();
    let got = receive(&mut client, written.len());
    // Every record, byte for byte, in the order written; consecutive numbers.
    for (i, ((_, record), w)) in got.iter().zip(&written).enumerate() {
        assert_eq!(record, &w.3, "record {i} ({} at {})", w.0, w.1);
        let parsed = huddle::format::mseed::parse::parse_record(record).unwrap();
        assert_eq!(parsed.samples, Samples::Int(w.2.clone()));
    }
    for pair in got.windows(2) {
        assert_eq!(sequence_distance(pair[0].0, pair[1].0), 1);
    }
    drop(client);

    // A new link resumes after the 30th packet kept: nothing again, nothing lost.
    let kept = got[29].0;
    let mut client = Client::connect(&server.addr(), Duration::from_millis(500)).unwrap();
    client
        .subscribe(&selection, Start::After(kept, None))
        .unwrap();
    let rest = receive(&mut client, got.len() - 30);
    assert_eq!(rest[0].0, got[30].0, "resumed at the packet after {kept}");
    assert_eq!(rest, got[30..].to_vec());
    // And nothing more comes: no duplicate at the end.
    std::thread::sleep(Duration::from_millis(700));
    match client.next_packet() {
        Ok(p) => panic!("an extra packet {}", p.sequence),
        Err(e) => assert!(
            matches!(
                e.kind(),
                std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
            ),
            "{e}"
        ),
    }
    drop(client);

    // From a time, out of the ring: every record that ends after it.
    let t0 = START_NS + 40_000_000_000;
    let expected: Vec<&Vec<u8>> = written
        .iter()
        .filter(|w| w.1 + w.2.len() as i64 * 10_000_000 > t0)
        .map(|w| &w.3)
        .collect();
    let mut client = Client::connect(&server.addr(), Duration::from_millis(500)).unwrap();
    client.subscribe(&selection, Start::Time(t0)).unwrap();
    let later = receive(&mut client, expected.len());
    let later: Vec<&Vec<u8>> = later.iter().map(|l| &l.1).collect();
    assert_eq!(later, expected);
}

/// The demo's three boards as SEED stations XX.HS1.00 to XX.HS3.00
/// (HN1, HN2, HNZ): a hidden huddle whose estimates huddle must find the
/// same live as from the file.
struct Hidden {
    dir: std::path::PathBuf,
    config: huddle::config::Config,
    /// Every record of the archive in time order: (id, start, last, bytes).
    records: Vec<(SeedId, i64, i64, Vec<u8>)>,
    /// The replay's final record.
    file_final: serde_json::Value,
    /// Per channel (`NET.STA.LOC.CHA`): ns after its last sample.
    ends: std::collections::BTreeMap<String, i64>,
}

fn last_record(path: &std::path::Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap();
    serde_json::from_str(text.lines().last().expect("a record")).unwrap()
}

/// Replays the SDS archive `sds` with `config`'s sensors as miniSEED
/// into `dir/file-out`: its records, and the final one.
fn replay_file(
    sds: &std::path::Path,
    config: &huddle::config::Config,
    dir: &std::path::Path,
) -> (usize, serde_json::Value) {
    use crate::common::replay_with_config;
    let mut file = config.clone();
    for s in &mut file.sensor {
        s.format = huddle::format::wire::WireFormat::Mseed;
        s.port = None;
        s.paths = vec![sds.to_owned()];
    }
    let replay_config = dir.join("replay.toml");
    std::fs::write(&replay_config, file.to_toml()).unwrap();
    let out = dir.join("file-out");
    replay_with_config(sds, &replay_config, &out);
    let estimates = out.join("estimates.jsonl");
    let records = std::fs::read_to_string(&estimates).unwrap().lines().count();
    (records, last_record(&estimates))
}

fn hidden_huddle(dir: &std::path::Path) -> Hidden {
    use crate::common::{huddle, stderr};
    let demo = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/demo");
    let mut config = huddle::config::Config::from_file(&demo.join("huddle.toml")).unwrap();
    for (i, s) in config.sensor.iter_mut().enumerate() {
        s.id = Some(format!("XX.HS{}.00", i + 1));
        s.channels = vec!["HN1".into(), "HN2".into(), "HNZ".into()];
    }
    let named = dir.join("named.toml");
    std::fs::write(&named, config.to_toml()).unwrap();
    let sds = dir.join("sds");
    let o = huddle(&[
        "export",
        demo.to_str().unwrap(),
        "--config",
        named.to_str().unwrap(),
        "--mseed",
        sds.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // The file's estimates.
    let (_, file_final) = replay_file(&sds, &config, dir);
    // Every record, as a digitizer would send them: in time order.
    let mut records = Vec::new();
    let mut ends = std::collections::BTreeMap::new();
    let mut stack = vec![sds.clone()];
    while let Some(p) = stack.pop() {
        if p.is_dir() {
            stack.extend(std::fs::read_dir(&p).unwrap().map(|e| e.unwrap().path()));
            continue;
        }
        // The export's station.xml lies beside the records.
        if p.file_name() == Some(std::ffi::OsStr::new("station.xml")) {
            continue;
        }
        let bytes = std::fs::read(&p).unwrap();
        for chunk in bytes.chunks(512) {
            let r = huddle::format::mseed::parse::parse_record(chunk).unwrap();
            let h = &r.header;
            let step = 1e9 / h.sample_rate_hz;
            let last = h.start_ns + ((h.samples - 1) as f64 * step).round() as i64;
            let end = h.start_ns + (h.samples as f64 * step).round() as i64;
            let e = ends.entry(h.id.to_string()).or_insert(end);
            *e = (*e).max(end);
            records.push((h.id.clone(), h.start_ns, last, chunk.to_vec()));
        }
    }
    records.sort_by_key(|r| (r.1, r.0.to_string()));
    Hidden {
        dir: dir.to_owned(),
        config,
        records,
        file_final,
        ends,
    }
}

/// Writes `records` to the server over DataLink, each acknowledged.
fn feed(server: &str, records: &[(SeedId, i64, i64, Vec<u8>)]) {
    let mut link =
        huddle::sink::datalink::DataLink::connect(server, Duration::from_secs(5)).unwrap();
    for (id, start, last, bytes) in records {
        link.write(id, *start, *last, bytes).unwrap();
    }
}

/// huddle run following the hidden huddle's stations from `server`: one
/// group (`--config live.toml`) or several (`--config-dir`).
struct LiveRun {
    dir: std::path::PathBuf,
    args: Vec<String>,
    groups: Vec<String>,
    state: std::path::PathBuf,
    child: Option<std::process::Child>,
    starts: usize,
}

impl Drop for LiveRun {
    fn drop(&mut self) {
        if let Some(c) = &mut self.child {
            let _ = c.kill();
            let _ = c.wait();
        }
    }
}

impl LiveRun {
    fn new(hidden: &Hidden, server: &str) -> LiveRun {
        let path = hidden.dir.join("live.toml");
        let args = vec!["--config".into(), path.to_string_lossy().into_owned()];
        LiveRun::with_configs(hidden, server, args, &[path])
    }

    /// Groups `names`, each following every station, in one config dir.
    fn groups(hidden: &Hidden, server: &str, names: &[&str]) -> LiveRun {
        let dir = hidden.dir.join("groups");
        std::fs::create_dir_all(&dir).unwrap();
        let paths: Vec<_> = names
            .iter()
            .map(|n| dir.join(format!("{n}.toml")))
            .collect();
        let args = vec!["--config-dir".into(), dir.to_string_lossy().into_owned()];
        LiveRun::with_configs(hidden, server, args, &paths)
    }

    fn with_configs(
        hidden: &Hidden,
        server: &str,
        args: Vec<String>,
        paths: &[std::path::PathBuf],
    ) -> LiveRun {
        use huddle::config::LinkStart;
        use huddle::format::wire::WireFormat;
        let mut c = hidden.config.clone();
        for s in &mut c.sensor {
            s.format = WireFormat::Seedlink;
            s.port = None;
            s.server = Some(server.to_string());
            s.start = Some(LinkStart::Ring);
        }
        let state = hidden.dir.join("state");
        c.daemon.state_dir = state.clone();
        c.daemon.record_dir = hidden.dir.join("rec");
        c.daemon.link_timeout_s = 1.0;
        c.daemon.max_stall_s = 120.0;
        let mut groups = Vec::new();
        for path in paths {
            let group = path.file_stem().unwrap().to_string_lossy().into_owned();
            c.output.dir = hidden.dir.join(format!("{group}-out"));
            std::fs::write(path, c.to_toml()).unwrap();
            groups.push(group);
        }
        LiveRun {
            dir: hidden.dir.clone(),
            args,
            groups,
            state,
            child: None,
            starts: 0,
        }
    }

    fn start(&mut self) {
        let log = self.dir.join(format!("daemon-{}.log", self.starts));
        self.starts += 1;
        self.child = Some(
            std::process::Command::new(env!("CARGO_BIN_EXE_huddle"))
                .arg("run")
                .args(&self.args)
                .env("RUST_LOG", "huddle=debug")
                .stdout(std::process::Stdio::null())
                .stderr(std::fs::File::create(log).unwrap())
                .spawn()
                .unwrap(),
        );
    }

    /// Waits until each group's three links have connected `n` times in all.
    fn wait_connected(&self, n: usize) {
        let t = Instant::now();
        while self.log().matches("SeedLink connected").count() < 3 * n * self.groups.len() {
            assert!(t.elapsed() < Duration::from_secs(20), "{}", self.log());
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    fn log(&self) -> String {
        (0..self.starts)
            .map(|i| {
                std::fs::read_to_string(self.dir.join(format!("daemon-{i}.log")))
                    .unwrap_or_default()
            })
            .collect()
    }

    /// Per channel, the saved end of what group `group`'s links took.
    fn saved_ends_of(&self, group: &str) -> std::collections::BTreeMap<String, i64> {
        let mut out = std::collections::BTreeMap::new();
        let Ok(dir) = std::fs::read_dir(self.state.join(group)) else {
            return out;
        };
        for e in dir {
            let p = e.unwrap().path();
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            let Some(label) = name
                .strip_prefix("seedlink-")
                .and_then(|n| n.strip_suffix(".json"))
            else {
                continue;
            };
            let Ok(text) = std::fs::read_to_string(&p) else {
                continue;
            };
            let v: serde_json::Value = serde_json::from_str(&text).unwrap();
            for (ch, end) in v["ends_ns"].as_object().unwrap() {
                out.insert(format!("{label}.{ch}"), end.as_i64().unwrap());
            }
        }
        out
    }

    /// The first group's saved ends.
    fn saved_ends(&self) -> std::collections::BTreeMap<String, i64> {
        self.saved_ends_of(&self.groups[0])
    }

    /// Waits until every group's saved ends reach `want` (every channel).
    fn wait_for(&self, want: &std::collections::BTreeMap<String, i64>, what: &str) {
        let t = Instant::now();
        loop {
            let reached = |got: &std::collections::BTreeMap<String, i64>| {
                want.iter().all(|(k, v)| got.get(k).is_some_and(|g| g >= v))
            };
            let got = self.saved_ends();
            if self.groups.iter().all(|g| reached(&self.saved_ends_of(g))) {
                return;
            }
            assert!(
                t.elapsed() < Duration::from_secs(60),
                "{what}: the links took {got:?}, not {want:?}\n{}",
                self.log()
            );
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    fn signal(&mut self, signal: nix::sys::signal::Signal) {
        let child = self.child.as_mut().expect("running");
        nix::sys::signal::kill(nix::unistd::Pid::from_raw(child.id() as i32), signal).unwrap();
        let status = child.wait().unwrap();
        if signal == nix::sys::signal::Signal::SIGTERM {
            assert!(status.success(), "exit {status:?}\n{}", self.log());
        }
        self.child = None;
    }

    fn final_record(&self) -> serde_json::Value {
        self.final_record_of(&self.groups[0])
    }

    fn final_record_of(&self, group: &str) -> serde_json::Value {
        let r = last_record(&self.dir.join(format!("{group}-out/estimates.jsonl")));
        assert_eq!(r["final"], true);
        r
    }
}

/// Per channel, the end of the records before index `n`.
fn ends_of(
    records: &[(SeedId, i64, i64, Vec<u8>)],
    rate: f64,
) -> std::collections::BTreeMap<String, i64> {
    let mut out = std::collections::BTreeMap::new();
    for (id, _, last, _) in records {
        let end = last + (1e9 / rate).round() as i64;
        let e = out.entry(id.to_string()).or_insert(end);
        *e = (*e).max(end);
    }
    out
}

fn assert_same_as_the_file(live: &serde_json::Value, hidden: &Hidden) {
    let file = &hidden.file_final;
    assert_eq!(
        live["segments"], file["segments"],
        "segments: live and file\n{}",
        live["health"]
    );
    assert_eq!(live["segments_dropped"], 0);
    assert_eq!(file["segments_dropped"], 0);
    for h in live["health"].as_array().unwrap() {
        let s = &h["stream"];
        assert_eq!(s["gap_samples"], 0, "{}: nothing lost", h["sensor"]);
        assert_eq!(s["overlap_samples"], 0, "{}: nothing doubled", h["sensor"]);
    }
    // The same numbers, not only the same count.
    let noise = |r: &serde_json::Value| -> Vec<f64> {
        r["channels"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|c| c["bands"].as_array().unwrap().clone())
            .filter_map(|b| b["multi_axis"]["noise_db"].as_f64())
            .collect()
    };
    let (a, b) = (noise(live), noise(file));
    assert_eq!(a.len(), b.len());
    assert!(!a.is_empty());
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() < 1e-9, "live {x} dB, file {y} dB");
    }
}

/// The done-when of #11: a hidden huddle streamed through a ringserver that
/// is stopped and started again mid-stream gives the same segments and the
/// same estimates as the file, with no gap and no duplicate.
#[test]
#[ignore = "needs ringserver: HUDDLE_RINGSERVER"]
fn ringserver_restarted_mid_stream_costs_no_segment() {
    let tmp = tempfile::tempdir().unwrap();
    let (hidden, live) = through_a_restart(tmp.path(), Ringserver::stop, false);
    assert!(live.log().contains("SeedLink lost"), "{}", live.log());
    assert_same_as_the_file(&live.final_record(), &hidden);
}

/// The hidden huddle streamed through a ringserver that `restart` ends
/// mid-stream before it is started again; with `links_first`, the second
/// half is sent only when the links are back. Returns when the run has
/// taken everything and stopped.
fn through_a_restart(
    tmp: &std::path::Path,
    restart: fn(&mut Ringserver),
    links_first: bool,
) -> (Hidden, LiveRun) {
    let hidden = hidden_huddle(tmp);
    let mut server = Ringserver::start(&tmp.join("rs"));
    let mut live = LiveRun::new(&hidden, &server.addr());
    live.start();
    live.wait_connected(1);
    let half = hidden.records.len() / 2;
    feed(&server.addr(), &hidden.records[..half]);
    live.wait_for(&ends_of(&hidden.records[..half], 200.0), "the first half");
    restart(&mut server);
    std::thread::sleep(Duration::from_millis(1500));
    server.start_again();
    if links_first {
        live.wait_connected(2);
    }
    feed(&server.addr(), &hidden.records[half..]);
    live.wait_for(&hidden.ends, "everything");
    live.signal(nix::sys::signal::Signal::SIGTERM);
    (hidden, live)
}

/// Issue #22, finding 14: ringserver killed (SIGKILL) mid-stream and
/// started again discards its ring and numbers packets from 1 again. A
/// link resumed with `DATA seq` alone was placed at a stranger's packet of
/// that number (or past the ring's end, waiting for good): the group lost
/// 25-31 s per station, here the whole second half of one. Resumed with
/// `DATA seq time`, ringserver finds its packet `seq` is not the one taken
/// and starts from that time: with the links back before the data, the
/// run is the file's to the last digit; with the data first, ringserver
/// cannot serve the first packet of its new ring over SeedLink 3 (the
/// limit `start = "ring"` documents), so at most that one record of one
/// station is lost, and counted as a gap.
#[test]
#[ignore = "needs ringserver: HUDDLE_RINGSERVER"]
fn ringserver_killed_and_started_with_a_new_ring_costs_no_segment() {
    for links_first in [true, false] {
        let tmp = tempfile::tempdir().unwrap();
        let (hidden, live) = through_a_restart(tmp.path(), Ringserver::kill, links_first);
        let last = live.final_record();
        if links_first {
            assert_same_as_the_file(&last, &hidden);
            continue;
        }
        let gaps: Vec<u64> = last["health"]
            .as_array()
            .unwrap()
            .iter()
            .map(|h| h["stream"]["gap_samples"].as_u64().unwrap())
            .collect();
        let (segments, file) = (
            last["segments"].as_u64(),
            hidden.file_final["segments"].as_u64(),
        );
        // One record of 512 bytes holds some 200 to 400 samples.
        assert!(
            gaps.iter().filter(|&&g| g > 0).count() <= 1 && gaps.iter().all(|&g| g <= 450),
            "gap samples per station {gaps:?}"
        );
        assert!(
            segments.unwrap() + 3 >= file.unwrap(),
            "{segments:?} of {file:?}"
        );
    }
}

/// The hidden huddle, a ringserver and `huddle run` following it, its
/// links up; then the first `part` of the records fed and taken.
fn following(tmp: &std::path::Path, part: usize) -> (Hidden, Ringserver, LiveRun, usize) {
    let hidden = hidden_huddle(tmp);
    let server = Ringserver::start(&tmp.join("rs"));
    let mut live = LiveRun::new(&hidden, &server.addr());
    live.start();
    live.wait_connected(1);
    let n = hidden.records.len() / part;
    feed(&server.addr(), &hidden.records[..n]);
    live.wait_for(&ends_of(&hidden.records[..n], 200.0), "the first part");
    (hidden, server, live, n)
}

/// A hung server (SIGSTOP) for longer than the timeouts: the links see it
/// silent, drop it, retry until it answers, and resume: nothing lost.
#[test]
#[ignore = "needs ringserver: HUDDLE_RINGSERVER"]
fn ringserver_frozen_longer_than_the_timeouts_costs_no_segment() {
    let tmp = tempfile::tempdir().unwrap();
    let (hidden, server, mut live, third) = following(tmp.path(), 3);
    server.freeze(true);
    // link_timeout_s = 1: asked at 1 s, dropped at 2 s, then retried.
    std::thread::sleep(Duration::from_secs(4));
    server.freeze(false);
    live.wait_connected(2);
    feed(&server.addr(), &hidden.records[third..]);
    live.wait_for(&hidden.ends, "everything");
    live.signal(nix::sys::signal::Signal::SIGTERM);
    let log = live.log();
    assert!(log.contains("SeedLink lost (no answer for"), "{log}");
    assert_same_as_the_file(&live.final_record(), &hidden);
}

/// huddle killed (SIGKILL) and started again while the stream goes on: it
/// resumes after the packet it saved, and takes every later sample once.
#[test]
#[ignore = "needs ringserver: HUDDLE_RINGSERVER"]
fn ringserver_huddle_killed_and_restarted_resumes_from_its_saved_sequence() {
    let tmp = tempfile::tempdir().unwrap();
    let (hidden, server, mut live, half) = following(tmp.path(), 2);
    live.signal(nix::sys::signal::Signal::SIGKILL);
    let saved = live.saved_ends();
    // The stream goes on while huddle is down.
    feed(&server.addr(), &hidden.records[half..]);
    live.start();
    live.wait_for(&hidden.ends, "everything");
    live.signal(nix::sys::signal::Signal::SIGTERM);
    let log = live.log();
    assert_eq!(log.matches("resuming after packet").count(), 3, "{log}");
    let last = live.final_record();
    for (i, h) in last["health"].as_array().unwrap().iter().enumerate() {
        let label = format!("XX.HS{}.00.", i + 1);
        let of = |m: &std::collections::BTreeMap<String, i64>| -> Vec<i64> {
            m.iter()
                .filter(|(k, _)| k.starts_with(&label))
                .map(|(_, v)| *v)
                .collect()
        };
        // From the latest saved end of its channels to the earliest last one.
        let from = *of(&saved).iter().max().unwrap();
        let to = *of(&hidden.ends).iter().min().unwrap();
        let want = (to - from) / 5_000_000;
        let s = &h["stream"];
        assert_eq!(
            s["samples"], want,
            "{label}: every sample after the saved ones, once"
        );
        assert_eq!(s["gap_samples"], 0);
        assert_eq!(s["overlap_samples"], 0);
    }
    assert!(last["segments"].as_u64().unwrap() > 20);
}

/// Many groups on one host (`--config-dir`): each follows its stations on
/// its own links, with its own state and outputs, on one runtime; each
/// gives the file's estimates.
#[test]
#[ignore = "needs ringserver: HUDDLE_RINGSERVER"]
fn ringserver_feeds_many_groups_of_one_config_dir() {
    let tmp = tempfile::tempdir().unwrap();
    let hidden = hidden_huddle(tmp.path());
    let server = Ringserver::start(&tmp.path().join("rs"));
    let mut live = LiveRun::groups(&hidden, &server.addr(), &["site-a", "site-b"]);
    live.start();
    live.wait_connected(1);
    // As a digitizer would, though faster than real time: in pieces.
    for piece in hidden.records.chunks(hidden.records.len() / 10 + 1) {
        feed(&server.addr(), piece);
    }
    live.wait_for(&hidden.ends, "everything");
    live.signal(nix::sys::signal::Signal::SIGTERM);
    assert!(live.log().contains("groups=2"), "{}", live.log());
    for g in ["site-a", "site-b"] {
        assert_same_as_the_file(&live.final_record_of(g), &hidden);
    }
}

/// Data the ring no longer holds when huddle comes back (a small ring that
/// wrapped while huddle was down): the link notices its saved packet is
/// gone, takes what the ring still holds after the saved times, and what is
/// really lost is one gap per sensor, declared and counted; nothing doubled.
#[test]
#[ignore = "needs ringserver: HUDDLE_RINGSERVER"]
fn ringserver_data_gone_from_the_ring_are_a_counted_gap() {
    let tmp = tempfile::tempdir().unwrap();
    let hidden = hidden_huddle(tmp.path());
    // About 2000 packets: the hidden huddle sends several times that.
    let server = Ringserver::start_with_ring(&tmp.path().join("rs"), 1 << 20);
    let mut live = LiveRun::new(&hidden, &server.addr());
    live.start();
    live.wait_connected(1);
    let n = hidden.records.len();
    let first = n / 5;
    feed(&server.addr(), &hidden.records[..first]);
    live.wait_for(&ends_of(&hidden.records[..first], 200.0), "the first fifth");
    live.signal(nix::sys::signal::Signal::SIGKILL);
    // More than the ring holds goes by while huddle is down.
    let back = first + n / 2;
    feed(&server.addr(), &hidden.records[first..back]);
    live.start();
    live.wait_connected(2);
    // A few new records, which show the resumed links their gap; the
    // links then take what the ring still holds, before more overwrites it.
    feed(&server.addr(), &hidden.records[back..back + 30]);
    live.wait_for(
        &ends_of(&hidden.records[..back + 30], 200.0),
        "the ring's rest",
    );
    feed(&server.addr(), &hidden.records[back + 30..]);
    live.wait_for(&hidden.ends, "everything");
    live.signal(nix::sys::signal::Signal::SIGTERM);
    let log = live.log();
    assert!(log.contains("the ring no longer holds the packet"), "{log}");
    let last = live.final_record();
    for h in last["health"].as_array().unwrap() {
        let s = &h["stream"];
        assert!(
            s["index_gaps"].as_u64().unwrap() >= 1,
            "{}: a gap declared",
            h["sensor"]
        );
        // Counted per channel: three of them.
        let gap = s["gap_samples"].as_u64().unwrap() / 3;
        assert_eq!(s["overlap_samples"], 0, "{}: nothing doubled", h["sensor"]);
        // What the ring still held was taken: the gap is shorter than the
        // time huddle was down (records first..back, about half of the 600 s).
        let down_s = 600.0 * (back - first) as f64 / n as f64;
        let gap_s = gap as f64 / 200.0;
        assert!(
            gap_s > 10.0 && gap_s < down_s - 10.0,
            "{}: gap {gap_s} s of {down_s} s down",
            h["sensor"]
        );
    }
    assert!(last["segments"].as_u64().unwrap() < hidden.file_final["segments"].as_u64().unwrap());
}

/// Issue #27: a ring that already holds the whole huddle (`start =
/// "ring"`), taken in a burst, with segments of 1024, a 300-segment window
/// and an update every 1, 10 or 600 s of data: records come while the
/// links catch up, SIGTERM ends the run within 10 s with exit 0, and the
/// final record covers every segment the file's replay has.
#[test]
#[ignore = "needs ringserver: HUDDLE_RINGSERVER"]
fn ringserver_a_catch_up_at_any_update_rate_writes_records_and_stops_in_time() {
    let tmp = tempfile::tempdir().unwrap();
    let mut hidden = hidden_huddle(tmp.path());
    let server = Ringserver::start(&tmp.path().join("rs"));
    // A ring already in use: its first packet, which SeedLink 3 cannot
    // read back from ringserver, is another station's.
    let other = SeedId::parse("XX.OTHER.00.HNZ").unwrap();
    let (first, _) = huddle::format::mseed::pack::pack_record(
        &huddle::format::mseed::pack::ChannelSpec {
            id: other.clone(),
            sample_rate_hz: 100.0,
            record_len: 512,
        },
        1,
        0,
        huddle::format::mseed::pack::SampleSlice::Int(&[1, 2, 3]),
        None,
    )
    .unwrap();
    feed(&server.addr(), &[(other, 0, 20_000_000, first)]);
    feed(&server.addr(), &hidden.records);
    let c = &mut hidden.config;
    c.spectra.segment_len = 1024;
    c.spectra.overlap = 0.5;
    c.spectra.average_segments = 300;
    c.output.bands_hz = vec![[1.0, 10.0]];
    c.output.history_every_s = 0.0;
    c.daemon.max_stall_s = 60.0;
    for every in [1.0, 10.0, 600.0] {
        let dir = tmp.path().join(format!("every-{every}"));
        std::fs::create_dir_all(&dir).unwrap();
        let mut config = hidden.config.clone();
        config.spectra.update_every_s = every;
        // The file's segments with the same settings.
        let (file_records, file_final) = replay_file(&tmp.path().join("sds"), &config, &dir);
        let run = Hidden {
            dir: dir.clone(),
            config,
            records: Vec::new(),
            file_final: file_final.clone(),
            ends: hidden.ends.clone(),
        };
        let mut live = LiveRun::new(&run, &server.addr());
        live.start();
        live.wait_for(&hidden.ends, "the whole ring");
        // Records while running, not only at the end.
        let estimates = dir.join("live-out/estimates.jsonl");
        let t = Instant::now();
        while std::fs::read_to_string(&estimates).map_or(0, |s| s.lines().count()) == 0 {
            assert!(
                t.elapsed() < Duration::from_secs(30),
                "update_every_s = {every}: no record 30 s after the ring was taken\n{}",
                live.log()
            );
            std::thread::sleep(Duration::from_millis(100));
        }
        let t = Instant::now();
        live.signal(nix::sys::signal::Signal::SIGTERM);
        let stopped = t.elapsed();
        assert!(
            stopped < Duration::from_secs(10),
            "update_every_s = {every}: SIGTERM took {stopped:?}"
        );
        let last = live.final_record();
        assert_eq!(
            last["segments"], file_final["segments"],
            "update_every_s = {every}: the final record covers every segment"
        );
        // Nothing coalesced or skipped: an update per `every` seconds of
        // the 594 s aligned, and the final record. (A replay of the file
        // writes fewer: its blocks are several records long, and an
        // aligned chunk asks for one update however many fall due in it.)
        let live_records = std::fs::read_to_string(&estimates).unwrap().lines().count();
        let want = (594.0 / every).floor() + 1.0;
        assert!(
            (live_records as f64 - want).abs() <= 3.0,
            "update_every_s = {every}: {live_records} records, about {want} due ({file_records} in the file's replay)"
        );
    }
}

/// Issue #22, finding 4: one record dated 2100 in the middle of a station's
/// stream is set aside and counted; the station is not silenced, its saved
/// state does not move to 2100, and the run is the file's to the last
/// digit. A saved state that points into the future is ignored at start.
#[test]
#[ignore = "needs ringserver: HUDDLE_RINGSERVER"]
fn ringserver_a_record_dated_2100_is_quarantined_and_silences_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let hidden = hidden_huddle(tmp.path());
    let server = Ringserver::start(&tmp.path().join("rs"));
    let mut live = LiveRun::new(&hidden, &server.addr());
    live.start();
    live.wait_connected(1);
    let half = hidden.records.len() / 2;
    feed(&server.addr(), &hidden.records[..half]);
    let id = SeedId::parse("XX.HS1.00.HN1").unwrap();
    let in_2100 = huddle::time::parse_time_ns("2100-01-01T00:00:00").unwrap();
    let (bytes, _) = huddle::format::mseed::pack::pack_record(
        &huddle::format::mseed::pack::ChannelSpec {
            id: id.clone(),
            sample_rate_hz: 200.0,
            record_len: 512,
        },
        1,
        in_2100,
        huddle::format::mseed::pack::SampleSlice::Int(&[7; 100]),
        None,
    )
    .unwrap();
    feed(
        &server.addr(),
        &[(id, in_2100, in_2100 + 495_000_000, bytes)],
    );
    feed(&server.addr(), &hidden.records[half..]);
    live.wait_for(&hidden.ends, "everything");
    let saved = live.saved_ends();
    assert!(
        saved.values().all(|&e| e < in_2100),
        "the saved state stays in the data's time: {saved:?}"
    );
    live.signal(nix::sys::signal::Signal::SIGTERM);
    let last = live.final_record();
    assert_eq!(
        last["health"][0]["link"]["records_quarantined"], 1,
        "{}",
        last["health"][0]
    );
    assert_same_as_the_file(&last, &hidden);
    let log = live.log();
    assert_eq!(log.matches("set aside").count(), 1, "{log}");
    // A state left in 2100 by an older huddle is ignored at start.
    let state = live.state.join("live").join("seedlink-XX.HS1.00.json");
    let text = std::fs::read_to_string(&state).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["ends_ns"]["HN1"] = serde_json::json!(in_2100);
    std::fs::write(&state, v.to_string()).unwrap();
    live.start();
    live.wait_connected(2);
    let t = Instant::now();
    while !live.log().contains("points more than an hour past") {
        assert!(t.elapsed() < Duration::from_secs(10), "{}", live.log());
        std::thread::sleep(Duration::from_millis(50));
    }
    live.signal(nix::sys::signal::Signal::SIGTERM);
}

/// A SeedLink server of its own (no ringserver): each connection names a
/// station and its channels (`SELECT LLCCC.D`), and gets their records of
/// `hidden` in packets, with `extra` after the first `at` records of
/// `station`'s HN1.
fn fake_seedlink(hidden: &Hidden, station: &str, at: usize, extra: Vec<u8>) -> String {
    use std::io::{BufRead, BufReader, Write};
    let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let addr = listener.local_addr().unwrap().to_string();
    let records: Vec<(String, String, Vec<u8>)> = hidden
        .records
        .iter()
        .map(|(id, _, _, bytes)| {
            let channel = format!("{}{}.D", id.location, id.channel);
            (id.station.clone(), channel, bytes.clone())
        })
        .collect();
    let station = station.to_owned();
    std::thread::spawn(move || {
        for s in listener.incoming().flatten() {
            let (records, station, extra) = (records.clone(), station.clone(), extra.clone());
            std::thread::spawn(move || {
                let mut lines = BufReader::new(s.try_clone().unwrap()).lines();
                let mut s = s;
                let (mut asked, mut selected) = (String::new(), Vec::new());
                while let Some(Ok(line)) = lines.next() {
                    let words: Vec<&str> = line.split_whitespace().collect();
                    match words.first().copied() {
                        Some("HELLO") => {
                            let _ = s.write_all(b"SeedLink v3.1 (fake)\r\nhuddle tests\r\n");
                        }
                        Some("STATION") => {
                            asked = words.get(1).unwrap_or(&"").to_string();
                            let _ = s.write_all(b"OK\r\n");
                        }
                        Some("SELECT") => {
                            selected.push(words.get(1).unwrap_or(&"").to_string());
                            let _ = s.write_all(b"OK\r\n");
                        }
                        Some("END") => break,
                        _ => {
                            let _ = s.write_all(b"OK\r\n");
                        }
                    }
                }
                let mine = (records.iter())
                    .filter(|(sta, cha, _)| *sta == asked && selected.contains(cha));
                let with_extra = asked == station && selected.iter().any(|c| c.contains("HN1"));
                let mut seq = 0u32;
                let mut send = |bytes: &[u8]| {
                    seq += 1;
                    let mut packet = format!("SL{seq:06X}").into_bytes();
                    packet.extend_from_slice(bytes);
                    packet.resize(520, 0);
                    s.write_all(&packet).is_ok()
                };
                for (k, (_, _, bytes)) in mine.enumerate() {
                    if k == at && with_extra && !send(&extra) {
                        return;
                    }
                    if !send(bytes) {
                        return;
                    }
                }
                std::thread::sleep(Duration::from_secs(60));
            });
        }
    });
    addr
}

/// Issue #22, finding 3, through the binary: in the middle of a station's
/// stream, one SeedLink packet carries a miniSEED 3 record with a good CRC
/// that claims 2^32 - 1 samples (16 GiB to reserve). It is refused and
/// counted, logged once, and the run is the file's to the last digit.
#[test]
fn a_seedlink_record_claiming_four_billion_samples_costs_only_itself() {
    let v3 = std::fs::read(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data/mseed/codec/v3-steim2-512.mseed"),
    )
    .unwrap();
    let scanned = huddle::format::mseed::scan(&v3).next().unwrap();
    let mut record = v3[..scanned.result.unwrap().length].to_vec();
    record[24..28].copy_from_slice(&u32::MAX.to_le_bytes());
    record[28..32].fill(0);
    let crc = huddle::format::mseed::crc32c(&record);
    record[28..32].copy_from_slice(&crc.to_le_bytes());
    let tmp = tempfile::tempdir().unwrap();
    let hidden = hidden_huddle(tmp.path());
    let server = fake_seedlink(&hidden, "HS1", 20, record);
    let mut live = LiveRun::new(&hidden, &server);
    live.start();
    live.wait_for(&hidden.ends, "everything");
    live.signal(nix::sys::signal::Signal::SIGTERM);
    let last = live.final_record();
    assert_eq!(
        last["health"][0]["stream"]["crc_failures"], 1,
        "{}",
        last["health"][0]
    );
    assert_same_as_the_file(&last, &hidden);
    assert_eq!(
        live.log().matches("cannot be decoded").count(),
        1,
        "{}",
        live.log()
    );
}

/// The hidden huddle's records as one file per channel gives them: each
/// channel's whole stretch, one channel after another.
fn one_channel_after_another(hidden: &Hidden) -> Vec<(SeedId, i64, i64, Vec<u8>)> {
    let mut in_turn = hidden.records.clone();
    in_turn.sort_by_key(|r| (r.0.to_string(), r.1));
    in_turn
}

/// `huddle run` on `server` with the default `daemon.max_stall_s` (the
/// patience a silent channel gets), till it has every record; then stopped.
fn follow_to_the_end(hidden: &Hidden, server: &Ringserver, before: impl FnOnce()) -> LiveRun {
    let mut live = LiveRun::new(hidden, &server.addr());
    let path = hidden.dir.join("live.toml");
    let mut c = huddle::config::Config::from_file(&path).unwrap();
    c.daemon.max_stall_s = huddle::config::DaemonConfig::default().max_stall_s;
    std::fs::write(&path, c.to_toml()).unwrap();
    live.start();
    before();
    live.wait_for(&hidden.ends, "everything");
    live.signal(nix::sys::signal::Signal::SIGTERM);
    live
}

/// Issue #23, item 6: a station whose channels come one after another (a
/// logger back-filling one channel at a time), followed live: every
/// segment the file gives, nothing dropped, nothing doubled. (One station
/// link lost 51 of the 57 segments so.)
#[test]
#[ignore = "needs ringserver: HUDDLE_RINGSERVER"]
fn ringserver_a_station_whose_channels_come_one_after_another_costs_no_segment() {
    let tmp = tempfile::tempdir().unwrap();
    let hidden = hidden_huddle(tmp.path());
    let server = Ringserver::start(&tmp.path().join("rs"));
    let live = follow_to_the_end(&hidden, &server, || {
        // Every station's links, not the first station's alone: the feed
        // starts with the first station's channels, and a station still
        // connecting would start after its first records (a live link
        // takes what comes after it: 3 runs of 13 lost a first record).
        let stations = hidden.records.iter().map(|r| r.0.station.clone());
        let stations = stations.collect::<std::collections::BTreeSet<_>>().len();
        let t = Instant::now();
        while std::fs::read_to_string(hidden.dir.join("daemon-0.log"))
            .unwrap_or_default()
            .matches("SeedLink connected")
            .count()
            < stations
        {
            assert!(t.elapsed() < Duration::from_secs(20));
            std::thread::sleep(Duration::from_millis(50));
        }
        feed(&server.addr(), &one_channel_after_another(&hidden));
    });
    assert_same_as_the_file(&live.final_record(), &hidden);
}

/// Issue #23, item 6: a ring filled from one file per channel before
/// huddle starts (`start = "ring"`): the same.
#[test]
#[ignore = "needs ringserver: HUDDLE_RINGSERVER"]
fn ringserver_a_ring_filled_from_one_file_per_channel_costs_no_segment() {
    let tmp = tempfile::tempdir().unwrap();
    let hidden = hidden_huddle(tmp.path());
    let server = Ringserver::start(&tmp.path().join("rs"));
    // Its first packet, which SeedLink 3 cannot read back from
    // ringserver, is another station's.
    let other = SeedId::parse("XX.OTHER.00.HNZ").unwrap();
    let spec = ChannelSpec {
        id: other.clone(),
        sample_rate_hz: 100.0,
        record_len: 512,
    };
    let (first, _) = pack_record(&spec, 1, 0, SampleSlice::Int(&[1, 2, 3]), None).unwrap();
    feed(&server.addr(), &[(other, 0, 20_000_000, first)]);
    feed(&server.addr(), &one_channel_after_another(&hidden));
    let live = follow_to_the_end(&hidden, &server, || ());
    assert_same_as_the_file(&live.final_record(), &hidden);
}

/// Issue #23, item 6: a channel that falls silent (HS1's HN2 after the
/// first tenth) while the others go on. Its link sends nothing for
/// longer than `max_stall_s`, so the others are read without it; what
/// waits too long for it is given up, counted as `unmerged_samples`, logged
/// once and shown in `tail`. The other sensors lose nothing.
#[test]
#[ignore = "needs ringserver: HUDDLE_RINGSERVER"]
fn ringserver_a_silent_channel_costs_the_others_only_their_oldest_samples_counted() {
    use crate::common::{huddle, stdout};
    let tmp = tempfile::tempdir().unwrap();
    let hidden = hidden_huddle(tmp.path());
    let server = Ringserver::start(&tmp.path().join("rs"));
    let mut live = LiveRun::new(&hidden, &server.addr());
    let path = hidden.dir.join("live.toml");
    let mut c = huddle::config::Config::from_file(&path).unwrap();
    c.daemon.max_stall_s = 2.0;
    std::fs::write(&path, c.to_toml()).unwrap();
    live.start();
    live.wait_connected(1);
    let first = hidden.records.iter().map(|r| r.1).min().unwrap();
    let last = hidden.records.iter().map(|r| r.1).max().unwrap();
    let silent_from = first + (last - first) / 10;
    let silent =
        |r: &(SeedId, i64, i64, Vec<u8>)| r.0.to_string() == "XX.HS1.00.HN2" && r.1 >= silent_from;
    let sent: Vec<_> = hidden
        .records
        .iter()
        .filter(|r| !silent(r))
        .cloned()
        .collect();
    feed(&server.addr(), &sent);
    live.wait_for(&ends_of(&sent, 200.0), "all that was sent");
    live.signal(nix::sys::signal::Signal::SIGTERM);
    let last = live.final_record();
    let health = last["health"].as_array().unwrap();
    let (link, stream) = (&health[0]["link"], &health[0]["stream"]);
    let unmerged = link["unmerged_samples"].as_u64().unwrap();
    assert!(unmerged > 0, "{}", health[0]);
    assert_eq!(stream["gap_samples"], unmerged, "{}", health[0]);
    for h in &health[1..] {
        assert_eq!(h["link"]["unmerged_samples"], 0, "{h}");
        assert_eq!(h["stream"]["gap_samples"], 0, "{h}");
    }
    let log = live.log();
    assert_eq!(
        log.matches("sent nothing for more than max_stall_s")
            .count(),
        1,
        "{log}"
    );
    let out = hidden.dir.join("live-out");
    let tail = stdout(&huddle(&["tail", "--once", out.to_str().unwrap()]));
    assert!(
        tail.contains(&format!(
            "{unmerged} samples given up waiting for a silent channel"
        )),
        "{tail}"
    );
}
