//! The DataLink sender: one thread per group that sends the spool's
//! records to the server in order, each acknowledged before the next, and
//! reconnects with backoff when the link fails. The archiver only ever
//! appends to the spool, so a slow or absent server never reaches it.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::report::{DatalinkHealth, LinkState};
use crate::sink::datalink::{DataLink, WriteError, fit_records};
use crate::sink::spool::Spool;
use crate::source::link::{BACKOFF_MAX, BACKOFF_START};

pub type SharedDatalink = Arc<Mutex<DatalinkHealth>>;

/// How long a closing sender goes on sending: systemd kills at 90 s, and
/// the processor drains for 5 s in parallel. What is left waits in the
/// spool for the next start.
const SEND_AT_CLOSE: Duration = Duration::from_secs(5);

/// Starts the sender. After `closing` is set it sends what is left while
/// the link holds, for at most [`SEND_AT_CLOSE`], then ends; the rest
/// waits in the spool for next time.
pub fn spawn(
    server: String,
    timeout: Duration,
    spool: Arc<Spool>,
    health: SharedDatalink,
    closing: Arc<AtomicBool>,
) -> JoinHandle<()> {
    std::thread::Builder::new()
        .name("huddle-datalink".into())
        .spawn(move || {
            Sender {
                server,
                timeout,
                spool,
                health,
            }
            .run(closing)
        })
        .expect("the DataLink thread starts")
}

struct Sender {
    server: String,
    timeout: Duration,
    spool: Arc<Spool>,
    health: SharedDatalink,
}

impl Sender {
    fn set_state(&self, state: LinkState) -> bool {
        let mut h = self.health.lock().unwrap();
        let changed = h.state != state;
        h.state = state;
        changed
    }

    fn run(self, closing: Arc<AtomicBool>) {
        let mut link: Option<DataLink> = None;
        let mut backoff = BACKOFF_START;
        let mut ever_up = false;
        let mut retry_at = Instant::now();
        // Records set aside here (refused by the server, or too large to
        // split), beside those the full spool dropped.
        let mut set_aside = 0u64;
        let mut refusing = false;
        let mut unreadable = false;
        let mut closing_since: Option<Instant> = None;
        loop {
            // Closing is set after the last records were spooled: looked
            // at first, the figures below include them.
            let closing_now = closing.load(Ordering::Acquire);
            let stats = self.spool.stats();
            {
                let mut h = self.health.lock().unwrap();
                h.spooled = stats.records;
                h.spool_bytes = stats.bytes;
                h.dropped_why = crate::report::DatalinkDropped {
                    refused: set_aside,
                    ..stats.lost
                };
                h.dropped = h.dropped_why.total();
            }
            // At shutdown, send for a bounded time: the rest waits in the
            // spool for the next start (a slow server must not hold SIGTERM).
            let out_of_time = closing_now
                && closing_since.get_or_insert_with(Instant::now).elapsed() >= SEND_AT_CLOSE;
            if closing_now && (stats.records == 0 || link.is_none() || out_of_time) {
                if stats.records > 0 {
                    tracing::warn!(server = %self.server, records = stats.records, "stopping with records not sent to DataLink: they wait in the spool for the next start");
                }
                return;
            }
            let Some((place, record)) = (match self.spool.peek(Duration::from_millis(200)) {
                Ok(p) => {
                    if std::mem::take(&mut unreadable) {
                        tracing::info!("the DataLink spool is read again");
                    }
                    p
                }
                Err(e) => {
                    if !std::mem::replace(&mut unreadable, true) {
                        tracing::error!(
                            "cannot read the DataLink spool: {e}; retrying every second"
                        );
                    }
                    if closing_now {
                        return;
                    }
                    std::thread::sleep(Duration::from_secs(1));
                    continue;
                }
            }) else {
                continue;
            };
            if link.is_none() {
                if Instant::now() < retry_at {
                    std::thread::sleep(Duration::from_millis(100));
                    continue;
                }
                match DataLink::connect_until(&self.server, self.timeout, Arc::clone(&closing)) {
                    Ok(mut l) => {
                        // Connected: at close it goes on sending for a while.
                        l.grace = SEND_AT_CLOSE;
                        if ever_up {
                            self.health.lock().unwrap().reconnects += 1;
                        }
                        ever_up = true;
                        self.set_state(LinkState::Up);
                        tracing::info!(server = %self.server, packet_size = l.packet_size, spooled = stats.records, "DataLink connected: sending");
                        backoff = BACKOFF_START;
                        link = Some(l);
                    }
                    Err(e) => {
                        if self.set_state(LinkState::Down) {
                            tracing::warn!(server = %self.server, "cannot reach the DataLink server: {e}; records wait in the spool ({} now), retrying every {BACKOFF_MAX:?} at most", stats.records);
                        }
                        retry_at = Instant::now() + backoff;
                        backoff = (backoff * 2).min(BACKOFF_MAX);
                        if closing_now {
                            return;
                        }
                        continue;
                    }
                }
            }
            let l = link.as_mut().expect("connected above");
            let parts = match fit_records(&record.bytes, l.packet_size) {
                Ok(p) => p,
                Err(why) => {
                    tracing::error!(channel = %record.id, "a record cannot be sent ({why}): dropped");
                    set_aside += 1;
                    self.spool.ack(place);
                    continue;
                }
            };
            let sent = parts
                .iter()
                .try_for_each(|(start, last, bytes)| l.write(&record.id, *start, *last, bytes));
            match sent {
                Ok(()) => {
                    self.spool.ack(place);
                    self.health.lock().unwrap().sent += 1;
                    refusing = false;
                }
                Err(WriteError::Refused(why)) => {
                    // Sent again it would be refused again, and nothing
                    // behind it would go: set aside, counted, and on.
                    if !std::mem::replace(&mut refusing, true) {
                        tracing::error!(server = %self.server, channel = %record.id, "the DataLink server refused a record ({why}); it is set aside (counted as dropped) and the link goes on");
                    }
                    set_aside += 1;
                    self.spool.ack(place);
                }
                Err(WriteError::Link(e)) => {
                    link = None;
                    self.set_state(LinkState::Down);
                    tracing::warn!(server = %self.server, "DataLink lost ({e}); records wait in the spool, reconnecting");
                    retry_at = Instant::now() + BACKOFF_START;
                }
            }
        }
    }
}
