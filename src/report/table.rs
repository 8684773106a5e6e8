//! The record as text: the table a replay prints at its end (and its
//! narrow form for a terminal), with a simulated fixture's true noise
//! beside it, and the pieces of text the terminal views share. Apart from
//! what a record holds (`mod.rs`), since how it reads on a screen is a
//! concern of its own.

use std::collections::BTreeMap;

use super::{BandRecord, MethodBand, Record, db};

/// "-140.5..-139.9": a 90 % interval in dB for tables ('-' for a bound
/// <= 0 in linear units).
pub fn ci_text(ci: Option<[Option<f64>; 2]>) -> String {
    match ci {
        Some([lo, hi]) => {
            let b = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.1}"));
            format!("{}..{}", b(lo), b(hi))
        }
        None => "-".into(),
    }
}

/// "3-chan: 692 of 820 bins <= 0" for each method whose band mean is
/// missing because of such bins.
pub fn missing_note(labels: [(&str, Option<&MethodBand>); 2], bins: usize) -> String {
    labels
        .iter()
        .filter_map(|(label, m)| {
            let m = (*m)?;
            (m.noise_db.is_none() && m.nonpositive_bins > 0)
                .then(|| format!("  {label}: {} of {bins} bins <= 0", m.nonpositive_bins))
        })
        .collect()
}

/// A simulated fixture's truth.csv: each channel's true noise PSD.
pub struct Truth {
    pub freqs: Vec<f64>,
    pub columns: BTreeMap<String, Vec<f64>>,
}

impl Truth {
    /// Reads truth.csv, its first `freqs` bins; None when it is missing or
    /// has fewer.
    pub fn read(path: &std::path::Path, freqs: usize) -> Option<Truth> {
        let mut t = Self::read_all(path)?;
        // The spectra may keep only the first bins (`spectra_max_hz`).
        if t.freqs.len() < freqs {
            return None;
        }
        t.freqs.truncate(freqs);
        for c in t.columns.values_mut() {
            c.truncate(freqs);
        }
        Some(t)
    }

    /// Every row of a truth.csv.
    fn read_all(path: &std::path::Path) -> Option<Truth> {
        let text = std::fs::read_to_string(path).ok()?;
        let mut lines = text.lines();
        let names: Vec<&str> = lines.next()?.split(',').collect();
        let mut cols = vec![Vec::new(); names.len()];
        for line in lines {
            for (c, v) in line.split(',').enumerate() {
                cols.get_mut(c)?.push(v.parse::<f64>().ok()?);
            }
        }
        let freqs = cols.remove(0);
        Some(Truth {
            freqs,
            columns: names[1..].iter().map(|n| n.to_string()).zip(cols).collect(),
        })
    }

    /// The truth at each of `freqs` (a spectra.csv's, which may skip bins
    /// above the bands, see [`crate::pipeline::spectra::SpectraGrid`]): None unless
    /// every one is a bin of the truth's.
    pub fn read_at(path: &std::path::Path, freqs: &[f64]) -> Option<Truth> {
        let all = Self::read_all(path)?;
        let df = all.freqs.get(1)? - all.freqs[0];
        let rows: Vec<usize> = freqs
            .iter()
            .map(|&f| {
                let k = (f / df).round() as usize;
                let t = *all.freqs.get(k)?;
                ((t - f).abs() <= 1e-6 * df).then_some(k)
            })
            .collect::<Option<_>>()?;
        Some(Truth {
            freqs: rows.iter().map(|&k| all.freqs[k]).collect(),
            columns: all
                .columns
                .into_iter()
                .map(|(n, c)| (n, rows.iter().map(|&k| c[k]).collect()))
                .collect(),
        })
    }

    /// A channel's true noise per bin.
    pub fn column(&self, id: &str) -> Option<&[f64]> {
        self.columns.get(id).map(Vec::as_slice)
    }

    /// 10 log10 of the true noise's band mean.
    pub fn band_db(&self, id: &str, [lo, hi]: [f64; 2]) -> Option<f64> {
        let col = self.columns.get(id)?;
        let vals: Vec<f64> = (1..self.freqs.len())
            .filter(|&k| self.freqs[k] >= lo && self.freqs[k] <= hi)
            .map(|k| col[k])
            .collect();
        db(vals.iter().sum::<f64>() / vals.len().max(1) as f64)
    }
}

/// The table `replay` prints at the end, narrowed to `width` columns when
/// the full one (about 150) would not fit: the PSD, both noise floors, the
/// multi-axis interval and SNR, and the truth, without the three-channel
/// interval and SNR or the de-rotated floor.
pub fn table_for(record: &Record, truth: Option<&Truth>, width: Option<usize>) -> String {
    let full = table(record, truth);
    let widest = full.lines().map(|l| l.chars().count()).max().unwrap_or(0);
    match width {
        Some(w) if widest > w => narrow_table(record, truth, &full, w),
        _ => full,
    }
}

/// A unit squared as the PSDs' "dB re 1 ...^2/Hz" says it: `(m/s^2)^2`,
/// but `Pa^2`.
pub fn unit_squared(unit: &str) -> String {
    if unit.contains('/') {
        format!("({unit})^2")
    } else {
        format!("{unit}^2")
    }
}

/// Words of `text` in lines of at most `width` characters (a longer word
/// on a line of its own): wrapped, never cut.
pub fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line += word;
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// [`table_for`]'s narrow form, within `width` (80 at least) columns for
/// SEED ids: the table, then the full table's relative responses and
/// coherence notes, each wrapped.
fn narrow_table(record: &Record, truth: Option<&Truth>, full: &str, width: usize) -> String {
    let mut out = narrow_rows(record, truth);
    let sections = ["\nrelative to the first sensor:", "\ncoherence-limited"];
    if let Some(at) = sections.iter().filter_map(|s| full.find(s)).min() {
        for line in full[at..].lines() {
            for (i, part) in wrap(line, width.max(80) - 4).iter().enumerate() {
                out += &if i == 0 {
                    part.clone()
                } else {
                    format!("    {part}")
                };
                out.push('\n');
            }
            if line.is_empty() {
                out.push('\n');
            }
        }
    }
    out
}

/// The narrow table's rows and footnote.
fn narrow_rows(record: &Record, truth: Option<&Truth>) -> String {
    let id_w = (record.channels.iter())
        .map(|c| c.id.chars().count())
        .max()
        .unwrap_or(7)
        .max(7);
    let mut out = format!("{}\n\n", data_line(record, false));
    out += &format!(
        "{:<id_w$} {:>8} {:>7} {:>7} {:>7} {:>14} {:>4}{}\n",
        "channel",
        "band Hz",
        "PSD",
        "3-chan",
        "multi",
        "90 % CI",
        "SNR",
        if truth.is_some() { "   true" } else { "" }
    );
    for c in &record.channels {
        for b in &c.bands {
            let three = b.three_channel.as_ref();
            let multi = b.multi_axis.as_ref();
            let snr = multi
                .and_then(|m| m.snr_db)
                .or(three.and_then(|m| m.snr_db));
            out += &format!(
                "{:<id_w$} {:>8} {:>7} {:>7} {:>7} {:>14} {:>4}{}\n",
                c.id,
                format!("{}-{}", b.band_hz[0], b.band_hz[1]),
                dec(b.psd_db),
                three_channel_cell(b, "<="),
                dec(multi.and_then(|m| m.noise_db)),
                ci_text(multi.and_then(|m| m.ci90_db)),
                snr.map_or("-".into(), |x| format!("{x:.0}")),
                truth.map_or(String::new(), |t| format!(
                    " {:>6}",
                    dec(t.band_db(&c.id, b.band_hz))
                )),
            );
        }
    }
    let unit = record.channels.first().map_or("unit", |c| c.unit.as_str());
    out += &format!(
        "\n(dB re 1 ({unit})^2/Hz, band means; the 90 % CI and SNR are the multi-axis\nfloor's, or the three-channel one's without it; '-' where a mean is <= 0;\nnarrowed to the terminal: --wide for every column)\n"
    );
    out
}

/// The short table `replay` prints at the end (with the true noise where
/// the fixture is simulated).
pub fn table(record: &Record, truth: Option<&Truth>) -> String {
    let mut out = format!("{}\n\n", data_line(record, true));
    out.push_str(&format!(
        "{:<12} {:>13} {:>9} {:>12} {:>15} {:>9} {:>11} {:>12} {:>15} {:>9}{}\n",
        "channel",
        "band Hz",
        "PSD dB",
        "3-chan dB",
        "90 % CI",
        "SNR dB",
        "rotated dB",
        "multi dB",
        "90 % CI",
        "SNR dB",
        if truth.is_some() { "   truth dB" } else { "" }
    ));
    for c in &record.channels {
        for b in &c.bands {
            let three = b.three_channel.as_ref();
            let multi = b.multi_axis.as_ref();
            let true_db = truth.map(|t| format!(" {:>10}", dec(t.band_db(&c.id, b.band_hz))));
            out.push_str(&format!(
                "{:<12} {:>13} {:>9} {:>12} {:>15} {:>9} {:>11} {:>12} {:>15} {:>9}{}{}\n",
                c.id,
                format!("{}-{}", b.band_hz[0], b.band_hz[1]),
                dec(b.psd_db),
                three_channel_cell(b, "<= "),
                ci_text(three.and_then(|m| m.ci90_db)),
                dec(three.and_then(|m| m.snr_db)),
                dec(b.three_channel_rotated.as_ref().and_then(|m| m.noise_db)),
                dec(multi.and_then(|m| m.noise_db)),
                ci_text(multi.and_then(|m| m.ci90_db)),
                dec(multi.and_then(|m| m.snr_db)),
                true_db.unwrap_or_default(),
                missing_note([("3-chan", three), ("multi", multi)], b.bins),
            ));
        }
    }
    let unit = record.channels.first().map_or("unit", |c| c.unit.as_str());
    let squared = unit_squared(unit);
    // What the record says, not what it usually is (issue #41).
    let corrected = if record.bias_corrected {
        "bias-corrected"
    } else {
        "NOT bias-corrected (too few segments)"
    };
    out.push_str(&format!(
        "\n(noise floors in dB re 1 {squared}/Hz, means over every bin of the band, {corrected}, with 90 % intervals; '-' where that mean is <= 0; '<=' a two-sensor upper bound where only two sensors have the channel)\n",
    ));
    if !record.relative_response.is_empty() {
        out.push_str("\nrelative to the first sensor:\n");
    }
    for r in &record.relative_response {
        match &r.response {
            Some(x) => out.push_str(&format!(
                "{:<10} rotation {:.3} deg ({}: yaw {:.3}, pitch {}, roll {}{}), gain [{}], time offset {:.6} s over {} bins{}\n",
                r.sensor,
                x.rotation_deg,
                x.frame,
                x.yaw_deg,
                x.pitch_deg.map_or("-".into(), |v| format!("{v:.3}")),
                x.roll_deg.map_or("-".into(), |v| format!("{v:.3}")),
                x.azimuth_deg
                    .map_or(String::new(), |v| format!("; azimuth {v:.3}")),
                x.gain.iter().map(|g| format!("{g:.4}")).collect::<Vec<_>>().join(", "),
                x.time_offset_s,
                x.bins,
                x.reversed_channel
                    .as_ref()
                    .map_or(String::new(), |c| format!("; {}.{c} reversed", r.sensor))
            )),
            None => out.push_str(&format!(
                "{:<10} withheld: {}\n",
                r.sensor,
                r.withheld.as_deref().unwrap_or("not estimated")
            )),
        }
    }
    let limited = coherence_notes(record);
    if !limited.is_empty() {
        out.push_str("\ncoherence-limited (the floor follows the motion: the sensor's own noise is at most the value shown):\n");
        out.push_str(&limited);
    }
    out
}

/// A level in dB to one decimal, '-' where there is none.
fn dec(x: Option<f64>) -> String {
    x.map_or_else(|| "-".to_string(), |v| format!("{v:.1}"))
}

/// "N segments (M dropped), S s of data": both tables' first line; then a
/// line per sensor that is out or had gaps.
/// `from` adds where the data begin.
fn data_line(record: &Record, from: bool) -> String {
    let mut out = format!(
        "{} segments ({} dropped), {:.0} s of data{}",
        record.segments,
        record.segments_dropped,
        record.window_end_s - record.window_start_s,
        match (&record.window_start, from) {
            (Some(s), true) => format!(" from {s}"),
            _ => String::new(),
        }
    );
    for line in sensor_gap_lines(record) {
        out.push_str("\n  ");
        out.push_str(&line);
    }
    out
}

/// Per sensor that is out now or had gaps while the others had data: "s2
/// is out since 10:02:07 (stalled)", "s2 has no data 10:02:07-10:40:00 (24
/// segments), ...; its estimates rest on 84 of 108 segments". The views
/// put these first.
pub fn sensor_gap_lines(record: &Record) -> Vec<String> {
    let mut lines = Vec::new();
    for h in &record.health {
        let mut parts = Vec::new();
        if let Some(out) = &h.out {
            parts.push(format!(
                "is out since {} ({})",
                when(out.since.as_deref(), out.since_s),
                out.reason
            ));
        }
        let closed: Vec<String> = (h.gaps.iter())
            .filter(|g| h.out.as_ref().is_none_or(|o| o.since_s != g.start_s))
            .map(|g| {
                format!(
                    "{} ({} segments)",
                    span(g.start.as_deref(), g.end.as_deref(), g.start_s, g.end_s),
                    g.segments
                )
            })
            .collect();
        if !closed.is_empty() {
            let earlier = match h.gaps_earlier {
                0 => String::new(),
                n => format!(" and {n} gaps before"),
            };
            parts.push(format!("has no data {}{earlier}", closed.join(", ")));
        }
        if parts.is_empty() {
            continue;
        }
        let rests = (record.channels.iter())
            .filter(|c| c.sensor == h.sensor)
            .map(|c| c.segments)
            .max();
        let rests = match rests {
            Some(n) if n < record.segments => {
                format!(
                    "; its estimates rest on {n} of {} segments",
                    record.segments
                )
            }
            _ => String::new(),
        };
        lines.push(format!("{} {}{rests}", h.sensor, parts.join("; ")));
    }
    lines
}

/// A moment as its UTC time of day (with the date where `with_date`),
/// or seconds from the start where the boards' time is unknown.
fn clock(utc: Option<&str>, s: f64, with_date: bool) -> String {
    match utc.and_then(|t| t.get(..19)) {
        Some(t) if with_date => t.replacen('T', " ", 1),
        Some(t) => t.get(11..).unwrap_or(t).to_string(),
        None => format!("{s:.0} s"),
    }
}

/// When something began: its time of day, with the date.
fn when(utc: Option<&str>, s: f64) -> String {
    clock(utc, s, true)
}

/// A stretch: "2026-03-01 00:03:25-00:05:28", the date again only where
/// it changes.
fn span(start: Option<&str>, end: Option<&str>, start_s: f64, end_s: f64) -> String {
    let same_day = match (start, end) {
        (Some(a), Some(b)) => a.get(..10) == b.get(..10),
        _ => true,
    };
    format!(
        "{}-{}",
        clock(start, start_s, true),
        clock(end, end_s, !same_day)
    )
}

/// A band's three-channel floor, or where only two sensors have the
/// channel its two-sensor upper bound after `bound` ("<=").
fn three_channel_cell(b: &BandRecord, bound: &str) -> String {
    match (&b.three_channel, &b.two_sensor_upper_bound) {
        (None, Some(h)) => h.noise_db.map_or("-".into(), |v| format!("{bound}{v:.1}")),
        (three, _) => dec(three.as_ref().and_then(|m| m.noise_db)),
    }
}

/// One line per channel, band and method whose floor follows the motion.
fn coherence_notes(record: &Record) -> String {
    let mut out = String::new();
    for ch in &record.channels {
        for b in &ch.bands {
            let methods = [
                ("multi-axis", &b.multi_axis),
                ("3-chan", &b.three_channel),
                ("3-chan rotated", &b.three_channel_rotated),
            ];
            for (label, m) in methods {
                let Some(m) = m else { continue };
                if let (true, Some(x), Some(n)) =
                    (m.coherence_limited, m.motion_incoherence_db, m.noise_db)
                {
                    out.push_str(&format!(
                        "{:<20} {:>6}-{:<6} {label}: <= {n:.1} dB, {:.1} dB below the PSD throughout\n",
                        ch.id, b.band_hz[0], b.band_hz[1], -x
                    ));
                }
            }
        }
    }
    out
}
