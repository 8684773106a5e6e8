//! `huddle tail`: a snapshot of `--once`, following a growing file across a
//! missing start, malformed and partial lines, rotation and truncation, and
//! the marks and colours of the table.

use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::common::*;
use huddle::view::tail::{Style, parse_record, render};

fn data(name: &str) -> String {
    std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data")
            .join(name),
    )
    .unwrap()
}

#[test]
fn once_matches_the_snapshot() {
    let tmp = tempfile::tempdir().unwrap();
    std::fs::write(
        tmp.path().join("estimates.jsonl"),
        data("tail-record.jsonl"),
    )
    .unwrap();
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_huddle"))
        .args(["tail", "--once", tmp.path().to_str().unwrap()])
        .env_remove("COLUMNS")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.lines().nth(1).unwrap().starts_with("last record "),
        "{out}"
    );
    // Piped with no COLUMNS: 80 columns.
    for line in out.lines() {
        assert!(
            line.chars().count() <= 80,
            "{} columns: {line}",
            line.chars().count()
        );
    }
    let without_age: String = out
        .lines()
        .filter(|l| !l.starts_with("last record "))
        .map(|l| format!("{l}\n"))
        .collect();
    assert_eq!(
        without_age,
        data("tail-once.txt"),
        "plain --once output changed"
    );
    assert!(!out.contains('\x1b'), "no colour when piped");
    // --json passes the record through.
    let o = huddle(&["tail", "--once", "--json", tmp.path().to_str().unwrap()]);
    assert_eq!(stdout(&o).trim(), data("tail-record.jsonl").trim());
    // Nothing to show: a clear error.
    let empty = tmp.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    let o = huddle(&["tail", "--once", empty.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("estimates.jsonl"), "{}", stderr(&o));
}

#[test]
fn marks_colours_and_staleness() {
    let mut record = parse_record(data("tail-record.jsonl").trim()).unwrap();
    record["health"][1]["link"] = serde_json::json!({"state": "down", "reconnects": 2});
    record["health"][2]["stream"]["crc_failures"] = serde_json::json!(4);
    let terminal = Style {
        color: true,
        width: 80,
        rows: None,
    };
    // A final record is the end of a run: never stale (issue #24).
    let ended = render(&record, Some(500.0), 120.0, terminal);
    assert_eq!(record["final"], true);
    assert!(!ended.contains("STALE"), "{ended}");
    record["final"] = serde_json::json!(false);
    let colour = render(&record, Some(500.0), 120.0, terminal);
    let line = |text: &str, key: &str| text.lines().find(|l| l.contains(key)).unwrap().to_string();
    assert!(
        line(&colour, "  s2 ").starts_with("\x1b[31;1m") && line(&colour, "  s2 ").contains("down")
    );
    assert!(
        line(&colour, "  s3 ").starts_with("\x1b[31;1m"),
        "crc errors in red"
    );
    assert!(!line(&colour, "  s1 ").contains('\x1b'));
    assert!(colour.contains("STALE"));
    let plain = render(
        &record,
        Some(10.0),
        120.0,
        Style {
            color: false,
            width: 80,
            rows: None,
        },
    );
    assert!(!plain.contains("STALE") && !plain.contains('\x1b'));
    // The yawed sensor's horizontal rows are marked, with its rotation.
    let s2x = plain
        .lines()
        .find(|l| l.starts_with("s2.x") && l.contains("1-10"))
        .unwrap();
    assert!(s2x.ends_with('!'), "{s2x}");
    assert!(
        plain
            .lines()
            .any(|l| l.starts_with("s2: ! methods differ > 3 dB: s2 rotated 3.01 deg")),
        "{plain}"
    );
    // Wider terminals get the RMS columns.
    let wide = render(
        &record,
        Some(10.0),
        120.0,
        Style {
            color: false,
            width: 140,
            rows: None,
        },
    );
    assert!(wide.contains("rms mul") && !plain.contains("rms mul"));
    let s2z = plain
        .lines()
        .find(|l| l.starts_with("s2.z") && l.contains("1-10"))
        .unwrap();
    assert!(!s2z.contains('!'), "{s2z}");
}

#[test]
fn follows_a_growing_file_across_rotation_and_truncation() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let path = dir.join("estimates.jsonl");
    let records: Vec<String> = data("tail-records.jsonl")
        .lines()
        .map(String::from)
        .collect();
    let mut child = Command::new(env!("CARGO_BIN_EXE_huddle"))
        .args(["tail", dir.to_str().unwrap()])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The file does not exist yet.
    std::thread::sleep(Duration::from_millis(600));
    let pause = || std::thread::sleep(Duration::from_millis(400));
    let append = |text: &str| {
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&path)
            .unwrap();
        f.write_all(text.as_bytes()).unwrap();
    };
    append(&format!("{}\n", records[0]));
    pause();
    append("{\"this is\": not json\n");
    // A record written in two halves: never read half of it.
    let (a, b) = records[1].split_at(records[1].len() / 2);
    append(a);
    pause();
    append(&format!("{b}\n"));
    pause();
    std::fs::rename(&path, dir.join("estimates.jsonl.1")).unwrap();
    append(&format!("{}\n{}\n", records[2], records[3]));
    pause();
    std::fs::write(&path, format!("{}\n", records[4])).unwrap();
    pause();
    pause();
    child.kill().unwrap();
    let out = child.wait_with_output().unwrap();
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert!(stderr.contains("waiting for"), "{stderr}");
    assert_eq!(
        stderr.matches("skipped a malformed line").count(),
        1,
        "{stderr}"
    );
    assert!(stderr.contains("was rotated"), "{stderr}");
    assert!(stderr.contains("was truncated"), "{stderr}");
    // One table per good record, in order.
    let headers: Vec<&str> = stdout
        .lines()
        .filter(|l| l.starts_with("huddle "))
        .collect();
    assert_eq!(headers.len(), 5, "{stderr}\n{}", headers.join("\n"));
    let ends: Vec<String> = records[..5]
        .iter()
        .map(|r| {
            parse_record(r).unwrap()["window_end"]
                .as_str()
                .unwrap()
                .to_string()
        })
        .collect();
    for (h, end) in headers.iter().zip(&ends) {
        // The header gives the end as HH:MM:SS.
        assert!(h.contains(&end[11..19]), "{h} vs {end}");
    }
    let _ = Instant::now();
}

/// Issue #23, item 4: a two-sensor huddle's floors show in `tail` as the
/// upper bound they are (`<=`, with a note), not as `-`.
#[test]
fn a_two_sensor_huddle_shows_its_upper_bound() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    replay_two_sensors(&out);
    let o = Command::new(env!("CARGO_BIN_EXE_huddle"))
        .args(["tail", "--once", out.to_str().unwrap()])
        .env("COLUMNS", "200")
        .output()
        .unwrap();
    let text = stdout(&o);
    assert!(
        text.contains("XX.HUD.00.HNZ") && text.contains("<=-4.8"),
        "{text}"
    );
    assert!(
        text.contains("Holcomb's two-sensor estimate, an upper bound"),
        "{text}"
    );
}

/// Issue #24, item 6: at 80 x 24 the header stays in view, every line fits,
/// no note is cut (mid-number or anywhere: they wrap), and the table's rows
/// give way with a line that says how many.
#[test]
fn a_record_fits_80_by_24_with_its_notes_whole() {
    let record = parse_record(data("tail-record.jsonl").trim()).unwrap();
    let style = Style {
        color: false,
        width: 80,
        rows: Some(24),
    };
    let text = render(&record, Some(5.0), 120.0, style);
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines.len() <= 24, "{} lines\n{text}", lines.len());
    assert!(lines[0].starts_with("huddle "), "the header first: {text}");
    assert!(lines.iter().all(|l| l.chars().count() <= 80), "{text}");
    assert!(
        !lines.iter().any(|l| l.ends_with('~')),
        "nothing cut: {text}"
    );
    assert!(text.contains("more rows"), "{text}");
    assert!(text.contains("boards:"), "{text}");
    // Every figure of every note is there whole, as in an unlimited view.
    let full = render(
        &record,
        Some(5.0),
        120.0,
        Style {
            rows: None,
            ..style
        },
    );
    let notes = |t: &str| -> Vec<String> {
        t.lines()
            .skip_while(|l| {
                !l.contains(": ") || l.starts_with("huddle") || l.starts_with("channel")
            })
            .take_while(|l| !l.starts_with("unit:"))
            .filter(|l| !l.contains("more rows"))
            .map(String::from)
            .collect()
    };
    assert_eq!(notes(&text), notes(&full), "the notes are kept whole");
    for l in full.lines() {
        assert!(!l.ends_with('~'), "no line cut at 80 columns: {l}");
    }
}

/// Issue #24, item 6: the replay table narrows to an 80-column terminal
/// (piped, or with --wide, it is the full one of about 150 columns).
#[test]
fn the_replay_table_narrows_to_80_columns() {
    use huddle::driver::replay::{Speed, replay};
    let tmp = tempfile::tempdir().unwrap();
    let demo = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/demo");
    let r = replay(&demo, None, &tmp.path().join("out"), Speed::Max).unwrap();
    let full = huddle::report::table::table_for(&r.final_record, None, None);
    assert!(full.lines().any(|l| l.chars().count() > 120), "{full}");
    let narrow = huddle::report::table::table_for(&r.final_record, None, Some(80));
    for l in narrow.lines() {
        assert!(
            l.chars().count() <= 80,
            "{} columns: {l}",
            l.chars().count()
        );
    }
    let s2x = narrow
        .lines()
        .find(|l| l.starts_with("s2.x") && l.contains("1-10"))
        .unwrap();
    // The multi-axis floor and its interval are the full table's.
    let full_s2x = full
        .lines()
        .find(|l| l.starts_with("s2.x") && l.contains("1-10"))
        .unwrap();
    for figure in ["-137.0", "-137.2..-136.9", "-126.1"] {
        assert!(
            s2x.contains(figure) && full_s2x.contains(figure),
            "{s2x}\n{full_s2x}"
        );
    }
    assert!(
        narrow.contains("relative to the first sensor:") && narrow.contains("rotation 3.014 deg"),
        "{narrow}"
    );
    let widest = full.lines().map(|l| l.chars().count()).max().unwrap();
    assert_eq!(
        huddle::report::table::table_for(&r.final_record, None, Some(widest)),
        full
    );
}

/// Issue #38: a sensor out of the newest segments is named right under
/// the header, with since when and why, and what its estimates rest on.
#[test]
fn a_sensor_out_is_named_at_the_top() {
    let mut record = parse_record(data("tail-record.jsonl").trim()).unwrap();
    record["health"][1]["out"] = serde_json::json!({
        "reason": "stalled",
        "since": "2026-06-01T00:07:12.000000000Z",
        "since_s": 432.0
    });
    for c in record["channels"].as_array_mut().unwrap() {
        let s2 = c["sensor"] == "s2";
        c["segments"] = serde_json::json!(if s2 { 21 } else { 57 });
    }
    let style = Style {
        color: false,
        width: 80,
        rows: Some(24),
    };
    let text = render(&record, Some(1.0), 120.0, style);
    let second = text.lines().nth(1).unwrap();
    assert!(
        second.starts_with(
            "s2 OUT since 2026-06-01 00:07:12 (stalled); its estimates rest on 21 of 57"
        ),
        "{text}"
    );
    assert!(second.chars().count() <= 80, "{second}");
}
