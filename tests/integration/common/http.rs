//! A small HTTP/1.1 client for the web view's tests: one request per
//! connection, as the server answers (`Connection: close`), chunked bodies
//! put back together; and `huddle serve` run on a port of its choosing.
#![allow(dead_code)]

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Child, Command, Stdio};
use std::time::Duration;

/// An answer: status, the head's header lines (lower-cased names) and the
/// body.
#[derive(Debug)]
pub struct Answer {
    pub status: u16,
    pub headers: Vec<(String, String)>,
    pub body: Vec<u8>,
}

impl Answer {
    pub fn text(&self) -> String {
        String::from_utf8_lossy(&self.body).into_owned()
    }

    pub fn header(&self, name: &str) -> Option<&str> {
        self.headers
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }
}

/// Sends `request` (a whole head, and a body if any) and reads the answer
/// to the end.
pub fn raw(addr: &str, request: &[u8]) -> Answer {
    try_raw(addr, request).expect("an answer")
}

/// As [`raw`], or None where the connection is closed unanswered (the
/// server's slots are all taken).
pub fn try_raw(addr: &str, request: &[u8]) -> Option<Answer> {
    let mut s = TcpStream::connect(addr).ok()?;
    s.set_read_timeout(Some(Duration::from_secs(20))).unwrap();
    s.write_all(request).ok()?;
    // To the end, or to Content-Length where it is given (chromedriver
    // keeps its connections open).
    let mut bytes = Vec::new();
    let mut buf = [0u8; 65536];
    loop {
        match s.read(&mut buf) {
            Ok(0) | Err(_) => break,
            Ok(n) => bytes.extend_from_slice(&buf[..n]),
        }
        if let Some(head) = bytes.windows(4).position(|w| w == b"\r\n\r\n") {
            let length = parse(&bytes[..head + 4])
                .header("content-length")
                .and_then(|v| v.parse::<usize>().ok());
            if length.is_some_and(|n| bytes.len() >= head + 4 + n) {
                break;
            }
        }
    }
    bytes
        .windows(4)
        .any(|w| w == b"\r\n\r\n")
        .then(|| parse(&bytes))
}

/// `GET path`, or None where it is closed unanswered.
pub fn try_get(addr: &str, path: &str) -> Option<Answer> {
    try_raw(
        addr,
        format!("GET {path} HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n\r\n").as_bytes(),
    )
}

/// `GET path` with extra header lines.
pub fn get_with(addr: &str, path: &str, headers: &[&str]) -> Answer {
    let mut head = format!("GET {path} HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n");
    for h in headers {
        head += h;
        head += "\r\n";
    }
    head += "\r\n";
    raw(addr, head.as_bytes())
}

pub fn get(addr: &str, path: &str) -> Answer {
    get_with(addr, path, &[])
}

fn parse(bytes: &[u8]) -> Answer {
    let split = bytes
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .unwrap_or_else(|| panic!("no whole head in {:?}", String::from_utf8_lossy(bytes)));
    let head = String::from_utf8_lossy(&bytes[..split]).into_owned();
    let mut lines = head.lines();
    let status = lines
        .next()
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|s| s.parse().ok())
        .expect("a status line");
    let headers: Vec<(String, String)> = lines
        .filter_map(|l| l.split_once(':'))
        .map(|(n, v)| (n.trim().to_ascii_lowercase(), v.trim().to_string()))
        .collect();
    let mut body = bytes[split + 4..].to_vec();
    if headers
        .iter()
        .any(|(n, v)| n == "transfer-encoding" && v.contains("chunked"))
    {
        body = dechunk(&body);
    }
    Answer {
        status,
        headers,
        body,
    }
}

fn dechunk(mut b: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    loop {
        let Some(eol) = b.windows(2).position(|w| w == b"\r\n") else {
            return out;
        };
        let size =
            usize::from_str_radix(String::from_utf8_lossy(&b[..eol]).trim(), 16).unwrap_or(0);
        if size == 0 || b.len() < eol + 2 + size {
            return out;
        }
        out.extend_from_slice(&b[eol + 2..eol + 2 + size]);
        b = &b[(eol + 4 + size).min(b.len())..];
    }
}

/// A `huddle serve` process, killed when dropped.
pub struct Served {
    pub child: Child,
    /// `127.0.0.1:port`, as it said it serves.
    pub addr: String,
}

impl Drop for Served {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Runs `huddle serve ARGS` and waits for the address it serves at.
pub fn serve(args: &[&str]) -> Served {
    let mut child = Command::new(env!("CARGO_BIN_EXE_huddle"))
        .arg("serve")
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("huddle serve runs");
    let mut err = BufReader::new(child.stderr.take().unwrap());
    let mut line = String::new();
    err.read_line(&mut line).unwrap();
    let addr = line
        .split("http://")
        .nth(1)
        .and_then(|r| r.split('/').next())
        .unwrap_or_else(|| panic!("serve said {line:?}"))
        .to_string();
    Served { child, addr }
}

/// The address in a daemon's log line "web view at http://ADDR/".
pub fn address_in_log(log: &str) -> Option<String> {
    log.lines()
        .find(|l| l.contains("web view at http://"))
        .and_then(|l| l.split("http://").nth(1))
        .and_then(|r| r.split('/').next())
        .map(String::from)
}

/// A sample of /metrics: its name, labels and value.
pub type MetricSample = (String, Vec<(String, String)>, f64);

/// Prometheus text format, read back: (name, labels, value) per sample,
/// and the TYPE of each family. Strict: a line it cannot read fails.
pub fn parse_metrics(text: &str) -> (Vec<MetricSample>, Vec<(String, String)>) {
    let mut samples = Vec::new();
    let mut types = Vec::new();
    for line in text.lines() {
        if let Some(t) = line.strip_prefix("# TYPE ") {
            let (n, k) = t.split_once(' ').expect("TYPE name kind");
            types.push((n.to_string(), k.to_string()));
            continue;
        }
        if line.starts_with('#') || line.is_empty() {
            continue;
        }
        let (series, value) = line.rsplit_once(' ').expect("a value");
        let value: f64 = value.parse().unwrap_or_else(|_| panic!("value of {line}"));
        let (name, labels) = match series.split_once('{') {
            None => (series.to_string(), Vec::new()),
            Some((n, rest)) => {
                let rest = rest.strip_suffix('}').expect("labels end with }");
                let mut labels = Vec::new();
                for pair in rest.split("\",") {
                    let (k, v) = pair.split_once("=\"").expect("label=\"value\"");
                    labels.push((k.to_string(), v.trim_end_matches('"').to_string()));
                }
                (n.to_string(), labels)
            }
        };
        assert!(
            name.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'_'),
            "metric name {name}"
        );
        samples.push((name, labels, value));
    }
    (samples, types)
}
