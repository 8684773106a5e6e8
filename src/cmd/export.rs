//! `huddle export FIXTURE --mseed DIR`: a recording's decoded samples as an
//! SDS miniSEED archive, at the boards' own times.

use std::path::Path;

use huddle::error::{Error, IoContext, Result};
use huddle::sink::sds::SdsArchive;
use huddle::wire::Record;

pub fn run(fixture: &Path, config: Option<&Path>, mseed: &Path) -> Result<()> {
    let cfg = huddle::fixture::load_config(fixture, config)?;
    if mseed.exists() && std::fs::read_dir(mseed).at(mseed)?.next().is_some() {
        return Err(Error::Usage(format!(
            "{}: not empty; export writes a new archive: give an empty or new directory",
            mseed.display()
        )));
    }
    let mut sources = huddle::replay::open_sources(fixture, &cfg)?;
    let mut untimed = 0u64;
    for (s, src) in cfg.sensor.iter().zip(&mut sources) {
        let ids = huddle::sink::sds::sensor_ids(s);
        let mut archive: Option<SdsArchive> = None;
        while let Some(block) = src.next_block()? {
            let Some(t) = block.time_ns() else {
                untimed += block.len() as u64;
                continue;
            };
            if archive.is_none() {
                let integer = match &block.record {
                    Record::Frame(f) => f.header.format.is_integer(),
                    _ => block.samples().iter().all(|v| v.fract() == 0.0),
                };
                let rate = block.sample_rate_hz().unwrap_or(cfg.sample_rate_hz);
                archive = Some(SdsArchive::new(
                    mseed,
                    ids.iter().map(|id| (id.clone(), integer)).collect(),
                    rate,
                )?);
            }
            let a = archive.as_mut().expect("made above");
            a.push(t, block.samples(), block.continuity.restart)?;
        }
        if let Some(mut a) = archive {
            a.flush()?;
            for (id, n) in ids.iter().zip(a.records()) {
                println!("{id}: {n} records");
            }
        }
    }
    if untimed > 0 {
        println!(
            "{untimed} samples without a valid board time were left out (miniSEED needs times)"
        );
    }
    println!("archive in {} (SDS layout)", mseed.display());
    Ok(())
}
