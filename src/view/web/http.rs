//! The web view's HTTP server (hyper, HTTP/1.1), hardened for a logger on
//! a field LAN: GET and HEAD only, a fixed set of routes (no path from a
//! request reaches the file system), bounded connections, request heads
//! and connection lifetimes, a token where asked for, compared in
//! constant time. It answers from the snapshots the followers drew; it
//! never waits on the daemon, and the daemon never waits on it.

use std::collections::HashMap;
use std::convert::Infallible;
use std::net::IpAddr;
use std::pin::Pin;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::task::{Context, Poll};
use std::time::{Duration, Instant};

use bytes::Bytes;
use hyper::body::Frame;
use hyper::header::{self, HeaderValue};
use hyper::{Method, Request, Response, StatusCode};
use tokio::sync::{Semaphore, mpsc, oneshot, watch};

use super::site::{Site, Snapshot};
use super::{metrics, page};

/// Connections open at once, and from one peer (address); more are
/// closed as they come, but a peer's new connection takes the place of
/// its oldest still waiting for a request head. A browser holds two (the
/// event stream and a fetch), Prometheus one: slow requests cannot lock
/// out the others, nor a request from their own address (issue #39: 64
/// slow sockets took every slot of the view and of /metrics).
pub(crate) const MAX_CONNECTIONS: usize = 256;
pub(crate) const MAX_PER_PEER: usize = 8;
/// Event streams open at once (each holds a connection).
pub(crate) const MAX_STREAMS: usize = 16;
/// A request's head must arrive whole within this: a slow client (or a
/// slow-loris) is cut off, not waited for.
pub(crate) const HEAD_TIMEOUT: Duration = Duration::from_secs(5);
/// The largest request head read (request line and headers), bytes;
/// beyond it the answer is 431.
const MAX_HEAD: usize = 8192;
/// The longest URL answered; beyond it, 414.
pub(crate) const MAX_URI: usize = 2048;
/// No connection lives longer: a browser's event stream reconnects by
/// itself, and a client that stopped reading lets go of its slot.
const MAX_LIFE: Duration = Duration::from_secs(300);
/// A comment on an idle event stream this often keeps proxies from
/// closing it.
const KEEPALIVE: Duration = Duration::from_secs(15);
/// Files served (history, spectra) go out in pieces of this size.
const CHUNK: usize = 64 << 10;

/// What every connection shares: the sites' snapshots and the rules.
pub(crate) struct Shared {
    pub sites: Vec<(Site, watch::Receiver<Arc<Snapshot>>)>,
    /// Where the server listens: a loopback view answers for loopback
    /// names only.
    pub bound: std::net::SocketAddr,
    /// Ticks whenever any site changes (the index's event stream).
    pub any: watch::Receiver<u64>,
    pub token: Option<String>,
    pub started: Instant,
    pub streams: Arc<Semaphore>,
    /// Connections closed at once because all slots were taken.
    pub refused: AtomicU64,
}

/// A response body: whole, or pieces from a task (a file, an event
/// stream), bounded by its channel.
pub(crate) enum Body {
    Full(Option<Bytes>),
    Stream(mpsc::Receiver<Bytes>),
}

impl hyper::body::Body for Body {
    type Data = Bytes;
    type Error = Infallible;

    fn poll_frame(
        self: Pin<&mut Self>,
        cx: &mut Context<'_>,
    ) -> Poll<Option<Result<Frame<Bytes>, Infallible>>> {
        match self.get_mut() {
            Body::Full(b) => Poll::Ready(b.take().map(|b| Ok(Frame::data(b)))),
            Body::Stream(rx) => rx.poll_recv(cx).map(|o| o.map(|b| Ok(Frame::data(b)))),
        }
    }
}

/// Accepts connections until `stop` turns true.
pub(crate) async fn serve(
    listener: tokio::net::TcpListener,
    shared: Arc<Shared>,
    mut stop: watch::Receiver<bool>,
) {
    let slots = Arc::new(Semaphore::new(MAX_CONNECTIONS));
    let peers: Arc<std::sync::Mutex<Peers>> = Arc::default();
    loop {
        let (stream, peer) = tokio::select! {
            accepted = listener.accept() => match accepted {
                Ok((stream, peer)) => (stream, peer.ip()),
                // Out of descriptors and the like: wait, rather than spin.
                Err(e) => {
                    tracing::warn!("web view: cannot accept a connection: {e}");
                    tokio::time::sleep(Duration::from_millis(100)).await;
                    continue;
                }
            },
            _ = stop.changed() => return,
        };
        let Some(mut peer_slot) = PeerSlot::take(&peers, peer, &shared.refused) else {
            shared.refused.fetch_add(1, Ordering::Relaxed);
            drop(stream);
            continue;
        };
        let Ok(slot) = Arc::clone(&slots).try_acquire_owned() else {
            shared.refused.fetch_add(1, Ordering::Relaxed);
            drop(stream);
            continue;
        };
        let shared = Arc::clone(&shared);
        tokio::spawn(async move {
            let headed = Arc::clone(&peer_slot.headed);
            let cut = peer_slot.cut.take();
            let _slot = (slot, peer_slot);
            let service = hyper::service::service_fn(move |req| {
                headed.store(true, Ordering::Relaxed);
                let shared = Arc::clone(&shared);
                async move { Ok::<_, Infallible>(answer(&shared, &req)) }
            });
            let conn = hyper::server::conn::http1::Builder::new()
                .timer(hyper_util::rt::TokioTimer::new())
                .header_read_timeout(HEAD_TIMEOUT)
                .max_buf_size(MAX_HEAD.max(8192) * 2)
                .max_header_size(MAX_HEAD)
                .max_headers(64)
                .keep_alive(false)
                .serve_connection(hyper_util::rt::TokioIo::new(stream), service);
            let cut = async move {
                match cut {
                    Some(rx) => {
                        let _ = rx.await;
                    }
                    None => std::future::pending().await,
                }
            };
            tokio::select! {
                _ = tokio::time::timeout(MAX_LIFE, conn) => {}
                _ = cut => {}
            }
        });
    }
}

/// Each peer's connections, oldest first: an id, whether its request head
/// has come (a slow-loris's never does), and how to cut it.
#[derive(Default)]
pub(crate) struct Peers {
    next: u64,
    open: HashMap<IpAddr, Vec<Open>>,
}

/// A connection of a peer's: its id, whether its head came, its cut.
type Open = (u64, Arc<AtomicBool>, Option<oneshot::Sender<()>>);

/// One of a peer's connection slots, given back when dropped; `cut`
/// fires when a newer connection of the peer took its place.
struct PeerSlot {
    peers: Arc<std::sync::Mutex<Peers>>,
    peer: IpAddr,
    id: u64,
    headed: Arc<AtomicBool>,
    cut: Option<oneshot::Receiver<()>>,
}

impl PeerSlot {
    /// A slot of `peer`'s: while it holds fewer than [`MAX_PER_PEER`], or
    /// in place of its oldest connection still waiting for a request head
    /// (so slow sockets cannot keep a peer's honest request out, even one
    /// from the same address, which is counted in `refused`); None when
    /// all of its are answering.
    fn take(
        peers: &Arc<std::sync::Mutex<Peers>>,
        peer: IpAddr,
        refused: &AtomicU64,
    ) -> Option<Self> {
        let mut all = peers.lock().unwrap_or_else(|e| e.into_inner());
        all.next += 1;
        let id = all.next;
        let held = all.open.entry(peer).or_default();
        if held.len() >= MAX_PER_PEER {
            let slow = held
                .iter()
                .position(|(_, headed, _)| !headed.load(Ordering::Relaxed))?;
            let (_, _, cut) = held.remove(slow);
            if let Some(cut) = cut {
                let _ = cut.send(());
            }
            refused.fetch_add(1, Ordering::Relaxed);
        }
        let (tx, rx) = oneshot::channel();
        let headed = Arc::new(AtomicBool::new(false));
        held.push((id, Arc::clone(&headed), Some(tx)));
        Some(Self {
            peers: Arc::clone(peers),
            peer,
            id,
            headed,
            cut: Some(rx),
        })
    }
}

impl Drop for PeerSlot {
    fn drop(&mut self) {
        let mut all = self.peers.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(held) = all.open.get_mut(&self.peer) {
            held.retain(|(id, _, _)| *id != self.id);
            if held.is_empty() {
                all.open.remove(&self.peer);
            }
        }
    }
}

/// Whether a request's `Host` names this view: any, where a token guards
/// it; else, for a view on loopback, a loopback name or the bound address
/// (a page of another site that a DNS answer points at 127.0.0.1 names
/// its own host: DNS rebinding).
fn host_allowed(shared: &Shared, req: &Request<hyper::body::Incoming>) -> bool {
    if shared.token.is_some() || !shared.bound.ip().is_loopback() {
        return true;
    }
    let Some(host) = req
        .headers()
        .get(header::HOST)
        .and_then(|h| h.to_str().ok())
    else {
        return false;
    };
    // "name", "name:port", "[v6]", "[v6]:port".
    let name = match host.strip_prefix('[') {
        Some(rest) => rest.split(']').next().unwrap_or(""),
        None => host.rsplit_once(':').map_or(host, |(h, _)| h),
    };
    name.eq_ignore_ascii_case("localhost")
        || name
            .parse::<IpAddr>()
            .is_ok_and(|ip| ip.is_loopback() || ip == shared.bound.ip())
}

/// The answer to one request.
fn answer(shared: &Shared, req: &Request<hyper::body::Incoming>) -> Response<Body> {
    if !host_allowed(shared, req) {
        return plain(
            StatusCode::MISDIRECTED_REQUEST,
            "this view answers for localhost only (the Host header names another): give daemon.http_token to serve it by another name\n",
        );
    }
    if req.method() != Method::GET && req.method() != Method::HEAD {
        let mut r = plain(StatusCode::METHOD_NOT_ALLOWED, "only GET and HEAD\n");
        r.headers_mut()
            .insert(header::ALLOW, HeaderValue::from_static("GET, HEAD"));
        return r;
    }
    let uri = req.uri();
    if uri.to_string().len() > MAX_URI {
        return plain(StatusCode::URI_TOO_LONG, "the URL is too long\n");
    }
    // The page's script and style: fixed text, no data, so no token (a
    // browser sends none for them).
    match uri.path() {
        "/app.js" => {
            return typed(
                page::SCRIPT.to_string().into(),
                "text/javascript; charset=utf-8",
            );
        }
        "/app.css" => return typed(page::STYLE.to_string().into(), "text/css; charset=utf-8"),
        _ => {}
    }
    let query = uri.query().unwrap_or("");
    if let Some(want) = &shared.token {
        if !authorized(req, query, want) {
            let mut r = plain(
                StatusCode::UNAUTHORIZED,
                "a token is needed: the header `Authorization: Bearer <daemon.http_token>`, or ?token=<daemon.http_token> in the URL\n",
            );
            r.headers_mut()
                .insert(header::WWW_AUTHENTICATE, HeaderValue::from_static("Bearer"));
            return r;
        }
    }
    // A token given in the URL goes on with every link of the page: the
    // configured one, never the request's own text (which would put what
    // a link says into the page).
    let q = match &shared.token {
        Some(want) if query.split('&').any(|p| p == format!("token={want}")) => {
            format!("?token={want}")
        }
        _ => String::new(),
    };
    let path = uri.path();
    if path == "/metrics" {
        let snaps: Vec<Arc<Snapshot>> = shared
            .sites
            .iter()
            .map(|(_, rx)| rx.borrow().clone())
            .collect();
        let groups: Vec<&[metrics::Sample]> = snaps.iter().map(|s| s.metrics.as_slice()).collect();
        let text = metrics::text(
            &groups,
            &[
                (
                    "huddle_uptime_seconds",
                    shared.started.elapsed().as_secs_f64(),
                ),
                (
                    "huddle_web_refused_connections_total",
                    shared.refused.load(Ordering::Relaxed) as f64,
                ),
            ],
        );
        return typed(text.into(), "text/plain; version=0.0.4; charset=utf-8");
    }
    if let [(site, rx)] = shared.sites.as_slice() {
        return site_answer(shared, site, rx, path, "/", &q);
    }
    match path {
        "/" => {
            let live = index(shared, &q);
            let nav = format!("<a href=\"/metrics{q}\">metrics</a>");
            html(page::frame("huddle", &nav, &live))
        }
        "/part" => html(index(shared, &q)),
        "/events" => events(shared, shared.any.clone()),
        _ => {
            let Some(rest) = path.strip_prefix("/g/") else {
                return not_found();
            };
            let (name, tail) = rest.split_once('/').unwrap_or((rest, ""));
            let Some((site, rx)) = shared.sites.iter().find(|(s, _)| s.name == name) else {
                return not_found();
            };
            if !rest.contains('/') {
                let mut r = plain(StatusCode::PERMANENT_REDIRECT, "");
                let to = format!("/g/{}/{q}", site.name);
                if let Ok(v) = HeaderValue::from_str(&to) {
                    r.headers_mut().insert(header::LOCATION, v);
                }
                return r;
            }
            let base = format!("/g/{}/", site.name);
            site_answer(shared, site, rx, &format!("/{tail}"), &base, &q)
        }
    }
}

/// One site's routes; `path` below its `base`.
fn site_answer(
    shared: &Shared,
    site: &Site,
    rx: &watch::Receiver<Arc<Snapshot>>,
    path: &str,
    base: &str,
    q: &str,
) -> Response<Body> {
    let snap = rx.borrow().clone();
    let nav = format!(
        "<a href=\"{base}{q}\">spectra</a><a href=\"{base}history{q}\">history</a><a href=\"{base}api/latest.json{q}\">latest.json</a><a href=\"{base}api/history.jsonl{q}\">history.jsonl</a><a href=\"{base}api/spectra.csv{q}\">spectra.csv</a><a href=\"/metrics{q}\">metrics</a>{}",
        if base == "/" {
            String::new()
        } else {
            format!("<a href=\"/{q}\">all groups</a>")
        }
    );
    match path {
        "/" => html(page::frame(
            &format!("huddle: {}", site.name),
            &nav,
            &snap.main,
        )),
        "/part" => html(snap.main.clone()),
        "/history" => html(page::frame(
            &format!("huddle: {}, history", site.name),
            &nav,
            &snap.history,
        )),
        "/history/part" => html(snap.history.clone()),
        "/events" => events(shared, rx.clone()),
        "/api/latest.json" if !snap.latest_json.is_empty() => {
            typed(snap.latest_json.clone().into(), "application/json")
        }
        "/api/history.jsonl" => file(
            site,
            crate::report::history::HISTORY_FILE,
            "application/x-ndjson",
        ),
        "/api/spectra.csv" => file(site, crate::sink::outputs::SPECTRA_FILE, "text/csv"),
        _ => not_found(),
    }
}

fn index(shared: &Shared, q: &str) -> String {
    let snaps: Vec<(String, Arc<Snapshot>)> = shared
        .sites
        .iter()
        .map(|(s, rx)| (s.name.clone(), rx.borrow().clone()))
        .collect();
    let groups: Vec<(String, Option<&serde_json::Value>)> = snaps
        .iter()
        .map(|(n, s)| (n.clone(), s.record.as_ref()))
        .collect();
    page::index(&groups, q)
}

/// Whether the request carries the token, as a bearer header or a query
/// parameter.
fn authorized(req: &Request<hyper::body::Incoming>, query: &str, want: &str) -> bool {
    let header = req
        .headers()
        .get(header::AUTHORIZATION)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.strip_prefix("Bearer "));
    let param = query.split('&').find_map(|p| p.strip_prefix("token="));
    header.is_some_and(|t| same(t.as_bytes(), want.as_bytes()))
        | param.is_some_and(|t| same(t.as_bytes(), want.as_bytes()))
}

/// `given == want` in a time that depends on `want`'s length only, not on
/// where they differ: a token cannot be guessed a byte at a time.
pub(crate) fn same(given: &[u8], want: &[u8]) -> bool {
    let mut diff = given.len() ^ want.len();
    for (i, w) in want.iter().enumerate() {
        diff |= usize::from(given.get(i).copied().unwrap_or(0) ^ w);
    }
    std::hint::black_box(diff) == 0
}

/// An event stream: an event at once and at each change. A client too
/// slow to take one misses it (it fetches the newest state at the next).
fn events<T: Send + Sync + 'static>(shared: &Shared, mut rx: watch::Receiver<T>) -> Response<Body> {
    let Ok(slot) = Arc::clone(&shared.streams).try_acquire_owned() else {
        return plain(
            StatusCode::SERVICE_UNAVAILABLE,
            "too many live pages open\n",
        );
    };
    // What was is seen: the first event says "load" once, the next ones
    // come with changes.
    rx.borrow_and_update();
    let (tx, body) = mpsc::channel(4);
    tokio::spawn(async move {
        let _slot = slot;
        let _ = tx.try_send(Bytes::from_static(b"retry: 2000\n\ndata: 0\n\n"));
        let mut n = 0u64;
        loop {
            tokio::select! {
                changed = rx.changed() => {
                    if changed.is_err() {
                        return;
                    }
                    n += 1;
                    if let Err(mpsc::error::TrySendError::Closed(_)) =
                        tx.try_send(Bytes::from(format!("data: {n}\n\n")))
                    {
                        return;
                    }
                }
                _ = tokio::time::sleep(KEEPALIVE) => {
                    let _ = tx.try_send(Bytes::from_static(b": still here\n\n"));
                }
                _ = tx.closed() => return,
            }
        }
    });
    let mut r = typed(Body::Stream(body), "text/event-stream");
    r.headers_mut()
        .insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
    r
}

/// A file of the site's directory (one of the fixed names), streamed.
fn file(site: &Site, name: &str, kind: &'static str) -> Response<Body> {
    let path = site.dir.join(name);
    // A regular file only, not through a symlink, never waiting on a FIFO.
    let Ok(f) = crate::view::files::open_regular(&path) else {
        return plain(StatusCode::NOT_FOUND, &format!("no {name} yet\n"));
    };
    let (tx, body) = mpsc::channel(2);
    tokio::spawn(async move {
        use tokio::io::AsyncReadExt;
        let mut f = tokio::fs::File::from_std(f);
        loop {
            let mut chunk = vec![0u8; CHUNK];
            match f.read(&mut chunk).await {
                Ok(0) | Err(_) => return,
                Ok(n) => {
                    chunk.truncate(n);
                    if tx.send(Bytes::from(chunk)).await.is_err() {
                        return;
                    }
                }
            }
        }
    });
    typed(Body::Stream(body), kind)
}

fn html(text: String) -> Response<Body> {
    typed(text.into(), "text/html; charset=utf-8")
}

impl From<String> for Body {
    fn from(s: String) -> Body {
        Body::Full(Some(Bytes::from(s)))
    }
}

fn not_found() -> Response<Body> {
    plain(StatusCode::NOT_FOUND, "not found\n")
}

fn plain(status: StatusCode, text: &str) -> Response<Body> {
    let mut r = typed(text.to_string().into(), "text/plain; charset=utf-8");
    *r.status_mut() = status;
    r
}

/// A response with the headers every answer has: its type, no caching,
/// and a policy that lets the page load nothing from elsewhere.
fn typed(body: Body, kind: &'static str) -> Response<Body> {
    let mut r = Response::new(body);
    let h = r.headers_mut();
    h.insert(header::CONTENT_TYPE, HeaderValue::from_static(kind));
    h.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
    h.insert(
        "x-content-type-options",
        HeaderValue::from_static("nosniff"),
    );
    h.insert("referrer-policy", HeaderValue::from_static("no-referrer"));
    h.insert(
        "content-security-policy",
        HeaderValue::from_static(
            "default-src 'none'; script-src 'self'; style-src 'self'; connect-src 'self'; img-src 'self' data:; base-uri 'none'; form-action 'none'; frame-ancestors 'none'",
        ),
    );
    r
}

#[cfg(test)]
mod tests {
    use super::same;

    #[test]
    fn tokens_are_equal_only_when_the_same() {
        assert!(same(b"0123456789abcdef", b"0123456789abcdef"));
        for given in [
            &b"0123456789abcdeF"[..],
            b"0123456789abcde",
            b"0123456789abcdef0",
            b"",
        ] {
            assert!(!same(given, b"0123456789abcdef"), "{given:?}");
        }
    }
}
