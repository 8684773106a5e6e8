//! `huddle export`: a recording's decoded samples into an SDS archive, at
//! the boards' own times. The recording's sources are opened as replay
//! opens them, and written by the archive sink.

use std::path::Path;

use crate::config::Config;
use crate::error::{IoContext, Result};
use crate::format::stationxml::{FlatChannel, flat_inventory, unit_name};
use crate::format::wire::Record;
use crate::sink::sds::{Exported, SdsArchive, sensor_ids};

/// The inventory `export` writes beside the archive.
pub const INVENTORY_FILE: &str = "station.xml";

/// Writes every sensor of `config` (read from the fixture at `dir`) into
/// an SDS archive under `root`, at the boards' own times, and, for the
/// sensors in a physical unit, `root/station.xml` with their flat
/// responses (`counts_per_unit`), so that the archive's replay is in
/// that unit too.
pub fn export_fixture(dir: &Path, config: &Config, root: &Path) -> Result<Exported> {
    let out = export_archive(dir, config, root)?;
    let flat: Vec<FlatChannel> = (config.sensor.iter())
        .filter_map(|s| Some((s, unit_name(&s.unit)?)))
        .flat_map(|(s, unit)| {
            sensor_ids(s, config.sample_rate_hz)
                .into_iter()
                .zip(&s.counts_per_unit)
                .map(move |(id, &k)| FlatChannel {
                    id,
                    sample_rate_hz: config.sample_rate_hz,
                    counts_per_unit: k,
                    unit,
                })
        })
        .collect();
    if !flat.is_empty() {
        let path = root.join(INVENTORY_FILE);
        std::fs::write(&path, flat_inventory(&flat)).at(&path)?;
    }
    Ok(out)
}

fn export_archive(dir: &Path, config: &Config, root: &Path) -> Result<Exported> {
    let mut sources = super::replay::open_sources(dir, config)?;
    let mut out = Exported {
        records: Vec::new(),
        untimed: 0,
    };
    for (s, src) in config.sensor.iter().zip(&mut sources) {
        let ids = sensor_ids(s, config.sample_rate_hz);
        let mut archive: Option<SdsArchive> = None;
        while let Some(block) = src.next_block()? {
            let Some(t) = block.time_ns() else {
                out.untimed += block.len() as u64;
                continue;
            };
            if archive.is_none() {
                let integer = match &block.record {
                    Record::Frame(f) => f.header.format.is_integer(),
                    _ => block.samples().iter().all(|v| v.fract() == 0.0),
                };
                let rate = block.sample_rate_hz().unwrap_or(config.sample_rate_hz);
                archive = Some(SdsArchive::new(
                    root,
                    ids.iter().map(|id| (id.clone(), integer)).collect(),
                    rate,
                )?);
            }
            let a = archive.as_mut().expect("made above");
            a.push(t, block.samples(), block.continuity.restart)?;
        }
        if let Some(mut a) = archive {
            a.flush()?;
            out.records.extend(ids.into_iter().zip(a.records()));
        }
    }
    Ok(out)
}
