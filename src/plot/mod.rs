//! `huddle plot`: the PSD and both noise floors against frequency, log-log
//! in dB, per sensor or per axis, with an SNR panel and, for acceleration or
//! velocity, Peterson's NLNM and NHNM. PNG or SVG through plotters, text in
//! an embedded font so it renders the same on any machine.

pub mod history;
pub mod noise_models;

use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::error::{Error, IoContext, Result};
use crate::output::{ESTIMATES_FILE, SPECTRA_FILE};
use crate::tail::parse_record;

static FONT: &[u8] = include_bytes!("DejaVuSans.ttf");

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        if plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_err() {
            panic!("the embedded font is a valid TrueType file");
        }
    });
}

/// One channel's curves from spectra.csv (unit^2/Hz per bin).
#[derive(Debug, Clone)]
pub struct Curves {
    pub id: String,
    pub sensor: String,
    pub channel: String,
    pub psd: Vec<f64>,
    pub three_channel: Option<Vec<f64>>,
    /// Three-channel with the others rotated onto this sensor.
    pub three_channel_rotated: Option<Vec<f64>>,
    pub multi_axis: Option<Vec<f64>>,
    /// The multi-axis estimate's 90 % interval, per bin: (low, high).
    pub multi_axis_ci: Option<(Vec<f64>, Vec<f64>)>,
}

/// What a plot shows.
#[derive(Debug, Clone)]
pub struct PlotData {
    pub freqs: Vec<f64>,
    pub channels: Vec<Curves>,
    pub unit: Option<String>,
    pub title: String,
}

/// How channels are grouped into panels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GroupBy {
    Sensor,
    Axis,
}

#[derive(Debug, Clone, Copy)]
pub struct PlotOptions {
    pub by: GroupBy,
    /// Fractional-octave smoothing width (1/3 for third-octave), if any.
    pub smooth: Option<f64>,
    pub width: u32,
    pub height: u32,
    pub svg: bool,
}

impl PlotData {
    /// Reads spectra.csv (a file, or the one in a directory) and, where it
    /// is beside it, the last record of estimates.jsonl for title and unit.
    pub fn load(input: &Path) -> Result<PlotData> {
        let (csv, dir): (PathBuf, PathBuf) = if input.is_dir() {
            (input.join(SPECTRA_FILE), input.to_owned())
        } else {
            (
                input.to_owned(),
                input.parent().map(Path::to_owned).unwrap_or_default(),
            )
        };
        let text = std::fs::read_to_string(&csv).at(&csv)?;
        let mut lines = text.lines();
        let header: Vec<&str> = lines
            .next()
            .ok_or_else(|| {
                Error::Invalid(format!(
                    "{}: empty; expected huddle's spectra.csv",
                    csv.display()
                ))
            })?
            .split(',')
            .collect();
        if header.first() != Some(&"freq_hz") {
            return Err(Error::Invalid(format!(
                "{}: line 1 does not start with freq_hz: not a huddle spectra.csv",
                csv.display()
            )));
        }
        let mut cols = vec![Vec::new(); header.len()];
        for (n, line) in lines.enumerate() {
            for (c, v) in line.split(',').enumerate().take(header.len()) {
                let x = if v.is_empty() {
                    f64::NAN
                } else {
                    v.parse().map_err(|_| {
                        Error::Invalid(format!(
                            "{}: line {}: {v:?} is not a number",
                            csv.display(),
                            n + 2
                        ))
                    })?
                };
                cols[c].push(x);
            }
        }
        let col = |name: &str| {
            header
                .iter()
                .position(|h| *h == name)
                .map(|i| cols[i].clone())
        };
        let mut channels = Vec::new();
        for h in &header {
            let Some(id) = h.strip_suffix(".psd") else {
                continue;
            };
            let (sensor, channel) = id.rsplit_once('.').unwrap_or((id, ""));
            channels.push(Curves {
                id: id.to_string(),
                sensor: sensor.to_string(),
                channel: channel.to_string(),
                psd: col(h).unwrap_or_default(),
                three_channel: col(&format!("{id}.noise_three_channel")),
                three_channel_rotated: col(&format!("{id}.noise_three_channel_rotated")),
                multi_axis: col(&format!("{id}.noise_multi_axis")),
                multi_axis_ci: col(&format!("{id}.noise_multi_axis_lo90"))
                    .zip(col(&format!("{id}.noise_multi_axis_hi90"))),
            });
        }
        let record = std::fs::read_to_string(dir.join(ESTIMATES_FILE))
            .ok()
            .and_then(|t| t.lines().rev().find_map(parse_record));
        // Times to the second: 2026-06-01T00:00:00Z.
        let when = |v: &serde_json::Value| {
            v.as_str()
                .map_or("?".to_string(), |t| format!("{}Z", &t[..t.len().min(19)]))
        };
        let title = match &record {
            Some(r) => format!(
                "{}   {} .. {}   {} segments",
                r["config"].as_str().unwrap_or("huddle"),
                when(&r["window_start"]),
                when(&r["window_end"]),
                r["segments"]
            ),
            None => csv.display().to_string(),
        };
        let unit = record.and_then(|r| r["channels"][0]["unit"].as_str().map(String::from));
        Ok(PlotData {
            freqs: cols[0].clone(),
            channels,
            unit,
            title,
        })
    }
}

/// Outlines (low bound forward, high bound back, in dB, held within the
/// chart's `y` range: polygons are not clipped) of the runs of bins where
/// both bounds of an interval are drawable.
fn interval_runs(
    freqs: &[f64],
    lo: &[f64],
    hi: &[f64],
    (y_min, y_max): (f64, f64),
) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut run: Vec<(f64, f64, f64)> = Vec::new();
    let mut flush = |run: &mut Vec<(f64, f64, f64)>| {
        if run.len() > 1 {
            let mut poly: Vec<(f64, f64)> = run.iter().map(|&(f, l, _)| (f, l)).collect();
            poly.extend(run.iter().rev().map(|&(f, _, h)| (f, h)));
            out.push(poly);
        }
        run.clear();
    };
    for k in 1..freqs.len() {
        match (to_db(lo[k]), to_db(hi[k])) {
            (Some(l), Some(h)) if freqs[k] > 0.0 => {
                run.push((freqs[k], l.clamp(y_min, y_max), h.clamp(y_min, y_max)))
            }
            _ => flush(&mut run),
        }
    }
    flush(&mut run);
    out
}

/// The median of the finite values within f / 2^(w/2) .. f 2^(w/2).
pub fn smooth_median(freqs: &[f64], values: &[f64], width_octaves: f64) -> Vec<f64> {
    let half = 2f64.powf(width_octaves / 2.0);
    freqs
        .iter()
        .map(|&f| {
            let (lo, hi) = (f / half, f * half);
            let mut inside: Vec<f64> = freqs
                .iter()
                .zip(values)
                .filter(|&(&g, v)| g >= lo && g <= hi && v.is_finite())
                .map(|(_, &v)| v)
                .collect();
            if inside.is_empty() {
                return f64::NAN;
            }
            inside.sort_by(f64::total_cmp);
            inside[inside.len() / 2]
        })
        .collect()
}

/// Fractional-octave smoothing: the mean power within f / 2^(w/2) .. f 2^(w/2).
pub fn smooth(freqs: &[f64], values: &[f64], width_octaves: f64) -> Vec<f64> {
    let half = 2f64.powf(width_octaves / 2.0);
    freqs
        .iter()
        .map(|&f| {
            let (lo, hi) = (f / half, f * half);
            // Linear mean of every bin (negative ones too), then the log
            // is taken by the caller: a mean <= 0 is not drawn.
            let (sum, n) = freqs
                .iter()
                .zip(values)
                .filter(|&(&g, v)| g >= lo && g <= hi && v.is_finite())
                .fold((0.0, 0), |(s, n), (_, v)| (s + v, n + 1));
            if n > 0 && sum > 0.0 {
                sum / n as f64
            } else {
                f64::NAN
            }
        })
        .collect()
}

const COLORS: [RGBColor; 9] = [
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(188, 189, 34),
];
pub const MODEL_COLOR: RGBColor = RGBColor(110, 110, 110);

fn channel_color(i: usize) -> RGBColor {
    COLORS[i % COLORS.len()]
}

fn to_db(v: f64) -> Option<f64> {
    (v.is_finite() && v > 0.0).then(|| 10.0 * v.log10())
}

/// A polyline in (Hz, dB).
type Line = Vec<(f64, f64)>;

/// Runs of consecutive drawable points (a non-positive estimate breaks a line).
fn runs(freqs: &[f64], db: impl Fn(usize) -> Option<f64>) -> Vec<Line> {
    let mut out: Vec<Line> = vec![Vec::new()];
    for (k, &f) in freqs.iter().enumerate().skip(1) {
        match db(k) {
            Some(y) => out.last_mut().unwrap().push((f, y)),
            None if !out.last().unwrap().is_empty() => out.push(Vec::new()),
            None => {}
        }
    }
    out.retain(|r| r.len() > 1);
    out
}

/// Writes the plot to `out` (PNG, or SVG with `opts.svg`).
pub fn plot(data: &PlotData, out: &Path, opts: &PlotOptions) -> Result<()> {
    register_font();
    let failed =
        |e: String| Error::Invalid(format!("{}: cannot draw the plot: {e}", out.display()));
    if opts.svg {
        let root = SVGBackend::new(out, (opts.width, opts.height)).into_drawing_area();
        draw(root, data, opts).map_err(|e| failed(e.to_string()))
    } else {
        let root = BitMapBackend::new(out, (opts.width, opts.height)).into_drawing_area();
        draw(root, data, opts).map_err(|e| failed(e.to_string()))
    }
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    data: &PlotData,
    opts: &PlotOptions,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let (top, body) = root.split_vertically(44);
    top.titled(&data.title, ("sans-serif", 22).into_font())?;
    let groups: Vec<(String, Vec<&Curves>)> = {
        let mut keys: Vec<String> = Vec::new();
        for c in &data.channels {
            let k = match opts.by {
                GroupBy::Sensor => c.sensor.clone(),
                GroupBy::Axis => c.channel.clone(),
            };
            if !keys.contains(&k) {
                keys.push(k);
            }
        }
        keys.into_iter()
            .map(|k| {
                let members = data
                    .channels
                    .iter()
                    .filter(|c| match opts.by {
                        GroupBy::Sensor => c.sensor == k,
                        GroupBy::Axis => c.channel == k,
                    })
                    .collect();
                (k, members)
            })
            .collect()
    };
    let n = groups.len().max(1);
    let height = body.dim_in_pixel().1;
    let (upper, lower) = body.split_vertically((height as f64 * 0.68) as u32);
    let noise_panels = upper.split_evenly((1, n));
    let snr_panels = lower.split_evenly((1, n));
    let freqs = &data.freqs;
    let (f_lo, f_hi) = (
        freqs.get(1).copied().unwrap_or(0.01),
        freqs.last().copied().unwrap_or(1.0),
    );
    let prepare = |v: &[f64]| match opts.smooth {
        Some(w) => smooth(freqs, v, w),
        None => v.to_vec(),
    };
    // Interval bounds are smoothed by their median: a few bins with an
    // estimate near 0 have very wide intervals that a mean would spread.
    let prepare_bound = |v: &[f64]| match opts.smooth {
        Some(w) => smooth_median(freqs, v, w),
        None => v.to_vec(),
    };
    let unit = data.unit.clone().unwrap_or_else(|| "unit".into());
    let models: Option<[Vec<(f64, f64)>; 2]> = data.unit.as_ref().and_then(|u| {
        let line = |m: fn(f64) -> Option<f64>| -> Option<Vec<(f64, f64)>> {
            let pts: Vec<(f64, f64)> = freqs
                .iter()
                .skip(1)
                .filter_map(|&f| noise_models::in_unit_db(m(1.0 / f)?, f, u).map(|y| (f, y)))
                .collect();
            (pts.len() > 1).then_some(pts)
        };
        Some([line(noise_models::nlnm_db)?, line(noise_models::nhnm_db)?])
    });

    for (g, (name, members)) in groups.iter().enumerate() {
        let series: Vec<(usize, &str, Vec<Line>)> = members
            .iter()
            .enumerate()
            .flat_map(|(i, c)| {
                let psd = prepare(&c.psd);
                let three = c.three_channel.as_ref().map(|v| prepare(v));
                let multi = c.multi_axis.as_ref().map(|v| prepare(v));
                let mut s = vec![(i, "psd", runs(freqs, |k| to_db(psd[k])))];
                if let Some(t) = three {
                    s.push((i, "three", runs(freqs, |k| to_db(t[k]))));
                }
                if let Some(r) = c.three_channel_rotated.as_ref().map(|v| prepare(v)) {
                    s.push((i, "rotated", runs(freqs, |k| to_db(r[k]))));
                }
                if let Some(m) = multi {
                    s.push((i, "multi", runs(freqs, |k| to_db(m[k]))));
                }
                s
            })
            .collect();
        let model_ys = models.iter().flatten().flatten().map(|p| p.1);
        let ys = series
            .iter()
            .flat_map(|(_, _, r)| r.iter().flatten().map(|p| p.1))
            .chain(model_ys);
        let (mut y_lo, mut y_hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
            (a.min(y), b.max(y))
        });
        if !y_lo.is_finite() {
            (y_lo, y_hi) = (-200.0, -100.0);
        }
        let mut chart = ChartBuilder::on(&noise_panels[g])
            .caption(
                format!("{name}  (dB re 1 ({unit})^2/Hz)"),
                ("sans-serif", 16),
            )
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(48)
            .build_cartesian_2d((f_lo..f_hi).log_scale(), (y_lo - 5.0)..(y_hi + 5.0))?;
        chart
            .configure_mesh()
            .x_desc("Hz")
            .label_style(("sans-serif", 12))
            .draw()?;
        if let Some([nlnm, nhnm]) = &models {
            for (pts, label) in [(nlnm, "NLNM"), (nhnm, "NHNM")] {
                chart
                    .draw_series(LineSeries::new(pts.clone(), MODEL_COLOR.stroke_width(2)))?
                    .label(label)
                    .legend(|(x, y)| {
                        PathElement::new(vec![(x, y), (x + 16, y)], MODEL_COLOR.stroke_width(2))
                    });
            }
        }
        for (i, kind, pieces) in &series {
            let color = channel_color(*i);
            let (style, label) = match *kind {
                "psd" => (
                    color.mix(0.35).stroke_width(1),
                    format!("{} PSD", members[*i].id),
                ),
                "three" => (
                    color.mix(0.7).stroke_width(1),
                    format!("{} 3-channel", members[*i].id),
                ),
                "rotated" => (
                    color.mix(0.55).stroke_width(2),
                    format!("{} 3-channel rotated", members[*i].id),
                ),
                _ => (
                    color.stroke_width(3),
                    format!("{} multi-axis", members[*i].id),
                ),
            };
            if *kind == "multi" {
                // The 90 % interval, shaded where both bounds are > 0.
                if let Some((lo, hi)) = &members[*i].multi_axis_ci {
                    let (lo, hi) = (prepare_bound(lo), prepare_bound(hi));
                    for band in interval_runs(freqs, &lo, &hi, (y_lo, y_hi)) {
                        chart.draw_series(std::iter::once(Polygon::new(
                            band,
                            color.mix(0.18).filled(),
                        )))?;
                    }
                }
            }
            for (p, piece) in pieces.iter().enumerate() {
                let drawn = chart.draw_series(LineSeries::new(piece.clone(), style))?;
                if p == 0 {
                    drawn
                        .label(label.clone())
                        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], style));
                }
            }
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerLeft)
            .label_font(("sans-serif", 11))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;

        // SNR by the multi-axis method where it applies, else three-channel.
        let mut snr_chart = ChartBuilder::on(&snr_panels[g])
            .caption(format!("{name}  SNR dB"), ("sans-serif", 14))
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(48)
            .build_cartesian_2d((f_lo..f_hi).log_scale(), -10.0..90.0)?;
        snr_chart
            .configure_mesh()
            .x_desc("Hz")
            .label_style(("sans-serif", 12))
            .draw()?;
        for (i, c) in members.iter().enumerate() {
            let Some(noise) = c.multi_axis.as_ref().or(c.three_channel.as_ref()) else {
                continue;
            };
            let (psd, noise) = (prepare(&c.psd), prepare(noise));
            for piece in runs(freqs, |k| {
                to_db((psd[k] - noise[k]) / noise[k]).map(|v| v.clamp(-10.0, 90.0))
            }) {
                snr_chart.draw_series(LineSeries::new(piece, channel_color(i).stroke_width(2)))?;
            }
        }
    }
    root.present()
}
