//! One thread per SeedLink sensor: connect (again and again, with
//! backoff), subscribe to the station's channels, put their records on the
//! sample grid and hand the blocks to the processor (and the archive), as
//! a board reader does. Where it got to is kept in a small state file
//! (written whole, then renamed): the last packet's sequence number and
//! each channel's end time. A new link, after a reconnect or a restart of
//! huddle, resumes after that packet, so nothing the ring still holds is
//! lost; samples before a channel's saved end are dropped, so nothing is
//! doubled. What the ring no longer holds is a gap, declared and counted.

use std::collections::BTreeMap;
use std::io;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::SyncSender;
use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};

use crate::config::{LinkStart, SensorConfig};
use crate::format::mseed::parse_record;
use crate::source::link::{
    BACKOFF_MAX, BACKOFF_START, FeedTx, LinkLife, SensorBlock, SharedStatus, hand_on,
};
use crate::source::link::{FUTURE_LIMIT_NS, now_ns};
use crate::source::merge::ChannelMerger;
use crate::source::seedlink::{Client, Selection, Start};

/// How often a link looks up to see if it should stop.
const WAIT: Duration = Duration::from_millis(200);
/// The state file is written at most this often (and at every end).
const SAVE_EVERY: Duration = Duration::from_secs(1);

/// Where a station's link got to, as saved.
#[derive(Debug, Default, Clone, PartialEq, Serialize, Deserialize)]
pub struct Position {
    pub server: String,
    /// The last packet taken.
    pub sequence: Option<u32>,
    /// The data start of that packet's record (ns since 1970): a resume
    /// names it, so a server whose ring was numbered anew is found out.
    #[serde(default)]
    pub packet_start_ns: Option<i64>,
    /// Per channel code: ns since 1970 just after its last sample.
    pub ends_ns: BTreeMap<String, i64>,
}

impl Position {
    /// The saved position, if there is one for this server.
    pub fn load(path: &Path, server: &str) -> Option<Position> {
        let text = std::fs::read_to_string(path).ok()?;
        match serde_json::from_str::<Position>(&text) {
            // A state saved from a misdated record would drop every sample
            // before that date: the station would stay silent for good.
            Ok(p)
                if p.server == server
                    && p.ends_ns.values().any(|&e| e > now_ns() + FUTURE_LIMIT_NS) =>
            {
                tracing::warn!(file = %path.display(), ends = ?p.ends_ns, "the saved SeedLink state points more than an hour past this host's clock; it is ignored, starting as configured");
                None
            }
            Ok(p) if p.server == server => Some(p),
            Ok(_) => None,
            Err(e) => {
                tracing::warn!(file = %path.display(), "unreadable SeedLink state ({e}); starting as configured");
                None
            }
        }
    }

    /// Writes the position whole to a temporary file and renames it into
    /// place: a crash leaves the old state or the new, never half.
    pub fn save(&self, path: &Path) -> io::Result<()> {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        let tmp = path.with_extension("json.tmp");
        std::fs::write(&tmp, serde_json::to_vec(self).expect("plain data"))?;
        std::fs::rename(&tmp, path)
    }
}

/// The state file of a SeedLink sensor of group `group`.
pub fn position_path(state_dir: &Path, group: &str, sensor: &SensorConfig) -> PathBuf {
    state_dir
        .join(group)
        .join(format!("seedlink-{}.json", sensor.label()))
}

pub struct StationLink {
    pub sensor: usize,
    pub name: String,
    pub server: String,
    pub selection: Selection,
    pub location: String,
    /// Channel codes, in the config's order.
    pub channels: Vec<String>,
    pub rate: f64,
    pub start: LinkStart,
    pub state_path: PathBuf,
    pub timeout: Duration,
    /// Samples a channel may hold while another is silent.
    pub max_held: usize,
    pub status: SharedStatus,
    pub feed: FeedTx,
    pub archive: Option<SyncSender<SensorBlock>>,
    /// In a run of quarantined records (logged once per run).
    quarantining: AtomicBool,
    /// Saving the position fails (logged once until it works again).
    save_failing: AtomicBool,
    /// Records do not decode (logged once until one does again).
    undecodable: AtomicBool,
}

/// Why a link ended.
enum Ended {
    Stopped,
    Lost(String),
    /// A resumed link's first record came after a gap: the ring no longer
    /// holds the packet after the saved one. Ask by time instead.
    Gone,
}

impl StationLink {
    /// The link of `config.sensor[sensor]`, of group `group`.
    pub fn new(
        sensor: usize,
        config: &crate::config::Config,
        group: &str,
        status: SharedStatus,
        feed: FeedTx,
        archive: Option<SyncSender<SensorBlock>>,
    ) -> Self {
        let s = &config.sensor[sensor];
        let (rate, daemon) = (config.sample_rate_hz, &config.daemon);
        let id = s.id.as_deref().expect("checked by the config");
        let mut parts = id.split('.');
        let network = parts.next().unwrap_or_default().to_string();
        let station = parts.next().unwrap_or_default().to_string();
        let location = parts.next().unwrap_or_default().to_string();
        let selectors = s
            .channels
            .iter()
            .map(|c| format!("{location}{c}.D"))
            .collect();
        Self {
            sensor,
            name: s.name.clone(),
            server: s.server.clone().expect("checked by the config"),
            selection: Selection {
                network,
                station,
                selectors,
            },
            location,
            channels: s.channels.clone(),
            rate,
            start: s.start.unwrap_or(LinkStart::Now),
            state_path: position_path(&daemon.state_dir, group, s),
            timeout: Duration::from_secs_f64(daemon.link_timeout_s),
            max_held: ((daemon.max_stall_s * 2.0 + 60.0) * rate) as usize,
            status,
            feed,
            archive,
            quarantining: AtomicBool::new(false),
            save_failing: AtomicBool::new(false),
            undecodable: AtomicBool::new(false),
        }
    }

    /// Runs until `stop` is set.
    pub fn run(self, stop: Arc<AtomicBool>) {
        let mut position = Position::load(&self.state_path, &self.server).unwrap_or(Position {
            server: self.server.clone(),
            ..Default::default()
        });
        if let Some(seq) = position.sequence {
            tracing::info!(sensor = %self.name, server = %self.server, "resuming after packet {seq:06X}");
        }
        let mut merger = ChannelMerger::new(self.channels.len(), self.rate);
        let mut backoff = BACKOFF_START;
        let mut life = LinkLife::new(Arc::clone(&self.status));
        let mut rate_logged = false;
        // Set when the saved packet is gone from the ring: the next link
        // asks for what the ring holds after the channels' saved ends.
        let mut by_time = false;
        while !stop.load(Ordering::Relaxed) {
            // Samples before a channel's saved end were taken already.
            for (lane, code) in self.channels.iter().enumerate() {
                if let (None, Some(&end)) = (merger.expected(lane), position.ends_ns.get(code)) {
                    merger.resume(lane, end);
                }
            }
            let opened = Client::connect(&self.server, self.timeout).and_then(|mut c| {
                let earliest_end = position.ends_ns.values().min().copied();
                let start = match (position.sequence, self.start) {
                    (Some(_), _) if by_time => Start::Time(earliest_end.unwrap_or(0)),
                    (Some(seq), _) => Start::After(seq, position.packet_start_ns),
                    (None, LinkStart::Now) => Start::Next,
                    // ringserver cannot serve the very first packet of
                    // its ring over SeedLink 3 (a TIME request skips it,
                    // and DATA cannot name the packet before it): the
                    // rest of the ring is what "ring" gets.
                    (None, LinkStart::Ring) => Start::Time(0),
                    (None, LinkStart::Time(t)) => Start::Time(t),
                };
                c.subscribe(&self.selection, start)?;
                c.set_wait(WAIT)?;
                Ok(c)
            });
            let mut client = match opened {
                Ok(c) => c,
                Err(e) => {
                    if life.open_failed() {
                        tracing::warn!(sensor = %self.name, server = %self.server, "cannot reach the SeedLink server: {e}; retrying, every {BACKOFF_MAX:?} at most");
                    }
                    sleep_unless_stopped(&stop, backoff);
                    backoff = (backoff * 2).min(BACKOFF_MAX);
                    continue;
                }
            };
            let station = format!("{}.{}", self.selection.network, self.selection.station);
            if life.connected() {
                tracing::info!(sensor = %self.name, server = %self.server, station = %station, "SeedLink connected");
            } else {
                tracing::debug!(sensor = %self.name, server = %self.server, station = %station, "SeedLink connected");
            }
            let before = position.sequence;
            let resumed = position.sequence.is_some() && !by_time;
            by_time = false;
            let ended = self.stream(
                &mut client,
                &mut merger,
                &mut position,
                &stop,
                &mut rate_logged,
                resumed,
            );
            self.save(&position);
            if position.sequence != before {
                life.delivered();
            }
            match ended {
                Ended::Stopped => break,
                Ended::Gone => {
                    tracing::warn!(sensor = %self.name, server = %self.server, "the ring no longer holds the packet after the saved one; asking for what it holds after the saved times (what it has lost is a gap, counted)");
                    by_time = true;
                }
                Ended::Lost(why) => {
                    let dropped = life.dropped();
                    if dropped.log {
                        tracing::warn!(sensor = %self.name, server = %self.server, "SeedLink lost ({why}); reconnecting{}", dropped.note());
                    }
                    sleep_unless_stopped(&stop, dropped.pause(&mut backoff));
                }
            }
        }
        self.save(&position);
    }

    /// Saves the position; a failure is logged once until a save works
    /// again (it is tried every few seconds while data flow).
    fn save(&self, position: &Position) {
        match position.save(&self.state_path) {
            Ok(()) => {
                if self.save_failing.swap(false, Ordering::Relaxed) {
                    tracing::info!(file = %self.state_path.display(), "the SeedLink position is saved again");
                }
            }
            Err(e) => {
                if !self.save_failing.swap(true, Ordering::Relaxed) {
                    tracing::error!(file = %self.state_path.display(), "cannot save the SeedLink position: {e}; a restart would begin as configured (logged again when it works)");
                }
            }
        }
    }

    /// Takes packets until the link fails or `stop` is set.
    fn stream(
        &self,
        client: &mut Client,
        merger: &mut ChannelMerger,
        position: &mut Position,
        stop: &AtomicBool,
        rate_logged: &mut bool,
        resumed: bool,
    ) -> Ended {
        // Each channel's first record after a resume must continue it.
        let mut unchecked = vec![resumed; self.channels.len()];
        let mut saved = Instant::now();
        let mut dirty = false;
        let mut pinged = false;
        loop {
            if stop.load(Ordering::Relaxed) {
                return Ended::Stopped;
            }
            let packet = match client.next_packet() {
                Ok(p) => p,
                Err(e)
                    if matches!(
                        e.kind(),
                        io::ErrorKind::WouldBlock | io::ErrorKind::TimedOut
                    ) =>
                {
                    // A quiet link saves where it got to, too.
                    if dirty && saved.elapsed() >= SAVE_EVERY {
                        self.save(position);
                        (saved, dirty) = (Instant::now(), false);
                    }
                    let silent = client.silent_for();
                    if silent >= self.timeout * 2 {
                        return Ended::Lost(format!("no answer for {:.0} s", silent.as_secs_f64()));
                    }
                    if silent >= self.timeout && !pinged {
                        pinged = true;
                        if let Err(e) = client.ping() {
                            return Ended::Lost(e.to_string());
                        }
                    }
                    continue;
                }
                Err(e) => return Ended::Lost(e.to_string()),
            };
            pinged = false;
            if !self.take(
                &packet.record,
                merger,
                position,
                rate_logged,
                &mut unchecked,
            ) {
                return Ended::Gone;
            }
            position.sequence = Some(packet.sequence);
            position.packet_start_ns = crate::format::mseed::parse_header(&packet.record)
                .ok()
                .map(|h| h.start_ns);
            dirty = true;
            if saved.elapsed() >= SAVE_EVERY {
                self.save(position);
                (saved, dirty) = (Instant::now(), false);
            }
        }
    }

    /// One record: onto the grid, and what every channel has, onwards.
    /// After a resume, each channel's first record (`unchecked`) is
    /// checked to continue the channel; false if one comes after a gap
    /// (then nothing is taken, and the link asks again by time).
    fn take(
        &self,
        bytes: &[u8],
        merger: &mut ChannelMerger,
        position: &mut Position,
        rate_logged: &mut bool,
        unchecked: &mut [bool],
    ) -> bool {
        merger.counters.bytes += bytes.len() as u64;
        let record = match parse_record(bytes) {
            Ok(r) => r,
            Err(e) => {
                merger.counters.crc_failures += 1;
                if !self.undecodable.swap(true, Ordering::Relaxed) {
                    tracing::warn!(sensor = %self.name, server = %self.server, "a SeedLink record cannot be decoded ({e}): left out, counted as crc_failures (logged once until one decodes again)");
                }
                self.publish(merger);
                return true;
            }
        };
        self.undecodable.store(false, Ordering::Relaxed);
        let h = &record.header;
        let lane = self
            .channels
            .iter()
            .position(|c| *c == h.id.channel)
            .filter(|_| h.id.location == self.location);
        let Some(lane) = lane else {
            return true; // another stream of the station (e.g. a log channel)
        };
        if h.samples == 0 {
            return true;
        }
        // One record from the far future would move the station's clock
        // and its saved state there, and silence it for good.
        if h.start_ns > now_ns() + FUTURE_LIMIT_NS {
            if !self.quarantining.swap(true, Ordering::Relaxed) {
                tracing::warn!(sensor = %self.name, channel = %h.id, start = %crate::time::utc(h.start_ns), "a record dated more than an hour ahead of this host's clock is set aside (counted as records_quarantined); check the digitizer's clock");
            }
            self.status.lock().unwrap().link.records_quarantined += 1;
            return true;
        }
        self.quarantining.store(false, Ordering::Relaxed);
        if (h.sample_rate_hz - self.rate).abs() > 1e-6 * self.rate {
            merger.counters.header_rejects += 1;
            if !std::mem::replace(rate_logged, true) {
                tracing::error!(sensor = %self.name, channel = %h.id, "records at {} Hz, the config says {} Hz: they are left out; fix sample_rate_hz", h.sample_rate_hz, self.rate);
            }
            self.publish(merger);
            return true;
        }
        if std::mem::replace(&mut unchecked[lane], false) {
            let continues = merger
                .expected(lane)
                .is_none_or(|e| merger.position(h.start_ns) <= e + 1);
            if !continues {
                return false;
            }
        }
        merger.push(lane, h.start_ns, &record.samples);
        let end = h.start_ns + (record.samples.len() as f64 * 1e9 / self.rate).round() as i64;
        let kept = position.ends_ns.entry(h.id.channel.clone()).or_insert(end);
        *kept = (*kept).max(end);
        merger.bound(self.max_held);
        let (mut lost, mut not_archived) = (0, 0);
        while let Some(block) = merger.next_block() {
            let (l, a) = hand_on(self.sensor, block, &self.feed, self.archive.as_ref());
            lost += l;
            not_archived += a;
        }
        let mut s = self.status.lock().unwrap();
        s.counters = merger.counters;
        s.link.blocks_not_processed += lost;
        s.link.blocks_not_archived += not_archived;
        true
    }

    fn publish(&self, merger: &ChannelMerger) {
        self.status.lock().unwrap().counters = merger.counters;
    }
}

fn sleep_unless_stopped(stop: &AtomicBool, total: Duration) {
    let until = Instant::now() + total;
    while !stop.load(Ordering::Relaxed) {
        let left = until.saturating_duration_since(Instant::now());
        if left.is_zero() {
            return;
        }
        std::thread::sleep(left.min(WAIT));
    }
}
