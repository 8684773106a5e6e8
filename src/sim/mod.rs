//! `huddle simulate`: synthetic huddle tests whose truth is known.
//!
//! Sensor i records `x_i = g_i R_i z_i + n_i` (Zhu, Au & Wang 2019): z_i the
//! site motion it feels (common motion, plus an independent share when the
//! scenario asks for spatial incoherence), R_i its orientation, g_i its
//! per-channel gain, n_i its own noise. Everything is drawn in the frequency
//! domain, so the spectra the estimators should find are known exactly.

pub mod boards;
pub mod model;
pub mod scenario;
pub mod synth;

use std::fmt::Write as _;
use std::path::Path;

use nalgebra::Vector3;
use rustfft::num_complex::Complex64;
use serde::Serialize;

use crate::config::Config;
use crate::error::{IoContext, Result};
use crate::source::fixture;
use boards::{Injected, Timing};
use model::quantisation_psd;
use scenario::{Axis, Scenario, SimSensor};
use synth::Grid;

/// Random stream ids: the common motion, each sensor's own motion, each
/// channel's noise, each board's junk bytes.
const STREAM_MOTION: u64 = 1;
fn stream_own_motion(sensor: usize) -> u64 {
    1000 + sensor as u64
}
fn stream_noise(sensor: usize, channel: usize) -> u64 {
    1_000_000 + 1000 * sensor as u64 + channel as u64
}
fn stream_junk(sensor: usize) -> u64 {
    2_000_000 + sensor as u64
}

/// What a simulation wrote, sensor by sensor.
#[derive(Debug, Clone)]
pub struct Summary {
    pub config: Config,
    pub injected: Vec<(String, Injected)>,
}

/// Simulates the scenario at `scenario_path` into the fixture directory `out`.
pub fn simulate(scenario_path: &Path, out: &Path) -> Result<Summary> {
    let scenario = Scenario::from_file(scenario_path)?;
    simulate_scenario(&scenario, scenario_path, out)
}

pub fn simulate_scenario(scenario: &Scenario, path: &Path, out: &Path) -> Result<Summary> {
    let config = scenario.config(path)?;
    let sensors = scenario.sim_sensors()?;
    let start_ns = scenario.start_ns()?;
    let motion = scenario.motion();
    let grid = Grid {
        n: scenario.samples(),
        fs: scenario.sample_rate_hz,
    };
    std::fs::create_dir_all(out).at(out)?;

    let common = grid.vector(&mut synth::rng(scenario.seed, STREAM_MOTION), |f| {
        motion.spectral_matrix(f)
    });
    let r = scenario.incoherence;
    let mut injected = Vec::new();
    for (i, (sensor, sc)) in sensors.iter().zip(&config.sensor).enumerate() {
        let own = (r > 0.0).then(|| {
            grid.vector(&mut synth::rng(scenario.seed, stream_own_motion(i)), |f| {
                motion.spectral_matrix(f)
            })
        });
        let felt = |k: usize| -> [Complex64; 3] {
            match &own {
                None => common[k],
                Some(w) => {
                    std::array::from_fn(|a| common[k][a] * (1.0 - r).sqrt() + w[k][a] * r.sqrt())
                }
            }
        };
        let rot = model::orientation(sensor.spec.orientation_deg);
        let format = sensor.spec.sample_format;
        let (lo, hi) = format.range();
        let mut clipped = vec![false; grid.n];
        let mut counts = Vec::with_capacity(sensor.axes.len());
        for (c, axis) in sensor.axes.iter().enumerate() {
            let u = rot * axis_vector(*axis);
            let noise = sensor.noise[c];
            let mut bins = grid.scalar(&mut synth::rng(scenario.seed, stream_noise(i, c)), |f| {
                noise.psd(f)
            });
            let tau = sensor.spec.delay_s;
            for (k, bin) in bins.iter_mut().enumerate() {
                let z = felt(k);
                let along: Complex64 = (0..3).map(|a| z[a] * u[a]).sum();
                let delay =
                    Complex64::from_polar(1.0, -2.0 * std::f64::consts::PI * grid.freq(k) * tau);
                *bin += along * sensor.gain[c] * delay;
            }
            let cpu = sc.counts_per_unit[c];
            let mut x = grid.to_series(bins);
            for t in &scenario.transients {
                let first = ((t.at_s * grid.fs).floor().max(0.0) as usize).min(grid.n);
                let last =
                    (((t.at_s + t.duration_s) * grid.fs).ceil().max(0.0) as usize).min(grid.n);
                for (n, v) in x.iter_mut().enumerate().take(last).skip(first) {
                    let m = t.at(n as f64 / grid.fs);
                    *v += sensor.gain[c] * (0..3).map(|a| m[a] * u[a]).sum::<f64>();
                }
            }
            for (n, v) in x.iter_mut().enumerate() {
                let raw = *v * cpu;
                *v = if format.is_integer() {
                    raw.round()
                } else {
                    raw as f32 as f64
                };
                if *v < lo || *v > hi {
                    clipped[n] = true;
                    *v = v.clamp(lo, hi);
                }
            }
            counts.push(x);
        }
        let timing = Timing {
            sample_rate_hz: scenario.sample_rate_hz,
            start_ns,
        };
        let mut rng = synth::rng(scenario.seed, stream_junk(i));
        let (bytes, inj) = boards::encode_stream(sensor, &counts, &clipped, &timing, &mut rng);
        let path = fixture::capture_path(out, sc);
        std::fs::write(&path, bytes).at(&path)?;
        injected.push((sc.name.clone(), inj));
    }

    let cfg_path = out.join(fixture::CONFIG_FILE);
    let header = format!(
        "# Written by `huddle simulate {}`: the config this fixture was made with.\n",
        path.file_name().unwrap_or_default().to_string_lossy()
    );
    std::fs::write(&cfg_path, header + &config.to_toml()).at(&cfg_path)?;
    let truth_path = out.join(fixture::TRUTH_CSV);
    std::fs::write(&truth_path, truth_csv(&config, &sensors)).at(&truth_path)?;
    let truth_toml = out.join(fixture::TRUTH_TOML);
    std::fs::write(&truth_toml, truth_toml_text(scenario, &sensors, &injected)).at(&truth_toml)?;
    Ok(Summary { config, injected })
}

fn axis_vector(axis: Axis) -> Vector3<f64> {
    match axis {
        Axis::X => Vector3::x(),
        Axis::Y => Vector3::y(),
        Axis::Z => Vector3::z(),
    }
}

/// The exact one-sided noise PSD of channel `c` of `sensor`, unit^2/Hz:
/// the noise model plus rounding to integer counts.
pub fn noise_truth(config: &Config, sensors: &[SimSensor], s: usize, c: usize, f: f64) -> f64 {
    let sensor = &sensors[s];
    let q = if sensor.spec.sample_format.is_integer() {
        quantisation_psd(config.sensor[s].counts_per_unit[c], config.sample_rate_hz)
    } else {
        0.0
    };
    sensor.noise[c].psd(f) + q
}

/// `truth.csv`: the noise PSD of every channel on the FFT grid of the
/// config's segment length.
fn truth_csv(config: &Config, sensors: &[SimSensor]) -> String {
    let mut out = String::from("freq_hz");
    for id in config.channel_ids() {
        write!(out, ",{id}").unwrap();
    }
    out.push('\n');
    let len = config.spectra.segment_len;
    for k in 0..=len / 2 {
        let f = k as f64 * config.sample_rate_hz / len as f64;
        write!(out, "{f:e}").unwrap();
        for (s, sensor) in sensors.iter().enumerate() {
            for c in 0..sensor.noise.len() {
                write!(out, ",{:e}", noise_truth(config, sensors, s, c, f)).unwrap();
            }
        }
        out.push('\n');
    }
    out
}

#[derive(Serialize)]
struct TruthFile<'a> {
    seed: u64,
    incoherence: f64,
    motion: model::MotionModel,
    sensor: Vec<TruthSensor<'a>>,
}

#[derive(Serialize)]
struct TruthSensor<'a> {
    name: &'a str,
    board_id: u8,
    /// Yaw, pitch, roll in degrees: R = Rz(yaw) Ry(pitch) Rx(roll).
    orientation_deg: [f64; 3],
    /// Rows of R (sensor axes to site axes E, N, U).
    rotation: [[f64; 3]; 3],
    /// Each channel's axis in site axes (the rows of A / gain).
    channel_axes: Vec<[f64; 3]>,
    gain: &'a [f64],
    delay_s: f64,
    noise_psd: Vec<f64>,
    noise_corner_hz: Vec<f64>,
    injected: &'a Injected,
}

fn truth_toml_text(
    scenario: &Scenario,
    sensors: &[SimSensor],
    injected: &[(String, Injected)],
) -> String {
    let sensor = sensors
        .iter()
        .zip(injected)
        .map(|(s, (_, inj))| {
            let r = model::orientation(s.spec.orientation_deg);
            TruthSensor {
                name: &s.spec.name,
                board_id: s.board_id,
                orientation_deg: s.spec.orientation_deg,
                rotation: std::array::from_fn(|a| std::array::from_fn(|b| r[(a, b)])),
                channel_axes: s
                    .axes
                    .iter()
                    .map(|&ax| {
                        let u = r * axis_vector(ax);
                        [u[0], u[1], u[2]]
                    })
                    .collect(),
                gain: &s.gain,
                delay_s: s.spec.delay_s,
                noise_psd: s.noise.iter().map(|n| n.floor_psd).collect(),
                noise_corner_hz: s.noise.iter().map(|n| n.corner_hz).collect(),
                injected: inj,
            }
        })
        .collect();
    let file = TruthFile {
        seed: scenario.seed,
        incoherence: scenario.incoherence,
        motion: scenario.motion(),
        sensor,
    };
    "# Written by `huddle simulate`: the truth behind this fixture.\n".to_string()
        + &toml::to_string(&file).expect("truth serializes")
}
