use std::path::Path;

use huddle::config::Config;
use huddle::error::Result;

pub fn run(path: &Path) -> Result<()> {
    let c = Config::from_file(path)?;
    let s = &c.spectra;
    println!("{}: ok", path.display());
    println!(
        "  {} sensors at {} Hz, aligned by {:?}",
        c.sensor.len(),
        c.sample_rate_hz,
        c.align
    );
    for sensor in &c.sensor {
        let source = match (&sensor.server, sensor.format) {
            (Some(server), _) => format!(
                "{} from {server}, first start {}",
                sensor.label(),
                serde_json::to_value(sensor.start)
                    .ok()
                    .and_then(|v| v.as_str().map(str::to_string))
                    .unwrap_or_else(|| "now".into())
            ),
            (None, huddle::format::wire::WireFormat::Mseed) => {
                format!("{} files", sensor.paths.len())
            }
            _ => format!(
                "{}, {}",
                sensor.port.as_deref().unwrap_or("no port"),
                sensor.baud
            ),
        };
        println!(
            "  {:<10} {} [{}] in {} ({source})",
            sensor.name,
            sensor.format,
            sensor.channels.join(", "),
            sensor.unit,
        );
    }
    println!(
        "  segments of {} samples ({:.4} Hz bins), overlap {}, {:?} window, {:?} detrend",
        s.segment_len,
        c.sample_rate_hz / s.segment_len as f64,
        s.overlap,
        s.window,
        s.detrend
    );
    println!(
        "  rolling window {} segments, an update every {} s, outputs in {}",
        s.average_segments,
        s.update_every_s,
        c.output.dir.display()
    );
    let (window, total) = huddle::pipeline::plan::window_bytes(&c);
    let grid = huddle::pipeline::plan::spectra_grid(&c);
    let df = c.sample_rate_hz / s.segment_len as f64;
    let above = if grid.dense >= grid.kept || grid.step == 1 {
        "every bin".to_string()
    } else {
        format!(
            "every bin below {:.4} Hz, a row per {} bins ({:.4} Hz apart) from there",
            grid.dense as f64 * df,
            grid.step,
            grid.step as f64 * df
        )
    };
    println!(
        "  spectra.csv: {} rows to {:.4} Hz, {above}",
        grid.len(),
        (grid.kept - 1) as f64 * df
    );
    println!(
        "  the rolling window holds {:.1} MB of transforms (the records' bins), the whole record's sums {:.1} MB (spectra.csv's bins)",
        window / 1e6,
        total / 1e6
    );
    for w in huddle::pipeline::plan::memory_warnings(&c)
        .into_iter()
        .chain(c.warnings())
    {
        println!("  warning: {w}");
    }
    Ok(())
}
