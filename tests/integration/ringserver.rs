//! Against a real SeedLink server, EarthScope's ringserver 4.5.3 (built by
//! `.ci/build-ringserver`, its path in `HUDDLE_RINGSERVER`). Ignored by a
//! plain `cargo test`; `.ci/run` runs them with
//! `cargo test --test integration -- --ignored ringserver`.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use huddle::mseed::pack::{ChannelSpec, SampleSlice, pack_record};
use huddle::mseed::{Samples, SeedId};
use huddle::source::seedlink::{Client, Selection, Start, sequence_distance};

/// A ringserver on 127.0.0.1 with a fresh ring, fed by scanning `scan`.
struct Ringserver {
    child: Child,
    port: u16,
    scan: PathBuf,
}

impl Drop for Ringserver {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

impl Ringserver {
    fn start(dir: &Path) -> Ringserver {
        let bin = std::env::var("HUDDLE_RINGSERVER")
            .expect("HUDDLE_RINGSERVER: the ringserver binary (.ci/build-ringserver prints it)");
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .unwrap()
            .local_addr()
            .unwrap()
            .port();
        let (ring, scan) = (dir.join("ring"), dir.join("scan"));
        std::fs::create_dir_all(&ring).unwrap();
        std::fs::create_dir_all(&scan).unwrap();
        let child = Command::new(bin)
            .args(["-Rd", ring.to_str().unwrap(), "-Rs", "50000000", "-L"])
            .arg(port.to_string())
            .args(["-STDERR", "-MSSCAN"])
            .arg(format!(
                "{} StateFile={}",
                scan.display(),
                dir.join("scan.state").display()
            ))
            .stdout(Stdio::null())
            .stderr(std::fs::File::create(dir.join("ringserver.log")).unwrap())
            .spawn()
            .unwrap();
        let server = Ringserver { child, port, scan };
        let t = Instant::now();
        while std::net::TcpStream::connect(server.addr()).is_err() {
            assert!(
                t.elapsed() < Duration::from_secs(10),
                "ringserver did not listen"
            );
            std::thread::sleep(Duration::from_millis(50));
        }
        server
    }

    fn addr(&self) -> String {
        format!("127.0.0.1:{}", self.port)
    }
}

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
        let parsed = huddle::mseed::parse::parse_record(record).unwrap();
        assert_eq!(parsed.samples, Samples::Int(w.2.clone()));
    }
    for pair in got.windows(2) {
        assert_eq!(sequence_distance(pair[0].0, pair[1].0), 1);
    }
    drop(client);

    // A new link resumes after the 30th packet kept: nothing again, nothing lost.
    let kept = got[29].0;
    let mut client = Client::connect(&server.addr(), Duration::from_millis(500)).unwrap();
    client.subscribe(&selection, Start::After(kept)).unwrap();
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
