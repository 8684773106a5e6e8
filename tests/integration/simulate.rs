//! `huddle simulate`: the fixture layout, determinism, and spectra that
//! match the truth it writes.

use crate::common::*;
use huddle::sim::model::{MotionModel, orientation};
use nalgebra::Vector3;

/// Noise only, every wire and sample format, per-channel floors and corners.
const NOISE_ONLY: &str = r#"
seed = 11
duration_s = 900.0
sample_rate_hz = 100.0
align = "index"

[spectra]
segment_len = 1024

[output]
bands_hz = [[0.1, 1.0]]

[[sensor]]
name = "a"
channels = ["x", "y", "z"]
counts_per_unit = 1.0e8
format = "binary"
sample_format = "i32"
noise_psd = [1.0e-14, 4.0e-14, 2.0e-13]
noise_corner_hz = [0.0, 0.5, 2.0]

[[sensor]]
name = "b"
channels = ["e", "n"]
counts_per_unit = [2.0e6, -2.0e6]
format = "binary"
sample_format = "i24"
frame_len = 37
noise_psd = 1.0e-12
noise_corner_hz = 1.0

[[sensor]]
name = "c"
channels = ["z"]
counts_per_unit = 1.0e9
format = "binary"
sample_format = "f32"
noise_psd = 3.0e-16

[[sensor]]
name = "d"
channels = ["x", "y", "z"]
counts_per_unit = 1.0e7
format = "ascii"
noise_psd = 1.0e-13
noise_corner_hz = 0.2
"#;

#[test]
fn zero_motion_welch_psd_matches_truth_within_0_3_db() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = simulate(tmp.path(), NOISE_ONLY);
    let (config, data) = read_fixture(&dir);
    let (freqs, truth) = read_truth(&dir);
    let len = config.spectra.segment_len;
    assert_eq!(freqs.len(), len / 2 + 1);
    assert_eq!(freqs[1], config.sample_rate_hz / len as f64);
    let mut col = 0;
    for (s, sensor) in data.iter().enumerate() {
        for (c, x) in sensor.iter().enumerate() {
            let (name, want) = &truth[col];
            col += 1;
            assert_eq!(
                name,
                &format!("{}.{}", config.sensor[s].name, config.sensor[s].channels[c])
            );
            let psd = welch_csd(x, x, config.sample_rate_hz, len);
            let top = (0.8 * (len / 2) as f64) as usize;
            let errors: Vec<f64> = (2..=top).map(|k| db(psd[k].re) - db(want[k])).collect();
            let m = median(errors);
            assert!(m.abs() < 0.3, "{name}: median error {m:.3} dB");
        }
    }
}

#[test]
fn fixture_layout_and_determinism() {
    let tmp = tempfile::tempdir().unwrap();
    let a = simulate(&tmp.path().join("a"), NOISE_ONLY);
    let b = simulate(&tmp.path().join("b"), NOISE_ONLY);
    for f in [
        "huddle.toml",
        "a.bin",
        "b.bin",
        "c.bin",
        "d.txt",
        "truth.csv",
        "truth.toml",
    ] {
        let x = std::fs::read(a.join(f)).unwrap();
        let y = std::fs::read(b.join(f)).unwrap();
        assert!(x == y, "{f} differs between two runs with one seed");
    }
    let c = simulate(
        &tmp.path().join("c"),
        &NOISE_ONLY.replace("seed = 11", "seed = 12"),
    );
    assert_ne!(
        std::fs::read(a.join("a.bin")).unwrap(),
        std::fs::read(c.join("a.bin")).unwrap()
    );
    // The fixture's config is a valid huddle.toml and says what the scenario said.
    let o = huddle(&["check-config", a.join("huddle.toml").to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let truth: toml::Table =
        toml::from_str(&std::fs::read_to_string(a.join("truth.toml")).unwrap()).unwrap();
    assert_eq!(truth["sensor"].as_array().unwrap().len(), 4);
}

/// With motion, the cross-spectrum of two sensors is g_i g_j u_i^T S_Z u_j:
/// the simulator's rotations, gains and motion are what truth.toml says.
#[test]
fn cross_spectra_follow_the_motion_model() {
    let scenario = r#"
seed = 5
duration_s = 3600.0
sample_rate_hz = 100.0
[motion]
background_psd = [4.0e-11, 3.0e-11, 2.0e-11]
background_corr = 0.3
background_band_hz = [0.2, 20.0]
[[motion.mode]]
freq_hz = 2.0
damping = 0.2
peak_psd = 1.0e-9
direction = [1.0, 0.5, 0.0]
[spectra]
segment_len = 512
[[sensor]]
name = "s1"
channels = ["x", "y", "z"]
counts_per_unit = 1.0e9
format = "binary"
noise_psd = 1.0e-15
[[sensor]]
name = "s2"
channels = ["x", "y", "z"]
counts_per_unit = 1.0e9
format = "binary"
orientation_deg = [20.0, 10.0, -5.0]
gain = [1.0, 2.0, 0.5]
noise_psd = 1.0e-15
[[sensor]]
name = "s3"
channels = ["x", "y", "z"]
counts_per_unit = 1.0e9
format = "binary"
noise_psd = 1.0e-15
"#;
    let tmp = tempfile::tempdir().unwrap();
    let dir = simulate(tmp.path(), scenario);
    let (config, data) = read_fixture(&dir);
    let truth: toml::Value =
        toml::from_str(&std::fs::read_to_string(dir.join("truth.toml")).unwrap()).unwrap();
    let motion: MotionModel = truth["motion"].clone().try_into().unwrap();
    let r2 = orientation([20.0, 10.0, -5.0]);
    let gains = [1.0, 2.0, 0.5];
    let fs = config.sample_rate_hz;
    let len = config.spectra.segment_len;
    for c in 0..3 {
        for d in 0..3 {
            let csd = welch_csd(&data[1][c], &data[0][d], fs, len);
            let u = r2 * Vector3::ith(c, 1.0);
            let v = Vector3::ith(d, 1.0);
            // Over the background band: the error relative to the pair's own
            // scale (scatter of the median about 0.004; a transposed or
            // mis-signed rotation makes 0.1 or more), and the ratio where the
            // coupling is strong.
            let (mut errors, mut ratios) = (Vec::new(), Vec::new());
            for (k, est) in csd.iter().enumerate() {
                let f = k as f64 * fs / len as f64;
                if !(0.5..15.0).contains(&f) {
                    continue;
                }
                let s = motion.spectral_matrix(f);
                let want = gains[c] * (u.transpose() * s * v)[0];
                let scale = gains[c] * ((u.transpose() * s * u)[0] * s[(d, d)]).sqrt();
                errors.push((est.re - want) / scale);
                if want.abs() > 0.3 * scale {
                    ratios.push(est.re / want);
                }
            }
            let e = median(errors);
            assert!(
                e.abs() < 0.015,
                "s2.{c} x s1.{d}: median error {e:.4} of scale"
            );
            if ratios.len() > 50 {
                let m = median(ratios);
                assert!((m - 1.0).abs() < 0.03, "s2.{c} x s1.{d}: ratio {m:.4}");
            }
        }
    }
}

#[test]
fn bad_scenarios_are_refused_with_where_and_why() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("bad.toml");
    let out = tmp.path().join("out");
    let run = |text: &str| {
        std::fs::write(&path, text).unwrap();
        let o = huddle(&[
            "simulate",
            path.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(!o.status.success());
        stderr(&o)
    };
    let e = run(&NOISE_ONLY.replace("sample_format = \"i24\"", "sample_format = \"i16\""));
    assert!(e.contains("bad.toml:") && e.contains("i16"), "{e}");
    let e = run(&NOISE_ONLY.replace("noise_psd = 1.0e-12", "noise_psd = [1.0e-12, 1.0, 2.0]"));
    assert!(
        e.contains("sensor[1].noise_psd") && e.contains("3 numbers for 2 channels"),
        "{e}"
    );
    let e = run(&NOISE_ONLY.replace("segment_len = 1024", "segment_len = 4"));
    assert!(e.contains("spectra.segment_len"), "{e}");
    assert!(
        !out.join("huddle.toml").exists(),
        "nothing is written for a bad scenario"
    );
}
