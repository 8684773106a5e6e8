//! Fuzz targets for what comes from peers and disks rather than boards:
//! a DataLink server's replies, a SeedLink server's lines and packets,
//! miniSEED 3 headers (with their CRCs made good, so the checks behind the
//! CRC are reached), the DataLink spool's files, and RESP inventories. The
//! clients are the real ones, over a loopback socket to a server that says the fuzzed
//! bytes and hangs up.

use std::io::{Read, Write};
use std::net::{Shutdown, TcpListener};
use std::path::Path;
use std::time::Duration;

use huddle::format::mseed::{SeedId, crc32c};
use huddle::sink::datalink::DataLink;
use huddle::sink::sds::PackedRecord;
use huddle::sink::spool::Spool;
use huddle::source::seedlink::{Client, Selection, Start};

/// A server on loopback that answers one connection with `bytes`, then
/// ends its side and waits (2 s at most) for the client to hang up.
fn serve_once(bytes: Vec<u8>) -> String {
    let listener = TcpListener::bind("127.0.0.1:0").expect("a loopback port");
    let addr = listener.local_addr().expect("bound").to_string();
    std::thread::spawn(move || {
        if let Ok((mut s, _)) = listener.accept() {
            let _ = s.write_all(&bytes);
            let _ = s.shutdown(Shutdown::Write);
            let _ = s.set_read_timeout(Some(Duration::from_secs(2)));
            let mut sink = [0u8; 4096];
            while matches!(s.read(&mut sink), Ok(n) if n > 0) {}
        }
    });
    addr
}

fn dl_packet(header: &str, data: &[u8]) -> Vec<u8> {
    let mut p = b"DL".to_vec();
    p.push(header.len() as u8);
    p.extend_from_slice(header.as_bytes());
    p.extend_from_slice(data);
    p
}

fn v2_records(root: &Path) -> Vec<Vec<u8>> {
    let bytes = std::fs::read(root.join("tests/data/mseed/codec/v2-steim2-512.mseed"))
        .or_else(|_| std::fs::read(root.join("tests/data/mseed/huddle/XX.HUD.00.mseed")))
        .unwrap_or_default();
    bytes.chunks(512).map(|c| c.to_vec()).take(4).collect()
}

/// Seeds: what a good server says.
pub fn corpus(target: &str, root: &Path) -> Vec<Vec<u8>> {
    match target {
        "datalink" => {
            let mut s = dl_packet(
                "ID DataLink 2018.078 :: DLPROTO:1.0 PACKETSIZE:512 WRITE",
                b"",
            );
            for i in 1..4 {
                s.extend(dl_packet(&format!("OK {i} 0"), b""));
            }
            s.extend(dl_packet("ERROR 0 6", b"denied"));
            vec![s]
        }
        "seedlink" => {
            let mut s =
                b"SeedLink v3.1 (2020.075 RingServer) :: SLPROTO:3.1 CAP EXTREPLY\r\nfuzz\r\n"
                    .to_vec();
            s.extend_from_slice(b"OK\r\nOK\r\nOK\r\n");
            for (i, r) in v2_records(root).iter().enumerate() {
                s.extend_from_slice(format!("SL{:06X}", i + 1).as_bytes());
                s.extend_from_slice(r);
            }
            s.extend_from_slice(b"END");
            vec![s]
        }
        "mseed3" => std::fs::read_dir(root.join("tests/data/mseed/codec"))
            .into_iter()
            .flatten()
            .filter_map(|e| e.ok())
            .map(|e| std::fs::read(e.path()).unwrap_or_default())
            .filter(|b| b.starts_with(b"MS\x03"))
            .collect(),
        "spool" => {
            let dir = tempfile::tempdir().expect("a temporary directory");
            let spool = Spool::open(dir.path(), 1 << 20).expect("a spool");
            for i in 0..6 {
                spool.append(&record(i)).expect("appended");
            }
            drop(spool);
            vec![std::fs::read(dir.path().join("000000000000.spool")).unwrap_or_default()]
        }
        "resp" => std::fs::read_dir(root.join("tests/data/responses/resp"))
            .into_iter()
            .flatten()
            .filter_map(|e| e.ok())
            .map(|e| std::fs::read(e.path()).unwrap_or_default())
            .filter(|b| b.len() < 20_000)
            .collect(),
        _ => Vec::new(),
    }
}

fn record(i: i64) -> PackedRecord {
    PackedRecord {
        id: SeedId::parse("XX.FZ.00.HHZ").expect("an id"),
        start_ns: i * 1_000_000_000,
        last_ns: i * 1_000_000_000 + 9,
        bytes: vec![i as u8; 64 + i as usize],
    }
}

/// Runs one input through `target`. Panics on a broken invariant.
pub fn run(target: &str, data: &[u8]) {
    match target {
        "datalink" => {
            let addr = serve_once(data.to_vec());
            if let Ok(mut link) = DataLink::connect(&addr, Duration::from_secs(2)) {
                assert!(
                    (128..=65536).contains(&link.packet_size),
                    "{}",
                    link.packet_size
                );
                let id = SeedId::parse("XX.FZ.00.HHZ").expect("an id");
                for _ in 0..8 {
                    if let Err(huddle::sink::datalink::WriteError::Link(_)) =
                        link.write(&id, 0, 1, &[0u8; 512])
                    {
                        break;
                    }
                }
            }
        }
        "seedlink" => {
            let addr = serve_once(data.to_vec());
            let selection = Selection {
                network: "XX".into(),
                station: "FZ".into(),
                selectors: vec!["HHZ".into()],
            };
            if let Ok(mut c) = Client::connect(&addr, Duration::from_secs(2))
                && c.subscribe(&selection, Start::Next).is_ok()
            {
                for _ in 0..64 {
                    match c.next_packet() {
                        Ok(p) => {
                            assert!(p.sequence < 1 << 24);
                            let _ = huddle::format::mseed::parse_record(&p.record);
                        }
                        Err(_) => break,
                    }
                }
            }
        }
        "mseed3" => {
            // The CRC made good, so what is behind it is reached.
            let mut r = data.to_vec();
            if r.len() >= 40 {
                r[28..32].fill(0);
                let crc = crc32c(&r);
                r[28..32].copy_from_slice(&crc.to_le_bytes());
            }
            if let Ok(rec) = huddle::format::mseed::parse_record(&r) {
                assert!(rec.header.length <= r.len());
            }
            for s in huddle::format::mseed::scan(&r) {
                std::hint::black_box(&s);
            }
            let dir = tempfile::tempdir().expect("a temporary directory");
            let path = dir.path().join("f.mseed");
            std::fs::write(&path, &r).expect("written");
            let file = std::fs::File::open(&path).expect("opened");
            let seen = |s: huddle::format::mseed::Scanned| (s.offset, s.result.ok());
            let whole: Vec<_> = huddle::format::mseed::scan(&r).map(seen).collect();
            let mut pieces = Vec::new();
            huddle::format::mseed::file::scan_file(&file, 512, |s| pieces.push(seen(s)))
                .expect("read");
            assert_eq!(whole, pieces, "the walk in pieces is the walk of the whole");
        }
        "spool" => {
            let dir = tempfile::tempdir().expect("a temporary directory");
            std::fs::write(dir.path().join("000000000000.spool"), data).expect("written");
            let spool = Spool::open(dir.path(), 1 << 20).expect("a damaged spool still opens");
            let before = spool.stats();
            let mut out = 0u64;
            while let Ok(Some((place, r))) = spool.peek(Duration::ZERO) {
                assert!(r.bytes.len() <= data.len());
                spool.ack(place);
                out += 1;
                assert!(out <= data.len() as u64, "more records than bytes");
            }
            let after = spool.stats();
            assert_eq!(after.records, 0, "{after:?}");
            assert_eq!(
                out, before.records,
                "every record counted at open comes out"
            );
            spool
                .append(&record(99))
                .expect("appended after the damage");
            let (_, r) = spool
                .peek(Duration::ZERO)
                .expect("read")
                .expect("the new record");
            assert_eq!(r, record(99));
        }
        "resp" => {
            let text = String::from_utf8_lossy(data);
            if let Ok(epochs) = huddle::format::resp::parse(&text, Path::new("fuzz.resp")) {
                for e in epochs.iter().filter_map(|e| e.response.as_ref()) {
                    for f in [0.01, 1.0, 20.0] {
                        std::hint::black_box(huddle::format::response::evaluate(
                            e,
                            huddle::config::Quantity::Acceleration,
                            f,
                        ));
                    }
                }
            }
        }
        _ => unreachable!(),
    }
}
