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
        let unit = match &c.response {
            Some(_) => "the inventory's units (below)".to_string(),
            None => sensor.unit.clone(),
        };
        println!(
            "  {:<10} {} [{}] in {unit} ({source})",
            sensor.name,
            sensor.format,
            sensor.channels.join(", "),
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
        "  rolling window {} segments, an update every {} s",
        s.average_segments, s.update_every_s,
    );
    println!(
        "  outputs: `huddle run` writes to output.dir = {}; `huddle replay {}` to {} (or --out DIR)",
        c.output.dir.display(),
        path.display(),
        super::replay::default_out(&[path.to_owned()]).display()
    );
    if let Some(addr) = c.daemon.http {
        println!(
            "  web view: `huddle run` serves http://{addr}/ and /metrics{} (docs/web.md; under systemd with http.conf)",
            if c.daemon.http_token.is_some() {
                ", a token asked for".to_string()
            } else {
                // The configured port, not the default (issue #41).
                format!(
                    ", loopback only (ssh -L {p}:localhost:{p})",
                    p = addr.port()
                )
            }
        );
    }
    if let Some(r) = &c.response {
        responses(&c, r);
    }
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
    if huddle::pipeline::plan::window_on_disk(&c) {
        println!(
            "  the rolling window keeps its segments' samples on disk, up to {:.0} MB in the output directory (spectra.window_store; a leaving segment is transformed again, with the same outputs), the whole record's sums {:.1} MB (spectra.csv's bins)",
            huddle::pipeline::plan::window_disk_bytes(&c) / 1e6,
            total / 1e6
        );
    } else {
        println!(
            "  the rolling window holds {:.1} MB of transforms (the records' bins), the whole record's sums {:.1} MB (spectra.csv's bins)",
            window / 1e6,
            total / 1e6
        );
    }
    for w in huddle::pipeline::plan::memory_warnings(&c)
        .into_iter()
        .chain(c.warnings())
    {
        println!("  warning: {w}");
    }
    Ok(())
}

/// What `[response]` covers: the inventory, each channel's epochs in it
/// and the unit its spectra will be in; a channel it lacks is a warning
/// here, and an error when the data are read.
fn responses(c: &Config, r: &huddle::config::ResponseConfig) {
    use huddle::format::response::unit_of;
    let epochs = match huddle::format::inventory::read(&r.inventory) {
        Ok(e) => e,
        Err(e) => {
            println!("  warning: [response] inventory: {e}");
            return;
        }
    };
    println!(
        "  responses from {} ({} channel epochs), spectra as {:?}:",
        r.inventory.display(),
        epochs.len(),
        r.quantity
    );
    for id in c.channel_ids() {
        let of_id: Vec<_> = epochs
            .iter()
            .filter(|e| format!("{}.{}.{}.{}", e.network, e.station, e.location, e.channel) == id)
            .collect();
        if of_id.is_empty() {
            println!("  warning: {id} is not in the inventory: replay and run will refuse it");
            continue;
        }
        let spans: Vec<String> = of_id
            .iter()
            .map(|e| {
                let unit = e
                    .response
                    .as_ref()
                    .map_or("no response", |resp| unit_of(resp, r.quantity));
                let at = |t: i64| huddle::time::utc(t).chars().take(19).collect::<String>();
                format!(
                    "{} to {} ({unit})",
                    e.start_ns.map_or("-".into(), at),
                    e.end_ns.map_or("open".into(), at),
                )
            })
            .collect();
        println!("    {id}: {}", spans.join(", "));
    }
}
