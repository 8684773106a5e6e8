use std::path::Path;

use huddle::error::{Error, Result};
use huddle::view::plot::{GroupBy, PlotData, PlotOptions, XAxis, plot};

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
    value.filter(|v| v.is_finite() && *v > 0.0 && *v <= 10.0).ok_or_else(|| {
        Error::Usage(format!(
            "--smooth {s:?}: give a fraction of an octave such as 1/3 or 1/6 (at most 10 octaves)"
        ))
    })
}

/// `huddle plot`'s options.
pub struct Args<'a> {
    pub by_axis: bool,
    pub smooth: Option<&'a str>,
    pub svg: bool,
    pub width: u32,
    pub height: u32,
    pub period: bool,
    pub truth: Option<&'a Path>,
}

/// Whether `out` asks for SVG (`--svg`, or a `.svg` name); a name that
/// asks for another format (`.jpg`) is refused rather than given PNG bytes.
fn wants_svg(out: &Path, svg: bool) -> Result<bool> {
    let ext = out
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    match ext.as_deref() {
        Some("svg") => Ok(true),
        Some("png") | None => Ok(svg),
        Some(other) => Err(huddle::error::Error::Usage(format!(
            "-o {}: huddle writes PNG or SVG, not .{other}; name it .png or .svg",
            out.display()
        ))),
    }
}

pub fn run(input: &Path, out: &Path, args: Args) -> Result<()> {
    let Args {
        by_axis,
        smooth,
        svg,
        width,
        height,
        period,
        truth,
    } = args;
    check_size(width, height)?;
    let svg = wants_svg(out, svg)?;
    // 1/3 octave unless asked otherwise; "0" for the raw bins.
    let smooth = match smooth.unwrap_or("1/3") {
        "0" => None,
        s => Some(parse_fraction(s)?),
    };
    let csv = input.join(huddle::sink::outputs::SPECTRA_FILE);
    let jsonl = input.join(huddle::sink::outputs::ESTIMATES_FILE);
    super::refuse_overwriting(out, &[input, &csv, &jsonl])?;
    let mut data = PlotData::load(input)?;
    if let Some(t) = truth {
        data = data.with_truth(t)?;
    }
    let opts = PlotOptions {
        by: if by_axis {
            GroupBy::Axis
        } else {
            GroupBy::Sensor
        },
        x: if period {
            XAxis::Period
        } else {
            XAxis::Frequency
        },
        smooth,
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
    check_size(width, height)?;
    let svg = wants_svg(out, svg)?;
    let history = input.join(huddle::report::history::HISTORY_FILE);
    super::refuse_overwriting(out, &[input, &history])?;
    let lines = huddle::report::history::load(input)?;
    let title = lines[0]
        .config
        .clone()
        .unwrap_or_else(|| input.display().to_string());
    huddle::view::plot::history::plot_history(&lines, &title, out, (width, height), svg)?;
    println!("wrote {} ({} intervals)", out.display(), lines.len());
    Ok(())
}

/// Plots smaller than this have no room for their axes (plotters loops
/// forever laying them out); larger ones take gigabytes.
const MIN_SIZE: u32 = 200;
const MAX_SIZE: u32 = 10_000;

fn check_size(width: u32, height: u32) -> Result<()> {
    for (name, v) in [("--width", width), ("--height", height)] {
        if !(MIN_SIZE..=MAX_SIZE).contains(&v) {
            return Err(Error::Usage(format!(
                "{name} {v}: allowed {MIN_SIZE} to {MAX_SIZE} pixels"
            )));
        }
    }
    Ok(())
}
