//! The fixture layout: a directory holding `huddle.toml` (the config it was
//! made with), one capture per sensor (`<name>.bin` or `<name>.txt`, the
//! exact bytes the board sent) and, from the simulator, `truth.csv` and
//! `truth.toml`. The simulator and the daemon write it; replay reads it.

use std::path::{Path, PathBuf};

use crate::config::{Config, SensorConfig};

pub const CONFIG_FILE: &str = "huddle.toml";
pub const TRUTH_CSV: &str = "truth.csv";
pub const TRUTH_TOML: &str = "truth.toml";

/// Path of a sensor's capture inside a fixture directory.
pub fn capture_path(dir: &Path, sensor: &SensorConfig) -> PathBuf {
    dir.join(format!(
        "{}.{}",
        sensor.name,
        sensor.format.capture_extension()
    ))
}

/// Reads a fixture's config, or the one given instead.
pub fn load_config(dir: &Path, config: Option<&Path>) -> crate::error::Result<Config> {
    let path = config.map_or_else(|| dir.join(CONFIG_FILE), Path::to_owned);
    Ok(Config::from_file(&path)?)
}
