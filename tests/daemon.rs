//! `huddle run` through the real binary and the real serial path (the
//! boards, ptys, are in `common/daemon.rs`).

#[path = "integration/common/mod.rs"]
mod common;

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::daemon::*;
use common::*;
use nix::sys::signal::{Signal, kill};
use nix::unistd::Pid;
use serde_json::Value;

#[test]
fn estimates_while_data_flow_and_the_recording_replays_to_the_same_spectra() {
    let tmp = tempfile::tempdir().unwrap();
    let sensors = three_binary_sensors();
    let t = Test::new(tmp.path(), &sensors, 10.0);
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let daemon = t.start();
    feed(&t, &mut boards, 0..PIECES - 5, 20);
    // Estimates appear while data still flow.
    wait_until("an estimate", Duration::from_secs(10), || {
        !t.records().is_empty()
    });
    feed(&t, &mut boards, PIECES - 5..PIECES, 20);
    // Every byte read (and recorded) before the signal.
    t.wait_until_all_read();
    std::thread::sleep(Duration::from_millis(300));
    t.stop(daemon);

    let records = t.records();
    let last = records.last().unwrap();
    assert_eq!(last["final"], true, "the last line is the final record");
    assert_eq!(last["health"][0]["link"]["state"], "up");
    let rec = t.recording();
    for (i, name) in t.names.iter().enumerate() {
        let bytes = std::fs::read(rec.join(format!("{name}.bin"))).unwrap();
        assert_eq!(
            bytes, t.captures[i],
            "{name}: the recording holds every byte sent"
        );
    }
    let (replayed, replay_records) = replay(&rec, &tmp.path().join("replayed"));
    let daemon_spectra = read_csv(&tmp.path().join("out/spectra.csv"));
    assert_eq!(
        replayed, daemon_spectra,
        "replaying the recording gives the daemon's spectra"
    );
    assert_eq!(replay_records.last().unwrap()["segments"], last["segments"]);
    let _ = t.fixture;
    drop(boards);
}

/// Issue #25: a daemon whose rolling window keeps its segments' samples
/// on disk (`spectra.window_store = "disk"`) writes every rolling record a
/// window of copies in memory gives for the same data: each of its
/// records equals, number for number, the record of the same window in a
/// replay of its recording with the window in memory, and segments did
/// leave the window. Nothing is left in the output directory.
#[test]
fn a_daemon_with_its_window_on_disk_writes_the_records_of_one_in_memory() {
    let tmp = tempfile::tempdir().unwrap();
    let head = SCENARIO.replace(
        "average_segments = 20",
        "average_segments = 20\nwindow_store = \"disk\"",
    );
    let t = Test::with_scenario(tmp.path(), &head, &three_binary_sensors(), 10.0);
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let daemon = t.start();
    feed(&t, &mut boards, 0..PIECES, 20);
    t.wait_until_all_read();
    std::thread::sleep(Duration::from_millis(300));
    t.stop(daemon);
    let records = t.records();
    // The recording, replayed with the window in memory.
    let rec = t.recording();
    let config = std::fs::read_to_string(rec.join("huddle.toml")).unwrap();
    assert!(config.contains("window_store = \"disk\""), "{config}");
    let memory = tmp.path().join("memory.toml");
    std::fs::write(
        &memory,
        config.replace("window_store = \"disk\"", "window_store = \"memory\""),
    )
    .unwrap();
    let out = tmp.path().join("replayed");
    replay_with_config(&rec, &memory, &out);
    let replayed: Vec<Value> = std::fs::read_to_string(out.join("estimates.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let window = |r: &Value| {
        (
            r["window_start_s"].to_string(),
            r["window_end_s"].to_string(),
        )
    };
    let mut full = 0;
    for r in records.iter().filter(|r| r["final"] == false) {
        let Some(m) = replayed.iter().find(|m| window(m) == window(r)) else {
            continue;
        };
        for key in ["segments", "channels", "relative_response"] {
            assert_eq!(r[key], m[key], "{key} at {:?}", window(r));
        }
        full += usize::from(r["segments"] == 20);
    }
    // A minute of data in segments of 2.56 s: 46 segments, 26 of which
    // left the 20-segment window.
    assert!(full >= 5, "{full} records of a full window compared");
    let left: Vec<_> = std::fs::read_dir(tmp.path().join("out"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(left.is_empty(), "{left:?}");
    assert!(!t.log().contains("window starts again"), "{}", t.log());
    drop(boards);
}

/// Issue #24, item 1: a board that is missing from the start (a wrong
/// port name) shows as down, with why and when it is tried again, in
/// latest.json and `huddle tail --once` within 2 s of start, before any
/// estimate; the boards that are there show as up.
#[test]
fn a_missing_board_shows_as_down_with_its_reason_from_the_first_seconds() {
    let tmp = tempfile::tempdir().unwrap();
    let t = Test::new(tmp.path(), &three_binary_sensors(), 2.0);
    let _boards: Vec<Board> = (0..2).map(|i| Board::plug(&t.link(i))).collect();
    let started = Instant::now();
    let daemon = t.start();
    wait_until("s3 down in latest.json", Duration::from_secs(2), || {
        t.latest().is_some_and(|l| {
            l["health"][2]["link"]["state"] == "down"
                && l["health"][0]["link"]["state"] == "up"
                && l["health"][1]["link"]["state"] == "up"
        })
    });
    let shown = started.elapsed();
    let l = t.latest().unwrap();
    assert!(l["waiting"].is_object(), "before any estimate: {l}");
    let link = &l["health"][2]["link"];
    let why = link["last_error"].as_str().unwrap();
    assert!(why.contains("no such device"), "{why}");
    assert!(link["next_retry"].as_str().is_some(), "{link}");
    let o = Command::new(env!("CARGO_BIN_EXE_huddle"))
        .args(["tail", "--once", t.dir.join("out").to_str().unwrap()])
        .env("COLUMNS", "80")
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(text.contains("waiting for the first estimate"), "{text}");
    assert!(
        text.contains("s3") && text.contains("down") && text.contains("no such device"),
        "{text}"
    );
    assert!(text.lines().all(|l| l.chars().count() <= 80), "{text}");
    println!("shown down after {shown:?}:\n{text}");
    t.stop(daemon);
}

#[test]
fn a_board_unplugged_and_plugged_back() {
    let tmp = tempfile::tempdir().unwrap();
    let sensors = three_binary_sensors();
    let t = Test::new(tmp.path(), &sensors, 2.0);
    let mut boards: Vec<Option<Board>> = (0..3).map(|i| Some(Board::plug(&t.link(i)))).collect();
    let daemon = t.start();
    let (out_at, back_at) = (20, 35);
    for k in 0..PIECES {
        if k == out_at {
            wait_until("a first record", Duration::from_secs(10), || {
                t.latest().is_some_and(|l| l["waiting"].is_null())
            });
            unplug(boards[1].take().unwrap(), &t.link(1));
            // latest.json says so within a second, not at the next update.
            let shown = std::panic::catch_unwind(|| {
                wait_until(
                    "s2 down in latest.json",
                    Duration::from_millis(1000),
                    || {
                        t.latest()
                            .is_some_and(|l| l["health"][1]["link"]["state"] == "down")
                    },
                )
            });
            assert!(
                shown.is_ok(),
                "{:?}",
                t.latest().map(|l| l["health"].clone())
            );
            let l = t.latest().unwrap();
            assert_eq!(l["health"][0]["link"]["state"], "up");
            assert_eq!(l["health"][2]["link"]["state"], "up");
            // Long enough for reopening to fail at least once (first try
            // after 0.5 s), and for the silence to be a stall
            // (max_stall_s = 2 s of wall time).
            std::thread::sleep(Duration::from_millis(2500));
        }
        if k == back_at {
            boards[1] = Some(Board::plug(&t.link(1)));
            let reopened = std::panic::catch_unwind(|| {
                wait_until("the board reopened", Duration::from_secs(10), || {
                    log_lines(&t.log(), &["board connected", "sensor=s2"]) >= 2
                })
            });
            assert!(reopened.is_ok(), "{}", t.log());
        }
        for (i, b) in boards.iter_mut().enumerate() {
            if let Some(b) = b {
                b.send(t.piece(i, k, PIECES));
            }
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(800));
    let before_stop = t.records().len();
    t.stop(daemon);
    let records = t.records();
    let last = records.last().unwrap();
    let s2 = &last["health"][1];
    assert_eq!(s2["link"]["reconnects"], 1, "{s2}");
    assert!(s2["link"]["open_failures"].as_u64().unwrap() >= 1, "{s2}");
    assert!(
        s2["stream"]["frames_lost"].as_u64().unwrap() > 0,
        "the gap is counted: {s2}"
    );
    // The gap is s2's alone (issue #38): the other two went on together.
    assert_eq!(last["segments_dropped"], 0, "{last}");
    assert!(s2["segments_missing"].as_u64().unwrap() > 0, "{s2}");
    assert!(!s2["gaps"].as_array().unwrap().is_empty(), "{s2}");
    for i in [0, 2] {
        assert_eq!(
            last["health"][i]["segments_missing"], 0,
            "{}",
            last["health"][i]
        );
    }
    // The stall is the unplugged board's, not the others'.
    assert!(s2["alignment"]["stalls"].as_u64().unwrap() >= 1, "{s2}");
    for i in [0, 2] {
        assert_eq!(
            last["health"][i]["alignment"]["stalls"], 0,
            "{}",
            last["health"][i]
        );
    }
    // Estimates went on after the board came back.
    let after: Vec<&Value> = records
        .iter()
        .filter(|r| {
            r["window_end_s"].as_f64().unwrap() > 60.0 * back_at as f64 / PIECES as f64 + 5.0
        })
        .collect();
    assert!(
        after.len() >= 2,
        "{} records, {before_stop} before stop",
        records.len()
    );
    let log = t.log();
    // Logged once per change of state: lost (down), then up again; the
    // failed reopens in between are no change.
    assert_eq!(log_lines(&log, &["board lost", "sensor=s2"]), 1, "{log}");
    assert_eq!(log_lines(&log, &["cannot open the board"]), 0, "{log}");
    assert_eq!(
        log_lines(&log, &["board connected", "sensor=s2"]),
        2,
        "{log}"
    );
}

#[test]
fn garbage_and_corrupt_frames_on_one_port_leave_the_others_alone() {
    let tmp = tempfile::tempdir().unwrap();
    let faulty = "[sensor.faults]\ncorrupt_frames = [10, 11, 50]\njunk_before_frames = [20, 30]\njunk_len = 300";
    let sensors = vec![
        sensor("s1", "binary", ""),
        sensor("s2", "binary", ""),
        sensor("s3", "binary", faulty),
    ];
    let t = Test::new(tmp.path(), &sensors, 10.0);
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let daemon = t.start();
    feed(&t, &mut boards, 0..41, 15);
    // Garbage pushed into the middle of a frame: a false sync, then junk.
    boards[2].send(&[0xA5, 0x5A, 0x01, 0xFF, 0x00, 0x07]);
    boards[2].send(&vec![0x42; 5000]);
    feed(&t, &mut boards, 41..PIECES, 15);
    std::thread::sleep(Duration::from_millis(800));
    t.stop(daemon);
    let last = t.records().last().unwrap().clone();
    let s3 = &last["health"][2]["stream"];
    // Three corrupted frames, and the one the garbage was pushed into.
    assert_eq!(s3["crc_failures"].as_u64().unwrap(), 3 + 1, "{s3}");
    assert!(s3["header_rejects"].as_u64().unwrap() >= 1, "{s3}");
    assert!(s3["bytes_skipped"].as_u64().unwrap() >= 600 + 5000, "{s3}");
    for i in 0..2 {
        let s = &last["health"][i]["stream"];
        assert_eq!(s["crc_failures"], 0);
        assert_eq!(s["bytes_skipped"], 0);
        assert_eq!(s["frames"].as_u64().unwrap(), 120, "{s}");
    }
    assert_eq!(last["health"][2]["stream"]["frames"], 120 - 4);
    assert!(last["segments"].as_u64().unwrap() > 0);
}

#[test]
fn an_ascii_board_and_a_port_missing_at_start() {
    let tmp = tempfile::tempdir().unwrap();
    let sensors = vec![
        sensor("s1", "binary", ""),
        sensor("s2", "ascii", ""),
        sensor("s3", "binary", ""),
    ];
    let t = Test::new(tmp.path(), &sensors, 30.0);
    // s3 is not there when the daemon starts.
    let mut boards: Vec<Option<Board>> = (0..2).map(|i| Some(Board::plug(&t.link(i)))).collect();
    let daemon = t.start();
    wait_until("the missing port reported", Duration::from_secs(10), || {
        log_lines(&t.log(), &["cannot open the board", "sensor=s3"]) == 1
    });
    boards.push(Some(Board::plug(&t.link(2))));
    wait_until("the late board opened", Duration::from_secs(10), || {
        log_lines(&t.log(), &["board connected", "sensor=s3"]) == 1
    });
    for k in 0..PIECES {
        for (i, b) in boards.iter_mut().enumerate() {
            b.as_mut().unwrap().send(t.piece(i, k, PIECES));
        }
        std::thread::sleep(Duration::from_millis(15));
    }
    std::thread::sleep(Duration::from_millis(800));
    t.stop(daemon);
    let records = t.records();
    let last = records.last().unwrap();
    assert_eq!(last["final"], true);
    assert!(records.len() >= 5, "{} records", records.len());
    let s2 = &last["health"][1]["stream"];
    assert_eq!(s2["frames"], 6000, "every ASCII line decoded: {s2}");
    assert_eq!(s2["crc_failures"], 0);
    let band = &last["channels"][3]["bands"][0];
    assert_eq!(last["channels"][3]["id"], "s2.x");
    assert!(band["multi_axis"]["noise_db"].is_number(), "{band}");
    let rec = t.recording();
    assert_eq!(std::fs::read(rec.join("s2.txt")).unwrap(), t.captures[1]);
}

#[test]
fn config_errors_exit_78_and_write_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let cfg = tmp.path().join("bad.toml");
    std::fs::write(&cfg, "sample_rate_hz = 100.0\nbogus = 1\n").unwrap();
    let o = huddle(&["run", "--config", cfg.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(78));
    assert!(
        stderr(&o).contains("bad.toml:2") && stderr(&o).contains("bogus"),
        "{}",
        stderr(&o)
    );
    // A sensor without a port.
    let sensors = three_binary_sensors();
    let t = Test::new(tmp.path(), &sensors, 10.0);
    let fixture_cfg = t.fixture.join("huddle.toml");
    let o = huddle(&["run", "--config", fixture_cfg.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(78));
    assert!(stderr(&o).contains("sensor[0].port"), "{}", stderr(&o));
    assert!(!tmp.path().join("out").exists());
}

#[test]
fn sighup_reopens_the_output_files_and_recordings_are_flushed_while_running() {
    let tmp = tempfile::tempdir().unwrap();
    let sensors = three_binary_sensors();
    let t = Test::new(tmp.path(), &sensors, 10.0);
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let daemon = t.start();
    let half = PIECES / 2;
    feed(&t, &mut boards, 0..half, 10);
    wait_until("estimates", Duration::from_secs(10), || {
        t.records().len() >= 2
    });
    // Within a second or so, what was read is on disk (flushed while running).
    let sent: usize = (0..half).map(|k| t.piece(0, k, PIECES).len()).sum();
    let rec = t.dir.join("rec");
    wait_until("the recording flushed", Duration::from_secs(3), || {
        std::fs::read_dir(&rec).unwrap().any(|d| {
            std::fs::metadata(d.unwrap().path().join("s1.bin"))
                .is_ok_and(|m| m.len() as usize == sent)
        })
    });
    // logrotate: move the file away, then SIGHUP.
    let out = t.dir.join("out");
    std::fs::rename(out.join("estimates.jsonl"), out.join("estimates.jsonl.1")).unwrap();
    kill(Pid::from_raw(daemon.0.id() as i32), Signal::SIGHUP).unwrap();
    wait_until("the reopen", Duration::from_secs(5), || {
        t.log().contains("output files reopened")
    });
    feed(&t, &mut boards, half..PIECES, 10);
    std::thread::sleep(Duration::from_millis(500));
    t.stop(daemon);
    let fresh = t.records();
    assert!(fresh.len() >= 2, "new records go to the new file");
    assert_eq!(fresh.last().unwrap()["final"], true);
    let old = std::fs::read_to_string(out.join("estimates.jsonl.1")).unwrap();
    assert!(old.lines().count() >= 2);
}

/// Plugs the three boards, starts the daemon, sends every capture, waits
/// until the daemon has read it all and stops it; returns the boards
/// (still plugged).
fn run_to_the_end(t: &Test) -> Vec<Board> {
    let mut boards: Vec<Board> = (0..t.captures.len())
        .map(|i| Board::plug(&t.link(i)))
        .collect();
    let daemon = t.start();
    feed(t, &mut boards, 0..PIECES, 10);
    let total: Vec<u64> = t.captures.iter().map(|c| c.len() as u64).collect();
    // Every board the records show (a board left out shows no more).
    wait_until("all bytes read", Duration::from_secs(10), || {
        t.latest().is_some_and(|l| {
            let shown = l["health"].as_array().map_or(0, Vec::len);
            (0..shown).all(|i| consumed(&l, i) + 5000 >= total[i])
        })
    });
    std::thread::sleep(Duration::from_millis(300));
    t.stop(daemon);
    boards
}

/// `daemon.mseed_dir`: every count the boards sent is archived as miniSEED
/// (SDS layout) at the boards' time stamps, next to the raw recording.
#[test]
fn the_miniseed_archive_holds_every_count_sent() {
    use huddle::source::Source;
    let tmp = tempfile::tempdir().unwrap();
    let t = Test::new(tmp.path(), &three_binary_sensors(), 10.0);
    let config_path = tmp.path().join("huddle.toml");
    let mut cfg = huddle::config::Config::from_file(&config_path).unwrap();
    let sds = tmp.path().join("sds");
    cfg.daemon.mseed_dir = Some(sds.clone());
    std::fs::write(&config_path, cfg.to_toml()).unwrap();
    let boards = run_to_the_end(&t);
    let last = t.records().pop().unwrap();
    let mut catalog = huddle::source::mseed::Catalog::scan(std::slice::from_ref(&sds)).unwrap();
    assert!(catalog.problems.is_empty());
    for (i, s) in cfg.sensor.iter().enumerate() {
        assert_eq!(last["health"][i]["link"]["blocks_not_archived"], 0);
        let (want, t0) = t.sent(i);
        let ids = huddle::sink::sds::sensor_ids(s, cfg.sample_rate_hz);
        let mut archived = catalog.open(&s.name, &ids, cfg.sample_rate_hz);
        let (mut got, mut g0) = (Vec::new(), None);
        while let Some(b) = archived.next_block().unwrap() {
            g0.get_or_insert(b.time_ns().unwrap());
            got.extend_from_slice(b.samples());
        }
        assert_eq!(got.len(), want.len(), "{}", s.name);
        assert_eq!(got, want, "{}: the archive holds every count sent", s.name);
        assert_eq!(g0, t0, "{}: at the board's time", s.name);
    }
    drop(boards);
    // An ASCII board has no time to date records by: refused at the start.
    cfg.sensor[0].format = huddle::format::wire::WireFormat::Ascii;
    let bad = tmp.path().join("ascii.toml");
    std::fs::write(&bad, cfg.to_toml()).unwrap();
    let o = huddle(&["run", "--config", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(78));
    assert!(
        stderr(&o).contains("take records by time, and sensor \"s1\" is ASCII"),
        "{}",
        stderr(&o)
    );
}

/// `[response]` in a live run: boards with SEED ids get their StationXML
/// responses removed (the epoch valid now), records are in m/s^2, and the
/// spectra equal the counts' spectra of the same recording over |H|^2.
#[test]
fn the_daemon_removes_stationxml_responses() {
    let tmp = tempfile::tempdir().unwrap();
    let t = Test::new(tmp.path(), &three_binary_sensors(), 10.0);
    let config_path = tmp.path().join("huddle.toml");
    let mut cfg = huddle::config::Config::from_file(&config_path).unwrap();
    let inventory =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/mseed/huddle/station.xml");
    for (s, (id, band)) in cfg.sensor.iter_mut().zip([
        ("XX.HUD.00", "HN"),
        ("XX.HUD.10", "HN"),
        ("XX.HUD.20", "HH"),
    ]) {
        s.id = Some(id.into());
        s.channels = ["Z", "1", "2"]
            .iter()
            .map(|c| format!("{band}{c}"))
            .collect();
        s.counts_per_unit = vec![1.0; 3];
    }
    cfg.response = Some(huddle::config::ResponseConfig {
        inventory: inventory.clone(),
        quantity: huddle::config::Quantity::Acceleration,
    });
    std::fs::write(&config_path, cfg.to_toml()).unwrap();
    let boards = run_to_the_end(&t);
    let last = t.records().pop().unwrap();
    assert_eq!(last["channels"][0]["unit"], "m/s^2");
    assert_eq!(last["channels"][0]["seed_id"], "XX.HUD.00.HNZ");
    // The same recording in counts: the response is the only difference.
    let rec = t.recording();
    let mut counts = huddle::config::Config::from_file(&rec.join("huddle.toml")).unwrap();
    counts.response = None;
    let counts_cfg = tmp.path().join("counts.toml");
    std::fs::write(&counts_cfg, counts.to_toml()).unwrap();
    let out = tmp.path().join("counts-out");
    replay_with_config(&rec, &counts_cfg, &out);
    let physical = read_csv(&tmp.path().join("out/spectra.csv"));
    let raw = read_csv(&out.join("spectra.csv"));
    let freqs = column(&raw, "freq_hz");
    let epochs = huddle::format::stationxml::read(&inventory).unwrap();
    for id in ["XX.HUD.00.HN1", "XX.HUD.20.HHZ"] {
        let (r, _) = huddle::format::response::select(&epochs, id, None, &inventory).unwrap();
        let (p, c) = (
            column(&physical, &format!("{id}.psd")),
            column(&raw, &format!("{id}.psd")),
        );
        for k in (1..freqs.len()).step_by(7) {
            let h = huddle::format::response::evaluate(
                r,
                huddle::config::Quantity::Acceleration,
                freqs[k],
            );
            let want = c[k] / h.norm_sqr();
            assert!(
                ((p[k] - want) / want).abs() < 1e-9,
                "{id} at {} Hz: {} vs {want}",
                freqs[k],
                p[k]
            );
        }
    }
    drop(boards);
}

/// A full disk under the outputs (estimates.jsonl on /dev/full, which
/// fails every write with ENOSPC): the daemon logs it at once, keeps
/// estimating, and when space returns every record is written, in order,
/// with no torn line; a torn line from before the start is cut.
#[test]
fn a_full_disk_costs_no_estimate_and_leaves_no_torn_line() {
    let tmp = tempfile::tempdir().unwrap();
    let sensors = three_binary_sensors();
    let t = Test::new(tmp.path(), &sensors, 10.0);
    let out = t.dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let history = out.join("noise-history.jsonl");
    std::fs::write(&history, "{\"whole\":1}\n{\"torn\":").unwrap();
    std::os::unix::fs::symlink("/dev/full", out.join("estimates.jsonl")).unwrap();
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let daemon = t.start();
    feed(&t, &mut boards, 0..PIECES / 2, 20);
    wait_until("the failure logged", Duration::from_secs(10), || {
        t.log().contains("No space left on device")
    });
    assert_eq!(
        std::fs::read_to_string(&history).unwrap(),
        "{\"whole\":1}\n"
    );
    // latest.json is another file: it goes on.
    let during = t.latest().expect("latest.json while estimates.jsonl fails");
    // Space returns.
    std::fs::remove_file(out.join("estimates.jsonl")).unwrap();
    feed(&t, &mut boards, PIECES / 2..PIECES, 20);
    wait_until("the catch-up", Duration::from_secs(10), || {
        t.log().contains("writable again")
    });
    std::thread::sleep(Duration::from_millis(300));
    t.stop(daemon);
    let records = t.records();
    let text = std::fs::read_to_string(out.join("estimates.jsonl")).unwrap();
    assert!(text.ends_with('\n'));
    assert_eq!(
        log_lines(&t.log(), &["No space left on device"]),
        1,
        "{}",
        t.log()
    );
    // Every update since the start is there, in order: none lost.
    let ends: Vec<f64> = records
        .iter()
        .map(|r| r["window_end_s"].as_f64().unwrap())
        .collect();
    assert!(ends.windows(2).all(|w| w[0] <= w[1]), "{ends:?}");
    assert!(ends[0] <= during["window_end_s"].as_f64().unwrap());
    assert!(records.len() >= 10, "{} records", records.len());
    assert_eq!(records.last().unwrap()["final"], true);
}

/// Under systemd (JOURNAL_STREAM set), log lines carry a `<priority>`
/// prefix for the journal and no timestamp of their own.
#[test]
fn journal_lines_have_priorities_and_no_second_timestamp() {
    let tmp = tempfile::tempdir().unwrap();
    let t = Test::new(tmp.path(), &three_binary_sensors(), 10.0);
    // No board plugged: each port's failure to open is logged.
    let daemon = t.start_with(&[("JOURNAL_STREAM", "8:12345")]);
    wait_until("the start logged", Duration::from_secs(10), || {
        t.log().contains("huddle run starting") && t.log().contains("board")
    });
    t.stop(daemon);
    let log = t.log();
    for line in log.lines() {
        assert!(line.starts_with('<'), "{line}");
        assert!(!line.contains("2026-") && !line.contains("Z "), "{line}");
    }
    assert!(
        log.lines()
            .any(|l| l.starts_with("<6>huddle") && l.contains("huddle run starting")),
        "{log}"
    );
}

/// Faults in one board's stream under the daemon: a frame stamped a day
/// ahead on s2, NaN samples on s3 (f32), and a fourth board whose channel
/// count does not fit the config. The daemon estimates to the end with
/// the three good sensors, counts each fault on its own board, and logs it.
#[test]
fn one_bad_board_or_frame_costs_only_its_own_segments() {
    let tmp = tempfile::tempdir().unwrap();
    let sensors = vec![
        sensor("s1", "binary", ""),
        sensor("s2", "binary", "[sensor.faults]\nmisstamp_frames = [40]"),
        sensor(
            "s3",
            "binary",
            "sample_format = \"f32\"\n[sensor.faults]\nnonfinite_frames = [60]",
        ),
        sensor("s4", "binary", ""),
    ];
    let t = Test::new(tmp.path(), &sensors, 2.0);
    // The config says s4 has two channels; the board sends three.
    let path = t.dir.join("huddle.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let at = text.find("name = \"s4\"").unwrap();
    let (head, tail) = text.split_at(at);
    let tail = tail
        .replacen(
            "channels = [\"x\", \"y\", \"z\"]",
            "channels = [\"x\", \"y\"]",
            1,
        )
        .replacen(
            "counts_per_unit = [1000000000.0, 1000000000.0, 1000000000.0]",
            "counts_per_unit = 1000000000.0",
            1,
        );
    // By the boards' time stamps, where a mis-stamped frame matters.
    let head = head.replacen("align = \"index\"", "align = \"time\"", 1);
    assert!(head.contains("align = \"time\""));
    std::fs::write(&path, format!("{head}{tail}")).unwrap();
    run_to_the_end(&t);
    let records = t.records();
    let last = records.last().unwrap();
    assert_eq!(last["final"], true);
    assert_eq!(last["excluded"][0]["sensor"], "s4", "{}", last["excluded"]);
    assert_eq!(last["channels"].as_array().unwrap().len(), 9);
    assert_eq!(last["health"][1]["alignment"]["time_jumps"], 1);
    assert_eq!(last["health"][1]["alignment"]["misstamped_samples"], 50);
    assert_eq!(last["health"][2]["alignment"]["nonfinite_samples"], 1);
    // Rolling records to the end of the minute of data.
    let ends: Vec<f64> = records
        .iter()
        .map(|r| r["window_end_s"].as_f64().unwrap())
        .collect();
    assert!(ends.iter().any(|&e| e > 50.0), "{ends:?}");
    for ch in last["channels"].as_array().unwrap() {
        assert!(
            ch["bands"][0]["multi_axis"]["noise_db"].as_f64().is_some(),
            "{}",
            ch["id"]
        );
    }
    let log = t.log();
    assert_eq!(
        log_lines(&log, &["left out of the estimates", "sensor=s4"]),
        1,
        "{log}"
    );
    assert!(log_lines(&log, &["do not fit", "sensor=s2"]) >= 1, "{log}");
}

/// Every packet a SeedLink server holds of `station` until it has been
/// quiet for a second: the records, parsed. (Not the ring's very first
/// packet: ringserver cannot serve that one over SeedLink 3.)
fn read_ring(server: &str, network: &str, station: &str) -> Vec<huddle::format::mseed::DataRecord> {
    use huddle::source::seedlink::{Client, Selection, Start};
    let mut client = Client::connect(server, Duration::from_secs(1)).unwrap();
    let selection = Selection {
        network: network.into(),
        station: station.into(),
        selectors: vec!["00HN?.D".into()],
    };
    client.subscribe(&selection, Start::Time(0)).unwrap();
    let mut out = Vec::new();
    loop {
        match client.next_packet() {
            Ok(p) => out.push(huddle::format::mseed::parse::parse_record(&p.record).unwrap()),
            Err(e)
                if matches!(
                    e.kind(),
                    std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
                ) =>
            {
                return out;
            }
            Err(e) => panic!("{e}"),
        }
    }
}

/// Boards -> huddle run -> DataLink -> ringserver -> SeedLink gives back
/// exactly the samples the boards sent, each once, though the server was
/// away for a while in the middle (a minute by default;
/// `HUDDLE_DATALINK_DOWN_S` shortens it): the records waited in the spool
/// and were sent in order when it came back.
#[test]
#[ignore = "needs ringserver: HUDDLE_RINGSERVER"]
fn ringserver_datalink_carries_every_count_the_boards_sent_through_an_outage() {
    use common::ringserver::Ringserver;
    let down_s: u64 = std::env::var("HUDDLE_DATALINK_DOWN_S")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(60);
    let tmp = tempfile::tempdir().unwrap();
    let mut server = Ringserver::start(&tmp.path().join("rs"));
    let t = datalink_test(tmp.path(), server.addr());
    let config_path = tmp.path().join("huddle.toml");
    let mut cfg = huddle::config::Config::from_file(&config_path).unwrap();
    cfg.daemon.link_timeout_s = 1.0;
    std::fs::write(&config_path, cfg.to_toml()).unwrap();
    // A ring already in use: its first packet, which SeedLink 3 cannot
    // read back from ringserver, is another station's.
    let other = huddle::format::mseed::pack::pack_record(
        &huddle::format::mseed::pack::ChannelSpec {
            id: huddle::format::mseed::SeedId::parse("XX.OTHER.00.HNZ").unwrap(),
            sample_rate_hz: 100.0,
            record_len: 512,
        },
        1,
        0,
        huddle::format::mseed::pack::SampleSlice::Int(&[1, 2, 3]),
        None,
    )
    .unwrap()
    .0;
    huddle::sink::datalink::DataLink::connect(&server.addr(), Duration::from_secs(5))
        .unwrap()
        .write(
            &huddle::format::mseed::SeedId::parse("XX.OTHER.00.HNZ").unwrap(),
            0,
            20_000_000,
            &other,
        )
        .unwrap();
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let daemon = t.start();
    let datalink = |field: &str| -> u64 {
        t.latest()
            .and_then(|l| l["datalink"][field].as_u64())
            .unwrap_or(0)
    };
    feed(&t, &mut boards, 0..PIECES / 2, 10);
    wait_until("records sent", Duration::from_secs(30), || {
        datalink("sent") > 0
    });
    server.stop();
    feed(&t, &mut boards, PIECES / 2..PIECES, 10);
    std::thread::sleep(Duration::from_secs(down_s));
    wait_until("records spooled", Duration::from_secs(30), || {
        datalink("spooled") > 0
    });
    let latest = t.latest().unwrap();
    assert_eq!(latest["datalink"]["state"], "down", "{latest}");
    let spooled = datalink("spooled");
    server.start_again();
    wait_until("the spool drained", Duration::from_secs(60), || {
        t.latest()
            .is_some_and(|l| l["datalink"]["spooled"] == 0 && l["datalink"]["state"] == "up")
    });
    std::thread::sleep(Duration::from_millis(300));
    t.stop(daemon);
    let log = t.log();
    assert!(
        log.contains("DataLink lost") || log.contains("cannot reach the DataLink server"),
        "{log}"
    );
    assert!(log.contains("DataLink connected"), "{log}");
    let last = t.records().pop().unwrap();
    assert_eq!(last["datalink"]["dropped"], 0);
    assert!(last["datalink"]["sent"].as_u64().unwrap() >= spooled);
    for (i, s) in cfg.sensor.iter().enumerate() {
        let (want, t0) = t.sent(i);
        // What the ring holds, put back on the grid.
        let records = read_ring(&server.addr(), "XX", &format!("B{}", i + 1));
        let mut merger = huddle::source::merge::ChannelMerger::new(3, cfg.sample_rate_hz);
        let mut sorted: Vec<_> = records.iter().collect();
        sorted.sort_by_key(|r| r.header.start_ns);
        for r in sorted {
            let lane = s
                .channels
                .iter()
                .position(|c| *c == r.header.id.channel)
                .unwrap();
            merger.push(lane, r.header.start_ns, &r.samples);
        }
        let (mut got, mut g0) = (Vec::new(), None);
        while let Some(b) = merger.next_block() {
            g0.get_or_insert(b.time_ns().unwrap());
            got.extend_from_slice(b.samples());
        }
        assert_eq!(
            merger.counters.overlap_samples, 0,
            "{}: each sample once",
            s.name
        );
        assert_eq!(merger.counters.gap_samples, 0, "{}: none lost", s.name);
        assert_eq!(g0, t0, "{}: at the board's time", s.name);
        assert_eq!(
            got.len(),
            want.len(),
            "{}: {} records\n{}",
            s.name,
            records.len(),
            t.log()
        );
        assert_eq!(got, want, "{}: the ring holds every count sent", s.name);
    }
}

/// Issue #27 with boards: three boards send a whole hour as fast as the
/// ptys take it (in step, a minute at a time), with an update every second
/// of data (3,600 of them in a burst). Records come while the data flow, SIGTERM ends the run within
/// 10 s with exit 0, and the final record has every segment a replay of
/// the recording has.
#[test]
fn an_hour_sent_as_fast_as_the_ports_take_it_at_an_update_a_second() {
    let tmp = tempfile::tempdir().unwrap();
    let head = SCENARIO
        .replace("duration_s = 60.0", "duration_s = 3600.0")
        .replace("update_every_s = 5.0", "update_every_s = 1.0");
    let t = Test::with_scenario(tmp.path(), &head, &three_binary_sensors(), 10.0);
    let boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let daemon = t.start();
    // As fast as the ports take it, but in step, a minute of data at a
    // time, as boards on one clock send: unpaced, one pty could run 900 s
    // of data ahead of another on a loaded host, and the daemon then gives
    // the lagging board up by design (its CATCH_UP_LIMIT_S bounds memory),
    // which is not what this test is about.
    const MINUTES: usize = 60;
    let step = std::sync::Arc::new(std::sync::Barrier::new(3));
    let writers: Vec<_> = boards
        .into_iter()
        .zip(t.captures.clone())
        .map(|(mut b, bytes)| {
            let step = std::sync::Arc::clone(&step);
            std::thread::spawn(move || {
                for k in 0..MINUTES {
                    b.send(&bytes[bytes.len() * k / MINUTES..bytes.len() * (k + 1) / MINUTES]);
                    step.wait();
                }
                b
            })
        })
        .collect();
    wait_until("an estimate", Duration::from_secs(60), || {
        !t.records().is_empty()
    });
    let boards: Vec<Board> = writers.into_iter().map(|w| w.join().unwrap()).collect();
    // The estimates catch up with all that was sent (a debug build
    // estimates slower than the ports deliver).
    wait_until("the estimates caught up", Duration::from_secs(180), || {
        t.latest()
            .is_some_and(|l| l["window_end_s"].as_f64().unwrap_or(0.0) > 3590.0)
    });
    let took = Instant::now();
    kill(Pid::from_raw(daemon.0.id() as i32), Signal::SIGTERM).unwrap();
    let mut daemon = daemon;
    let status = daemon.0.wait().unwrap();
    let took = took.elapsed();
    assert!(status.success(), "exit {status:?}\n{}", t.log());
    assert!(took < Duration::from_secs(10), "SIGTERM took {took:?}");
    let records = t.records();
    let last = records.last().unwrap();
    assert_eq!(last["final"], true, "the last line is the final record");
    assert!(
        records.len() > 3000,
        "{} records for 3,600 s of data at one a second",
        records.len()
    );
    let (_, replay_records) = replay(&t.recording(), &tmp.path().join("replayed"));
    assert_eq!(
        last["segments"],
        replay_records.last().unwrap()["segments"],
        "the final record has every segment of the recording: {}\n{}",
        last["health"],
        t.log()
    );
    drop(boards);
}

/// Issue #27: `WATCHDOG=1` comes from the processing loop itself, so a
/// daemon whose processing is really stuck stops sending it, and systemd
/// restarts it. Stuck for real: estimates.jsonl is a FIFO nobody reads
/// (an output that stops taking writes, as a hung network mount does), so
/// the processing thread blocks in write(2) once the pipe's 64 KiB are
/// full, while the process and its readers live on.
#[test]
fn the_watchdog_stops_when_processing_is_stuck() {
    use std::os::unix::net::UnixDatagram;
    let tmp = tempfile::tempdir().unwrap();
    let head = SCENARIO.replace("update_every_s = 5.0", "update_every_s = 1.0");
    let t = Test::with_scenario(tmp.path(), &head, &three_binary_sensors(), 10.0);
    std::fs::create_dir_all(tmp.path().join("out")).unwrap();
    nix::unistd::mkfifo(
        &tmp.path().join("out/estimates.jsonl"),
        nix::sys::stat::Mode::from_bits_truncate(0o644),
    )
    .unwrap();
    let socket_path = tmp.path().join("notify.sock");
    let socket = UnixDatagram::bind(&socket_path).unwrap();
    socket
        .set_read_timeout(Some(Duration::from_millis(50)))
        .unwrap();
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let _daemon = t.start_with(&[("NOTIFY_SOCKET", socket_path.to_str().unwrap())]);
    // The watchdog's pings, by when they came.
    let mut pings: Vec<Instant> = Vec::new();
    let start = Instant::now();
    let mut buf = [0u8; 4096];
    let mut k = 0;
    while start.elapsed() < Duration::from_secs(20) {
        if k < PIECES {
            for (i, b) in boards.iter_mut().enumerate() {
                b.send(t.piece(i, k, PIECES));
            }
            k += 1;
        }
        while let Ok(n) = socket.recv(&mut buf) {
            let msg = String::from_utf8_lossy(&buf[..n]);
            if msg.lines().any(|l| l == "WATCHDOG=1") {
                pings.push(Instant::now());
            }
        }
        // Stuck: no ping for 3 s while data still came.
        if k == PIECES
            && pings
                .last()
                .is_some_and(|p| p.elapsed() > Duration::from_secs(3))
        {
            break;
        }
    }
    assert!(
        pings.len() >= 3,
        "the watchdog was fed while processing ran: {} pings",
        pings.len()
    );
    let quiet = pings.last().unwrap().elapsed();
    assert!(
        quiet > Duration::from_secs(3),
        "processing is stuck in write(2), yet the watchdog was fed {quiet:?} ago\n{}",
        t.log()
    );
    // Every board is still read: only processing is stuck.
    assert!(!t.log().contains("board lost"), "{}", t.log());
}

/// A fake server on 127.0.0.1 that runs `serve` on every connection (one
/// at a time) until the test ends; the connections it took, counted.
fn fake_server(
    serve: impl Fn(std::net::TcpStream) + Send + 'static,
) -> (String, std::sync::Arc<std::sync::atomic::AtomicUsize>) {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let addr = listener.local_addr().unwrap().to_string();
    let taken = std::sync::Arc::new(AtomicUsize::new(0));
    let count = std::sync::Arc::clone(&taken);
    std::thread::spawn(move || {
        for stream in listener.incoming().flatten() {
            count.fetch_add(1, Ordering::Relaxed);
            let _ = stream.set_read_timeout(Some(Duration::from_secs(5)));
            serve(stream);
        }
    });
    (addr, taken)
}

/// One DataLink packet from `stream`: header and data.
fn datalink_packet(stream: &mut std::net::TcpStream) -> Option<(String, Vec<u8>)> {
    use std::io::Read;
    let mut pre = [0u8; 3];
    stream.read_exact(&mut pre).ok()?;
    let mut header = vec![0u8; pre[2] as usize];
    stream.read_exact(&mut header).ok()?;
    let header = String::from_utf8_lossy(&header).into_owned();
    let size: usize = match header.split_whitespace().collect::<Vec<_>>()[..] {
        ["WRITE", _, _, _, _, size] => size.parse().ok()?,
        _ => 0,
    };
    let mut data = vec![0u8; size];
    stream.read_exact(&mut data).ok()?;
    Some((header, data))
}

fn datalink_reply(stream: &mut std::net::TcpStream, header: &str) {
    let mut packet = b"DL".to_vec();
    packet.push(header.len() as u8);
    packet.extend_from_slice(header.as_bytes());
    let _ = stream.write_all(&packet);
}

/// The daemon's resident memory, from /proc.
fn rss_mb(pid: u32) -> f64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<f64>().ok())
        .map_or(0.0, |kb| kb / 1024.0)
}

/// Issue #22, finding 1: a DataLink server whose OK claims a message of
/// 2^50 bytes. huddle refused to allocate it; it drops the link, counts
/// and logs it, connects again, and the estimates go on.
#[test]
fn a_datalink_reply_that_claims_a_huge_message_costs_only_the_link() {
    let (addr, taken) = fake_server(|mut s| {
        let _ = datalink_packet(&mut s); // ID
        datalink_reply(
            &mut s,
            "ID DataLink 2018.078 :: DLPROTO:1.0 PACKETSIZE:512 WRITE",
        );
        if datalink_packet(&mut s).is_some() {
            datalink_reply(&mut s, "OK 1 1125899906842624");
        }
        std::thread::sleep(Duration::from_millis(200));
    });
    let tmp = tempfile::tempdir().unwrap();
    let t = datalink_test(tmp.path(), addr);
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let mut daemon = t.start();
    std::thread::sleep(Duration::from_millis(300));
    assert!(daemon.0.try_wait().unwrap().is_none(), "{}", t.log());
    feed(&t, &mut boards, 0..PIECES, 20);
    wait_until("a second connection", Duration::from_secs(20), || {
        taken.load(std::sync::atomic::Ordering::Relaxed) >= 2
    });
    assert!(!t.records().is_empty(), "estimates go on\n{}", t.log());
    assert!(t.log().contains("claims a message of"), "{}", t.log());
    t.stop(daemon);
}

/// Issue #22, finding 2: a SeedLink server that answers HELLO with bytes
/// and no end of line. huddle read them without bound (300 MB/s); now it
/// takes 1 KiB, drops the link and tries again, in bounded memory, and the
/// boards' estimates go on.
#[test]
fn a_seedlink_hello_without_an_end_of_line_is_refused_in_bounded_memory() {
    let (addr, taken) = fake_server(|mut s| {
        let junk = vec![b'A'; 64 * 1024];
        let t = Instant::now();
        while t.elapsed() < Duration::from_secs(3) && s.write_all(&junk).is_ok() {}
    });
    let tmp = tempfile::tempdir().unwrap();
    let t = Test::new(tmp.path(), &three_binary_sensors(), 1.0);
    let config_path = tmp.path().join("huddle.toml");
    let mut cfg = huddle::config::Config::from_file(&config_path).unwrap();
    let mut station = cfg.sensor[0].clone();
    station.name = "station".into();
    station.format = huddle::format::wire::WireFormat::Seedlink;
    station.port = None;
    station.server = Some(addr);
    station.id = Some("XX.SL.00".into());
    station.channels = vec!["HHZ".into(), "HH1".into(), "HH2".into()];
    cfg.sensor.push(station);
    cfg.align = huddle::config::Align::Time;
    cfg.daemon.state_dir = tmp.path().join("state");
    std::fs::write(&config_path, cfg.to_toml()).unwrap();
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let mut daemon = t.start();
    std::thread::sleep(Duration::from_millis(300));
    assert!(daemon.0.try_wait().unwrap().is_none(), "{}", t.log());
    let mut peak: f64 = 0.0;
    for k in 0..PIECES {
        for (i, b) in boards.iter_mut().enumerate() {
            b.send(t.piece(i, k, PIECES));
        }
        peak = peak.max(rss_mb(daemon.0.id()));
        std::thread::sleep(Duration::from_millis(50));
    }
    assert!(taken.load(std::sync::atomic::Ordering::Relaxed) >= 1);
    assert!(
        peak < 100.0,
        "{peak:.0} MB while the server sent no end of line"
    );
    assert!(t.log().contains("with no end"), "{}", t.log());
    t.stop(daemon);
}

/// `huddle run --config-dir groups`, its log (debug) in `log`.
fn run_groups(groups: &Path, log: &Path) -> Daemon {
    Daemon(
        Command::new(env!("CARGO_BIN_EXE_huddle"))
            .args(["run", "--config-dir", groups.to_str().unwrap()])
            .env("RUST_LOG", "huddle=debug")
            .stdout(Stdio::null())
            .stderr(File::create(log).unwrap())
            .spawn()
            .unwrap(),
    )
}

/// Issue #22, finding 13: one broken config in `--config-dir` no longer
/// stops the others from starting, and a group whose output directory is
/// another's through a symlink is left out (both wrote one estimates.jsonl).
#[test]
fn a_broken_config_or_a_symlinked_output_costs_only_its_group() {
    let tmp = tempfile::tempdir().unwrap();
    let t = Test::new(tmp.path(), &three_binary_sensors(), 10.0);
    let groups = tmp.path().join("groups");
    std::fs::create_dir_all(&groups).unwrap();
    let good = std::fs::read_to_string(tmp.path().join("huddle.toml")).unwrap();
    std::fs::write(groups.join("a.toml"), &good).unwrap();
    std::fs::write(groups.join("b.toml"), "sample_rate_hz = [").unwrap();
    std::os::unix::fs::symlink(tmp.path().join("out"), tmp.path().join("alias")).unwrap();
    let mut alias = huddle::config::Config::parse(&good, Path::new("a.toml")).unwrap();
    alias.output.dir = tmp.path().join("alias");
    std::fs::write(groups.join("c.toml"), alias.to_toml()).unwrap();
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let mut daemon = run_groups(&groups, &tmp.path().join("daemon.log"));
    std::thread::sleep(Duration::from_millis(500));
    assert!(daemon.0.try_wait().unwrap().is_none(), "{}", t.log());
    feed(&t, &mut boards, 0..PIECES, 20);
    wait_until("an estimate of group a", Duration::from_secs(20), || {
        !t.records().is_empty()
    });
    let log = t.log();
    assert_eq!(
        log_lines(&log, &["a group is left out", "b.toml"]),
        1,
        "{log}"
    );
    assert_eq!(
        log_lines(&log, &["a group is left out", "both write to"]),
        1,
        "{log}"
    );
    t.stop(daemon);
}

/// A config of the three simulated boards with SEED ids, sending to a
/// DataLink server at `addr`.
fn datalink_test(tmp: &Path, addr: String) -> Test {
    let t = Test::new(tmp, &three_binary_sensors(), 10.0);
    let config_path = tmp.join("huddle.toml");
    let mut cfg = huddle::config::Config::from_file(&config_path).unwrap();
    for (i, s) in cfg.sensor.iter_mut().enumerate() {
        s.id = Some(format!("XX.B{}.00", i + 1));
        s.channels = vec!["HN1".into(), "HN2".into(), "HNZ".into()];
    }
    cfg.daemon.datalink = Some(addr);
    cfg.daemon.state_dir = tmp.join("state");
    std::fs::write(&config_path, cfg.to_toml()).unwrap();
    t
}

/// A fake DataLink server: ID, then each WRITE answered by `answer(n)`
/// (n counts the writes from 0), as (header, message).
fn datalink_server(
    answer: impl Fn(usize) -> (String, Vec<u8>) + Send + Sync + 'static,
) -> (String, std::sync::Arc<std::sync::atomic::AtomicUsize>) {
    let (addr, connections, _) = counting_datalink_server(answer);
    (addr, connections)
}

type Counter = std::sync::Arc<std::sync::atomic::AtomicUsize>;

/// As [`datalink_server`], counting the writes too.
fn counting_datalink_server(
    answer: impl Fn(usize) -> (String, Vec<u8>) + Send + Sync + 'static,
) -> (String, Counter, Counter) {
    let answer = std::sync::Arc::new(answer);
    let writes = std::sync::Arc::new(std::sync::atomic::AtomicUsize::new(0));
    let counted = std::sync::Arc::clone(&writes);
    let (addr, connections) = fake_server(move |mut s| {
        let _ = datalink_packet(&mut s); // ID
        datalink_reply(
            &mut s,
            "ID DataLink 2018.078 :: DLPROTO:1.0 PACKETSIZE:512 WRITE",
        );
        while datalink_packet(&mut s).is_some() {
            let n = writes.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let (header, message) = answer(n);
            datalink_reply(&mut s, &header);
            let _ = s.write_all(&message);
        }
    });
    (addr, connections, counted)
}

/// Issue #22, finding 8: the server refuses one record (ERROR). It is set
/// aside and counted as dropped, and the link goes on with the others: it
/// was sent again forever, reconnecting every 0.5 s, and nothing else.
#[test]
fn a_record_the_datalink_server_refuses_is_set_aside_and_the_link_goes_on() {
    let (addr, connections) = datalink_server(|n| {
        if n == 0 {
            let why = b"record refused".to_vec();
            (format!("ERROR 0 {}", why.len()), why)
        } else {
            (format!("OK {n} 0"), Vec::new())
        }
    });
    let tmp = tempfile::tempdir().unwrap();
    let t = datalink_test(tmp.path(), addr);
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let daemon = t.start();
    feed(&t, &mut boards, 0..PIECES, 20);
    wait_until(
        "records sent after the refused one",
        Duration::from_secs(20),
        || {
            t.latest()
                .is_some_and(|l| l["datalink"]["sent"].as_u64().unwrap_or(0) >= 10)
        },
    );
    let l = t.latest().unwrap();
    assert_eq!(l["datalink"]["dropped"], 1, "{}", l["datalink"]);
    assert_eq!(
        connections.load(std::sync::atomic::Ordering::Relaxed),
        1,
        "one connection: a refusal is no reason to reconnect"
    );
    assert_eq!(log_lines(&t.log(), &["refused a record"]), 1, "{}", t.log());
    t.stop(daemon);
}

/// Issue #22, finding 7: a server that takes a record every half second,
/// with minutes of records queued: SIGTERM ends within 10 s and the rest
/// waits in the spool (it waited for the whole backlog: some 20 minutes).
#[test]
fn sigterm_does_not_wait_for_a_slow_datalink_servers_backlog() {
    let (addr, _) = datalink_server(|n| {
        std::thread::sleep(Duration::from_millis(500));
        (format!("OK {n} 0"), Vec::new())
    });
    let tmp = tempfile::tempdir().unwrap();
    let t = datalink_test(tmp.path(), addr);
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let mut daemon = t.start();
    feed(&t, &mut boards, 0..PIECES, 5);
    wait_until("a backlog in the spool", Duration::from_secs(20), || {
        t.latest()
            .is_some_and(|l| l["datalink"]["spooled"].as_u64().unwrap_or(0) >= 20)
    });
    // The spool's size on disk goes with its records: at least a 512-byte
    // record each.
    let l = t.latest().unwrap();
    let (records, bytes) = (&l["datalink"]["spooled"], &l["datalink"]["spool_bytes"]);
    assert!(
        bytes.as_u64().unwrap() >= 512 * records.as_u64().unwrap(),
        "{records} records in {bytes} bytes"
    );
    let took = Instant::now();
    kill(Pid::from_raw(daemon.0.id() as i32), Signal::SIGTERM).unwrap();
    let status = daemon.0.wait().unwrap();
    let took = took.elapsed();
    assert!(status.success(), "{}", t.log());
    assert!(
        took < Duration::from_secs(10),
        "SIGTERM took {took:?}\n{}",
        t.log()
    );
    assert!(
        t.log()
            .contains("they wait in the spool for the next start"),
        "{}",
        t.log()
    );
}

/// An address where no server listens (connections are refused).
fn no_server() -> String {
    let l = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    l.local_addr().unwrap().to_string()
}

/// Points the config's DataLink at `addr` and archives miniSEED too, so a
/// test can count every record packed.
fn set_datalink(t: &Test, addr: &str) {
    let path = t.dir.join("huddle.toml");
    let mut cfg = huddle::config::Config::from_file(&path).unwrap();
    cfg.daemon.datalink = Some(addr.to_owned());
    cfg.daemon.mseed_dir = Some(t.dir.join("sds"));
    std::fs::write(&path, cfg.to_toml()).unwrap();
}

/// Records in the miniSEED archive: every record packed.
fn archived_records(t: &Test) -> usize {
    fn walk(dir: &Path, n: &mut usize) {
        for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, n);
            } else {
                let bytes = std::fs::read(&p).unwrap();
                *n += huddle::format::mseed::scan(&bytes).count();
            }
        }
    }
    let mut n = 0;
    walk(&t.dir.join("sds"), &mut n);
    n
}

/// The spool's segment files, oldest first.
fn spool_segments(t: &Test) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(t.dir.join("state/huddle/datalink-spool"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "spool"))
        .collect();
    v.sort();
    v
}

/// Starts the daemon again (no boards) with a server that takes every
/// record, and waits until `want` records came and no more follow.
fn resend_the_spool(t: &Test, want: usize) {
    let (addr, _, writes) = counting_datalink_server(|n| (format!("OK {n} 0"), Vec::new()));
    set_datalink(t, &addr);
    let count = || writes.load(std::sync::atomic::Ordering::Relaxed);
    let mut daemon = t.start();
    wait_until("the spool sent", Duration::from_secs(30), || {
        count() >= want
    });
    std::thread::sleep(Duration::from_secs(1));
    assert_eq!(count(), want, "{}", t.log());
    let took = Instant::now();
    kill(Pid::from_raw(daemon.0.id() as i32), Signal::SIGTERM).unwrap();
    assert!(daemon.0.wait().unwrap().success(), "{}", t.log());
    assert!(took.elapsed() < Duration::from_secs(10));
}

/// A small tmpfs mounted on a directory, unmounted when dropped.
struct Tmpfs(PathBuf);

impl Tmpfs {
    /// `None` where mounting is not allowed (not root): the test skips.
    fn mount(dir: &Path, kib: u32) -> Option<Tmpfs> {
        std::fs::create_dir_all(dir).unwrap();
        let ok = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={kib}k"), "tmpfs"])
            .arg(dir)
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
        ok.then(|| Tmpfs(dir.to_owned()))
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg("-l").arg(&self.0).status();
    }
}

/// Issue #22, finding 5: the disk under the spool fills while records
/// queue for an absent server. The appends that fail are cut off again
/// and counted (`unwritable`), logged once; when space returns the spool
/// is written again; SIGTERM ends at once; and the next start sends every
/// record written, none deleted (it misaligned the spool, jammed the
/// sender, hung SIGTERM and deleted some 60 KB uncounted at the next start).
#[test]
fn a_full_disk_under_the_spool_costs_only_the_records_it_could_not_take() {
    let tmp = tempfile::tempdir().unwrap();
    let t = datalink_test(tmp.path(), no_server());
    set_datalink(&t, &no_server());
    let Some(_fs) = Tmpfs::mount(&t.dir.join("state"), 256) else {
        eprintln!("skipped: cannot mount a tmpfs here (needs root)");
        return;
    };
    // Fill it, then leave 24 KiB: a few dozen records.
    let filler = t.dir.join("state/filler");
    {
        let mut f = File::create(&filler).unwrap();
        while f.write_all(&[0u8; 4096]).is_ok() {}
        let len = f.metadata().unwrap().len();
        f.set_len(len.saturating_sub(24 << 10)).unwrap();
    }
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let mut daemon = t.start();
    feed(&t, &mut boards, 0..PIECES / 2, 20);
    wait_until("the spool's disk full", Duration::from_secs(20), || {
        t.log().contains("cannot write the DataLink spool")
    });
    std::fs::remove_file(&filler).unwrap();
    feed(&t, &mut boards, PIECES / 2..PIECES, 20);
    wait_until("the spool written again", Duration::from_secs(20), || {
        t.log().contains("the DataLink spool is written again")
    });
    std::thread::sleep(Duration::from_millis(500));
    let took = Instant::now();
    kill(Pid::from_raw(daemon.0.id() as i32), Signal::SIGTERM).unwrap();
    assert!(daemon.0.wait().unwrap().success(), "{}", t.log());
    assert!(took.elapsed() < Duration::from_secs(10), "{}", t.log());
    assert_eq!(
        log_lines(&t.log(), &["cannot write the DataLink spool"]),
        1,
        "{}",
        t.log()
    );
    let l = t.latest().unwrap();
    let unwritable = l["datalink"]["dropped_why"]["unwritable"].as_u64().unwrap() as usize;
    let packed = archived_records(&t);
    assert!(
        unwritable > 0 && unwritable < packed,
        "{unwritable} of {packed}"
    );
    resend_the_spool(&t, packed - unwritable);
    assert!(!t.log().contains("damaged"), "{}", t.log());
}

/// Issue #22, finding 6: the spool is damaged between runs, a bad id byte
/// in one entry and a bad length field in another. The next start skips
/// the two by their framing, counts them, and sends every other record;
/// SIGTERM ends at once (one jammed the sender for good and hung SIGTERM;
/// the other deleted 858 of 863 records uncounted).
#[test]
fn a_spool_damaged_between_runs_costs_only_its_damaged_entries() {
    let tmp = tempfile::tempdir().unwrap();
    let t = datalink_test(tmp.path(), no_server());
    set_datalink(&t, &no_server());
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let daemon = t.start();
    feed(&t, &mut boards, 0..PIECES, 10);
    std::thread::sleep(Duration::from_millis(500));
    t.stop(daemon);
    let packed = archived_records(&t);
    let segment = &spool_segments(&t)[0];
    let mut bytes = std::fs::read(segment).unwrap();
    // Entries: "HSP2", u32 body length, u32 CRC, body (u16 id length, id...).
    let mut starts = vec![0usize];
    while let Some(&at) = starts.last() {
        let len = u32::from_be_bytes(bytes[at + 4..at + 8].try_into().unwrap()) as usize;
        if at + 12 + len >= bytes.len() {
            break;
        }
        starts.push(at + 12 + len);
    }
    assert!(starts.len() > 10, "{} entries", starts.len());
    bytes[starts[3] + 12 + 3] ^= 0x20; // an id byte
    bytes[starts[7] + 4..starts[7] + 8].copy_from_slice(&0x4000_0000u32.to_be_bytes());
    std::fs::write(segment, &bytes).unwrap();
    resend_the_spool(&t, packed - 2);
    assert_eq!(
        log_lines(&t.log(), &["2 damaged spool entries"]),
        1,
        "{}",
        t.log()
    );
}

/// A station of a SeedLink server at `addr`, added to `t`'s config.
fn add_seedlink_station(t: &Test, addr: &str) {
    let config_path = t.dir.join("huddle.toml");
    let mut cfg = huddle::config::Config::from_file(&config_path).unwrap();
    let mut station = cfg.sensor[0].clone();
    station.name = "station".into();
    station.format = huddle::format::wire::WireFormat::Seedlink;
    station.port = None;
    station.server = Some(addr.to_owned());
    station.id = Some("XX.SL.00".into());
    station.channels = vec!["HHZ".into(), "HH1".into(), "HH2".into()];
    cfg.sensor.push(station);
    cfg.align = huddle::config::Align::Time;
    cfg.daemon.state_dir = t.dir.join("state");
    std::fs::write(&config_path, cfg.to_toml()).unwrap();
}

/// Issue #22, finding 13 (log floods): a SeedLink server that takes the
/// whole handshake and then hangs up, every time, and a state that cannot
/// be saved. The link backs off as a failed open does and logs its drops
/// at 1, 2, 4 ... in a row, and the failed save once (it logged a connect,
/// a loss and a failed save twice a second, for good).
#[test]
fn a_server_that_hangs_up_after_every_handshake_does_not_flood_the_log() {
    use std::io::{BufRead, BufReader};
    let (addr, taken) = fake_server(|s| {
        let mut lines = BufReader::new(s.try_clone().unwrap()).lines();
        let mut s = s;
        while let Some(Ok(line)) = lines.next() {
            let reply = match line.split_whitespace().next() {
                Some("HELLO") => "SeedLink v3.1 (fake)\r\nhangs up\r\n",
                Some("END") => return, // and hang up
                _ => "OK\r\n",
            };
            let _ = s.write_all(reply.as_bytes());
        }
    });
    let tmp = tempfile::tempdir().unwrap();
    let t = Test::new(tmp.path(), &three_binary_sensors(), 1.0);
    add_seedlink_station(&t, &addr);
    // And its state cannot be saved: a directory where the file goes.
    std::fs::create_dir_all(t.dir.join("state/huddle/seedlink-XX.SL.00.json.tmp")).unwrap();
    let _boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let daemon = t.start();
    std::thread::sleep(Duration::from_secs(8));
    let handshakes = taken.load(std::sync::atomic::Ordering::Relaxed);
    t.stop(daemon);
    let log = t.log();
    let lost = log_lines(&log, &["SeedLink lost"]);
    let connected = log_lines(&log, &["INFO", "SeedLink connected"]);
    // Backing off 0.5, 1, 2, 4 s: about 5 opens in 8 s, not 16; each
    // opens one link per channel, three handshakes.
    assert!(
        (6..=21).contains(&handshakes),
        "{handshakes} handshakes\n{log}"
    );
    assert!(
        lost <= 4,
        "{lost} lines of 'SeedLink lost' for {handshakes} drops\n{log}"
    );
    assert_eq!(connected, 1, "{log}");
    assert!(log.contains("times in a row"), "{log}");
    assert_eq!(
        log_lines(&log, &["cannot save the SeedLink position"]),
        1,
        "{log}"
    );
}

/// Issue #38: four boards, one silent for 40 s of data (well over
/// `max_stall_s` of wall time). Records keep coming during the silence
/// with the other three sensors' floors, and leave the silent one out
/// (`sensors_used`, its channels without segments, `out`); when it sends
/// again it rejoins, with a finite floor, and no burst of stale records.
#[test]
fn a_silent_board_costs_only_its_own_estimates_and_rejoins() {
    let tmp = tempfile::tempdir().unwrap();
    let head = SCENARIO.replace("duration_s = 60.0", "duration_s = 120.0");
    let sensors: Vec<String> = ["s1", "s2", "s3", "s4"]
        .iter()
        .map(|n| sensor(n, "binary", ""))
        .collect();
    let t = Test::with_scenario(tmp.path(), &head, &sensors, 0.5);
    let mut boards: Vec<Board> = (0..4).map(|i| Board::plug(&t.link(i))).collect();
    let daemon = t.start();
    let pieces = 120;
    let silent = 40..80;
    let mut tail = String::new();
    for k in 0..pieces {
        for (i, b) in boards.iter_mut().enumerate() {
            if i != 3 || !silent.contains(&k) {
                b.send(t.piece(i, k, pieces));
            }
        }
        std::thread::sleep(Duration::from_millis(30));
        if k == 75 {
            // The tail says so at its top.
            wait_until("s4 out in latest.json", Duration::from_secs(5), || {
                t.latest()
                    .is_some_and(|l| l["health"][3]["out"].is_object())
            });
            let o = huddle(&["tail", "--once", tmp.path().join("out").to_str().unwrap()]);
            tail = stdout(&o);
        }
    }
    let second = tail.lines().nth(1).unwrap_or("");
    assert!(second.starts_with("s4 OUT since "), "{tail}");
    assert!(second.contains("(stalled)"), "{tail}");
    // Every byte sent read (s4's less its silence) before the signal.
    let sent = t.captures[0].len() as u64;
    wait_until("all sent read", Duration::from_secs(10), || {
        t.latest()
            .is_some_and(|l| (0..3).all(|i| consumed(&l, i) == sent))
    });
    std::thread::sleep(Duration::from_millis(300));
    let records = t.records();
    t.stop(daemon);
    // A replay of the recording leaves the silent board out the same way:
    // the daemon's spectra, and its final record's segments per channel.
    let (replayed, replay_records) = replay(&t.recording(), &tmp.path().join("replayed"));
    assert_eq!(
        replayed,
        read_csv(&tmp.path().join("out/spectra.csv")),
        "replaying the recording gives the daemon's spectra"
    );
    let (live_final, replay_final) = (
        t.records().pop().unwrap(),
        replay_records.last().unwrap().clone(),
    );
    for (a, b) in live_final["channels"]
        .as_array()
        .unwrap()
        .iter()
        .zip(replay_final["channels"].as_array().unwrap())
    {
        assert_eq!(a["segments"], b["segments"], "{}", a["id"]);
    }
    let used = |r: &Value| -> Vec<String> {
        r["sensors_used"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s.as_str().unwrap().to_string())
            .collect()
    };
    let floor = |r: &Value, id: &str| -> Option<f64> {
        let c = r["channels"].as_array()?.iter().find(|c| c["id"] == id)?;
        c["bands"][0]["multi_axis"]["noise_db"].as_f64()
    };
    // Within the silence (the window of 25.6 s wholly in it).
    let during: Vec<&Value> = records
        .iter()
        .filter(|r| {
            r["window_start_s"].as_f64().unwrap() >= 41.0
                && r["window_end_s"].as_f64().unwrap() <= 79.0
        })
        .collect();
    assert!(during.len() >= 2, "{} records in all", records.len());
    for r in &during {
        assert_eq!(used(r), ["s1", "s2", "s3"], "{}", r["window_end_s"]);
        assert!(floor(r, "s1.x").is_some(), "{}", r["channels"][0]);
        assert!(floor(r, "s4.x").is_none(), "no old floor shown as current");
        let s4 = r["channels"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["id"] == "s4.x")
            .unwrap();
        assert_eq!(s4["segments"], 0, "{s4}");
        assert!(r["health"][3]["out"].is_object(), "{}", r["health"][3]);
    }
    // Records came through the silence, one an update, none twice.
    let ends: Vec<f64> = records
        .iter()
        .map(|r| r["window_end_s"].as_f64().unwrap())
        .collect();
    assert!(ends.windows(2).all(|w| w[1] > w[0]), "{ends:?}");
    let in_silence = ends.iter().filter(|&&e| (45.0..80.0).contains(&e)).count();
    assert!(in_silence >= 5, "{ends:?}");
    // Back: the newest records use it again, with a finite floor.
    let last = records
        .iter()
        .rev()
        .find(|r| !r["final"].as_bool().unwrap())
        .unwrap();
    assert_eq!(
        used(last),
        ["s1", "s2", "s3", "s4"],
        "{}",
        last["window_end_s"]
    );
    assert!(
        floor(last, "s4.x").is_some_and(f64::is_finite),
        "{}",
        last["channels"][9]
    );
    assert!(last["health"][3]["out"].is_null(), "{}", last["health"][3]);
    let log = t.log();
    assert_eq!(
        log_lines(&log, &["left out of the estimates", "sensor=s4"]),
        1,
        "{log}"
    );
    assert_eq!(
        log_lines(&log, &["rejoins the estimates", "sensor=s4"]),
        1,
        "{log}"
    );
    assert_eq!(
        log_lines(&log, &["left out of the estimates", "sensor=s1"]),
        0,
        "{log}"
    );
}

/// Issue #39, defect 1: under `--config-dir`, one SIGHUP reopens every
/// group's files (all shared one flag, and the first group to look
/// cleared it: the others kept appending to the renamed file, which
/// logrotate compresses and deletes).
#[test]
fn one_sighup_reopens_every_groups_files() {
    let tmp = tempfile::tempdir().unwrap();
    let (da, db) = (tmp.path().join("a"), tmp.path().join("b"));
    std::fs::create_dir_all(&da).unwrap();
    std::fs::create_dir_all(&db).unwrap();
    let a = Test::new(&da, &three_binary_sensors(), 10.0);
    let b = Test::new(&db, &three_binary_sensors(), 10.0);
    let groups = tmp.path().join("groups");
    std::fs::create_dir_all(&groups).unwrap();
    for (t, name) in [(&a, "a.toml"), (&b, "b.toml")] {
        std::fs::copy(t.dir.join("huddle.toml"), groups.join(name)).unwrap();
    }
    let mut boards_a: Vec<Board> = (0..3).map(|i| Board::plug(&a.link(i))).collect();
    let mut boards_b: Vec<Board> = (0..3).map(|i| Board::plug(&b.link(i))).collect();
    let log = tmp.path().join("daemon.log");
    let daemon = run_groups(&groups, &log);
    let half = PIECES / 2;
    feed(&a, &mut boards_a, 0..half, 5);
    feed(&b, &mut boards_b, 0..half, 5);
    wait_until("estimates of both", Duration::from_secs(20), || {
        a.records().len() >= 2 && b.records().len() >= 2
    });
    for t in [&a, &b] {
        let out = t.dir.join("out");
        std::fs::rename(out.join("estimates.jsonl"), out.join("estimates.jsonl.1")).unwrap();
    }
    kill(Pid::from_raw(daemon.0.id() as i32), Signal::SIGHUP).unwrap();
    let reopens = || {
        log_lines(
            &std::fs::read_to_string(&log).unwrap(),
            &["output files reopened"],
        )
    };
    wait_until("both groups reopened", Duration::from_secs(5), || {
        reopens() >= 2
    });
    feed(&a, &mut boards_a, half..PIECES, 5);
    feed(&b, &mut boards_b, half..PIECES, 5);
    std::thread::sleep(Duration::from_millis(500));
    a.stop(daemon);
    assert_eq!(reopens(), 2, "{}", std::fs::read_to_string(&log).unwrap());
    for t in [&a, &b] {
        let fresh = t.records();
        assert!(
            fresh.len() >= 2,
            "{}: {} records after the rename",
            t.dir.display(),
            fresh.len()
        );
        assert!(fresh.last().unwrap()["final"].as_bool().unwrap());
    }
}

/// Issue #39, defect 2: records kept in memory while the disk was full
/// are written at SIGTERM once there is room, whatever the backoff said
/// (39 of 83 were written, the final one only in latest.json).
#[test]
fn records_held_for_a_full_disk_are_written_at_shutdown() {
    let tmp = tempfile::tempdir().unwrap();
    let t = Test::new(tmp.path(), &three_binary_sensors(), 10.0);
    let out = t.dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    std::os::unix::fs::symlink("/dev/full", out.join("estimates.jsonl")).unwrap();
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let daemon = t.start();
    feed(&t, &mut boards, 0..PIECES, 10);
    wait_until("every piece read", Duration::from_secs(10), || {
        t.latest()
            .is_some_and(|l| l["window_end_s"].as_f64().unwrap_or(0.0) > 50.0)
    });
    assert!(t.log().contains("No space left on device"), "{}", t.log());
    // Room again, and SIGTERM before the next try the backoff allows.
    std::fs::remove_file(out.join("estimates.jsonl")).unwrap();
    t.stop(daemon);
    let records = t.records();
    let ends: Vec<f64> = records
        .iter()
        .map(|r| r["window_end_s"].as_f64().unwrap())
        .collect();
    assert!(ends[0] < 6.0, "the first update is there: {ends:?}");
    assert!(ends.windows(2).all(|w| w[0] <= w[1]), "{ends:?}");
    assert!(records.len() >= 10, "{ends:?}");
    assert_eq!(records.last().unwrap()["final"], true);
    assert!(t.log().contains("caught up"), "{}", t.log());
}

/// Issue #39, defects 3 and 11: under `--config-dir`, a group whose
/// inventory cannot be read is left out (it stopped every group, exit 65),
/// and so is a group whose `mseed_dir` is another's (they interleaved one
/// SDS day file); the good group writes its records.
#[test]
fn a_bad_inventory_or_a_shared_archive_costs_only_its_group() {
    let tmp = tempfile::tempdir().unwrap();
    let t = Test::new(tmp.path(), &three_binary_sensors(), 10.0);
    let groups = tmp.path().join("groups");
    std::fs::create_dir_all(&groups).unwrap();
    let good = std::fs::read_to_string(tmp.path().join("huddle.toml")).unwrap();
    let mut a = huddle::config::Config::parse(&good, Path::new("a.toml")).unwrap();
    a.daemon.mseed_dir = Some(tmp.path().join("sds"));
    std::fs::write(groups.join("a.toml"), a.to_toml()).unwrap();
    let mut shared = a.clone();
    shared.output.dir = tmp.path().join("out-b");
    shared.daemon.record_dir = tmp.path().join("rec-b");
    std::fs::write(groups.join("b.toml"), shared.to_toml()).unwrap();
    let inventory = tmp.path().join("broken.xml");
    std::fs::write(&inventory, "not an inventory").unwrap();
    let mut c = a.clone();
    c.output.dir = tmp.path().join("out-c");
    c.daemon.record_dir = tmp.path().join("rec-c");
    c.daemon.mseed_dir = None;
    for (i, s) in c.sensor.iter_mut().enumerate() {
        s.id = Some(format!("XX.S{i}.00"));
        s.channels = ["HNE", "HNN", "HNZ"].map(String::from).to_vec();
    }
    let text = format!(
        "{}\n[response]\ninventory = {:?}\n",
        c.to_toml(),
        inventory.to_str().unwrap()
    );
    std::fs::write(groups.join("c.toml"), text).unwrap();
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let mut daemon = run_groups(&groups, &tmp.path().join("daemon.log"));
    std::thread::sleep(Duration::from_millis(500));
    assert!(daemon.0.try_wait().unwrap().is_none(), "{}", t.log());
    feed(&t, &mut boards, 0..PIECES, 10);
    wait_until("an estimate of group a", Duration::from_secs(20), || {
        !t.records().is_empty()
    });
    let log = t.log();
    assert_eq!(
        log_lines(&log, &["a group is left out", "both write to", "sds"]),
        1,
        "{log}"
    );
    assert_eq!(
        log_lines(&log, &["a group is left out", "c.toml", "broken.xml"]),
        1,
        "{log}"
    );
    assert!(!tmp.path().join("out-b").join("estimates.jsonl").exists());
    t.stop(daemon);
}

/// Issue #39, defect 6: a SeedLink server that takes the connection and
/// then says nothing (link_timeout_s = 30) no longer holds up SIGTERM for
/// a link timeout per wait (28-30 s, past systemd's TimeoutStopSec=10s).
#[test]
fn a_silent_seedlink_server_does_not_hold_up_sigterm() {
    let tmp = tempfile::tempdir().unwrap();
    let t = Test::new(tmp.path(), &three_binary_sensors(), 10.0);
    let (addr, taken) = fake_server(|stream| {
        // Holds the connection, reads nothing and answers nothing.
        std::thread::sleep(Duration::from_secs(60));
        drop(stream);
    });
    add_seedlink_station(&t, &addr);
    let config_path = t.dir.join("huddle.toml");
    let mut cfg = huddle::config::Config::from_file(&config_path).unwrap();
    cfg.daemon.link_timeout_s = 30.0;
    std::fs::write(&config_path, cfg.to_toml()).unwrap();
    let _boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let daemon = t.start();
    wait_until("the server taken", Duration::from_secs(5), || {
        taken.load(std::sync::atomic::Ordering::Relaxed) > 0
    });
    std::thread::sleep(Duration::from_millis(500));
    let stopped = Instant::now();
    t.stop(daemon);
    assert!(
        stopped.elapsed() < Duration::from_secs(8),
        "SIGTERM took {:?}",
        stopped.elapsed()
    );
}

/// Issue #39, defect 9: an output directory deleted while the daemon runs
/// is made again at the next record (records went to the unlinked file,
/// uncounted, until a SIGHUP).
#[test]
fn a_deleted_output_directory_is_made_again() {
    let tmp = tempfile::tempdir().unwrap();
    let t = Test::new(tmp.path(), &three_binary_sensors(), 10.0);
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let daemon = t.start();
    let half = PIECES / 2;
    feed(&t, &mut boards, 0..half, 10);
    wait_until("estimates", Duration::from_secs(10), || {
        t.records().len() >= 2
    });
    std::fs::remove_dir_all(t.dir.join("out")).unwrap();
    feed(&t, &mut boards, half..PIECES, 10);
    wait_until("records again", Duration::from_secs(10), || {
        t.records().len() >= 2
    });
    t.stop(daemon);
    let records = t.records();
    assert!(records.len() >= 3, "{} records", records.len());
    assert_eq!(records.last().unwrap()["final"], true);
    assert!(t.log().contains("was deleted; made again"), "{}", t.log());
}

/// Issue #39, defect 6, for DataLink: a server that takes the connection
/// and says nothing (link_timeout_s = 30) does not hold up SIGTERM.
#[test]
fn a_silent_datalink_server_does_not_hold_up_sigterm() {
    let tmp = tempfile::tempdir().unwrap();
    let t = Test::new(tmp.path(), &three_binary_sensors(), 10.0);
    let (addr, taken) = fake_server(|stream| {
        std::thread::sleep(Duration::from_secs(60));
        drop(stream);
    });
    set_datalink(&t, &addr);
    let config_path = t.dir.join("huddle.toml");
    let mut cfg = huddle::config::Config::from_file(&config_path).unwrap();
    cfg.daemon.link_timeout_s = 30.0;
    std::fs::write(&config_path, cfg.to_toml()).unwrap();
    let mut boards: Vec<Board> = (0..3).map(|i| Board::plug(&t.link(i))).collect();
    let daemon = t.start();
    feed(&t, &mut boards, 0..10, 10);
    wait_until("the server taken", Duration::from_secs(5), || {
        taken.load(std::sync::atomic::Ordering::Relaxed) > 0
    });
    std::thread::sleep(Duration::from_millis(500));
    t.stop(daemon);
}
