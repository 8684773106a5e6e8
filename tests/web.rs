//! The web view and /metrics (issue #26) through the real binary: `huddle
//! serve` over a replay's outputs, and `huddle run` with `daemon.http`
//! fed by pty boards; hostile requests; a real browser where Debian's
//! chromium and chromedriver are installed (skipped, and saying so,
//! without them).

#[path = "integration/common/mod.rs"]
mod common;

use std::io::{Read, Write};
use std::net::TcpStream;
use std::path::Path;
use std::time::{Duration, Instant};

use common::browser::Browser;
use common::daemon::*;
use common::http::*;
use common::*;
use serde_json::Value;

/// A replay's outputs of three simulated accelerometer boards, and its
/// last record.
fn replayed(tmp: &Path) -> (std::path::PathBuf, Value) {
    let scenario = format!("{SCENARIO}{}", accelerometers().concat());
    let fixture = simulate(&tmp.join("sim"), &scenario);
    let out = tmp.join("out");
    let (_, records) = replay(&fixture, &out);
    (out, records.last().unwrap().clone())
}

/// `huddle serve` on a port of its choosing over [`replayed`]'s outputs.
fn replayed_and_served(tmp: &Path) -> (Served, std::path::PathBuf, Value) {
    let (out, record) = replayed(tmp);
    let s = serve(&[out.to_str().unwrap(), "--http", "127.0.0.1:0"]);
    (s, out, record)
}

#[test]
fn the_page_shows_every_sensor_and_board_and_the_files_are_the_outputs() {
    let tmp = tempfile::tempdir().unwrap();
    let (s, out, _) = replayed_and_served(tmp.path());
    let page = get(&s.addr, "/");
    assert_eq!(page.status, 200);
    let html = page.text();
    for sensor in ["s1", "s2", "s3"] {
        assert!(
            html.contains(&format!("id=\"sensor-{sensor}\"")),
            "{sensor}'s card"
        );
        assert!(
            html.contains(&format!("data-sensor=\"{sensor}\"")),
            "{sensor}'s board"
        );
    }
    // Each sensor's plot, against frequency and against period, drawn
    // with NLNM and NHNM (the unit is m/s^2), and the relative response.
    assert_eq!(html.matches("<svg").count(), 6, "two plots a sensor");
    assert!(html.contains("NLNM"), "the noise models");
    assert!(html.contains("id=\"relative\""), "the relative response");
    // Offline: nothing is loaded from elsewhere, and the policy says so.
    for from_elsewhere in ["src=\"http", "href=\"http", "@import", "url(http"] {
        assert!(!html.contains(from_elsewhere), "{from_elsewhere}");
    }
    assert!(
        page.header("content-security-policy")
            .is_some_and(|p| p.starts_with("default-src 'none'"))
    );
    // The files, as on disk.
    for (path, file) in [
        ("/api/spectra.csv", "spectra.csv"),
        ("/api/history.jsonl", "noise-history.jsonl"),
    ] {
        let a = get(&s.addr, path);
        assert_eq!(a.status, 200, "{path}");
        assert_eq!(a.body, std::fs::read(out.join(file)).unwrap(), "{path}");
    }
    let last = std::fs::read_to_string(out.join("estimates.jsonl")).unwrap();
    let last: Value = serde_json::from_str(last.lines().last().unwrap()).unwrap();
    let latest: Value = serde_json::from_slice(&get(&s.addr, "/api/latest.json").body).unwrap();
    assert_eq!(latest, last);
    assert_eq!(get(&s.addr, "/history").status, 200);
    assert!(get(&s.addr, "/history/part").text().contains("<svg"));
}

/// Every band's PSD and every method's floor and SNR in /metrics equal
/// the record's, read back by a strict parser; counters end in _total and
/// every family has its TYPE.
#[test]
fn metrics_equal_the_latest_record() {
    let tmp = tempfile::tempdir().unwrap();
    let (s, _, record) = replayed_and_served(tmp.path());
    let m = get(&s.addr, "/metrics");
    assert_eq!(m.status, 200);
    assert!(
        m.header("content-type")
            .unwrap()
            .starts_with("text/plain; version=0.0.4")
    );
    let (samples, types) = parse_metrics(&m.text());
    let find = |name: &str, want: &[(&str, &str)]| -> Option<f64> {
        samples
            .iter()
            .find(|(n, l, _)| {
                n == name
                    && want
                        .iter()
                        .all(|(k, v)| l.iter().any(|(a, b)| a == k && b == v))
            })
            .map(|s| s.2)
    };
    let mut compared = 0;
    for c in record["channels"].as_array().unwrap() {
        let id = c["id"].as_str().unwrap();
        for b in c["bands"].as_array().unwrap() {
            let band = format!("{}-{}", b["band_hz"][0], b["band_hz"][1]);
            let at = [("id", id), ("band_hz", band.as_str())];
            assert_eq!(find("huddle_band_psd_decibels", &at), b["psd_db"].as_f64());
            for method in ["multi_axis", "three_channel_rotated", "three_channel"] {
                let with = [at[0], at[1], ("method", method)];
                for (metric, key) in [
                    ("huddle_band_noise_decibels", "noise_db"),
                    ("huddle_band_noise_rms", "noise_rms"),
                    ("huddle_band_snr_decibels", "snr_db"),
                ] {
                    assert_eq!(
                        find(metric, &with),
                        b[method][key].as_f64(),
                        "{metric} {id} {band} {method}"
                    );
                    compared += 1;
                }
            }
        }
    }
    assert!(compared >= 9 * 9, "{compared}");
    assert_eq!(find("huddle_segments", &[]), record["segments"].as_f64());
    assert_eq!(find("huddle_provisional", &[]), Some(0.0));
    assert_eq!(
        find(
            "huddle_stream_total",
            &[("sensor", "s2"), ("counter", "frames")]
        ),
        record["health"][1]["stream"]["frames"].as_f64()
    );
    assert!(find("huddle_uptime_seconds", &[]).is_some_and(|u| u > 0.0));
    for (name, _, _) in &samples {
        let kind = types.iter().find(|(n, _)| n == name).map(|t| t.1.as_str());
        assert!(kind.is_some(), "{name} has no TYPE");
        assert_eq!(kind == Some("counter"), name.ends_with("_total"), "{name}");
    }
    // And by an independent parser, where Python has prometheus_client.
    let script = "import sys\nfrom prometheus_client.parser import text_string_to_metric_families as f\nn=sum(len(x.samples) for x in f(sys.stdin.read()))\nprint(n)";
    match std::process::Command::new("python3")
        .args(["-c", script])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
    {
        Ok(mut py) => {
            py.stdin.take().unwrap().write_all(&m.body).unwrap();
            let o = py.wait_with_output().unwrap();
            if o.status.success() {
                let n: usize = stdout(&o).trim().parse().unwrap();
                assert_eq!(n, samples.len(), "prometheus_client reads every sample");
            } else if stderr(&o).contains("No module named") {
                eprintln!(
                    "skipped: prometheus_client is not installed (pip install prometheus_client)"
                );
            } else {
                panic!("prometheus_client refused /metrics: {}", stderr(&o));
            }
        }
        Err(_) => eprintln!("skipped: no python3 for prometheus_client"),
    }
}

/// Hostile requests are refused, each costing only itself: the server
/// answers the next request, in bounded memory.
#[test]
fn hostile_requests_are_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let (s, _, _) = replayed_and_served(tmp.path());
    std::fs::write(tmp.path().join("secret"), "not for the web").unwrap();
    let rss_before = rss_kb(s.child.id());
    assert_eq!(
        raw(
            &s.addr,
            b"POST / HTTP/1.1\r\nHost: localhost\r\nContent-Length: 3\r\n\r\nabc"
        )
        .status,
        405
    );
    for path in [
        "/../secret",
        "/api/../../secret",
        "/api/..%2f..%2fsecret",
        "/%2e%2e/secret",
        "//secret",
        "/api/",
        "/api/spectra.csv/../../secret",
    ] {
        let a = raw(
            &s.addr,
            format!("GET {path} HTTP/1.1\r\nHost: localhost\r\n\r\n").as_bytes(),
        );
        assert_eq!(a.status, 404, "{path}");
        assert!(!a.text().contains("not for the web"), "{path}");
    }
    // What a URL says is never put into the page.
    let reflected = get(&s.addr, "/?token=%22%3E%3Cscript%3Ealert(1)%3C/script%3E");
    assert_eq!(reflected.status, 200);
    assert!(!reflected.text().contains("alert(1)") && !reflected.text().contains("%3Cscript"));
    let long = format!("/{}", "a".repeat(4000));
    assert_eq!(get(&s.addr, &long).status, 414);
    let huge = format!("X-Big: {}", "b".repeat(20_000));
    assert_eq!(get_with(&s.addr, "/", &[&huge]).status, 431);
    // A slow-loris: a head that never ends is cut off.
    let mut slow = TcpStream::connect(&s.addr).unwrap();
    slow.write_all(b"GET / HTTP/1.1\r\nHost: localhost\r\n")
        .unwrap();
    slow.set_read_timeout(Some(Duration::from_secs(15)))
        .unwrap();
    let t = Instant::now();
    let mut buf = [0u8; 256];
    let _ = slow.write_all(b"X-Slow: 1\r\n");
    let n = slow.read(&mut buf).unwrap_or(0);
    let took = t.elapsed();
    assert!(took < Duration::from_secs(8), "cut off after {took:?}");
    let answer = String::from_utf8_lossy(&buf[..n]);
    assert!(n == 0 || answer.starts_with("HTTP/1.1 408"), "{answer}");
    // Hundreds of idle connections: the ones past the limit are closed at
    // once, the rest when their head is late; then a page is served.
    let idle: Vec<TcpStream> = (0..400)
        .filter_map(|_| TcpStream::connect(&s.addr).ok())
        .collect();
    assert!(idle.len() > 64, "{}", idle.len());
    std::thread::sleep(Duration::from_secs(6));
    let page = get(&s.addr, "/");
    assert_eq!(page.status, 200);
    let metrics = get(&s.addr, "/metrics").text();
    let refused = metrics
        .lines()
        .find_map(|l| l.strip_prefix("huddle_web_refused_connections_total "))
        .and_then(|v| v.parse::<f64>().ok())
        .unwrap();
    assert!(refused >= (idle.len() - 64) as f64, "refused {refused}");
    drop(idle);
    let grown = rss_kb(s.child.id()).saturating_sub(rss_before);
    assert!(grown < 20_000, "RSS grew by {grown} kB");
}

fn rss_kb(pid: u32) -> u64 {
    std::fs::read_to_string(format!("/proc/{pid}/status"))
        .unwrap()
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.split_whitespace().next()?.parse().ok())
        .unwrap()
}

/// Beyond loopback a token is needed: at start, and then in every
/// request, as a bearer header or ?token=, which the page's links keep.
#[test]
fn a_public_address_needs_a_token() {
    let tmp = tempfile::tempdir().unwrap();
    let (out, _) = replayed(tmp.path());
    let dir = out.to_str().unwrap();
    let o = huddle(&["serve", dir, "--http", "0.0.0.0:0"]);
    assert_eq!(o.status.code(), Some(64), "{}", stderr(&o));
    assert!(stderr(&o).contains("not loopback"), "{}", stderr(&o));
    let o = huddle(&["serve", dir, "--http", "0.0.0.0:0", "--token", "short"]);
    assert_eq!(o.status.code(), Some(64), "{}", stderr(&o));
    let token = "0123456789abcdef0123";
    let s = serve(&[dir, "--http", "0.0.0.0:0", "--token", token]);
    let port = s.addr.rsplit_once(':').unwrap().1;
    let addr = format!("127.0.0.1:{port}");
    for path in ["/", "/metrics", "/api/latest.json", "/events"] {
        let a = get(&addr, path);
        assert_eq!(a.status, 401, "{path}");
        assert_eq!(a.header("www-authenticate"), Some("Bearer"));
    }
    let wrong = "0123456789abcdef0124";
    assert_eq!(get(&addr, &format!("/?token={wrong}")).status, 401);
    assert_eq!(
        get_with(
            &addr,
            "/metrics",
            &[&format!("Authorization: Bearer {wrong}")]
        )
        .status,
        401
    );
    assert_eq!(
        get_with(
            &addr,
            "/metrics",
            &[&format!("Authorization: Bearer {token}")]
        )
        .status,
        200
    );
    let page = get(&addr, &format!("/?token={token}"));
    assert_eq!(page.status, 200);
    assert!(page.text().contains(&format!("history?token={token}")));
    // And in a config: a public daemon.http without a token is an error.
    let config = tmp.path().join("public.toml");
    std::fs::write(
        &config,
        std::fs::read_to_string(tmp.path().join("sim/fixture/huddle.toml"))
            .unwrap()
            .replace("[daemon]\n", "[daemon]\nhttp = \"0.0.0.0:8181\"\n"),
    )
    .unwrap();
    let o = huddle(&["check-config", config.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("http_token"), "{}", stderr(&o));
}

fn accelerometers() -> Vec<String> {
    ["s1", "s2", "s3"]
        .iter()
        .map(|n| sensor(n, "binary", "unit = \"m/s^2\""))
        .collect()
}

/// The daemon's own page, fed by pty boards: every sensor's plot and
/// board in a real browser (where chromium is installed), each new record
/// on the page within 2 s, an unplugged board shown down within 2 s; and
/// all along, hundreds of idle connections and slow-loris heads, which
/// cost acquisition nothing: every byte recorded, every block processed,
/// and the daemon's segments those of a replay of its recording.
#[test]
fn the_daemons_page_is_live_and_hostile_clients_cost_no_segment() {
    use std::sync::Arc;
    use std::sync::atomic::{AtomicBool, Ordering};
    let tmp = tempfile::tempdir().unwrap();
    let t = Test::new(tmp.path(), &accelerometers(), 2.0);
    let config = t.dir.join("huddle.toml");
    let text = std::fs::read_to_string(&config)
        .unwrap()
        .replace("[daemon]\n", "[daemon]\nhttp = \"127.0.0.1:0\"\n");
    std::fs::write(&config, text).unwrap();
    let mut boards: Vec<Option<Board>> = (0..3).map(|i| Some(Board::plug(&t.link(i)))).collect();
    let daemon = t.start();
    let mut addr = None;
    wait_until("the web view's address", Duration::from_secs(10), || {
        addr = address_in_log(&t.log());
        addr.is_some()
    });
    let addr = addr.unwrap();
    // The hostile clients, from the start to the end.
    let idle: Vec<TcpStream> = (0..300)
        .filter_map(|_| TcpStream::connect(&addr).ok())
        .collect();
    let stop = Arc::new(AtomicBool::new(false));
    // Header lines the slow-loris has sent so far.
    let loris_sent = Arc::new(std::sync::atomic::AtomicUsize::new(0));
    let loris = {
        let (stop, addr) = (Arc::clone(&stop), addr.clone());
        let counted = Arc::clone(&loris_sent);
        std::thread::spawn(move || {
            while !stop.load(Ordering::Relaxed) {
                let Ok(mut s) = TcpStream::connect(&addr) else {
                    continue;
                };
                let _ = s.write_all(b"GET / HTTP/1.1\r\n");
                for _ in 0..20 {
                    std::thread::sleep(Duration::from_millis(250));
                    if stop.load(Ordering::Relaxed) || s.write_all(b"X-Slow: y\r\n").is_err() {
                        break;
                    }
                    counted.fetch_add(1, Ordering::Relaxed);
                }
            }
        })
    };
    let browser = Browser::open();
    let feed_all = |ks: std::ops::Range<usize>, boards: &mut [Option<Board>]| {
        for k in ks {
            for (i, b) in boards.iter_mut().enumerate() {
                if let Some(b) = b {
                    b.send(t.piece(i, k, PIECES));
                }
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    };
    feed_all(0..20, &mut boards);
    wait_until("a first record", Duration::from_secs(10), || {
        t.latest().is_some_and(|l| l["waiting"].is_null())
    });
    wait_until(
        "the page, past the idle clients",
        Duration::from_secs(15),
        || try_get(&addr, "/part").is_some_and(|a| a.text().contains("id=\"sensor-s3\"")),
    );
    if let Some(b) = &browser {
        b.goto(&format!("http://{addr}/"));
        b.wait_for(
            "every sensor's plot and every board, live",
            Duration::from_secs(15),
            "return document.querySelectorAll('section.sensor svg').length == 6 \
             && document.querySelectorAll('tr.board[data-state=up]').length == 3 \
             && document.getElementById('conn').textContent == 'live'",
        );
    }
    // Each new record is on the page (and in the browser) within 2 s.
    for round in 0..3 {
        let before = t.latest().unwrap()["window_end"].clone();
        feed_all(20 + 5 * round..25 + 5 * round, &mut boards);
        wait_until("a new record", Duration::from_secs(10), || {
            t.latest()
                .is_some_and(|l| l["window_end"] != before && l["waiting"].is_null())
        });
        let want = t.latest().unwrap()["window_end"]
            .as_str()
            .unwrap()
            .to_string();
        wait_until("the new record on the page", Duration::from_secs(2), || {
            try_get(&addr, "/part").is_some_and(|a| a.text().contains(&want))
        });
        if let Some(b) = &browser {
            let took = b.wait_for(
                "the new record",
                Duration::from_secs(2),
                &format!(
                    "return document.querySelector('#status time.end').getAttribute('datetime') == '{want}'"
                ),
            );
            eprintln!("the browser showed the record to {want} {took:?} after latest.json had it");
        }
    }
    feed_all(35..PIECES, &mut boards);
    t.wait_until_all_read();
    std::thread::sleep(Duration::from_millis(500));
    // Unplugged: down on the page within 2 s.
    unplug(boards[1].take().unwrap(), &t.link(1));
    let down = "data-sensor=\"s2\" data-state=\"down\"";
    wait_until("s2 down on the page", Duration::from_secs(2), || {
        try_get(&addr, "/part").is_some_and(|a| a.text().contains(down))
    });
    if let Some(b) = &browser {
        b.wait_for(
            "s2 down, in red",
            Duration::from_secs(2),
            "var r = document.querySelector('tr.board[data-sensor=s2]'); \
             return r != null && r.dataset.state == 'down' && r.classList.contains('bad')",
        );
        let shot = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/web-view.png");
        std::fs::write(&shot, b.screenshot()).unwrap();
        eprintln!("screenshot: {}", shot.display());
        // On a phone: one column, nothing wider than the screen (the
        // tables scroll in their own boxes).
        b.resize(390, 844);
        b.wait_for(
            "the page within a phone's width",
            Duration::from_secs(5),
            "return window.innerWidth <= 400 \
             && document.documentElement.scrollWidth <= window.innerWidth \
             && document.querySelector('section.sensor svg').getBoundingClientRect().width <= window.innerWidth",
        );
    }
    // A quick run of the rest can end before the slow-loris has sent its
    // eleventh line (one each 250 ms): it is given the time to.
    let t0 = Instant::now();
    while loris_sent.load(Ordering::Relaxed) <= 10 && t0.elapsed() < Duration::from_secs(10) {
        std::thread::sleep(Duration::from_millis(50));
    }
    stop.store(true, Ordering::Relaxed);
    loris.join().unwrap();
    assert!(
        loris_sent.load(Ordering::Relaxed) > 10,
        "the slow-loris ran"
    );
    drop(idle);
    t.stop(daemon);
    // Acquisition did not notice.
    let last = t.records().last().unwrap().clone();
    for i in [0, 2] {
        let link = &last["health"][i]["link"];
        assert_eq!(link["blocks_not_processed"], 0, "{link}");
        assert_eq!(link["bytes_not_recorded"], 0, "{link}");
    }
    let rec = t.recording();
    for (i, name) in t.names.iter().enumerate() {
        let bytes = std::fs::read(rec.join(format!("{name}.bin"))).unwrap();
        assert_eq!(bytes, t.captures[i], "{name}: every byte recorded");
    }
    let (_, replayed) = replay(&rec, &tmp.path().join("replayed"));
    assert_eq!(
        replayed.last().unwrap()["segments"],
        last["segments"],
        "no segment lost"
    );
}

/// Several directories (as several groups): an index at /, a page per
/// group under /g/<name>/, and /metrics for all, labelled by group.
#[test]
fn several_groups_get_an_index_and_a_page_each() {
    let tmp = tempfile::tempdir().unwrap();
    let (out, _) = replayed(tmp.path());
    let other = tmp.path().join("lab");
    std::fs::create_dir_all(&other).unwrap();
    for f in ["estimates.jsonl", "spectra.csv"] {
        std::fs::copy(out.join(f), other.join(f)).unwrap();
    }
    let s = serve(&[
        out.to_str().unwrap(),
        other.to_str().unwrap(),
        "--http",
        "127.0.0.1:0",
    ]);
    let index = get(&s.addr, "/").text();
    for name in ["out", "lab"] {
        assert!(index.contains(&format!("href=\"g/{name}/\"")), "{index}");
        let page = get(&s.addr, &format!("/g/{name}/"));
        assert_eq!(page.status, 200, "{name}");
        assert!(page.text().contains("id=\"sensor-s3\""), "{name}");
        assert_eq!(
            get(&s.addr, &format!("/g/{name}/api/latest.json")).status,
            200
        );
    }
    assert_eq!(get(&s.addr, "/g/lab").status, 308);
    assert_eq!(get(&s.addr, "/g/nothere/").status, 404);
    assert_eq!(get(&s.addr, "/g/lab/api/history.jsonl").status, 404);
    let m = get(&s.addr, "/metrics").text();
    assert!(
        m.contains("huddle_segments{group=\"out\"}")
            && m.contains("huddle_segments{group=\"lab\"}")
    );
}

/// Issue #39, defects 4, 8 and 14: a directory of hostile files (a FIFO
/// named latest.json, spectra.csv a symlink to /dev/zero, the history a
/// symlink out of the directory) neither hangs nor aborts the server, and
/// nothing outside is served; 64 slow sockets from one peer leave an
/// honest scraper its answer; a Host that is not loopback is refused by a
/// loopback view without a token.
#[test]
fn hostile_files_slow_peers_and_foreign_hosts_cost_the_view_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let (out, _) = replayed(tmp.path());
    let secret = tmp.path().join("secret.txt");
    std::fs::write(&secret, "not for the web\n").unwrap();
    std::fs::remove_file(out.join("latest.json")).ok();
    let fifo = std::ffi::CString::new(out.join("latest.json").to_str().unwrap()).unwrap();
    // SAFETY: a valid, NUL-terminated path.
    assert_eq!(unsafe { libc::mkfifo(fifo.as_ptr(), 0o600) }, 0);
    std::fs::remove_file(out.join("spectra.csv")).unwrap();
    std::os::unix::fs::symlink("/dev/zero", out.join("spectra.csv")).unwrap();
    let history = out.join("noise-history.jsonl");
    std::fs::remove_file(&history).ok();
    std::os::unix::fs::symlink(&secret, &history).unwrap();
    // Defect 7: a band given as a string of script, in the record the
    // page is drawn from (latest.json being a FIFO, the last line).
    let estimates = out.join("estimates.jsonl");
    let text = std::fs::read_to_string(&estimates).unwrap();
    let mut last: Value = serde_json::from_str(text.lines().last().unwrap()).unwrap();
    last["channels"][0]["bands"][0]["band_hz"][0] = "<script>alert(7)</script>".into();
    std::fs::write(&estimates, format!("{text}{last}\n")).unwrap();
    let s = serve(&[out.to_str().unwrap(), "--http", "127.0.0.1:0"]);
    let started = Instant::now();
    for path in ["/", "/metrics", "/history", "/app.js", "/app.css"] {
        assert_eq!(get(&s.addr, path).status, 200, "{path}");
    }
    let page = get(&s.addr, "/");
    assert!(!page.text().contains("alert(7)"), "data became script");
    assert!(!page.text().contains("<style>") && !page.text().contains("<script>("));
    let csp = page
        .headers
        .iter()
        .find(|(k, _)| k.eq_ignore_ascii_case("content-security-policy"))
        .map(|(_, v)| v.clone())
        .unwrap();
    assert!(!csp.contains("unsafe-inline"), "{csp}");
    for path in ["/api/spectra.csv", "/api/history.jsonl"] {
        let a = get(&s.addr, path);
        assert_eq!(a.status, 404, "{path}");
        assert!(!String::from_utf8_lossy(&a.body).contains("not for the web"));
    }
    assert!(
        started.elapsed() < Duration::from_secs(5),
        "{:?}",
        started.elapsed()
    );
    // A foreign Host (DNS rebinding) is refused; loopback names are not.
    let foreign = raw(
        &s.addr,
        b"GET / HTTP/1.1\r\nHost: attacker.example\r\nConnection: close\r\n\r\n",
    );
    assert_eq!(foreign.status, 421);
    let local = raw(
        &s.addr,
        format!(
            "GET /metrics HTTP/1.1\r\nHost: localhost:{}\r\nConnection: close\r\n\r\n",
            s.addr.rsplit(':').next().unwrap()
        )
        .as_bytes(),
    );
    assert_eq!(local.status, 200);
    // 64 slow sockets from another peer, then 64 from the scraper's own
    // address: the scraper is answered every time.
    let port: u16 = s.addr.rsplit(':').next().unwrap().parse().unwrap();
    let mut slow = Vec::new();
    for from in ["127.0.0.2", "127.0.0.1"] {
        for _ in 0..64 {
            if let Some(mut c) = socket_from(from, port) {
                let _ = c.write_all(b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n");
                slow.push(c);
            }
        }
        std::thread::sleep(Duration::from_millis(100));
        for _ in 0..5 {
            assert_eq!(
                get(&s.addr, "/metrics").status,
                200,
                "slow sockets from {from}"
            );
        }
    }
    assert!(slow.len() >= 16, "{} slow sockets", slow.len());
    drop(slow);
}

/// A TCP connection to 127.0.0.1:`port` from `from` (another loopback
/// address: another peer).
fn socket_from(from: &str, port: u16) -> Option<TcpStream> {
    use std::os::fd::FromRawFd;
    // SAFETY: plain socket calls on a fresh descriptor, closed on error.
    unsafe {
        let fd = libc::socket(libc::AF_INET, libc::SOCK_STREAM, 0);
        if fd < 0 {
            return None;
        }
        let addr = |ip: &str, port: u16| libc::sockaddr_in {
            sin_family: libc::AF_INET as libc::sa_family_t,
            sin_port: port.to_be(),
            sin_addr: libc::in_addr {
                s_addr: u32::from(ip.parse::<std::net::Ipv4Addr>().unwrap()).to_be(),
            },
            sin_zero: [0; 8],
        };
        let len = std::mem::size_of::<libc::sockaddr_in>() as libc::socklen_t;
        let local = addr(from, 0);
        let remote = addr("127.0.0.1", port);
        if libc::bind(fd, &local as *const _ as *const libc::sockaddr, len) != 0
            || libc::connect(fd, &remote as *const _ as *const libc::sockaddr, len) != 0
        {
            libc::close(fd);
            return None;
        }
        Some(TcpStream::from_raw_fd(fd))
    }
}
