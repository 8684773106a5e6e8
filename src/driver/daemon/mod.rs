//! `huddle run`: the live daemon. One task per board reads its serial port
//! (reader), a thread records every byte (recorder), a thread runs the
//! pipeline and writes the estimates (processor), and with `mseed_dir` a
//! thread archives the samples as miniSEED (archiver). Data flow one way:
//! readers -> (recorder, processor, archiver) -> outputs. SIGTERM or SIGINT stops
//! reading, drains, writes the final record and exits 0; SIGHUP reopens the
//! output files.

mod notify;
mod processor;

use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::sync_channel;
use std::sync::{Arc, Mutex};

use tokio::signal::unix::{SignalKind, signal};
use tokio::sync::watch;

pub use crate::source::link::{BACKOFF_MAX, BACKOFF_START};
pub use processor::status_line;

use crate::config::{Config, ConfigError};
use crate::error::{Error, Result};
use crate::format::wire::BoardDecoder;
use crate::sink::outputs::Outputs;
use crate::source::board::Reader;
use crate::source::link::BoardStatus;
use crate::source::port::SerialPort;

/// Queue lengths between the readers and the threads (the processor's is
/// per sensor): seconds of data at any sane rate, so a full queue means a
/// stuck thread, not a burst.
const RECORDER_QUEUE: usize = 4096;
const PROCESSOR_QUEUE: usize = 16384;
const ARCHIVE_QUEUE: usize = 16384;

/// Loads and checks the config for a live run (every sensor is a board on
/// a port or a SeedLink station).
pub fn load_config(path: &Path) -> Result<Config> {
    let config = Config::from_file(path)?;
    let live = |s: &crate::config::SensorConfig| {
        s.port.is_some() || s.format == crate::format::wire::WireFormat::Seedlink
    };
    if let Some((i, s)) = config.sensor.iter().enumerate().find(|(_, s)| !live(s)) {
        return Err(Error::Config(ConfigError {
            path: path.to_owned(),
            line: None,
            key: Some(format!("sensor[{i}].port")),
            message: format!(
                "sensor {:?} has no port; huddle run reads every board from its serial port, e.g. port = \"/dev/serial/by-id/...\", or a station from SeedLink (format = \"seedlink\")",
                s.name
            ),
        }));
    }
    if config.daemon.mseed_dir.is_some() || config.daemon.datalink.is_some() {
        let problem = |i: usize, message: String| {
            Error::Config(ConfigError {
                path: path.to_owned(),
                line: None,
                key: Some(format!("sensor[{i}]")),
                message,
            })
        };
        for (i, s) in config.sensor.iter().enumerate() {
            if s.format == crate::format::wire::WireFormat::Ascii {
                return Err(problem(
                    i,
                    format!(
                        "daemon.mseed_dir and daemon.datalink take records by time, and sensor {:?} is ASCII, whose lines carry none; archive binary boards and SeedLink stations only, or leave both unset",
                        s.name
                    ),
                ));
            }
            for id in crate::sink::sds::sensor_ids(s, config.sample_rate_hz) {
                crate::sink::sds::check_v2_id(&id).map_err(|e| problem(i, e.to_string()))?;
            }
        }
    }
    Ok(config)
}

/// Sets up logging to stderr (the journal): the config's level unless
/// RUST_LOG says otherwise. Filters are `target=level` lists ("info",
/// "huddle=debug,warn"), tracing's `Targets`: no regular expressions, so
/// no regex engine to build.
pub fn init_logging(level: &str) {
    use tracing_subscriber::filter::Targets;
    let filter = std::env::var("RUST_LOG")
        .ok()
        .and_then(|v| v.parse::<Targets>().ok())
        .or_else(|| level.parse::<Targets>().ok())
        .unwrap_or_else(|| Targets::new().with_default(tracing::Level::INFO));
    let builder = tracing_subscriber::fmt()
        .with_max_level(tracing::Level::TRACE)
        .with_writer(std::io::stderr)
        .with_ansi(false);
    // Under systemd the journal stamps each line and takes the priority
    // from a `<N>` prefix: no second timestamp, and errors show as errors.
    use tracing_subscriber::layer::SubscriberExt;
    let _ = if std::env::var_os("JOURNAL_STREAM").is_some() {
        tracing::subscriber::set_global_default(
            builder.event_format(JournalFormat).finish().with(filter),
        )
    } else {
        tracing::subscriber::set_global_default(builder.finish().with(filter))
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

/// One huddle group of a run: its config (named after its file) and
/// outputs.
struct Group {
    name: String,
    config: Config,
    outputs: Outputs,
    responses: Option<crate::format::response::ChannelResponses>,
}

impl Group {
    fn open(config_path: &Path, config: Config) -> Result<Group> {
        let out = &config.output.dir;
        // Live data are now: the response epoch is the one valid at start.
        let responses = match &config.response {
            Some(r) => {
                let now = std::time::SystemTime::now()
                    .duration_since(std::time::UNIX_EPOCH)
                    .map_or(0, |d| d.as_nanos() as i64);
                Some(crate::source::inventory::responses_for(
                    &config,
                    r,
                    Some(now),
                )?)
            }
            None => None,
        };
        let mut outputs = Outputs::open_resilient(out)?.with_latest();
        if config.output.history_every_s > 0.0 {
            outputs = outputs.with_history(false)?;
        }
        // A directory that cannot be made yet is retried by its writer, with
        // backoff: a full or read-only disk must not keep estimates from running.
        let has_boards = config.sensor.iter().any(|s| s.port.is_some());
        let dirs = has_boards
            .then_some(&config.daemon.record_dir)
            .into_iter()
            .chain(&config.daemon.mseed_dir);
        for dir in dirs {
            if let Err(e) = std::fs::create_dir_all(dir) {
                tracing::error!(dir = %dir.display(), "cannot create: {e}; retried while running");
            }
        }
        let name = config_path
            .file_stem()
            .map_or("huddle".into(), |s| s.to_string_lossy().into_owned());
        tracing::info!(group = %name, config = %config_path.display(), output = %out.display(), "huddle group starting");
        Ok(Group {
            name,
            config,
            outputs,
            responses,
        })
    }
}

/// Runs the daemon on one config until SIGTERM or SIGINT.
pub fn run(config_path: &Path) -> Result<()> {
    run_groups(&[config_path.to_owned()])
}

/// The configs of `--config-dir`: every `*.toml` in it, by name.
pub fn configs_in(dir: &Path) -> Result<Vec<std::path::PathBuf>> {
    use crate::error::IoContext;
    let mut paths: Vec<_> = std::fs::read_dir(dir)
        .at(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml") && p.is_file())
        .collect();
    paths.sort();
    if paths.is_empty() {
        return Err(Error::Usage(format!(
            "{}: no *.toml config in it; --config-dir takes a directory with one config per huddle group",
            dir.display()
        )));
    }
    Ok(paths)
}

/// Runs every group on one runtime until SIGTERM or SIGINT. Groups must
/// not share an output directory.
pub fn run_groups(config_paths: &[std::path::PathBuf]) -> Result<()> {
    // One bad config costs only its own group: with several, it is logged
    // and the others start; with one (or none good), it is the run's error.
    let mut loaded = Vec::new();
    let mut refused = Vec::new();
    for p in config_paths {
        match load_config(p) {
            Ok(c) => loaded.push((p.clone(), c)),
            Err(e) if config_paths.len() > 1 => refused.push(e),
            Err(e) => return Err(e),
        }
    }
    if loaded.is_empty() {
        return Err(refused.remove(0));
    }
    init_logging(&loaded[0].1.daemon.log_level);
    for e in &refused {
        tracing::error!("a group is left out: {e}; the other groups start");
    }
    // Two groups writing one directory (by any path) would interleave
    // their files: the later one is left out.
    let mut groups = Vec::new();
    let mut taken: Vec<(std::path::PathBuf, std::path::PathBuf)> = Vec::new();
    for (path, config) in loaded {
        let dirs = group_dirs(&path, &config);
        if let Some((dir, other)) = dirs.iter().find_map(|d| taken.iter().find(|(t, _)| t == d)) {
            let e = Error::Usage(format!(
                "{} and {} both write to {}; give each group its own output.dir, record_dir and mseed_dir",
                other.display(),
                path.display(),
                dir.display()
            ));
            if config_paths.len() == 1 {
                return Err(e);
            }
            tracing::error!("a group is left out: {e}");
            continue;
        }
        // A group that cannot open (its inventory, its outputs) is left
        // out too, when there are others (issue #39).
        match Group::open(&path, config) {
            Ok(g) => {
                taken.extend(dirs.into_iter().map(|d| (d, path.clone())));
                groups.push(g);
            }
            Err(e) if config_paths.len() > 1 => {
                tracing::error!(
                    "a group is left out: {}: {e}; the other groups start",
                    path.display()
                );
            }
            Err(e) => return Err(e),
        }
    }
    if groups.is_empty() {
        return Err(Error::Usage(
            "no group could start: every config was refused (see the log)".into(),
        ));
    }
    tracing::info!(groups = groups.len(), "huddle run starting");
    let web = start_web(&groups);
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .map_err(|e| Error::Invalid(format!("cannot start the runtime: {e}")))?;
    let result = runtime.block_on(serve(groups));
    if let Some(w) = web {
        w.stop();
    }
    result
}

/// The web view over the groups' output directories, with the first
/// group's `daemon.http` (as the log level is the first's). It runs on
/// threads of its own: when it cannot start, that is logged and the
/// daemon runs on without it.
fn start_web(groups: &[Group]) -> Option<crate::view::web::WebView> {
    let first = &groups.first()?.config.daemon;
    let addr = first.http?;
    for g in &groups[1..] {
        if g.config.daemon.http != first.http {
            tracing::warn!(group = %g.name, "daemon.http differs from the first group's; the first group's {addr} serves every group");
        }
    }
    let sites = groups
        .iter()
        .map(|g| crate::view::web::Site {
            name: g.name.clone(),
            dir: g.config.output.dir.clone(),
        })
        .collect();
    match crate::view::web::start(addr, first.http_token.clone(), sites) {
        Ok(w) => {
            tracing::info!(address = %w.addr, "web view at http://{}/", w.addr);
            Some(w)
        }
        Err(e) => {
            tracing::error!("the web view cannot start: {e}; running without it");
            None
        }
    }
}

/// The directories a group writes, as the file system names them (through
/// every symlink): the output, the recordings where it has boards, the
/// miniSEED archive, and its state.
fn group_dirs(config_path: &Path, config: &Config) -> Vec<std::path::PathBuf> {
    let has_boards = config.sensor.iter().any(|s| s.port.is_some());
    // The state a group keeps is under a directory named by its config
    // file (see `Group::open`): two files of one name share it.
    let name = config_path
        .file_stem()
        .map_or("huddle".into(), |s| s.to_owned());
    let state = config.daemon.state_dir.join(name);
    std::iter::once(&config.output.dir)
        .chain(has_boards.then_some(&config.daemon.record_dir))
        .chain(&config.daemon.mseed_dir)
        .chain(std::iter::once(&state))
        .map(|d| resolved(d))
        .collect()
}

/// `path` with every symlink resolved, as far as it exists; the rest as
/// given (a directory a group will make).
fn resolved(path: &Path) -> std::path::PathBuf {
    let mut rest = Vec::new();
    let mut at = path.to_path_buf();
    loop {
        if let Ok(real) = std::fs::canonicalize(&at) {
            return rest.into_iter().rev().fold(real, |p, part| p.join(part));
        }
        match (at.parent(), at.file_name()) {
            (Some(parent), Some(name)) => {
                rest.push(name.to_owned());
                at = if parent.as_os_str().is_empty() {
                    std::path::PathBuf::from(".")
                } else {
                    parent.to_path_buf()
                };
            }
            _ => return path.to_path_buf(),
        }
    }
}

/// What runs for one group, to be stopped and joined.
struct Running {
    readers: Vec<tokio::task::JoinHandle<()>>,
    links: Vec<std::thread::JoinHandle<()>>,
    threads: std::thread::JoinHandle<Result<()>>,
}

fn start(
    group: Group,
    reopen: &Arc<AtomicU64>,
    stop_rx: &watch::Receiver<bool>,
    stop_links: &Arc<AtomicBool>,
) -> Running {
    let Group {
        name,
        config,
        outputs,
        responses,
    } = group;
    let statuses: Vec<_> = config
        .sensor
        .iter()
        .map(|_| Arc::new(Mutex::new(BoardStatus::default())))
        .collect();
    let (chunk_tx, chunk_rx) = sync_channel(RECORDER_QUEUE);
    let (bell_tx, bell) = crate::source::link::doorbell();
    let (feed_txs, feeds): (Vec<_>, Vec<_>) = config
        .sensor
        .iter()
        .zip(&statuses)
        .map(|(s, status)| {
            let (tx, feed) =
                crate::source::link::feed(&s.name, PROCESSOR_QUEUE, &bell_tx, Arc::clone(status));
            (tx, Box::new(feed) as Box<dyn crate::source::Source>)
        })
        .unzip();
    drop(bell_tx);
    let recorder = crate::sink::recorder::spawn(config.clone(), statuses.clone(), chunk_rx);
    let archiving = config.daemon.mseed_dir.is_some() || config.daemon.datalink.is_some();
    let datalink = config
        .daemon
        .datalink
        .as_ref()
        .map(|_| Arc::new(Mutex::new(crate::report::DatalinkHealth::default())));
    let (archive_tx, archiver) = if archiving {
        let (tx, rx) = sync_channel(ARCHIVE_QUEUE);
        let handle = crate::sink::archiver::spawn(
            &config,
            &name,
            statuses.clone(),
            datalink.clone().unwrap_or_default(),
            rx,
        );
        (Some(tx), Some(handle))
    } else {
        (None, None)
    };
    let processor = processor::spawn(
        config.clone(),
        outputs,
        feeds,
        bell,
        processor::Signals {
            reopen: Arc::clone(reopen),
            stop: Arc::clone(stop_links),
        },
        responses,
        datalink,
    );
    let mut readers = Vec::new();
    let mut links = Vec::new();
    for ((i, s), feed) in config.sensor.iter().enumerate().zip(feed_txs) {
        if s.format == crate::format::wire::WireFormat::Seedlink {
            let link = crate::source::seedlink::link::StationLink::new(
                i,
                &config,
                &name,
                Arc::clone(&statuses[i]),
                feed,
                archive_tx.clone(),
            );
            let stop = Arc::clone(stop_links);
            links.push(
                std::thread::Builder::new()
                    .name(format!("huddle-sl-{}", s.name))
                    .spawn(move || link.run(stop))
                    .expect("a link thread starts"),
            );
            continue;
        }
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
            feed,
            archive: archive_tx.clone(),
        };
        readers.push(tokio::spawn(reader.run(stop_rx.clone())));
    }
    // Only the readers and links hold senders now: when they end, the
    // threads drain.
    drop((chunk_tx, archive_tx));
    let threads = std::thread::Builder::new()
        .name("huddle-join".into())
        .spawn(move || {
            let processed = processor
                .join()
                .expect("the processing thread ends cleanly");
            recorder.join().expect("the recorder thread ends cleanly");
            if let Some(a) = archiver {
                a.join().expect("the archiver thread ends cleanly");
            }
            processed
        })
        .expect("a thread starts");
    Running {
        readers,
        links,
        threads,
    }
}

async fn serve(groups: Vec<Group>) -> Result<()> {
    // SIGHUPs so far: each group reopens once per new one (a flag the
    // first group to look cleared left the others writing to the renamed
    // file, issue #39).
    let reopen = Arc::new(AtomicU64::new(0));
    let (stop_tx, stop_rx) = watch::channel(false);
    let stop_links = Arc::new(AtomicBool::new(false));
    let running: Vec<Running> = groups
        .into_iter()
        .map(|g| start(g, &reopen, &stop_rx, &stop_links))
        .collect();
    notify::ready();

    let signal_error = |e: std::io::Error| Error::Invalid(format!("cannot handle signals: {e}"));
    let mut term = signal(SignalKind::terminate()).map_err(signal_error)?;
    let mut int = signal(SignalKind::interrupt()).map_err(signal_error)?;
    let mut hup = signal(SignalKind::hangup()).map_err(signal_error)?;
    loop {
        tokio::select! {
            _ = term.recv() => break,
            _ = int.recv() => break,
            _ = hup.recv() => {
                reopen.fetch_add(1, Ordering::Relaxed);
            }
        }
    }
    tracing::info!("stopping: draining, then the final estimate");
    notify::stopping();
    let _ = stop_tx.send(true);
    stop_links.store(true, Ordering::Relaxed);
    let mut result = Ok(());
    for r in running {
        for reader in r.readers {
            let _ = reader.await;
        }
        let joined = tokio::task::spawn_blocking(move || {
            for l in r.links {
                l.join().expect("a SeedLink link ends cleanly");
            }
            r.threads.join().expect("the group's threads end cleanly")
        })
        .await
        .expect("joining the threads");
        if let Err(e) = joined {
            tracing::error!("a group ended with an error: {e}");
            result = Err(e);
        }
    }
    tracing::info!("stopped");
    result
}
