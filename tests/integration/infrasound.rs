//! Issue #23, item 3: a huddle of four infrasound loggers (one pressure
//! channel each, blank network and location codes, Steim-1, no config),
//! made by `tests/data/infrasound/make_infrasound.py`, against an
//! independent three-channel computation with scipy.

use std::path::Path;

use crate::common::{column, read_csv, replay_ok};

/// Each logger's noise floor in third-octave bands equals scipy's
/// three-channel estimate within 0.05 dB; and the noise put in, within
/// 1.5 dB in each band (its few bins scatter: up to 1 dB) and 0.3 dB on
/// average over the bands.
#[test]
fn four_infrasound_loggers_give_scipys_three_channel_floors_within_0_05_db() {
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/infrasound");
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let o = replay_ok(&data.join("mseed"), &out, &[]);
    let printed = String::from_utf8_lossy(&o.stdout);
    assert!(printed.contains("4 sensors"), "{printed}");
    assert!(
        !printed.contains("multi-axis"),
        "no multi-axis words for one channel: {printed}"
    );
    let expected: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data.join("expected.json")).unwrap())
            .unwrap();
    let csv = read_csv(&out.join("spectra.csv"));
    let freq = column(&csv, "freq_hz");
    let len = expected["segment_len"].as_u64().unwrap() as usize;
    assert!(
        (freq[1] - 100.0 / len as f64).abs() < 1e-12,
        "the segments scipy was given"
    );
    let loggers = expected["loggers"].as_object().unwrap();
    assert_eq!(loggers.len(), 4);
    let mut worst: f64 = 0.0;
    for (logger, bands) in loggers {
        let mut off_truth: Vec<f64> = Vec::new();
        let noise = column(&csv, &format!("{logger}.HDF.noise_three_channel"));
        for band in bands.as_array().unwrap() {
            let (lo, hi) = (
                band["k"][0].as_u64().unwrap() as usize,
                band["k"][1].as_u64().unwrap() as usize,
            );
            assert!((freq[hi] - freq[lo]) > 0.0 && hi < freq.len());
            let mean = noise[lo..=hi].iter().sum::<f64>() / (hi - lo + 1) as f64;
            let mine = 10.0 * mean.log10();
            let scipy = band["noise_db"].as_f64().unwrap();
            let truth = band["truth_db"].as_f64().unwrap();
            let centre = band["centre_hz"].as_f64().unwrap();
            assert!(
                (mine - scipy).abs() < 0.05,
                "{logger} at {centre:.2} Hz: huddle {mine:.4} dB, scipy {scipy:.4} dB"
            );
            assert!(
                (mine - truth).abs() < 1.5,
                "{logger} at {centre:.2} Hz: {mine} dB, truth {truth} dB"
            );
            off_truth.push(mine - truth);
            worst = worst.max((mine - scipy).abs());
        }
        let mean = off_truth.iter().sum::<f64>() / off_truth.len() as f64;
        assert!(
            mean.abs() < 0.3,
            "{logger}: {mean} dB from the truth on average"
        );
    }
    println!("worst difference from scipy: {worst:.2e} dB");
}

/// With the loggers' pressure responses (input Pa), the floors are in
/// Pa^2/Hz: scipy's estimate divided by ObsPy's |H|^2, within 0.05 dB; the
/// records and the table say Pa, and the plot has no Peterson models.
#[test]
fn pressure_responses_give_the_floors_in_pascals() {
    use crate::common::huddle;
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/infrasound");
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let inventory = data.join("inventory.xml");
    let o = replay_ok(
        &data.join("mseed"),
        &out,
        &["--inventory", inventory.to_str().unwrap()],
    );
    let printed = String::from_utf8_lossy(&o.stdout);
    assert!(printed.contains("Pa"), "{printed}");
    let expected: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data.join("expected.json")).unwrap())
            .unwrap();
    let csv = read_csv(&out.join("spectra.csv"));
    let mut worst: f64 = 0.0;
    for (logger, bands) in expected["loggers"].as_object().unwrap() {
        let noise = column(&csv, &format!("{logger}.HDF.noise_three_channel"));
        for band in bands.as_array().unwrap() {
            let (lo, hi) = (
                band["k"][0].as_u64().unwrap() as usize,
                band["k"][1].as_u64().unwrap() as usize,
            );
            let mine = 10.0 * (noise[lo..=hi].iter().sum::<f64>() / (hi - lo + 1) as f64).log10();
            let want = band["noise_pa_db"].as_f64().unwrap();
            assert!(
                (mine - want).abs() < 0.05,
                "{logger}: {mine} dB re 1 Pa^2/Hz, ObsPy and scipy {want}"
            );
            worst = worst.max((mine - want).abs());
        }
    }
    println!("worst difference in Pa: {worst:.2e} dB");
    let text = std::fs::read_to_string(out.join("estimates.jsonl")).unwrap();
    let last: serde_json::Value = serde_json::from_str(text.lines().last().unwrap()).unwrap();
    assert_eq!(last["channels"][0]["unit"], "Pa");
    let svg = tmp.path().join("noise.svg");
    let o = huddle(&[
        "plot",
        out.to_str().unwrap(),
        "--out",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(&svg).unwrap();
    assert!(svg.contains("Pa"), "the axis names the unit");
    assert!(!svg.contains("NLNM"), "no Peterson models for pressure");
}

/// Issue #38: GEM04 loses two minutes of records (`make_gap.py`). The
/// other three loggers' floors rest on every segment of the full data,
/// and equal the documented estimator (each pair's cross-spectra over the
/// segments its three loggers share, the pairs weighted by their
/// segments), computed by ObsPy and numpy, within 0.05 dB (within 0.3 dB
/// of the plain mean over pairs); GEM04's rest on fewer, and the summary
/// says where its gap is.
#[test]
fn one_loggers_gap_costs_only_that_logger() {
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/infrasound");
    let expected: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data.join("expected-gap.json")).unwrap())
            .unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let input = tmp.path().join("mseed");
    std::fs::create_dir(&input).unwrap();
    for n in 1..=3 {
        let name = format!("GEM0{n}.mseed");
        std::fs::copy(data.join("mseed").join(&name), input.join(&name)).unwrap();
    }
    let cut = &expected["records_cut"];
    let (from, to) = (
        cut[0].as_u64().unwrap() as usize,
        cut[1].as_u64().unwrap() as usize,
    );
    let raw = std::fs::read(data.join("mseed/GEM04.mseed")).unwrap();
    let mut gapped = raw[..from * 512].to_vec();
    gapped.extend_from_slice(&raw[to * 512..]);
    std::fs::write(input.join("GEM04.mseed"), gapped).unwrap();

    let out = tmp.path().join("out");
    let o = replay_ok(&input, &out, &[]);
    let printed = String::from_utf8_lossy(&o.stdout);
    assert!(
        printed.contains(".GEM04. has no data 2026-03-01 00:03:25-00:05:28 (26 segments)"),
        "{printed}"
    );
    assert!(printed.contains("116 segments (0 dropped)"), "{printed}");
    let csv = read_csv(&out.join("spectra.csv"));
    let text = std::fs::read_to_string(out.join("estimates.jsonl")).unwrap();
    let last: serde_json::Value = serde_json::from_str(text.lines().last().unwrap()).unwrap();
    assert_eq!(last["sensors_used"].as_array().unwrap().len(), 4);
    let full = expected["segments"].as_u64().unwrap();
    let mut worst: f64 = 0.0;
    for (logger, want) in expected["loggers"].as_object().unwrap() {
        let channel = last["channels"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["sensor"] == logger.as_str())
            .unwrap();
        let segments = channel["segments"].as_u64().unwrap();
        assert_eq!(segments, want["segments"].as_u64().unwrap(), "{logger}");
        if logger != expected["logger_cut"].as_str().unwrap() {
            assert!(segments + 2 >= full, "{logger}: {segments} of {full}");
        } else {
            assert!(segments + 20 < full, "{logger}: {segments} of {full}");
        }
        let noise = column(&csv, &format!("{logger}.HDF.noise_three_channel"));
        for band in want["bands"].as_array().unwrap() {
            let (lo, hi) = (
                band["k"][0].as_u64().unwrap() as usize,
                band["k"][1].as_u64().unwrap() as usize,
            );
            let mine = 10.0 * (noise[lo..=hi].iter().sum::<f64>() / (hi - lo + 1) as f64).log10();
            let (weighted, plain) = (
                band["noise_db"].as_f64().unwrap(),
                band["noise_db_plain"].as_f64().unwrap(),
            );
            assert!(
                (mine - weighted).abs() < 0.05,
                "{logger}: {mine} dB, numpy {weighted} dB"
            );
            assert!(
                (mine - plain).abs() < 0.3,
                "{logger}: {mine} dB, plain mean {plain} dB"
            );
            worst = worst.max((mine - weighted).abs());
        }
    }
    let gem04 = &last["health"][3];
    assert_eq!(gem04["gaps"][0]["segments"], 26, "{gem04}");
    println!("worst difference from numpy: {worst:.2e} dB");
}

/// Issue #39, defect 10: a response that is zero or not a number in a
/// band (A0 = 0, a NaN pole) is refused with the channel and the stage,
/// not replayed into a table of '-' with exit 0.
#[test]
fn a_response_of_zero_or_nan_in_a_band_is_refused_with_its_stage() {
    use crate::common::huddle;
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/infrasound");
    let good = std::fs::read_to_string(data.join("inventory.xml")).unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let cases = [
        (
            "a0",
            good.replacen(
                "<NormalizationFactor>1.0</NormalizationFactor>",
                "<NormalizationFactor>0.0</NormalizationFactor>",
                1,
            ),
        ),
        (
            "nan",
            good.replacen("<Real>-0.25132741228718347</Real>", "<Real>NaN</Real>", 1),
        ),
    ];
    for (name, text) in cases {
        assert_ne!(text, good, "{name}");
        let inventory = tmp.path().join(format!("{name}.xml"));
        std::fs::write(&inventory, text).unwrap();
        let out = tmp.path().join(name);
        let o = huddle(&[
            "replay",
            data.join("mseed").to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--inventory",
            inventory.to_str().unwrap(),
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{name}: {err}");
        assert!(
            err.contains(".GEM01..HDF") && err.contains("stage 1"),
            "{name}: {err}"
        );
    }
}

/// Issue #39, defect 16: a response epoch that ends in the middle of the
/// data is said, not silently used for all of it.
#[test]
fn a_response_epoch_that_ends_inside_the_data_is_said() {
    use crate::common::huddle;
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/infrasound");
    let good = std::fs::read_to_string(data.join("inventory.xml")).unwrap();
    let ends = good.replacen(
        r#"<Channel code="HDF" startDate="2026-02-28T00:00:00.000000Z""#,
        r#"<Channel code="HDF" startDate="2026-02-28T00:00:00.000000Z" endDate="2026-03-01T00:05:00.000000Z""#,
        1,
    );
    assert_ne!(ends, good);
    let tmp = tempfile::tempdir().unwrap();
    for (name, text, warned) in [("good", &good, false), ("ends", &ends, true)] {
        let inventory = tmp.path().join(format!("{name}.xml"));
        std::fs::write(&inventory, text).unwrap();
        let o = huddle(&[
            "replay",
            data.join("mseed").to_str().unwrap(),
            "--out",
            tmp.path().join(name).to_str().unwrap(),
            "--inventory",
            inventory.to_str().unwrap(),
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(o.status.success(), "{name}: {err}");
        assert_eq!(
            err.contains(".GEM01..HDF's response epoch ends at 2026-03-01T00:05:00"),
            warned,
            "{name}: {err}"
        );
    }
}

/// Issue #41: the summary says "bias-corrected" only when the record is
/// (two segments are too few), and an inventory that is not there is
/// refused before the summary names it as the responses' source.
#[test]
fn the_summary_follows_the_record_and_a_missing_inventory_is_refused_first() {
    use crate::common::huddle;
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/infrasound/mseed");
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("two");
    let o = replay_ok(&data, &out, &["--segment-len", "32768"]);
    let printed = String::from_utf8_lossy(&o.stdout);
    assert!(printed.contains("2 segments"), "{printed}");
    assert!(printed.contains("NOT bias-corrected"), "{printed}");
    let o = replay_ok(&data, &tmp.path().join("all"), &[]);
    let printed = String::from_utf8_lossy(&o.stdout);
    assert!(printed.contains(", bias-corrected,"), "{printed}");
    let o = huddle(&[
        "replay",
        data.to_str().unwrap(),
        "--out",
        tmp.path().join("none").to_str().unwrap(),
        "--inventory",
        "nope.xml",
    ]);
    assert_eq!(o.status.code(), Some(64));
    assert!(
        o.stdout.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
    assert!(String::from_utf8_lossy(&o.stderr).contains("--inventory nope.xml"));
}
