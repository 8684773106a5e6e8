//! The daemon's cost on a field logger: three triaxial boards at 1 kHz
//! through pseudo-terminals, in real time, for ten minutes (or the minutes
//! given); prints the daemon's CPU use and RSS minute by minute.
//!
//!     cargo build --release && cargo bench --bench daemon [-- MINUTES [--speed X] [--segment N [--every-bin | --to-50]]]
//!
//! `--speed X` sends X seconds of data per second (so that a long window
//! fills within the run); `--segment N` uses N-sample segments, a
//! one-hour window and bands up to 50 Hz, the footprint case of a small
//! logger, with spectra.csv on its default grid; `--every-bin` keeps every
//! bin (`output.spectra_step = 1`), `--to-50` only those to the bands' top
//! (`output.spectra_max_hz = 50`).

mod common;

use std::fs::File;
use std::io::Write;
use std::os::fd::OwnedFd;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::proc_stat;
use huddle::sim::scenario::Scenario;

fn pty(link: &Path) -> (File, OwnedFd) {
    use nix::sys::termios::{SetArg, cfmakeraw, tcgetattr, tcsetattr};
    let p = nix::pty::openpty(None, None).unwrap();
    for fd in [&p.master, &p.slave] {
        nix::fcntl::fcntl(
            fd,
            nix::fcntl::FcntlArg::F_SETFD(nix::fcntl::FdFlag::FD_CLOEXEC),
        )
        .unwrap();
    }
    let mut t = tcgetattr(&p.slave).unwrap();
    cfmakeraw(&mut t);
    tcsetattr(&p.slave, SetArg::TCSANOW, &t).unwrap();
    let _ = std::fs::remove_file(link);
    std::os::unix::fs::symlink(nix::unistd::ttyname(&p.slave).unwrap(), link).unwrap();
    (File::from(p.master), p.slave)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let flag = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
            .and_then(|v| v.parse::<f64>().ok())
    };
    let minutes: f64 = args.get(1).and_then(|m| m.parse().ok()).unwrap_or(10.0);
    let speed = flag("--speed").unwrap_or(1.0);
    let segment = flag("--segment").map(|n| n as usize);
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let tmp = std::env::temp_dir().join(format!("huddle-bench-daemon-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let scenario_path = root.join("config/scenario.toml");
    let mut scenario = Scenario::from_file(&scenario_path).unwrap();
    scenario.duration_s = minutes * 60.0 * speed;
    scenario.sample_rate_hz = 1000.0;
    scenario.output = None;
    let fixture = tmp.join("fixture");
    huddle::sim::simulate_scenario(&scenario, &scenario_path, &fixture).unwrap();
    let mut config = huddle::config::Config::from_file(&fixture.join("huddle.toml")).unwrap();
    let mut boards = Vec::new();
    let mut captures = Vec::new();
    for s in &mut config.sensor {
        captures.push(std::fs::read(huddle::source::fixture::capture_path(&fixture, s)).unwrap());
        let link = tmp.join(format!("tty-{}", s.name));
        boards.push(pty(&link));
        s.port = Some(link.to_string_lossy().into_owned());
    }
    if let Some(n) = segment {
        config.spectra.segment_len = n;
        let step_s = n as f64 * (1.0 - config.spectra.overlap) / 1000.0;
        config.spectra.average_segments = (3600.0 / step_s).round() as usize;
        // The footprint bench's case: the scenario's bands, up to 50 Hz.
        config.output.bands_hz = vec![[0.1, 1.0], [1.0, 10.0], [10.0, 50.0]];
        if args.iter().any(|a| a == "--every-bin") {
            config.output.spectra_step = Some(1);
        }
        if args.iter().any(|a| a == "--to-50") {
            config.output.spectra_max_hz = Some(50.0);
        }
    }
    config.output.dir = tmp.join("out");
    config.daemon.record_dir = tmp.join("rec");
    std::fs::write(tmp.join("huddle.toml"), config.to_toml()).unwrap();
    // This runs from target/release/deps/; the binary is in target/release/.
    let exe = std::env::current_exe().unwrap();
    let huddle = exe.parent().unwrap().parent().unwrap().join("huddle");
    let mut child = Command::new(&huddle)
        .args(["run", "--config", tmp.join("huddle.toml").to_str().unwrap()])
        .stderr(Stdio::null())
        .spawn()
        .expect("target/release/huddle: run `cargo build --release` first");
    let pid = child.id();
    println!(
        "3 triaxial boards at 1 kHz through ptys, {minutes} min at {speed}x real time, segments of {}, a window of {} segments, spectra to {}, {} rows, {} cores",
        config.spectra.segment_len,
        config.spectra.average_segments,
        config
            .output
            .spectra_max_hz
            .map_or("Nyquist".into(), |f| format!("{f} Hz")),
        huddle::pipeline::plan::spectra_grid(&config).len(),
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!("{:>6} {:>14} {:>10}", "minute", "CPU % of core", "RSS MB");
    // Real time: each board sends a tenth of a second of data ten times a second.
    let step = Duration::from_millis(100);
    let pieces = (minutes * 600.0) as usize;
    let start = Instant::now();
    let (mut last_cpu, mut last_t) = (proc_stat(pid).0, Instant::now());
    for k in 0..pieces {
        for (i, (master, _)) in boards.iter_mut().enumerate() {
            let c = &captures[i];
            master
                .write_all(&c[c.len() * k / pieces..c.len() * (k + 1) / pieces])
                .unwrap();
        }
        if (k + 1) % 600 == 0 {
            let (cpu, rss, _) = proc_stat(pid);
            let dt = last_t.elapsed().as_secs_f64();
            println!(
                "{:>6} {:>14.2} {:>10.1}",
                (k + 1) / 600,
                100.0 * (cpu - last_cpu) / dt,
                rss as f64 / 1024.0
            );
            (last_cpu, last_t) = (cpu, Instant::now());
        }
        let due = start + step * (k as u32 + 1);
        if let Some(wait) = due.checked_duration_since(Instant::now()) {
            std::thread::sleep(wait);
        }
    }
    let (cpu, rss, peak) = proc_stat(pid);
    let total = start.elapsed().as_secs_f64();
    println!(
        "overall: {:.2} % of one core, RSS {:.1} MB, peak {:.1} MB",
        100.0 * cpu / total,
        rss as f64 / 1024.0,
        peak as f64 / 1024.0
    );
    let _ = nix::sys::signal::kill(
        nix::unistd::Pid::from_raw(pid as i32),
        nix::sys::signal::Signal::SIGTERM,
    );
    let _ = child.wait();
    let _ = std::fs::remove_dir_all(&tmp);
}
