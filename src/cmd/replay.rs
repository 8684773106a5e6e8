use std::path::Path;

use huddle::error::{Error, Result};
use huddle::replay::{self, Speed};

pub fn parse_speed(s: &str) -> Result<Speed> {
    if s == "max" {
        return Ok(Speed::Max);
    }
    match s.parse::<f64>() {
        Ok(x) if x > 0.0 && x.is_finite() => Ok(Speed::Factor(x)),
        _ => Err(Error::Invalid(format!(
            "--speed {s:?}: give a factor of real time > 0 (1 paces like live hardware) or \"max\""
        ))),
    }
}

pub fn run(fixture: &Path, config: Option<&Path>, out: Option<&Path>, speed: &str) -> Result<()> {
    let speed = parse_speed(speed)?;
    let r = replay::replay(fixture, config, out, speed)?;
    let truth = huddle::report::Truth::read(&fixture.join(huddle::fixture::TRUTH_CSV), r.bins);
    print!("{}", huddle::report::table(&r.final_record, truth.as_ref()));
    println!(
        "\n{} records in {}, spectra in {}",
        r.updates,
        r.out_dir.join(huddle::output::ESTIMATES_FILE).display(),
        r.out_dir.join(huddle::output::SPECTRA_FILE).display()
    );
    Ok(())
}
