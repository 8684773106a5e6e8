//! Config parsing: the documented example is valid, and every class of
//! mistake is refused with the file, line, key and what is allowed.

use std::path::Path;

use huddle::config::{Align, Config, ConfigError, Detrend, Window};
use huddle::format::wire::WireFormat;

const EXAMPLE: &str = include_str!("../../config/huddle.toml");

fn parse(text: &str) -> Result<Config, ConfigError> {
    Config::parse(text, Path::new("test.toml"))
}

fn error_of(text: &str) -> ConfigError {
    parse(text).expect_err("the config must be refused")
}

/// 1-based number of the first line that starts with `prefix`.
fn line_of(text: &str, prefix: &str) -> usize {
    text.lines().position(|l| l.starts_with(prefix)).unwrap() + 1
}

/// A minimal valid config, sensors given as TOML tables.
fn minimal(extra: &str, sensors: &[&str]) -> String {
    let mut s = format!("sample_rate_hz = 100.0\n{extra}\n");
    for body in sensors {
        s.push_str("[[sensor]]\n");
        s.push_str(body);
        s.push('\n');
    }
    s
}

const S1: &str = "name = \"a\"\nchannels = [\"x\", \"y\"]\nformat = \"binary\"";
const S2: &str = "name = \"b\"\nchannels = [\"x\", \"y\"]\nformat = \"binary\"";
const S3: &str = "name = \"c\"\nchannels = [\"x\", \"y\"]\nformat = \"binary\"";

#[test]
fn documented_example_is_valid_and_complete() {
    let c = parse(EXAMPLE).unwrap();
    assert_eq!(c.sample_rate_hz, 200.0);
    assert_eq!(c.align, Align::Time);
    assert_eq!(c.sensor.len(), 3);
    assert_eq!(c.sensor[0].counts_per_unit, vec![1.0e7; 3]);
    assert_eq!(
        c.sensor[1].counts_per_unit,
        vec![1.0e7; 3],
        "one number expands"
    );
    assert_eq!(c.sensor[2].format, WireFormat::Binary);
    assert_eq!(c.sensor[2].baud, 115_200);
    assert_eq!(c.spectra.window, Window::Hann);
    assert_eq!(c.spectra.detrend, Detrend::Mean);
    assert_eq!(c.output.bands_hz, vec![[0.1, 1.0], [1.0, 10.0]]);
    assert_eq!(c.channel_ids()[4], "s2.y");
}

#[test]
fn serialized_config_parses_back_to_the_same() {
    let c = parse(EXAMPLE).unwrap();
    assert_eq!(parse(&c.to_toml()).unwrap(), c);
}

#[test]
fn minimal_config_takes_documented_defaults() {
    let c = parse(&minimal("", &[S1, S2, S3])).unwrap();
    assert_eq!(c.spectra.segment_len, 4096);
    assert_eq!(c.spectra.overlap, 0.5);
    assert_eq!(c.spectra.average_segments, 180);
    assert_eq!(c.sensor[0].baud, 921_600);
    assert_eq!(c.sensor[0].unit, "counts");
    assert_eq!(c.sensor[0].port, None);
}

#[test]
fn unknown_key_names_line_and_allowed_keys() {
    let text = EXAMPLE.replace("overlap = 0.5", "overlapp = 0.5");
    let e = error_of(&text);
    let line = line_of(&text, "overlapp");
    assert_eq!(e.line, Some(line));
    let msg = e.to_string();
    assert!(msg.starts_with(&format!("test.toml:{line}:")), "{msg}");
    assert!(msg.contains("unknown field `overlapp`"), "{msg}");
    assert!(msg.contains("overlap"), "lists what is allowed: {msg}");
}

#[test]
fn unknown_key_in_a_sensor_table() {
    let text = minimal("", &[S1, S2, &format!("{S3}\ngian = 2.0")]);
    let e = error_of(&text);
    assert!(e.message.contains("unknown field `gian`"), "{e}");
    assert_eq!(e.line, Some(line_of(&text, "gian")));
}

#[test]
fn wrong_type_is_refused() {
    let text = EXAMPLE.replace("segment_len = 4096", "segment_len = \"4096\"");
    let e = error_of(&text);
    assert!(e.message.contains("invalid type"), "{e}");
    let line = line_of(&text, "segment_len");
    assert_eq!(e.line, Some(line));
}

#[test]
fn unknown_enum_value_lists_the_choices() {
    let e = error_of(&EXAMPLE.replace("window = \"hann\"", "window = \"kaiser\""));
    assert!(e.message.contains("kaiser"), "{e}");
    assert!(e.message.contains("hamming"), "{e}");
    let e = error_of(&EXAMPLE.replace("align = \"time\"", "align = \"gps\""));
    assert!(
        e.message.contains("`time`") && e.message.contains("`index`"),
        "{e}"
    );
}

#[test]
fn fewer_than_two_sensors() {
    let e = error_of(&minimal("", &[S1]));
    assert_eq!(e.key.as_deref(), Some("sensor"));
    assert!(e.message.contains("at least two"), "{e}");
    // Two are a huddle (Holcomb's bound), issue #23, item 4.
    assert_eq!(parse(&minimal("", &[S1, S2])).unwrap().sensor.len(), 2);
}

#[test]
fn missing_required_key() {
    let e = error_of(&minimal("", &[S1, S2, "name = \"c\"\nformat = \"ascii\""]));
    assert!(e.message.contains("missing field `channels`"), "{e}");
    let e = error_of(&minimal("", &[S1, S2, S3]).replace("sample_rate_hz = 100.0", ""));
    assert!(e.message.contains("sample_rate_hz"), "{e}");
}

#[test]
fn sensor_without_channels() {
    let text = minimal(
        "",
        &[S1, S2, "name = \"c\"\nchannels = []\nformat = \"ascii\""],
    );
    let e = error_of(&text);
    assert_eq!(e.key.as_deref(), Some("sensor[2].channels"));
    assert!(e.message.contains("1 to 16"), "{e}");
    assert_eq!(e.line, Some(line_of(&text, "channels = []")));
}

#[test]
fn duplicate_names() {
    let e = error_of(&minimal("", &[S1, S2, &S3.replace("\"c\"", "\"a\"")]));
    assert_eq!(e.key.as_deref(), Some("sensor[2].name"));
    assert!(e.message.contains("duplicate sensor name \"a\""), "{e}");
    let e = error_of(&minimal("", &[S1, S2, &S3.replace("\"y\"", "\"x\"")]));
    assert!(e.message.contains("duplicate channel name \"x\""), "{e}");
}

#[test]
fn names_that_would_break_columns_or_paths() {
    for bad in ["\"s.1\"", "\"../s1\"", "\"\""] {
        let e = error_of(&minimal("", &[S1, S2, &S3.replace("\"c\"", bad)]));
        assert_eq!(e.key.as_deref(), Some("sensor[2].name"), "{bad}");
        assert!(e.message.contains("letters, digits"), "{e}");
    }
}

#[test]
fn overlap_of_one_or_more() {
    let e = error_of(&EXAMPLE.replace("overlap = 0.5", "overlap = 1.0"));
    assert_eq!(e.key.as_deref(), Some("spectra.overlap"));
    assert!(e.message.contains("0 <= overlap < 1"), "{e}");
    assert!(e.line.is_some());
}

#[test]
fn segment_shorter_than_16() {
    let e = error_of(&EXAMPLE.replace("segment_len = 4096", "segment_len = 8"));
    assert_eq!(e.key.as_deref(), Some("spectra.segment_len"));
    assert!(e.message.contains("16 to"), "{e}");
}

#[test]
fn spectra_step_of_zero_is_refused_and_one_keeps_every_bin() {
    let with = |step: &str| {
        EXAMPLE.replace(
            "history_every_s = 3600.0",
            &format!("history_every_s = 3600.0\nspectra_step = {step}"),
        )
    };
    let e = error_of(&with("0"));
    assert_eq!(e.key.as_deref(), Some("output.spectra_step"));
    assert!(e.message.contains("1 (every bin)"), "{e}");
    assert!(e.line.is_some());
    let c = parse(&with("1")).unwrap();
    assert_eq!(c.output.spectra_step, Some(1));
    assert_eq!(
        huddle::pipeline::plan::spectra_grid(&c).len(),
        huddle::pipeline::plan::kept_bins(&c)
    );
    assert_eq!(parse(&c.to_toml()).unwrap(), c);
}

#[test]
fn counts_per_unit_count_and_value() {
    let e = error_of(&EXAMPLE.replace("[1.0e7, 1.0e7, 1.0e7]", "[1.0e7, 1.0e7]"));
    assert_eq!(e.key.as_deref(), Some("sensor[0].counts_per_unit"));
    assert!(e.message.contains("2 numbers for 3 channels"), "{e}");
    let e = error_of(&EXAMPLE.replace("counts_per_unit = 1.0e7", "counts_per_unit = 0"));
    assert!(e.message.contains("non-zero"), "{e}");
}

#[test]
fn non_positive_rates() {
    let e = error_of(&EXAMPLE.replace("sample_rate_hz = 200.0", "sample_rate_hz = -5.0"));
    assert_eq!(e.key.as_deref(), Some("sample_rate_hz"));
    assert!(e.message.contains("> 0"), "{e}");
    let e = error_of(&EXAMPLE.replace("update_every_s = 60.0", "update_every_s = 0.0"));
    assert_eq!(e.key.as_deref(), Some("spectra.update_every_s"));
    let e = error_of(&EXAMPLE.replace("average_segments = 180", "average_segments = 0"));
    assert_eq!(e.key.as_deref(), Some("spectra.average_segments"));
    let e = error_of(&EXAMPLE.replace("baud = 115200", "baud = 0"));
    assert_eq!(e.key.as_deref(), Some("sensor[2].baud"));
}

#[test]
fn bands_beyond_nyquist_or_reversed() {
    let e = error_of(&EXAMPLE.replace("[1.0, 10.0]]", "[1.0, 150.0]]"));
    assert_eq!(e.key.as_deref(), Some("output.bands_hz"));
    assert!(e.message.contains("Nyquist (100 Hz)"), "{e}");
    let e = error_of(&EXAMPLE.replace("[0.1, 1.0],", "[1.0, 0.1],"));
    assert!(e.message.contains("low < high"), "{e}");
    let e = error_of(&EXAMPLE.replace("[0.1, 1.0],", "[0.1, 1.0, 2.0],"));
    assert!(e.message.contains("[low_hz, high_hz]"), "{e}");
    // The default bands do not fit a 10 Hz config: said so.
    let e = error_of(&minimal("", &[S1, S2, S3]).replace("100.0", "10.0"));
    assert!(e.message.contains("default"), "{e}");
}

#[test]
fn ascii_boards_need_index_alignment() {
    let ascii = S3.replace("binary", "ascii");
    let text = minimal("align = \"time\"", &[S1, S2, &ascii]);
    let e = error_of(&text);
    assert_eq!(e.key.as_deref(), Some("align"));
    assert_eq!(e.line, Some(line_of(&text, "align")));
    assert!(e.message.contains("sensor \"c\" is ASCII"), "{e}");
    assert!(e.message.contains("align = \"index\""), "{e}");
    let e = error_of(&minimal("", &[S1, S2, &ascii]));
    assert!(e.message.contains("(the default)"), "{e}");
    assert!(parse(&minimal("align = \"index\"", &[S1, S2, &ascii])).is_ok());
}

#[test]
fn unreadable_file_names_the_path() {
    let e = Config::from_file(Path::new("/nonexistent/huddle.toml")).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("/nonexistent/huddle.toml: cannot read"),
        "{e}"
    );
}

#[test]
fn every_numeric_key_is_bounded_for_memory_and_time() {
    for (key, value) in [
        ("average_segments = 180", "average_segments = 1000000000000"),
        (
            "average_segments = 180",
            "average_segments = 4611686018427387904",
        ),
        ("update_every_s = 60.0", "update_every_s = 1e300"),
    ] {
        assert!(EXAMPLE.contains(key), "{key}");
        let text = EXAMPLE.replace(key, value);
        let e = error_of(&text);
        assert!(
            e.key.as_deref().unwrap().starts_with("spectra."),
            "{value}: {e}"
        );
        assert!(e.message.contains("allowed"), "{value}: {e}");
    }
    // Within the count but too big for memory: the size is named.
    let e = error_of(&EXAMPLE.replace("average_segments = 180", "average_segments = 900000"));
    assert!(e.message.contains("GB"), "{e}");
    let e = error_of(&EXAMPLE.replace("sample_rate_hz = ", "sample_rate_hz = 1e12 #"));
    assert_eq!(e.key.as_deref(), Some("sample_rate_hz"));
}

#[test]
fn units_log_levels_and_names_come_from_known_sets() {
    let e = error_of(&minimal("", &[&format!("{S1}\nunit = \"g\""), S2, S3]));
    assert_eq!(e.key.as_deref(), Some("sensor[0].unit"));
    assert!(e.message.contains("9.80665"), "{e}");
    let e = error_of(&minimal(
        "",
        &[&format!("{S1}\nunit = \"furlongs\""), S2, S3],
    ));
    assert!(e.message.contains("m/s^2"), "{e}");
    let e = error_of(&minimal("[daemon]\nlog_level = \"loud\"", &[S1, S2, S3]));
    assert_eq!(e.key.as_deref(), Some("daemon.log_level"));
    let long = "n".repeat(65);
    let e = error_of(&minimal(
        "",
        &[S1, S2, &S3.replace("\"c\"", &format!("{long:?}"))],
    ));
    assert!(e.message.contains("64"), "{e}");
}

#[test]
fn a_rate_the_line_or_the_frame_cannot_carry_is_refused() {
    // Three channels at 1 kHz need at least 60 kbit/s.
    let slow = format!("{S1}\nbaud = 9600");
    let e = error_of(
        &minimal("", &[&slow, S2, S3]).replace("sample_rate_hz = 100.0", "sample_rate_hz = 1000.0"),
    );
    assert_eq!(e.key.as_deref(), Some("sensor[0].baud"));
    assert!(e.message.contains("bit/s"), "{e}");
    // Binary frames state the rate in whole millihertz.
    let e = error_of(&minimal("", &[S1, S2, S3]).replace("100.0", "100.0001"));
    assert_eq!(e.key.as_deref(), Some("sample_rate_hz"));
    assert!(e.message.contains("millihertz"), "{e}");
}

#[test]
fn check_config_warns_of_what_it_can_foresee() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("c.toml");
    let tight = format!("{S1}\nbaud = 57600\nunit = \"counts\"");
    std::fs::write(
        &path,
        minimal("", &[&tight, S2, S3]).replace("sample_rate_hz = 100.0", "sample_rate_hz = 1000.0"),
    )
    .unwrap();
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_huddle"))
        .args(["check-config", path.to_str().unwrap()])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{text}");
    assert!(text.contains("MB of transforms"), "{text}");
    assert!(text.contains("tight"), "{text}");
    assert!(text.contains("no Peterson noise model"), "{text}");
}

/// SeedLink sensors: each key they need, refused with what to give.
#[test]
fn seedlink_sensors_need_a_server_an_id_and_seed_channels() {
    let sl = |extra: &str| {
        format!(
            "name = \"a\"\nformat = \"seedlink\"\nchannels = [\"HN1\", \"HN2\", \"HNZ\"]\n{extra}"
        )
    };
    let good = sl("id = \"XX.A.00\"\nserver = \"127.0.0.1:18000\"\nstart = \"ring\"");
    let c = parse(&minimal("", &[&good, S2, S3])).unwrap();
    assert_eq!(c.sensor[0].server.as_deref(), Some("127.0.0.1:18000"));
    assert_eq!(c.sensor[0].start, Some(huddle::config::LinkStart::Ring));
    let back = parse(&c.to_toml()).unwrap();
    assert_eq!(back.sensor[0], c.sensor[0], "serializes and parses back");
    for (extra, key, says) in [
        ("id = \"XX.A.00\"", "sensor[0].server", "needs server"),
        (
            "id = \"XX.A.00\"\nserver = \"nowhere\"",
            "sensor[0].server",
            "host:port",
        ),
        (
            "id = \"XX.A.00\"\nserver = \"h:0\"",
            "sensor[0].server",
            "host:port",
        ),
        ("server = \"h:18000\"", "sensor[0].id", "NET.STA.LOC"),
        (
            "id = \"XX\"\nserver = \"h:18000\"",
            "sensor[0].id",
            "NET.STA.LOC",
        ),
        (
            "id = \"XX.A.00\"\nserver = \"h:18000\"\nstart = \"soon\"",
            "sensor[0].start",
            "\"ring\"",
        ),
        (
            "id = \"XX.A.00\"\nserver = \"h:18000\"\nport = \"/dev/ttyUSB0\"",
            "sensor[0].port",
            "no port",
        ),
    ] {
        let e = error_of(&minimal("", &[&sl(extra), S2, S3]));
        assert_eq!(e.key.as_deref(), Some(key), "{extra}: {e}");
        assert!(e.message.contains(says), "{extra}: {e}");
    }
    let bad_channel = "name = \"a\"\nformat = \"seedlink\"\nchannels = [\"x\", \"HN2\"]\nid = \"XX.A.00\"\nserver = \"h:18000\"";
    let e = error_of(&minimal("", &[bad_channel, S2, S3]));
    assert!(e.message.contains("SEED channel code"), "{e}");
    // Boards take no server, and index alignment cannot place records.
    let e = error_of(&minimal("", &[&format!("{S1}\nserver = \"h:1\""), S2, S3]));
    assert!(e.message.contains("for format = \"seedlink\""), "{e}");
    let e = error_of(&minimal("align = \"index\"", &[&good, S2, S3]));
    assert!(e.message.contains("record times"), "{e}");
    let e = error_of(&minimal(
        "[daemon]\ndatalink = \"ringserver\"",
        &[S1, S2, S3],
    ));
    assert_eq!(e.key.as_deref(), Some("daemon.datalink"));
}

/// Issue #23, item 3: pressure sensors (infrasound, barometers,
/// hydrophones) take `unit = "Pa"`; it was refused.
#[test]
fn pressure_sensors_take_pascal() {
    let pa = |name: &str| {
        format!(
            "name = \"{name}\"\nchannels = [\"HDF\"]\nformat = \"mseed\"\nunit = \"Pa\"\nid = \".{name}.\"\npaths = [\"data\"]"
        )
    };
    let (a, b, c) = (pa("GEM1"), pa("GEM2"), pa("GEM3"));
    let config = parse(&minimal("", &[&a, &b, &c])).unwrap();
    assert!(config.sensor.iter().all(|s| s.unit == "Pa"));
}

/// Issue #41: check-config's hint for reaching a loopback web view names
/// the configured port, not the default one.
#[test]
fn the_ssh_hint_names_the_configured_port() {
    let tmp = tempfile::tempdir().unwrap();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("config/huddle.toml"))
        .unwrap()
        .replace("# http = \"127.0.0.1:8181\"", "http = \"127.0.0.1:9090\"");
    let path = tmp.path().join("huddle.toml");
    std::fs::write(&path, text).unwrap();
    let o = crate::common::huddle(&["check-config", path.to_str().unwrap()]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("ssh -L 9090:localhost:9090"),
        "{out}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(!out.contains("8181"), "{out}");
}
