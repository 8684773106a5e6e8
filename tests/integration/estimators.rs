//! The estimators through `huddle replay`, against the simulator's truth and
//! the analytic biases of `docs/method.md`.

// Sensor and channel indices address several arrays at once here.
#![allow(clippy::needless_range_loop)]

use crate::common::huddle as huddle_cmd;
use crate::common::*;
use huddle::sim::model::MotionModel;
use nalgebra::{Matrix3, Vector3};

/// A huddle of three triaxial sensors with the given orientations (yaw,
/// pitch, roll), gains and delays, under broadband 3-D motion.
struct Huddle {
    orientations: [[f64; 3]; 3],
    gains: [[f64; 3]; 3],
    delays: [f64; 3],
    noise: [f64; 3],
    motion_psd: f64,
    incoherence: f64,
    duration_s: f64,
    /// The 8 Hz mode's peak PSD over `motion_psd`.
    mode_peak: f64,
    /// More `[spectra]` and `[output]` keys, and any top-level tables
    /// (`[[transient]]`), as TOML.
    spectra_keys: String,
    output_keys: String,
    tables: String,
    /// The first this many sensors are simulated (2 or 3).
    sensors: usize,
}

impl Default for Huddle {
    fn default() -> Self {
        Self {
            orientations: [[0.0; 3]; 3],
            gains: [[1.0; 3]; 3],
            delays: [0.0; 3],
            noise: [1.0e-14, 2.0e-14, 4.0e-14],
            motion_psd: 1.0e-10,
            incoherence: 0.0,
            duration_s: 1800.0,
            mode_peak: 2.0,
            spectra_keys: String::new(),
            output_keys: String::new(),
            tables: String::new(),
            sensors: 3,
        }
    }
}

const FS: f64 = 100.0;
const SEG: usize = 512;

impl Huddle {
    fn scenario(&self) -> String {
        let m = self.motion_psd;
        let mut s = format!(
            r#"
seed = 21
duration_s = {}
sample_rate_hz = {FS}
incoherence = {}
[motion]
background_psd = [{m:e}, {:e}, {:e}]
background_corr = 0.3
background_band_hz = [0.5, 25.0]
[[motion.mode]]
freq_hz = 8.0
damping = 0.2
peak_psd = {:e}
direction = [1.0, -0.5, 0.3]
[spectra]
segment_len = {SEG}
update_every_s = 300.0
{}
[output]
bands_hz = [[1.0, 10.0]]
{}
{}
"#,
            self.duration_s,
            self.incoherence,
            0.7 * m,
            0.5 * m,
            self.mode_peak * m,
            self.spectra_keys,
            self.output_keys,
            self.tables,
        );
        for i in 0..self.sensors {
            let [y, p, r] = self.orientations[i];
            let [g0, g1, g2] = self.gains[i];
            s += &format!(
                r#"
[[sensor]]
name = "s{}"
channels = ["x", "y", "z"]
counts_per_unit = 1.0e9
unit = "m/s^2"
format = "binary"
orientation_deg = [{y}, {p}, {r}]
gain = [{g0}, {g1}, {g2}]
delay_s = {}
noise_psd = {:e}
"#,
                i + 1,
                self.delays[i],
                self.noise[i]
            );
        }
        s
    }

    /// Simulates and replays; returns (spectra.csv, truth.csv, truth.toml, records).
    fn run(&self, tmp: &std::path::Path) -> Run {
        let dir = simulate(tmp, &self.scenario());
        let (spectra, records) = replay(&dir, &tmp.join("out"));
        let truth = read_csv(&dir.join("truth.csv"));
        let truth_toml = read_truth_toml(&dir);
        Run {
            spectra,
            truth,
            truth_toml,
            records,
        }
    }
}

struct Run {
    spectra: Vec<(String, Vec<f64>)>,
    truth: Vec<(String, Vec<f64>)>,
    truth_toml: toml::Value,
    records: Vec<serde_json::Value>,
}

impl Run {
    fn motion(&self) -> MotionModel {
        self.truth_toml["motion"].clone().try_into().unwrap()
    }

    /// Channel c's axis vector and gain of sensor s (0-based).
    fn axis(&self, s: usize, c: usize) -> (Vector3<f64>, f64) {
        let sensor = &self.truth_toml["sensor"][s];
        let u: Vec<f64> = sensor["channel_axes"][c]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_float().unwrap())
            .collect();
        let g = sensor["gain"][c].as_float().unwrap();
        (Vector3::new(u[0], u[1], u[2]), g)
    }

    fn freqs(&self) -> &[f64] {
        column(&self.spectra, "freq_hz")
    }
}

fn quad(u: &Vector3<f64>, s: &Matrix3<f64>, v: &Vector3<f64>) -> f64 {
    (u.transpose() * s * v)[0]
}

const CHANNELS: [&str; 3] = ["x", "y", "z"];

/// Median dB error of an estimate against truth over the bins where the
/// motion felt by the channel is above its noise.
fn median_db_error(run: &Run, s: usize, c: usize, method: &str) -> f64 {
    let id = format!("s{}.{}", s + 1, CHANNELS[c]);
    let est = column(&run.spectra, &format!("{id}.noise_{method}"));
    let truth = column(&run.truth, &id);
    let motion = run.motion();
    let (u, g) = run.axis(s, c);
    let errors: Vec<f64> = run
        .freqs()
        .iter()
        .enumerate()
        .filter(|&(k, &f)| k > 0 && g * g * quad(&u, &motion.spectral_matrix(f), &u) > truth[k])
        .map(|(k, _)| db(est[k] / truth[k]))
        .collect();
    assert!(
        errors.len() > 100,
        "{id}: only {} bins with motion above noise",
        errors.len()
    );
    let m = median(errors);
    assert!(
        m.is_finite(),
        "{id} {method}: non-positive estimates in the band"
    );
    m
}

#[test]
fn co_aligned_both_methods_within_half_a_db_up_to_60_db_snr() {
    let tmp = tempfile::tempdir().unwrap();
    // Motion 1e-8 over noise 1e-14..4e-14: SNR from 0 to 60 dB across the band.
    let run = Huddle {
        motion_psd: 1.0e-8,
        ..Default::default()
    }
    .run(tmp.path());
    for s in 0..3 {
        for c in 0..3 {
            for method in ["three_channel", "multi_axis"] {
                let e = median_db_error(&run, s, c, method);
                assert!(
                    e.abs() < 0.5,
                    "s{}.{} {method}: {e:.3} dB",
                    s + 1,
                    CHANNELS[c]
                );
            }
        }
    }
    // Every record is complete JSON; the last is the cumulative one.
    let last = run.records.last().unwrap();
    assert_eq!(last["final"], true);
    assert_eq!(last["cumulative"], true);
    assert!(
        run.records[..run.records.len() - 1]
            .iter()
            .all(|r| r["final"] == false)
    );
    assert_eq!(run.records.len(), 1800 / 300 + 1);
    assert_eq!(run.freqs().len(), SEG / 2 + 1);
}

/// The three-channel estimate of sensor i, channel c, predicted for the
/// geometry: noise plus `B_i = g_i^2 det([u_i u_k]^T S_Z [u_i u_j]) / (u_k^T S_Z u_j)`.
fn check_three_channel_bias(run: &Run, label: &str) {
    let motion = run.motion();
    let mut checked = 0;
    for i in 0..3 {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        for c in 0..3 {
            let id = format!("s{}.{}", i + 1, CHANNELS[c]);
            let est = column(&run.spectra, &format!("{id}.noise_three_channel"));
            let truth = column(&run.truth, &id);
            let (ui, gi) = run.axis(i, c);
            let (uj, _) = run.axis(j, c);
            let (uk, _) = run.axis(k, c);
            let mut ratios = Vec::new();
            for (b, &f) in run.freqs().iter().enumerate().skip(1) {
                let s = motion.spectral_matrix(f);
                let det = quad(&ui, &s, &ui) * quad(&uk, &s, &uj)
                    - quad(&ui, &s, &uj) * quad(&uk, &s, &ui);
                let bias = gi * gi * det / quad(&uk, &s, &uj);
                if bias.abs() > truth[b] {
                    ratios.push(est[b] / (truth[b] + bias));
                }
            }
            if ratios.len() < 50 {
                continue;
            }
            checked += 1;
            let m = median(ratios);
            assert!(
                m > 0.0 && db(m).abs() < 1.0,
                "{label} {id}: three-channel / predicted = {m:.3}"
            );
        }
    }
    assert!(
        checked >= 3,
        "{label}: the bias exceeds the noise on too few channels"
    );
}

fn check_multi_axis(run: &Run, label: &str) {
    for s in 0..3 {
        for c in 0..3 {
            let e = median_db_error(run, s, c, "multi_axis");
            assert!(
                e.abs() < 0.5,
                "{label} s{}.{}: multi-axis off by {e:.3} dB",
                s + 1,
                CHANNELS[c]
            );
        }
    }
}

/// The three-channel estimate with the other sensors rotated onto each
/// by the estimated relative responses: within 0.5 dB at any orientation.
fn check_rotated_three_channel(run: &Run, label: &str) {
    for s in 0..3 {
        for c in 0..3 {
            let e = median_db_error(run, s, c, "three_channel_rotated");
            assert!(
                e.abs() < 0.5,
                "{label} s{}.{}: rotated three-channel off by {e:.3} dB",
                s + 1,
                CHANNELS[c]
            );
        }
    }
}

#[test]
fn misaligned_by_one_degree() {
    let tmp = tempfile::tempdir().unwrap();
    let run = Huddle {
        // s2 yawed by 1 degree, s3 pitched by 1 degree.
        orientations: [[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        motion_psd: 1.0e-8,
        ..Default::default()
    }
    .run(tmp.path());
    check_multi_axis(&run, "1 deg");
    check_three_channel_bias(&run, "1 deg");
}

#[test]
fn misaligned_by_five_degrees() {
    let tmp = tempfile::tempdir().unwrap();
    let run = Huddle {
        orientations: [[0.0; 3], [5.0, 0.0, 0.0], [-2.0, 0.0, 0.0]],
        ..Default::default()
    }
    .run(tmp.path());
    check_multi_axis(&run, "5 deg");
    check_rotated_three_channel(&run, "5 deg");
    check_three_channel_bias(&run, "5 deg");
}

#[test]
fn random_yaw_pitch_and_roll() {
    let tmp = tempfile::tempdir().unwrap();
    let run = Huddle {
        orientations: [[12.0, -3.0, 2.0], [-31.0, 4.5, -1.0], [57.0, 1.0, 6.0]],
        gains: [[1.0, 0.98, 1.03], [1.1, 1.0, 0.95], [0.9, 1.05, 1.0]],
        ..Default::default()
    }
    .run(tmp.path());
    check_multi_axis(&run, "random");
    check_rotated_three_channel(&run, "random");
    check_three_channel_bias(&run, "random");
}

#[test]
fn multi_axis_holds_at_70_db_snr() {
    let tmp = tempfile::tempdir().unwrap();
    let run = Huddle {
        orientations: [[0.0, 0.0, 0.0], [20.0, 2.0, -3.0], [-15.0, -1.0, 4.0]],
        noise: [1.0e-15, 1.0e-15, 2.0e-15],
        motion_psd: 1.0e-8,
        ..Default::default()
    }
    .run(tmp.path());
    // The band really reaches 70 dB.
    let last = run.records.last().unwrap();
    let snr = last["channels"][0]["bands"][0]["multi_axis"]["snr_db"]
        .as_f64()
        .unwrap();
    assert!(snr > 68.0, "band SNR {snr:.1} dB");
    check_multi_axis(&run, "70 dB");
    check_rotated_three_channel(&run, "70 dB");
}

#[test]
fn spatial_incoherence_bias_of_the_three_channel_method() {
    let tmp = tempfile::tempdir().unwrap();
    let r = 0.003;
    let run = Huddle {
        incoherence: r,
        ..Default::default()
    }
    .run(tmp.path());
    // c = 1 - r between every pair: B = g^2 S (1 - c c / c) = g^2 S r.
    let motion = run.motion();
    for s in 0..3 {
        for c in 0..3 {
            let id = format!("s{}.{}", s + 1, CHANNELS[c]);
            let est = column(&run.spectra, &format!("{id}.noise_three_channel"));
            let truth = column(&run.truth, &id);
            let (u, g) = run.axis(s, c);
            let ratios: Vec<f64> = run
                .freqs()
                .iter()
                .enumerate()
                .skip(1)
                .filter_map(|(k, &f)| {
                    let bias = g * g * quad(&u, &motion.spectral_matrix(f), &u) * r;
                    (bias > truth[k]).then(|| est[k] / (truth[k] + bias))
                })
                .collect();
            assert!(ratios.len() > 100, "{id}");
            let m = median(ratios);
            assert!(
                db(m).abs() < 1.0,
                "{id}: three-channel / predicted = {m:.3}"
            );
        }
    }
}

/// `coherence_limited` on every multi-axis band of the final record, and
/// the incoherence it reports.
fn coherence_flags(run: &Run, method: &str) -> Vec<(String, bool, Option<f64>)> {
    let last = run.records.last().unwrap();
    let mut out = Vec::new();
    for ch in last["channels"].as_array().unwrap() {
        let m = &ch["bands"][0][method];
        out.push((
            ch["id"].as_str().unwrap().to_string(),
            m["coherence_limited"].as_bool().unwrap(),
            m["motion_incoherence_db"].as_f64(),
        ));
    }
    out
}

#[test]
fn a_floor_set_by_incoherent_motion_is_flagged_and_a_sensor_floor_is_not() {
    let tmp = tempfile::tempdir().unwrap();
    // Motion 40 dB above the sensors, 1 % of it incoherent between them:
    // every floor is the motion's -20 dB, not the sensor's. A strong 8 Hz
    // mode gives the PSD the shape the rule needs to see.
    let limited = Huddle {
        incoherence: 0.01,
        mode_peak: 20.0,
        orientations: [[0.0; 3], [25.0, 3.0, -2.0], [-60.0, 1.0, 4.0]],
        ..Default::default()
    }
    .run(&tmp.path().join("limited"));
    for (id, flagged, incoherence) in coherence_flags(&limited, "multi_axis") {
        assert!(flagged, "{id}: not flagged");
        let x = incoherence.unwrap();
        assert!(
            (x + 20.0).abs() < 1.5,
            "{id}: incoherence {x:.2} dB, truth -20"
        );
    }
    // The same huddle, coherent: the floors are the sensors' own.
    let sensor = Huddle {
        mode_peak: 20.0,
        orientations: [[0.0; 3], [25.0, 3.0, -2.0], [-60.0, 1.0, 4.0]],
        ..Default::default()
    }
    .run(&tmp.path().join("sensor"));
    for (id, flagged, _) in coherence_flags(&sensor, "multi_axis") {
        assert!(!flagged, "{id}: flagged although its floor is its own");
    }
}

/// The history lines of a run's output directory.
fn history(tmp: &std::path::Path) -> Vec<serde_json::Value> {
    std::fs::read_to_string(tmp.join("out/noise-history.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn noise_history_per_interval_and_transients_left_out() {
    let tmp = tempfile::tempdir().unwrap();
    // Three hours in six half-hour intervals; in the second and fifth, two
    // 20 s bursts 40 dB above the background at 3 Hz, as from footsteps.
    let bursts: String = [2000.0, 2500.0, 7500.0, 8000.0]
        .iter()
        .map(|t| {
            format!(
                "[[transient]]\nat_s = {t}\nduration_s = 20.0\nfreq_hz = 3.0\namplitude = 3.0e-3\ndirection = [1.0, 0.5, 1.0]\n"
            )
        })
        .collect();
    let huddle = |reject: bool| Huddle {
        duration_s: 10800.0,
        spectra_keys: format!("reject_transients = {reject}"),
        output_keys: "history_every_s = 1800.0".into(),
        tables: bursts.clone(),
        ..Default::default()
    };
    let kept = huddle(false).run(&tmp.path().join("kept"));
    let left_out = huddle(true).run(&tmp.path().join("left-out"));
    let (kept_h, left_h) = (
        history(&tmp.path().join("kept")),
        history(&tmp.path().join("left-out")),
    );
    assert_eq!(kept_h.len(), 6, "six half-hour intervals");
    assert_eq!(left_h.len(), 6);
    let band = |line: &serde_json::Value, ch: usize, key: &str| -> f64 {
        let b = &line["channels"][ch]["bands"][0];
        match key {
            "psd" => b["psd_db"].as_f64().unwrap(),
            m => b[m]["noise_db"].as_f64().unwrap(),
        }
    };
    // Every interval's multi-axis floor is the truth's (each interval is
    // an estimate of its own, ~700 segments), and covered by its interval.
    let freqs = left_out.freqs().to_vec();
    let truth_db = |ch: usize| {
        let id = format!("s{}.{}", ch / 3 + 1, CHANNELS[ch % 3]);
        let t = column(&left_out.truth, &id);
        let bins: Vec<usize> = (1..freqs.len())
            .filter(|&k| (1.0..=10.0).contains(&freqs[k]))
            .collect();
        db(bins.iter().map(|&k| t[k]).sum::<f64>() / bins.len() as f64)
    };
    for (i, line) in left_h.iter().enumerate() {
        let transients = line["segments_transient"].as_u64().unwrap();
        let hit = i == 1 || i == 4;
        assert_eq!(hit, transients > 0, "interval {i}: {transients} transients");
        if hit {
            // Two 20 s bursts, Hann-tapered, among 2.56 s steps: up to 10
            // segments touch each; those that catch only an edge stay.
            assert!(
                (10..=22).contains(&transients),
                "interval {i}: {transients}"
            );
        }
        for ch in 0..9 {
            let err = band(line, ch, "multi_axis") - truth_db(ch);
            assert!(err.abs() < 0.5, "interval {i} channel {ch}: {err:.2} dB");
            // Without the bursts, the PSD is the background's.
            let psd_gap = band(line, ch, "psd") - band(&left_h[0], ch, "psd");
            assert!(
                psd_gap.abs() < 0.5,
                "interval {i} channel {ch}: PSD {psd_gap:+.2} dB"
            );
        }
        assert_eq!(
            line["freqs_hz"].as_array().unwrap().len(),
            line["channels"][0]["noise_db"].as_array().unwrap().len()
        );
    }
    // Kept, the bursts raise the PSD of their intervals far above the others.
    for i in [1, 4] {
        let raised = band(&kept_h[i], 2, "psd") - band(&kept_h[0], 2, "psd");
        assert!(raised > 6.0, "interval {i}: PSD only {raised:+.1} dB");
        assert_eq!(kept_h[i]["segments_transient"], 0);
    }
    let total = left_out.records.last().unwrap()["segments_transient"]
        .as_u64()
        .unwrap();
    assert!((20..=44).contains(&total), "{total} transients in all");
    assert_eq!(kept.records.last().unwrap()["segments_transient"], 0);

    // The history plot draws from the file, at the size asked for.
    let png = tmp.path().join("history.png");
    let o = huddle_cmd(&[
        "plot",
        tmp.path().join("left-out/out").to_str().unwrap(),
        "--history",
        "-o",
        png.to_str().unwrap(),
        "--width",
        "900",
        "--height",
        "700",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("6 intervals"), "{}", stdout(&o));
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&png).unwrap()));
    let info = decoder.read_info().unwrap();
    assert_eq!((info.info().width, info.info().height), (900, 700));
}

#[test]
fn relative_rotation_gain_and_time_offset() {
    let tmp = tempfile::tempdir().unwrap();
    let h = Huddle {
        orientations: [[0.0; 3], [3.0, -1.0, 2.0], [-7.0, 0.5, -0.5]],
        gains: [[1.0; 3], [1.002, 0.997, 1.01], [0.99, 1.0, 1.004]],
        delays: [0.0, 0.0, 0.0123],
        noise: [1.0e-15, 1.0e-15, 1.0e-15],
        ..Default::default()
    };
    assert_relative_responses(&h, &h.run(tmp.path()), 0.001);
}

/// Issue #23, item 4: two sensors get their relative rotation, gains and
/// timing too, from the mean of `S_ij S_jj^-1` and `S_ii S_ji^-1` where the
/// motion dominates (its bias is half the difference of the two noise
/// ratios: at 40 dB SNR and noise 1 and 3 units, 1e-4).
#[test]
fn two_sensors_give_their_relative_rotation_gain_and_time_offset() {
    let tmp = tempfile::tempdir().unwrap();
    let h = Huddle {
        orientations: [[0.0; 3], [3.0, -1.0, 2.0], [0.0; 3]],
        gains: [[1.0; 3], [1.002, 0.997, 1.01], [1.0; 3]],
        delays: [0.0, 0.0123, 0.0],
        noise: [1.0e-15, 3.0e-15, 0.0],
        sensors: 2,
        ..Default::default()
    };
    let run = h.run(tmp.path());
    assert_relative_responses(&h, &run, 0.001);
}

/// Every sensor's relative response against the first is `h`'s: angles
/// within 0.05 degrees, gains within `gain_tol` (relative), time offsets
/// within a tenth of a sample.
fn assert_relative_responses(h: &Huddle, run: &Run, gain_tol: f64) {
    let last = run.records.last().unwrap();
    let responses = last["relative_response"].as_array().unwrap();
    assert_eq!(responses.len(), h.sensors - 1, "{last}");
    for (s, r) in responses.iter().enumerate() {
        let i = s + 1;
        assert_eq!(r["sensor"], format!("s{}", i + 1));
        assert_eq!(r["reference"], "s1");
        let [y, p, rl] = h.orientations[i];
        for (key, want) in [("yaw_deg", y), ("pitch_deg", p), ("roll_deg", rl)] {
            let got = r[key].as_f64().unwrap();
            assert!(
                (got - want).abs() < 0.05,
                "s{}: {key} {got:.4} vs {want}",
                i + 1
            );
        }
        let rot = huddle::sim::model::orientation(h.orientations[i]);
        let angle = ((rot.trace() - 1.0) / 2.0).acos().to_degrees();
        let got = r["rotation_deg"].as_f64().unwrap();
        assert!(
            (got - angle).abs() < 0.05,
            "s{}: rotation {got:.4} vs {angle:.4}",
            i + 1
        );
        for c in 0..3 {
            let got = r["gain"][c].as_f64().unwrap();
            let want = h.gains[i][c];
            assert!(
                (got / want - 1.0).abs() < gain_tol,
                "s{}: gain {got:.5} vs {want}",
                i + 1
            );
        }
        let got = r["time_offset_s"].as_f64().unwrap();
        let want = h.delays[i];
        assert!(
            (got - want).abs() < 0.1 / FS,
            "s{}: time offset {got:.6} vs {want}",
            i + 1
        );
    }
}

/// The finite-sample bias correction, by Monte Carlo through the simulator
/// and the pipeline (Hann, 50 % overlap: K_eff = K / 1.056): co-aligned
/// sensors at 30 dB SNR, 13 to 350 segments. The median band error of each
/// method, pooled over channels and realizations, is within 0.05 dB of zero;
/// without the correction it is the -n/K of the theory.
#[test]
fn bias_correction_by_monte_carlo() {
    use huddle::driver::replay::{Speed, replay};
    use huddle::sim::scenario::Scenario;
    let tmp = tempfile::tempdir().unwrap();
    let seg = 1024;
    let band = [2.0, 45.0];
    let text = |correct: bool| {
        let mut s = format!(
            "seed = 1\nduration_s = 60.0\nsample_rate_hz = 100.0\n[motion]\nbackground_psd = [1.0e-10, 0.8e-10, 0.6e-10]\nbackground_corr = 0.3\nbackground_band_hz = [0.5, 48.0]\n[spectra]\nsegment_len = {seg}\noverlap = 0.5\naverage_segments = 1000\nupdate_every_s = 100000.0\nbias_correction = {correct}\n[output]\nbands_hz = [[{}, {}]]\n",
            band[0], band[1]
        );
        for i in 1..=3 {
            s += &format!(
                "[[sensor]]\nname = \"s{i}\"\nchannels = [\"x\", \"y\", \"z\"]\ncounts_per_unit = 1.0e9\nunit = \"m/s^2\"\nformat = \"binary\"\nnoise_psd = 1.0e-13\n"
            );
        }
        s
    };
    // Median over channels and realizations of 10 log10(band mean / truth).
    let errors = |k: usize, realizations: usize, correct: bool| -> ([f64; 2], f64) {
        let path = tmp.path().join(format!("mc-{k}-{correct}.toml"));
        std::fs::write(&path, text(correct)).unwrap();
        let mut scenario = Scenario::from_file(&path).unwrap();
        scenario.duration_s = (seg + (k - 1) * seg / 2) as f64 / 100.0;
        let (mut three, mut multi, mut k_eff) = (Vec::new(), Vec::new(), 0.0);
        for r in 0..realizations {
            scenario.seed = 1000 + r as u64;
            let dir = tmp.path().join(format!("mc-{k}-{r}"));
            huddle::sim::simulate_scenario(&scenario, &path, &dir).unwrap();
            let out = replay(&dir, None, &dir.join("out"), Speed::Max).unwrap();
            let rec = &out.final_record;
            assert_eq!(rec.segments as usize, k);
            assert_eq!(rec.bias_corrected, correct);
            k_eff = rec.k_eff;
            let truth =
                huddle::report::table::Truth::read(&dir.join("truth.csv"), out.bins).unwrap();
            for c in &rec.channels {
                let t = truth.band_db(&c.id, band).unwrap();
                let b = &c.bands[0];
                let db = |m: &Option<huddle::report::MethodBand>| {
                    10.0 * m.as_ref().unwrap().noise_mean.unwrap().log10() - t
                };
                three.push(db(&b.three_channel));
                multi.push(db(&b.multi_axis));
            }
            std::fs::remove_dir_all(&dir).unwrap();
        }
        ([median(three), median(multi)], k_eff)
    };
    for (k, realizations) in [(13, 40), (30, 20), (57, 10), (350, 3)] {
        let ([three, multi], k_eff) = errors(k, realizations, true);
        eprintln!(
            "K = {k} (K_eff {k_eff:.1}): three-channel {three:+.3} dB, multi-axis {multi:+.3} dB"
        );
        assert!(
            (k_eff - k as f64 / 1.0556).abs() < 0.05 * k as f64,
            "K_eff {k_eff}"
        );
        assert!(
            three.abs() < 0.05,
            "K = {k}: three-channel median error {three:.3} dB"
        );
        assert!(
            multi.abs() < 0.05,
            "K = {k}: multi-axis median error {multi:.3} dB"
        );
    }
    // Uncorrected, the bias is there to be seen: about -n/K.
    let ([three, multi], k_eff) = errors(13, 40, false);
    eprintln!("K = 13 uncorrected: three-channel {three:+.3} dB, multi-axis {multi:+.3} dB");
    assert!(
        (multi - 10.0 * (1.0 - 3.0 / k_eff).log10()).abs() < 0.15,
        "{multi}"
    );
    assert!(multi < -0.8 && three < -0.15, "{three} {multi}");
}

/// Band-interval coverage of the truth over `realizations`, pooled over
/// the nine channels, for two of the methods of each band:
/// [three-channel (or de-rotated), multi-axis].
fn coverage(k: usize, orientations: [[f64; 3]; 3], rotated: bool, realizations: usize) -> [f64; 2] {
    use huddle::driver::replay::{Speed, replay};
    use huddle::sim::scenario::Scenario;
    let tmp = tempfile::tempdir().unwrap();
    let (seg, band) = (256, [2.0, 45.0]);
    let mut text = format!(
        "seed = 1\nduration_s = 60.0\nsample_rate_hz = 100.0\n[motion]\nbackground_psd = [1.0e-10, 0.8e-10, 0.6e-10]\nbackground_corr = 0.3\nbackground_band_hz = [0.5, 48.0]\n[spectra]\nsegment_len = {seg}\noverlap = 0.5\naverage_segments = 1000\nupdate_every_s = 100000.0\n[output]\nbands_hz = [[{}, {}]]\n",
        band[0], band[1]
    );
    for (i, (noise, o)) in [1.0e-13, 2.0e-13, 0.5e-13]
        .iter()
        .zip(orientations)
        .enumerate()
    {
        text += &format!(
            "[[sensor]]\nname = \"s{}\"\nchannels = [\"x\", \"y\", \"z\"]\ncounts_per_unit = 1.0e9\nunit = \"m/s^2\"\nformat = \"binary\"\norientation_deg = [{}, {}, {}]\nnoise_psd = {noise:e}\n",
            i + 1,
            o[0],
            o[1],
            o[2]
        );
    }
    let path = tmp.path().join("coverage.toml");
    std::fs::write(&path, &text).unwrap();
    let mut scenario = Scenario::from_file(&path).unwrap();
    scenario.duration_s = (seg + (k - 1) * seg / 2) as f64 / 100.0;
    let (mut inside, mut total) = ([0usize; 2], 0usize);
    for r in 0..realizations {
        scenario.seed = 5000 + r as u64;
        let dir = tmp.path().join(format!("cov-{k}-{r}"));
        huddle::sim::simulate_scenario(&scenario, &path, &dir).unwrap();
        let out = replay(&dir, None, &dir.join("out"), Speed::Max).unwrap();
        let truth = huddle::report::table::Truth::read(&dir.join("truth.csv"), out.bins).unwrap();
        for c in &out.final_record.channels {
            let t = truth.band_db(&c.id, band).unwrap();
            let b = &c.bands[0];
            let first = if rotated {
                &b.three_channel_rotated
            } else {
                &b.three_channel
            };
            for (m, method) in [first, &b.multi_axis].iter().enumerate() {
                let [lo, hi] = method.as_ref().unwrap().ci90_db.unwrap();
                if lo.is_none_or(|lo| lo <= t) && hi.is_some_and(|hi| t <= hi) {
                    inside[m] += 1;
                }
            }
            total += 1;
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
    [
        inside[0] as f64 / total as f64,
        inside[1] as f64 / total as f64,
    ]
}

/// The 90 % band intervals (delta method, Satterthwaite chi-square, with
/// the window's correlation between neighbouring bins) cover the true band
/// noise 90 +- 3 % of the time: 200 realizations at 30 and at 300 segments,
/// both methods, pooled over the nine channels.
#[test]
fn band_intervals_cover_the_truth_90_percent_of_the_time() {
    for k in [30usize, 300] {
        let [three, multi] = coverage(k, [[0.0; 3]; 3], false, 200);
        eprintln!(
            "K = {k}: three-channel {:.1} %, multi-axis {:.1} % of 1800",
            100.0 * three,
            100.0 * multi
        );
        assert!(
            (0.87..=0.93).contains(&three),
            "K = {k}: three-channel coverage {three:.3}"
        );
        assert!(
            (0.87..=0.93).contains(&multi),
            "K = {k}: multi-axis coverage {multi:.3}"
        );
    }
}

/// The same on misaligned sensors (yaw 20 and -35 degrees, with pitch and
/// roll), where the multi-axis and de-rotated three-channel estimates are
/// the ones that hold: 200 realizations at 30 segments.
#[test]
fn band_intervals_cover_the_truth_on_misaligned_sensors() {
    let orientations = [[0.0, 0.0, 0.0], [20.0, 3.0, -2.0], [-35.0, -1.0, 4.0]];
    let [rotated, multi] = coverage(30, orientations, true, 200);
    eprintln!(
        "misaligned, K = 30: de-rotated three-channel {:.1} %, multi-axis {:.1} %",
        100.0 * rotated,
        100.0 * multi
    );
    assert!(
        (0.87..=0.93).contains(&rotated),
        "de-rotated coverage {rotated:.3}"
    );
    assert!(
        (0.87..=0.93).contains(&multi),
        "multi-axis coverage {multi:.3}"
    );
}

/// Issue #23, item 4: two sensors are a huddle too. Holcomb's estimate
/// (`S_aa - |S_ab|`) is the result, in records as
/// `two_sensor_upper_bound` and in the table marked `<=`, with no
/// three-channel or multi-axis figures; on two equal-gain sensors under
/// motion 20 dB above their noise it is within 1 dB of the simulated noise.
#[test]
fn a_two_sensor_huddle_gives_holcombs_bound() {
    let tmp = tempfile::tempdir().unwrap();
    let mut scenario = String::from(
        r#"
seed = 9
duration_s = 1800.0
sample_rate_hz = 100.0
[motion]
background_psd = [1.0e-12, 1.0e-12, 1.0e-12]
background_corr = 0.3
background_band_hz = [0.5, 25.0]
[spectra]
segment_len = 512
update_every_s = 600.0
[output]
bands_hz = [[1.0, 10.0]]
"#,
    );
    for (i, noise) in [1.0e-14, 2.0e-14].iter().enumerate() {
        scenario += &format!(
            "\n[[sensor]]\nname = \"s{}\"\nchannels = [\"x\", \"y\", \"z\"]\ncounts_per_unit = 1.0e9\nunit = \"m/s^2\"\nformat = \"binary\"\nnoise_psd = {noise:e}\n",
            i + 1
        );
    }
    let fixture = simulate(&tmp.path().join("sim"), &scenario);
    let out = tmp.path().join("out");
    let o = huddle_cmd(&[
        "replay",
        fixture.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let table = stdout(&o);
    assert!(table.contains("<= "), "{table}");
    let text = std::fs::read_to_string(out.join("estimates.jsonl")).unwrap();
    let last: serde_json::Value = serde_json::from_str(text.lines().last().unwrap()).unwrap();
    let channels = last["channels"].as_array().unwrap();
    assert_eq!(channels.len(), 6);
    for ch in channels {
        let band = &ch["bands"][0];
        assert!(
            band["three_channel"].is_null() && band["multi_axis"].is_null(),
            "{band}"
        );
        let got = band["two_sensor_upper_bound"]["noise_db"].as_f64().unwrap();
        let truth = if ch["sensor"] == "s1" {
            1.0e-14f64
        } else {
            2.0e-14
        };
        let want = 10.0 * truth.log10(); // (m/s^2)^2/Hz
        assert!(
            (got - want).abs() < 1.0,
            "{}: {got:.2} dB, truth {want:.2}",
            ch["channel"]
        );
    }
}
