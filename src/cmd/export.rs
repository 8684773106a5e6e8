//! `huddle export FIXTURE --mseed DIR`: a recording's decoded samples as an
//! SDS miniSEED archive, at the boards' own times.

use std::path::Path;

use huddle::error::{Error, IoContext, Result};

pub fn run(fixture: &Path, config: Option<&Path>, mseed: &Path) -> Result<()> {
    let cfg = huddle::source::fixture::load_config(fixture, config)?;
    if mseed.exists() && std::fs::read_dir(mseed).at(mseed)?.next().is_some() {
        return Err(Error::Usage(format!(
            "{}: not empty; export writes a new archive: give an empty or new directory",
            mseed.display()
        )));
    }
    let done = huddle::driver::export::export_fixture(fixture, &cfg, mseed)?;
    for (id, n) in &done.records {
        println!("{id}: {n} records");
    }
    if done.untimed > 0 {
        println!(
            "{} samples without a valid board time were left out (miniSEED needs times)",
            done.untimed
        );
    }
    println!("archive in {} (SDS layout)", mseed.display());
    let inventory = mseed.join(huddle::driver::export::INVENTORY_FILE);
    if inventory.is_file() {
        println!(
            "responses in {} (flat, counts_per_unit): `huddle replay {} --inventory {}` gives the boards' units",
            inventory.display(),
            mseed.display(),
            inventory.display()
        );
    }
    Ok(())
}
