//! A real ringserver (EarthScope's, 4.5.3, built by `.ci/build-ringserver`
//! with its path in `HUDDLE_RINGSERVER`) on 127.0.0.1, for the tests named
//! `*ringserver*` that a plain `cargo test` ignores.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use nix::sys::signal::{Signal, kill};
use nix::unistd::Pid;

pub struct Ringserver {
    child: Child,
    pub port: u16,
    dir: PathBuf,
    /// The directory it scans for miniSEED files (`-MSSCAN`).
    pub scan: PathBuf,
    starts: usize,
    ring_bytes: u64,
}

impl Drop for Ringserver {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn spawn(dir: &Path, port: u16, starts: usize, ring_bytes: u64) -> Child {
    let bin = std::env::var("HUDDLE_RINGSERVER")
        .expect("HUDDLE_RINGSERVER: the ringserver binary (.ci/build-ringserver prints it)");
    let (ring, scan) = (dir.join("ring"), dir.join("scan"));
    std::fs::create_dir_all(&ring).unwrap();
    std::fs::create_dir_all(&scan).unwrap();
    let log = dir.join(format!("ringserver-{starts}.log"));
    Command::new(bin)
        .args([
            "-Rd",
            ring.to_str().unwrap(),
            "-Rs",
            &ring_bytes.to_string(),
            "-L",
        ])
        .arg(port.to_string())
        .args(["-STDERR", "-MSSCAN"])
        .arg(format!(
            "{} StateFile={}",
            scan.display(),
            dir.join("scan.state").display()
        ))
        // DataLink writes from this host.
        .env("RS_WRITE_IP", "127.0.0.1/8")
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(log).unwrap())
        .spawn()
        .unwrap()
}

impl Ringserver {
    /// Starts with a fresh ring under `dir` on a free port.
    pub fn start(dir: &Path) -> Ringserver {
        Ringserver::start_with_ring(dir, 50_000_000)
    }

    /// Starts with a fresh ring of `ring_bytes` (a small one wraps soon).
    pub fn start_with_ring(dir: &Path, ring_bytes: u64) -> Ringserver {
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .unwrap()
            .local_addr()
            .unwrap()
            .port();
        let server = Ringserver {
            child: spawn(dir, port, 0, ring_bytes),
            port,
            dir: dir.to_owned(),
            scan: dir.join("scan"),
            starts: 1,
            ring_bytes,
        };
        server.wait_listening();
        server
    }

    fn wait_listening(&self) {
        let t = Instant::now();
        while std::net::TcpStream::connect(self.addr()).is_err() {
            assert!(
                t.elapsed() < Duration::from_secs(10),
                "ringserver did not listen"
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    pub fn addr(&self) -> String {
        format!("127.0.0.1:{}", self.port)
    }

    /// Stops it as an operator would (SIGTERM: the ring is saved).
    pub fn stop(&mut self) {
        kill(Pid::from_raw(self.child.id() as i32), Signal::SIGTERM).unwrap();
        let _ = self.child.wait();
    }

    /// Kills it (SIGKILL, as the OOM killer or a power cut would): the ring
    /// is not saved, and the next start begins a new one.
    pub fn kill(&mut self) {
        kill(Pid::from_raw(self.child.id() as i32), Signal::SIGKILL).unwrap();
        let _ = self.child.wait();
    }

    /// Starts it again on the same port and ring.
    pub fn start_again(&mut self) {
        self.child = spawn(&self.dir, self.port, self.starts, self.ring_bytes);
        self.starts += 1;
        self.wait_listening();
    }

    /// Freezes (SIGSTOP) or thaws (SIGCONT) the process: a hung server.
    pub fn freeze(&self, frozen: bool) {
        let signal = if frozen {
            Signal::SIGSTOP
        } else {
            Signal::SIGCONT
        };
        kill(Pid::from_raw(self.child.id() as i32), signal).unwrap();
    }
}
