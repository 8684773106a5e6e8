//! The huddle-test config (one TOML file): sensors, sample rate, alignment,
//! spectral settings and outputs. Parsing keeps every value's position so a
//! mistake is reported with file, line, key and what is allowed.

use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::{Deserialize, Serialize};
use toml::Spanned;

pub use crate::error::ConfigError;
pub use crate::format::response::Quantity;
use crate::format::wire::WireFormat;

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

/// What only `huddle run` uses: recording, stalls, logging.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DaemonConfig {
    /// Recordings go to `<record_dir>/<UTC start>/`, in the fixture layout.
    pub record_dir: PathBuf,
    /// A new recording directory this often (humantime: "1h", "30min").
    pub record_rotate: String,
    #[serde(skip)]
    pub record_rotate_s: f64,
    /// How much data a stalled board may hold the others back.
    pub max_stall_s: f64,
    /// tracing filter, e.g. "info" or "huddle=debug"; RUST_LOG overrides it.
    pub log_level: String,
    /// If set, every channel is also archived as miniSEED here (SDS layout).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mseed_dir: Option<PathBuf>,
    /// Recordings older than this many days are deleted (0: kept).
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
            record_keep_days: 0.0,
            record_max_bytes: 0,
            state_dir: PathBuf::from("/var/lib/huddle/state"),
            link_timeout_s: 30.0,
            datalink: None,
            datalink_spool_bytes: 256 << 20,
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

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Window {
    #[default]
    Hann,
    Hamming,
    Rectangular,
}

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
pub const UNITS: [&str; 5] = ["m/s^2", "m/s", "m", "counts", "V"];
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
    /// Reads and validates a config file.
    pub fn from_file(path: &Path) -> Result<Config, ConfigError> {
        let text = std::fs::read_to_string(path).map_err(|e| ConfigError {
            path: path.to_owned(),
            line: None,
            key: None,
            message: format!("cannot read the config: {e}"),
        })?;
        Self::parse(&text, path)
    }

    /// Parses and validates config text; `path` is only for messages.
    pub fn parse(text: &str, path: &Path) -> Result<Config, ConfigError> {
        let at = Locator { text, path };
        let raw: RawConfig = toml::from_str(text).map_err(|e| ConfigError {
            path: path.to_owned(),
            line: e.span().map(|s| at.line(s.start)),
            key: None,
            message: e.message().trim().to_string(),
        })?;
        raw.validate(&at)
    }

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

/// Turns byte offsets into line numbers for messages.
struct Locator<'a> {
    text: &'a str,
    path: &'a Path,
}

impl Locator<'_> {
    fn line(&self, offset: usize) -> usize {
        let end = offset.min(self.text.len());
        self.text.as_bytes()[..end]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
            + 1
    }

    fn error(&self, span: Option<Range<usize>>, key: &str, message: String) -> ConfigError {
        ConfigError {
            path: self.path.to_owned(),
            line: span.map(|s| self.line(s.start)),
            key: Some(key.to_string()),
            message,
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawConfig {
    name: Option<String>,
    sample_rate_hz: Spanned<f64>,
    align: Option<Spanned<Align>>,
    reanchor_frames: Option<Spanned<usize>>,
    sensor: Spanned<Vec<Spanned<RawSensor>>>,
    #[serde(default)]
    spectra: RawSpectra,
    #[serde(default)]
    output: RawOutput,
    #[serde(default)]
    daemon: RawDaemon,
    response: Option<RawResponse>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawResponse {
    inventory: Spanned<PathBuf>,
    quantity: Option<Quantity>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSensor {
    name: Option<Spanned<String>>,
    id: Option<Spanned<String>>,
    paths: Option<Spanned<Vec<PathBuf>>>,
    channels: Spanned<Vec<Spanned<String>>>,
    counts_per_unit: Option<Spanned<OneOrMany>>,
    unit: Option<Spanned<String>>,
    format: WireFormat,
    port: Option<Spanned<String>>,
    baud: Option<Spanned<u32>>,
    server: Option<Spanned<String>>,
    start: Option<Spanned<String>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawSpectra {
    segment_len: Option<Spanned<usize>>,
    overlap: Option<Spanned<f64>>,
    window: Option<Window>,
    detrend: Option<Detrend>,
    average_segments: Option<Spanned<usize>>,
    update_every_s: Option<Spanned<f64>>,
    bias_correction: Option<bool>,
    min_segments: Option<Spanned<u64>>,
    reject_transients: Option<bool>,
    transient_threshold_db: Option<Spanned<f64>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawOutput {
    dir: Option<Spanned<PathBuf>>,
    bands_hz: Option<Spanned<Vec<Spanned<Vec<f64>>>>>,
    history_every_s: Option<Spanned<f64>>,
    spectra_max_hz: Option<Spanned<f64>>,
    spectra_step: Option<Spanned<usize>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawDaemon {
    record_dir: Option<Spanned<PathBuf>>,
    record_rotate: Option<Spanned<String>>,
    max_stall_s: Option<Spanned<f64>>,
    log_level: Option<String>,
    mseed_dir: Option<Spanned<PathBuf>>,
    record_keep_days: Option<Spanned<f64>>,
    record_max_bytes: Option<Spanned<u64>>,
    state_dir: Option<Spanned<PathBuf>>,
    link_timeout_s: Option<Spanned<f64>>,
    datalink: Option<Spanned<String>>,
    datalink_spool_bytes: Option<Spanned<u64>>,
}

impl RawDaemon {
    fn validate(self, at: &Locator) -> Result<DaemonConfig, ConfigError> {
        let mut out = DaemonConfig::default();
        if let Some(dir) = self.record_dir {
            out.record_dir = directory(at, "daemon.record_dir", dir, "recordings")?;
        }
        if let Some(r) = self.record_rotate {
            match humantime::parse_duration(r.get_ref()) {
                Ok(d) if (1.0..=31.0 * 86_400.0).contains(&d.as_secs_f64()) => {
                    out.record_rotate_s = d.as_secs_f64();
                    out.record_rotate = r.into_inner();
                }
                _ => {
                    return Err(at.error(
                        Some(r.span()),
                        "daemon.record_rotate",
                        format!(
                            "{:?} is not allowed; give a duration from a second to 31 days, e.g. \"1h\" or \"30min\"",
                            r.get_ref()
                        ),
                    ));
                }
            }
        }
        if let Some(v) = self.max_stall_s {
            out.max_stall_s = bounded(at, "daemon.max_stall_s", &v, 1e-3, 86_400.0)?;
        }
        if let Some(l) = self.log_level {
            if !LOG_LEVELS.contains(&l.as_str()) {
                return Err(at.error(
                    None,
                    "daemon.log_level",
                    format!(
                        "{l:?} is not allowed; allowed: {} (RUST_LOG takes finer filters)",
                        LOG_LEVELS.join(", ")
                    ),
                ));
            }
            out.log_level = l;
        }
        if let Some(v) = self.record_keep_days {
            out.record_keep_days = if *v.get_ref() == 0.0 {
                0.0
            } else {
                bounded(at, "daemon.record_keep_days", &v, 0.01, 36_500.0)?
            };
        }
        if let Some(v) = self.record_max_bytes {
            if *v.get_ref() != 0 && *v.get_ref() < 1 << 20 {
                return Err(at.error(
                    Some(v.span()),
                    "daemon.record_max_bytes",
                    format!(
                        "{} is out of range; allowed: 0 (no limit) or 1048576 bytes or more",
                        v.get_ref()
                    ),
                ));
            }
            out.record_max_bytes = *v.get_ref();
        }
        if let Some(dir) = self.mseed_dir {
            out.mseed_dir = Some(directory(
                at,
                "daemon.mseed_dir",
                dir,
                "the miniSEED archive",
            )?);
        }
        if let Some(dir) = self.state_dir {
            out.state_dir = directory(at, "daemon.state_dir", dir, "SeedLink and DataLink state")?;
        }
        if let Some(v) = self.link_timeout_s {
            out.link_timeout_s = bounded(at, "daemon.link_timeout_s", &v, 0.1, 3600.0)?;
        }
        if let Some(s) = self.datalink {
            out.datalink = Some(server_address(at, "daemon.datalink", &s)?);
        }
        if let Some(v) = self.datalink_spool_bytes {
            if *v.get_ref() < 1 << 16 {
                return Err(at.error(
                    Some(v.span()),
                    "daemon.datalink_spool_bytes",
                    format!(
                        "{} is out of range; allowed: 65536 bytes or more",
                        v.get_ref()
                    ),
                ));
            }
            out.datalink_spool_bytes = *v.get_ref();
        }
        Ok(out)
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

/// Sensor and channel names become file names and column names
/// (`<sensor>.<channel>`), so they are kept to a safe alphabet.
fn check_name(at: &Locator, what: &str, name: &Spanned<String>) -> Result<(), ConfigError> {
    let ok = !name.get_ref().is_empty()
        && name.get_ref().len() <= MAX_NAME_LEN
        && name
            .get_ref()
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-');
    if ok {
        Ok(())
    } else {
        Err(at.error(
            Some(name.span()),
            what,
            format!(
                "{:?} is not allowed; use 1 to {MAX_NAME_LEN} letters, digits, '_' and '-' (no dots: names form `<sensor>.<channel>` columns)",
                name.get_ref()
            ),
        ))
    }
}

/// A sensor's name: `name`, else its `id`; ids are checked as `NET.STA.LOC`.
fn sensor_name(
    at: &Locator,
    i: usize,
    s: &RawSensor,
) -> Result<(String, Range<usize>), ConfigError> {
    let key = |k: &str| format!("sensor[{i}].{k}");
    if let Some(id) = &s.id {
        if !is_seed_sensor_id(id.get_ref()) {
            return Err(at.error(
                Some(id.span()),
                &key("id"),
                format!(
                    "{:?} is not a SEED id; give \"NET.STA.LOC\": codes of up to 8 letters or digits, network and location may be blank (\"XX.HUD1.00\", \".HUD1.\")",
                    id.get_ref()
                ),
            ));
        }
    }
    match (&s.name, &s.id) {
        // A sensor named by its id (as a written-back config has it).
        (Some(n), Some(id)) if n.get_ref() == id.get_ref() => Ok((n.get_ref().clone(), n.span())),
        (Some(n), _) => {
            check_name(at, &key("name"), n)?;
            Ok((n.get_ref().clone(), n.span()))
        }
        (None, Some(id)) => Ok((id.get_ref().clone(), id.span())),
        (None, None) => Err(at.error(
            None,
            &key("name"),
            "missing; give name = \"...\" or id = \"NET.STA.LOC\"".into(),
        )),
    }
}

/// `NET.STA.LOC` with SEED-safe codes (station not blank).
pub fn is_seed_sensor_id(id: &str) -> bool {
    let parts: Vec<&str> = id.split('.').collect();
    let code = |c: &str| c.len() <= 8 && c.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'-');
    parts.len() == 3 && !parts[1].is_empty() && parts.iter().all(|c| code(c))
}

/// A directory key: any path but an empty one.
/// A server's `host:port`.
fn server_address(at: &Locator, key: &str, s: &Spanned<String>) -> Result<String, ConfigError> {
    let ok = s
        .get_ref()
        .rsplit_once(':')
        .is_some_and(|(host, port)| !host.is_empty() && port.parse::<u16>().is_ok_and(|p| p > 0));
    if ok {
        Ok(s.get_ref().clone())
    } else {
        Err(at.error(
            Some(s.span()),
            key,
            format!(
                "{:?} is not a server address; give host:port, e.g. \"ringserver.example.org:18000\"",
                s.get_ref()
            ),
        ))
    }
}

fn directory(
    at: &Locator,
    key: &str,
    dir: Spanned<PathBuf>,
    holds: &str,
) -> Result<PathBuf, ConfigError> {
    if dir.get_ref().as_os_str().is_empty() {
        return Err(at.error(
            Some(dir.span()),
            key,
            format!("empty; give the directory for {holds}"),
        ));
    }
    Ok(dir.into_inner())
}

fn bounded(
    at: &Locator,
    key: &str,
    v: &Spanned<f64>,
    lo: f64,
    hi: f64,
) -> Result<f64, ConfigError> {
    let x = *v.get_ref();
    if x.is_finite() && (lo..=hi).contains(&x) {
        Ok(x)
    } else {
        Err(at.error(
            Some(v.span()),
            key,
            format!("{x} is out of range; allowed: {lo} to {hi}"),
        ))
    }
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
            if !matches!(s.unit.as_str(), "m/s^2" | "m/s") {
                out.push(format!(
                    "sensor {:?}: unit {:?} has no Peterson noise model; plots show none (give counts_per_unit for m/s^2, or a [response] inventory)",
                    s.name, s.unit
                ));
            }
        }
        out
    }
}

fn positive(at: &Locator, key: &str, v: &Spanned<f64>) -> Result<f64, ConfigError> {
    let x = *v.get_ref();
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(at.error(
            Some(v.span()),
            key,
            format!("{x} is out of range; allowed: a finite number > 0"),
        ))
    }
}

impl RawConfig {
    fn validate(self, at: &Locator) -> Result<Config, ConfigError> {
        let sample_rate_hz = positive(at, "sample_rate_hz", &self.sample_rate_hz)?;
        if !(1e-3..=MAX_SAMPLE_RATE_HZ).contains(&sample_rate_hz) {
            return Err(at.error(
                Some(self.sample_rate_hz.span()),
                "sample_rate_hz",
                format!(
                    "{sample_rate_hz} is out of range; allowed: 0.001 to {MAX_SAMPLE_RATE_HZ} Hz"
                ),
            ));
        }
        if let Some(n) = &self.name {
            if n.len() > MAX_NAME_LEN || n.chars().any(|c| c.is_control()) {
                return Err(at.error(
                    None,
                    "name",
                    format!(
                        "{n:?} is not allowed; give at most {MAX_NAME_LEN} printable characters"
                    ),
                ));
            }
        }
        let sensors = self.sensor.get_ref();
        if sensors.len() < 3 {
            return Err(at.error(
                Some(self.sensor.span()),
                "sensor",
                format!(
                    "{} sensor table(s); a huddle test needs at least three [[sensor]] tables",
                    sensors.len()
                ),
            ));
        }
        let mut sensor = Vec::with_capacity(sensors.len());
        for (i, raw) in sensors.iter().enumerate() {
            let s = raw.get_ref();
            let key = |k: &str| format!("sensor[{i}].{k}");
            let (name, name_span) = sensor_name(at, i, s)?;
            if let Some(first) = sensor[..i].iter().position(|o: &SensorConfig| {
                o.name == name || o.label() == s.id.as_ref().map_or(name.as_str(), |x| x.get_ref())
            }) {
                return Err(at.error(
                    Some(name_span),
                    &key("name"),
                    format!(
                        "duplicate sensor name {name:?} (also sensor[{first}]); names and ids must be unique"
                    ),
                ));
            }
            let channels = s.channels.get_ref();
            if channels.is_empty() || channels.len() > MAX_CHANNELS {
                return Err(at.error(
                    Some(s.channels.span()),
                    &key("channels"),
                    format!(
                        "{} channels; allowed: 1 to {MAX_CHANNELS} names, in frame order",
                        channels.len()
                    ),
                ));
            }
            for (c, ch) in channels.iter().enumerate() {
                check_name(at, &key("channels"), ch)?;
                if channels[..c].iter().any(|o| o.get_ref() == ch.get_ref()) {
                    return Err(at.error(
                        Some(ch.span()),
                        &key("channels"),
                        format!("duplicate channel name {:?}", ch.get_ref()),
                    ));
                }
            }
            let counts_per_unit = match &s.counts_per_unit {
                None => vec![1.0; channels.len()],
                Some(v) => {
                    let Some(expanded) = v.get_ref().per_channel(channels.len()) else {
                        return Err(at.error(
                            Some(v.span()),
                            &key("counts_per_unit"),
                            format!(
                                "{} numbers for {} channels; give one number for all, or one per channel",
                                v.get_ref().0.len(),
                                channels.len()
                            ),
                        ));
                    };
                    if let Some(bad) = expanded.iter().find(|x| !(x.is_finite() && **x != 0.0)) {
                        return Err(at.error(
                            Some(v.span()),
                            &key("counts_per_unit"),
                            format!("{bad} is out of range; allowed: finite and non-zero"),
                        ));
                    }
                    expanded
                }
            };
            let unit = match &s.unit {
                None => "counts".to_string(),
                Some(u) if u.get_ref().trim().is_empty() => {
                    return Err(at.error(
                        Some(u.span()),
                        &key("unit"),
                        "empty; give the physical unit, e.g. \"m/s^2\"".into(),
                    ));
                }
                Some(u) if u.get_ref() == "g" => {
                    return Err(at.error(
                        Some(u.span()),
                        &key("unit"),
                        "\"g\" is not allowed; give unit = \"m/s^2\" and counts_per_unit in counts per m/s^2 (counts per g / 9.80665), so that Peterson's models and physical PSDs apply".into(),
                    ));
                }
                Some(u) if !UNITS.contains(&u.get_ref().as_str()) => {
                    return Err(at.error(
                        Some(u.span()),
                        &key("unit"),
                        format!(
                            "{:?} is not allowed; allowed: {}",
                            u.get_ref(),
                            UNITS.map(|x| format!("{x:?}")).join(", ")
                        ),
                    ));
                }
                Some(u) => u.get_ref().clone(),
            };
            if s.format == WireFormat::Binary
                && ((sample_rate_hz * 1000.0).round() - sample_rate_hz * 1000.0).abs() > 1e-6
            {
                return Err(at.error(
                    Some(self.sample_rate_hz.span()),
                    "sample_rate_hz",
                    format!("{sample_rate_hz} Hz cannot be stated by a binary frame, which gives the rate in whole millihertz; give the board's rate to 0.001 Hz"),
                ));
            }
            let port = match &s.port {
                Some(p) if p.get_ref().is_empty() => {
                    return Err(at.error(
                        Some(p.span()),
                        &key("port"),
                        "empty; give the serial device path, e.g. \"/dev/ttyUSB0\"".into(),
                    ));
                }
                p => p.as_ref().map(|p| p.get_ref().clone()),
            };
            let baud = match &s.baud {
                Some(b) if *b.get_ref() == 0 => {
                    return Err(at.error(
                        Some(b.span()),
                        &key("baud"),
                        "0 is out of range; allowed: the line rate in bit/s, e.g. 921600".into(),
                    ));
                }
                Some(b) => *b.get_ref(),
                None => DEFAULT_BAUD,
            };
            let needed = min_line_rate(s.format, channels.len(), sample_rate_hz);
            if s.format != WireFormat::Mseed && needed > baud as f64 {
                return Err(at.error(
                    s.baud.as_ref().map(|b| b.span()),
                    &key("baud"),
                    format!(
                        "{baud} bit/s cannot carry {} channels at {sample_rate_hz} Hz: that takes at least {needed:.0} bit/s; raise baud (or lower the board's rate)",
                        channels.len()
                    ),
                ));
            }
            let paths = match (&s.paths, s.format) {
                (Some(p), WireFormat::Mseed) if !p.get_ref().is_empty() => {
                    let base = at.path.parent().unwrap_or(Path::new(""));
                    p.get_ref().iter().map(|x| base.join(x)).collect()
                }
                (_, WireFormat::Mseed) => {
                    return Err(at.error(
                        s.paths.as_ref().map(|p| p.span()).or(Some(raw.span())),
                        &key("paths"),
                        "format = \"mseed\" needs paths = [\"file or directory\", ...] (relative to this config)".into(),
                    ));
                }
                (Some(p), _) => {
                    return Err(at.error(
                        Some(p.span()),
                        &key("paths"),
                        "paths is for format = \"mseed\"; a board is read from its port".into(),
                    ));
                }
                (None, _) => Vec::new(),
            };
            let (server, start) = seedlink_keys(at, i, s, raw.span())?;
            if s.format == WireFormat::Mseed && s.id.is_none() {
                return Err(at.error(
                    Some(raw.span()),
                    &key("id"),
                    "format = \"mseed\" needs id = \"NET.STA.LOC\": it selects the records of this sensor".into(),
                ));
            }
            sensor.push(SensorConfig {
                name,
                id: s.id.as_ref().map(|x| x.get_ref().clone()),
                paths,
                channels: channels.iter().map(|c| c.get_ref().clone()).collect(),
                counts_per_unit,
                unit,
                format: s.format,
                port,
                baud,
                server,
                start,
            });
        }
        let align = self
            .align
            .as_ref()
            .map_or(Align::default(), |a| *a.get_ref());
        if align == Align::Time {
            if let Some(s) = sensor.iter().find(|s| s.format == WireFormat::Ascii) {
                return Err(at.error(
                    self.align.as_ref().map(|a| a.span()),
                    "align",
                    format!(
                        "\"time\"{} but sensor {:?} is ASCII, whose lines carry no time stamps; set align = \"index\" (boards on one clock)",
                        if self.align.is_none() { " (the default)" } else { "" },
                        s.name
                    ),
                ));
            }
        }
        let spectra = self.spectra.validate(at)?;
        let channels: usize = sensor.iter().map(|s| s.channels.len()).sum();
        let window = spectra.average_segments as f64
            * (spectra.segment_len / 2 + 1) as f64
            * channels as f64
            * 16.0;
        if window > MAX_WINDOW_BYTES {
            return Err(at.error(
                None,
                "spectra.average_segments",
                format!(
                    "{} segments of {} samples for {channels} channels take {:.1} GB; allowed: up to {:.0} GB; lower average_segments or segment_len",
                    spectra.average_segments,
                    spectra.segment_len,
                    window / 1e9,
                    MAX_WINDOW_BYTES / 1e9
                ),
            ));
        }
        let output = self.output.validate(at, sample_rate_hz / 2.0)?;
        let daemon = self.daemon.validate(at)?;
        if align == Align::Index {
            if let Some(s) = sensor
                .iter()
                .find(|s| matches!(s.format, WireFormat::Mseed | WireFormat::Seedlink))
            {
                return Err(at.error(
                    self.align.as_ref().map(|a| a.span()),
                    "align",
                    format!(
                        "\"index\" but sensor {:?} is {}, aligned by its record times; set align = \"time\"",
                        s.name, s.format
                    ),
                ));
            }
        }
        let response = self
            .response
            .map(|r| {
                let base = at.path.parent().unwrap_or(Path::new(""));
                if r.inventory.get_ref().as_os_str().is_empty() {
                    return Err(at.error(
                        Some(r.inventory.span()),
                        "response.inventory",
                        "empty; give the StationXML file".into(),
                    ));
                }
                Ok(ResponseConfig {
                    inventory: base.join(r.inventory.get_ref()),
                    quantity: r.quantity.unwrap_or_default(),
                })
            })
            .transpose()?;
        if response.is_some() {
            if let Some(s) = sensor.iter().find(|s| s.id.is_none()) {
                return Err(at.error(
                    None,
                    &format!("sensor {:?}", s.name),
                    "[response] finds each channel's response by its SEED id; give every [[sensor]] an id = \"NET.STA.LOC\" and SEED channel codes".into(),
                ));
            }
        }
        let reanchor_frames = match &self.reanchor_frames {
            None => DEFAULT_REANCHOR_FRAMES,
            Some(v) if (1..=1000).contains(v.get_ref()) => *v.get_ref(),
            Some(v) => {
                return Err(at.error(
                    Some(v.span()),
                    "reanchor_frames",
                    format!("{} is out of range; allowed: 1 to 1000 frames", v.get_ref()),
                ));
            }
        };
        Ok(Config {
            response,
            name: self.name,
            sample_rate_hz,
            align,
            reanchor_frames,
            sensor,
            spectra,
            output,
            daemon,
        })
    }
}

impl RawSpectra {
    fn validate(self, at: &Locator) -> Result<SpectraConfig, ConfigError> {
        let mut out = SpectraConfig::default();
        if let Some(v) = self.segment_len {
            let n = *v.get_ref();
            if !(MIN_SEGMENT_LEN..=MAX_SEGMENT_LEN).contains(&n) {
                return Err(at.error(
                    Some(v.span()),
                    "spectra.segment_len",
                    format!(
                        "{n} is out of range; allowed: {MIN_SEGMENT_LEN} to {MAX_SEGMENT_LEN} samples (a power of two is fastest)"
                    ),
                ));
            }
            out.segment_len = n;
        }
        if let Some(v) = self.overlap {
            let x = *v.get_ref();
            if !(0.0..1.0).contains(&x) {
                return Err(at.error(
                    Some(v.span()),
                    "spectra.overlap",
                    format!("{x} is out of range; allowed: 0 <= overlap < 1 (0.5 is usual)"),
                ));
            }
            out.overlap = x;
        }
        out.window = self.window.unwrap_or_default();
        out.detrend = self.detrend.unwrap_or_default();
        if let Some(v) = self.average_segments {
            if *v.get_ref() == 0 {
                return Err(at.error(
                    Some(v.span()),
                    "spectra.average_segments",
                    "0 is out of range; allowed: 1 or more segments".into(),
                ));
            }
            if *v.get_ref() > MAX_AVERAGE_SEGMENTS {
                return Err(at.error(
                    Some(v.span()),
                    "spectra.average_segments",
                    format!(
                        "{} is out of range; allowed: 1 to {MAX_AVERAGE_SEGMENTS} segments",
                        v.get_ref()
                    ),
                ));
            }
            out.average_segments = *v.get_ref();
        }
        if let Some(v) = self.update_every_s {
            out.update_every_s = bounded(at, "spectra.update_every_s", &v, 1e-3, 1e7)?;
        }
        if let Some(b) = self.bias_correction {
            out.bias_correction = b;
        }
        if let Some(v) = self.min_segments {
            if !(1..=1_000_000).contains(v.get_ref()) {
                return Err(at.error(
                    Some(v.span()),
                    "spectra.min_segments",
                    format!(
                        "{} is out of range; allowed: 1 to 1000000 segments",
                        v.get_ref()
                    ),
                ));
            }
            out.min_segments = *v.get_ref();
        }
        if let Some(b) = self.reject_transients {
            out.reject_transients = b;
        }
        if let Some(v) = self.transient_threshold_db {
            let x = *v.get_ref();
            if !(3.0..=60.0).contains(&x) {
                return Err(at.error(
                    Some(v.span()),
                    "spectra.transient_threshold_db",
                    format!("{x} is out of range; allowed: 3 to 60 dB (10 is usual)"),
                ));
            }
            out.transient_threshold_db = x;
        }
        Ok(out)
    }
}

impl RawOutput {
    fn validate(self, at: &Locator, nyquist: f64) -> Result<OutputConfig, ConfigError> {
        let mut out = OutputConfig::default();
        if let Some(dir) = self.dir {
            out.dir = directory(at, "output.dir", dir, "estimates and spectra")?;
        }
        if let Some(v) = self.history_every_s {
            let x = *v.get_ref();
            if !(x == 0.0 || (1.0..=MAX_HISTORY_S).contains(&x)) {
                return Err(at.error(
                    Some(v.span()),
                    "output.history_every_s",
                    format!(
                        "{x} is out of range; allowed: 0 (no history) or 1 to {MAX_HISTORY_S} seconds (3600 is usual)"
                    ),
                ));
            }
            out.history_every_s = x;
        }
        if let Some(v) = self.spectra_max_hz {
            out.spectra_max_hz = Some(bounded(at, "output.spectra_max_hz", &v, 1e-6, nyquist)?);
        }
        if let Some(v) = self.spectra_step {
            let n = *v.get_ref();
            if !(1..=MAX_SEGMENT_LEN).contains(&n) {
                return Err(at.error(
                    Some(v.span()),
                    "output.spectra_step",
                    format!(
                        "{n} is out of range; allowed: 1 (every bin) to {MAX_SEGMENT_LEN} bins; leave it out for the default"
                    ),
                ));
            }
            out.spectra_step = Some(n);
        }
        let span = self.bands_hz.as_ref().map(|b| b.span());
        if let Some(bands) = self.bands_hz {
            out.bands_hz.clear();
            for band in bands.get_ref() {
                match band.get_ref()[..] {
                    [lo, hi] => out.bands_hz.push([lo, hi]),
                    _ => {
                        return Err(at.error(
                            Some(band.span()),
                            "output.bands_hz",
                            format!(
                                "{:?} is not a band; each band is [low_hz, high_hz]",
                                band.get_ref()
                            ),
                        ));
                    }
                }
            }
        }
        for [lo, hi] in &out.bands_hz {
            if !(lo.is_finite() && hi.is_finite() && 0.0 <= *lo && lo < hi && *hi <= nyquist) {
                return Err(at.error(
                    span.clone(),
                    "output.bands_hz",
                    format!(
                        "band [{lo}, {hi}] is out of range; allowed: 0 <= low < high <= Nyquist ({nyquist} Hz){}",
                        if span.is_none() { " (this is the default: set bands_hz)" } else { "" }
                    ),
                ));
            }
        }
        Ok(out)
    }
}

/// A SeedLink sensor's `server` and `start` (and the keys it needs); both
/// refused on other sensors.
fn seedlink_keys(
    at: &Locator,
    i: usize,
    s: &RawSensor,
    whole: std::ops::Range<usize>,
) -> Result<(Option<String>, Option<LinkStart>), ConfigError> {
    let key = |k: &str| format!("sensor[{i}].{k}");
    if s.format != WireFormat::Seedlink {
        if let Some(x) = s
            .server
            .as_ref()
            .map(|x| x.span())
            .or(s.start.as_ref().map(|x| x.span()))
        {
            return Err(at.error(
                Some(x),
                &key("server"),
                "server and start are for format = \"seedlink\"".into(),
            ));
        }
        return Ok((None, None));
    }
    let Some(server) = &s.server else {
        return Err(at.error(
            Some(whole),
            &key("server"),
            "format = \"seedlink\" needs server = \"host:port\" (ringserver listens on 18000)"
                .into(),
        ));
    };
    let server = server_address(at, &key("server"), server)?;
    let id_ok = s.id.as_ref().is_some_and(|id| {
        let parts: Vec<&str> = id.get_ref().split('.').collect();
        parts.len() == 3 && !parts[0].is_empty() && !parts[1].is_empty()
    });
    if !id_ok {
        return Err(at.error(
            s.id.as_ref().map(|x| x.span()).or(Some(whole)),
            &key("id"),
            "format = \"seedlink\" needs id = \"NET.STA.LOC\" (LOC may be empty: \"IU.ANMO.\"): it selects the station".into(),
        ));
    }
    if let Some(c) =
        s.channels.get_ref().iter().find(|c| {
            c.get_ref().len() != 3 || !c.get_ref().chars().all(|x| x.is_ascii_alphanumeric())
        })
    {
        return Err(at.error(
            Some(c.span()),
            &key("channels"),
            format!(
                "{:?} is not a SEED channel code; give three letters or digits, e.g. \"HHZ\"",
                c.get_ref()
            ),
        ));
    }
    if let Some(p) = &s.port {
        return Err(at.error(
            Some(p.span()),
            &key("port"),
            "a SeedLink sensor has no port; it is read from its server".into(),
        ));
    }
    let start = match &s.start {
        None => LinkStart::Now,
        Some(v) => match v.get_ref().as_str() {
            "now" => LinkStart::Now,
            "ring" => LinkStart::Ring,
            t => match crate::time::parse_time_ns(t) {
                Some(ns) => LinkStart::Time(ns),
                None => {
                    return Err(at.error(
                        Some(v.span()),
                        &key("start"),
                        format!(
                            "{t:?} is not allowed; give \"now\", \"ring\" (all the server holds) or a UTC time, e.g. \"2026-06-01T00:00:00Z\""
                        ),
                    ));
                }
            },
        },
    };
    Ok((Some(server), Some(start)))
}
