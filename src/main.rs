//! The `huddle` command line: one subcommand per job.

mod cmd;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

#[derive(Parser)]
#[command(
    name = "huddle",
    version,
    about = "Self-noise calibration of collocated accelerometers (huddle tests)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Summarise a capture (one board's raw serial bytes): format, board,
    /// rate, first and last sample, and the stream's health counters.
    Inspect {
        /// A capture of one board's serial bytes (a `.bin` of a fixture,
        /// or a recording file of `huddle run`).
        capture: PathBuf,
        /// Print the summary as one JSON object.
        #[arg(long)]
        json: bool,
        /// Write the decoded samples as CSV: index,time_ns,ch0,ch1,...
        #[arg(long, value_name = "FILE")]
        samples: Option<PathBuf>,
        /// Wire format of the capture.
        #[arg(long, value_enum, default_value_t = FormatArg::Binary)]
        format: FormatArg,
        /// Channels per line (ASCII captures do not say).
        #[arg(long, default_value_t = 3)]
        channels: usize,
        /// Sample rate in Hz, for the duration of ASCII captures.
        #[arg(long, value_name = "HZ")]
        sample_rate: Option<f64>,
    },
    /// Write the fixture of a synthetic huddle test described by SCENARIO
    /// (see config/scenario.toml): captures, huddle.toml, truth.csv, truth.toml.
    Simulate {
        /// The scenario to simulate (TOML; see config/scenario.toml).
        scenario: PathBuf,
        /// The fixture directory to write (created if missing; refused if
        /// not empty).
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// Write into a directory that is not empty.
        #[arg(long)]
        force: bool,
    },
    /// Run recorded data through the pipeline: a fixture (board captures
    /// and huddle.toml), a config file (whose sensors name their data), or
    /// miniSEED files and directories, grouped into sensors by NET.STA.LOC
    /// with no config. Writes estimates.jsonl and
    /// spectra.csv, then prints a summary table.
    Replay {
        /// A fixture directory, a config file, or miniSEED files and
        /// directories.
        #[arg(required = true, value_name = "PATH")]
        paths: Vec<PathBuf>,
        /// StationXML with the channels' responses: spectra in physical units.
        #[arg(long, value_name = "FILE")]
        inventory: Option<PathBuf>,
        /// With --inventory: the quantity of the spectra.
        #[arg(long, value_enum, default_value_t = QuantityArg::Acceleration)]
        quantity: QuantityArg,
        /// Samples per Welch segment (default: chosen from the rate and length).
        #[arg(long, value_name = "N")]
        segment_len: Option<usize>,
        /// Overlap of successive segments, 0 <= x < 1 (default 0.5).
        #[arg(long, value_name = "X")]
        overlap: Option<f64>,
        /// Process as ObsPy's PPSD does (one-hour pieces): segments of the
        /// largest power of two <= 900 s of samples, 75 % overlap, linear
        /// detrend, cosine taper (p = 0.2), and every bin in spectra.csv.
        #[arg(long, conflicts_with_all = ["segment_len", "overlap"])]
        ppsd: bool,
        /// Use this config instead of the fixture's huddle.toml.
        #[arg(long, value_name = "FILE")]
        config: Option<PathBuf>,
        /// Output directory. Default: ./huddle-out/<name>, the name of the
        /// first PATH if it is a directory, its stem if it is a config
        /// file, else the name of the directory its files are in; never
        /// the config's output.dir, which may be a live daemon's. Refused
        /// if it holds anything but a replay's outputs.
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// "max", or a factor of real time (1 paces like live hardware).
        #[arg(long, default_value = "max")]
        speed: String,
        /// Write into an output directory that holds other files.
        #[arg(long)]
        force: bool,
        /// Print the full summary table (about 150 columns) on a narrower
        /// terminal too (piped, it is always full).
        #[arg(long)]
        wide: bool,
    },
    /// Run the live daemon: read the boards' serial ports, record every
    /// byte, keep the estimates up to date; until SIGTERM or SIGINT.
    ///
    /// With --config-dir, every *.toml in DIR is a huddle group of its
    /// own (its own sensors and output directory), all on one runtime.
    Run {
        /// The group's config.
        #[arg(long, value_name = "FILE", default_value = "/etc/huddle/huddle.toml")]
        config: PathBuf,
        /// Every *.toml in DIR is a group of its own, all on one runtime.
        #[arg(long, value_name = "DIR", conflicts_with = "config")]
        config_dir: Option<PathBuf>,
    },
    /// Follow estimates.jsonl in DIR and show each record as a table:
    /// noise floors by both methods, SNR, relative response, board health.
    Tail {
        /// The output directory (default: the config's output.dir, else /var/lib/huddle).
        dir: Option<PathBuf>,
        /// Take the output directory and the update interval from this
        /// config.
        #[arg(long, value_name = "FILE")]
        config: Option<PathBuf>,
        /// Print the latest record and exit.
        #[arg(long)]
        once: bool,
        /// Pass the records through as JSON lines.
        #[arg(long)]
        json: bool,
    },
    /// Plot PSD and both noise floors against frequency (log-log, dB), an
    /// SNR panel, and NLNM/NHNM for m/s^2 or m/s: PNG, or SVG.
    Plot {
        /// An output directory (spectra.csv, estimates.jsonl) or a spectra.csv.
        input: PathBuf,
        /// The picture to write: .png, or .svg.
        #[arg(
            short = 'o',
            long = "out",
            value_name = "FILE",
            default_value = "noise.png"
        )]
        out: PathBuf,
        /// Panels per sensor (default) or per axis.
        #[arg(long, value_enum, default_value_t = ByArg::Sensor)]
        by: ByArg,
        /// Fractional-octave smoothing: 1/3 by default, e.g. 1/6, or 0 for
        /// the raw bins.
        #[arg(long, value_name = "FRACTION")]
        smooth: Option<String>,
        /// Write SVG instead of PNG (also chosen by a .svg file name).
        #[arg(long)]
        svg: bool,
        /// The x axis: frequency (Hz) or period (s).
        #[arg(long, value_enum, default_value_t = XArg::Frequency)]
        x: XArg,
        /// Overlay the true noise of a simulated fixture (its directory or
        /// truth.csv); found by itself when truth.csv is beside the spectra.
        #[arg(long, value_name = "PATH")]
        truth: Option<PathBuf>,
        /// Plot the noise over time from noise-history.jsonl instead:
        /// PPSD-style densities per channel and each band against time.
        #[arg(long)]
        history: bool,
        /// Width in pixels (200 to 10000).
        #[arg(long, default_value_t = 1400)]
        width: u32,
        /// Height in pixels (200 to 10000).
        #[arg(long, default_value_t = 900)]
        height: u32,
    },
    /// Serve the live web view and /metrics over output directories (a
    /// replay's, or a copy of a logger's), following their files.
    Serve {
        /// Output directories; with several, an index and a page each.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Where to listen: loopback by default; any other address needs
        /// a token.
        #[arg(long, value_name = "ADDR", default_value = "127.0.0.1:8181")]
        http: std::net::SocketAddr,
        /// The token a client must give (`Authorization: Bearer` or
        /// ?token=); also read from $HUDDLE_HTTP_TOKEN, which `ps` does
        /// not show.
        #[arg(long, value_name = "TOKEN")]
        token: Option<String>,
    },
    /// Validate a huddle config and print what it describes.
    CheckConfig {
        /// The config file to check.
        config: PathBuf,
    },
    /// Write a recording's samples as a miniSEED archive (SDS layout),
    /// Steim-2 for integer boards, float32 otherwise, at the boards' times.
    Export {
        /// The fixture directory (board captures and their huddle.toml).
        fixture: PathBuf,
        /// The archive directory to create (must be empty or new).
        #[arg(long, value_name = "DIR")]
        mseed: PathBuf,
        /// Use this config instead of the fixture's huddle.toml.
        #[arg(long, value_name = "FILE")]
        config: Option<PathBuf>,
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum QuantityArg {
    Acceleration,
    Velocity,
    Displacement,
}

#[derive(Clone, Copy, ValueEnum)]
enum XArg {
    Frequency,
    Period,
}

#[derive(Clone, Copy, ValueEnum)]
enum ByArg {
    Sensor,
    Axis,
}

#[derive(Clone, Copy, ValueEnum)]
enum FormatArg {
    Binary,
    Ascii,
}

fn main() -> ExitCode {
    huddle::driver::fixed_mmap_threshold();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let usage = e.use_stderr();
            let _ = e.print();
            // sysexits.h EX_USAGE, like every other command-line mistake.
            return if usage {
                ExitCode::from(64)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    if !matches!(cli.command, Command::Run { .. } | Command::Serve { .. }) {
        // `huddle tail --once | head`: a closed pipe ends the command
        // quietly, as for any Unix tool, rather than panicking in println!.
        // The daemon and the web view keep ignoring SIGPIPE: they have
        // sockets to look after.
        // SAFETY: setting a signal's disposition to the default, before
        // any thread is started.
        unsafe {
            libc::signal(libc::SIGPIPE, libc::SIG_DFL);
        }
    }
    let result = match cli.command {
        Command::Inspect {
            capture,
            json,
            samples,
            format,
            channels,
            sample_rate,
        } => cmd::inspect::run(
            &capture,
            json,
            samples.as_deref(),
            matches!(format, FormatArg::Ascii),
            channels,
            sample_rate,
        ),
        Command::Simulate {
            scenario,
            out,
            force,
        } => cmd::simulate::run(&scenario, &out, force),
        Command::Replay {
            paths,
            inventory,
            quantity,
            segment_len,
            overlap,
            ppsd,
            config,
            out,
            speed,
            force,
            wide,
        } => cmd::replay::run(
            &paths,
            cmd::replay::Overrides {
                inventory,
                quantity: match quantity {
                    QuantityArg::Acceleration => huddle::config::Quantity::Acceleration,
                    QuantityArg::Velocity => huddle::config::Quantity::Velocity,
                    QuantityArg::Displacement => huddle::config::Quantity::Displacement,
                },
                segment_len,
                overlap,
                ppsd,
            },
            config.as_deref(),
            out.as_deref(),
            &speed,
            force,
            wide,
        ),
        Command::Run { config, config_dir } => match config_dir {
            Some(dir) => huddle::driver::daemon::configs_in(&dir)
                .and_then(|p| huddle::driver::daemon::run_groups(&p)),
            None => huddle::driver::daemon::run(&config),
        },
        Command::Tail {
            dir,
            config,
            once,
            json,
        } => cmd::tail::run(dir.as_deref(), config.as_deref(), once, json),
        Command::Plot {
            input,
            out,
            by,
            smooth,
            svg,
            history,
            x,
            truth,
            width,
            height,
        } => {
            if history {
                cmd::plot::run_history(&input, &out, svg, width, height)
            } else {
                cmd::plot::run(
                    &input,
                    &out,
                    cmd::plot::Args {
                        by_axis: matches!(by, ByArg::Axis),
                        smooth: smooth.as_deref(),
                        svg,
                        width,
                        height,
                        period: matches!(x, XArg::Period),
                        truth: truth.as_deref(),
                    },
                )
            }
        }
        Command::Serve { dirs, http, token } => cmd::serve::run(&dirs, http, token),
        Command::CheckConfig { config } => cmd::check_config::run(&config),
        Command::Export {
            fixture,
            mseed,
            config,
        } => cmd::export::run(&fixture, config.as_deref(), &mseed),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("huddle: error: {e}");
            ExitCode::from(e.exit_code() as u8)
        }
    }
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    /// Every argument of every command says what it is (issue #24).
    #[test]
    fn every_argument_has_help() {
        let cli = super::Cli::command();
        for sub in cli.get_subcommands() {
            for arg in sub.get_arguments() {
                assert!(
                    arg.get_help().is_some() || arg.get_id() == "help",
                    "huddle {} {}: no help text",
                    sub.get_name(),
                    arg.get_id()
                );
            }
        }
    }
}
