//! Memory at long segments: three triaxial sensors at 1 kHz (the bundled
//! scenario), segments of 16384, 32768 and 65536 samples at 50 % overlap,
//! a one-hour rolling window, the default bands (up to 50 Hz). Each is
//! replayed in a fresh process three times: with spectra.csv at every bin
//! (`output.spectra_step = 1`), on its default grid (every bin up to the
//! bands' top, every n-th above), and with `output.spectra_max_hz = 50`
//! (the bins the bands need); prints peak RSS and time.
//!
//!     cargo bench --bench footprint [-- HOURS]     (default 1.25 h of data)

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use huddle::config::{Config, WindowPrecision, WindowStore};
use huddle::sim::scenario::Scenario;

/// Peak RSS (kB) and wall time of `huddle replay` on `fixture`. The child
/// is reaped by `wait4`, which also gives its peak RSS.
#[allow(clippy::zombie_processes)]
fn replay(fixture: &Path, out: &Path) -> (u64, f64) {
    let t = Instant::now();
    let child = Command::new(env!("CARGO_BIN_EXE_huddle"))
        .args([
            "replay",
            fixture.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let mut status = 0;
    // SAFETY: an all-zero rusage is valid; wait4 fills it for our own child.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let pid = child.id() as i32;
    // SAFETY: pid is our child; status and usage are valid for writes.
    let r = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    assert_eq!(r, pid, "wait4");
    assert_eq!(status, 0, "huddle replay failed");
    (usage.ru_maxrss as u64, t.elapsed().as_secs_f64())
}

fn main() {
    let hours: f64 = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(1.25);
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let scenario_path = root.join("config/scenario.toml");
    let tmp = std::env::temp_dir().join(format!("huddle-bench-footprint-{}", std::process::id()));
    // Simulated by the binary: this process stays small, and a child's
    // peak RSS counts the parent's pages from before its exec.
    let text = std::fs::read_to_string(&scenario_path).unwrap();
    let text = text
        .lines()
        .map(|l| {
            if l.starts_with("duration_s =") {
                format!("duration_s = {}", hours * 3600.0)
            } else if l.starts_with("sample_rate_hz =") {
                "sample_rate_hz = 1000.0".into()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::create_dir_all(&tmp).unwrap();
    let scenario = tmp.join("scenario.toml");
    std::fs::write(&scenario, text).unwrap();
    Scenario::from_file(&scenario).expect("the bundled scenario, at 1 kHz");
    let fixture = tmp.join("fixture");
    let made = Command::new(env!("CARGO_BIN_EXE_huddle"))
        .args([
            "simulate",
            scenario.to_str().unwrap(),
            "--out",
            fixture.to_str().unwrap(),
        ])
        .stdout(std::process::Stdio::null())
        .status()
        .unwrap();
    assert!(made.success(), "huddle simulate failed");
    let base = Config::from_file(&fixture.join("huddle.toml")).unwrap();
    println!(
        "replay, 3 triaxial sensors at 1 kHz, {hours} h, a one-hour window, bands {:?}, {} cores",
        base.output.bands_hz,
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!(
        "{:>8} {:>9} {:>20} {:>10} {:>10} {:>14}",
        "segment", "segments", "spectra.csv", "rows", "time s", "peak RSS MB"
    );
    for segment_len in [16384usize, 32768, 65536] {
        let cases = [
            ("every bin to 500 Hz", Some(1), None),
            ("default grid", None, None),
            ("to 50 Hz", None, Some(50.0)),
        ];
        for (label, step, max_hz) in cases {
            let mut config = base.clone();
            config.spectra.segment_len = segment_len;
            let step_s = segment_len as f64 * (1.0 - config.spectra.overlap) / 1000.0;
            config.spectra.average_segments = (3600.0 / step_s).round() as usize;
            config.output.spectra_max_hz = max_hz;
            config.output.spectra_step = step;
            std::fs::write(fixture.join("huddle.toml"), config.to_toml()).unwrap();
            let (rss_kb, secs) = replay(&fixture, &tmp.join("out"));
            println!(
                "{segment_len:>8} {:>9} {label:>20} {:>10} {secs:>10.2} {:>14.1}",
                config.spectra.average_segments,
                huddle::pipeline::plan::spectra_grid(&config).len(),
                rss_kb as f64 / 1024.0
            );
        }
    }
    // Issue #25: bands to 100 Hz at 65536: the window's samples on disk
    // (the default there), its copies in memory in f64 and in f32.
    println!("segment 65536, bands to 100 Hz, default grid:");
    let cases = [
        (WindowPrecision::F64, WindowStore::Auto),
        (WindowPrecision::F64, WindowStore::Memory),
        (WindowPrecision::F32, WindowStore::Memory),
    ];
    for (precision, store) in cases {
        let mut config = base.clone();
        config.spectra.segment_len = 65536;
        config.spectra.average_segments = (3600.0 / 32.768f64).round() as usize;
        if let Some(top) = config.output.bands_hz.last_mut() {
            top[1] = 100.0;
        }
        config.spectra.window_precision = precision;
        config.spectra.window_store = store;
        std::fs::write(fixture.join("huddle.toml"), config.to_toml()).unwrap();
        let (rss_kb, secs) = replay(&fixture, &tmp.join("out"));
        let window = if huddle::pipeline::plan::window_on_disk(&config) {
            format!(
                "its samples on disk, up to {:.0} MB",
                huddle::pipeline::plan::window_disk_bytes(&config) / 1e6
            )
        } else {
            format!(
                "{:.1} MB of copies in {precision:?}",
                huddle::pipeline::plan::window_bytes(&config).0 / 1e6
            )
        };
        println!(
            "  window {store:?}: {secs:.2} s, peak RSS {:.1} MB (the window: {window})",
            rss_kb as f64 / 1024.0,
        );
    }
    let _ = std::fs::remove_dir_all(&tmp);
}
