//! `huddle replay` end to end: spectra against a direct DFT, gapped data,
//! output files, and the errors that end a replay.

// Channel and bin indices address several arrays at once here.
#![allow(clippy::needless_range_loop)]

use std::path::Path;

use crate::common::*;
use huddle::config::{Config, Detrend, Window};
use huddle::format::wire::BoardDecoder;
use huddle::pipeline::Pipeline;
use huddle::pipeline::csd::CsdMatrix;
use huddle::source::Source;
use huddle::source::capture::CaptureFile;
use rustfft::num_complex::Complex64;

fn scenario(duration_s: f64, extra_s2: &str, spectra: &str) -> String {
    format!(
        r#"
seed = 4
duration_s = {duration_s}
sample_rate_hz = 100.0
[motion]
background_psd = [1.0e-10, 8.0e-11, 5.0e-11]
background_corr = 0.2
background_band_hz = [0.5, 30.0]
[spectra]
{spectra}
[output]
bands_hz = [[1.0, 10.0]]
[[sensor]]
name = "s1"
channels = ["x", "y", "z"]
counts_per_unit = 1.0e9
format = "binary"
frame_len = 50
noise_psd = 1.0e-14
[[sensor]]
name = "s2"
channels = ["x", "y", "z"]
counts_per_unit = 1.0e9
format = "binary"
frame_len = 50
orientation_deg = [4.0, 1.0, 0.0]
noise_psd = 2.0e-14
{extra_s2}
[[sensor]]
name = "s3"
channels = ["x", "y", "z"]
counts_per_unit = 1.0e9
format = "binary"
frame_len = 50
orientation_deg = [-3.0, 0.0, 1.0]
noise_psd = 3.0e-14
"#
    )
}

/// The pipeline's cumulative matrix for a fixture, through the library.
fn cumulative_matrix(dir: &Path) -> (Config, std::sync::Arc<CsdMatrix>) {
    let config = Config::from_file(&dir.join("huddle.toml")).unwrap();
    let mut pipeline = Pipeline::new(&config);
    for (s, sensor) in config.sensor.iter().enumerate() {
        let path = huddle::source::fixture::capture_path(dir, sensor);
        let mut src = CaptureFile::open(&path, BoardDecoder::binary()).unwrap();
        // Feed sensor by sensor: the aligner holds what it must.
        while let Some(b) = src.next_block().unwrap() {
            pipeline.push(s, &b).unwrap();
        }
    }
    let m = pipeline.finish().1.unwrap().estimates.matrix;
    (config, m)
}

/// Direct Welch CSD with a plain DFT: `S_ab = E[X_a X_b*]`, density scaling.
fn direct_csd(
    data: &[Vec<f64>],
    len: usize,
    hop: usize,
    window: &[f64],
    detrend: Detrend,
    fs: f64,
    skip: impl Fn(usize) -> bool,
) -> (Vec<Vec<Vec<Complex64>>>, usize) {
    let n = data[0].len();
    let bins = len / 2 + 1;
    let c = data.len();
    let mut acc = vec![vec![vec![Complex64::default(); bins]; c]; c];
    let mut count = 0;
    let mut start = 0;
    while start + len <= n {
        if !skip(start) {
            let spectra: Vec<Vec<Complex64>> = data
                .iter()
                .map(|x| {
                    let mut seg = x[start..start + len].to_vec();
                    match detrend {
                        Detrend::None => {}
                        Detrend::Mean => {
                            let m = seg.iter().sum::<f64>() / len as f64;
                            seg.iter_mut().for_each(|v| *v -= m);
                        }
                        Detrend::Linear => {
                            // Normal equations for a + b t.
                            let t: Vec<f64> = (0..len).map(|i| i as f64).collect();
                            let (st, stt) =
                                (t.iter().sum::<f64>(), t.iter().map(|v| v * v).sum::<f64>());
                            let (sy, sty) = (
                                seg.iter().sum::<f64>(),
                                t.iter().zip(&seg).map(|(a, b)| a * b).sum::<f64>(),
                            );
                            let nn = len as f64;
                            let b = (nn * sty - st * sy) / (nn * stt - st * st);
                            let a = (sy - b * st) / nn;
                            seg.iter_mut().zip(&t).for_each(|(v, t)| *v -= a + b * t);
                        }
                    }
                    (0..bins)
                        .map(|k| {
                            seg.iter()
                                .zip(window)
                                .enumerate()
                                .map(|(i, (v, w))| {
                                    let ph =
                                        -2.0 * std::f64::consts::PI * (k * i) as f64 / len as f64;
                                    Complex64::from_polar(v * w, ph)
                                })
                                .sum()
                        })
                        .collect()
                })
                .collect();
            for a in 0..c {
                for b in 0..c {
                    for k in 0..bins {
                        acc[a][b][k] += spectra[a][k] * spectra[b][k].conj();
                    }
                }
            }
            count += 1;
        }
        start += hop;
    }
    let u: f64 = window.iter().map(|w| w * w).sum();
    for row in acc.iter_mut() {
        for col in row.iter_mut() {
            for (k, v) in col.iter_mut().enumerate() {
                let one_sided = if k == 0 || k == len / 2 { 1.0 } else { 2.0 };
                *v *= one_sided / (fs * u * count as f64);
            }
        }
    }
    (acc, count)
}

fn flat(data: Vec<Vec<Vec<f64>>>) -> Vec<Vec<f64>> {
    data.into_iter().flatten().collect()
}

#[test]
fn spectra_equal_a_direct_dft_for_every_window_and_detrend() {
    for (window, name, detrend, overlap) in [
        (Window::Hann, "hann", Detrend::Mean, 0.5),
        (Window::Hamming, "hamming", Detrend::Linear, 0.25),
        (Window::Rectangular, "rectangular", Detrend::None, 0.0),
        (Window::CosineTaper, "cosine_taper", Detrend::Linear, 0.75),
    ] {
        let tmp = tempfile::tempdir().unwrap();
        let spectra = format!(
            "segment_len = 64\noverlap = {overlap}\nwindow = \"{name}\"\ndetrend = \"{}\"",
            format!("{detrend:?}").to_lowercase()
        );
        let dir = simulate(tmp.path(), &scenario(20.0, "", &spectra));
        let (config, m) = cumulative_matrix(&dir);
        let (_, data) = read_fixture(&dir);
        let data = flat(data);
        let len = 64;
        let hop = len - (overlap * len as f64).round() as usize;
        let w = huddle::pipeline::spectra::window(window, len);
        let (direct, count) =
            direct_csd(&data, len, hop, &w, detrend, config.sample_rate_hz, |_| {
                false
            });
        assert_eq!(m.segments as usize, count);
        let mut worst: f64 = 0.0;
        for a in 0..9 {
            for b in 0..9 {
                for k in 0..=len / 2 {
                    let want = direct[a][b][k];
                    let scale = (direct[a][a][k].re * direct[b][b][k].re).sqrt();
                    worst = worst.max((m.get(k, a, b) - want).norm() / scale);
                }
            }
        }
        assert!(
            worst < 1e-9,
            "{window:?}/{detrend:?}: worst relative error {worst:e}"
        );
    }
}

#[test]
fn gapped_data_give_the_estimate_of_the_record_without_those_segments() {
    let tmp = tempfile::tempdir().unwrap();
    let spectra = "segment_len = 512\nupdate_every_s = 120.0";
    let faults = "[sensor.faults]\ndrop_frames = [30, 31, 200]";
    let gapped = simulate(
        &tmp.path().join("gapped"),
        &scenario(600.0, faults, spectra),
    );
    let whole = simulate(&tmp.path().join("whole"), &scenario(600.0, "", spectra));
    let (csv, records) = replay(&gapped, &tmp.path().join("out"));

    // The ungapped record, minus every grid segment touching a lost frame.
    let lost = [(1500, 1600), (10_000, 10_050)];
    let touches = |start: usize| lost.iter().any(|&(a, b)| start < b && start + 512 > a);
    let (_, data) = read_fixture(&whole);
    let data = flat(data);
    let w = huddle::pipeline::spectra::window(Window::Hann, 512);
    let (direct, count) = direct_csd(&data, 512, 256, &w, Detrend::Mean, 100.0, touches);
    let (whole_record, _) = direct_csd(&data, 512, 256, &w, Detrend::Mean, 100.0, |_| false);
    let all = (60_000 - 512) / 256 + 1;
    let dropped = (0..all).filter(|m| touches(m * 256)).count();
    let last = records.last().unwrap();
    // The gap is s2's (issue #38): the segments that touch it lack s2
    // alone, and s1's and s3's PSDs keep them; the three-channel
    // estimates, which need all three, rest on the others.
    assert_eq!(last["segments"].as_u64().unwrap() as usize, all);
    assert_eq!(last["segments_dropped"], 0);
    assert_eq!(count + dropped, all);
    assert_eq!(
        last["health"][1]["segments_missing"].as_u64().unwrap() as usize,
        dropped
    );
    for c in last["channels"].as_array().unwrap() {
        assert_eq!(
            c["segments"].as_u64().unwrap() as usize,
            count,
            "{}",
            c["id"]
        );
    }
    let k_eff = last["channels"][0]["k_eff"].as_f64().unwrap();
    let s2 = &last["health"][1]["stream"];
    assert_eq!(s2["frames_lost"], 3);
    assert_eq!(s2["gap_samples"], 150);

    let ids = [
        "s1.x", "s1.y", "s1.z", "s2.x", "s2.y", "s2.z", "s3.x", "s3.y", "s3.z",
    ];
    for (a, id) in ids.iter().enumerate() {
        let psd = column(&csv, &format!("{id}.psd"));
        let three = column(&csv, &format!("{id}.noise_three_channel"));
        let (j, k) = ((a + 3) % 9, (a + 6) % 9);
        for bin in 1..=256 {
            let want = direct[a][a][bin].re;
            let own = if (3..6).contains(&a) {
                want
            } else {
                whole_record[a][a][bin].re
            };
            assert!((psd[bin] / own - 1.0).abs() < 1e-9, "{id} bin {bin}: psd");
            let s = |p: usize, q: usize| direct[p][q][bin];
            // huddle corrects the finite-sample bias (see estimate::Sampling).
            let n = (s(a, a) - s(a, j) * s(k, a) / s(k, j)).re * k_eff / (k_eff - 1.0);
            assert!(
                (three[bin] - n).abs() < 1e-6 * want,
                "{id} bin {bin}: three-channel"
            );
        }
    }
}

#[test]
fn output_files_and_table() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = simulate(
        tmp.path(),
        &scenario(300.0, "", "segment_len = 256\nupdate_every_s = 60.0"),
    );
    let out = tmp.path().join("out");
    let o = replay_ok(&dir, &out, &[]);
    let table = stdout(&o);
    for want in [
        "s1.x",
        "3-chan dB",
        "multi dB",
        "relative to the first sensor",
        "s2         rotation 4.1",
    ] {
        assert!(table.contains(want), "missing {want:?} in\n{table}");
    }
    let csv = read_csv(&out.join("spectra.csv"));
    // Each value column is followed by its 90 % interval.
    assert_eq!(csv.len(), 1 + 9 * 4 * 3);
    assert_eq!(csv[0].1.len(), 129);
    let names: Vec<&str> = csv[1..13].iter().map(|c| c.0.as_str()).collect();
    assert_eq!(
        names,
        [
            "s1.x.psd",
            "s1.x.psd_lo90",
            "s1.x.psd_hi90",
            "s1.x.noise_three_channel",
            "s1.x.noise_three_channel_lo90",
            "s1.x.noise_three_channel_hi90",
            "s1.x.noise_three_channel_rotated",
            "s1.x.noise_three_channel_rotated_lo90",
            "s1.x.noise_three_channel_rotated_hi90",
            "s1.x.noise_multi_axis",
            "s1.x.noise_multi_axis_lo90",
            "s1.x.noise_multi_axis_hi90"
        ]
    );
    for k in 1..129 {
        let (p, lo, hi) = (csv[1].1[k], csv[2].1[k], csv[3].1[k]);
        assert!(lo < p && p < hi, "bin {k}: {lo} {p} {hi}");
    }
    let text = std::fs::read_to_string(out.join("estimates.jsonl")).unwrap();
    let records: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(records.len(), 300 / 60 + 1);
    let r = &records[0];
    assert_eq!(r["window_start"], "2026-01-01T00:00:00.000000000Z");
    // Segments of 256 every 128 samples that end within the first 60 s.
    assert_eq!(r["segments"], (6000 - 256) / 128 + 1);
    let band = &r["channels"][0]["bands"][0];
    assert_eq!(band["band_hz"], serde_json::json!([1.0, 10.0]));
    for key in ["psd_db", "psd_rms"] {
        assert!(band[key].is_number(), "{key}");
    }
    for key in ["noise_db", "noise_rms", "snr_db"] {
        assert!(band["multi_axis"][key].is_number(), "multi_axis.{key}");
    }
    // s1 lies between s2 (yaw +4) and s3 (yaw -3): its three-channel x
    // estimate comes out <= 0 (method.md), counted and left out of dB.
    let three = &band["three_channel"];
    assert_eq!(three["nonpositive_bins"], band["bins"]);
    assert_eq!(three["noise_db"], serde_json::Value::Null);
    let z3 = &r["channels"][8]["bands"][0]["three_channel"];
    assert_eq!(r["channels"][8]["id"], "s3.z");
    for key in ["noise_db", "noise_rms", "snr_db"] {
        assert!(z3[key].is_number(), "three_channel.{key}");
    }
    assert!(band["coherence"]["s2"].as_f64().unwrap() > 0.9);
    // RMS is the square root of the PSD integrated over the band.
    let psd = column(&csv, "s1.x.psd");
    let last = records.last().unwrap();
    let df = 100.0 / 256.0;
    let sum: f64 = (1..=128)
        .filter(|&k| (1.0..=10.0).contains(&(k as f64 * df)))
        .map(|k| psd[k])
        .sum();
    let rms = last["channels"][0]["bands"][0]["psd_rms"].as_f64().unwrap();
    assert!(((sum * df).sqrt() / rms - 1.0).abs() < 1e-12);
    // A replay again starts the outputs afresh.
    replay(&dir, &out);
    let again = std::fs::read_to_string(out.join("estimates.jsonl")).unwrap();
    assert_eq!(again.lines().count(), records.len());
}

#[test]
fn replay_refuses_what_it_cannot_use() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = simulate(tmp.path(), &scenario(30.0, "", "segment_len = 256"));
    let out = tmp.path().join("out");
    let run = |args: &[&str]| {
        let mut all = vec![
            "replay",
            dir.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ];
        all.extend_from_slice(args);
        let o = huddle(&all);
        assert!(!o.status.success());
        stderr(&o)
    };
    let config = Config::from_file(&dir.join("huddle.toml")).unwrap();
    let write = |c: &Config| {
        let p = tmp.path().join("other.toml");
        std::fs::write(&p, c.to_toml()).unwrap();
        p.to_str().unwrap().to_string()
    };

    let mut two = config.clone();
    two.sensor[1].channels.pop();
    two.sensor[1].counts_per_unit.pop();
    let e = run(&["--config", &write(&two)]);
    assert!(
        e.contains("s2.bin: near byte") && e.contains("3 channels, the config gives 2"),
        "{e}"
    );
    assert!(e.contains("fix sensor \"s2\"'s channels"), "{e}");

    let mut rate = config.clone();
    rate.sample_rate_hz = 50.0;
    rate.output.bands_hz = vec![[1.0, 10.0]];
    let e = run(&["--config", &write(&rate)]);
    assert!(
        e.contains("says 100 Hz") && e.contains("set sample_rate_hz = 100"),
        "{e}"
    );

    let mut long = config.clone();
    long.spectra.segment_len = 8192;
    let e = run(&["--config", &write(&long)]);
    assert!(
        e.contains("too little aligned data for one segment: 3000 samples"),
        "{e}"
    );
    assert!(e.contains("lower segment_len"), "{e}");

    std::fs::rename(dir.join("s3.bin"), dir.join("s3.moved")).unwrap();
    let e = run(&[]);
    assert!(
        e.contains("missing capture(s)") && e.contains("s3.bin"),
        "{e}"
    );

    let e = run(&["--speed", "fast"]);
    assert!(e.contains("--speed \"fast\""), "{e}");
}

#[test]
fn speed_paces_the_replay() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = simulate(tmp.path(), &scenario(12.0, "", "segment_len = 256"));
    let out = tmp.path().join("out");
    let t = std::time::Instant::now();
    let o = huddle(&[
        "replay",
        dir.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--speed",
        "10",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        t.elapsed().as_secs_f64() > 1.0,
        "12 s of data at 10x took {:?}",
        t.elapsed()
    );
}

/// `output.spectra_max_hz` keeps only the bins up to it (and the bands):
/// every record is the same, to the last digit, and spectra.csv is the
/// first rows of the full one.
#[test]
fn spectra_max_hz_keeps_the_records_and_cuts_spectra_to_its_bins() {
    let tmp = tempfile::tempdir().unwrap();
    let demo = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/demo");
    let (full, full_records) = replay(&demo, &tmp.path().join("full"));
    let mut config = Config::from_file(&demo.join("huddle.toml")).unwrap();
    config.output.spectra_max_hz = Some(30.0);
    let cut_dir = tmp.path().join("cut-fixture");
    std::fs::create_dir_all(&cut_dir).unwrap();
    for f in ["s1.bin", "s2.bin", "s3.bin"] {
        std::fs::copy(demo.join(f), cut_dir.join(f)).unwrap();
    }
    std::fs::write(cut_dir.join("huddle.toml"), config.to_toml()).unwrap();
    let (cut, cut_records) = replay(&cut_dir, &tmp.path().join("cut"));
    // The bands reach 50 Hz, above 30: the spectra keep up to 50 Hz.
    let freqs = column(&cut, "freq_hz");
    let df = 200.0 / 4096.0;
    assert_eq!(freqs.len(), (50.0 / df) as usize + 1);
    assert!(freqs.len() < column(&full, "freq_hz").len());
    for (name, values) in &cut {
        let whole = column(&full, name);
        // Bit for bit, the de-rotated three-channel too: spectra.csv
        // rotates by the relative responses fit over the bands.
        for (k, (a, b)) in values.iter().zip(whole).enumerate() {
            assert!(
                a == b || (a.is_nan() && b.is_nan()),
                "{name} bin {k}: {a} vs {b}"
            );
        }
    }
    assert_eq!(cut_records.len(), full_records.len());
    for (a, b) in cut_records.iter().zip(&full_records) {
        assert_eq!(a["channels"], b["channels"]);
        assert_eq!(a["relative_response"], b["relative_response"]);
    }
}

/// The demo with its bands cut to 10 Hz in a fixture of its own, with
/// `output.spectra_step = step`; returns spectra.csv and the records.
fn replay_with_step(
    tmp: &Path,
    step: usize,
    args: &[&str],
) -> (Vec<(String, Vec<f64>)>, Vec<serde_json::Value>) {
    let demo = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/demo");
    let mut config = Config::from_file(&demo.join("huddle.toml")).unwrap();
    config.output.bands_hz = vec![[0.1, 1.0], [1.0, 10.0]];
    config.output.spectra_step = Some(step);
    let dir = tmp.join(format!("step-{step}"));
    std::fs::create_dir_all(&dir).unwrap();
    for f in ["s1.bin", "s2.bin", "s3.bin"] {
        std::fs::copy(demo.join(f), dir.join(f)).unwrap();
    }
    std::fs::write(dir.join("huddle.toml"), config.to_toml()).unwrap();
    let out = tmp.join(format!("out-{step}-{}", args.len()));
    replay_ok(&dir, &out, args);
    let spectra = read_csv(&out.join("spectra.csv"));
    let records = std::fs::read_to_string(out.join("estimates.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    (spectra, records)
}

/// Above the records' bins spectra.csv keeps every `spectra_step`-th bin,
/// with the very values a spectra.csv of every bin has there, at full
/// speed and paced (the daemon's way); the records do not change.
#[test]
fn spectra_step_keeps_every_nth_bin_above_the_records_with_the_same_values() {
    let tmp = tempfile::tempdir().unwrap();
    let (every, every_records) = replay_with_step(tmp.path(), 1, &[]);
    let df = 200.0 / 4096.0;
    // The records end at 10 Hz, bin 204: the window keeps bins 0..=204.
    let dense = (10.0 / df) as usize + 1;
    let every_f = column(&every, "freq_hz").to_vec();
    assert_eq!(every_f.len(), 2049);
    for args in [&[][..], &["--speed", "100000"][..]] {
        let (stepped, records) = replay_with_step(tmp.path(), 4, args);
        let freqs = column(&stepped, "freq_hz");
        let bins: Vec<usize> = (0..dense).chain((dense..2049).step_by(4)).collect();
        assert_eq!(freqs.len(), bins.len(), "{args:?}");
        for (name, values) in &stepped {
            let whole = column(&every, name);
            for (v, &k) in values.iter().zip(&bins) {
                let w = whole[k];
                assert!(
                    *v == w || (v.is_nan() && w.is_nan()),
                    "{name} at bin {k} ({args:?}): {v} vs {w}"
                );
            }
        }
        assert_eq!(records.len(), every_records.len());
        for (a, b) in records.iter().zip(&every_records) {
            assert_eq!(a["channels"], b["channels"]);
            assert_eq!(a["relative_response"], b["relative_response"]);
        }
    }
}

/// `huddle plot` on a stepped spectra.csv: its title says where the rows
/// thin out, and a truth overlay is taken at the rows' own frequencies,
/// not row by row.
#[test]
fn a_plot_of_a_stepped_grid_takes_the_truth_at_its_frequencies() {
    let tmp = tempfile::tempdir().unwrap();
    let (stepped, _) = replay_with_step(tmp.path(), 4, &[]);
    let demo = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/demo");
    let data = huddle::view::plot::PlotData::load(&tmp.path().join("out-4-0"))
        .unwrap()
        .with_truth(&demo)
        .unwrap();
    assert!(
        data.title.contains("(a row per 4 above 10.0 Hz)"),
        "{}",
        data.title
    );
    let truth = read_csv(&demo.join("truth.csv"));
    let truth_f = column(&truth, "freq_hz");
    let freqs = column(&stepped, "freq_hz");
    assert_eq!(data.freqs, freqs);
    for c in &data.channels {
        let overlay = c.truth.as_ref().expect("a truth for every channel");
        let expected = column(&truth, &c.id);
        for (j, f) in freqs.iter().enumerate() {
            let k = truth_f
                .iter()
                .position(|t| t == f)
                .expect("a bin of the truth");
            assert_eq!(overlay[j], expected[k], "{} at {f} Hz", c.id);
        }
    }
}

/// With responses removed, the whole record's matrix on a stepped grid is
/// the every-bin one at the grid's bins: each bin is divided by its own
/// response, not by its neighbour's.
#[test]
fn a_stepped_grid_removes_each_bins_own_response() {
    let demo = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/demo");
    let mut config = Config::from_file(&demo.join("huddle.toml")).unwrap();
    config.output.bands_hz = vec![[0.1, 1.0], [1.0, 10.0]];
    let bins = config.spectra.segment_len / 2 + 1;
    // 1/H different at every bin and channel.
    let responses = huddle::format::response::ChannelResponses {
        inverse: (0..9)
            .map(|a| {
                (0..bins)
                    .map(|k| {
                        Complex64::from_polar(1.0 + (a * 7 + k) as f64 * 1e-3, k as f64 * 0.01)
                    })
                    .collect()
            })
            .collect(),
        quantity: huddle::config::Quantity::Acceleration,
        unit: "m/s^2",
        valid_until: None,
    };
    let mut matrix = |step: usize| {
        config.output.spectra_step = Some(step);
        let mut pipeline = Pipeline::with_responses(
            &config,
            Some(responses.clone()),
            huddle::pipeline::SpectraEvery::End,
        );
        for (s, sensor) in config.sensor.iter().enumerate() {
            let path = huddle::source::fixture::capture_path(&demo, sensor);
            let mut src = CaptureFile::open(&path, BoardDecoder::binary()).unwrap();
            while let Some(b) = src.next_block().unwrap() {
                pipeline.push(s, &b).unwrap();
            }
        }
        pipeline.finish().1.unwrap().estimates.matrix
    };
    let (every, stepped) = (matrix(1), matrix(5));
    let grid: Vec<usize> = huddle::pipeline::plan::spectra_grid(&config)
        .bins()
        .collect();
    assert_eq!(huddle::pipeline::plan::spectra_grid(&config).step, 5);
    assert_eq!(stepped.bins(), grid.len());
    for (i, &k) in grid.iter().enumerate() {
        assert_eq!(stepped.freqs[i], every.freqs[k]);
        for a in 0..9 {
            for b in 0..9 {
                assert_eq!(stepped.get(i, a, b), every.get(k, a, b), "bin {k}, {a} {b}");
            }
        }
    }
}

/// A replay at full speed sums its window over the records' bins only, and
/// shares the transforms between the two cores; a paced replay keeps the
/// window at every bin, as the daemon does. The records and the final
/// spectra must not tell them apart, to the last bit.
#[test]
fn a_full_speed_replay_gives_what_a_paced_one_gives() {
    let tmp = tempfile::tempdir().unwrap();
    let demo = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/demo");
    let (fast, fast_records) = replay(&demo, &tmp.path().join("fast"));
    let paced_out = tmp.path().join("paced");
    replay_ok(&demo, &paced_out, &["--speed", "100000"]);
    let paced = read_csv(&paced_out.join("spectra.csv"));
    let paced_records: Vec<serde_json::Value> =
        std::fs::read_to_string(paced_out.join("estimates.jsonl"))
            .unwrap()
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect();
    assert_eq!(fast_records.len(), paced_records.len());
    for (a, b) in fast_records.iter().zip(&paced_records) {
        for key in ["channels", "relative_response", "segments", "start", "end"] {
            assert_eq!(a[key], b[key], "{key}");
        }
    }
    assert_eq!(fast, paced, "the final spectra");
}

/// A catch-up: far more updates fall due while blocks are pushed than the
/// worker can queue (64), and nobody takes them until the end (as a
/// daemon's processor draining a SeedLink ring's minutes in one go). The
/// pipeline must take the worker's snapshots itself while it waits for
/// room, or the two threads wait on each other for good (issue #27).
#[test]
fn a_catch_up_with_more_updates_than_the_queue_holds_does_not_wedge() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = simulate(
        tmp.path(),
        &scenario(600.0, "", "segment_len = 256\nupdate_every_s = 3.0"),
    );
    let config = Config::from_file(&dir.join("huddle.toml")).unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let mut pipeline = Pipeline::new(&config);
        let mut sources: Vec<CaptureFile> = config
            .sensor
            .iter()
            .map(|s| {
                let path = huddle::source::fixture::capture_path(&dir, s);
                CaptureFile::open(&path, BoardDecoder::binary()).unwrap()
            })
            .collect();
        // Round robin, block by block, and no look at the updates.
        let mut live = true;
        while live {
            live = false;
            for (s, src) in sources.iter_mut().enumerate() {
                if let Some(b) = src.next_block().unwrap() {
                    pipeline.push(s, &b).unwrap();
                    live = true;
                }
            }
        }
        let asked = pipeline.requested();
        let mut got = pipeline.take_updates().len() as u64;
        let (rest, last) = pipeline.finish();
        got += rest.len() as u64 + u64::from(last.is_some());
        tx.send((asked, got)).unwrap();
    });
    let (asked, got) = rx
        .recv_timeout(std::time::Duration::from_secs(120))
        .expect("the pipeline wedged: the worker and the pusher wait on each other");
    assert!(
        asked > 150,
        "{asked} updates asked: more than the queue's 64"
    );
    // Every update asked for comes back, the final one included (finish
    // asks for one more, the history interval's, when there is one).
    assert!(got >= asked, "{got} of {asked} updates came back");
}
