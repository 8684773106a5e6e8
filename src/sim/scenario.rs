//! The scenario file of `huddle simulate` (documented in
//! `config/scenario.toml`): the huddle config's own keys, which go into the
//! fixture's `huddle.toml`, plus the truth the simulator makes data from.

use std::path::Path;

use serde::{Deserialize, Serialize};
use toml::{Table, Value};

use super::model::{MotionModel, NoiseModel};
use crate::config::{Config, OneOrMany};
use crate::error::{Error, IoContext, Result};
use crate::format::wire::WireFormat;
use crate::format::wire::binary::{MAX_PAYLOAD, MAX_SAMPLES_PER_CHANNEL, SampleFormat};

/// The most samples per channel a scenario may ask for.
pub const MAX_SAMPLES: f64 = 5.0e7;

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Seed of every random draw: the same scenario and seed give the same bytes.
    #[serde(default = "one")]
    pub seed: u64,
    pub duration_s: f64,
    /// Board time of the first sample, RFC 3339.
    #[serde(default = "default_start")]
    pub start_utc: String,
    /// Fraction of the motion power each sensor feels on its own (spatial
    /// incoherence): the coherency between sensors is 1 - incoherence.
    #[serde(default)]
    pub incoherence: f64,
    #[serde(default)]
    pub motion: Option<MotionModel>,
    /// Bursts of motion every sensor feels (an earthquake, footsteps).
    #[serde(default, rename = "transient")]
    pub transients: Vec<Transient>,
    pub sensor: Vec<SensorSpec>,
    // Keys passed through to the fixture's huddle.toml.
    pub name: Option<String>,
    pub sample_rate_hz: f64,
    pub align: Option<Value>,
    pub spectra: Option<Table>,
    pub output: Option<Table>,
}

/// A Hann-tapered sine of motion along `direction`, from `at_s` for
/// `duration_s`, peak `amplitude` in the sensors' unit.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Transient {
    pub at_s: f64,
    pub duration_s: f64,
    pub freq_hz: f64,
    pub amplitude: f64,
    #[serde(default = "vertical")]
    pub direction: [f64; 3],
}

fn vertical() -> [f64; 3] {
    [0.0, 0.0, 1.0]
}

impl Transient {
    /// The motion vector at `t_s` seconds from the start.
    pub fn at(&self, t_s: f64) -> [f64; 3] {
        let x = (t_s - self.at_s) / self.duration_s;
        if !(0.0..=1.0).contains(&x) {
            return [0.0; 3];
        }
        let norm = self.direction.iter().map(|d| d * d).sum::<f64>().sqrt();
        let taper = (std::f64::consts::PI * x).sin().powi(2);
        let v = self.amplitude
            * taper
            * (2.0 * std::f64::consts::PI * self.freq_hz * (t_s - self.at_s)).sin();
        self.direction.map(|d| v * d / norm)
    }
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorSpec {
    // Config keys.
    pub name: String,
    pub channels: Vec<String>,
    pub counts_per_unit: Option<Value>,
    pub unit: Option<String>,
    pub format: WireFormat,
    pub port: Option<String>,
    pub baud: Option<u32>,
    // Simulation keys.
    #[serde(default = "default_sample_format")]
    pub sample_format: SampleFormat,
    #[serde(default = "default_frame_len")]
    pub frame_len: u16,
    pub board_id: Option<u8>,
    #[serde(default = "yes")]
    pub time_valid: bool,
    #[serde(default = "yes")]
    pub checksum: bool,
    pub axes: Option<Vec<Axis>>,
    #[serde(default)]
    pub orientation_deg: [f64; 3],
    pub gain: Option<OneOrMany>,
    #[serde(default)]
    pub delay_s: f64,
    pub noise_psd: OneOrMany,
    pub noise_corner_hz: Option<OneOrMany>,
    #[serde(default)]
    pub faults: Faults,
}

/// The sensor body axis a channel measures along.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Axis {
    X,
    Y,
    Z,
}

/// Faults to inject, by frame number (0-based, in the order the board would
/// send them; for ASCII boards a "frame" is a line).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Faults {
    /// Frames never sent: a sequence gap and a sample-index gap each.
    #[serde(default)]
    pub drop_frames: Vec<u64>,
    /// Frames sent with one payload byte flipped: a CRC (checksum) failure each.
    #[serde(default)]
    pub corrupt_frames: Vec<u64>,
    /// The board restarts just before these frames: boot id +1, power-up
    /// flag, sequence and sample index from 0. Time stamps go on.
    #[serde(default)]
    pub restart_before_frames: Vec<u64>,
    /// Frames flagged as following a board buffer overflow (flag only).
    #[serde(default)]
    pub overflow_frames: Vec<u64>,
    /// Junk bytes (never A5) written before these frames, `junk_len` each.
    #[serde(default)]
    pub junk_before_frames: Vec<u64>,
    #[serde(default = "default_junk_len")]
    pub junk_len: usize,
    /// Frames stamped `misstamp_s` off their true time (the others right).
    #[serde(default)]
    pub misstamp_frames: Vec<u64>,
    #[serde(default = "a_day")]
    pub misstamp_s: f64,
    /// From these frames on, every time stamp is `time_step_s` later (a
    /// clock that jumps and stays there).
    #[serde(default)]
    pub time_step_before_frames: Vec<u64>,
    #[serde(default)]
    pub time_step_s: f64,
    /// Frames whose first sample of channel 0 is NaN (float formats).
    #[serde(default)]
    pub nonfinite_frames: Vec<u64>,
    /// Frames whose first sample of channel 0 is `spike_counts`, saturated
    /// to the format's range.
    #[serde(default)]
    pub spike_frames: Vec<u64>,
    #[serde(default)]
    pub spike_counts: f64,
}

fn a_day() -> f64 {
    86_400.0
}

fn one() -> u64 {
    1
}
fn yes() -> bool {
    true
}
fn default_start() -> String {
    "2026-01-01T00:00:00Z".into()
}
fn default_sample_format() -> SampleFormat {
    SampleFormat::I32
}
fn default_frame_len() -> u16 {
    100
}
fn default_junk_len() -> usize {
    17
}

/// A sensor as the simulator uses it, every per-channel value expanded.
#[derive(Debug, Clone)]
pub struct SimSensor {
    pub spec: SensorSpec,
    pub board_id: u8,
    pub axes: Vec<Axis>,
    pub gain: Vec<f64>,
    pub noise: Vec<NoiseModel>,
}

impl Scenario {
    pub fn from_file(path: &Path) -> Result<Scenario> {
        let text = std::fs::read_to_string(path).at(path)?;
        toml::from_str(&text).map_err(|e| {
            let line = e
                .span()
                .map(|s| text[..s.start].matches('\n').count() + 1)
                .map(|l| format!(":{l}"))
                .unwrap_or_default();
            Error::Invalid(format!("{}{line}: {}", path.display(), e.message().trim()))
        })
    }

    /// The start time in ns since 1970.
    pub fn start_ns(&self) -> Result<i64> {
        let t = humantime::parse_rfc3339(&self.start_utc).map_err(|e| {
            Error::Invalid(format!(
                "start_utc {:?}: {e}; use RFC 3339 such as 2026-01-01T00:00:00Z",
                self.start_utc
            ))
        })?;
        let d = t.duration_since(std::time::UNIX_EPOCH).unwrap_or_default();
        Ok(d.as_nanos() as i64)
    }

    pub fn motion(&self) -> MotionModel {
        self.motion.clone().unwrap_or(MotionModel {
            dims: 3,
            background_psd: [0.0; 3],
            background_corr: 0.0,
            background_band_hz: [0.05, 40.0],
            mode: Vec::new(),
        })
    }

    /// Number of samples per channel in the record.
    pub fn samples(&self) -> usize {
        (self.duration_s * self.sample_rate_hz).round() as usize
    }

    /// The fixture's config: the scenario's config keys, validated by the
    /// same rules as any huddle.toml.
    pub fn config(&self, path: &Path) -> Result<Config> {
        let mut t = Table::new();
        if let Some(name) = &self.name {
            t.insert("name".into(), Value::String(name.clone()));
        }
        t.insert("sample_rate_hz".into(), Value::Float(self.sample_rate_hz));
        if let Some(align) = &self.align {
            t.insert("align".into(), align.clone());
        }
        if let Some(spectra) = &self.spectra {
            t.insert("spectra".into(), Value::Table(spectra.clone()));
        }
        if let Some(output) = &self.output {
            t.insert("output".into(), Value::Table(output.clone()));
        }
        let sensors = self
            .sensor
            .iter()
            .map(|s| {
                let mut st = Table::new();
                st.insert("name".into(), Value::String(s.name.clone()));
                st.insert(
                    "channels".into(),
                    Value::Array(s.channels.iter().cloned().map(Value::String).collect()),
                );
                if let Some(c) = &s.counts_per_unit {
                    st.insert("counts_per_unit".into(), c.clone());
                }
                if let Some(u) = &s.unit {
                    st.insert("unit".into(), Value::String(u.clone()));
                }
                st.insert("format".into(), Value::String(s.format.to_string()));
                if let Some(p) = &s.port {
                    st.insert("port".into(), Value::String(p.clone()));
                }
                if let Some(b) = s.baud {
                    st.insert("baud".into(), Value::Integer(b as i64));
                }
                Value::Table(st)
            })
            .collect();
        t.insert("sensor".into(), Value::Array(sensors));
        let text = toml::to_string(&t).expect("a table serializes");
        let label = format!("{} (config keys)", path.display());
        Ok(Config::parse(&text, Path::new(&label))?)
    }

    /// Checks the simulation keys and expands per-channel values.
    pub fn sim_sensors(&self) -> Result<Vec<SimSensor>> {
        let bad = |msg: String| Err(Error::Invalid(format!("scenario: {msg}")));
        if !(self.duration_s > 0.0 && self.duration_s.is_finite()) {
            return bad(format!("duration_s = {}; allowed: > 0", self.duration_s));
        }
        if self.samples() < 2 {
            return bad("duration_s holds fewer than two samples".into());
        }
        // The simulator holds every sensor's whole series in memory.
        if self.duration_s * self.sample_rate_hz > MAX_SAMPLES {
            return bad(format!(
                "duration_s = {} at {} Hz is {:.3e} samples; allowed: up to {MAX_SAMPLES:.0e} (14 h at 1 kHz); simulate several shorter fixtures",
                self.duration_s,
                self.sample_rate_hz,
                self.duration_s * self.sample_rate_hz
            ));
        }
        if !(0.0..=1.0).contains(&self.incoherence) {
            return bad(format!(
                "incoherence = {}; allowed: 0 to 1",
                self.incoherence
            ));
        }
        if let Err(e) = self.motion().validate() {
            return bad(e);
        }
        for t in &self.transients {
            let ok = [t.at_s, t.duration_s, t.freq_hz, t.amplitude]
                .iter()
                .all(|v| v.is_finite())
                && t.duration_s > 0.0
                && t.freq_hz > 0.0
                && t.direction.iter().any(|d| *d != 0.0);
            if !ok {
                return bad(format!(
                    "transient at {} s: give a finite at_s, duration_s > 0, freq_hz > 0, amplitude and a non-zero direction",
                    t.at_s
                ));
            }
        }
        if let Some(s) = self
            .sensor
            .iter()
            .find(|s| matches!(s.format, WireFormat::Mseed | WireFormat::Seedlink))
        {
            return bad(format!(
                "sensor {:?}: format = \"{}\"; the simulator writes board captures (binary or ascii); `huddle export` turns a fixture into miniSEED",
                s.name, s.format
            ));
        }
        let mut out = Vec::new();
        for (i, s) in self.sensor.iter().enumerate() {
            let n = s.channels.len();
            let key = |k: &str| format!("sensor[{i}].{k}");
            let per_channel = |v: &OneOrMany, k: &str| {
                v.per_channel(n).ok_or_else(|| {
                    Error::Invalid(format!(
                        "scenario: {}: {} numbers for {n} channels; give one, or one per channel",
                        key(k),
                        v.0.len()
                    ))
                })
            };
            let gain = match &s.gain {
                Some(g) => per_channel(g, "gain")?,
                None => vec![1.0; n],
            };
            let floor = per_channel(&s.noise_psd, "noise_psd")?;
            let corner = match &s.noise_corner_hz {
                Some(c) => per_channel(c, "noise_corner_hz")?,
                None => vec![0.0; n],
            };
            if floor
                .iter()
                .chain(&corner)
                .any(|x| !(x.is_finite() && *x >= 0.0))
            {
                return bad(format!(
                    "{}: noise_psd and noise_corner_hz must be >= 0",
                    key("noise_psd")
                ));
            }
            let axes = match &s.axes {
                Some(a) if a.len() == n => a.clone(),
                Some(a) => {
                    return bad(format!(
                        "{}: {} axes for {n} channels",
                        key("axes"),
                        a.len()
                    ));
                }
                None if n <= 3 => [Axis::X, Axis::Y, Axis::Z][..n].to_vec(),
                None => return bad(format!("{}: give an axis per channel", key("axes"))),
            };
            let f = s.frame_len as usize;
            if f == 0
                || s.frame_len > MAX_SAMPLES_PER_CHANNEL
                || f * n * s.sample_format.bytes() > MAX_PAYLOAD
            {
                return bad(format!(
                    "{}: {f} samples of {n} channels do not fit a frame (1 to 4096 samples, payload <= 65536 bytes)",
                    key("frame_len")
                ));
            }
            out.push(SimSensor {
                spec: s.clone(),
                board_id: s.board_id.unwrap_or(i as u8 + 1),
                axes,
                gain,
                noise: floor
                    .iter()
                    .zip(&corner)
                    .map(|(&floor_psd, &corner_hz)| NoiseModel {
                        floor_psd,
                        corner_hz,
                    })
                    .collect(),
            });
        }
        Ok(out)
    }
}
