use std::path::Path;

use huddle::error::{Error, Result};
use huddle::plot::{GroupBy, PlotData, PlotOptions, plot};

/// "1/3" or "0.333": octaves.
fn parse_fraction(s: &str) -> Result<f64> {
    let value = match s.split_once('/') {
        Some((a, b)) => a
            .trim()
            .parse::<f64>()
            .ok()
            .zip(b.trim().parse::<f64>().ok())
            .map(|(a, b)| a / b),
        None => s.parse().ok(),
    };
    value.filter(|v| v.is_finite() && *v > 0.0).ok_or_else(|| {
        Error::Invalid(format!(
            "--smooth {s:?}: give a fraction of an octave such as 1/3 or 1/6"
        ))
    })
}

#[allow(clippy::too_many_arguments)]
pub fn run(
    input: &Path,
    out: &Path,
    by_axis: bool,
    smooth: Option<&str>,
    svg: bool,
    width: u32,
    height: u32,
) -> Result<()> {
    let data = PlotData::load(input)?;
    let svg = svg || out.extension().is_some_and(|e| e == "svg");
    let opts = PlotOptions {
        by: if by_axis {
            GroupBy::Axis
        } else {
            GroupBy::Sensor
        },
        smooth: smooth.map(parse_fraction).transpose()?,
        width,
        height,
        svg,
    };
    plot(&data, out, &opts)?;
    println!("wrote {}", out.display());
    Ok(())
}

/// `huddle plot --history`.
pub fn run_history(input: &Path, out: &Path, svg: bool, width: u32, height: u32) -> Result<()> {
    let lines = huddle::history::load(input)?;
    let svg = svg || out.extension().is_some_and(|e| e == "svg");
    let title = lines[0]
        .config
        .clone()
        .unwrap_or_else(|| input.display().to_string());
    huddle::plot::history::plot_history(&lines, &title, out, (width, height), svg)?;
    println!("wrote {} ({} intervals)", out.display(), lines.len());
    Ok(())
}
