//! The daemon tests' boards and daemon: pseudo-terminal pairs stand in
//! for the boards, a fake board writes a simulated capture into the master
//! side, and the daemon opens the slave through tokio-serial by a symlink,
//! as /dev/serial/by-id names are. Shared by `tests/daemon.rs` and
//! `tests/web.rs`.
#![allow(dead_code)]

use std::fs::File;
use std::io::Write;
use std::os::fd::OwnedFd;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use nix::sys::signal::{Signal, kill};
use nix::sys::termios::{SetArg, cfmakeraw, tcgetattr, tcsetattr};
use nix::unistd::Pid;
use serde_json::Value;

use super::simulate;

/// A board plugged in: a pty pair, the slave reachable through `link`.
pub struct Board {
    pub master: File,
    _slave: OwnedFd,
}

impl Board {
    pub fn plug(link: &Path) -> Board {
        let pty = nix::pty::openpty(None, None).unwrap();
        // Not inherited by the daemon: unplugging must really close the pty.
        for fd in [&pty.master, &pty.slave] {
            nix::fcntl::fcntl(
                fd,
                nix::fcntl::FcntlArg::F_SETFD(nix::fcntl::FdFlag::FD_CLOEXEC),
            )
            .unwrap();
        }
        // Raw from the start: no echo, no line editing of the bytes.
        let mut t = tcgetattr(&pty.slave).unwrap();
        cfmakeraw(&mut t);
        tcsetattr(&pty.slave, SetArg::TCSANOW, &t).unwrap();
        let path = nix::unistd::ttyname(&pty.slave).unwrap();
        let tmp = link.with_extension("new");
        let _ = std::fs::remove_file(&tmp);
        std::os::unix::fs::symlink(&path, &tmp).unwrap();
        std::fs::rename(&tmp, link).unwrap();
        Board {
            master: File::from(pty.master),
            _slave: pty.slave,
        }
    }

    pub fn send(&mut self, bytes: &[u8]) {
        self.master.write_all(bytes).unwrap();
    }
}

/// Unplugs: the pty goes away and so does its name.
pub fn unplug(board: Board, link: &Path) {
    drop(board);
    std::fs::remove_file(link).unwrap();
}

/// The daemon's process, killed if a test fails before stopping it.
pub struct Daemon(pub Child);

impl Drop for Daemon {
    fn drop(&mut self) {
        if let Ok(None) = self.0.try_wait() {
            let _ = self.0.kill();
            let _ = self.0.wait();
        }
    }
}

pub struct Test {
    pub dir: PathBuf,
    pub fixture: PathBuf,
    pub names: Vec<String>,
    pub captures: Vec<Vec<u8>>,
}

pub const SCENARIO: &str = r#"
seed = 6
duration_s = 60.0
sample_rate_hz = 100.0
align = "index"
[motion]
background_psd = [1.0e-10, 8.0e-11, 5.0e-11]
background_corr = 0.2
background_band_hz = [0.5, 30.0]
[spectra]
segment_len = 256
average_segments = 20
update_every_s = 5.0
[output]
bands_hz = [[1.0, 10.0]]
"#;

pub fn sensor(name: &str, format: &str, extra: &str) -> String {
    format!(
        "[[sensor]]\nname = \"{name}\"\nchannels = [\"x\", \"y\", \"z\"]\ncounts_per_unit = 1.0e9\nformat = \"{format}\"\nframe_len = 50\nnoise_psd = 1.0e-14\n{extra}\n"
    )
}

impl Test {
    /// Simulates the boards' data and writes the daemon's config.
    pub fn new(tmp: &Path, sensors: &[String], max_stall_s: f64) -> Test {
        Test::with_scenario(tmp, SCENARIO, sensors, max_stall_s)
    }

    /// As [`Test::new`], from another scenario head.
    pub fn with_scenario(tmp: &Path, head: &str, sensors: &[String], max_stall_s: f64) -> Test {
        let scenario = format!("{head}{}", sensors.concat());
        let fixture = simulate(&tmp.join("sim"), &scenario);
        let config = huddle::config::Config::from_file(&fixture.join("huddle.toml")).unwrap();
        let mut text = String::new();
        let mut captures = Vec::new();
        let mut names = Vec::new();
        for s in &config.sensor {
            captures
                .push(std::fs::read(huddle::source::fixture::capture_path(&fixture, s)).unwrap());
            names.push(s.name.clone());
        }
        let mut cfg = config.clone();
        for s in &mut cfg.sensor {
            s.port = Some(
                tmp.join(format!("tty-{}", s.name))
                    .to_string_lossy()
                    .into_owned(),
            );
        }
        cfg.output.dir = tmp.join("out");
        cfg.daemon.record_dir = tmp.join("rec");
        cfg.daemon.max_stall_s = max_stall_s;
        text.push_str(&cfg.to_toml());
        std::fs::write(tmp.join("huddle.toml"), text).unwrap();
        Test {
            dir: tmp.to_owned(),
            fixture,
            names,
            captures,
        }
    }

    pub fn link(&self, i: usize) -> PathBuf {
        self.dir.join(format!("tty-{}", self.names[i]))
    }

    pub fn start(&self) -> Daemon {
        self.start_with(&[])
    }

    pub fn start_with(&self, env: &[(&str, &str)]) -> Daemon {
        let config = self.dir.join("huddle.toml");
        Daemon(
            Command::new(env!("CARGO_BIN_EXE_huddle"))
                .args(["run", "--config", config.to_str().unwrap()])
                .env("RUST_LOG", "huddle=debug")
                .envs(env.iter().copied())
                .stdout(Stdio::null())
                .stderr(File::create(self.dir.join("daemon.log")).unwrap())
                .spawn()
                .unwrap(),
        )
    }

    pub fn log(&self) -> String {
        std::fs::read_to_string(self.dir.join("daemon.log")).unwrap_or_default()
    }

    /// Piece `k` of `n` of board i's capture (cut anywhere, frames or not).
    pub fn piece(&self, i: usize, k: usize, n: usize) -> &[u8] {
        let c = &self.captures[i];
        &c[c.len() * k / n..c.len() * (k + 1) / n]
    }

    /// The records written so far: every line that has its newline (the
    /// daemon may be writing the next one as this reads), each of them
    /// whole JSON.
    pub fn records(&self) -> Vec<Value> {
        let text =
            std::fs::read_to_string(self.dir.join("out/estimates.jsonl")).unwrap_or_default();
        let whole = text.rfind('\n').map_or("", |end| &text[..end]);
        whole
            .lines()
            .map(|l| serde_json::from_str(l).expect("complete JSON lines"))
            .collect()
    }

    pub fn latest(&self) -> Option<Value> {
        serde_json::from_str(&std::fs::read_to_string(self.dir.join("out/latest.json")).ok()?).ok()
    }

    /// Waits (10 s at most) until latest.json shows every byte of every
    /// board's capture read, to within a frame or so.
    pub fn wait_until_all_read(&self) {
        let total: Vec<u64> = self.captures.iter().map(|c| c.len() as u64).collect();
        wait_until("all bytes read", Duration::from_secs(10), || {
            self.latest()
                .is_some_and(|l| (0..total.len()).all(|i| consumed(&l, i) + 5000 >= total[i]))
        });
    }

    /// Stops the daemon with SIGTERM: exit 0 within 2 s.
    pub fn stop(&self, mut daemon: Daemon) {
        let t = Instant::now();
        kill(Pid::from_raw(daemon.0.id() as i32), Signal::SIGTERM).unwrap();
        let status = daemon.0.wait().unwrap();
        let took = t.elapsed();
        assert!(status.success(), "exit {status:?}\n{}", self.log());
        assert!(took < Duration::from_secs(2), "took {took:?} to stop");
    }

    /// What board `i` sent, decoded: its samples and its first time.
    pub fn sent(&self, i: usize) -> (Vec<f64>, Option<i64>) {
        use huddle::source::Source;
        let path = self.dir.join(format!("capture-{i}.bin"));
        std::fs::write(&path, &self.captures[i]).unwrap();
        let mut sent = huddle::source::capture::CaptureFile::open(
            &path,
            huddle::format::wire::BoardDecoder::binary(),
        )
        .unwrap();
        let (mut want, mut t0) = (Vec::new(), None);
        while let Some(b) = sent.next_block().unwrap() {
            t0.get_or_insert(b.time_ns().expect("simulated boards are timed"));
            want.extend_from_slice(b.samples());
        }
        (want, t0)
    }

    /// The one recording directory.
    pub fn recording(&self) -> PathBuf {
        let dirs: Vec<PathBuf> = std::fs::read_dir(self.dir.join("rec"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        assert_eq!(dirs.len(), 1, "{dirs:?}");
        dirs[0].clone()
    }
}

pub fn wait_until(what: &str, timeout: Duration, mut done: impl FnMut() -> bool) {
    let t = Instant::now();
    while !done() {
        assert!(t.elapsed() < timeout, "timed out waiting for {what}");
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// Log lines that contain every one of `parts`.
pub fn log_lines(log: &str, parts: &[&str]) -> usize {
    log.lines()
        .filter(|l| parts.iter().all(|p| l.contains(p)))
        .count()
}

/// Bytes the daemon has consumed from board i, per latest.json.
pub fn consumed(latest: &Value, i: usize) -> u64 {
    latest["health"][i]["stream"]["bytes"].as_u64().unwrap_or(0)
}

pub const PIECES: usize = 60;

pub fn three_binary_sensors() -> Vec<String> {
    ["s1", "s2", "s3"]
        .iter()
        .map(|n| sensor(n, "binary", ""))
        .collect()
}

/// Sends pieces `ks` of every board's capture, pausing between pieces.
pub fn feed(t: &Test, boards: &mut [Board], ks: std::ops::Range<usize>, pause_ms: u64) {
    for k in ks {
        for (i, b) in boards.iter_mut().enumerate() {
            b.send(t.piece(i, k, PIECES));
        }
        std::thread::sleep(Duration::from_millis(pause_ms));
    }
}
