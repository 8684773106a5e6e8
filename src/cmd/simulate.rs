use std::path::Path;

use huddle::error::Result;

pub fn run(scenario: &Path, out: &Path, force: bool) -> Result<()> {
    // A fixture is a recording: never written over another one.
    super::refuse_a_full_directory(out, &[], force, "--out")?;
    let summary = huddle::sim::simulate(scenario, out)?;
    println!(
        "wrote {} ({} sensors, {} channels)",
        out.display(),
        summary.config.sensor.len(),
        summary.config.channel_ids().len()
    );
    Ok(())
}
