//! The daemon's cost on a field logger: three triaxial boards at 1 kHz
//! through pseudo-terminals, in real time, for ten minutes (or the minutes
//! given); prints the daemon's CPU use and RSS minute by minute.
//!
//!     cargo build --release && cargo bench --bench daemon [-- MINUTES [--speed X] [--segment N [--every-bin | --to-50 | --to-100 [--in-memory]]] [--web]]
//!
//! `--web` runs two daemons side by side on the same data, paired on a
//! drifting host: one without the web view, one with `daemon.http` and a
//! browser attached (the page's event stream, its live part fetched at
//! each event, as the page's script does, and /metrics scraped every 15 s
//! as Prometheus does); it prints both, and the difference.
//!
//! `--speed X` sends X seconds of data per second (so that a long window
//! fills within the run); `--segment N` uses N-sample segments, a
//! one-hour window and bands up to 50 Hz, the footprint case of a small
//! logger, with spectra.csv on its default grid; `--every-bin` keeps every
//! bin (`output.spectra_step = 1`), `--to-50` only those to the bands' top
//! (`output.spectra_max_hz = 50`); `--to-100` takes the bands to 100 Hz,
//! where the window keeps its samples on disk (`--in-memory`: copies of
//! its transforms in memory, `spectra.window_store = "memory"`).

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
    let captures: Vec<Vec<u8>> = config
        .sensor
        .iter()
        .map(|s| std::fs::read(huddle::source::fixture::capture_path(&fixture, s)).unwrap())
        .collect();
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
        // Issue #25's case: bands to 100 Hz, where the window's copies
        // would be 104 MB; by default its samples go on disk.
        if args.iter().any(|a| a == "--to-100") {
            config.output.bands_hz[2] = [10.0, 100.0];
        }
        if args.iter().any(|a| a == "--in-memory") {
            config.spectra.window_store = huddle::config::WindowStore::Memory;
        }
    }
    let web = args.iter().any(|a| a == "--web");
    let runs: &[bool] = if web { &[false, true] } else { &[false] };
    let mut daemons = Vec::new();
    for &with_web in runs {
        let dir = tmp.join(if with_web { "web" } else { "plain" });
        std::fs::create_dir_all(&dir).unwrap();
        let mut config = config.clone();
        let mut boards = Vec::new();
        for s in &mut config.sensor {
            let link = dir.join(format!("tty-{}", s.name));
            boards.push(pty(&link));
            s.port = Some(link.to_string_lossy().into_owned());
        }
        config.output.dir = dir.join("out");
        config.daemon.record_dir = dir.join("rec");
        let port = with_web.then(|| {
            let l = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
            l.local_addr().unwrap().port()
        });
        config.daemon.http = port.map(|p| std::net::SocketAddr::from(([127, 0, 0, 1], p)));
        std::fs::write(dir.join("huddle.toml"), config.to_toml()).unwrap();
        // This runs from target/release/deps/; the binary is in target/release/.
        let exe = std::env::current_exe().unwrap();
        let huddle = exe.parent().unwrap().parent().unwrap().join("huddle");
        let child = Command::new(&huddle)
            .args(["run", "--config", dir.join("huddle.toml").to_str().unwrap()])
            .stderr(Stdio::null())
            .spawn()
            .expect("target/release/huddle: run `cargo build --release` first");
        if let Some(p) = port {
            let addr = format!("127.0.0.1:{p}");
            std::thread::spawn(move || browser(&addr));
        }
        daemons.push((with_web, child, boards));
    }
    println!(
        "3 triaxial boards at 1 kHz through ptys, {minutes} min at {speed}x real time, segments of {}, a window of {} segments, spectra to {}, {} rows, {} cores{}",
        config.spectra.segment_len,
        config.spectra.average_segments,
        config
            .output
            .spectra_max_hz
            .map_or("Nyquist".into(), |f| format!("{f} Hz")),
        huddle::pipeline::plan::spectra_grid(&config).len(),
        std::thread::available_parallelism().map_or(1, |n| n.get()),
        if web {
            ", without and with the web view and a browser, side by side"
        } else {
            ""
        }
    );
    println!(
        "{:>6} {:>6} {:>14} {:>10}",
        "minute", "web", "CPU % of core", "RSS MB"
    );
    // Real time: each board sends a tenth of a second of data ten times a second.
    let step = Duration::from_millis(100);
    let pieces = (minutes * 600.0) as usize;
    let start = Instant::now();
    let mut last: Vec<(f64, Instant)> = daemons
        .iter()
        .map(|d| (proc_stat(d.1.id()).0, Instant::now()))
        .collect();
    for k in 0..pieces {
        for (_, _, boards) in &mut daemons {
            for (i, (master, _)) in boards.iter_mut().enumerate() {
                let c = &captures[i];
                master
                    .write_all(&c[c.len() * k / pieces..c.len() * (k + 1) / pieces])
                    .unwrap();
            }
        }
        if (k + 1) % 600 == 0 {
            for ((with_web, child, _), (last_cpu, last_t)) in daemons.iter().zip(&mut last) {
                let (cpu, rss, _) = proc_stat(child.id());
                let dt = last_t.elapsed().as_secs_f64();
                println!(
                    "{:>6} {:>6} {:>14.2} {:>10.1}",
                    (k + 1) / 600,
                    if *with_web { "on" } else { "off" },
                    100.0 * (cpu - *last_cpu) / dt,
                    rss as f64 / 1024.0
                );
                (*last_cpu, *last_t) = (cpu, Instant::now());
            }
        }
        let due = start + step * (k as u32 + 1);
        if let Some(wait) = due.checked_duration_since(Instant::now()) {
            std::thread::sleep(wait);
        }
    }
    let total = start.elapsed().as_secs_f64();
    let mut overall = Vec::new();
    for (with_web, mut child, _) in daemons {
        let (cpu, rss, peak) = proc_stat(child.id());
        println!(
            "overall{}: {:.2} % of one core, RSS {:.1} MB, peak {:.1} MB",
            if with_web { ", web view on" } else { "" },
            100.0 * cpu / total,
            rss as f64 / 1024.0,
            peak as f64 / 1024.0
        );
        overall.push((100.0 * cpu / total, peak as f64 / 1024.0));
        let _ = nix::sys::signal::kill(
            nix::unistd::Pid::from_raw(child.id() as i32),
            nix::sys::signal::Signal::SIGTERM,
        );
        let _ = child.wait();
    }
    let _ = std::fs::remove_dir_all(&tmp);
    if let [off, on] = overall[..] {
        let (cpu, mb) = (on.0 - off.0, on.1 - off.1);
        println!(
            "the web view with a browser attached costs {cpu:+.2} % of a core and {mb:+.1} MB of peak RSS (issue #26: at most +1 % and +10 MB)"
        );
        // .ci/run runs this: beyond the bounds it fails.
        if cpu > 1.0 || mb > 10.0 {
            eprintln!("the web view costs more than issue #26 allows");
            std::process::exit(1);
        }
    }
}

/// What a browser with the page open does: follow the event stream, and
/// fetch the live part at each event; and what Prometheus does: scrape
/// /metrics every 15 s. Until the daemon goes.
fn browser(addr: &str) {
    use std::io::{BufRead, BufReader, Read};
    let fetch = |path: &str| -> Option<usize> {
        let mut s = std::net::TcpStream::connect(addr).ok()?;
        write!(
            s,
            "GET {path} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n"
        )
        .ok()?;
        let mut body = Vec::new();
        s.read_to_end(&mut body).ok()?;
        Some(body.len())
    };
    // The daemon takes a moment to listen.
    let events = loop {
        match std::net::TcpStream::connect(addr) {
            Ok(s) => break s,
            Err(_) => std::thread::sleep(Duration::from_millis(100)),
        }
    };
    let _ = fetch("/");
    let mut scraped = Instant::now();
    let mut w = &events;
    if write!(w, "GET /events HTTP/1.1\r\nHost: x\r\n\r\n").is_err() {
        return;
    }
    let _ = events.set_read_timeout(Some(Duration::from_secs(1)));
    let mut lines = BufReader::new(&events);
    let mut line = String::new();
    loop {
        line.clear();
        match lines.read_line(&mut line) {
            Ok(0) => return,
            Ok(_) if line.starts_with("data:") => {
                let _ = fetch("/part");
            }
            _ => {}
        }
        if scraped.elapsed() > Duration::from_secs(15) {
            let _ = fetch("/metrics");
            scraped = Instant::now();
        }
    }
}
