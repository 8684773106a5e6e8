use std::path::Path;

use huddle::error::Result;

pub fn run(scenario: &Path, out: &Path) -> Result<()> {
    let summary = huddle::sim::simulate(scenario, out)?;
    println!(
        "wrote {} ({} sensors, {} channels)",
        out.display(),
        summary.config.sensor.len(),
        summary.config.channel_ids().len()
    );
    Ok(())
}
