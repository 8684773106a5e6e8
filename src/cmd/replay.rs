use std::path::{Path, PathBuf};

use huddle::config::{Config, Quantity, ResponseConfig};
use huddle::driver::replay::{self, MseedOptions, Speed};
use huddle::error::{Error, Result};

pub fn parse_speed(s: &str) -> Result<Speed> {
    if s == "max" {
        return Ok(Speed::Max);
    }
    match s.parse::<f64>() {
        Ok(x) if x > 0.0 && x.is_finite() => Ok(Speed::Factor(x)),
        _ => Err(Error::Usage(format!(
            "--speed {s:?}: give a factor of real time > 0 (1 paces like live hardware) or \"max\""
        ))),
    }
}

/// What the command line may set over a config's or the chosen settings.
pub struct Overrides {
    pub inventory: Option<PathBuf>,
    pub quantity: Quantity,
    pub segment_len: Option<usize>,
    pub overlap: Option<f64>,
    /// ObsPy PPSD's processing (`SpectraConfig::set_ppsd`).
    pub ppsd: bool,
}

impl Overrides {
    fn apply(&self, config: &mut Config) -> Result<()> {
        if self.ppsd {
            config.spectra.set_ppsd(config.sample_rate_hz);
            config.output.spectra_step = Some(1);
        }
        if let Some(n) = self.segment_len {
            config.spectra.segment_len = n;
        }
        if let Some(x) = self.overlap {
            config.spectra.overlap = x;
        }
        if let Some(inv) = &self.inventory {
            config.response = Some(ResponseConfig {
                inventory: inv.clone(),
                quantity: self.quantity,
            });
        }
        // Re-validate what was overridden, with the config's own rules.
        Config::parse(&config.to_toml(), Path::new("(command line)"))
            .map(|_| ())
            .map_err(|e| Error::Usage(e.message))
    }
}

/// A fixture is a directory with a huddle.toml (or any directory given
/// with --config); anything else is miniSEED.
fn is_fixture(paths: &[PathBuf], config: Option<&Path>) -> bool {
    paths.len() == 1
        && paths[0].is_dir()
        && (config.is_some()
            || paths[0]
                .join(huddle::source::fixture::CONFIG_FILE)
                .is_file())
}

pub fn run(
    paths: &[PathBuf],
    overrides: Overrides,
    config: Option<&Path>,
    out: Option<&Path>,
    speed: &str,
    force: bool,
    wide: bool,
) -> Result<()> {
    let speed = parse_speed(speed)?;
    if let Some(x) = overrides.overlap {
        if !(0.0..1.0).contains(&x) {
            return Err(Error::Usage(format!(
                "--overlap {x}: allowed 0 <= x < 1 (0.5 is usual)"
            )));
        }
    }
    if let Some(n) = overrides.segment_len {
        if !(huddle::config::MIN_SEGMENT_LEN..=huddle::config::MAX_SEGMENT_LEN).contains(&n) {
            return Err(Error::Usage(format!(
                "--segment-len {n}: allowed {} to {} samples (a power of two is fastest)",
                huddle::config::MIN_SEGMENT_LEN,
                huddle::config::MAX_SEGMENT_LEN
            )));
        }
    }
    // A config file alone: its sensors say where their data are.
    let config_file = (paths.len() == 1
        && config.is_none()
        && paths[0].is_file()
        && paths[0].extension().is_some_and(|e| e == "toml"))
    .then(|| paths[0].clone());
    if config_file.is_some() || is_fixture(paths, config) {
        let fixture = match &config_file {
            Some(f) => f.parent().unwrap_or(Path::new(".")).to_path_buf(),
            None => paths[0].clone(),
        };
        let fixture = &fixture;
        let mut cfg =
            huddle::source::fixture::load_config(fixture, config.or(config_file.as_deref()))?;
        overrides.apply(&mut cfg)?;
        // Never the config's output.dir: that may be a live daemon's.
        let out_dir = out.map_or_else(|| default_out(paths), Path::to_owned);
        super::refuse_a_full_directory(&out_dir, &REPLAY_OUTPUTS, force, "--out")?;
        println!("output: {}", out_dir.display());
        let sources = replay::open_sources(fixture, &cfg)?;
        let r = replay::run(&cfg, sources, &out_dir, speed, fixture)?;
        let truth = huddle::report::table::Truth::read(
            &fixture.join(huddle::source::fixture::TRUTH_CSV),
            r.bins,
        );
        print!(
            "{}",
            huddle::report::table::table_for(&r.final_record, truth.as_ref(), table_width(wide))
        );
        return finish(&r);
    }
    if let Some(c) = config {
        return Err(Error::Usage(format!(
            "--config {} with miniSEED files: a config names its own sensors; give either the files alone (settings chosen, --segment-len, --overlap and --inventory override them) or the config alone (`huddle replay {}`, its [[sensor]] tables with format = \"mseed\" and paths)",
            c.display(),
            c.display()
        )));
    }
    let plan = replay::plan_mseed(
        paths,
        &MseedOptions {
            inventory: overrides.inventory.clone(),
            quantity: overrides.quantity,
            segment_len: overrides.segment_len,
            overlap: overrides.overlap,
            ppsd: overrides.ppsd,
        },
    )?;
    let out_dir = out.map_or_else(|| default_out(paths), Path::to_owned);
    super::refuse_a_full_directory(&out_dir, &REPLAY_OUTPUTS, force, "--out")?;
    let c = &plan.config;
    // Refused before the summary names it as the responses' source (it said
    // "responses from nope.xml", then failed; issue #41).
    if let Some(r) = &c.response {
        if let Err(e) = std::fs::metadata(&r.inventory) {
            return Err(Error::Usage(format!(
                "--inventory {}: {e}; give the StationXML or RESP file (or a directory of them) of the huddle's stations",
                r.inventory.display()
            )));
        }
    }
    println!(
        "miniSEED: {} file(s), {} sensors, {} Hz, {:.0} s in common",
        plan.catalog.files().len(),
        plan.groups.len(),
        c.sample_rate_hz,
        plan.common_s
    );
    for g in &plan.groups {
        println!(
            "  sensor {:<16} channels {}",
            g.name,
            g.channels
                .iter()
                .map(|x| x.channel.as_str())
                .collect::<Vec<_>>()
                .join(" ")
        );
    }
    if !plan.ignored.is_empty() {
        println!(
            "  left out: {}",
            plan.ignored
                .iter()
                .map(|i| i.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    println!(
        "  segments of {} samples ({:.1} s), {} % overlap, {:?} window, {:?} detrend; {}",
        c.spectra.segment_len,
        c.spectra.segment_len as f64 / c.sample_rate_hz,
        (c.spectra.overlap * 100.0).round(),
        c.spectra.window,
        c.spectra.detrend,
        match &c.response {
            Some(r) => format!(
                "responses from {}, spectra in {}",
                r.inventory.display(),
                r.quantity.unit()
            ),
            None =>
                "no inventory: spectra in counts (give --inventory station.xml for physical units)"
                    .into(),
        }
    );
    if !plan.catalog.problems.is_empty() {
        println!("  {} record(s) refused:", plan.catalog.problems.len());
        for p in plan.catalog.problems.iter().take(10) {
            println!("    {p}");
        }
    }
    println!("  output: {}", out_dir.display());
    let r = replay::replay_mseed(plan, &out_dir, speed)?;
    print!(
        "{}",
        huddle::report::table::table_for(&r.final_record, None, table_width(wide))
    );
    finish(&r)
}

/// `./huddle-out/<name of the first path>`: never beside the inputs.
/// Where a replay writes without `--out`, the one rule that `--help`,
/// `check-config` and the README state: `./huddle-out/<name>`, the name of
/// the first path if it is a directory (a fixture, or a directory of
/// miniSEED), its stem if it is a config file, and for miniSEED files the
/// name of the directory they are in.
pub fn default_out(paths: &[PathBuf]) -> PathBuf {
    let first = &paths[0];
    let named = if first.is_dir() {
        std::fs::canonicalize(first)
            .ok()
            .and_then(|p| p.file_name().map(|n| n.to_owned()))
    } else if first.extension().is_some_and(|e| e == "toml") {
        first.file_stem().map(|n| n.to_owned())
    } else {
        std::fs::canonicalize(first)
            .ok()
            .and_then(|p| p.parent().and_then(|d| d.file_name()).map(|n| n.to_owned()))
    };
    let name = named.map_or_else(|| "replay".into(), |n| n.to_string_lossy().into_owned());
    PathBuf::from("huddle-out").join(name)
}

/// The width the summary table fits: a terminal's, unless `--wide`; piped,
/// the full table.
fn table_width(wide: bool) -> Option<usize> {
    let style = huddle::view::tail::Style::for_stdout();
    (style.color && !wide).then_some(style.width)
}

/// What a replay writes in its output directory: a rerun replaces them.
const REPLAY_OUTPUTS: [&str; 3] = [
    huddle::sink::outputs::ESTIMATES_FILE,
    huddle::sink::outputs::SPECTRA_FILE,
    huddle::report::history::HISTORY_FILE,
];

fn finish(r: &replay::ReplayResult) -> Result<()> {
    println!(
        "\n{} records in {}, spectra in {}",
        r.updates,
        r.out_dir
            .join(huddle::sink::outputs::ESTIMATES_FILE)
            .display(),
        r.out_dir
            .join(huddle::sink::outputs::SPECTRA_FILE)
            .display()
    );
    Ok(())
}
