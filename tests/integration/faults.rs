//! Regression tests of the faults a hostile review found (crashes, hangs,
//! lost or poisoned estimates, unsafe defaults), each through the binary
//! or the library as the review reached it.

use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};

use crate::common::*;

fn demo() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/fixtures/demo"))
}

#[test]
fn usage_mistakes_exit_64() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let o = huddle(&["replay", demo().to_str().unwrap(), "--speed", "fast"]);
    assert_eq!(o.status.code(), Some(64), "{}", stderr(&o));
    let dir = tmp.path().to_str().unwrap();
    for args in [
        vec!["plot", dir, "--smooth", "x"],
        vec!["plot", dir, "--smooth", "-1/3"],
        vec!["plot", dir, "--height", "30"],
        vec!["plot", dir, "--width", "60000", "--height", "60000"],
        vec!["replay"],
        vec!["no-such-command"],
    ] {
        let o = huddle(&args);
        assert_eq!(o.status.code(), Some(64), "{args:?}: {}", stderr(&o));
    }
    assert!(!out.exists());
    assert_eq!(huddle(&["--help"]).status.code(), Some(0));
}

#[test]
fn no_command_overwrites_its_input() {
    let tmp = tempfile::tempdir().unwrap();
    let capture = tmp.path().join("s1.bin");
    std::fs::copy(demo().join("s1.bin"), &capture).unwrap();
    let before = std::fs::read(&capture).unwrap();
    let o = huddle(&[
        "inspect",
        capture.to_str().unwrap(),
        "--samples",
        capture.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(64), "{}", stderr(&o));
    assert!(stderr(&o).contains("input"), "{}", stderr(&o));
    assert_eq!(std::fs::read(&capture).unwrap(), before);
    // The same file by another path.
    let other = tmp.path().join(".").join("s1.bin");
    let o = huddle(&[
        "inspect",
        capture.to_str().unwrap(),
        "--samples",
        other.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(64));
    assert_eq!(std::fs::read(&capture).unwrap(), before);
}

#[test]
fn replay_without_out_writes_under_huddle_out_not_the_configs_output_dir() {
    let tmp = tempfile::tempdir().unwrap();
    let fixture = tmp.path().join("rec");
    std::fs::create_dir(&fixture).unwrap();
    for f in ["s1.bin", "s2.bin", "s3.bin"] {
        std::fs::copy(demo().join(f), fixture.join(f)).unwrap();
    }
    // The recording's config points at a live daemon's output directory.
    let live = tmp.path().join("live");
    std::fs::create_dir(&live).unwrap();
    std::fs::write(live.join("estimates.jsonl"), "{\"live\":true}\n").unwrap();
    let config = std::fs::read_to_string(demo().join("huddle.toml"))
        .unwrap()
        .replace(
            "dir = \"/var/lib/huddle\"",
            &format!("dir = {:?}", live.to_str().unwrap()),
        );
    assert!(config.contains(live.to_str().unwrap()));
    std::fs::write(fixture.join("huddle.toml"), config).unwrap();
    let cwd = tmp.path().join("cwd");
    std::fs::create_dir(&cwd).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_huddle"))
        .args(["replay", fixture.to_str().unwrap()])
        .current_dir(&cwd)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("huddle-out/rec"), "{}", stdout(&o));
    assert!(cwd.join("huddle-out/rec/estimates.jsonl").exists());
    assert_eq!(
        std::fs::read_to_string(live.join("estimates.jsonl")).unwrap(),
        "{\"live\":true}\n"
    );
}

#[test]
fn a_closed_pipe_ends_a_command_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_huddle"))
        .args([
            "inspect",
            demo().join("s1.bin").to_str().unwrap(),
            "--samples",
            "/dev/stdout",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 64];
    child
        .stdout
        .as_mut()
        .unwrap()
        .read_exact(&mut first)
        .unwrap();
    drop(child.stdout.take());
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    child.wait().unwrap();
    assert!(!err.contains("panicked"), "{err}");
}

/// Three triaxial f32 boards at 100 Hz for 20 minutes; `faults` is the
/// `[sensor.faults]` body of the second.
fn boards(faults: &str, align: &str, format: &str) -> String {
    let mut s = format!(
        r#"
seed = 5
duration_s = 1200.0
sample_rate_hz = 100.0
align = "{align}"
[motion]
background_psd = [1e-10, 1e-10, 1e-10]
background_band_hz = [0.5, 30.0]
[spectra]
segment_len = 512
average_segments = 50
update_every_s = 60.0
[output]
bands_hz = [[1.0, 10.0]]
history_every_s = 0
"#
    );
    for i in 1..=3 {
        s += &format!(
            r#"
[[sensor]]
name = "s{i}"
channels = ["x", "y", "z"]
counts_per_unit = 1.0e9
unit = "m/s^2"
format = "{format}"
sample_format = "f32"
noise_psd = 1e-13
"#
        );
        if i == 2 && !faults.is_empty() {
            s += &format!("[sensor.faults]\n{faults}\n");
        }
    }
    s
}

struct Faulted {
    records: Vec<serde_json::Value>,
}

impl Faulted {
    fn run(tmp: &Path, name: &str, scenario: &str) -> Faulted {
        let dir = simulate(&tmp.join(name), scenario);
        let (_, records) = replay(&dir, &tmp.join(name).join("out"));
        Faulted { records }
    }
    fn last(&self) -> &serde_json::Value {
        self.records.last().unwrap()
    }
    /// The second board's alignment figures in the final record.
    fn alignment(&self, key: &str) -> u64 {
        self.last()["health"][1]["alignment"][key].as_u64().unwrap()
    }
    /// Estimates went on to the end: the last rolling record covers the
    /// last 100 s with a nearly full window.
    fn assert_estimates_to_the_end(&self) {
        let rolling = &self.records[self.records.len() - 2];
        let end = rolling["window_end_s"].as_f64().unwrap();
        assert!(end > 1100.0, "the last rolling record ends at {end} s");
        assert!(rolling["segments"].as_u64().unwrap() >= 40);
    }

    fn band(&self, record: usize, ch: usize, key: &str) -> f64 {
        let b = &self.records[record]["channels"][ch]["bands"][0];
        match key {
            "psd" => b["psd_db"].as_f64().unwrap(),
            m => b[m]["noise_db"].as_f64().unwrap(),
        }
    }
}

#[test]
fn a_frame_stamped_a_day_ahead_costs_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let clean = Faulted::run(tmp.path(), "clean", &boards("", "time", "binary"));
    let odd = Faulted::run(
        tmp.path(),
        "odd",
        &boards("misstamp_frames = [500]", "time", "binary"),
    );
    assert_eq!(odd.alignment("time_jumps"), 1);
    assert_eq!(odd.alignment("misstamped_samples"), 100);
    assert_eq!(odd.records.len(), clean.records.len());
    assert_eq!(odd.last()["segments"], clean.last()["segments"]);
    // Put back where its sample count says: the same data, the same numbers.
    for ch in 0..9 {
        assert!(
            (odd.band(odd.records.len() - 1, ch, "multi_axis")
                - clean.band(clean.records.len() - 1, ch, "multi_axis"))
            .abs()
                < 1e-9
        );
    }
}

#[test]
fn a_clock_that_jumps_and_stays_is_believed_after_three_frames() {
    let tmp = tempfile::tempdir().unwrap();
    let run = Faulted::run(
        tmp.path(),
        "step",
        &boards(
            "time_step_before_frames = [600]\ntime_step_s = 30.0",
            "time",
            "binary",
        ),
    );
    assert_eq!(run.alignment("time_jumps"), 1);
    assert_eq!(run.alignment("reanchors"), 1);
    assert_eq!(run.alignment("unplaced_samples"), 0);
    run.assert_estimates_to_the_end();
}

#[test]
fn non_finite_samples_are_a_gap_and_poison_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let run = Faulted::run(
        tmp.path(),
        "nan",
        &boards("nonfinite_frames = [100, 700]", "time", "binary"),
    );
    assert_eq!(run.alignment("nonfinite_samples"), 2);
    for r in [run.records.len() - 2, run.records.len() - 1] {
        for ch in 0..9 {
            assert!(
                run.band(r, ch, "multi_axis").is_finite(),
                "record {r} channel {ch}"
            );
        }
    }
    // The gap is the one board's: its segments, not the others'.
    let missing: u64 = (0..3)
        .map(|i| {
            run.last()["health"][i]["segments_missing"]
                .as_u64()
                .unwrap()
        })
        .sum();
    assert!(missing >= 2, "{}", run.last()["health"]);
}

#[test]
fn a_huge_spike_leaves_no_trace_once_it_leaves_the_window() {
    let tmp = tempfile::tempdir().unwrap();
    let clean = Faulted::run(tmp.path(), "clean", &boards("", "time", "binary"));
    for spike in ["1e20", "3e38"] {
        let run = Faulted::run(
            tmp.path(),
            spike,
            &boards(
                &format!("spike_frames = [100]\nspike_counts = {spike}"),
                "time",
                "binary",
            ),
        );
        // The window is 50 segments (128 s); the spike was at 100 s.
        let r = run.records.len() - 2;
        assert!(run.records[r]["window_start_s"].as_f64().unwrap() > 110.0);
        for ch in 0..9 {
            for key in ["psd", "multi_axis", "three_channel"] {
                let (a, b) = (run.band(r, ch, key), clean.band(r, ch, key));
                assert!(
                    (a - b).abs() < 1e-8,
                    "spike {spike} channel {ch} {key}: {a} vs {b}"
                );
            }
        }
    }
}

#[test]
fn a_board_restart_under_index_alignment_costs_only_its_gap() {
    let tmp = tempfile::tempdir().unwrap();
    let run = Faulted::run(
        tmp.path(),
        "reset",
        &boards("restart_before_frames = [40000]", "index", "ascii"),
    );
    assert_eq!(run.alignment("reanchors"), 1);
    run.assert_estimates_to_the_end();
}

#[test]
fn a_board_with_the_wrong_channel_count_is_left_out_and_the_others_go_on() {
    let tmp = tempfile::tempdir().unwrap();
    let mut scenario = boards("", "time", "binary");
    scenario += "\n[[sensor]]\nname = \"s4\"\nchannels = [\"x\", \"y\", \"z\"]\ncounts_per_unit = 1.0e9\nunit = \"m/s^2\"\nformat = \"binary\"\nsample_format = \"f32\"\nnoise_psd = 1e-13\n";
    let dir = simulate(&tmp.path().join("four"), &scenario);
    // The config says two channels; the board sends three.
    let config = std::fs::read_to_string(dir.join("huddle.toml")).unwrap();
    let at = config.find("name = \"s4\"").unwrap();
    let (head, tail) = config.split_at(at);
    let tail = tail.replacen(
        "channels = [\"x\", \"y\", \"z\"]",
        "channels = [\"x\", \"y\"]",
        1,
    );
    let tail = tail.replacen(
        "counts_per_unit = [1000000000.0, 1000000000.0, 1000000000.0]",
        "counts_per_unit = 1000000000.0",
        1,
    );
    std::fs::write(dir.join("huddle.toml"), format!("{head}{tail}")).unwrap();
    let out = tmp.path().join("out");
    let o = replay_ok(&dir, &out, &[]);
    assert!(
        stderr(&o).contains("s4") && stderr(&o).contains("left out"),
        "{}",
        stderr(&o)
    );
    let text = std::fs::read_to_string(out.join("estimates.jsonl")).unwrap();
    let last: serde_json::Value = serde_json::from_str(text.lines().last().unwrap()).unwrap();
    assert_eq!(last["excluded"][0]["sensor"], "s4");
    assert_eq!(last["channels"].as_array().unwrap().len(), 9);
    assert!(
        last["segments"].as_u64().unwrap() > 400,
        "{}",
        last["segments"]
    );
    for ch in last["channels"].as_array().unwrap() {
        assert!(
            ch["bands"][0]["multi_axis"]["noise_db"].as_f64().is_some(),
            "{}",
            ch["id"]
        );
    }
}
