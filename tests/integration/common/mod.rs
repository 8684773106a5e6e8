//! Helpers shared by the integration tests: running the binary, writing
//! scenarios, reading fixtures back, and an independent Welch estimate.
#![allow(dead_code)]

pub mod browser;
pub mod daemon;
pub mod http;
pub mod ringserver;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use huddle::config::Config;
use huddle::source::fixture;
use huddle::source::inspect::{ReadOptions, decode_file};
use rustfft::FftPlanner;
use rustfft::num_complex::Complex64;

pub fn huddle(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_huddle"))
        .args(args)
        .output()
        .expect("the huddle binary runs")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `huddle replay FIXTURE --config CONFIG --out OUT`, checked to succeed.
pub fn replay_with_config(fixture: &Path, config: &Path, out: &Path) -> Output {
    let o = huddle(&[
        "replay",
        fixture.to_str().unwrap(),
        "--config",
        config.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "replay failed: {}", stderr(&o));
    o
}

/// The bundled scenario (config/scenario.toml) with each line that starts
/// with one of `with`'s keys replaced by its text.
pub fn bundled_scenario(with: &[(&str, &str)]) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("config/scenario.toml"))
        .unwrap()
        .lines()
        .map(|l| match with.iter().find(|(key, _)| l.starts_with(key)) {
            Some((_, text)) => text.to_string(),
            None => l.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Writes `scenario` to a temp dir and simulates it into `<dir>/fixture`.
pub fn simulate(dir: &Path, scenario: &str) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let path = dir.join("scenario.toml");
    std::fs::write(&path, scenario).unwrap();
    let out = dir.join("fixture");
    let o = huddle(&[
        "simulate",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "simulate failed: {}", stderr(&o));
    out
}

/// Decodes every sensor of a fixture: per sensor, per channel, samples in
/// units (counts / counts_per_unit), assuming no gaps.
pub fn read_fixture(dir: &Path) -> (Config, Vec<Vec<Vec<f64>>>) {
    let config = Config::from_file(&dir.join(fixture::CONFIG_FILE)).unwrap();
    let data = config
        .sensor
        .iter()
        .map(|s| {
            let n = s.channels.len();
            let mut chans = vec![Vec::new(); n];
            let opts = ReadOptions {
                format: s.format,
                ascii_channels: n,
                sample_rate_hz: None,
            };
            decode_file(&fixture::capture_path(dir, s), &opts, |b| {
                for row in b.samples().chunks_exact(n) {
                    for c in 0..n {
                        chans[c].push(row[c] / s.counts_per_unit[c]);
                    }
                }
            })
            .unwrap();
            chans
        })
        .collect();
    (config, data)
}

/// truth.csv as (frequencies, columns by name).
pub fn read_truth(dir: &Path) -> (Vec<f64>, Vec<(String, Vec<f64>)>) {
    let text = std::fs::read_to_string(dir.join(fixture::TRUTH_CSV)).unwrap();
    let mut lines = text.lines();
    let names: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let mut cols = vec![Vec::new(); names.len()];
    for line in lines {
        for (c, v) in line.split(',').enumerate() {
            cols[c].push(v.parse::<f64>().unwrap());
        }
    }
    let freqs = cols.remove(0);
    (freqs, names.into_iter().skip(1).zip(cols).collect())
}

/// Welch cross-spectral density, one-sided, density scaling: Hann window,
/// mean removed per segment, 50 % overlap (scipy.signal.csd's defaults).
pub fn welch_csd(x: &[f64], y: &[f64], fs: f64, nperseg: usize) -> Vec<Complex64> {
    let fft = FftPlanner::new().plan_fft_forward(nperseg);
    let w: Vec<f64> = (0..nperseg)
        .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / nperseg as f64).cos())
        .collect();
    let u: f64 = w.iter().map(|v| v * v).sum();
    let step = nperseg / 2;
    let mut acc = vec![Complex64::new(0.0, 0.0); nperseg / 2 + 1];
    let mut count = 0;
    let spectrum = |s: &[f64]| {
        let mean = s.iter().sum::<f64>() / s.len() as f64;
        let mut buf: Vec<Complex64> = s
            .iter()
            .zip(&w)
            .map(|(v, w)| Complex64::new((v - mean) * w, 0.0))
            .collect();
        fft.process(&mut buf);
        buf
    };
    let mut start = 0;
    while start + nperseg <= x.len() {
        let a = spectrum(&x[start..start + nperseg]);
        let b = spectrum(&y[start..start + nperseg]);
        for k in 0..acc.len() {
            acc[k] += a[k] * b[k].conj();
        }
        count += 1;
        start += step;
    }
    let scale = 1.0 / (fs * u * count as f64);
    acc.iter()
        .enumerate()
        .map(|(k, v)| {
            let one_sided = if k == 0 || (nperseg % 2 == 0 && k == nperseg / 2) {
                1.0
            } else {
                2.0
            };
            v * scale * one_sided
        })
        .collect()
}

pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

pub fn db(x: f64) -> f64 {
    10.0 * x.log10()
}

/// A CSV file as (header names, columns); empty cells are NaN.
pub fn read_csv(path: &Path) -> Vec<(String, Vec<f64>)> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let names: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let mut cols = vec![Vec::new(); names.len()];
    for line in lines {
        for (c, v) in line.split(',').enumerate() {
            cols[c].push(if v.is_empty() {
                f64::NAN
            } else {
                v.parse().unwrap()
            });
        }
    }
    names.into_iter().zip(cols).collect()
}

pub fn column<'a>(csv: &'a [(String, Vec<f64>)], name: &str) -> &'a [f64] {
    &csv.iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("no column {name}"))
        .1
}

/// `huddle replay PATH --out OUT ARGS...`, which must succeed.
pub fn replay_ok(path: &Path, out: &Path, args: &[&str]) -> Output {
    let mut all = vec!["replay", path.to_str().unwrap()];
    all.extend_from_slice(args);
    all.extend(["--out", out.to_str().unwrap()]);
    let o = huddle(&all);
    assert!(o.status.success(), "{}", stderr(&o));
    o
}

/// Replays a fixture into `out`; returns spectra.csv and the records.
pub fn replay(dir: &Path, out: &Path) -> (Vec<(String, Vec<f64>)>, Vec<serde_json::Value>) {
    let o = huddle(&[
        "replay",
        dir.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "replay failed: {}", stderr(&o));
    let spectra = read_csv(&out.join("spectra.csv"));
    let records = std::fs::read_to_string(out.join("estimates.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).expect("each line is one JSON object"))
        .collect();
    (spectra, records)
}

/// The truth file of a simulated fixture.
pub fn read_truth_toml(dir: &Path) -> toml::Value {
    toml::from_str(&std::fs::read_to_string(dir.join("truth.toml")).unwrap()).unwrap()
}

/// Replays two of the miniSEED fixture's sensors (XX.HUD.00 and .10) into
/// `out`: a two-sensor huddle.
pub fn replay_two_sensors(out: &Path) {
    let mseed = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/mseed/huddle");
    let o = huddle(&[
        "replay",
        mseed.join("XX.HUD.00.mseed").to_str().unwrap(),
        mseed.join("XX.HUD.10.mseed").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}
