use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime};

use huddle::config::Config;
use huddle::error::{Error, IoContext, Result};
use huddle::sink::outputs::ESTIMATES_FILE;
use huddle::view::tail::{Follower, Style, parse_record, render};

const POLL: Duration = Duration::from_millis(250);
/// Without a config, updates are taken to come every minute until two
/// records say otherwise.
const DEFAULT_UPDATE_S: f64 = 60.0;

pub fn run(dir: Option<&Path>, config: Option<&Path>, once: bool, json: bool) -> Result<()> {
    let config = config.map(Config::from_file).transpose()?;
    let dir: PathBuf = match (dir, &config) {
        (Some(d), _) => d.to_owned(),
        (None, Some(c)) => c.output.dir.clone(),
        (None, None) => PathBuf::from("/var/lib/huddle"),
    };
    let path = dir.join(ESTIMATES_FILE);
    let style = Style::for_stdout();
    let mut update_s = config.as_ref().map(|c| c.spectra.update_every_s);
    if once {
        // Printed whole: it may go to a pager.
        let style = huddle::view::tail::Style {
            rows: None,
            ..style
        };
        return print_once(&path, json, update_s.unwrap_or(DEFAULT_UPDATE_S), style);
    }
    let mut follower = Follower::new(&path);
    let mut latest: Option<(serde_json::Value, Instant)> = None;
    let mut last_draw = Instant::now();
    let mut previous_end: Option<f64> = None;
    let mut latest_seen: Option<SystemTime> = None;
    loop {
        let poll = follower.poll();
        for note in &poll.notes {
            eprintln!("huddle tail: {note}");
        }
        let mut fresh = false;
        for line in poll.lines {
            let Some(record) = parse_record(&line) else {
                eprintln!(
                    "huddle tail: skipped a malformed line ({} bytes)",
                    line.len()
                );
                continue;
            };
            if json {
                println!("{line}");
                continue;
            }
            let end = record["window_end_s"].as_f64();
            if let (None, Some(prev), Some(end), false) =
                (config.as_ref(), previous_end, end, record["final"] == true)
            {
                if end > prev {
                    update_s = Some(end - prev);
                }
            }
            previous_end = end.or(previous_end);
            if !style.color {
                // Piped: every record, appended as plain text.
                let stale = 2.0 * update_s.unwrap_or(DEFAULT_UPDATE_S);
                println!("{}", render(&record, None, stale, style));
            }
            // Written when the file was last modified (not when we read it:
            // records already there at start are as old as the file).
            let written_ago = std::fs::metadata(&path)
                .and_then(|m| m.modified())
                .ok()
                .and_then(|t| SystemTime::now().duration_since(t).ok())
                .unwrap_or_default();
            let seen = Instant::now()
                .checked_sub(written_ago)
                .unwrap_or_else(Instant::now);
            latest = Some((record, seen));
            fresh = true;
        }
        // The daemon rewrites latest.json alone when a board's link changes
        // between updates: show that at once.
        let latest_path = dir.join(huddle::sink::outputs::LATEST_FILE);
        let modified = std::fs::metadata(&latest_path)
            .and_then(|m| m.modified())
            .ok();
        if modified.is_some() && modified != latest_seen {
            latest_seen = modified;
            let live = std::fs::read_to_string(&latest_path)
                .ok()
                .and_then(|t| parse_record(t.trim_end()));
            // Before the first estimate, latest.json is all there is.
            let waiting = latest
                .as_ref()
                .is_none_or(|(r, _)| r["waiting"].is_object());
            if let (Some(live), true) = (&live, waiting) {
                if live["waiting"].is_object() {
                    if !style.color {
                        println!("{}", render(live, None, f64::INFINITY, style));
                    }
                    latest = Some((live.clone(), Instant::now()));
                    fresh = true;
                }
            }
            if let (Some(live), Some((record, _))) = (live, &mut latest) {
                if live["window_end_s"] == record["window_end_s"]
                    && (live["health"] != record["health"]
                        || live["datalink"] != record["datalink"])
                    && !live["waiting"].is_object()
                {
                    record["health"] = live["health"].clone();
                    record["datalink"] = live["datalink"].clone();
                    if !style.color {
                        let stale = 2.0 * update_s.unwrap_or(DEFAULT_UPDATE_S);
                        println!("{}", render(record, None, stale, style));
                    }
                    fresh = true;
                }
            }
        }
        // A terminal: the newest record, redrawn in place (and every second,
        // so the age and staleness stay true).
        let tick = last_draw.elapsed() >= Duration::from_secs(1);
        if let (Some((record, seen)), true) = (&latest, style.color && (fresh || tick)) {
            let stale = 2.0 * update_s.unwrap_or(DEFAULT_UPDATE_S);
            let table = render(record, Some(seen.elapsed().as_secs_f64()), stale, style);
            print!("\x1b[H\x1b[2J{table}");
            let _ = std::io::Write::flush(&mut std::io::stdout());
            last_draw = Instant::now();
        }
        std::thread::sleep(POLL);
    }
}

/// A daemon's latest.json beside `estimates`, while it waits for its first
/// estimate (it shows the links from the first second).
fn waiting_latest(estimates: &Path) -> Option<(String, serde_json::Value)> {
    let latest = estimates.with_file_name(huddle::sink::outputs::LATEST_FILE);
    let text = std::fs::read_to_string(latest).ok()?;
    let line = text.trim_end().to_string();
    let record = parse_record(&line)?;
    record["waiting"].is_object().then_some((line, record))
}

fn print_once(path: &Path, json: bool, update_s: f64, style: Style) -> Result<()> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(_) if waiting_latest(path).is_some() => String::new(),
        Err(e) => return Err(e).at(path),
    };
    let found = text
        .lines()
        .rev()
        .find_map(|l| parse_record(l).map(|r| (l.to_string(), r)))
        .or_else(|| waiting_latest(path));
    let Some((line, record)) = found else {
        return Err(Error::Invalid(format!(
            "{}: no complete record yet; is huddle run (or replay) writing here?",
            path.display()
        )));
    };
    if json {
        println!("{line}");
        return Ok(());
    }
    let age = std::fs::metadata(path)
        .and_then(|m| m.modified())
        .ok()
        .and_then(|t| SystemTime::now().duration_since(t).ok())
        .map(|d| d.as_secs_f64());
    print!("{}", render(&record, age, 2.0 * update_s, style));
    Ok(())
}
