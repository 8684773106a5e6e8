//! The page a field engineer opens: per sensor the spectra plot and its
//! band table, the relative orientation, gain and timing, and every
//! board's and link's health, red where something is wrong. HTML built
//! here from a record (the JSON the sinks wrote), everything inline: the
//! page works on a logger with no internet, and on a phone.

use std::fmt::Write;

use serde_json::Value;

use crate::view::health::{board_in_trouble, datalink_in_trouble, link_down_why};

/// One sensor's spectra plot, drawn against frequency and against period.
#[derive(Debug, Clone)]
pub(crate) struct SensorPlot {
    pub sensor: String,
    pub frequency: String,
    pub period: String,
}

/// What a page is drawn from.
pub(crate) struct View<'a> {
    pub site: &'a str,
    pub record: Option<&'a Value>,
    /// Seconds since the record's file was written.
    pub age_s: Option<f64>,
    pub plots: &'a [SensorPlot],
    pub problems: &'a [String],
    pub now_ns: i64,
}

/// The methods as the band tables show them, in the order of the columns.
const METHODS: [(&str, &str); 4] = [
    ("multi_axis", "multi-axis"),
    ("three_channel_rotated", "3-channel, rotated"),
    ("three_channel", "3-channel"),
    ("two_sensor_upper_bound", "2-sensor (upper bound)"),
];

/// Text made safe for HTML.
pub(crate) fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// An SVG saying why a plot could not be drawn.
pub(crate) fn failed_svg(why: &str) -> String {
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 720 60\"><text x=\"8\" y=\"30\" fill=\"#b00\">{}</text></svg>",
        esc(why)
    )
}

fn db(v: &Value) -> String {
    v.as_f64().map_or_else(|| "–".into(), |x| format!("{x:.1}"))
}

/// A whole page: the frame around a live part, which the script fetches
/// again (`part`) whenever the server says the files changed.
pub(crate) fn frame(title: &str, nav: &str, live: &str) -> String {
    format!(
        r#"<!doctype html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width,initial-scale=1">
<title>{title}</title>
<link rel="stylesheet" href="/app.css"></head>
<body><header><b>{title}</b> <nav>{nav}</nav> <span id="conn" class="badge">connecting</span></header>
<main id="live">{live}</main>
<script src="/app.js"></script></body></html>
"#,
        title = esc(title),
    )
}

/// A daemon's latest.json is rewritten every few seconds: files a minute
/// old are a daemon stopped or stuck (a final record is old by right).
/// The page's script says the same.
const STALE_S: f64 = 60.0;
const STALE_TEXT: &str = ": STALE, is the daemon running?";

/// Plain CSS: readable at 1280 px and at 360 px, plots as wide as fit.
/// Served at `/app.css`, not inline, so that the policy allows no inline
/// style or script at all (issue #39).
pub(crate) const STYLE: &str = "body{font:15px/1.4 system-ui,sans-serif;margin:0;color:#111;background:#fafafa}\
header{position:sticky;top:0;background:#fff;border-bottom:1px solid #ccc;padding:.5em 1em;z-index:1;display:flex;flex-wrap:wrap;align-items:baseline;gap:.3em 1.5em}\
nav{display:flex;flex-wrap:wrap;gap:.2em 1em}main{padding:0 1em 2em}\
section{background:#fff;border:1px solid #ddd;border-radius:6px;margin:1em 0;padding:.5em 1em}\
.cards{display:grid;grid-template-columns:repeat(auto-fit,minmax(min(100%,560px),1fr));gap:1em}\
svg{width:100%;height:auto;display:block}table{border-collapse:collapse;font-size:14px}\
td,th{padding:2px 8px;border-bottom:1px solid #eee;text-align:right;white-space:nowrap}\
th:first-child,td:first-child{text-align:left}.scroll{overflow-x:auto}\
.bad{color:#b00;font-weight:600}.ok{color:#070}.warn{color:#a60;font-weight:600}\
.badge{font-size:12px;padding:1px 6px;border-radius:8px;background:#eee;margin-left:1em}\
.badge.bad{background:#fdd}.badge.ok{background:#dfd}small{color:#555}\
td.why{text-align:left;white-space:normal}";

/// Opens the event stream; on each event fetches the live part again and
/// swaps it in. The token of the page's URL goes with both requests.
/// Served at `/app.js`.
pub(crate) const SCRIPT: &str = "(function(){var q=location.search,c=document.getElementById('conn');\
var base=location.pathname.replace(/\\/(history)?$/,'/');var part=location.pathname.endsWith('/history')?'history/part':'part';\
function load(){fetch(base+part+q,{cache:'no-store'}).then(function(r){if(r.ok)return r.text();throw r.status}).then(function(t){document.getElementById('live').innerHTML=t;})\
.catch(function(){});}\
var es=new EventSource(base+'events'+q);es.onopen=function(){c.textContent='live';c.className='badge ok'};\
es.onmessage=function(){load()};es.onerror=function(){c.textContent='disconnected: retrying';c.className='badge bad'};\
var at=Date.now(),seen=null;setInterval(function(){var a=document.getElementById('age');if(!a)return;if(a!==seen){seen=a;at=Date.now()}\
var s=parseFloat(a.dataset.age)+(Date.now()-at)/1000,stale=s>60&&a.dataset.final!=='true';\
a.textContent='written '+Math.round(s)+' s ago'+(stale?': STALE, is the daemon running?':'');a.className=stale?'bad':'ok'},1000);})();";

/// The live part of the main page.
pub(crate) fn main(v: &View) -> String {
    let mut out = String::new();
    for p in v.problems {
        let _ = write!(out, "<p class=\"bad\">{}</p>", esc(p));
    }
    let Some(r) = v.record else {
        return out;
    };
    out += &status(v, r);
    if r["waiting"].is_object() {
        out += &boards(r);
        return out;
    }
    out += "<div class=\"cards\">";
    let mut sensors: Vec<&str> = Vec::new();
    for c in r["channels"].as_array().into_iter().flatten() {
        let s = c["sensor"].as_str().unwrap_or("");
        if !sensors.contains(&s) {
            sensors.push(s);
        }
    }
    for s in sensors {
        out += &sensor_card(v, r, s);
    }
    out += "</div>";
    out += &relative(r);
    out += &boards(r);
    out
}

/// The record's window, its segments and whether it is provisional,
/// final or stale.
fn status(v: &View, r: &Value) -> String {
    // "2026-06-01 00:00:00", the whole stamp in the element's datetime.
    let time = |k: &str| {
        let t = r[k].as_str().unwrap_or("–");
        format!(
            "<time class=\"{}\" datetime=\"{}\">{}</time>",
            k.trim_start_matches("window_"),
            esc(t),
            esc(&t.get(..19).unwrap_or(t).replace('T', " "))
        )
    };
    let mut out = String::from("<section id=\"status\">");
    if let Some(w) = r["waiting"].as_object() {
        let _ = write!(
            out,
            "<p class=\"warn\">waiting for the first estimate: {:.0} of {:.0} s of data aligned</p>",
            w.get("aligned_s").and_then(Value::as_f64).unwrap_or(0.0),
            w.get("first_estimate_after_s")
                .and_then(Value::as_f64)
                .unwrap_or(0.0)
        );
    } else {
        let _ = write!(
            out,
            "<p><b>{}</b> &nbsp; {} .. {} UTC &nbsp; <span id=\"segments\">{} segments</span> (K<sub>eff</sub> {:.0}){}{}</p>",
            esc(r["config"].as_str().unwrap_or(v.site)),
            time("window_start"),
            time("window_end"),
            r["segments"].as_u64().unwrap_or(0),
            r["k_eff"].as_f64().unwrap_or(0.0),
            if r["bias_corrected"] == true {
                ", bias-corrected"
            } else {
                ""
            },
            match r["segments_dropped"].as_u64() {
                Some(d) if d > 0 => format!(", <span class=\"bad\">{d} dropped</span>"),
                _ => String::new(),
            }
        );
        // A sensor out comes first, in words (issue #38).
        for line in crate::view::health::out_lines(r) {
            let _ = write!(out, "<p class=\"bad out\">{}</p>", esc(&line));
        }
        if r["provisional"] == true {
            out += "<p class=\"warn\" id=\"provisional\">provisional: too few segments yet for the noise floors to be trusted</p>";
        } else if r["final"] == true {
            out += "<p class=\"ok\">final: the whole record</p>";
        }
    }
    if let Some(age) = v.age_s {
        // The page's script counts the age on from here, each second.
        let stale = age > STALE_S && r["final"] != true;
        let _ = write!(
            out,
            "<p id=\"age\" data-age=\"{age:.1}\" data-final=\"{}\" class=\"{}\">written {age:.0} s ago{}</p>",
            r["final"] == true,
            if stale { "bad" } else { "ok" },
            if stale { STALE_TEXT } else { "" }
        );
    }
    let _ = write!(
        out,
        "<p><small>as of {} UTC</small></p></section>",
        crate::time::utc(v.now_ns).get(..19).unwrap_or("")
    );
    out
}

/// A sensor's plot and its table: per channel and band, the PSD and each
/// method's noise floor with its 90 % interval, and the SNR.
fn sensor_card(v: &View, r: &Value, sensor: &str) -> String {
    let mut out = format!(
        "<section class=\"sensor\" id=\"sensor-{}\"><h3>{}</h3>",
        esc(sensor),
        esc(sensor)
    );
    match v.plots.iter().find(|p| p.sensor == sensor) {
        Some(p) => {
            let _ = write!(
                out,
                "<details open><summary>against frequency</summary>{}</details><details><summary>against period</summary>{}</details>",
                p.frequency, p.period
            );
        }
        None => {
            out +=
                "<p><small>no spectra.csv yet: the plot comes with the first estimate</small></p>"
        }
    }
    let channels: Vec<&Value> = r["channels"]
        .as_array()
        .into_iter()
        .flatten()
        .filter(|c| c["sensor"] == sensor)
        .collect();
    let used: Vec<(&str, &str)> = METHODS
        .iter()
        .copied()
        .filter(|(m, _)| {
            channels
                .iter()
                .flat_map(|c| c["bands"].as_array().into_iter().flatten())
                .any(|b| b[*m].is_object())
        })
        .collect();
    let unit = channels
        .first()
        .and_then(|c| c["unit"].as_str())
        .unwrap_or("");
    let _ = write!(
        out,
        "<div class=\"scroll\"><table><tr><th>channel</th><th>band, Hz</th><th>PSD</th>"
    );
    for (_, label) in &used {
        let _ = write!(out, "<th>{label}</th>");
    }
    let _ = write!(out, "<th>SNR</th></tr>");
    for c in &channels {
        for b in c["bands"].as_array().into_iter().flatten() {
            // Numbers only: a record's text may be anything (a band given
            // as a string was written into the page as it was).
            let edge = |i: usize| {
                b["band_hz"][i]
                    .as_f64()
                    .map_or("?".to_string(), |x| x.to_string())
            };
            let _ = write!(
                out,
                "<tr><td>{}</td><td>{}–{}</td><td>{}</td>",
                esc(c["channel"].as_str().unwrap_or("")),
                edge(0),
                edge(1),
                db(&b["psd_db"])
            );
            for (m, _) in &used {
                let x = &b[*m];
                let _ = write!(
                    out,
                    "<td>{} <small>[{}, {}]</small></td>",
                    db(&x["noise_db"]),
                    db(&x["ci90_db"][0]),
                    db(&x["ci90_db"][1])
                );
            }
            let snr = used.first().map_or(&Value::Null, |(m, _)| &b[*m]["snr_db"]);
            let _ = write!(out, "<td>{}</td></tr>", db(snr));
        }
    }
    let _ = write!(
        out,
        "</table></div><p><small>dB re 1 ({})²/Hz, band means; [90 % interval]; SNR of the first method, dB</small></p></section>",
        esc(unit)
    );
    out
}

/// Each sensor's orientation, gain and timing relative to the reference.
fn relative(r: &Value) -> String {
    let rows = r["relative_response"]
        .as_array()
        .cloned()
        .unwrap_or_default();
    if rows.is_empty() {
        return String::new();
    }
    let mut out = String::from(
        "<section id=\"relative\"><h3>relative response</h3><div class=\"scroll\"><table><tr><th>sensor</th><th>reference</th><th>yaw °</th><th>pitch °</th><th>roll °</th><th>gain</th><th>timing, µs</th></tr>",
    );
    for x in &rows {
        let deg = |k: &str| {
            x[k].as_f64()
                .map_or_else(|| "–".into(), |v| format!("{v:.3}"))
        };
        if let Some(why) = x["withheld"].as_str() {
            let _ = write!(
                out,
                "<tr><td>{}</td><td colspan=\"6\" class=\"warn\">withheld: {}</td></tr>",
                esc(x["sensor"].as_str().unwrap_or("")),
                esc(why)
            );
            continue;
        }
        let gains: Vec<String> = x["gain"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|g| g.as_f64().map_or("–".into(), |g| format!("{g:.4}")))
            .collect();
        let _ = write!(
            out,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(x["sensor"].as_str().unwrap_or("")),
            esc(x["reference"].as_str().unwrap_or("")),
            deg("yaw_deg"),
            deg("pitch_deg"),
            deg("roll_deg"),
            gains.join(" "),
            x["time_offset_s"]
                .as_f64()
                .map_or("–".into(), |t| format!("{:.2}", t * 1e6))
        );
    }
    out + "</table></div></section>"
}

/// Every board's and station's link and counters, and the DataLink sink.
fn boards(r: &Value) -> String {
    let mut out = String::from(
        "<section id=\"boards\"><h3>boards and links</h3><div class=\"scroll\"><table><tr><th>sensor</th><th>link</th><th>frames</th><th>gaps</th><th>CRC</th><th>lost</th><th>restarts</th><th>clipped</th><th>stalls</th><th></th></tr>",
    );
    for h in r["health"].as_array().into_iter().flatten() {
        let n = |v: &Value, k: &str| v[k].as_u64().unwrap_or(0);
        let s = &h["stream"];
        let state = h["link"]["state"].as_str().unwrap_or("replay");
        let bad = board_in_trouble(h);
        let why = link_down_why(h).map_or(String::new(), |w| esc(&w));
        let _ = write!(
            out,
            "<tr class=\"board{}\" data-sensor=\"{}\" data-state=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"why\">{why}</td></tr>",
            if bad { " bad" } else { "" },
            esc(h["sensor"].as_str().unwrap_or("")),
            esc(state),
            esc(h["sensor"].as_str().unwrap_or("")),
            esc(state),
            n(s, "frames"),
            n(s, "index_gaps"),
            n(s, "crc_failures"),
            n(s, "frames_lost"),
            n(s, "restarts"),
            n(s, "clipped_frames"),
            n(&h["alignment"], "stalls"),
        );
    }
    out += "</table></div>";
    let d = &r["datalink"];
    if d.is_object() {
        let n = |k: &str| d[k].as_u64().unwrap_or(0);
        let _ = write!(
            out,
            "<p id=\"datalink\" class=\"{}\">DataLink: {}, sent {}, in the spool {} ({:.1} MB), dropped {} (spool full {}, refused {}, damaged {}, unwritable {}), reconnects {}</p>",
            if datalink_in_trouble(d) { "bad" } else { "ok" },
            esc(d["state"].as_str().unwrap_or("-")),
            n("sent"),
            n("spooled"),
            n("spool_bytes") as f64 / 1e6,
            n("dropped"),
            d["dropped_why"]["full"].as_u64().unwrap_or(0),
            d["dropped_why"]["refused"].as_u64().unwrap_or(0),
            d["dropped_why"]["damaged"].as_u64().unwrap_or(0),
            d["dropped_why"]["unwritable"].as_u64().unwrap_or(0),
            n("reconnects"),
        );
    }
    out + "</section>"
}

/// The live part of `/history`: the noise over time, as `plot --history`
/// draws it.
pub(crate) fn history(v: &View, svg: Option<&str>, problem: Option<&str>) -> String {
    match (svg, problem) {
        (Some(svg), _) => format!("<section id=\"history\">{svg}</section>"),
        (None, Some(p)) => format!("<section><p class=\"bad\">{}</p></section>", esc(p)),
        (None, None) => format!(
            "<section><p>{}: no noise history yet; one line is written every output.history_every_s of data (0 turns it off)</p></section>",
            esc(v.site)
        ),
    }
}

/// The index of several groups (`--config-dir`): each one's state, and a
/// link to its page.
pub(crate) fn index(groups: &[(String, Option<&Value>)], query: &str) -> String {
    let mut out = String::from(
        "<section><table><tr><th>group</th><th>segments</th><th>state</th><th>boards</th></tr>",
    );
    for (name, r) in groups {
        let (segments, state, boards) = match r {
            None => (
                "–".to_string(),
                "<span class=\"bad\">no record</span>".to_string(),
                String::new(),
            ),
            Some(r) => {
                let health = r["health"].as_array().cloned().unwrap_or_default();
                let down = health.iter().filter(|h| board_in_trouble(h)).count();
                (
                    r["segments"].as_u64().unwrap_or(0).to_string(),
                    if r["waiting"].is_object() {
                        "waiting".into()
                    } else if r["provisional"] == true {
                        "<span class=\"warn\">provisional</span>".into()
                    } else {
                        "<span class=\"ok\">estimating</span>".into()
                    },
                    format!(
                        "<span class=\"{}\">{} of {} in trouble</span>",
                        if down > 0 { "bad" } else { "ok" },
                        down,
                        health.len()
                    ),
                )
            }
        };
        let _ = write!(
            out,
            "<tr><td><a href=\"g/{}/{}\">{}</a></td><td>{segments}</td><td>{state}</td><td>{boards}</td></tr>",
            esc(name),
            esc(query),
            esc(name)
        );
    }
    out + "</table></section>"
}

#[cfg(test)]
mod tests {
    use super::*;

    fn status_of(record: Value, age_s: f64) -> String {
        let v = View {
            site: "g",
            record: Some(&record),
            age_s: Some(age_s),
            plots: &[],
            problems: &[],
            now_ns: 0,
        };
        status(&v, &record)
    }

    /// Files a minute old are a stopped daemon, in red; a final record is
    /// never stale; the age goes to the page's script to count on.
    #[test]
    fn old_files_are_stale_unless_the_record_is_final() {
        let live = serde_json::json!({"segments": 3, "final": false});
        let s = status_of(live.clone(), 120.0);
        assert!(s.contains("STALE") && s.contains("class=\"bad\""), "{s}");
        assert!(s.contains("data-age=\"120.0\""), "{s}");
        assert!(!status_of(live, 5.0).contains("STALE"));
        let fin = serde_json::json!({"segments": 3, "final": true});
        assert!(!status_of(fin, 1e6).contains("STALE"));
    }

    #[test]
    fn text_from_files_is_escaped() {
        assert_eq!(
            esc("<a href='x'>&\"</a>"),
            "&lt;a href=&#39;x&#39;&gt;&amp;&quot;&lt;/a&gt;"
        );
        let r = serde_json::json!({"health": [{"sensor": "s1", "link": {"state": "down",
            "last_error": "<script>alert(1)</script>"}, "stream": {}, "alignment": {}}]});
        let b = boards(&r);
        assert!(
            !b.contains("<script>") && b.contains("&lt;script&gt;"),
            "{b}"
        );
    }
}
