//! What every view of a record ends with: each board's and station's
//! health (link, stream counters, why a link is down and when it is tried
//! again) and the DataLink sink; and the view of a daemon's latest.json
//! before its first estimate, which is those lines alone.

use serde_json::Value;

use super::style::{Style, clip_to};
use crate::report::table::wrap;

/// A daemon's latest.json before its first estimate: how far the data
/// have come, and every board's link, with why it is not up.
pub(super) fn render_waiting(record: &Value, waiting: &Value, style: Style) -> String {
    let width = style.width.max(80);
    let clip = |line: String| clip_to(line, width);
    let mut out = style.bold(&clip(format!(
        "huddle {} | waiting for the first estimate: {:.0} of {:.0} s of data",
        record["config"].as_str().unwrap_or(""),
        waiting["aligned_s"].as_f64().unwrap_or(0.0),
        waiting["first_estimate_after_s"].as_f64().unwrap_or(0.0),
    )));
    out.push('\n');
    out += &health_lines(record, style, &clip);
    out
}

/// The boards' (and stations') health and the DataLink sink: the lines
/// every view of a record ends with, each clipped to `width`.
pub(super) fn health_lines(
    record: &Value,
    style: Style,
    clip: &dyn Fn(String) -> String,
) -> String {
    let text = |v: &Value| v.as_str().unwrap_or("-").to_string();
    let mut out = String::new();
    out += "boards:\n";
    for h in record["health"].as_array().into_iter().flatten() {
        let s = &h["stream"];
        let n = |k: &str| s[k].as_u64().unwrap_or(0);
        let state = h["link"]["state"].as_str().unwrap_or("replay");
        let out_now = h["out"]["reason"].as_str();
        let figures = format!(
            "frames {} gaps {} crc {} lost {} restarts {} clipped {} overflow {}",
            n("frames"),
            n("index_gaps"),
            n("crc_failures"),
            n("frames_lost"),
            n("restarts"),
            n("clipped_frames"),
            n("overflow_frames")
        );
        let stalls = h["alignment"]["stalls"].as_u64().unwrap_or(0);
        let unmerged = h["link"]["unmerged_samples"].as_u64().unwrap_or(0);
        let mut line = format!("  {:<6} {:<4} {}", text(&h["sensor"]), state, figures);
        if let Some(why) = out_now {
            line += &format!(", OUT ({why})");
        }
        if stalls > 0 {
            line += &format!(", stalled {stalls}x");
        }
        let line = clip(line);
        out += &if board_in_trouble(h) {
            style.red(&line)
        } else {
            line
        };
        out.push('\n');
        if unmerged > 0 {
            let note = format!("         {unmerged} samples given up waiting for a silent channel");
            out += &style.red(&clip(note));
            out.push('\n');
        }
        // Why a link is not up, and when it is tried again, wrapped.
        if let Some(why) = link_down_why(h) {
            for line in wrap(&why, style.width.max(80) - 9) {
                out += &style.red(&format!("         {line}"));
                out.push('\n');
            }
        }
    }
    let d = &record["datalink"];
    if d.is_object() {
        let n = |k: &str| d[k].as_u64().unwrap_or(0);
        let state = d["state"].as_str().unwrap_or("-");
        let line = clip(format!(
            "datalink: {state}, sent {} spooled {} dropped {}",
            n("sent"),
            n("spooled"),
            n("dropped")
        ));
        out += &if datalink_in_trouble(d) {
            style.red(&line)
        } else {
            line
        };
        out.push('\n');
    }
    out
}

/// Whether a board's or station's health (a record's `health[i]`) shows
/// trouble worth red: a link not up, a stall, or data lost or damaged.
/// A line per sensor out of the newest segments, for the top of a view:
/// "s4 OUT since 2026-06-01 10:02:07 (stalled); its estimates rest on 12
/// of 57 segments, the others go on".
pub(super) fn out_lines(record: &Value) -> Vec<String> {
    let total = record["segments"].as_u64().unwrap_or(0);
    (record["health"].as_array().into_iter().flatten())
        .filter(|h| h["out"].is_object())
        .map(|h| {
            let sensor = h["sensor"].as_str().unwrap_or("?");
            let out = &h["out"];
            let since = match out["since"].as_str().and_then(|t| t.get(..19)) {
                Some(t) => t.replacen('T', " ", 1),
                None => format!("{:.0} s", out["since_s"].as_f64().unwrap_or(0.0)),
            };
            let rests = (record["channels"].as_array().into_iter().flatten())
                .filter(|c| c["sensor"] == sensor)
                .filter_map(|c| c["segments"].as_u64())
                .max()
                .unwrap_or(0);
            format!(
                "{sensor} OUT since {since} ({}); its estimates rest on {rests} of {total} segments, the others go on",
                out["reason"].as_str().unwrap_or("?")
            )
        })
        .collect()
}

pub(super) fn board_in_trouble(h: &Value) -> bool {
    let n = |v: &Value, k: &str| v[k].as_u64().unwrap_or(0);
    let s = &h["stream"];
    matches!(h["link"]["state"].as_str(), Some("down" | "connecting"))
        || h["out"].is_object()
        || n(&h["link"], "unmerged_samples") > 0
        || [
            "clipped_frames",
            "overflow_frames",
            "index_gaps",
            "crc_failures",
            "frames_lost",
        ]
        .iter()
        .any(|k| n(s, k) > 0)
}

/// Why a board's or station's link is not up, and when it is tried
/// again ("...; next try 12:00:05Z"); None while it is up.
pub(super) fn link_down_why(h: &Value) -> Option<String> {
    let link = &h["link"];
    let why = link["last_error"]
        .as_str()
        .filter(|_| link["state"] != "up")?;
    let retry = link["next_retry"]
        .as_str()
        .and_then(|t| t.get(11..19))
        .map_or(String::new(), |t| format!("; next try {t}Z"));
    Some(format!("{why}{retry}"))
}

/// Whether the DataLink sink (a record's `datalink`) is not up or has
/// dropped records.
pub(super) fn datalink_in_trouble(d: &Value) -> bool {
    d["state"].as_str() != Some("up") || d["dropped"].as_u64().unwrap_or(0) > 0
}
