//! Replay throughput and memory: simulates 1 h and 24 h of the bundled
//! scenario (three triaxial sensors at 200 Hz; segment 4096, overlap 0.5,
//! rolling window 180 segments, an update every 60 s), then replays each
//! several times in fresh processes (5 for 1 h, 3 for 24 h) and prints wall
//! time, times real time and peak RSS.
//!
//!     cargo bench --bench replay
//!
//! Each replay runs in a child process of its own so that its peak RSS
//! (VmHWM) is its own, into an empty output directory; its time is the
//! whole process's, from its spawn to its exit, as issue #25 compares.

use std::io::{BufRead, BufReader, Lines, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::time::Instant;

use huddle::driver::replay::{Speed, replay};
use huddle::sim::scenario::Scenario;

mod common;

const RUNS: usize = 5;

fn child(fixture: &Path, out: &Path) {
    // As the binary does, so that the bench measures what a user runs.
    huddle::driver::fixed_mmap_threshold();
    replay(fixture, None, out, Speed::Max).expect("replay");
    println!("{}", common::proc_stat(std::process::id()).2);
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
        // Beside the 1-h replays, the numpy baseline: a warm run of it
        // after each of them.
        let mut numpy = if hours == 1.0 {
            Numpy::start(&fixture)
        } else {
            None
        };
        let mut times = Vec::new();
        let mut rss = 0;
        let mut pairs = Vec::new();
        for _ in 0..runs {
            let (secs, kb) = run_child(&fixture, &tmp.join("out"));
            times.push(secs);
            rss = rss.max(kb);
            if let Some(warm) = numpy.as_mut().and_then(Numpy::run) {
                pairs.push(warm / secs);
            }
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
        if let Some(numpy) = numpy {
            numpy.finish(median, pairs);
        }
    }
    sensors_at_scale(&scenario_path, &tmp);
    let _ = std::fs::remove_dir_all(&tmp);
}

/// One replay of `fixture` in a fresh process: its seconds, from the
/// spawn to the exit (the start-up and the exit are about 5 % of a 1-h
/// replay: until 2026-12-18 the child timed its replay alone), and its
/// peak RSS (kB). It writes into an empty `out`, as a replay into a new
/// `--out` does: the last run's files are removed first, untimed
/// (replacing their 6 MB cost the replay 3-4 ms of the file system's time,
/// no work of its own).
fn run_child(fixture: &Path, out: &Path) -> (f64, u64) {
    let _ = std::fs::remove_dir_all(out);
    let t = Instant::now();
    let run = Command::new(std::env::current_exe().unwrap())
        .args(["child", fixture.to_str().unwrap(), out.to_str().unwrap()])
        .output()
        .expect("child runs");
    let secs = t.elapsed().as_secs_f64();
    assert!(run.status.success(), "the replay failed");
    let text = String::from_utf8_lossy(&run.stdout);
    (secs, text.trim().parse().unwrap_or(0))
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
/// replay, its final estimates checked against huddle's spectra.csv. It
/// runs in a process of its own (`--serve`), a warm run after each of
/// huddle's replays, so that a host whose other tenants come and go moves
/// the two alike (run after all of huddle's, numpy's runs met another
/// host: the ratio went from 3.5x to 6.0x between runs of the bench).
struct Numpy {
    child: Child,
    stdin: Option<ChildStdin>,
    lines: Lines<BufReader<ChildStdout>>,
    first: f64,
}

/// What the bench says when it cannot run the baseline.
const NO_NUMPY: &str =
    "  (no numpy baseline: python3 with numpy is needed for benches/numpy_baseline.py)";

impl Numpy {
    /// Started, its data read and its first (cold) run done; None, said
    /// why, without python3 and numpy.
    fn start(fixture: &Path) -> Option<Self> {
        let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/numpy_baseline.py");
        let spawned = Command::new("python3")
            .arg(&script)
            .arg(fixture)
            .args(["--huddle", env!("CARGO_BIN_EXE_huddle"), "--serve"])
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn();
        let Ok(mut child) = spawned else {
            println!("{NO_NUMPY}");
            return None;
        };
        let mut lines = BufReader::new(child.stdout.take()?).lines();
        let ready = lines.next().and_then(Result::ok);
        let first = ready
            .as_deref()
            .and_then(|l| l.strip_prefix("ready "))
            .and_then(|v| v.trim().parse().ok());
        let Some(first) = first else {
            let _ = child.kill();
            let out = child.wait_with_output().ok();
            let err = out.map(|o| String::from_utf8_lossy(&o.stderr).into_owned());
            match err.filter(|e| e.contains("numpy baseline:")) {
                Some(e) => print!("  {e}"),
                None => println!("{NO_NUMPY}"),
            }
            return None;
        };
        let stdin = child.stdin.take();
        Some(Self {
            child,
            stdin,
            lines,
            first,
        })
    }

    /// One more warm run: its seconds.
    fn run(&mut self) -> Option<f64> {
        writeln!(self.stdin.as_mut()?, "run").ok()?;
        self.lines.next()?.ok()?.trim().parse().ok()
    }

    /// Ends it, and prints its line and the ratios: huddle's median
    /// against numpy's first run, and each replay against the warm run
    /// after it (their median and range).
    fn finish(mut self, huddle_s: f64, mut pairs: Vec<f64>) {
        drop(self.stdin.take());
        let text: Vec<String> = self.lines.by_ref().map_while(Result::ok).collect();
        let out = self.child.wait_with_output();
        for line in &text {
            println!("  {line}");
        }
        if let Ok(o) = &out {
            if !o.status.success() {
                print!("  {}", String::from_utf8_lossy(&o.stderr));
            }
        }
        pairs.sort_by(|a, b| a.partial_cmp(b).unwrap());
        if let (Some(lo), Some(hi)) = (pairs.first(), pairs.last()) {
            println!(
                "  huddle's whole replay (a fresh process each run) is {:.1}x the numpy baseline's core in its first run; paired, each replay against the warm run after it, {:.1}x (median of {}; {lo:.1}x-{hi:.1}x)",
                self.first / huddle_s,
                pairs[pairs.len() / 2],
                pairs.len()
            );
        }
    }
}
