//! One output directory as the web view sees it: its files are followed
//! (as `huddle tail` follows them), and each change is drawn once into a
//! `Snapshot` that every browser and scrape is served from. The drawing
//! happens here, on the follower's thread, never on the server's: a page
//! request costs a copy of text, whatever the plots cost.

use std::path::{Path, PathBuf};
use std::time::SystemTime;

use serde_json::Value;

use super::{metrics, page};
use crate::report::history::{HISTORY_FILE, HistoryLine};
use crate::sink::outputs::{ESTIMATES_FILE, LATEST_FILE, SPECTRA_FILE};
use crate::view::plot::{GroupBy, PlotData, PlotOptions, XAxis};

pub(crate) use crate::view::files::MAX_READ;
use crate::view::files::{last_record, read_bounded, read_tail};

/// The largest spectra.csv drawn (a 65536-point segment at 1 kHz with
/// every bin is 40 MB); a larger one is served at /api but not drawn.
const MAX_SPECTRA: u64 = 64 << 20;

/// A huddle group's output directory, as served: its name in the URL
/// (`/g/<name>/` with several) and where its files are.
#[derive(Debug, Clone)]
pub struct Site {
    /// Its name in URLs and in the metrics' `group` label.
    pub name: String,
    /// The output directory whose files it shows.
    pub dir: PathBuf,
}

/// Everything a request needs of one site, drawn at its last change.
#[derive(Debug, Default)]
pub(crate) struct Snapshot {
    /// The newest record (latest.json, else the last of estimates.jsonl).
    pub record: Option<Value>,
    /// `/api/latest.json`'s body.
    pub latest_json: String,
    /// The live part of `/` and of `/history`.
    pub main: String,
    pub history: String,
    /// The site's lines of `/metrics` (no HELP or TYPE lines).
    pub metrics: Vec<metrics::Sample>,
}

/// A file's size and modification time: what tells a change.
type Stamp = Option<(u64, SystemTime)>;

fn stamp(path: &Path) -> Stamp {
    let m = std::fs::metadata(path).ok()?;
    Some((m.len(), m.modified().ok()?))
}

/// How often a snapshot is drawn again with nothing changed: the page's
/// script counts the age of the files on by itself, each second, so this
/// only keeps the age right for a client without script (and /metrics'
/// view of it). Each second, it cost 0.72 of a core for 5,000 sensors
/// (issue #39).
const REDRAW: std::time::Duration = std::time::Duration::from_secs(60);

/// What a poll found.
pub(crate) enum Found {
    /// The files changed: browsers are told.
    Changed(Snapshot),
    /// Nothing changed, but the age the page states has moved on: the
    /// snapshot is replaced without telling anyone.
    Older(Snapshot),
}

/// Follows one site's files; `poll` draws a new snapshot when any changed.
pub(crate) struct Follower {
    pub site: Site,
    stamps: [Stamp; 4],
    /// When a snapshot was last drawn (the first poll always draws).
    drawn: Option<std::time::Instant>,
    /// The newest record and its text, read again when the files change.
    record: Option<Value>,
    latest_json: String,
    /// The spectra plots, per sensor, against frequency and period: drawn
    /// when spectra.csv changes.
    plots: Vec<page::SensorPlot>,
    history_svg: Option<String>,
    problems: [Option<String>; 2],
}

impl Follower {
    pub fn new(site: Site) -> Self {
        Self {
            site,
            stamps: [None; 4],
            drawn: None,
            record: None,
            latest_json: String::new(),
            plots: Vec::new(),
            history_svg: None,
            problems: [None, None],
        }
    }

    /// A new snapshot if any file changed since the last poll, or if the
    /// last is [`REDRAW`] old.
    pub fn poll(&mut self, now_ns: i64) -> Option<Found> {
        let dir = self.site.dir.clone();
        let now =
            [LATEST_FILE, ESTIMATES_FILE, SPECTRA_FILE, HISTORY_FILE].map(|f| stamp(&dir.join(f)));
        let changed = now != self.stamps || self.drawn.is_none();
        if !changed && self.drawn.is_some_and(|t| t.elapsed() < REDRAW) {
            return None;
        }
        if changed {
            if now[2] != self.stamps[2] {
                self.draw_spectra(now[2]);
            }
            if now[3] != self.stamps[3] {
                self.draw_history();
            }
            (self.record, self.latest_json) = self.read_record();
        }
        self.stamps = now;
        self.drawn = Some(std::time::Instant::now());
        let snapshot = self.snapshot(now_ns);
        Some(if changed {
            Found::Changed(snapshot)
        } else {
            Found::Older(snapshot)
        })
    }

    fn snapshot(&self, now_ns: i64) -> Snapshot {
        let dir = &self.site.dir;
        let record = self.record.clone();
        // The history's problems are the history page's own.
        let mut problems: Vec<String> = self.problems[0].iter().cloned().collect();
        if record.is_none() {
            problems.push(format!(
                "{}: no {LATEST_FILE} or {ESTIMATES_FILE} yet",
                dir.display()
            ));
        }
        let age_s = self.stamps[0]
            .or(self.stamps[1])
            .and_then(|(_, t)| t.elapsed().ok())
            .map(|d| d.as_secs_f64());
        let view = page::View {
            site: &self.site.name,
            record: record.as_ref(),
            age_s,
            plots: &self.plots,
            problems: &problems,
            now_ns,
        };
        Snapshot {
            main: page::main(&view),
            history: page::history(
                &view,
                self.history_svg.as_deref(),
                self.problems[1].as_deref(),
            ),
            metrics: record
                .as_ref()
                .map(|r| metrics::samples(&self.site.name, r))
                .unwrap_or_default(),
            latest_json: self.latest_json.clone(),
            record,
        }
    }

    /// latest.json if there is one (a daemon's), else the last complete
    /// line of estimates.jsonl (a replay's).
    fn read_record(&self) -> (Option<Value>, String) {
        let dir = &self.site.dir;
        if let Ok(text) = read_bounded(&dir.join(LATEST_FILE)) {
            if let Some(v) = crate::view::tail::parse_record(&text) {
                return (Some(v), text);
            }
        }
        last_record(&dir.join(ESTIMATES_FILE))
            .map_or((None, String::new()), |(v, line)| (Some(v), line))
    }

    fn draw_spectra(&mut self, stamp: Stamp) {
        self.plots.clear();
        self.problems[0] = None;
        let Some((len, _)) = stamp else { return };
        if len > MAX_SPECTRA {
            self.problems[0] = Some(format!(
                "{SPECTRA_FILE} is {len} bytes, more than the {MAX_SPECTRA} the page draws; it is served at api/{SPECTRA_FILE}"
            ));
            return;
        }
        match PlotData::load(&self.site.dir) {
            Ok(data) => self.plots = sensor_plots(&data),
            Err(e) => self.problems[0] = Some(e.to_string()),
        }
    }

    fn draw_history(&mut self) {
        self.history_svg = None;
        self.problems[1] = None;
        let path = self.site.dir.join(HISTORY_FILE);
        // No history yet (none written, or history off) is no problem.
        let Ok(text) = read_tail(&path) else { return };
        if text.trim().is_empty() {
            return;
        }
        // A tail begins mid-line: its first line is not a whole one.
        let text = match stamp(&path) {
            Some((len, _)) if len > MAX_READ => text.split_once('\n').map_or("", |t| t.1),
            _ => &text,
        };
        let drawn =
            crate::report::history::parse(text, &path, 0).and_then(|lines: Vec<HistoryLine>| {
                crate::view::plot::history::history_svg(
                    &lines,
                    &format!("{}: noise over time", self.site.name),
                    (960, 600),
                )
            });
        match drawn {
            Ok(svg) => self.history_svg = Some(svg),
            Err(e) => self.problems[1] = Some(e.to_string()),
        }
    }
}

/// The most points a web plot draws per curve: a plot is 720 pixels wide,
/// and a page of six sensors stays near half a megabyte.
const PLOT_POINTS: usize = 400;

/// `data` averaged into at most `points` log-spaced frequency bins (the
/// linear mean of each, as `plot`'s smoothing takes it; a bin whose mean is
/// <= 0 is not drawn): a page a phone loads every minute, whatever the
/// segment length.
fn binned(data: &PlotData, points: usize) -> PlotData {
    let freqs = &data.freqs;
    let (lo, hi) = match (freqs.iter().find(|&&f| f > 0.0), freqs.last()) {
        (Some(&lo), Some(&hi)) if hi > lo => (lo, hi),
        _ => return data.clone(),
    };
    let step = (hi / lo).ln() / points as f64;
    // Each row's bin, once for every curve: rows below the first positive
    // frequency drop out.
    let bin_of: Vec<Option<usize>> = freqs
        .iter()
        .map(|&f| (f > 0.0).then(|| (((f / lo).ln() / step) as usize).min(points - 1)))
        .collect();
    let mut keep = vec![false; points];
    for b in bin_of.iter().flatten() {
        keep[*b] = true;
    }
    let mean = |v: &[f64]| -> Vec<f64> {
        let mut sums = vec![(0.0, 0usize); points];
        for (b, &x) in bin_of.iter().zip(v) {
            if let (Some(b), true) = (b, x.is_finite()) {
                sums[*b].0 += x;
                sums[*b].1 += 1;
            }
        }
        sums.into_iter()
            .map(|(s, n)| {
                if n > 0 && s > 0.0 {
                    s / n as f64
                } else {
                    f64::NAN
                }
            })
            .collect()
    };
    let pick = |v: Vec<f64>| -> Vec<f64> {
        v.into_iter()
            .zip(&keep)
            .filter(|(_, k)| **k)
            .map(|(x, _)| x)
            .collect()
    };
    let centre = |b: usize| lo * ((b as f64 + 0.5) * step).exp();
    let curve = |v: &[f64]| pick(mean(v));
    PlotData {
        freqs: pick((0..points).map(centre).collect()),
        channels: data
            .channels
            .iter()
            .map(|c| crate::view::plot::Curves {
                id: c.id.clone(),
                sensor: c.sensor.clone(),
                channel: c.channel.clone(),
                psd: curve(&c.psd),
                three_channel: c.three_channel.as_deref().map(curve),
                three_channel_rotated: c.three_channel_rotated.as_deref().map(curve),
                multi_axis: c.multi_axis.as_deref().map(curve),
                two_sensor: c.two_sensor.as_deref().map(curve),
                multi_axis_ci: c.multi_axis_ci.as_ref().map(|(l, h)| (curve(l), curve(h))),
                truth: c.truth.as_deref().map(curve),
            })
            .collect(),
        unit: data.unit.clone(),
        title: data.title.clone(),
    }
}

/// One plot per sensor, one panel each, against frequency and against
/// period.
fn sensor_plots(data: &PlotData) -> Vec<page::SensorPlot> {
    let data = &binned(data, PLOT_POINTS);
    let mut sensors: Vec<&str> = Vec::new();
    for c in &data.channels {
        if !sensors.contains(&c.sensor.as_str()) {
            sensors.push(&c.sensor);
        }
    }
    sensors
        .into_iter()
        .map(|sensor| {
            let one = PlotData {
                freqs: data.freqs.clone(),
                channels: data
                    .channels
                    .iter()
                    .filter(|c| c.sensor == sensor)
                    .cloned()
                    .collect(),
                unit: data.unit.clone(),
                title: sensor.to_string(),
            };
            let draw = |x: XAxis| {
                let opts = PlotOptions {
                    by: GroupBy::Sensor,
                    x,
                    smooth: None,
                    width: 600,
                    height: 440,
                    svg: true,
                };
                crate::view::plot::plot_svg(&one, &opts)
                    .unwrap_or_else(|e| page::failed_svg(&e.to_string()))
            };
            page::SensorPlot {
                sensor: sensor.to_string(),
                frequency: draw(XAxis::Frequency),
                period: draw(XAxis::Period),
            }
        })
        .collect()
}
