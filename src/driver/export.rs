//! `huddle export`: a recording's decoded samples into an SDS archive, at
//! the boards' own times. The recording's sources are opened as replay
//! opens them, and written by the archive sink.

use std::path::Path;

use crate::config::Config;
use crate::error::Result;
use crate::format::wire::Record;
use crate::sink::sds::{Exported, SdsArchive, sensor_ids};

/// Writes every sensor of `config` (read from the fixture at `dir`) into
/// an SDS archive under `root`, at the boards' own times.
pub fn export_fixture(dir: &Path, config: &Config, root: &Path) -> Result<Exported> {
    let mut sources = super::replay::open_sources(dir, config)?;
    let mut out = Exported {
        records: Vec::new(),
        untimed: 0,
    };
    for (s, src) in config.sensor.iter().zip(&mut sources) {
        let ids = sensor_ids(s);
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
