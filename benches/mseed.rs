//! miniSEED replay throughput and memory: simulates the bundled scenario's
//! three triaxial sensors at 100 Hz for 4 h and 24 h, writes them as a
//! Steim-2 SDS archive (as `huddle export` does), then replays the archive
//! with no config, several times in fresh processes: once with 4096-sample
//! segments (the board replay bench's setting) and once with the segment
//! length chosen automatically. Prints wall time, times real time and peak
//! RSS.
//!
//!     cargo bench --bench mseed

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use huddle::driver::replay::{MseedOptions, Speed, plan_mseed, replay_mseed};
use huddle::sim::scenario::Scenario;

mod common;

const RUNS: usize = 3;

fn child(archive: &Path, out: &Path, segment_len: usize) {
    // As the binary does, so that the bench measures what a user runs.
    huddle::driver::fixed_mmap_threshold();
    let t = Instant::now();
    let opts = MseedOptions {
        segment_len: (segment_len > 0).then_some(segment_len),
        ..Default::default()
    };
    let plan = plan_mseed(&[archive.to_owned()], &opts).expect("plan");
    let segment_len = plan.config.spectra.segment_len;
    replay_mseed(plan, out, Speed::Max).expect("replay");
    println!(
        "{} {} {segment_len}",
        t.elapsed().as_secs_f64(),
        common::proc_stat(std::process::id()).2,
    );
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() >= 5 && args[1] == "child" {
        let len = args[4].parse().expect("a segment length");
        return child(Path::new(&args[2]), Path::new(&args[3]), len);
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let scenario_path = root.join("config/scenario.toml");
    let tmp = std::env::temp_dir().join(format!("huddle-bench-mseed-{}", std::process::id()));
    println!(
        "replay of a Steim-2 SDS archive, no config, 3 triaxial sensors at 100 Hz, {} cores",
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!(
        "{:>7} {:>8} {:>9} {:>10} {:>12} {:>12}",
        "record", "segment", "min s", "median s", "x real time", "peak RSS MB"
    );
    for hours in [4.0, 24.0] {
        let mut scenario = Scenario::from_file(&scenario_path).expect("the bundled scenario");
        scenario.duration_s = hours * 3600.0;
        scenario.sample_rate_hz = 100.0;
        scenario.output = None;
        let fixture = tmp.join(format!("{hours}h"));
        huddle::sim::simulate_scenario(&scenario, &scenario_path, &fixture).expect("simulate");
        let config = huddle::source::fixture::load_config(&fixture, None).expect("config");
        let archive = tmp.join(format!("{hours}h-sds"));
        huddle::driver::export::export_fixture(&fixture, &config, &archive).expect("export");
        std::fs::remove_dir_all(&fixture).ok();
        for segment_len in [4096usize, 0] {
            let mut times = Vec::new();
            let (mut rss, mut chosen) = (0u64, 0usize);
            for _ in 0..RUNS {
                let out = Command::new(std::env::current_exe().unwrap())
                    .args([
                        "child",
                        archive.to_str().unwrap(),
                        tmp.join("out").to_str().unwrap(),
                        &segment_len.to_string(),
                    ])
                    .output()
                    .expect("child runs");
                let text = String::from_utf8_lossy(&out.stdout);
                let v: Vec<&str> = text.split_whitespace().collect();
                times.push(v[0].parse::<f64>().expect("child time"));
                rss = rss.max(v[1].parse().unwrap_or(0));
                chosen = v[2].parse().unwrap_or(0);
            }
            times.sort_by(|a, b| a.partial_cmp(b).unwrap());
            let (min, median) = (times[0], times[RUNS / 2]);
            let label = if segment_len == 0 {
                format!("{chosen} auto")
            } else {
                chosen.to_string()
            };
            println!(
                "{:>6}h {:>8} {:>9.3} {:>10.3} {:>12.0} {:>12.1}",
                hours,
                label,
                min,
                median,
                hours * 3600.0 / median,
                rss as f64 / 1024.0
            );
        }
    }
    let _ = std::fs::remove_dir_all(&tmp);
}
