//! `huddle tail`: follows `estimates.jsonl` as it grows (like `tail -F`:
//! it waits for a file that does not exist yet and carries on across
//! rotation and truncation) and renders each record as a compact table for
//! the engineer standing by the logger.

use std::fs::File;
use std::io::{Read, Seek, SeekFrom};
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};

use serde_json::Value;

/// Reads the complete lines appended to a file, across rotation and
/// truncation. A line still being written is held back until its `\n`.
pub struct Follower {
    path: PathBuf,
    file: Option<File>,
    ino: u64,
    offset: u64,
    partial: Vec<u8>,
    waiting_noted: bool,
}

/// What a poll found.
#[derive(Debug, Default)]
pub struct Poll {
    pub lines: Vec<String>,
    /// Things worth telling the user: waiting, rotated, truncated.
    pub notes: Vec<String>,
}

impl Follower {
    pub fn new(path: &Path) -> Self {
        Self {
            path: path.to_owned(),
            file: None,
            ino: 0,
            offset: 0,
            partial: Vec::new(),
            waiting_noted: false,
        }
    }

    pub fn poll(&mut self) -> Poll {
        let mut poll = Poll::default();
        let current = std::fs::metadata(&self.path).ok();
        match (&self.file, &current) {
            (None, None) => {
                if !self.waiting_noted {
                    poll.notes
                        .push(format!("waiting for {}", self.path.display()));
                    self.waiting_noted = true;
                }
                return poll;
            }
            (Some(_), Some(m)) if m.ino() != self.ino => {
                // Rotated: finish the old file, then start on the new one.
                self.read_new(&mut poll);
                poll.notes.push(format!(
                    "{} was rotated; following the new file",
                    self.path.display()
                ));
                self.file = None;
            }
            _ => {}
        }
        if self.file.is_none() {
            match File::open(&self.path) {
                Ok(f) => {
                    self.ino = f.metadata().map(|m| m.ino()).unwrap_or(0);
                    self.file = Some(f);
                    self.offset = 0;
                    self.partial.clear();
                    self.waiting_noted = false;
                }
                Err(_) => return poll,
            }
        }
        if let Some(m) = current {
            if m.ino() == self.ino && m.len() < self.offset {
                poll.notes.push(format!(
                    "{} was truncated; reading it from the start",
                    self.path.display()
                ));
                self.offset = 0;
                self.partial.clear();
            }
        }
        self.read_new(&mut poll);
        poll
    }

    fn read_new(&mut self, poll: &mut Poll) {
        let Some(f) = &mut self.file else { return };
        let mut bytes = Vec::new();
        if f.seek(SeekFrom::Start(self.offset)).is_err() || f.read_to_end(&mut bytes).is_err() {
            return;
        }
        self.offset += bytes.len() as u64;
        self.partial.extend_from_slice(&bytes);
        while let Some(end) = self.partial.iter().position(|&b| b == b'\n') {
            let line: Vec<u8> = self.partial.drain(..=end).collect();
            let text = String::from_utf8_lossy(&line[..end]).trim().to_string();
            if !text.is_empty() {
                poll.lines.push(text);
            }
        }
    }
}

/// A record as tail reads it: any JSON object with channels.
pub fn parse_record(line: &str) -> Option<Value> {
    let v: Value = serde_json::from_str(line).ok()?;
    v.get("channels")?.as_array()?;
    Some(v)
}

/// The methods disagree by more than this, dB: a mark, and the sensor's
/// relative rotation and timing beside it (misalignment or incoherence).
pub const DISAGREE_DB: f64 = 3.0;

fn num(v: &Value) -> Option<f64> {
    v.as_f64()
}

fn db(v: Option<f64>) -> String {
    v.map_or_else(|| "-".into(), |x| format!("{x:.1}"))
}

fn rms(v: Option<f64>) -> String {
    v.map_or_else(|| "-".into(), |x| format!("{x:.2e}"))
}

use super::health::{health_lines, out_lines, render_waiting};
pub use super::style::Style;
use super::style::clip_to;
pub use crate::report::table::wrap;

/// A note's sensor, method and channel id.
type NoteKey = (String, &'static str, String);

/// Renders one record. `age_s` is the time since it was written and
/// `stale_after_s` when that counts as stale (twice `update_every_s`).
/// Rows fit `style.width` columns (80 at least): a compact row per channel
/// and band, the RMS columns where there is room, and the reasons for the
/// marks below the table, once per sensor.
pub fn render(record: &Value, age_s: Option<f64>, stale_after_s: f64, style: Style) -> String {
    if record["waiting"].is_object() {
        return render_waiting(record, &record["waiting"], style);
    }
    let width = style.width.max(80);
    let clip = |line: String| clip_to(line, width);
    let mut out = String::new();
    let text = |v: &Value| v.as_str().unwrap_or("-").to_string();
    // "2026-06-01 00:00:00..00:09:53" (the date once when it is one day).
    let (start, end) = (text(&record["window_start"]), text(&record["window_end"]));
    let short = |t: &str| t.get(11..19).unwrap_or(t).to_string();
    let span = if start.get(..10) == end.get(..10) && start.len() >= 19 {
        // (On character boundaries: a record's text may be anything.)
        format!(
            "{} {}..{}Z",
            start.get(..10).unwrap_or(&start),
            short(&start),
            short(&end)
        )
    } else {
        format!("{start}..{end}")
    };
    out += &style.bold(&clip(format!(
        "huddle {} | {span} | {} segments{}{}",
        record["config"].as_str().unwrap_or(""),
        record["segments"],
        match record["segments_dropped"].as_u64() {
            Some(d) if d > 0 => format!(", {d} dropped"),
            _ => String::new(),
        },
        if record["final"] == true {
            " | final"
        } else {
            ""
        },
    )));
    out.push('\n');
    for line in out_lines(record) {
        out += &style.red(&clip(line));
        out.push('\n');
    }
    if record["provisional"] == true {
        out += &style.yellow(&clip(format!(
            "PROVISIONAL: only {} segments so far; read with care",
            record["segments"]
        )));
        out.push('\n');
    }
    if let Some(age) = age_s {
        let line = format!("last record {age:.0} s ago");
        // A final record is the end of a run: old, never stale.
        out += &if age > stale_after_s && record["final"] != true {
            style.red(&format!(
                "{line}: STALE (no update for more than {stale_after_s:.0} s)"
            ))
        } else {
            line
        };
        out.push('\n');
    }
    // Relative response per sensor, for the marks' reasons.
    let mut relative = std::collections::HashMap::new();
    let mut others = Vec::new();
    let mut polarity = Vec::new();
    for r in record["relative_response"].as_array().into_iter().flatten() {
        let s = text(&r["sensor"]);
        if let Some(c) = r["reversed_channel"].as_str() {
            polarity.push(format!("{s}.{c} reversed"));
        } else if r["reflection"] == true {
            polarity.push(format!("{s} mirrored (a reflection)"));
        }
        let note = match num(&r["rotation_deg"]) {
            Some(rot) => format!(
                "{s} rotated {rot:.2} deg, time offset {:+.2} ms vs {}",
                num(&r["time_offset_s"]).unwrap_or(0.0) * 1e3,
                text(&r["reference"])
            ),
            None => match r["withheld"].as_str() {
                Some(why) => format!("{s}: relative response withheld, {why}"),
                None => format!("{s}: relative response unknown"),
            },
        };
        if let Some(rot) = num(&r["rotation_deg"]) {
            others.push(format!("{s} {rot:.2} deg"));
        }
        relative.insert(s, note);
    }
    if !polarity.is_empty() {
        out += &style.yellow(&clip(format!("polarity: {}", polarity.join(", "))));
        out.push('\n');
    }
    // Wide terminals get the RMS columns too.
    let wide = width >= 110;
    let header = if wide {
        format!(
            "{:<12} {:>7} {:>7} {:>7} {:>14} {:>5} {:>7} {:>8} {:>8} marks",
            "channel", "band Hz", "PSD", "multi", "90 % CI", "SNR", "3-chan", "rms mul", "rms 3ch"
        )
    } else {
        format!(
            "{:<12} {:>7} {:>7} {:>7} {:>14} {:>5} {:>7} marks",
            "channel", "band Hz", "PSD", "multi", "90 % CI", "SNR", "3-chan"
        )
    };
    out += &clip(header);
    out.push('\n');
    // The table's rows are kept apart: on a terminal of few rows they are
    // what gives way, so that the header and the notes stay in view.
    let head = std::mem::take(&mut out);
    let mut table: Vec<String> = Vec::new();
    let mut reasons: Vec<String> = Vec::new();
    let mut note = |r: String| {
        if !reasons.contains(&r) {
            reasons.push(r);
        }
    };
    // Bands whose mean is <= 0, per sensor, method and channel: "n/N"
    // bins each; coherence-limited bands per sensor and method.
    let mut nonpositive: Vec<(NoteKey, Vec<String>)> = Vec::new();
    let mut coherence: Vec<((String, &str), Vec<String>)> = Vec::new();
    let mut differ: Vec<(String, String)> = Vec::new();
    for c in record["channels"].as_array().into_iter().flatten() {
        for b in c["bands"].as_array().into_iter().flatten() {
            let band = format!(
                "{}-{}",
                num(&b["band_hz"][0]).unwrap_or(0.0),
                num(&b["band_hz"][1]).unwrap_or(0.0)
            );
            let three = num(&b["three_channel"]["noise_db"]);
            // Where only two sensors have the channel: Holcomb's estimate,
            // shown in the 3-chan column as the upper bound it is.
            let bound = num(&b["two_sensor_upper_bound"]["noise_db"])
                .filter(|_| b["three_channel"].is_null());
            let multi = num(&b["multi_axis"]["noise_db"]);
            let snr = num(&b["multi_axis"]["snr_db"]).or(num(&b["three_channel"]["snr_db"]));
            let disagree = match (three, multi) {
                (Some(t), Some(m)) => (t - m).abs() > DISAGREE_DB,
                (None, Some(_)) => !b["three_channel"].is_null(),
                _ => false,
            };
            let ci = b["multi_axis"]["ci90_db"]
                .as_array()
                .map(|v| [v.first().and_then(num), v.get(1).and_then(num)]);
            let mut marks = String::new();
            for (label, m) in [("3-chan", &b["three_channel"]), ("multi", &b["multi_axis"])] {
                let bad = m["nonpositive_bins"].as_u64().unwrap_or(0);
                if m.is_object() && m["noise_db"].is_null() && bad > 0 {
                    marks.push('-');
                    let key = (text(&c["sensor"]), label, text(&c["id"]));
                    let n = format!("{bad}/{}", b["bins"].as_u64().unwrap_or(0));
                    match nonpositive.iter_mut().find(|(k, _)| *k == key) {
                        Some((_, v)) => v.push(n),
                        None => nonpositive.push((key, vec![n])),
                    }
                }
                if m["coherence_limited"] == true {
                    marks.push('c');
                    let key = (text(&c["sensor"]), label);
                    let item = format!(
                        "{} {band} Hz {:.1}",
                        text(&c["id"]),
                        -num(&m["motion_incoherence_db"]).unwrap_or(0.0)
                    );
                    match coherence.iter_mut().find(|(k, _)| *k == key) {
                        Some((_, v)) => v.push(item),
                        None => coherence.push((key, vec![item])),
                    }
                }
            }
            if disagree {
                marks.push('!');
                let sensor = text(&c["sensor"]);
                let why = relative
                    .get(&sensor)
                    .cloned()
                    .unwrap_or_else(|| format!("{sensor} is the reference; {}", others.join(", ")));
                if !differ.iter().any(|(k, _)| *k == sensor) {
                    differ.push((sensor, why));
                }
            }
            let mut row = format!(
                "{:<12} {:>7} {:>7} {:>7} {:>14} {:>5} {:>7}",
                text(&c["id"]),
                band,
                db(num(&b["psd_db"])),
                db(multi),
                crate::report::table::ci_text(ci),
                snr.map_or_else(|| "-".into(), |x| format!("{x:.0}")),
                bound.map_or_else(|| db(three), |x| format!("<={x:.1}")),
            );
            if bound.is_some() {
                note("<= only two sensors have the channel: Holcomb's two-sensor estimate, an upper bound of the noise (where the motion dominates)".into());
            }
            if wide {
                row += &format!(
                    " {:>8} {:>8}",
                    rms(num(&b["multi_axis"]["noise_rms"])),
                    rms(num(&b["three_channel"]["noise_rms"]))
                );
            }
            row += &format!(" {marks}");
            let row = clip(row.trim_end().to_string());
            table.push(if marks.contains('!') {
                style.yellow(&row)
            } else {
                row
            });
        }
    }
    // The notes: one per sensor, its marks' reasons with their figures,
    // wrapped (never cut) to the width.
    let mut sensors: Vec<String> = Vec::new();
    let mut parts: Vec<Vec<String>> = Vec::new();
    let mut add = |sensor: &str, part: String| {
        let i = match sensors.iter().position(|s| s == sensor) {
            Some(i) => i,
            None => {
                sensors.push(sensor.to_string());
                parts.push(Vec::new());
                sensors.len() - 1
            }
        };
        parts[i].push(part);
    };
    for (sensor, why) in &differ {
        add(
            sensor,
            format!("! methods differ > {DISAGREE_DB} dB: {why}"),
        );
    }
    let mut labels: Vec<(&str, &str)> = Vec::new();
    for ((sensor, label, _), _) in &nonpositive {
        if !labels.contains(&(sensor.as_str(), *label)) {
            labels.push((sensor.as_str(), *label));
        }
    }
    for (sensor, label) in labels {
        let of: Vec<String> = (nonpositive.iter())
            .filter(|((s, l, _), _)| s == sensor && *l == label)
            .map(|((_, _, id), n)| format!("{id} ({})", n.join(", ")))
            .collect();
        add(
            sensor,
            format!(
                "- {label} band mean <= 0 (bins <= 0 per band): {}",
                of.join(", ")
            ),
        );
    }
    for ((sensor, label), items) in &coherence {
        add(
            sensor,
            format!(
                "c {label} coherence-limited, an upper bound (dB below the motion): {}",
                items.join(", ")
            ),
        );
    }
    for (sensor, p) in sensors.iter().zip(&parts) {
        for (i, line) in wrap(&format!("{sensor}: {}", p.join("; ")), width - 2)
            .iter()
            .enumerate()
        {
            out += &if i == 0 {
                line.clone()
            } else {
                format!("  {line}")
            };
            out.push('\n');
        }
    }
    for r in &reasons {
        for (i, line) in wrap(r, width - 2).iter().enumerate() {
            out += &if i == 0 {
                line.clone()
            } else {
                format!("  {line}")
            };
            out.push('\n');
        }
    }
    let unit = record["channels"][0]["unit"].as_str().unwrap_or("-");
    out += &format!(
        "unit: {unit} (dB re 1 {}/Hz)\n",
        crate::report::table::unit_squared(unit)
    );
    out += &health_lines(record, style, &clip);
    // Fit the terminal's rows: drop table rows from the end, and say so.
    let fixed = head.lines().count() + out.lines().count();
    if let Some(rows) = style.rows {
        if fixed + table.len() > rows && table.len() > 1 {
            let keep = rows.saturating_sub(fixed + 1).min(table.len() - 1);
            let left = table.len() - keep;
            table.truncate(keep);
            table.push(style.yellow(&clip(format!(
                "... {left} more rows: a taller terminal, or `huddle tail --once DIR | less`"
            ))));
        }
    }
    let mut all = head;
    for row in table {
        all += &row;
        all.push('\n');
    }
    all + &out
}
