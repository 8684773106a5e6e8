//! Many loggers, one host: 16 simulated field loggers, each of 3 triaxial
//! sensors at 100 Hz, write 512-byte Steim-2 records over DataLink to one
//! ringserver in real time (each record acknowledged, as `huddle run`
//! sends them); a central `huddle run --config-dir` follows all 16 groups
//! over SeedLink. Prints, minute by minute, the central daemon's CPU and
//! memory, in all and per group, and at the end the delay from a sample's
//! time to the estimate record that includes it.
//!
//!     HUDDLE_RINGSERVER=$(.ci/build-ringserver) cargo bench --bench loggers [-- MINUTES]

mod common;

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use common::proc_stat;
use huddle::config::Config;
use huddle::format::mseed::SeedId;
use huddle::sink::datalink::DataLink;
use huddle::sink::sds::SdsArchive;
use rand::{RngExt, SeedableRng};

const LOGGERS: usize = 16;
const SENSORS: usize = 3;
const RATE: f64 = 100.0;
const CHANNELS: [&str; 3] = ["HN1", "HN2", "HNZ"];

fn now_ns() -> i64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .unwrap()
        .as_nanos() as i64
}

fn station(logger: usize, sensor: usize) -> String {
    format!("L{:02}{}", logger + 1, (b'A' + sensor as u8) as char)
}

/// One logger: its sensors feel the same motion plus their own noise; a
/// tenth of a second at a time, stamped with the wall clock, packed as
/// the daemon packs its archive and sent as it fills records.
fn logger(i: usize, server: String, t0: i64, stop: Arc<AtomicBool>) -> Vec<f64> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(i as u64);
    let mut archives: Vec<SdsArchive> = (0..SENSORS)
        .map(|s| {
            let ids = CHANNELS
                .iter()
                .map(|c| {
                    (
                        SeedId::parse(&format!("XX.{}.00.{c}", station(i, s))).unwrap(),
                        true,
                    )
                })
                .collect();
            SdsArchive::with_tap(None, ids, RATE, true).unwrap()
        })
        .collect();
    let mut link = DataLink::connect(&server, Duration::from_secs(10)).expect("ringserver");
    let mut motion = [0.0f64; 3];
    let mut fill_s = Vec::new();
    let step = 10; // samples per tick
    let mut k: i64 = 0;
    while !stop.load(Ordering::Relaxed) {
        let t = t0 + k * 10_000_000;
        let mut blocks: Vec<Vec<f64>> =
            (0..SENSORS).map(|_| Vec::with_capacity(step * 3)).collect();
        for _ in 0..step {
            for m in &mut motion {
                *m = 0.95 * *m + rng.random_range(-1.0..1.0) * 2000.0;
            }
            for (s, block) in blocks.iter_mut().enumerate() {
                for m in motion {
                    let noise = rng.random_range(-1.0..1.0) * 50.0 * (s + 1) as f64;
                    block.push((m + noise).round());
                }
            }
        }
        for (a, block) in archives.iter_mut().zip(&blocks) {
            a.push(t, block, false).unwrap();
            for r in a.take_packed() {
                link.write(&r.id, r.start_ns, r.last_ns, &r.bytes).unwrap();
                fill_s.push((now_ns() - r.start_ns) as f64 / 1e9);
            }
        }
        k += step as i64;
        let due = t0 + k * 10_000_000;
        let wait = due - now_ns();
        if wait > 0 {
            std::thread::sleep(Duration::from_nanos(wait as u64));
        }
    }
    fill_s
}

fn ringserver(dir: &Path) -> (Child, u16) {
    let bin = std::env::var("HUDDLE_RINGSERVER")
        .expect("HUDDLE_RINGSERVER: the ringserver binary (.ci/build-ringserver prints it)");
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    std::fs::create_dir_all(dir.join("ring")).unwrap();
    let child = Command::new(bin)
        .args([
            "-Rd",
            dir.join("ring").to_str().unwrap(),
            "-Rs",
            "200000000",
        ])
        .args(["-L", &port.to_string()])
        .env("RS_WRITE_IP", "127.0.0.1/8")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        std::thread::sleep(Duration::from_millis(50));
    }
    (child, port)
}

fn group_configs(dir: &Path, server: &str) -> Vec<PathBuf> {
    let groups = dir.join("groups");
    std::fs::create_dir_all(&groups).unwrap();
    let mut outs = Vec::new();
    for i in 0..LOGGERS {
        let sensors: String = (0..SENSORS)
            .map(|s| {
                format!(
                    "[[sensor]]\nname = \"{}\"\nid = \"XX.{}.00\"\nformat = \"seedlink\"\nserver = \"{server}\"\nstart = \"now\"\nchannels = [\"HN1\", \"HN2\", \"HNZ\"]\n",
                    station(i, s),
                    station(i, s)
                )
            })
            .collect();
        let out = dir.join(format!("out/g{:02}", i + 1));
        let text = format!(
            "name = \"logger {}\"\nsample_rate_hz = {RATE}\nalign = \"time\"\n{sensors}\n[spectra]\nsegment_len = 1024\naverage_segments = 60\nupdate_every_s = 10.0\n[output]\ndir = \"{}\"\nbands_hz = [[0.5, 5.0], [5.0, 20.0]]\nhistory_every_s = 0\n[daemon]\nstate_dir = \"{}\"\nrecord_dir = \"{}\"\n",
            i + 1,
            out.display(),
            dir.join("state").display(),
            dir.join("rec").display()
        );
        Config::parse(&text, &groups.join(format!("g{:02}.toml", i + 1))).unwrap();
        std::fs::write(groups.join(format!("g{:02}.toml", i + 1)), text).unwrap();
        outs.push(out);
    }
    outs
}

fn percentile(v: &mut [f64], p: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(((v.len() as f64 - 1.0) * p).round() as usize)
        .copied()
        .unwrap_or(f64::NAN)
}

fn main() {
    let minutes: f64 = std::env::args()
        .skip(1)
        .find_map(|m| m.parse().ok())
        .unwrap_or(5.0);
    let tmp = std::env::temp_dir().join(format!("huddle-bench-loggers-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let (mut rs, port) = ringserver(&tmp.join("rs"));
    let server = format!("127.0.0.1:{port}");
    let outs = group_configs(&tmp, &server);
    let mut central = Command::new(env!("CARGO_BIN_EXE_huddle"))
        .args(["run", "--config-dir", tmp.join("groups").to_str().unwrap()])
        .env("RUST_LOG", "warn")
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(tmp.join("central.log")).unwrap())
        .spawn()
        .unwrap();
    let pid = central.id();
    std::thread::sleep(Duration::from_secs(2));
    let (_, rss_idle, _) = proc_stat(pid);
    let stop = Arc::new(AtomicBool::new(false));
    let t0 = (now_ns() / 10_000_000 + 10) * 10_000_000;
    let loggers: Vec<_> = (0..LOGGERS)
        .map(|i| {
            let (server, stop) = (server.clone(), Arc::clone(&stop));
            std::thread::spawn(move || logger(i, server, t0, stop))
        })
        .collect();
    println!(
        "{LOGGERS} loggers x {SENSORS} triaxial sensors at {RATE} Hz -> DataLink -> ringserver -> SeedLink -> huddle run --config-dir ({LOGGERS} groups), {minutes} min, {} cores",
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!(
        "{:>6} {:>14} {:>10} {:>10} {:>12} {:>14}",
        "minute", "CPU % of core", "per group", "RSS MB", "per group MB", "ringserver CPU%"
    );
    let start = Instant::now();
    let (mut last_cpu, mut last_rs, mut last_t) =
        (proc_stat(pid).0, proc_stat(rs.id()).0, Instant::now());
    let mut shown: Vec<Option<String>> = vec![None; LOGGERS];
    let mut delays = Vec::new();
    let mut minute = 0;
    while start.elapsed().as_secs_f64() < minutes * 60.0 {
        std::thread::sleep(Duration::from_millis(100));
        // A new record of a group: how long after its last sample it came.
        for (g, out) in outs.iter().enumerate() {
            let Ok(text) = std::fs::read_to_string(out.join("latest.json")) else {
                continue;
            };
            let Ok(v) = serde_json::from_str::<serde_json::Value>(&text) else {
                continue;
            };
            let Some(end) = v["window_end"].as_str().map(str::to_string) else {
                continue;
            };
            if shown[g].as_ref() != Some(&end) {
                if shown[g].is_some() && start.elapsed() > Duration::from_secs(60) {
                    let t = huddle::time::parse_time_ns(&end).unwrap();
                    delays.push((now_ns() - t) as f64 / 1e9);
                }
                shown[g] = Some(end);
            }
        }
        if start.elapsed().as_secs_f64() >= (minute + 1) as f64 * 60.0 {
            minute += 1;
            let (cpu, rss, _) = proc_stat(pid);
            let rs_cpu = proc_stat(rs.id()).0;
            let dt = last_t.elapsed().as_secs_f64();
            let pct = 100.0 * (cpu - last_cpu) / dt;
            println!(
                "{minute:>6} {pct:>14.2} {:>10.3} {:>10.1} {:>12.2} {:>14.2}",
                pct / LOGGERS as f64,
                rss as f64 / 1024.0,
                (rss - rss_idle) as f64 / 1024.0 / LOGGERS as f64,
                100.0 * (rs_cpu - last_rs) / dt
            );
            (last_cpu, last_rs, last_t) = (cpu, rs_cpu, Instant::now());
        }
    }
    stop.store(true, Ordering::Relaxed);
    let mut fill: Vec<f64> = loggers
        .into_iter()
        .flat_map(|l| l.join().unwrap())
        .collect();
    let (cpu, rss, hwm) = proc_stat(pid);
    let total = start.elapsed().as_secs_f64();
    println!(
        "overall: {:.2} % of one core ({:.3} % per group); RSS {:.1} MB, peak {:.1} MB, {:.1} MB before any data ({:.2} MB per group above that)",
        100.0 * cpu / total,
        100.0 * cpu / total / LOGGERS as f64,
        rss as f64 / 1024.0,
        hwm as f64 / 1024.0,
        rss_idle as f64 / 1024.0,
        (hwm - rss_idle) as f64 / 1024.0 / LOGGERS as f64
    );
    println!(
        "a sample's record leaves its logger {:.1} s (median), {:.1} s (95 %) after the sample's time: the time a 512-byte record takes to fill",
        percentile(&mut fill, 0.5),
        percentile(&mut fill, 0.95)
    );
    println!(
        "an estimate record appears {:.1} s (median), {:.1} s (95 %), {:.1} s (max) after its last sample's time ({} records; updates every 10 s of data)",
        percentile(&mut delays, 0.5),
        percentile(&mut delays, 0.95),
        percentile(&mut delays, 1.0),
        delays.len()
    );
    let _ = nix::sys::signal::kill(
        nix::unistd::Pid::from_raw(pid as i32),
        nix::sys::signal::Signal::SIGTERM,
    );
    let _ = central.wait();
    let _ = rs.kill();
    let _ = rs.wait();
    let log = std::fs::read_to_string(tmp.join("central.log")).unwrap_or_default();
    let warnings = log
        .lines()
        .filter(|l| l.contains("WARN") || l.contains("ERROR"))
        .count();
    println!("central log: {warnings} warnings or errors");
    let _ = std::fs::remove_dir_all(&tmp);
}
