//! The config as TOML gives it, every value with its place in the file,
//! before it is checked; and the small checks ([`Locator`] for line
//! numbers, names, addresses, ranges) that validation is made of.

use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;

use super::*;

/// Turns byte offsets into line numbers for messages.
pub(super) struct Locator<'a> {
    pub(super) text: &'a str,
    pub(super) path: &'a Path,
}

impl Locator<'_> {
    pub(super) fn line(&self, offset: usize) -> usize {
        let end = offset.min(self.text.len());
        self.text.as_bytes()[..end]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
            + 1
    }

    pub(super) fn error(
        &self,
        span: Option<Range<usize>>,
        key: &str,
        message: String,
    ) -> ConfigError {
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
pub(super) struct RawConfig {
    pub(super) name: Option<String>,
    pub(super) sample_rate_hz: Spanned<f64>,
    pub(super) align: Option<Spanned<Align>>,
    pub(super) reanchor_frames: Option<Spanned<usize>>,
    pub(super) sensor: Spanned<Vec<Spanned<RawSensor>>>,
    #[serde(default)]
    pub(super) spectra: RawSpectra,
    #[serde(default)]
    pub(super) output: RawOutput,
    #[serde(default)]
    pub(super) daemon: RawDaemon,
    pub(super) response: Option<RawResponse>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawResponse {
    pub(super) inventory: Spanned<PathBuf>,
    pub(super) quantity: Option<Quantity>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSensor {
    pub(super) name: Option<Spanned<String>>,
    pub(super) id: Option<Spanned<String>>,
    pub(super) paths: Option<Spanned<Vec<PathBuf>>>,
    pub(super) channels: Spanned<Vec<Spanned<String>>>,
    pub(super) counts_per_unit: Option<Spanned<OneOrMany>>,
    pub(super) unit: Option<Spanned<String>>,
    pub(super) format: WireFormat,
    pub(super) port: Option<Spanned<String>>,
    pub(super) baud: Option<Spanned<u32>>,
    pub(super) server: Option<Spanned<String>>,
    pub(super) start: Option<Spanned<String>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSpectra {
    pub(super) segment_len: Option<Spanned<usize>>,
    pub(super) overlap: Option<Spanned<f64>>,
    pub(super) window: Option<Window>,
    pub(super) detrend: Option<Detrend>,
    pub(super) window_precision: Option<WindowPrecision>,
    pub(super) window_store: Option<WindowStore>,
    pub(super) average_segments: Option<Spanned<usize>>,
    pub(super) update_every_s: Option<Spanned<f64>>,
    pub(super) bias_correction: Option<bool>,
    pub(super) min_segments: Option<Spanned<u64>>,
    pub(super) reject_transients: Option<bool>,
    pub(super) transient_threshold_db: Option<Spanned<f64>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct RawOutput {
    pub(super) dir: Option<Spanned<PathBuf>>,
    pub(super) bands_hz: Option<Spanned<Vec<Spanned<Vec<f64>>>>>,
    pub(super) history_every_s: Option<Spanned<f64>>,
    pub(super) spectra_max_hz: Option<Spanned<f64>>,
    pub(super) spectra_step: Option<Spanned<usize>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct RawDaemon {
    pub(super) record_dir: Option<Spanned<PathBuf>>,
    pub(super) record_rotate: Option<Spanned<String>>,
    pub(super) max_stall_s: Option<Spanned<f64>>,
    pub(super) log_level: Option<String>,
    pub(super) mseed_dir: Option<Spanned<PathBuf>>,
    pub(super) record_keep_days: Option<Spanned<f64>>,
    pub(super) record_max_bytes: Option<Spanned<u64>>,
    pub(super) state_dir: Option<Spanned<PathBuf>>,
    pub(super) link_timeout_s: Option<Spanned<f64>>,
    pub(super) datalink: Option<Spanned<String>>,
    pub(super) datalink_spool_bytes: Option<Spanned<u64>>,
    pub(super) http: Option<Spanned<String>>,
    pub(super) http_token: Option<Spanned<String>>,
}

impl RawDaemon {
    pub(super) fn validate(self, at: &Locator) -> Result<DaemonConfig, ConfigError> {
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
        (out.http, out.http_token) = http_address(at, self.http, self.http_token)?;
        Ok(out)
    }
}

/// Sensor and channel names become file names and column names
/// (`<sensor>.<channel>`), so they are kept to a safe alphabet.
pub(super) fn check_name(
    at: &Locator,
    what: &str,
    name: &Spanned<String>,
) -> Result<(), ConfigError> {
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
pub(super) fn sensor_name(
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

/// A directory key: any path but an empty one.
/// A server's `host:port`.
pub(super) fn server_address(
    at: &Locator,
    key: &str,
    s: &Spanned<String>,
) -> Result<String, ConfigError> {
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

/// `daemon.http` and `daemon.http_token`: an address to bind, and a token
/// wherever it is not loopback (a logger's LAN must not see the page and
/// the counters unasked).
fn http_address(
    at: &Locator,
    http: Option<Spanned<String>>,
    token: Option<Spanned<String>>,
) -> Result<(Option<std::net::SocketAddr>, Option<String>), ConfigError> {
    if let Some(t) = &token {
        if !super::token_allowed(t.get_ref()) {
            return Err(at.error(
                Some(t.span()),
                "daemon.http_token",
                format!(
                    "is not allowed; give {MIN_TOKEN_LEN} or more letters, digits, '.', '_', '~' or '-', e.g. from `openssl rand -hex 16`"
                ),
            ));
        }
    }
    let token = token.map(Spanned::into_inner);
    let Some(h) = http else {
        return Ok((None, token));
    };
    let Ok(addr) = h.get_ref().parse::<std::net::SocketAddr>() else {
        return Err(at.error(
            Some(h.span()),
            "daemon.http",
            format!(
                "{:?} is not an address to serve on; give ip:port, e.g. \"127.0.0.1:8181\" (loopback, for an SSH tunnel) or \"0.0.0.0:8181\" with http_token",
                h.get_ref()
            ),
        ));
    };
    if !addr.ip().is_loopback() && token.is_none() {
        return Err(at.error(
            Some(h.span()),
            "daemon.http",
            format!(
                "{addr} is not loopback, and daemon.http_token is not set: anyone on the network would see the page and the counters; set http_token (`openssl rand -hex 16`), or serve on 127.0.0.1 and reach it through `ssh -L {p}:localhost:{p} logger`", p = addr.port()
            ),
        ));
    }
    Ok((Some(addr), token))
}

pub(super) fn directory(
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

pub(super) fn bounded(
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

pub(super) fn positive(at: &Locator, key: &str, v: &Spanned<f64>) -> Result<f64, ConfigError> {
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
