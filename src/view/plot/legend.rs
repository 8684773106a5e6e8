//! The plots' line styles and their legend: one strip under the title
//! that names the colours (channels or sensors) and the methods (line
//! styles) once for every panel, so that no legend covers data.

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::{Curves, GroupBy, MODEL_COLOR, PlotData, PlotOptions, channel_color, noise_models};

/// How a curve is drawn: publications tell methods apart by dash, not only
/// by width or colour (which print and colour-blind readers may lose).
#[derive(Clone, Copy, PartialEq)]
pub(crate) enum Dash {
    Solid,
    Dashed,
    Long,
    Dotted,
}

/// One legend entry: label, colour, width, dash.
pub(crate) type LegendEntry = (String, RGBColor, u32, Dash);

/// Draws `line` in `dash` style on `chart`.
pub(super) fn draw_line<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<LogCoord<f64>, RangedCoordf64>>,
    line: Vec<(f64, f64)>,
    color: RGBColor,
    width: u32,
    dash: Dash,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let style = color.stroke_width(width);
    match dash {
        Dash::Solid => chart.draw_series(LineSeries::new(line, style)).map(|_| ()),
        Dash::Dashed => chart
            .draw_series(DashedLineSeries::new(line, 8, 5, style))
            .map(|_| ()),
        Dash::Long => chart
            .draw_series(DashedLineSeries::new(line, 12, 4, style))
            .map(|_| ()),
        Dash::Dotted => chart
            .draw_series(DashedLineSeries::new(line, 2, 3, style))
            .map(|_| ()),
    }
}

/// The legend in a strip of its own under the title, entries side by side
/// and wrapped into rows: it never covers data, and it says once what
/// every panel shares (colours: channels; line styles: methods).
pub(crate) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[LegendEntry],
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let font = ("sans-serif", 12).into_font();
    let width = area.dim_in_pixel().0 as i32;
    let (mut x0, mut y) = (8, 10);
    for (label, color, w, dash) in entries {
        let item = 40 + 7 * label.chars().count() as i32 + 18;
        if x0 + item > width && x0 > 8 {
            (x0, y) = (8, y + 17);
        }
        draw_legend_entry(area, (x0, y), label, *color, *w, *dash, &font)?;
        x0 += item;
    }
    Ok(())
}

/// How many pixels the legend strip needs for `entries` at `width`.
pub(super) fn legend_height(entries: &[LegendEntry], width: u32) -> u32 {
    let (mut x0, mut rows) = (8i32, 1u32);
    for (label, ..) in entries {
        let item = 40 + 7 * label.chars().count() as i32 + 18;
        if x0 + item > width as i32 && x0 > 8 {
            (x0, rows) = (8, rows + 1);
        }
        x0 += item;
    }
    12 + rows * 17
}

/// One legend entry: a short stretch of the line, and its label.
fn draw_legend_entry<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (x0, y): (i32, i32),
    label: &str,
    color: RGBColor,
    width: u32,
    dash: Dash,
    font: &FontDesc<'_>,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    {
        let style = color.stroke_width(width);
        let (from, to) = (x0, x0 + 28);
        let pts = [(from, y), (to, y)];
        match dash {
            Dash::Solid => area.draw(&PathElement::new(pts.to_vec(), style))?,
            _ => {
                let (on, off) = match dash {
                    Dash::Dashed => (8, 5),
                    Dash::Long => (12, 4),
                    _ => (2, 3),
                };
                let mut x = from;
                while x < to {
                    area.draw(&PathElement::new(
                        vec![(x, y), ((x + on).min(to), y)],
                        style,
                    ))?;
                    x += on + off;
                }
            }
        }
        area.draw(&Text::new(
            label.to_string(),
            (x0 + 34, y - 6),
            font.clone(),
        ))?;
    }
    Ok(())
}

/// How each kind of curve is drawn: a colour of its own (else the
/// channel's), a width and a dash.
pub(super) fn style_of(kind: &str) -> (Option<RGBColor>, u32, Dash) {
    match kind {
        "psd" => (None, 1, Dash::Dotted),
        "three" => (None, 1, Dash::Dashed),
        "rotated" => (None, 2, Dash::Long),
        "bound" => (None, 1, Dash::Long),
        "truth" => (Some(BLACK), 1, Dash::Solid),
        _ => (None, 2, Dash::Solid),
    }
}

/// The one legend of the figure: the colours (channels per sensor panel,
/// sensors per axis panel), then each method present, in black, by its
/// line style; Peterson's models and the shading when drawn.
pub(super) fn shared_legend(data: &PlotData, opts: &PlotOptions) -> Vec<LegendEntry> {
    let mut names: Vec<String> = Vec::new();
    for c in &data.channels {
        let n = match opts.by {
            GroupBy::Sensor => c.channel.clone(),
            GroupBy::Axis => c.sensor.clone(),
        };
        if !names.contains(&n) {
            names.push(n);
        }
    }
    let mut out: Vec<LegendEntry> = (names.into_iter().enumerate())
        .map(|(i, n)| (n, channel_color(i), 3, Dash::Solid))
        .collect();
    let any = |f: &dyn Fn(&Curves) -> bool| data.channels.iter().any(f);
    let methods: [(&str, &str, bool); 6] = [
        ("psd", "PSD", true),
        ("three", "3-channel", any(&|c| c.three_channel.is_some())),
        (
            "rotated",
            "3-ch. rotated",
            any(&|c| c.three_channel_rotated.is_some()),
        ),
        ("multi", "multi-axis", any(&|c| c.multi_axis.is_some())),
        (
            "bound",
            "<= 2-sensor bound",
            any(&|c| c.two_sensor.is_some()),
        ),
        ("truth", "truth", any(&|c| c.truth.is_some())),
    ];
    for (kind, label, present) in methods {
        if present {
            let (color, w, dash) = style_of(kind);
            out.push((label.into(), color.unwrap_or(BLACK), w, dash));
        }
    }
    let models = data.unit.as_deref().is_some_and(noise_models::apply_to);
    if models {
        out.push(("NLNM, NHNM".into(), MODEL_COLOR, 1, Dash::Solid));
    }
    if any(&|c| c.multi_axis_ci.is_some()) {
        out.push((
            "multi-axis 90 %".into(),
            RGBColor(200, 200, 200),
            8,
            Dash::Solid,
        ));
    }
    out
}
