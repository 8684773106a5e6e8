//! One SeedLink link per channel of a station, read in time order. The
//! link of the channel furthest behind is read; the others wait, and TCP
//! holds their packets back at the server. So a ring that holds a
//! station's channels one after another (filled from one file per channel,
//! or by a logger back-filling one channel at a time) merges without loss,
//! holding no more than a record or two per channel in memory.
//!
//! Only when the channel furthest behind has sent no data for `stall` (a
//! silent channel) are the others read as they come, as one station link
//! would be. What then waits too long for the silent channel is given up
//! by the merger and counted.

use std::io;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

use super::{Client, Packet, Selection, Start};

/// How long a read of the channel furthest behind may wait: short, so the
/// link thread looks up to see if it should stop.
const WAIT: Duration = Duration::from_millis(200);
/// How long each read may wait while every channel is read as it comes.
const SHORT: Duration = Duration::from_millis(20);

/// The links of one station's channels, in the config's order.
pub(super) struct ChannelLinks {
    lanes: Vec<Lane>,
    /// While reading as data come: the channel to try first.
    turn: usize,
}

struct Lane {
    client: Client,
    /// Since the last data packet, the connection, or the last hold.
    waiting_since: Instant,
    /// Asked `INFO ID` in this quiet spell.
    pinged: bool,
    /// The read timeout set on the socket.
    wait: Duration,
}

/// What one read gave.
pub(super) enum Read {
    /// A data packet of the channel with this index.
    Packet(usize, Packet),
    /// Nothing yet.
    Quiet,
    /// A link failed or its server went silent: why.
    Lost(String),
}

impl ChannelLinks {
    /// Connects one link per `(selection, start)` and subscribes each
    /// (given up when `stop` is set).
    pub(super) fn open(
        server: &str,
        timeout: Duration,
        subscriptions: &[(Selection, Start)],
        stop: &Arc<AtomicBool>,
    ) -> io::Result<ChannelLinks> {
        let mut lanes = Vec::with_capacity(subscriptions.len());
        for (selection, start) in subscriptions {
            let mut client = Client::connect_until(server, timeout, Arc::clone(stop))?;
            client.subscribe(selection, *start)?;
            client.set_wait(WAIT)?;
            lanes.push(Lane {
                client,
                waiting_since: Instant::now(),
                pinged: false,
                wait: WAIT,
            });
        }
        Ok(ChannelLinks { lanes, turn: 0 })
    }

    /// The next packet: of channel `behind` (the one furthest behind)
    /// while it sent data within `stall`, else of whichever channel has
    /// one. `timeout` is the link timeout: a link quiet that long is asked
    /// if it is there, and dropped when quiet twice that long.
    pub(super) fn next(&mut self, behind: usize, stall: Duration, timeout: Duration) -> Read {
        if self.lanes[behind].waiting_since.elapsed() < stall {
            for (i, lane) in self.lanes.iter_mut().enumerate() {
                if i != behind {
                    lane.client.hold();
                    lane.waiting_since = Instant::now();
                }
            }
            return self.read(behind, WAIT, timeout);
        }
        for k in 0..self.lanes.len() {
            let i = (self.turn + k) % self.lanes.len();
            match self.read(i, SHORT, timeout) {
                Read::Quiet => {}
                got => {
                    self.turn = i + 1;
                    return got;
                }
            }
        }
        Read::Quiet
    }

    /// One packet of channel `i`, waiting at most `wait`.
    fn read(&mut self, i: usize, wait: Duration, timeout: Duration) -> Read {
        let lane = &mut self.lanes[i];
        if lane.wait != wait {
            if let Err(e) = lane.client.set_wait(wait) {
                return Read::Lost(e.to_string());
            }
            lane.wait = wait;
        }
        match lane.client.next_packet() {
            Ok(p) => {
                lane.waiting_since = Instant::now();
                lane.pinged = false;
                Read::Packet(i, p)
            }
            Err(e)
                if matches!(
                    e.kind(),
                    io::ErrorKind::WouldBlock | io::ErrorKind::TimedOut
                ) =>
            {
                let silent = lane.client.silent_for();
                if silent < timeout {
                    lane.pinged = false;
                } else if silent >= timeout * 2 {
                    return Read::Lost(format!("no answer for {:.0} s", silent.as_secs_f64()));
                } else if !lane.pinged {
                    lane.pinged = true;
                    if let Err(e) = lane.client.ping() {
                        return Read::Lost(e.to_string());
                    }
                }
                Read::Quiet
            }
            Err(e) => Read::Lost(e.to_string()),
        }
    }
}
