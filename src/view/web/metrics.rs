//! `/metrics`: a record (latest.json) in Prometheus's text format, so that
//! a fleet of loggers is watched where its other machines are. Names and
//! units by Prometheus's conventions: counters end in `_total`, levels in
//! their unit (`_decibels` re 1 unit^2/Hz, `_seconds`); a value the record
//! does not have (a null) is left out, not written as NaN.

use std::fmt::Write;

use serde_json::Value;

/// One sample: a metric's name, its labels and value.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Sample {
    pub name: &'static str,
    pub labels: Vec<(&'static str, String)>,
    pub value: f64,
}

/// What each metric is, for its HELP and TYPE lines: (name, type, help).
const FAMILIES: &[(&str, &str, &str)] = &[
    (
        "huddle_uptime_seconds",
        "gauge",
        "Seconds since this huddle process started.",
    ),
    (
        "huddle_web_refused_connections_total",
        "counter",
        "Web connections closed at once because every slot was taken.",
    ),
    (
        "huddle_segments",
        "gauge",
        "Segments in the newest estimate.",
    ),
    (
        "huddle_effective_segments",
        "gauge",
        "The estimate's effective number of independent segments (K_eff).",
    ),
    (
        "huddle_provisional",
        "gauge",
        "1 while the estimate has too few segments to be trusted.",
    ),
    (
        "huddle_sensor_out",
        "gauge",
        "1 while the sensor is out of the newest segments (reason: no data, stalled, link down, ended); the others go on.",
    ),
    (
        "huddle_sensor_segments_missing_total",
        "counter",
        "Grid segments the sensor is not in: its own gaps, and gaps of all.",
    ),
    (
        "huddle_channel_segments",
        "gauge",
        "Segments the channel's noise estimates rest on in the newest estimate.",
    ),
    ("huddle_waiting", "gauge", "1 before the first estimate."),
    (
        "huddle_segments_dropped_total",
        "counter",
        "Segments dropped (gaps, bad samples).",
    ),
    (
        "huddle_segments_transient_total",
        "counter",
        "Segments left out as transients.",
    ),
    (
        "huddle_band_psd_decibels",
        "gauge",
        "Band mean PSD, dB re 1 unit^2/Hz.",
    ),
    (
        "huddle_band_noise_decibels",
        "gauge",
        "Band mean self-noise PSD by method, dB re 1 unit^2/Hz.",
    ),
    (
        "huddle_band_noise_rms",
        "gauge",
        "Band RMS self-noise by method, in the channel's unit.",
    ),
    (
        "huddle_band_snr_decibels",
        "gauge",
        "Band signal-to-noise ratio by method, dB.",
    ),
    (
        "huddle_link_up",
        "gauge",
        "1 when the board's or station's link is up.",
    ),
    (
        "huddle_link_events_total",
        "counter",
        "A link's counters (reconnects, failed opens, data not recorded, processed or archived).",
    ),
    (
        "huddle_stream_total",
        "counter",
        "A board's or station's stream counters (bytes, frames, samples, CRC failures, gaps...).",
    ),
    (
        "huddle_alignment_total",
        "counter",
        "Alignment counters per sensor (late, untimed, stalled samples...).",
    ),
    (
        "huddle_ill_conditioned_bins",
        "gauge",
        "Bins where the multi-axis solve was ill-conditioned.",
    ),
    (
        "huddle_datalink_up",
        "gauge",
        "1 when the DataLink server connection is up.",
    ),
    (
        "huddle_datalink_sent_records_total",
        "counter",
        "miniSEED records acknowledged by the DataLink server.",
    ),
    (
        "huddle_datalink_spooled_records",
        "gauge",
        "Records waiting in the DataLink spool.",
    ),
    (
        "huddle_datalink_dropped_records_total",
        "counter",
        "Records the DataLink sink lost unsent, by reason.",
    ),
    (
        "huddle_datalink_reconnects_total",
        "counter",
        "Times the DataLink connection was opened again.",
    ),
];

/// The methods and their label values.
const METHODS: [&str; 4] = [
    "multi_axis",
    "three_channel_rotated",
    "three_channel",
    "two_sensor_upper_bound",
];

/// The samples of one group's record.
pub(crate) fn samples(group: &str, r: &Value) -> Vec<Sample> {
    let mut out = Vec::new();
    let g = || vec![("group", group.to_string())];
    let mut put = |name: &'static str, labels: Vec<(&'static str, String)>, v: &Value| {
        if let Some(value) = v.as_f64().or_else(|| v.as_bool().map(|b| b as u8 as f64)) {
            out.push(Sample {
                name,
                labels,
                value,
            });
        }
    };
    put(
        "huddle_waiting",
        g(),
        &Value::Bool(r["waiting"].is_object()),
    );
    if !r["waiting"].is_object() {
        put("huddle_segments", g(), &r["segments"]);
        put("huddle_effective_segments", g(), &r["k_eff"]);
        put("huddle_provisional", g(), &r["provisional"]);
        put("huddle_segments_dropped_total", g(), &r["segments_dropped"]);
        put(
            "huddle_segments_transient_total",
            g(),
            &r["segments_transient"],
        );
    }
    for c in r["channels"].as_array().into_iter().flatten() {
        let s = |k: &str| c[k].as_str().unwrap_or("").to_string();
        for b in c["bands"].as_array().into_iter().flatten() {
            let band = format!("{}-{}", b["band_hz"][0], b["band_hz"][1]);
            let labels = || {
                vec![
                    ("group", group.to_string()),
                    (
                        "id",
                        c["seed_id"]
                            .as_str()
                            .or(c["id"].as_str())
                            .unwrap_or("")
                            .to_string(),
                    ),
                    ("sensor", s("sensor")),
                    ("channel", s("channel")),
                    ("unit", s("unit")),
                    ("band_hz", band.clone()),
                ]
            };
            put("huddle_band_psd_decibels", labels(), &b["psd_db"]);
            if b == &c["bands"][0] {
                let mut l = labels();
                l.retain(|(k, _)| *k != "band_hz");
                put("huddle_channel_segments", l, &c["segments"]);
            }
            for m in METHODS {
                let x = &b[m];
                let with = || {
                    let mut l = labels();
                    l.push(("method", m.to_string()));
                    l
                };
                put("huddle_band_noise_decibels", with(), &x["noise_db"]);
                put("huddle_band_noise_rms", with(), &x["noise_rms"]);
                put("huddle_band_snr_decibels", with(), &x["snr_db"]);
            }
        }
    }
    for h in r["health"].as_array().into_iter().flatten() {
        let sensor = || {
            vec![
                ("group", group.to_string()),
                ("sensor", h["sensor"].as_str().unwrap_or("").to_string()),
            ]
        };
        if let Some(state) = h["link"]["state"].as_str() {
            put("huddle_link_up", sensor(), &Value::Bool(state == "up"));
        }
        let mut out = sensor();
        out.push((
            "reason",
            h["out"]["reason"].as_str().unwrap_or("").to_string(),
        ));
        put("huddle_sensor_out", out, &Value::Bool(h["out"].is_object()));
        put(
            "huddle_sensor_segments_missing_total",
            sensor(),
            &h["segments_missing"],
        );
        let counters = [
            ("huddle_link_events_total", &h["link"]),
            ("huddle_stream_total", &h["stream"]),
            ("huddle_alignment_total", &h["alignment"]),
        ];
        for (name, obj) in counters {
            for (k, v) in obj.as_object().into_iter().flatten() {
                // Counts only: the alignment's mean and max offsets are
                // levels, not counters, and stay in latest.json.
                if v.is_u64() {
                    let mut l = sensor();
                    l.push(("counter", k.clone()));
                    put(name, l, v);
                }
            }
        }
        put(
            "huddle_ill_conditioned_bins",
            sensor(),
            &h["ill_conditioned_bins"],
        );
    }
    let d = &r["datalink"];
    if d.is_object() {
        put("huddle_datalink_up", g(), &Value::Bool(d["state"] == "up"));
        put("huddle_datalink_sent_records_total", g(), &d["sent"]);
        put("huddle_datalink_spooled_records", g(), &d["spooled"]);
        put("huddle_datalink_spool_bytes", g(), &d["spool_bytes"]);
        put("huddle_datalink_reconnects_total", g(), &d["reconnects"]);
        for (k, v) in d["dropped_why"].as_object().into_iter().flatten() {
            let mut l = g();
            l.push(("reason", k.clone()));
            put("huddle_datalink_dropped_records_total", l, v);
        }
    }
    out
}

/// The exposition: every family with its HELP and TYPE, then its samples
/// from every group, and the process's own (`process`: name and value,
/// unlabelled).
pub(crate) fn text(groups: &[&[Sample]], process: &[(&str, f64)]) -> String {
    let mut out = String::new();
    for (name, kind, help) in FAMILIES {
        let _ = writeln!(out, "# HELP {name} {help}\n# TYPE {name} {kind}");
        for (_, v) in process.iter().filter(|(n, _)| n == name) {
            let _ = writeln!(out, "{name} {}", number(*v));
        }
        for s in groups
            .iter()
            .flat_map(|g| g.iter())
            .filter(|s| s.name == *name)
        {
            out += name;
            out.push('{');
            for (i, (k, v)) in s.labels.iter().enumerate() {
                let _ = write!(out, "{}{k}=\"{}\"", if i > 0 { "," } else { "" }, label(v));
            }
            let _ = writeln!(out, "}} {}", number(s.value));
        }
    }
    out
}

/// A value as Prometheus reads it back exactly (the shortest digits that
/// round-trip), with an exponent only where it is very large or small.
fn number(v: f64) -> String {
    if v == 0.0 || (1e-4..1e15).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// A label value escaped as the format asks: backslash, quote, newline.
fn label(v: &str) -> String {
    v.replace('\\', "\\\\")
        .replace('"', "\\\"")
        .replace('\n', "\\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sensor out is a gauge of 1 with its reason, the others 0; the
    /// segments each channel rests on and each sensor misses are there.
    #[test]
    fn a_sensor_out_is_a_gauge_with_its_reason() {
        let r: Value = serde_json::json!({
            "segments": 57, "k_eff": 54.0, "provisional": false,
            "segments_dropped": 0, "segments_transient": 0,
            "channels": [{"id": "s1.x", "sensor": "s1", "channel": "x", "unit": "m/s^2",
                "segments": 57, "bands": [{"band_hz": [1.0, 10.0], "psd_db": -100.0}]}],
            "health": [
                {"sensor": "s1", "segments_missing": 0},
                {"sensor": "s2", "segments_missing": 36,
                 "out": {"reason": "stalled", "since": null, "since_s": 30.0}}
            ]
        });
        let text = text(&[&samples("g", &r)], &[]);
        assert!(
            text.contains("huddle_sensor_out{group=\"g\",sensor=\"s2\",reason=\"stalled\"} 1"),
            "{text}"
        );
        assert!(
            text.contains("huddle_sensor_out{group=\"g\",sensor=\"s1\",reason=\"\"} 0"),
            "{text}"
        );
        assert!(
            text.contains("huddle_sensor_segments_missing_total{group=\"g\",sensor=\"s2\"} 36"),
            "{text}"
        );
        assert!(
            text.contains("huddle_channel_segments{group=\"g\",id=\"s1.x\""),
            "{text}"
        );
        assert!(text.contains("# TYPE huddle_sensor_out gauge"), "{text}");
    }
}
