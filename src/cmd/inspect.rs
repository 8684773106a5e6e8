use std::path::Path;

use huddle::error::{Error, Result};
use huddle::format::wire::WireFormat;
use huddle::source::inspect::{self, CaptureSummary, ReadOptions};

pub fn run(
    path: &Path,
    json: bool,
    samples: Option<&Path>,
    ascii: bool,
    channels: usize,
    sample_rate_hz: Option<f64>,
) -> Result<()> {
    if ascii && !(1..=16).contains(&channels) {
        return Err(Error::Usage(format!(
            "--channels {channels}: allowed 1 to 16"
        )));
    }
    if let Some(out) = samples {
        super::refuse_overwriting(out, &[path])?;
    }
    let opts = ReadOptions {
        format: if ascii {
            WireFormat::Ascii
        } else {
            WireFormat::Binary
        },
        ascii_channels: channels,
        sample_rate_hz,
    };
    // A miniSEED file is not a board capture: say what reads it.
    if !ascii && huddle::source::mseed::starts_with_record(path) {
        return Err(Error::Usage(format!(
            "{}: this is miniSEED, not a capture of a board's serial stream; `huddle replay {}` (with the files of the other sensors, and --inventory for physical units) reads it",
            path.display(),
            path.display()
        )));
    }
    let summary = inspect::inspect(path, &opts, samples)?;
    if json {
        println!(
            "{}",
            serde_json::to_string(&summary).expect("summary serializes")
        );
    } else {
        print!("{}", text(&summary));
    }
    Ok(())
}

fn join<T: ToString>(v: &[T]) -> String {
    v.iter().map(T::to_string).collect::<Vec<_>>().join(", ")
}

fn text(s: &CaptureSummary) -> String {
    let na = || "-".to_string();
    let at = |t: &Option<String>| t.as_ref().map(|t| format!(" at {t}")).unwrap_or_default();
    let c = &s.counters;
    let mut rows = vec![
        ("capture", s.path.clone()),
        (
            "format",
            match s.format {
                WireFormat::Binary => format!("binary ({})", join(&s.sample_formats)),
                WireFormat::Ascii => "ascii".into(),
                WireFormat::Mseed => "mseed".into(),
                WireFormat::Seedlink => "seedlink".into(),
            },
        ),
        (
            "board id",
            if s.board_ids.is_empty() {
                na()
            } else {
                join(&s.board_ids)
            },
        ),
        ("channels", join(&s.channels)),
        (
            "sample rate",
            s.sample_rate_hz.map_or_else(na, |r| format!("{r} Hz")),
        ),
        (
            "first sample",
            format!("{}{}", s.first_index, at(&s.first_time_utc)),
        ),
        (
            "last sample",
            format!("{}{}", s.last_index, at(&s.last_time_utc)),
        ),
        ("samples", format!("{} per channel", s.samples)),
        (
            "duration",
            s.duration_s.map_or_else(na, |d| format!("{d:.3} s")),
        ),
    ];
    let counters = [
        ("bytes", c.bytes),
        ("good frames", c.frames),
        ("crc failures", c.crc_failures),
        ("header rejects", c.header_rejects),
        ("status lines", c.status_lines),
        ("bytes skipped", c.bytes_skipped),
        ("frames lost", c.frames_lost),
        ("frames repeated", c.frames_repeated),
        ("index gaps", c.index_gaps),
        ("gap samples", c.gap_samples),
        ("index overlaps", c.index_overlaps),
        ("overlap samples", c.overlap_samples),
        ("restarts", c.restarts),
        ("clipped frames", c.clipped_frames),
        ("overflow frames", c.overflow_frames),
    ];
    rows.extend(counters.iter().map(|(k, v)| (*k, v.to_string())));
    rows.iter().map(|(k, v)| format!("{k:<16} {v}\n")).collect()
}
