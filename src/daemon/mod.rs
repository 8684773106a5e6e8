//! `huddle run`: the live daemon. One task per board reads its serial port
//! (reader), a thread records every byte (recorder), a thread runs the
//! pipeline and writes the estimates (processor), and with `mseed_dir` a
//! thread archives the samples as miniSEED (archiver). Data flow one way:
//! readers -> (recorder, processor, archiver) -> outputs. SIGTERM or SIGINT stops
//! reading, drains, writes the final record and exits 0; SIGHUP reopens the
//! output files.

mod archiver;
mod notify;
mod processor;
mod reader;
mod recorder;
pub mod source;

use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::sync_channel;
use std::sync::{Arc, Mutex};

use tokio::signal::unix::{SignalKind, signal};
use tokio::sync::watch;

pub use processor::status_line;
pub use reader::{BACKOFF_MAX, BACKOFF_START};

use crate::config::{Config, ConfigError};
use crate::error::{Error, Result};
use crate::estimate::Layout;
use crate::output::Outputs;
use crate::wire::BoardDecoder;
use reader::{BoardStatus, Reader};
use source::SerialPort;

/// Queue lengths between the readers and the two threads: seconds of data
/// at any sane rate, so a full queue means a stuck thread, not a burst.
const RECORDER_QUEUE: usize = 4096;
const PROCESSOR_QUEUE: usize = 16384;
const ARCHIVE_QUEUE: usize = 16384;

/// Loads and checks the config for a live run (every sensor needs a port).
pub fn load_config(path: &Path) -> Result<Config> {
    let config = Config::from_file(path)?;
    if let Some((i, s)) = config
        .sensor
        .iter()
        .enumerate()
        .find(|(_, s)| s.port.is_none())
    {
        return Err(Error::Config(ConfigError {
            path: path.to_owned(),
            line: None,
            key: Some(format!("sensor[{i}].port")),
            message: format!(
                "sensor {:?} has no port; huddle run reads every board from its serial port, e.g. port = \"/dev/serial/by-id/...\"",
                s.name
            ),
        }));
    }
    if config.daemon.mseed_dir.is_some() {
        let problem = |i: usize, message: String| {
            Error::Config(ConfigError {
                path: path.to_owned(),
                line: None,
                key: Some(format!("sensor[{i}]")),
                message,
            })
        };
        for (i, s) in config.sensor.iter().enumerate() {
            if s.format != crate::wire::WireFormat::Binary {
                return Err(problem(
                    i,
                    format!(
                        "daemon.mseed_dir archives by board time, and sensor {:?} is {}, whose lines carry none; archive binary boards only, or leave mseed_dir unset",
                        s.name, s.format
                    ),
                ));
            }
            for id in crate::sink::sds::sensor_ids(s) {
                crate::sink::sds::check_v2_id(&id).map_err(|e| problem(i, e.to_string()))?;
            }
        }
    }
    Ok(config)
}

/// Sets up logging to stderr (the journal): the config's level unless
/// RUST_LOG says otherwise.
pub fn init_logging(level: &str) {
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        .or_else(|_| tracing_subscriber::EnvFilter::try_new(level))
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info"));
    let builder = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .with_ansi(false);
    // Under systemd the journal stamps each line and takes the priority
    // from a `<N>` prefix: no second timestamp, and errors show as errors.
    let _ = if std::env::var_os("JOURNAL_STREAM").is_some() {
        builder.event_format(JournalFormat).try_init()
    } else {
        builder.try_init()
    };
}

/// A log line for journald: `<priority>target: message fields`.
struct JournalFormat;

impl<S, N> tracing_subscriber::fmt::FormatEvent<S, N> for JournalFormat
where
    S: tracing::Subscriber + for<'a> tracing_subscriber::registry::LookupSpan<'a>,
    N: for<'a> tracing_subscriber::fmt::FormatFields<'a> + 'static,
{
    fn format_event(
        &self,
        ctx: &tracing_subscriber::fmt::FmtContext<'_, S, N>,
        mut writer: tracing_subscriber::fmt::format::Writer<'_>,
        event: &tracing::Event<'_>,
    ) -> std::fmt::Result {
        use tracing::Level;
        let priority = match *event.metadata().level() {
            Level::ERROR => 3,
            Level::WARN => 4,
            Level::INFO => 6,
            Level::DEBUG | Level::TRACE => 7,
        };
        write!(writer, "<{priority}>{}: ", event.metadata().target())?;
        ctx.field_format().format_fields(writer.by_ref(), event)?;
        writeln!(writer)
    }
}

/// Runs the daemon until SIGTERM or SIGINT.
pub fn run(config_path: &Path) -> Result<()> {
    let config = load_config(config_path)?;
    init_logging(&config.daemon.log_level);
    let out = &config.output.dir;
    // Live data are now: the response epoch is the one valid at start.
    let responses = match &config.response {
        Some(r) => {
            let now = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_nanos() as i64);
            Some(crate::response::ChannelResponses::for_config(
                &config,
                r,
                Some(now),
            )?)
        }
        None => None,
    };
    let mut outputs = Outputs::open_resilient(out, &Layout::new(&config))?.with_latest();
    if config.output.history_every_s > 0.0 {
        outputs = outputs.with_history(false)?;
    }
    // A directory that cannot be made yet is retried by its writer, with
    // backoff: a full or read-only disk must not keep estimates from running.
    for dir in std::iter::once(&config.daemon.record_dir).chain(&config.daemon.mseed_dir) {
        if let Err(e) = std::fs::create_dir_all(dir) {
            tracing::error!(dir = %dir.display(), "cannot create: {e}; retried while running");
        }
    }
    tracing::info!(config = %config_path.display(), output = %out.display(), "huddle run starting");

    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .map_err(|e| Error::Invalid(format!("cannot start the runtime: {e}")))?;
    runtime.block_on(serve(config, outputs, responses))
}

async fn serve(
    config: Config,
    outputs: Outputs,
    responses: Option<crate::response::ChannelResponses>,
) -> Result<()> {
    let statuses: Vec<_> = config
        .sensor
        .iter()
        .map(|_| Arc::new(Mutex::new(BoardStatus::default())))
        .collect();
    let (chunk_tx, chunk_rx) = sync_channel(RECORDER_QUEUE);
    let (block_tx, block_rx) = sync_channel(PROCESSOR_QUEUE);
    let reopen = Arc::new(AtomicBool::new(false));
    let recorder = recorder::spawn(config.clone(), statuses.clone(), chunk_rx);
    let (archive_tx, archiver) = match &config.daemon.mseed_dir {
        Some(dir) => {
            let (tx, rx) = sync_channel(ARCHIVE_QUEUE);
            let handle = archiver::spawn(&config, dir.clone(), statuses.clone(), rx);
            (Some(tx), Some(handle))
        }
        None => (None, None),
    };
    let processor = processor::spawn(
        config.clone(),
        outputs,
        statuses.clone(),
        Arc::clone(&reopen),
        block_rx,
        responses,
    );

    let (stop_tx, stop_rx) = watch::channel(false);
    let mut readers = Vec::new();
    for (i, s) in config.sensor.iter().enumerate() {
        let reader = Reader {
            sensor: i,
            name: s.name.clone(),
            source: SerialPort {
                path: s.port.clone().expect("checked by load_config").into(),
                baud: s.baud,
            },
            decoder: BoardDecoder::new(s.format, s.channels.len()),
            status: Arc::clone(&statuses[i]),
            recorder: chunk_tx.clone(),
            processor: block_tx.clone(),
            archive: archive_tx.clone(),
        };
        readers.push(tokio::spawn(reader.run(stop_rx.clone())));
    }
    // Only the readers hold senders now: when they end, the threads drain.
    drop((chunk_tx, block_tx, archive_tx));
    notify::ready();

    let signal_error = |e: std::io::Error| Error::Invalid(format!("cannot handle signals: {e}"));
    let mut term = signal(SignalKind::terminate()).map_err(signal_error)?;
    let mut int = signal(SignalKind::interrupt()).map_err(signal_error)?;
    let mut hup = signal(SignalKind::hangup()).map_err(signal_error)?;
    loop {
        tokio::select! {
            _ = term.recv() => break,
            _ = int.recv() => break,
            _ = hup.recv() => reopen.store(true, Ordering::Relaxed),
        }
    }
    tracing::info!("stopping: draining, then the final estimate");
    notify::stopping();
    let _ = stop_tx.send(true);
    for r in readers {
        let _ = r.await;
    }
    let joined = tokio::task::spawn_blocking(move || {
        let processed = processor
            .join()
            .expect("the processing thread ends cleanly");
        recorder.join().expect("the recorder thread ends cleanly");
        if let Some(a) = archiver {
            a.join().expect("the archiver thread ends cleanly");
        }
        processed
    })
    .await
    .expect("joining the threads");
    joined?;
    tracing::info!("stopped");
    Ok(())
}
