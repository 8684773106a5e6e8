//! The huddle-test config (one TOML file): sensors, sample rate, alignment,
//! spectral settings and outputs. Parsing keeps every value's position so a
//! mistake is reported with file, line, key and what is allowed. This module
//! holds the validated config, plain data that knows no stage; [`raw`] what
//! TOML gives, and [`validate`] the checks between the two.

use std::fmt;
use std::path::PathBuf;

use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::{Deserialize, Serialize};

pub use crate::error::ConfigError;
pub use crate::format::response::Quantity;
use crate::format::wire::WireFormat;

mod raw;
mod validate;

/// A validated config. Serializes back to a TOML file that parses to the same.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Config {
    /// A short name for the test, shown in outputs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    pub sample_rate_hz: f64,
    pub align: Align,
    /// A board's time stamps that jump (not explained by lost frames) are
    /// trusted once this many consecutive frames agree on the new times.
    pub reanchor_frames: usize,
    pub sensor: Vec<SensorConfig>,
    pub spectra: SpectraConfig,
    pub output: OutputConfig,
    pub daemon: DaemonConfig,
    /// Instrument responses to remove (StationXML), if any.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub response: Option<ResponseConfig>,
}

/// `[response]`: remove each channel's instrument response, so spectra and
/// noise are in physical units of `quantity`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResponseConfig {
    pub inventory: PathBuf,
    pub quantity: Quantity,
}

/// The shortest web token taken (`daemon.http_token`, `serve --token`):
/// 16 characters of a random token are beyond guessing over a network.
pub const MIN_TOKEN_LEN: usize = 16;

/// Whether `token` may guard the web view: long enough, and of the
/// characters a URL carries as they are (it goes in a header and in
/// `?token=`).
pub fn token_allowed(token: &str) -> bool {
    token.len() >= MIN_TOKEN_LEN
        && token
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b"-._~".contains(&b))
}

/// What only `huddle run` uses: recording, stalls, logging.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DaemonConfig {
    /// Recordings go to `<record_dir>/<UTC start>/`, in the fixture layout.
    pub record_dir: PathBuf,
    /// A new recording directory this often (humantime: "1h", "30min").
    pub record_rotate: String,
    #[serde(skip)]
    pub record_rotate_s: f64,
    /// How long (in wall time, and seconds of the others' data) a silent
    /// board or station holds the others back before it is left out and
    /// the others' estimates go on without it (until it sends again).
    pub max_stall_s: f64,
    /// tracing filter, e.g. "info" or "huddle=debug"; RUST_LOG overrides it.
    pub log_level: String,
    /// If set, every channel is also archived as miniSEED here (SDS layout).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mseed_dir: Option<PathBuf>,
    /// Recordings older than this many days are deleted (0: kept for
    /// good). 14 by default: an SD card fills in weeks at 1 kHz.
    pub record_keep_days: f64,
    /// The oldest recordings are deleted while all of them take more than
    /// this many bytes (0: no limit).
    pub record_max_bytes: u64,
    /// What must survive a restart: SeedLink sequence numbers, the
    /// DataLink spool. Under it, one directory per group (config file).
    pub state_dir: PathBuf,
    /// A SeedLink or DataLink server silent this long is asked if it is
    /// there, and after as long again the link is dropped and reopened.
    pub link_timeout_s: f64,
    /// If set (`host:port`), every archived miniSEED record is also sent
    /// to this DataLink server (ringserver), acknowledged.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub datalink: Option<String>,
    /// Bytes the DataLink spool may hold while the server is away; then
    /// the oldest records are dropped (counted).
    pub datalink_spool_bytes: u64,
    /// If set, the live web view and `/metrics` are served here
    /// (`view::web`). Off by default: a logger opens no port unless asked.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub http: Option<std::net::SocketAddr>,
    /// The bearer token the web view asks for (a header or `?token=`);
    /// needed when `http` is not a loopback address.
    #[serde(skip_serializing)]
    pub http_token: Option<String>,
}

impl Default for DaemonConfig {
    fn default() -> Self {
        Self {
            record_dir: PathBuf::from("/var/lib/huddle/recordings"),
            record_rotate: "1h".into(),
            record_rotate_s: 3600.0,
            max_stall_s: 10.0,
            log_level: "info".into(),
            mseed_dir: None,
            record_keep_days: 14.0,
            record_max_bytes: 0,
            state_dir: PathBuf::from("/var/lib/huddle/state"),
            link_timeout_s: 30.0,
            datalink: None,
            datalink_spool_bytes: 256 << 20,
            http: None,
            http_token: None,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SensorConfig {
    pub name: String,
    /// The sensor's SEED identifier `NET.STA.LOC`, if it has one: outputs
    /// then name its channels `NET.STA.LOC.CHA`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub id: Option<String>,
    /// Channel names in frame order.
    pub channels: Vec<String>,
    /// Counts per physical unit, one per channel (a single number in the
    /// file is expanded to every channel).
    pub counts_per_unit: Vec<f64>,
    pub unit: String,
    pub format: WireFormat,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub port: Option<String>,
    pub baud: u32,
    /// `format = "mseed"`: the miniSEED files or directories to read.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub paths: Vec<PathBuf>,
    /// `format = "seedlink"`: the server, `host:port`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub server: Option<String>,
    /// `format = "seedlink"`: where the first start begins; later starts
    /// resume after the last packet kept.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub start: Option<LinkStart>,
}

/// Where a SeedLink sensor's first start begins.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LinkStart {
    /// With the next packet the server receives.
    Now,
    /// With the oldest the server's ring holds.
    Ring,
    /// With the first record ending after this time (ns since 1970).
    Time(i64),
}

impl Serialize for LinkStart {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            LinkStart::Now => s.serialize_str("now"),
            LinkStart::Ring => s.serialize_str("ring"),
            LinkStart::Time(t) => s.serialize_str(&crate::time::utc(*t)),
        }
    }
}

impl SensorConfig {
    /// How outputs name the sensor: its SEED id, else its name.
    pub fn label(&self) -> &str {
        self.id.as_deref().unwrap_or(&self.name)
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpectraConfig {
    pub segment_len: usize,
    pub overlap: f64,
    pub window: Window,
    pub detrend: Detrend,
    pub average_segments: usize,
    pub update_every_s: f64,
    /// Correct the estimators' finite-sample bias (see `estimate`).
    pub bias_correction: bool,
    /// Records are provisional, and relative responses withheld, until an
    /// estimate averages this many segments.
    pub min_segments: u64,
    /// Leave out segments hit by transients (earthquakes, footsteps): see
    /// `crate::pipeline::transient`. Off by default: the estimators assume nothing
    /// about the motion, and a huddle test should see what happened.
    pub reject_transients: bool,
    /// A segment is a transient when some channel's energy exceeds its
    /// running median by this many dB.
    pub transient_threshold_db: f64,
    /// The precision of the rolling window's copies of its transforms.
    #[serde(skip_serializing_if = "WindowPrecision::is_default")]
    pub window_precision: WindowPrecision,
    /// Where the rolling window keeps what it needs to take a segment out.
    #[serde(skip_serializing_if = "WindowStore::is_default")]
    pub window_store: WindowStore,
}

/// Where the rolling window keeps what it takes a leaving segment out by:
/// copies of the segments' transforms in memory, or the segments' samples
/// in a file in the output directory, transformed again when they leave
/// (the same bits, so the same outputs, in a tenth of the memory at long
/// segments; see `pipeline::spill`). `Auto` chooses the file when the
/// copies would take more than [`AUTO_DISK_WINDOW_BYTES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum WindowStore {
    #[default]
    Auto,
    Memory,
    Disk,
}

impl WindowStore {
    fn is_default(&self) -> bool {
        *self == WindowStore::Auto
    }
}

/// Copies larger than this put an `auto` window's samples on disk: at the
/// default segments they are a few MB and stay in memory; a one-hour window
/// of nine channels at 1 kHz, 65536 and bands to 100 Hz is 104 MB.
pub const AUTO_DISK_WINDOW_BYTES: f64 = 64e6;

/// The precision the rolling window holds its transforms in: f64, or f32
/// (half the memory; see `pipeline::rolling::Copy32`). With f32 the
/// rolling records move: the multi-axis floors by about 1e-5 of themselves
/// at SNRs near 60 dB and 6e-4 near 90 dB, their 90 % bounds more
/// (`docs/performance.md`). The whole record's sums, and so spectra.csv,
/// stay f64 either way.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum WindowPrecision {
    #[default]
    F64,
    F32,
}

impl WindowPrecision {
    fn is_default(&self) -> bool {
        *self == WindowPrecision::F64
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OutputConfig {
    pub dir: PathBuf,
    pub bands_hz: Vec<[f64; 2]>,
    /// Seconds of data per line of `noise-history.jsonl` (0: none).
    pub history_every_s: f64,
    /// spectra.csv (and the rolling window's transforms) go up to this
    /// frequency, or the highest band's top if that is higher; None: up
    /// to Nyquist. Memory scales with it at long segments.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spectra_max_hz: Option<f64>,
    /// Above the records' bins, spectra.csv (and the whole record's sums)
    /// keep every n-th bin; None: as [`Config::spectra_grid`] chooses.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spectra_step: Option<usize>,
}

/// How the boards' streams are put side by side.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Align {
    /// By the boards' time stamps (GPS/PPS-locked clocks).
    #[default]
    Time,
    /// By sample index (boards sampling on one shared clock).
    Index,
}

/// The taper of each Welch segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Window {
    #[default]
    Hann,
    Hamming,
    Rectangular,
    /// ObsPy's `cosine_taper(n, p=0.2)`, the taper of its PPSD: flat over
    /// the middle 80 %, a half cosine over the 10 % at each end.
    #[serde(rename = "cosine_taper")]
    CosineTaper,
}

impl SpectraConfig {
    /// ObsPy's PPSD processing of one-hour pieces (`ppsd_length = 3600`)
    /// at `rate` Hz: segments of the largest power of two not above a
    /// quarter of the piece, 75 % overlap, a linear detrend and PPSD's
    /// cosine taper (`obspy.signal.spectral_estimation.PPSD.__process`).
    pub fn set_ppsd(&mut self, rate: f64) {
        self.segment_len = ppsd_segment_len(rate);
        self.overlap = 0.75;
        self.window = Window::CosineTaper;
        self.detrend = Detrend::Linear;
    }
}

/// PPSD's segment at `rate` Hz: the largest power of two not above a
/// quarter of its piece (`prev_pow_2(ppsd_length * fs / 4)`).
pub fn ppsd_segment_len(rate: f64) -> usize {
    let quarter = PPSD_LENGTH_S * rate / 4.0;
    let mut len = MIN_SEGMENT_LEN;
    while len * 2 <= MAX_SEGMENT_LEN && (len * 2) as f64 <= quarter {
        len *= 2;
    }
    len
}

/// The piece ObsPy's PPSD takes by default, seconds.
pub const PPSD_LENGTH_S: f64 = 3600.0;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Detrend {
    #[default]
    Mean,
    Linear,
    None,
}

pub const DEFAULT_BAUD: u32 = 921_600;
pub const MAX_CHANNELS: usize = 16;
pub const MIN_SEGMENT_LEN: usize = 16;
pub const MAX_SEGMENT_LEN: usize = 1 << 22;
pub const DEFAULT_REANCHOR_FRAMES: usize = 3;
/// The longest sensor, channel or config name.
pub const MAX_NAME_LEN: usize = 64;
/// The highest sample rate, Hz (a binary frame states up to 4.29 MHz).
pub const MAX_SAMPLE_RATE_HZ: f64 = 1.0e6;
/// The most segments a rolling window may hold.
pub const MAX_AVERAGE_SEGMENTS: usize = 1_000_000;
/// The most memory the rolling window's transforms may take, bytes.
pub const MAX_WINDOW_BYTES: f64 = 16.0 * (1u64 << 30) as f64;
/// Units the outputs know; Peterson's models exist for the first two.
pub const UNITS: [&str; 6] = ["m/s^2", "m/s", "m", "Pa", "counts", "V"];
pub const LOG_LEVELS: [&str; 5] = ["error", "warn", "info", "debug", "trace"];
/// A year: the longest history interval.
pub const MAX_HISTORY_S: f64 = 3.2e7;

impl Default for SpectraConfig {
    fn default() -> Self {
        Self {
            segment_len: 4096,
            overlap: 0.5,
            window: Window::Hann,
            detrend: Detrend::Mean,
            window_precision: WindowPrecision::F64,
            window_store: WindowStore::Auto,
            average_segments: 180,
            update_every_s: 60.0,
            bias_correction: true,
            min_segments: 20,
            reject_transients: false,
            transient_threshold_db: 10.0,
        }
    }
}

impl Default for OutputConfig {
    fn default() -> Self {
        Self {
            dir: PathBuf::from("/var/lib/huddle"),
            bands_hz: vec![[0.1, 1.0], [1.0, 10.0]],
            history_every_s: 3600.0,
            spectra_max_hz: None,
            spectra_step: None,
        }
    }
}

impl Config {
    /// The TOML text of this config (as written into fixtures).
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a config always serializes")
    }

    pub fn nyquist_hz(&self) -> f64 {
        self.sample_rate_hz / 2.0
    }

    /// Every channel as `<sensor>.<channel>`, sensor by sensor.
    pub fn channel_ids(&self) -> Vec<String> {
        self.sensor
            .iter()
            .flat_map(|s| s.channels.iter().map(move |c| format!("{}.{c}", s.label())))
            .collect()
    }
}

/// A number, or one number per channel.
#[derive(Debug, Clone, PartialEq)]
pub struct OneOrMany(pub Vec<f64>);

impl OneOrMany {
    /// One value per channel: a single number is repeated.
    pub fn per_channel(&self, channels: usize) -> Option<Vec<f64>> {
        match self.0.len() {
            1 => Some(vec![self.0[0]; channels]),
            n if n == channels => Some(self.0.clone()),
            _ => None,
        }
    }
}

impl<'de> Deserialize<'de> for OneOrMany {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = OneOrMany;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number or an array of numbers, one per channel")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<OneOrMany, E> {
                Ok(OneOrMany(vec![v]))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<OneOrMany, E> {
                Ok(OneOrMany(vec![v as f64]))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<OneOrMany, E> {
                Ok(OneOrMany(vec![v as f64]))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<OneOrMany, A::Error> {
                let mut out = Vec::new();
                while let Some(v) = seq.next_element::<f64>()? {
                    out.push(v);
                }
                Ok(OneOrMany(out))
            }
        }
        d.deserialize_any(V)
    }
}

/// `NET.STA.LOC` with SEED-safe codes (station not blank).
pub fn is_seed_sensor_id(id: &str) -> bool {
    let parts: Vec<&str> = id.split('.').collect();
    parts.len() == 3
        && !parts[1].is_empty()
        && parts.iter().all(|c| crate::format::mseed::is_seed_code(c))
}

/// The least line rate (bit/s, 8N1) that carries `channels` at `rate_hz`:
/// binary frames of 2-byte samples with no overhead, ASCII lines of a
/// 1-digit index and 2-character values. Anything below cannot work.
pub fn min_line_rate(format: WireFormat, channels: usize, rate_hz: f64) -> f64 {
    let bytes = match format {
        WireFormat::Binary => 2.0 * channels as f64,
        WireFormat::Ascii => 3.0 * channels as f64 + 3.0,
        WireFormat::Mseed | WireFormat::Seedlink => 0.0,
    };
    bytes * rate_hz * 10.0
}

/// A typical line rate: binary frames of 4-byte samples with a 40-byte
/// frame overhead every 32 samples, ASCII lines of 10-character values.
pub fn typical_line_rate(format: WireFormat, channels: usize, rate_hz: f64) -> f64 {
    let bytes = match format {
        WireFormat::Binary => 4.0 * channels as f64 + 40.0 / 32.0,
        WireFormat::Ascii => 11.0 * channels as f64 + 12.0,
        WireFormat::Mseed | WireFormat::Seedlink => 0.0,
    };
    bytes * rate_hz * 10.0
}

impl Config {
    /// What `check-config` can foresee of the config alone: a line rate
    /// near the baud, a unit with no Peterson model. The memory the spectra
    /// will take is the pipeline's to say ([`crate::pipeline::plan`]).
    pub fn warnings(&self) -> Vec<String> {
        let mut out = Vec::new();
        for s in &self.sensor {
            let typical = typical_line_rate(s.format, s.channels.len(), self.sample_rate_hz);
            if s.format != WireFormat::Mseed && typical > 0.9 * s.baud as f64 {
                out.push(format!(
                    "sensor {:?}: {} bit/s is tight for {} channels at {} Hz (typically {typical:.0} bit/s with 4-byte samples); frames may be lost",
                    s.name, s.baud, s.channels.len(), self.sample_rate_hz
                ));
            }
            // With an inventory the unit is the response's; a pressure
            // sensor has no Peterson model to miss.
            if self.response.is_none() && !matches!(s.unit.as_str(), "m/s^2" | "m/s" | "Pa") {
                out.push(format!(
                    "sensor {:?}: unit {:?} has no Peterson noise model; plots show none (give counts_per_unit for m/s^2, or a [response] inventory)",
                    s.name, s.unit
                ));
            }
        }
        out
    }
}
