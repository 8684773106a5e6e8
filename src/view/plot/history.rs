//! `huddle plot --history`: the noise over time from noise-history.jsonl.
//! Per channel, the probability density of its floor over the intervals
//! (as ObsPy's PPSD draws it: the share of intervals in each 1 dB cell of
//! each frequency), the 5, 50 and 95 % lines, and NLNM/NHNM for m/s^2 or
//! m/s; below, each band's floor against time, one line per channel.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{MODEL_COLOR, channel_color, noise_models, register_font};
use crate::error::{Error, Result};
use crate::report::history::HistoryLine;

/// dB per density cell.
const CELL_DB: f64 = 1.0;

/// One channel's floors: per interval, per grid point.
struct ChannelHistory<'a> {
    id: &'a str,
    unit: &'a str,
    /// floors[interval][grid point]
    floors: Vec<&'a [Option<f64>]>,
}

/// The value below which `p` of the sorted `values` lie.
fn percentile(sorted: &[f64], p: f64) -> f64 {
    let at = (p * (sorted.len() - 1) as f64).round() as usize;
    sorted[at]
}

/// White through blue, green and yellow to red, as PQLX and PPSD colour
/// their densities; 0 is white.
fn density_color(p: f64) -> RGBColor {
    const STOPS: [(f64, [f64; 3]); 5] = [
        (0.0, [255.0, 255.0, 255.0]),
        (0.05, [60.0, 90.0, 220.0]),
        (0.3, [40.0, 200.0, 90.0]),
        (0.6, [250.0, 220.0, 40.0]),
        (1.0, [220.0, 30.0, 30.0]),
    ];
    let p = p.clamp(0.0, 1.0);
    let i = STOPS
        .iter()
        .rposition(|s| s.0 <= p)
        .unwrap()
        .min(STOPS.len() - 2);
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let t = (p - a.0) / (b.0 - a.0);
    let c = |j: usize| (a.1[j] + t * (b.1[j] - a.1[j])).round() as u8;
    RGBColor(c(0), c(1), c(2))
}

/// Writes the history plot to `out` (PNG, or SVG with `svg`).
pub fn plot_history(
    lines: &[HistoryLine],
    title: &str,
    out: &Path,
    size: (u32, u32),
    svg: bool,
) -> Result<()> {
    register_font();
    let failed =
        |e: String| Error::Invalid(format!("{}: cannot draw the plot: {e}", out.display()));
    if svg {
        let root = SVGBackend::new(out, size).into_drawing_area();
        draw(root, lines, title).map_err(|e| failed(e.to_string()))
    } else {
        super::write_png(out, size, |root| {
            draw(root, lines, title).map_err(|e| failed(e.to_string()))
        })
    }
}

/// The history plot as SVG text, for the web view.
pub fn history_svg(lines: &[HistoryLine], title: &str, size: (u32, u32)) -> Result<String> {
    register_font();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        draw(root, lines, title)
            .map_err(|e| Error::Invalid(format!("cannot draw the history: {e}")))?;
    }
    Ok(svg)
}

/// The density's colour bar, at the top right: the share of intervals
/// whose floor falls in a cell, 0 to 100 %.
fn draw_colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (w, _) = area.dim_in_pixel();
    let (x0, y0, len, thick) = (w as i32 - 230, 4, 150, 9);
    for i in 0..len {
        let c = density_color(i as f64 / (len - 1) as f64);
        area.draw(&Rectangle::new(
            [(x0 + i, y0), (x0 + i + 1, y0 + thick)],
            c.filled(),
        ))?;
    }
    area.draw(&Rectangle::new(
        [(x0, y0), (x0 + len, y0 + thick)],
        BLACK.stroke_width(1),
    ))?;
    let font = ("sans-serif", 10).into_font();
    area.draw(&Text::new("0", (x0 - 2, y0 + thick + 2), font.clone()))?;
    area.draw(&Text::new(
        "100 %",
        (x0 + len - 14, y0 + thick + 2),
        font.clone(),
    ))?;
    area.draw(&Text::new("of intervals", (x0 + len + 6, y0), font))?;
    Ok(())
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    lines: &[HistoryLine],
    title: &str,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let first = &lines[0];
    let freqs = &first.freqs_hz;
    let channels: Vec<ChannelHistory> = first
        .channels
        .iter()
        .enumerate()
        .map(|(c, ch)| ChannelHistory {
            id: &ch.id,
            unit: &ch.unit,
            floors: lines
                .iter()
                .filter(|l| l.freqs_hz.len() == freqs.len())
                .filter_map(|l| l.channels.get(c).map(|x| x.noise_db.as_slice()))
                .collect(),
        })
        .collect();
    let (top, body) = root.split_vertically(44);
    let heading = format!("{title}: noise over {} intervals", lines.len());
    let size = (top.dim_in_pixel().0 as f64 * 0.75
        / (heading.chars().count().max(1) as f64 * 0.56))
        .clamp(10.0, 22.0);
    top.titled(&heading, ("sans-serif", size).into_font())?;
    // One key for the density panels' lines, one for the bands' colours:
    // strips of their own, so that no legend covers data.
    let (line_key, body) = body.split_vertically(26);
    let models_drawn = channels.iter().any(|c| noise_models::apply_to(c.unit));
    let mut keys: Vec<super::LegendEntry> = vec![
        ("median".into(), BLACK, 2, super::Dash::Solid),
        ("5 %".into(), BLACK, 1, super::Dash::Dotted),
        ("95 %".into(), BLACK, 1, super::Dash::Dashed),
    ];
    if models_drawn {
        keys.push(("NLNM, NHNM".into(), MODEL_COLOR, 1, super::Dash::Solid));
    }
    super::draw_legend(&line_key, &keys)?;
    draw_colour_bar(&line_key)?;
    let height = body.dim_in_pixel().1;
    let (upper, lower) = body.split_vertically((height as f64 * 0.68) as u32);
    let (colour_key, lower) = lower.split_vertically(26);
    let colours: Vec<super::LegendEntry> = (channels.iter().enumerate())
        .map(|(c, ch)| (ch.id.to_string(), channel_color(c), 3, super::Dash::Solid))
        .collect();
    super::draw_legend(&colour_key, &colours)?;
    let columns = 3.min(channels.len()).max(1);
    let rows = channels.len().div_ceil(columns).max(1);
    let panels = upper.split_evenly((rows, columns));
    let (f_lo, f_hi) = (
        freqs.first().copied().unwrap_or(0.1) / 2f64.powf(1.0 / 16.0),
        freqs.last().copied().unwrap_or(1.0) * 2f64.powf(1.0 / 16.0),
    );
    let all = channels
        .iter()
        .flat_map(|c| c.floors.iter().flat_map(|f| f.iter().flatten().copied()));
    let (mut y_lo, mut y_hi) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
        (a.min(y), b.max(y))
    });
    if !y_lo.is_finite() {
        (y_lo, y_hi) = (-200.0, -100.0);
    }
    let (y_lo, y_hi) = (
        (y_lo / 5.0).floor() * 5.0 - 5.0,
        (y_hi / 5.0).ceil() * 5.0 + 5.0,
    );
    for (ch, panel) in channels.iter().zip(panels.iter()) {
        let mut chart = ChartBuilder::on(panel)
            .caption(
                format!("{}  (dB re 1 ({})^2/Hz)", ch.id, ch.unit),
                ("sans-serif", 14),
            )
            .margin(6)
            .x_label_area_size(28)
            .y_label_area_size(44)
            .build_cartesian_2d((f_lo..f_hi).log_scale(), y_lo..y_hi)?;
        chart
            .configure_mesh()
            .x_desc("Hz")
            .x_label_formatter(&|v| format!("{v}"))
            .y_labels(6)
            .y_label_formatter(&|v| format!("{v:.0}"))
            .label_style(("sans-serif", 12))
            .draw()?;
        let half = 2f64.powf(1.0 / 16.0);
        let mut p05 = Vec::new();
        let mut p50 = Vec::new();
        let mut p95 = Vec::new();
        for (i, &f) in freqs.iter().enumerate() {
            let mut values: Vec<f64> = ch
                .floors
                .iter()
                .filter_map(|v| v.get(i).copied().flatten())
                .collect();
            if values.is_empty() {
                continue;
            }
            values.sort_by(f64::total_cmp);
            let cells = ((y_hi - y_lo) / CELL_DB).ceil() as usize;
            let mut counts = vec![0usize; cells];
            for v in &values {
                let cell = ((v - y_lo) / CELL_DB) as usize;
                counts[cell.min(cells - 1)] += 1;
            }
            let n = ch.floors.len() as f64;
            chart.draw_series(counts.iter().enumerate().filter(|(_, c)| **c > 0).map(
                |(cell, &c)| {
                    let y0 = y_lo + cell as f64 * CELL_DB;
                    Rectangle::new(
                        [(f / half, y0), (f * half, y0 + CELL_DB)],
                        density_color(c as f64 / n).filled(),
                    )
                },
            ))?;
            p05.push((f, percentile(&values, 0.05)));
            p50.push((f, percentile(&values, 0.5)));
            p95.push((f, percentile(&values, 0.95)));
        }
        let models = [
            ("NLNM", noise_models::nlnm_db as fn(f64) -> Option<f64>),
            ("NHNM", noise_models::nhnm_db),
        ];
        for (_, model) in models {
            // Clipped, not clamped: where a model leaves the axes it is cut,
            // never drawn along the edge (a reader would take the edge for
            // its value).
            let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
            for &f in freqs {
                let y = model(1.0 / f).and_then(|m| noise_models::in_unit_db(m, f, ch.unit));
                match y.filter(|y| (y_lo..=y_hi).contains(y)) {
                    Some(y) => runs.last_mut().expect("one run").push((f, y)),
                    None => runs.push(Vec::new()),
                }
            }
            for run in runs.into_iter().filter(|r| r.len() > 1) {
                chart.draw_series(LineSeries::new(run, MODEL_COLOR.stroke_width(1)))?;
            }
        }
        chart.draw_series(LineSeries::new(p50, BLACK.stroke_width(2)))?;
        // 5 % dotted, 95 % dashed (the key's patterns): told apart in
        // print too.
        for (pts, on, off) in [(p05, 2, 3), (p95, 8, 5)] {
            chart.draw_series(DashedLineSeries::new(pts, on, off, BLACK.stroke_width(1)))?;
        }
    }

    // Each band's floor against time (hours since the first interval).
    let bands: Vec<[f64; 2]> = first.channels[0].bands.iter().map(|b| b.band_hz).collect();
    let band_panels = lower.split_evenly((1, bands.len().max(1)));
    let hours = |l: &HistoryLine| 0.5 * (l.start_s + l.end_s) / 3600.0;
    let t_hi = lines.iter().map(hours).fold(0.0, f64::max).max(1.0 / 60.0);
    for (b, (band, panel)) in bands.iter().zip(band_panels.iter()).enumerate() {
        let series: Vec<Vec<(f64, f64)>> = (0..first.channels.len())
            .map(|c| {
                lines
                    .iter()
                    .filter_map(|l| {
                        let v = l.channels.get(c)?.bands.get(b)?.noise_db()?;
                        Some((hours(l), v))
                    })
                    .collect()
            })
            .collect();
        let ys = series.iter().flatten().map(|p| p.1);
        let (mut lo, mut hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
            (a.min(y), b.max(y))
        });
        if !lo.is_finite() {
            (lo, hi) = (-200.0, -100.0);
        }
        let mut chart = ChartBuilder::on(panel)
            .caption(
                format!("{}-{} Hz floor, dB", band[0], band[1]),
                ("sans-serif", 14),
            )
            .margin(6)
            .x_label_area_size(28)
            .y_label_area_size(44)
            .build_cartesian_2d(0.0..t_hi * 1.02, (lo - 2.0)..(hi + 2.0))?;
        chart
            .configure_mesh()
            .x_desc(format!(
                "hours since {}",
                first
                    .start
                    .as_deref()
                    .map_or("the start", |s| &s[..16.min(s.len())])
            ))
            .y_labels(6)
            .y_label_formatter(&|v| format!("{v:.0}"))
            .label_style(("sans-serif", 12))
            .draw()?;
        for (c, pts) in series.into_iter().enumerate() {
            let color = channel_color(c);
            chart.draw_series(pts.iter().map(|&p| Circle::new(p, 2, color.filled())))?;
            chart.draw_series(LineSeries::new(pts, color.stroke_width(1)))?;
        }
    }
    root.present()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn density_colours_run_from_white_to_red() {
        assert_eq!(density_color(0.0), RGBColor(255, 255, 255));
        assert_eq!(density_color(1.0), RGBColor(220, 30, 30));
        assert_eq!(percentile(&[1.0, 2.0, 3.0, 4.0, 5.0], 0.5), 3.0);
    }
}
