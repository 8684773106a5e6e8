//! `huddle inspect` through the binary: summaries, counters that equal the
//! injected faults, the samples CSV, and clear errors for non-captures.

use crate::common::*;
use serde_json::Value;

const FAULTY: &str = r#"
seed = 3
duration_s = 60.0
sample_rate_hz = 100.0
start_utc = "2026-03-01T12:00:00Z"
align = "index"
[motion]
background_psd = [1.0e-10, 1.0e-10, 1.0e-10]
[output]
bands_hz = [[1.0, 10.0]]
[[sensor]]
name = "bin"
channels = ["x", "y", "z"]
counts_per_unit = 1.0e8
format = "binary"
frame_len = 50
board_id = 9
noise_psd = 1.0e-14
[sensor.faults]
drop_frames = [5, 40]
corrupt_frames = [10, 77]
restart_before_frames = [50]
overflow_frames = [60, 61]
junk_before_frames = [20, 90]
[[sensor]]
name = "clip"
channels = ["x", "y", "z"]
counts_per_unit = 1.0e12
format = "binary"
sample_format = "i24"
noise_psd = 1.0e-14
[[sensor]]
name = "txt"
channels = ["x", "y", "z"]
counts_per_unit = 1.0e8
format = "ascii"
noise_psd = 1.0e-14
[sensor.faults]
drop_frames = [100, 200]
corrupt_frames = [300]
restart_before_frames = [3000]
"#;

fn inspect_json(args: &[&str]) -> Value {
    let mut all = vec!["inspect", "--json"];
    all.extend_from_slice(args);
    let o = huddle(&all);
    assert!(o.status.success(), "{}", stderr(&o));
    serde_json::from_str(&stdout(&o)).expect("one JSON object")
}

fn injected(dir: &std::path::Path, sensor: usize) -> toml::Value {
    let truth: toml::Value =
        toml::from_str(&std::fs::read_to_string(dir.join("truth.toml")).unwrap()).unwrap();
    truth["sensor"][sensor]["injected"].clone()
}

fn n(v: &Value) -> u64 {
    v.as_u64().unwrap()
}

#[test]
fn binary_counters_equal_the_injected_faults() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = simulate(tmp.path(), FAULTY);
    let j = inspect_json(&[dir.join("bin.bin").to_str().unwrap()]);
    let c = &j["counters"];
    let inj = injected(&dir, 0);
    assert_eq!(inj["frames_sent"].as_integer(), Some(118));
    // 120 frames of 50: two dropped, two corrupted, the rest good.
    assert_eq!(n(&c["frames"]), 116);
    assert_eq!(n(&c["crc_failures"]), 2);
    assert_eq!(n(&c["header_rejects"]), 0);
    // A corrupted frame is lost too, as far as the reader can tell.
    assert_eq!(n(&c["frames_lost"]), 4);
    assert_eq!(n(&c["index_gaps"]), 4);
    assert_eq!(n(&c["gap_samples"]), 200);
    assert_eq!(n(&c["index_overlaps"]), 0);
    assert_eq!(n(&c["restarts"]), 1);
    assert_eq!(n(&c["overflow_frames"]), 2);
    assert_eq!(n(&c["clipped_frames"]), 0);
    let frame_bytes = 36 + 50 * 3 * 4 + 4;
    assert_eq!(n(&c["bytes_skipped"]), 2 * 17 + 2 * frame_bytes);
    let size = std::fs::metadata(dir.join("bin.bin")).unwrap().len();
    assert_eq!(n(&c["bytes"]), size);
    assert_eq!(j["format"], "binary");
    assert_eq!(j["board_ids"], serde_json::json!([9]));
    assert_eq!(j["channels"], serde_json::json!([3]));
    assert_eq!(j["sample_rate_hz"], 100.0);
    assert_eq!(n(&j["samples"]), 116 * 50);
    assert_eq!(j["duration_s"], 58.0);
    assert_eq!(n(&j["first_index"]), 0);
    // After the restart before frame 50 the index counts from 0 again.
    assert_eq!(n(&j["last_index"]), 70 * 50 - 1);
    assert_eq!(j["first_time_utc"], "2026-03-01T12:00:00.000000000Z");
    assert_eq!(j["last_time_utc"], "2026-03-01T12:00:59.990000000Z");
}

#[test]
fn clipped_frames_are_flagged_and_counted() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = simulate(tmp.path(), FAULTY);
    let j = inspect_json(&[dir.join("clip.bin").to_str().unwrap()]);
    let clipped = injected(&dir, 1)["clipped_frames"].as_integer().unwrap() as u64;
    assert!(clipped > 10, "the scenario clips: {clipped}");
    assert_eq!(n(&j["counters"]["clipped_frames"]), clipped);
    assert_eq!(j["sample_formats"], serde_json::json!(["i24"]));
}

#[test]
fn ascii_counters_equal_the_injected_faults() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = simulate(tmp.path(), FAULTY);
    let path = dir.join("txt.txt");
    let j = inspect_json(&[
        path.to_str().unwrap(),
        "--format",
        "ascii",
        "--channels",
        "3",
        "--sample-rate",
        "100",
    ]);
    let c = &j["counters"];
    assert_eq!(n(&c["frames"]), 6000 - 3);
    assert_eq!(n(&c["crc_failures"]), 1);
    assert_eq!(n(&c["header_rejects"]), 0);
    assert_eq!(n(&c["index_gaps"]), 3);
    assert_eq!(n(&c["gap_samples"]), 3);
    assert_eq!(n(&c["restarts"]), 1);
    assert_eq!(j["format"], "ascii");
    assert_eq!(j["board_ids"], serde_json::json!([]));
    assert_eq!(j["first_time_utc"], Value::Null);
    assert_eq!(j["duration_s"], 59.97);
}

#[test]
fn text_summary_and_samples_csv() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = simulate(tmp.path(), FAULTY);
    let cap = dir.join("bin.bin");
    let csv = tmp.path().join("samples.csv");
    let o = huddle(&[
        "inspect",
        cap.to_str().unwrap(),
        "--samples",
        csv.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    for want in [
        "format           binary (i32)",
        "board id         9",
        "sample rate      100 Hz",
        "crc failures     2",
        "restarts         1",
        "first sample     0 at 2026-03-01T12:00:00.000000000Z",
    ] {
        assert!(text.contains(want), "missing {want:?} in\n{text}");
    }
    let rows: Vec<String> = std::fs::read_to_string(&csv)
        .unwrap()
        .lines()
        .map(String::from)
        .collect();
    assert_eq!(rows.len(), 116 * 50);
    // Row 0 is sample 0 at the start time; its values are the decoded counts.
    let (_, data) = read_fixture(&dir);
    let first: Vec<&str> = rows[0].split(',').collect();
    assert_eq!(first[0], "0");
    assert_eq!(first[1], "1772366400000000000");
    assert_eq!(
        first[2].parse::<f64>().unwrap(),
        (data[0][0][0] * 1e8).round()
    );
    // Frame 5 was dropped: the rows jump from index 249 to 300.
    assert!(rows[249].starts_with("249,") && rows[250].starts_with("300,"));
    // ASCII samples have no time.
    let csv2 = tmp.path().join("ascii.csv");
    let o = huddle(&[
        "inspect",
        dir.join("txt.txt").to_str().unwrap(),
        "--format",
        "ascii",
        "--samples",
        csv2.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let line = std::fs::read_to_string(&csv2)
        .unwrap()
        .lines()
        .next()
        .unwrap()
        .to_string();
    assert!(line.starts_with("0,,"), "{line}");
}

#[test]
fn files_that_are_not_captures_get_a_clear_error() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = simulate(tmp.path(), FAULTY);
    let run = |args: &[&str]| {
        let mut all = vec!["inspect"];
        all.extend_from_slice(args);
        let o = huddle(&all);
        assert_eq!(o.status.code(), Some(65), "{}", stderr(&o));
        assert!(o.stdout.is_empty(), "no garbage on stdout");
        stderr(&o)
    };
    let config = dir.join("huddle.toml");
    let e = run(&[config.to_str().unwrap()]);
    assert!(e.contains("huddle.toml: no valid binary frame in"), "{e}");
    let txt = dir.join("txt.txt");
    let e = run(&[txt.to_str().unwrap()]);
    assert!(e.contains("try --format ascii --channels 3"), "{e}");
    let e = run(&[
        txt.to_str().unwrap(),
        "--format",
        "ascii",
        "--channels",
        "2",
    ]);
    assert!(e.contains("try --channels 3"), "{e}");
    let bin = dir.join("bin.bin");
    let e = run(&[bin.to_str().unwrap(), "--format", "ascii"]);
    assert!(e.contains("no valid ASCII data line"), "{e}");
    let empty = tmp.path().join("empty.bin");
    std::fs::write(&empty, b"").unwrap();
    assert!(run(&[empty.to_str().unwrap()]).contains("the file is empty"));
    let o = huddle(&["inspect", "/nonexistent.bin"]);
    assert_eq!(o.status.code(), Some(74));
    assert!(
        stderr(&o).contains("/nonexistent.bin: No such file"),
        "{}",
        stderr(&o)
    );
}
