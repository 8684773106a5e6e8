//! `huddle plot`: the PSD and both noise floors against frequency, log-log
//! in dB, per sensor or per axis, with an SNR panel and, for acceleration or
//! velocity, Peterson's NLNM and NHNM. PNG or SVG through plotters, text in
//! an embedded font so it renders the same on any machine.

pub mod history;
mod legend;
pub mod noise_models;
mod smooth;

use legend::{Dash, LegendEntry, draw_legend, draw_line, legend_height, shared_legend, style_of};
use smooth::{smooth, smooth_median};

use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::error::{Error, IoContext, Result};
use crate::sink::outputs::{ESTIMATES_FILE, SPECTRA_FILE};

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
    /// Holcomb's two-sensor estimate, where only two sensors have the
    /// channel: an upper bound, drawn and labelled as one.
    pub two_sensor: Option<Vec<f64>>,
    /// The multi-axis estimate's 90 % interval, per bin: (low, high).
    pub multi_axis_ci: Option<(Vec<f64>, Vec<f64>)>,
    /// The simulator's true noise, where a truth.csv was given or found.
    pub truth: Option<Vec<f64>>,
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

/// What the x axis shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum XAxis {
    Frequency,
    /// Period, s (1/f), as seismologists read noise models.
    Period,
}

#[derive(Debug, Clone, Copy)]
pub struct PlotOptions {
    pub by: GroupBy,
    pub x: XAxis,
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
        // Line by line: a long segment's spectra.csv is tens of MB, and the
        // web view reads it again at each update.
        use std::io::BufRead;
        let mut lines = std::io::BufReader::new(crate::view::files::open_regular(&csv).at(&csv)?)
            .lines()
            .map_while(std::result::Result::ok);
        let first = lines.next();
        let header: Vec<&str> = first
            .as_deref()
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
        // A column with no estimate anywhere (a method that does not
        // apply: multi-axis for two sensors) is no curve, and no label.
        let col = |name: &str| {
            header
                .iter()
                .position(|h| *h == name)
                .map(|i| cols[i].clone())
                .filter(|v| v.iter().any(|x| x.is_finite()))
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
                psd: header
                    .iter()
                    .position(|x| x == h)
                    .map(|i| cols[i].clone())
                    .unwrap_or_default(),
                three_channel: col(&format!("{id}.noise_three_channel")),
                three_channel_rotated: col(&format!("{id}.noise_three_channel_rotated")),
                multi_axis: col(&format!("{id}.noise_multi_axis")),
                two_sensor: col(&format!("{id}.noise_two_sensor_upper_bound")),
                multi_axis_ci: col(&format!("{id}.noise_multi_axis_lo90"))
                    .zip(col(&format!("{id}.noise_multi_axis_hi90"))),
                truth: None,
            });
        }
        // From the file's tail: it grows for weeks, and the web view draws
        // through here at each update (issue #39: 1 GB read each time).
        let record = crate::view::files::last_record(&dir.join(ESTIMATES_FILE)).map(|(r, _)| r);
        // Times to the second: 2026-06-01T00:00:00Z.
        let when = |v: &serde_json::Value| {
            v.as_str().map_or("?".to_string(), |t| {
                format!("{}Z", t.chars().take(19).collect::<String>())
            })
        };
        let df = cols[0].get(1).copied().unwrap_or(0.0);
        // Where the rows thin out to every n-th bin (see SpectraGrid).
        let grid = cols[0]
            .windows(2)
            .find(|w| w[1] - w[0] > 1.5 * df)
            .map(|w| {
                format!(
                    " (a row per {:.0} above {:.1} Hz)",
                    (w[1] - w[0]) / df,
                    w[0]
                )
            })
            .unwrap_or_default();
        let title = match &record {
            Some(r) => format!(
                "{}   {} .. {}   {} segments (K_eff {:.0}), {:.4} Hz bins{grid}{}",
                r["config"].as_str().unwrap_or("huddle"),
                when(&r["window_start"]),
                when(&r["window_end"]),
                r["segments"],
                r["k_eff"].as_f64().unwrap_or(0.0),
                df,
                if r["bias_corrected"] == true {
                    ", bias-corrected"
                } else {
                    ""
                }
            ),
            None => csv.display().to_string(),
        };
        let unit = record.and_then(|r| r["channels"][0]["unit"].as_str().map(String::from));
        // A truth.csv beside the spectra (a simulated fixture's), if any.
        if let Some(t) = crate::report::table::Truth::read_at(
            &dir.join(crate::source::fixture::TRUTH_CSV),
            &cols[0],
        ) {
            for c in &mut channels {
                c.truth = t.column(&c.id).map(<[f64]>::to_vec);
            }
        }
        Ok(PlotData {
            freqs: cols[0].clone(),
            channels,
            unit,
            title,
        })
    }
}

impl PlotData {
    /// Overlays the truth.csv at `path` (a file or a fixture directory).
    pub fn with_truth(mut self, path: &Path) -> Result<PlotData> {
        let file = if path.is_dir() {
            path.join(crate::source::fixture::TRUTH_CSV)
        } else {
            path.to_owned()
        };
        let t = crate::report::table::Truth::read_at(&file, &self.freqs).ok_or_else(|| {
            Error::Invalid(format!(
                "{}: not a truth.csv on the spectra's {} bins (a simulated fixture's, made with the same segment_len)",
                file.display(),
                self.freqs.len()
            ))
        })?;
        for c in &mut self.channels {
            c.truth = t.column(&c.id).map(<[f64]>::to_vec);
        }
        Ok(self)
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
/// Peterson's models: thin and grey, as ObsPy draws them, behind the data.
pub const MODEL_COLOR: RGBColor = RGBColor(150, 150, 150);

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
        write_png(out, (opts.width, opts.height), |root| {
            draw(root, data, opts).map_err(|e| failed(e.to_string()))
        })
    }
}

/// The plot as SVG text, for the web view: drawn once per change of the
/// spectra, served to every browser.
pub fn plot_svg(data: &PlotData, opts: &PlotOptions) -> Result<String> {
    register_font();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (opts.width, opts.height)).into_drawing_area();
        draw(root, data, opts).map_err(|e| Error::Invalid(format!("cannot draw the plot: {e}")))?;
    }
    Ok(svg)
}

/// Draws into an RGB buffer and writes it to `out` as PNG with the `png`
/// crate (plotters' own encoder would bring in the whole `image` crate, a
/// fifth of a fresh build).
pub(crate) fn write_png(
    out: &Path,
    size: (u32, u32),
    draw: impl FnOnce(DrawingArea<BitMapBackend<'_>, Shift>) -> Result<()>,
) -> Result<()> {
    use crate::error::IoContext;
    let mut rgb = vec![0u8; size.0 as usize * size.1 as usize * 3];
    draw(BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area())?;
    let file = std::fs::File::create(out).at(out)?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), size.0, size.1);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let encode = |e: png::EncodingError| Error::Invalid(format!("{}: {e}", out.display()));
    let mut writer = encoder.write_header().map_err(encode)?;
    writer.write_image_data(&rgb).map_err(encode)?;
    writer.finish().map_err(encode)
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    data: &PlotData,
    opts: &PlotOptions,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let (top, rest) = root.split_vertically(40);
    // The title fits the width: smaller type on a small picture.
    let chars = data.title.chars().count().max(1) as f64;
    let size = (top.dim_in_pixel().0 as f64 / (chars * 0.56)).clamp(10.0, 18.0);
    top.titled(&data.title, ("sans-serif", size).into_font())?;
    let legend = shared_legend(data, opts);
    let (legend_area, body) = rest.split_vertically(legend_height(&legend, rest.dim_in_pixel().0));
    draw_legend(&legend_area, &legend)?;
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
    // x: frequency, or period (1/f): every point is mapped by `x`.
    let x = |f: f64| match opts.x {
        XAxis::Frequency => f,
        XAxis::Period => 1.0 / f,
    };
    let (f_lo, f_hi) = (
        freqs.get(1).copied().unwrap_or(0.01),
        freqs.last().copied().unwrap_or(1.0),
    );
    let (x_lo, x_hi, x_desc) = match opts.x {
        XAxis::Frequency => (f_lo, f_hi, "frequency, Hz"),
        XAxis::Period => (1.0 / f_hi, 1.0 / f_lo, "period, s"),
    };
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
                .filter_map(|&f| noise_models::in_unit_db(m(1.0 / f)?, f, u).map(|y| (x(f), y)))
                .collect();
            (pts.len() > 1).then_some(pts)
        };
        Some([line(noise_models::nlnm_db)?, line(noise_models::nhnm_db)?])
    });
    let to_x = |pieces: Vec<Line>| -> Vec<Line> {
        pieces
            .into_iter()
            .map(|p| p.into_iter().map(|(f, y)| (x(f), y)).collect())
            .collect()
    };

    for (g, (name, members)) in groups.iter().enumerate() {
        // (member, kind, pieces): kinds psd, three, rotated, multi, bound, truth.
        let series: Vec<(usize, &str, Vec<Line>)> = members
            .iter()
            .enumerate()
            .flat_map(|(i, c)| {
                let psd = prepare(&c.psd);
                let mut s = vec![(i, "psd", to_x(runs(freqs, |k| to_db(psd[k]))))];
                if let Some(t) = c.three_channel.as_ref().map(|v| prepare(v)) {
                    s.push((i, "three", to_x(runs(freqs, |k| to_db(t[k])))));
                }
                if let Some(r) = c.three_channel_rotated.as_ref().map(|v| prepare(v)) {
                    s.push((i, "rotated", to_x(runs(freqs, |k| to_db(r[k])))));
                }
                if let Some(m) = c.multi_axis.as_ref().map(|v| prepare(v)) {
                    s.push((i, "multi", to_x(runs(freqs, |k| to_db(m[k])))));
                }
                if let Some(b) = c.two_sensor.as_ref().map(|v| prepare(v)) {
                    s.push((i, "bound", to_x(runs(freqs, |k| to_db(b[k])))));
                }
                if let Some(t) = c.truth.as_ref().map(|v| prepare(v)) {
                    s.push((i, "truth", to_x(runs(freqs, |k| to_db(t[k])))));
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
            .margin_right(16)
            .x_label_area_size(30)
            .y_label_area_size(48)
            .build_cartesian_2d((x_lo..x_hi).log_scale(), (y_lo - 5.0)..(y_hi + 5.0))?;
        chart
            .configure_mesh()
            .x_desc(x_desc)
            .x_label_formatter(&|v| format!("{v}"))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .label_style(("sans-serif", 12))
            .draw()?;
        if let Some([nlnm, nhnm]) = &models {
            for pts in [nlnm, nhnm] {
                draw_line(&mut chart, pts.clone(), MODEL_COLOR, 1, Dash::Solid)?;
            }
        }
        for (i, kind, pieces) in &series {
            let color = channel_color(*i);
            let (color, width, dash) = match style_of(kind) {
                (None, w, d) => (color, w, d),
                (Some(c), w, d) => (c, w, d),
            };
            if *kind == "multi" {
                // The 90 % interval, shaded where both bounds are > 0.
                if let Some((lo, hi)) = &members[*i].multi_axis_ci {
                    let (lo, hi) = (prepare_bound(lo), prepare_bound(hi));
                    for band in interval_runs(freqs, &lo, &hi, (y_lo, y_hi)) {
                        let band: Vec<(f64, f64)> =
                            band.into_iter().map(|(f, y)| (x(f), y)).collect();
                        chart.draw_series(std::iter::once(Polygon::new(
                            band,
                            color.mix(0.18).filled(),
                        )))?;
                    }
                }
            }
            for piece in pieces {
                draw_line(&mut chart, piece.clone(), color, width, dash)?;
            }
        }

        // SNR by the multi-axis method where it applies, else three-channel.
        let estimator = if members.iter().any(|c| c.multi_axis.is_some()) {
            "multi-axis"
        } else {
            "three-channel"
        };
        let mut snr_chart = ChartBuilder::on(&snr_panels[g])
            .caption(format!("{name}  SNR dB ({estimator})"), ("sans-serif", 14))
            .margin(8)
            .margin_right(16)
            .x_label_area_size(30)
            .y_label_area_size(48)
            .build_cartesian_2d((x_lo..x_hi).log_scale(), -10.0..90.0)?;
        snr_chart
            .configure_mesh()
            .x_desc(x_desc)
            .x_label_formatter(&|v| format!("{v}"))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .y_labels(6)
            .label_style(("sans-serif", 12))
            .draw()?;
        for (i, c) in members.iter().enumerate() {
            let Some(noise) = c.multi_axis.as_ref().or(c.three_channel.as_ref()) else {
                continue;
            };
            let (psd, noise) = (prepare(&c.psd), prepare(noise));
            for piece in to_x(runs(freqs, |k| {
                to_db((psd[k] - noise[k]) / noise[k]).map(|v| v.clamp(-10.0, 90.0))
            })) {
                snr_chart.draw_series(LineSeries::new(piece, channel_color(i).stroke_width(2)))?;
            }
        }
    }
    root.present()
}
