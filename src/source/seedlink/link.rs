//! One thread per SeedLink sensor: connect (again and again, with
//! backoff), one link per channel (see `channels`), put their records on
//! the sample grid and hand the blocks to the processor (and the archive),
//! as a board reader does. Where each channel got to is saved
//! (`position`); a new link resumes there, so nothing the ring still holds
//! is lost and nothing is doubled. What the ring no longer holds is a gap,
//! declared and counted.

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::SyncSender;
use std::time::{Duration, Instant};

use crate::config::LinkStart;
use crate::format::mseed::parse_record;
use crate::source::link::{
    BACKOFF_MAX, BACKOFF_START, FeedTx, LinkLife, SensorBlock, SharedStatus, hand_on,
};
use crate::source::link::{FUTURE_LIMIT_NS, now_ns};
use crate::source::merge::ChannelMerger;
use crate::source::seedlink::channels::{ChannelLinks, Read};
pub use crate::source::seedlink::position::{Position, Taken, position_path};
use crate::source::seedlink::{Selection, Start};

/// How often a stopped link looks up while it waits to retry.
const WAIT: Duration = Duration::from_millis(200);
/// The state file is written at most this often (and at every end).
const SAVE_EVERY: Duration = Duration::from_secs(1);
/// The fewest samples a channel may hold while another is silent: a few
/// records of any rate (a 4096-byte Steim-2 record holds up to about 6500).
const MIN_HELD: usize = 1 << 15;

pub struct StationLink {
    pub sensor: usize,
    pub name: String,
    pub server: String,
    pub network: String,
    pub station: String,
    pub location: String,
    /// Channel codes, in the config's order.
    pub channels: Vec<String>,
    pub rate: f64,
    pub start: LinkStart,
    pub state_path: PathBuf,
    pub timeout: Duration,
    /// How long the channel furthest behind may send nothing before the
    /// others are read without it (`daemon.max_stall_s`).
    pub stall: Duration,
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
    /// Samples are given up waiting for a silent channel (logged once
    /// until the channels meet again).
    unmerging: AtomicBool,
}

/// Why a link ended.
enum Ended {
    Stopped,
    Lost(String),
    /// A resumed channel's first record came after a gap: the ring no
    /// longer holds the packet after the saved one. Ask by time instead.
    Gone(usize),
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
        let mut part = || parts.next().unwrap_or_default().to_string();
        let (network, station, location) = (part(), part(), part());
        Self {
            sensor,
            name: s.name.clone(),
            server: s.server.clone().expect("checked by the config"),
            network,
            station,
            location,
            channels: s.channels.clone(),
            rate,
            start: s.start.unwrap_or(LinkStart::Now),
            state_path: position_path(&daemon.state_dir, group, s),
            timeout: Duration::from_secs_f64(daemon.link_timeout_s),
            stall: Duration::from_secs_f64(daemon.max_stall_s),
            max_held: (((daemon.max_stall_s * 2.0 + 60.0) * rate) as usize).max(MIN_HELD),
            status,
            feed,
            archive,
            quarantining: AtomicBool::new(false),
            save_failing: AtomicBool::new(false),
            undecodable: AtomicBool::new(false),
            unmerging: AtomicBool::new(false),
        }
    }

    /// What the link of channel `code` asks for.
    fn selection(&self, code: &str) -> Selection {
        Selection {
            network: self.network.clone(),
            station: self.station.clone(),
            selectors: vec![format!("{}{code}.D", self.location)],
        }
    }

    /// Where the link of channel `code` begins; `by_time` when its saved
    /// packet is gone from the ring.
    fn start_of(&self, position: &Position, code: &str, by_time: bool) -> Start {
        match (position.taken(code), self.start) {
            (Some(_), _) if by_time => {
                Start::Time(position.ends_ns.get(code).copied().unwrap_or(0))
            }
            (Some(t), _) => Start::After(t.sequence, t.start_ns),
            (None, LinkStart::Now) => Start::Next,
            // ringserver cannot serve the very first packet of its ring
            // over SeedLink 3 (a TIME request skips it, and DATA cannot
            // name the packet before it): the rest of the ring is what
            // "ring" gets.
            (None, LinkStart::Ring) => Start::Time(0),
            (None, LinkStart::Time(t)) => Start::Time(t),
        }
    }

    /// Runs until `stop` is set.
    pub fn run(self, stop: Arc<AtomicBool>) {
        let mut position = Position::load(&self.state_path, &self.server)
            .unwrap_or_else(|| Position::new(&self.server));
        let taken: Vec<String> = (self.channels.iter())
            .filter_map(|c| Some(format!("{:06X} ({c})", position.taken(c)?.sequence)))
            .collect();
        if !taken.is_empty() {
            tracing::info!(sensor = %self.name, server = %self.server, "resuming after packet {}", taken.join(", "));
        }
        let mut merger = ChannelMerger::new(self.channels.len(), self.rate);
        let mut backoff = BACKOFF_START;
        let mut life = LinkLife::new(Arc::clone(&self.status));
        let mut rate_logged = false;
        // Per channel: set when its saved packet is gone from the ring; its
        // next link asks for what the ring holds after its saved end.
        let mut by_time = vec![false; self.channels.len()];
        while !stop.load(Ordering::Relaxed) {
            // Samples before a channel's saved end were taken already.
            for (lane, code) in self.channels.iter().enumerate() {
                if let (None, Some(&end)) = (merger.expected(lane), position.ends_ns.get(code)) {
                    merger.resume(lane, end);
                }
            }
            let subscriptions: Vec<(Selection, Start)> = (self.channels.iter().zip(&by_time))
                .map(|(code, &t)| (self.selection(code), self.start_of(&position, code, t)))
                .collect();
            by_time.fill(false);
            let mut links = match ChannelLinks::open(
                &self.server,
                self.timeout,
                &subscriptions,
                &stop,
            ) {
                Ok(links) => links,
                Err(e) => {
                    if life.open_failed(&e.to_string(), backoff) {
                        tracing::warn!(sensor = %self.name, server = %self.server, "cannot reach the SeedLink server: {e}; retrying, every {BACKOFF_MAX:?} at most");
                    }
                    sleep_unless_stopped(&stop, backoff);
                    backoff = (backoff * 2).min(BACKOFF_MAX);
                    continue;
                }
            };
            let station = format!("{}.{}", self.network, self.station);
            let links_n = self.channels.len();
            if life.connected() {
                tracing::info!(sensor = %self.name, server = %self.server, station = %station, links = links_n, "SeedLink connected");
            } else {
                tracing::debug!(sensor = %self.name, server = %self.server, station = %station, links = links_n, "SeedLink connected");
            }
            let before = position.packets.clone();
            let resumed: Vec<bool> = (subscriptions.iter())
                .map(|(_, s)| matches!(s, Start::After(..)))
                .collect();
            let ended = self.stream(
                &mut links,
                &mut merger,
                &mut position,
                &stop,
                &mut rate_logged,
                resumed,
            );
            self.save(&position);
            if position.packets != before {
                life.delivered();
            }
            match ended {
                Ended::Stopped => break,
                Ended::Gone(lane) => {
                    tracing::warn!(sensor = %self.name, server = %self.server, channel = %self.channels[lane], "the ring no longer holds the packet after the saved one; asking for what it holds after the saved time (what it has lost is a gap, counted)");
                    by_time[lane] = true;
                }
                Ended::Lost(why) => {
                    let dropped = life.dropped(&why);
                    if dropped.log {
                        tracing::warn!(sensor = %self.name, server = %self.server, "SeedLink lost ({why}); reconnecting{}", dropped.note());
                    }
                    let pause = dropped.pause(&mut backoff);
                    life.retry_in(pause);
                    sleep_unless_stopped(&stop, pause);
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

    /// The channel furthest behind: one that has nothing yet, else the
    /// one whose samples end earliest.
    fn furthest_behind(merger: &ChannelMerger, channels: usize) -> usize {
        (0..channels)
            .min_by_key(|&lane| merger.expected(lane).unwrap_or(i64::MIN))
            .unwrap_or(0)
    }

    /// Takes packets until a link fails or `stop` is set. `resumed`: the
    /// channels whose links asked for the packet after a saved one.
    fn stream(
        &self,
        links: &mut ChannelLinks,
        merger: &mut ChannelMerger,
        position: &mut Position,
        stop: &AtomicBool,
        rate_logged: &mut bool,
        resumed: Vec<bool>,
    ) -> Ended {
        // Each resumed channel's first record must continue it.
        let mut unchecked = resumed;
        let mut saved = Instant::now();
        let mut dirty = false;
        loop {
            if stop.load(Ordering::Relaxed) {
                return Ended::Stopped;
            }
            let behind = Self::furthest_behind(merger, self.channels.len());
            let (lane, packet) = match links.next(behind, self.stall, self.timeout) {
                Read::Packet(lane, p) => (lane, p),
                Read::Quiet => {
                    // A quiet link saves where it got to, too.
                    if dirty && saved.elapsed() >= SAVE_EVERY {
                        self.save(position);
                        (saved, dirty) = (Instant::now(), false);
                    }
                    continue;
                }
                Read::Lost(why) => return Ended::Lost(why),
            };
            if let Err(gone) = self.take(
                &packet.record,
                merger,
                position,
                rate_logged,
                &mut unchecked,
            ) {
                return Ended::Gone(gone);
            }
            let taken = Taken {
                sequence: packet.sequence,
                start_ns: crate::format::mseed::parse_header(&packet.record)
                    .ok()
                    .map(|h| h.start_ns),
            };
            position.packets.insert(self.channels[lane].clone(), taken);
            dirty = true;
            if saved.elapsed() >= SAVE_EVERY {
                self.save(position);
                (saved, dirty) = (Instant::now(), false);
            }
        }
    }

    /// One record: onto the grid, and what every channel has, onwards.
    /// After a resume, each channel's first record (`unchecked`) is
    /// checked to continue the channel; `Err(lane)` if channel `lane`'s
    /// comes after a gap (then nothing is taken, and its link asks again
    /// by time).
    fn take(
        &self,
        bytes: &[u8],
        merger: &mut ChannelMerger,
        position: &mut Position,
        rate_logged: &mut bool,
        unchecked: &mut [bool],
    ) -> Result<(), usize> {
        merger.counters.bytes += bytes.len() as u64;
        let record = match parse_record(bytes) {
            Ok(r) => r,
            Err(e) => {
                merger.counters.crc_failures += 1;
                if !self.undecodable.swap(true, Ordering::Relaxed) {
                    tracing::warn!(sensor = %self.name, server = %self.server, "a SeedLink record cannot be decoded ({e}): left out, counted as crc_failures (logged once until one decodes again)");
                }
                self.publish(merger);
                return Ok(());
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
            return Ok(()); // another stream of the station (e.g. a log channel)
        };
        if h.samples == 0 {
            return Ok(());
        }
        // One record from the far future would move the station's clock
        // and its saved state there, and silence it for good.
        if h.start_ns > now_ns() + FUTURE_LIMIT_NS {
            if !self.quarantining.swap(true, Ordering::Relaxed) {
                tracing::warn!(sensor = %self.name, channel = %h.id, start = %crate::time::utc(h.start_ns), "a record dated more than an hour ahead of this host's clock is set aside (counted as records_quarantined); check the digitizer's clock");
            }
            self.status.lock().unwrap().link.records_quarantined += 1;
            return Ok(());
        }
        self.quarantining.store(false, Ordering::Relaxed);
        if (h.sample_rate_hz - self.rate).abs() > 1e-6 * self.rate {
            merger.counters.header_rejects += 1;
            if !std::mem::replace(rate_logged, true) {
                tracing::error!(sensor = %self.name, channel = %h.id, "records at {} Hz, the config says {} Hz: they are left out; fix sample_rate_hz", h.sample_rate_hz, self.rate);
            }
            self.publish(merger);
            return Ok(());
        }
        if std::mem::replace(&mut unchecked[lane], false) {
            let continues = merger
                .expected(lane)
                .is_none_or(|e| merger.position(h.start_ns) <= e + 1);
            if !continues {
                return Err(lane);
            }
        }
        merger.push(lane, h.start_ns, &record.samples);
        let end = h.start_ns + (record.samples.len() as f64 * 1e9 / self.rate).round() as i64;
        let kept = position.ends_ns.entry(h.id.channel.clone()).or_insert(end);
        *kept = (*kept).max(end);
        let unmerged = merger.bound(self.max_held);
        if unmerged > 0 && !self.unmerging.swap(true, Ordering::Relaxed) {
            tracing::warn!(sensor = %self.name, server = %self.server, "a channel of this sensor sent nothing for more than max_stall_s while the others went on: the others' oldest samples are given up (counted as unmerged_samples, a gap of the sensor; logged once until the channels meet again)");
        }
        let (mut lost, mut not_archived, mut blocks) = (0, 0, 0);
        while let Some(block) = merger.next_block() {
            let (l, a) = hand_on(self.sensor, block, &self.feed, self.archive.as_ref());
            lost += l;
            not_archived += a;
            blocks += 1;
        }
        if unmerged == 0 && blocks > 0 && self.unmerging.swap(false, Ordering::Relaxed) {
            tracing::info!(sensor = %self.name, server = %self.server, "the channels meet again");
        }
        let mut s = self.status.lock().unwrap();
        s.counters = merger.counters;
        s.link.blocks_not_processed += lost;
        s.link.blocks_not_archived += not_archived;
        s.link.unmerged_samples += unmerged;
        Ok(())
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
