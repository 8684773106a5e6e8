//! Validation: a [`RawConfig`] becomes a [`Config`], or a [`ConfigError`]
//! naming the file, line and key, and what is allowed.

use std::path::Path;

use super::raw::*;
use super::*;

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
}

impl RawConfig {
    pub(super) fn validate(self, at: &Locator) -> Result<Config, ConfigError> {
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
        if sensors.len() < 2 {
            return Err(at.error(
                Some(self.sensor.span()),
                "sensor",
                format!(
                    "{} sensor table(s); a huddle test needs at least two [[sensor]] tables (two give Holcomb's upper bound, three or more the three-channel and multi-axis estimates)",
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
    pub(super) fn validate(self, at: &Locator) -> Result<SpectraConfig, ConfigError> {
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
        out.window_precision = self.window_precision.unwrap_or_default();
        out.window_store = self.window_store.unwrap_or_default();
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
    pub(super) fn validate(self, at: &Locator, nyquist: f64) -> Result<OutputConfig, ConfigError> {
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
pub(super) fn seedlink_keys(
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
