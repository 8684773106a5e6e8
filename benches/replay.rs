//! Replay throughput and memory: simulates 1 h and 24 h of the bundled
//! scenario (three triaxial sensors at 200 Hz; segment 4096, overlap 0.5,
//! rolling window 180 segments, an update every 60 s), then replays each
//! several times in fresh processes (5 for 1 h, 3 for 24 h) and prints wall
//! time, times real time and peak RSS.
//!
//!     cargo bench --bench replay
//!
//! Each replay runs in a child process of its own so that its peak RSS
//! (VmHWM) is its own, into an empty output directory.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use huddle::driver::replay::{Speed, replay};
use huddle::sim::scenario::Scenario;

const RUNS: usize = 5;

fn peak_rss_kb() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(0)
}

fn child(fixture: &Path, out: &Path) {
    let t = Instant::now();
    replay(fixture, None, out, Speed::Max).expect("replay");
    println!("{} {}", t.elapsed().as_secs_f64(), peak_rss_kb());
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() >= 4 && args[1] == "child" {
        return child(Path::new(&args[2]), Path::new(&args[3]));
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let scenario_path = root.join("config/scenario.toml");
    let tmp = std::env::temp_dir().join(format!("huddle-bench-{}", std::process::id()));
    println!(
        "replay --speed max, 3 triaxial sensors at 200 Hz, {} cores",
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!(
        "{:>8} {:>10} {:>10} {:>12} {:>12}",
        "record", "min s", "median s", "x real time", "peak RSS MB"
    );
    for (hours, runs) in [(1.0, RUNS), (24.0, 3)] {
        let mut scenario = Scenario::from_file(&scenario_path).expect("the bundled scenario");
        scenario.duration_s = hours * 3600.0;
        // The default summary bands, as a fresh config would have them.
        scenario.output = None;
        let fixture: PathBuf = tmp.join(format!("{hours}h"));
        huddle::sim::simulate_scenario(&scenario, &scenario_path, &fixture).expect("simulate");
        let mut times = Vec::new();
        let mut rss = 0;
        for _ in 0..runs {
            let (secs, kb) = run_child(&fixture, &tmp.join("out"));
            times.push(secs);
            rss = rss.max(kb);
        }
        times.sort_by(|a, b| a.partial_cmp(b).unwrap());
        let (min, median) = (times[0], times[runs / 2]);
        println!(
            "{:>7}h {:>10.3} {:>10.3} {:>12.0} {:>12.1}",
            hours,
            min,
            median,
            hours * 3600.0 / median,
            rss as f64 / 1024.0
        );
        if hours == 1.0 {
            numpy_beside(&fixture, median);
        }
    }
    sensors_at_scale(&scenario_path, &tmp);
    let _ = std::fs::remove_dir_all(&tmp);
}

/// One replay of `fixture` in a fresh process: its seconds and peak RSS
/// (kB). It writes into an empty `out`, as a replay into a new `--out`
/// does: the last run's files are removed first, untimed (replacing their
/// 6 MB cost the replay 3-4 ms of the file system's time, no work of its
/// own).
fn run_child(fixture: &Path, out: &Path) -> (f64, u64) {
    let _ = std::fs::remove_dir_all(out);
    let run = Command::new(std::env::current_exe().unwrap())
        .args(["child", fixture.to_str().unwrap(), out.to_str().unwrap()])
        .output()
        .expect("child runs");
    let text = String::from_utf8_lossy(&run.stdout);
    let mut it = text.split_whitespace();
    let secs = it.next().and_then(|v| v.parse().ok()).expect("child time");
    (secs, it.next().and_then(|v| v.parse().ok()).unwrap_or(0))
}

/// 3 and 8 triaxial sensors, 1 h each, replayed in turn (paired: one
/// 3-sensor run, then one 8-sensor run, five times), so that a drifting
/// host moves both alike: the medians and their ratio. Sensors 4 to 8 are
/// copies of the third, each turned and with noise of its own.
fn sensors_at_scale(scenario_path: &Path, tmp: &Path) {
    let mut fixtures = Vec::new();
    for sensors in [3usize, 8] {
        let mut scenario = Scenario::from_file(scenario_path).expect("the bundled scenario");
        scenario.duration_s = 3600.0;
        scenario.output = None;
        let third = scenario.sensor[2].clone();
        for n in 4..=sensors {
            let mut s = third.clone();
            s.name = format!("s{n}");
            s.port = Some(format!("/dev/ttyUSB{}", n - 1));
            s.board_id = Some(n as u8);
            s.orientation_deg = [n as f64 * 0.7 - 3.0, 0.3, -0.2];
            s.noise_psd = huddle::config::OneOrMany(vec![n as f64 * 1e-15]);
            scenario.sensor.push(s);
        }
        let fixture = tmp.join(format!("sensors-{sensors}"));
        huddle::sim::simulate_scenario(&scenario, scenario_path, &fixture).expect("simulate");
        fixtures.push((sensors, fixture));
    }
    let mut times: Vec<Vec<f64>> = vec![Vec::new(); fixtures.len()];
    for _ in 0..RUNS {
        for ((_, fixture), t) in fixtures.iter().zip(&mut times) {
            t.push(run_child(fixture, &tmp.join("out")).0);
        }
    }
    let median = |t: &mut Vec<f64>| {
        t.sort_by(|a, b| a.partial_cmp(b).unwrap());
        t[t.len() / 2]
    };
    let (m3, m8) = (median(&mut times[0]), median(&mut times[1]));
    println!(
        "sensors at scale, 1 h at 200 Hz, {RUNS} paired runs: 3 sensors {m3:.3} s, 8 sensors {m8:.3} s (median), 8 / 3 = {:.1}x (channels^2 alone: {:.1}x)",
        m8 / m3,
        (24.0f64 / 9.0).powi(2)
    );
}

/// The batched numpy baseline (benches/numpy_baseline.py) on the same
/// fixture, in the same run, when python3 has numpy: the same work as the
/// replay, its final estimates checked against huddle's spectra.csv.
fn numpy_beside(fixture: &Path, huddle_s: f64) {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/numpy_baseline.py");
    let out = Command::new("python3")
        .arg(&script)
        .arg(fixture)
        .args(["--huddle", env!("CARGO_BIN_EXE_huddle")])
        .output();
    match out {
        Ok(o) if o.status.success() => {
            let text = String::from_utf8_lossy(&o.stdout);
            // The seconds after `key` in the script's line.
            let after = |key: &str| {
                let at = text.find(key)? + key.len();
                text[at..].split_whitespace().next()?.parse::<f64>().ok()
            };
            print!("  {}", text);
            if let (Some(first), Some(warm)) = (after("first run "), after("then ")) {
                println!(
                    "  huddle's whole replay (a fresh process each run) is {:.1}x the numpy baseline's core in its first run, {:.1}x in its later ones",
                    first / huddle_s,
                    warm / huddle_s
                );
            }
        }
        Ok(o) if String::from_utf8_lossy(&o.stderr).contains("numpy baseline:") => {
            print!("  {}", String::from_utf8_lossy(&o.stderr))
        }
        _ => println!(
            "  (no numpy baseline: python3 with numpy is needed for benches/numpy_baseline.py)"
        ),
    }
}
