//! The live web view and `/metrics` (`[daemon] http`, `huddle serve`):
//! what a field engineer opens at the pier, and what Prometheus scrapes.
//!
//! Like every view it reads the outputs, never the pipeline: a follower
//! thread watches each group's output directory (latest.json, estimates,
//! spectra, history) and draws a snapshot at each change; a server thread
//! of its own, with its own runtime, answers from the newest snapshots.
//! So the daemon never waits on a browser, a slow or hostile client costs
//! only its own connection, and a failing web view leaves acquisition and
//! estimation untouched.

mod http;
mod metrics;
mod page;
mod site;

use std::net::SocketAddr;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use tokio::sync::{Semaphore, watch};

pub use site::Site;

use crate::error::{Error, Result};

/// How often the followers look at the files: the page changes within
/// this, plus the drawing, of a new record.
const POLL: Duration = Duration::from_millis(250);

/// How long a site whose drawing failed rests before it is tried again.
const REST: Duration = Duration::from_secs(60);

/// A running web view; [`WebView::stop`] ends it.
pub struct WebView {
    /// Where it listens (the port given, or the one the system chose for
    /// port 0).
    pub addr: SocketAddr,
    stop: Arc<AtomicBool>,
    stop_server: watch::Sender<bool>,
    threads: Vec<std::thread::JoinHandle<()>>,
}

/// Whether an address may be served without a token: loopback only.
fn needs_token(addr: &SocketAddr) -> bool {
    !addr.ip().is_loopback()
}

/// A site's name in URLs, from its directory's.
pub fn site_name(dir: &std::path::Path) -> String {
    url_name(
        &std::fs::canonicalize(dir)
            .unwrap_or_else(|_| dir.to_path_buf())
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default(),
    )
}

/// A name as a URL's path carries it as it is: letters, digits, '_' and
/// '-', anything else '_'.
fn url_name(name: &str) -> String {
    let name: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if name.is_empty() {
        "huddle".into()
    } else {
        name
    }
}

/// Binds `addr` and starts serving `sites` (one page, or an index and a
/// page per site). A non-loopback address needs a token.
pub fn start(addr: SocketAddr, token: Option<String>, sites: Vec<Site>) -> Result<WebView> {
    if needs_token(&addr) && token.is_none() {
        return Err(Error::Usage(format!(
            "{addr} is not loopback: give a token (daemon.http_token, serve --token), or serve on 127.0.0.1 and reach it through `ssh -L {p}:localhost:{p} logger`",
            p = addr.port()
        )));
    }
    if let Some(t) = &token {
        if !crate::config::token_allowed(t) {
            return Err(Error::Usage(format!(
                "the web token is not allowed: give {} or more letters, digits, '.', '_', '~' or '-', e.g. from `openssl rand -hex 16`",
                crate::config::MIN_TOKEN_LEN
            )));
        }
    }
    let listener = std::net::TcpListener::bind(addr)
        .and_then(|l| l.set_nonblocking(true).map(|_| l))
        .map_err(|e| {
            Error::Usage(format!(
                "cannot serve the web view on {addr}: {e}; is another program on that port? Choose another with daemon.http or --http"
            ))
        })?;
    let addr = listener.local_addr().unwrap_or(addr);
    let stop = Arc::new(AtomicBool::new(false));
    let (any_tx, any) = watch::channel(0u64);
    let mut followers = Vec::new();
    let mut served = Vec::new();
    // The first snapshots are drawn before anything is served: no request
    // finds a page not drawn yet.
    let now = crate::source::link::now_ns();
    let mut names: Vec<String> = Vec::new();
    for mut s in sites {
        // Names in URLs are unique: a second "lab" is "lab-2".
        s.name = url_name(&s.name);
        if names.contains(&s.name) {
            let base = s.name.clone();
            s.name = (2..)
                .map(|i| format!("{base}-{i}"))
                .find(|n| !names.contains(n))
                .unwrap_or(base);
        }
        names.push(s.name.clone());
        let mut f = site::Follower::new(s.clone());
        let first = match f.poll(now) {
            Some(site::Found::Changed(s) | site::Found::Older(s)) => s,
            None => site::Snapshot::default(),
        };
        let (tx, rx) = watch::channel(Arc::new(first));
        followers.push((f, tx, None));
        served.push((s, rx));
    }
    let follow = {
        let stop = Arc::clone(&stop);
        std::thread::Builder::new()
            .name("huddle-web-follow".into())
            .spawn(move || {
                while !stop.load(Ordering::Relaxed) {
                    let now = crate::source::link::now_ns();
                    for (f, tx, resting) in &mut followers {
                        // A file that trips the drawing costs only its
                        // snapshot: the last one is served on (its age
                        // counting on to STALE), and it is tried again in
                        // a minute.
                        if resting.is_some_and(|t: Instant| t.elapsed() < REST) {
                            continue;
                        }
                        let polled = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                            f.poll(now)
                        }));
                        *resting = None;
                        let polled = polled.unwrap_or_else(|_| {
                            tracing::error!(site = %f.site.name, "web view: drawing the page failed; the last one is served, and it is tried again in a minute");
                            *resting = Some(Instant::now());
                            None
                        });
                        match polled {
                            Some(site::Found::Changed(s)) => {
                                tx.send_replace(Arc::new(s));
                                any_tx.send_modify(|n| *n += 1);
                            }
                            // Served from now on, without a change event.
                            Some(site::Found::Older(s)) => {
                                tx.send_if_modified(|old| {
                                    *old = Arc::new(s);
                                    false
                                });
                            }
                            None => {}
                        }
                    }
                    std::thread::sleep(POLL);
                }
            })
            .map_err(|e| Error::Invalid(format!("cannot start the web view: {e}")))?
    };
    let shared = Arc::new(http::Shared {
        sites: served,
        any,
        bound: addr,
        token,
        started: Instant::now(),
        streams: Arc::new(Semaphore::new(http::MAX_STREAMS)),
        refused: Default::default(),
    });
    let (stop_server, stop_rx) = watch::channel(false);
    let server = std::thread::Builder::new()
        .name("huddle-web".into())
        .spawn(move || {
            let runtime = match tokio::runtime::Builder::new_current_thread()
                .enable_all()
                .build()
            {
                Ok(r) => r,
                Err(e) => {
                    tracing::error!("web view: cannot start its runtime: {e}; running without it");
                    return;
                }
            };
            runtime.block_on(async move {
                match tokio::net::TcpListener::from_std(listener) {
                    Ok(l) => http::serve(l, shared, stop_rx).await,
                    Err(e) => tracing::error!("web view: {e}; running without it"),
                }
            });
        })
        .map_err(|e| Error::Invalid(format!("cannot start the web view: {e}")))?;
    Ok(WebView {
        addr,
        stop,
        stop_server,
        threads: vec![follow, server],
    })
}

impl WebView {
    /// Stops serving and joins the threads (open event streams are cut).
    pub fn stop(self) {
        self.stop.store(true, Ordering::Relaxed);
        let _ = self.stop_server.send(true);
        for t in self.threads {
            let _ = t.join();
        }
    }
}
