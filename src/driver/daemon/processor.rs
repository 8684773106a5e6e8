//! The processing thread: the pipeline fed with the boards' blocks as they
//! come, stalled boards released after `max_stall_s`, an update record
//! every `update_every_s` of data, the systemd watchdog kept fed from this
//! very loop (so a stuck pipeline gets the service restarted), and the
//! final cumulative record at shutdown.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use super::notify;
use crate::config::Config;
use crate::driver::wiring::{Pulled, Wiring};
use crate::error::Result;
use crate::format::response::ChannelResponses;
use crate::pipeline::SpectraEvery;
use crate::pipeline::align::Mismatch;
use crate::report::{LinkHealth, LinkState, Record};
use crate::sink::datalink::sender::SharedDatalink;
use crate::sink::outputs::Outputs;
use crate::source::Source;
use crate::source::link::Bell;

const TICK: Duration = Duration::from_millis(100);

/// How long a stopping daemon drains what the links handed on before it
/// writes the final record anyway: systemd kills at 90 s, and issue #27
/// asks for 10 s in all. What is left is counted (`blocks_not_processed`)
/// and still in the recording.
const DRAIN_LIMIT: Duration = Duration::from_secs(5);

/// How far ahead (seconds of data) the others may get of a sensor that is
/// still sending: links catching up from a SeedLink ring deliver minutes
/// of data in a second, not evenly (one link may still be in its backoff
/// when another has sent all it missed), and that is no stall. Beyond this
/// the lagging sensor is given up on anyway, so memory stays bounded: 15
/// minutes of nine channels at 200 Hz are 13 MB.
const CATCH_UP_LIMIT_S: f64 = 900.0;

struct Processor {
    config: Config,
    wiring: Wiring,
    /// SIGHUPs so far, and how many this group has reopened for.
    reopen: Arc<AtomicU64>,
    reopened: u64,
    /// Set at SIGTERM: from then on the drain is bounded by [`DRAIN_LIMIT`].
    stop: Arc<AtomicBool>,
    /// Sensors whose blocks disagree with the config (logged once each).
    mismatch_logged: Vec<bool>,
    /// Per config sensor: left out of the estimates, as last logged.
    left_out: Vec<bool>,
    offset_warned: Vec<bool>,
    /// The newest record, and the link states it was last shown with: a
    /// link that changes is in latest.json and STATUS= within a tick.
    last_record: Option<Record>,
    shown_links: Vec<LinkState>,
    /// Per config sensor: the fault counts last logged.
    faults_logged: Vec<[u64; 4]>,
    /// The DataLink sink, when the group has one, and when latest.json
    /// last showed it.
    datalink: Option<SharedDatalink>,
    datalink_shown: Instant,
    /// Per config sensor: when its last block came.
    last_block: Vec<Instant>,
    /// When latest.json last showed the wait for the first estimate.
    waiting_shown: Option<Instant>,
}

impl Processor {
    /// Writes the updates that are ready.
    fn write_updates(&mut self) -> Result<()> {
        let datalink = self.datalink.as_ref().map(|d| *d.lock().unwrap());
        let records = self.wiring.write_updates(|r| r.datalink = datalink)?;
        for record in records {
            self.shown(record);
        }
        Ok(())
    }

    /// A record just written: shown in STATUS=, checked, kept.
    fn shown(&mut self, record: Record) {
        self.shown_links = record
            .health
            .iter()
            .filter_map(|h| h.link.as_ref().map(|l| l.state))
            .collect();
        notify::status(&status_line(&record));
        self.check_offsets(&record);
        self.last_record = Some(record);
    }

    /// Warns once per board whose time stamps sit off the first board's by
    /// a quarter sample or more (rounding to the grid hides whole samples).
    fn check_offsets(&mut self, record: &Record) {
        let first = record.health[0].alignment.mean_time_offset_samples;
        for (i, h) in record.health.iter().enumerate().skip(1) {
            let d = h.alignment.mean_time_offset_samples - first;
            if d.abs() >= 0.25 && !self.offset_warned[i] {
                self.offset_warned[i] = true;
                tracing::warn!(sensor = %h.sensor, "time stamps are {d:+.2} samples off those of {}", record.health[0].sensor);
            }
        }
    }

    fn pushed(&mut self, sensor: usize, refused: Option<Mismatch>) {
        if let Some(t) = self.last_block.get_mut(sensor) {
            *t = Instant::now();
        }
        if let Some(m) = refused {
            let i = sensor;
            if !self.mismatch_logged[i] {
                self.mismatch_logged[i] = true;
                let name = &self.config.sensor[i].name;
                let pipeline = &self.wiring.pipeline;
                if pipeline.lane_is_excluded(i) {
                    tracing::error!(sensor = %name, "left out of the estimates: {m}; the other {} sensors go on (fix the config or the board, then restart)", pipeline.active().len());
                } else {
                    tracing::error!(sensor = %name, "blocks ignored: {m}; fix the config or the board");
                }
            }
        }
    }

    fn tick(&mut self) -> Result<()> {
        let hups = self.reopen.load(Ordering::Relaxed);
        if hups != self.reopened {
            self.reopened = hups;
            self.wiring.outputs.reopen()?;
            tracing::info!("output files reopened");
        }
        // A stall is silence, in wall time, as well as data held back:
        // a SeedLink ring after a reconnect, or boards sending a backlog
        // as fast as their ports take it, come in bursts, unevenly, and a
        // link that still sends is only behind (issue #27).
        let max_stall_s = self.config.daemon.max_stall_s;
        let last_block = &self.last_block;
        self.wiring.pipeline.release_stall(|i| {
            if last_block[i].elapsed().as_secs_f64() >= max_stall_s {
                max_stall_s
            } else {
                max_stall_s.max(CATCH_UP_LIMIT_S)
            }
        });
        self.log_left_out();
        self.write_updates()?;
        self.show_link_changes();
        self.log_alignment_changes();
        notify::watchdog();
        Ok(())
    }

    /// Logs each sensor left out of the estimates (it sent nothing for
    /// `max_stall_s` while the others did), and each that rejoins.
    fn log_left_out(&mut self) {
        let pipeline = &self.wiring.pipeline;
        for s in 0..self.config.sensor.len() {
            let out = pipeline.left_out(s) && !pipeline.lane_is_excluded(s);
            if out == self.left_out[s] {
                continue;
            }
            self.left_out[s] = out;
            let name = &self.config.sensor[s].name;
            if out {
                let others = (0..self.config.sensor.len())
                    .filter(|&o| o != s && !pipeline.left_out(o) && !pipeline.lane_is_excluded(o))
                    .count();
                tracing::warn!(sensor = %name, "left out of the estimates: no data for {} s; the other {others} sensors go on without it", self.config.daemon.max_stall_s);
            } else {
                tracing::info!(sensor = %name, "data again: rejoins the estimates from its first whole segment");
            }
        }
    }

    /// Logs each board's alignment faults once per change of their counts
    /// (at most once a tick): time jumps, new timelines, non-finite samples.
    fn log_alignment_changes(&mut self) {
        self.faults_logged.resize(self.config.sensor.len(), [0; 4]);
        let pipeline = &self.wiring.pipeline;
        for &s in pipeline.active() {
            let h = pipeline.lane_health(s);
            let now = [
                h.time_jumps,
                h.reanchors,
                h.nonfinite_samples,
                h.unplaced_samples,
            ];
            if now != self.faults_logged[s] {
                self.faults_logged[s] = now;
                tracing::warn!(
                    sensor = %self.config.sensor[s].name,
                    time_jumps = h.time_jumps,
                    reanchors = h.reanchors,
                    misstamped_samples = h.misstamped_samples,
                    unplaced_samples = h.unplaced_samples,
                    nonfinite_samples = h.nonfinite_samples,
                    "time stamps or samples that do not fit: only this board's segments are affected"
                );
            }
        }
    }

    /// Rewrites latest.json and STATUS= when a board's link changed since
    /// the newest record: an unplugged board shows at once, not at the
    /// next update.
    fn show_link_changes(&mut self) {
        let Some(record) = &mut self.last_record else {
            self.show_waiting();
            return;
        };
        let all = self.wiring.links();
        let links: Vec<LinkHealth> = self
            .wiring
            .pipeline
            .active()
            .iter()
            .map(|&s| all[s].clone().unwrap_or_default())
            .collect();
        let now: Vec<LinkState> = links.iter().map(|l| l.state).collect();
        // The DataLink sink: a new state at once, its spool's figures at
        // most once a second.
        let datalink = self.datalink.as_ref().map(|d| *d.lock().unwrap());
        let datalink_changed = datalink != record.datalink
            && (datalink.map(|d| d.state) != record.datalink.map(|d| d.state)
                || self.datalink_shown.elapsed() >= Duration::from_secs(1));
        if (now == self.shown_links && !datalink_changed) || record.health.len() != now.len() {
            return;
        }
        for (h, link) in record.health.iter_mut().zip(links) {
            h.link = Some(link);
        }
        if datalink_changed {
            record.datalink = datalink;
            self.datalink_shown = Instant::now();
        }
        self.wiring.outputs.write_latest(record);
        notify::status(&status_line(record));
        self.shown_links = now;
    }

    /// Before the first estimate, latest.json shows every link and how
    /// far the data have come: at the first tick, at once when a link
    /// changes, and once a second besides.
    fn show_waiting(&mut self) {
        let mut record = self.wiring.waiting_record();
        record.datalink = self.datalink.as_ref().map(|d| *d.lock().unwrap());
        let now: Vec<LinkState> = (record.health.iter())
            .filter_map(|h| h.link.as_ref().map(|l| l.state))
            .collect();
        let due = self
            .waiting_shown
            .is_none_or(|t| t.elapsed() >= Duration::from_secs(1));
        if now == self.shown_links && !due {
            return;
        }
        self.wiring.outputs.write_latest(&record);
        notify::status(&status_line(&record));
        self.shown_links = now;
        self.waiting_shown = Some(Instant::now());
    }

    /// Takes what the links have handed on, furthest behind first, and
    /// ticks every [`TICK`], until every link has ended; then the final
    /// record.
    fn run(mut self, bell: Bell) -> Result<()> {
        let mut last_tick = Instant::now();
        let mut stopping: Option<Instant> = None;
        let mut abandoned = 0;
        'run: loop {
            if stopping.is_none() && self.stop.load(Ordering::Relaxed) {
                stopping = Some(Instant::now());
            }
            if stopping.is_some_and(|t| t.elapsed() >= DRAIN_LIMIT) {
                let left = self.wiring.abandon();
                abandoned += left;
                if stopping.is_some_and(|t| t.elapsed() >= 2 * DRAIN_LIMIT) {
                    break 'run;
                }
            }
            loop {
                match self.wiring.pull()? {
                    Pulled::Block(i, refused) => self.pushed(i, refused),
                    Pulled::Idle => break,
                    Pulled::End => break 'run,
                }
                // A long catch-up still ticks: stalls, records, watchdog.
                if last_tick.elapsed() >= TICK {
                    break;
                }
            }
            if last_tick.elapsed() >= TICK {
                self.tick()?;
                last_tick = Instant::now();
            } else if !bell.wait(TICK.saturating_sub(last_tick.elapsed())) {
                // Every link is gone and a feed still says nothing: never
                // spin while it ends.
                std::thread::sleep(Duration::from_millis(10));
            }
        }
        if abandoned > 0 {
            tracing::warn!(
                blocks = abandoned,
                "stopping: {DRAIN_LIMIT:?} of draining was not enough; {abandoned} blocks are left out of the final record (counted as blocks_not_processed; the recording has them)"
            );
        }
        let datalink = self.datalink.as_ref().map(|d| *d.lock().unwrap());
        let (rest, last) = self.wiring.finish(|r| r.datalink = datalink)?;
        for record in rest {
            notify::status(&status_line(&record));
        }
        if last.is_none() {
            tracing::warn!("stopped before a single segment was complete: no final estimate");
        }
        Ok(())
    }
}

/// `STATUS=` for systemd: each board's state and the newest noise floors.
pub fn status_line(record: &Record) -> String {
    let boards: Vec<String> = record
        .health
        .iter()
        .map(|h| {
            format!(
                "{} {}",
                h.sensor,
                h.link
                    .as_ref()
                    .map_or("-".to_string(), |l| l.state.to_string())
            )
        })
        .collect();
    let floors: Vec<String> = record
        .channels
        .iter()
        .filter_map(|c| {
            let b = c.bands.first()?;
            let n = b
                .multi_axis
                .as_ref()
                .or(b.three_channel.as_ref())?
                .noise_db?;
            Some(format!("{} {n:.1}", c.id))
        })
        .collect();
    let band = record
        .channels
        .first()
        .and_then(|c| c.bands.first())
        .map(|b| b.band_hz);
    let datalink = record.datalink.map_or(String::new(), |d| {
        format!(" | datalink {} spooled {}", d.state, d.spooled)
    });
    if let Some(w) = record.waiting {
        return format!(
            "{}{datalink} | waiting for the first estimate: {:.0} of {:.0} s of data",
            boards.join(", "),
            w.aligned_s,
            w.first_estimate_after_s
        );
    }
    format!(
        "{}{datalink} | noise dB {}: {}",
        boards.join(", "),
        band.map_or(String::new(), |[lo, hi]| format!("{lo}-{hi} Hz")),
        floors.join(" ")
    )
}

/// Starts the processing thread of a group: `feeds` holds one source per
/// config sensor, the pipeline's end of each link.
/// What the main thread tells a group's processor: reopen the outputs
/// (SIGHUP), stop (SIGTERM, SIGINT).
pub struct Signals {
    /// SIGHUPs so far: a new one reopens the outputs.
    pub reopen: Arc<AtomicU64>,
    pub stop: Arc<AtomicBool>,
}

pub fn spawn(
    config: Config,
    outputs: Outputs,
    feeds: Vec<Box<dyn Source>>,
    bell: Bell,
    signals: Signals,
    responses: Option<ChannelResponses>,
    datalink: Option<SharedDatalink>,
) -> JoinHandle<Result<()>> {
    std::thread::Builder::new()
        .name("huddle-process".into())
        .spawn(move || {
            let n = config.sensor.len();
            Processor {
                wiring: Wiring::new(
                    &config,
                    responses,
                    SpectraEvery::Update,
                    outputs,
                    feeds,
                    true,
                ),
                config,
                reopen: signals.reopen,
                reopened: 0,
                stop: signals.stop,
                mismatch_logged: vec![false; n],
                left_out: vec![false; n],
                last_record: None,
                shown_links: Vec::new(),
                faults_logged: Vec::new(),
                datalink,
                datalink_shown: Instant::now(),
                last_block: vec![Instant::now(); n],
                waiting_shown: None,
                offset_warned: vec![false; n],
            }
            .run(bell)
        })
        .expect("the processing thread starts")
}
