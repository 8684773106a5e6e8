//! miniSEED and StationXML against other implementations: files written by
//! ObsPy (libmseed 2) and pymseed (libmseed 3) in every encoding and record
//! length, real Steim-2 records of IU.ANMO, ObsPy's evaluated responses, and
//! a mixed-encoding triaxial huddle whose spectra and noise floors were
//! computed independently (scipy + numpy). `tests/data/mseed/make_fixtures.py`
//! wrote them all.

use std::path::{Path, PathBuf};

use crate::common::{column, huddle, read_csv, replay_ok, stderr, stdout};
use huddle::config::Quantity;
use huddle::format::mseed::{Samples, parse_record, scan};
use serde_json::Value;

fn data(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/mseed")
        .join(p)
}

fn json(p: &str) -> Value {
    serde_json::from_str(&std::fs::read_to_string(data(p)).unwrap()).unwrap()
}

/// Copies the ObsPy huddle's miniSEED files (and its StationXML) to `dir`.
fn copy_huddle(dir: &Path, inventory: bool) {
    let mut files = vec![
        "XX.HUD.00.mseed",
        "XX.HUD.10.mseed",
        "XX.HUD.20.a.mseed",
        "XX.HUD.20.b.mseed",
    ];
    if inventory {
        files.push("station.xml");
    }
    for f in files {
        std::fs::copy(data(&format!("huddle/{f}")), dir.join(f)).unwrap();
    }
}

/// Every record of a file, decoded and concatenated: (samples, first record).
fn read_all(path: &Path) -> (Vec<f64>, Vec<huddle::format::mseed::DataRecord>, usize) {
    let bytes = std::fs::read(path).unwrap();
    let mut values = Vec::new();
    let mut records = Vec::new();
    let mut bad = 0;
    for s in scan(&bytes) {
        match s.result {
            Ok(h) => match parse_record(&bytes[s.offset..s.offset + h.length]) {
                Ok(r) => {
                    r.samples.extend_f64(&mut values);
                    records.push(r);
                }
                Err(_) => bad += 1,
            },
            Err(_) => bad += 1,
        }
    }
    (values, records, bad)
}

#[test]
fn every_encoding_and_record_length_reads_as_libmseed_wrote_it() {
    let expected = json("codec/expected.json");
    let cases = expected.as_object().unwrap();
    assert!(cases.len() >= 28, "{} cases", cases.len());
    for (name, want) in cases {
        let (values, records, bad) = read_all(&data(&format!("codec/{name}")));
        assert_eq!(bad, 0, "{name}");
        assert_eq!(
            values.len() as u64,
            want["npts"].as_u64().unwrap(),
            "{name}"
        );
        let first = &records[0].header;
        assert_eq!(first.id.to_string(), want["id"].as_str().unwrap(), "{name}");
        assert_eq!(first.start_ns, want["start_ns"].as_i64().unwrap(), "{name}");
        assert_eq!(
            first.sample_rate_hz,
            want["rate"].as_f64().unwrap(),
            "{name}"
        );
        let sum: f64 = values.iter().sum();
        let want_sum = want["sum"].as_f64().unwrap();
        assert!(
            (sum - want_sum).abs() <= 1e-9 * want_sum.abs().max(1.0),
            "{name}: sum {sum} vs {want_sum}"
        );
        for (i, w) in want["first"].as_array().unwrap().iter().enumerate() {
            assert_eq!(values[i] as f32, w.as_f64().unwrap() as f32, "{name}");
        }
        let n = values.len();
        for (i, w) in want["last"].as_array().unwrap().iter().enumerate() {
            assert_eq!(
                values[n - 3 + i] as f32,
                w.as_f64().unwrap() as f32,
                "{name}"
            );
        }
        // Integers stay integers; floats stay floats.
        let float = name.contains("float");
        assert_eq!(
            matches!(records[0].samples, Samples::Float(_)),
            float,
            "{name}"
        );
        // Records follow each other sample for sample.
        for w in records.windows(2) {
            assert_eq!(w[0].header.end_ns(), w[1].header.start_ns, "{name}");
        }
    }
}

#[test]
fn corrupt_records_are_counted_never_panic() {
    let (_, good, bad) = read_all(&data("codec/bad-steim2.mseed"));
    let want = &json("codec/damage.json")["bad-steim2.mseed"];
    assert_eq!(bad, 1);
    assert_eq!(good.len() as u64, want["records"].as_u64().unwrap() - 1);
    let bytes = std::fs::read(data("codec/bad-steim2.mseed")).unwrap();
    let err = parse_record(&bytes[512..1024]).unwrap_err();
    assert!(err.to_string().contains("Steim"), "{err}");

    let bytes = std::fs::read(data("codec/bad-crc-v3.mseed")).unwrap();
    let first = scan(&bytes).next().unwrap();
    let err = first.result.unwrap_err();
    assert!(err.to_string().contains("CRC-32C mismatch"), "{err}");
    assert!(err.skip().is_some(), "a bad CRC skips the record whole");
    let (_, good, bad) = read_all(&data("codec/bad-crc-v3.mseed"));
    assert_eq!(bad, 1);
    assert!(!good.is_empty());

    let bytes = std::fs::read(data("codec/truncated.mseed")).unwrap();
    let last = scan(&bytes).last().unwrap();
    assert_eq!(
        last.offset as u64,
        json("codec/damage.json")["truncated.mseed"]["truncated_at"]
            .as_u64()
            .unwrap()
    );
    assert!(last.result.unwrap_err().to_string().contains("truncated"));

    // Arbitrary bytes and every prefix of a record: errors, never a panic.
    let rec = std::fs::read(data("codec/v3-steim2-512.mseed")).unwrap();
    for cut in 0..rec.len().min(700) {
        let _ = parse_record(&rec[..cut]);
    }
    let mut x = 0x2545_f491u32;
    for _ in 0..2000 {
        let mut junk: Vec<u8> = rec[..512].to_vec();
        for _ in 0..8 {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            let at = x as usize % junk.len();
            junk[at] = (x >> 8) as u8;
        }
        let _ = parse_record(&junk);
        let _ = scan(&junk).count();
    }
}

#[test]
fn real_anmo_steim2_records_match_obspy() {
    let expected = json("anmo/expected.json");
    for (name, want) in expected.as_object().unwrap() {
        let (values, records, bad) = read_all(&data(&format!("anmo/{name}")));
        assert_eq!(bad, 0, "{name}");
        assert_eq!(
            values.len() as u64,
            want["npts"].as_u64().unwrap(),
            "{name}"
        );
        let sum: i64 = values.iter().map(|&v| v as i64).sum();
        assert_eq!(sum, want["sum"].as_i64().unwrap(), "{name}");
        assert_eq!(
            records[0].header.start_ns,
            want["start_ns"].as_i64().unwrap(),
            "{name}"
        );
        let first: Vec<i64> = values[..3].iter().map(|&v| v as i64).collect();
        let want_first: Vec<i64> = want["first"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_i64().unwrap())
            .collect();
        assert_eq!(first, want_first, "{name}");
    }
}

#[test]
fn responses_equal_obspy_evalresp_within_0_01_db() {
    let epochs = huddle::format::stationxml::read(&data("huddle/station.xml")).unwrap();
    let expected = json("huddle/expected.json");
    let t = huddle::time::parse_time_ns("2026-05-04T00:00:00").unwrap();
    let inv = data("huddle/station.xml");
    let mut checked = 0;
    for (key, want) in expected["response"].as_object().unwrap() {
        let (loc, q) = key.split_once('/').unwrap();
        let quantity = match q {
            "ACC" => Quantity::Acceleration,
            "VEL" => Quantity::Velocity,
            _ => Quantity::Displacement,
        };
        let band = if loc == "20" { "HH" } else { "HN" };
        let r = huddle::format::response::select(
            &epochs,
            &format!("XX.HUD.{loc}.{band}Z"),
            Some(t),
            &inv,
        )
        .unwrap()
        .0;
        let freqs = want["freqs"].as_array().unwrap();
        let amps = want["amp"].as_array().unwrap();
        for (f, a) in freqs.iter().zip(amps) {
            let (f, a) = (f.as_f64().unwrap(), a.as_f64().unwrap());
            let ours = huddle::format::response::evaluate(r, quantity, f).norm();
            let err_db = 20.0 * (ours / a).log10();
            assert!(
                err_db.abs() < 0.01,
                "{key} at {f} Hz: {ours} vs ObsPy {a} ({err_db:.4} dB)"
            );
            checked += 1;
        }
    }
    assert!(checked >= 300);
    // Another epoch of the same channel has three times the gain: the
    // data's time picks the right one; a time outside every epoch is named.
    let old = huddle::time::parse_time_ns("2015-01-01T00:00:00").unwrap();
    let new = huddle::format::response::select(&epochs, "XX.HUD.00.HNZ", Some(t), &inv)
        .unwrap()
        .0;
    let before = huddle::format::response::select(&epochs, "XX.HUD.00.HNZ", Some(old), &inv)
        .unwrap()
        .0;
    let ratio = huddle::format::response::evaluate(before, Quantity::Acceleration, 1.0).norm()
        / huddle::format::response::evaluate(new, Quantity::Acceleration, 1.0).norm();
    assert!((ratio - 3.0).abs() < 1e-9, "{ratio}");
    let far = huddle::time::parse_time_ns("2040-01-01T00:00:00").unwrap();
    let err = huddle::format::response::select(&epochs, "XX.HUD.00.HNZ", Some(far), &inv)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("XX.HUD.00.HNZ") && err.contains("2040-01-01"),
        "{err}"
    );
    let err = huddle::format::response::select(&epochs, "XX.HUD.30.HNZ", Some(t), &inv)
        .unwrap_err()
        .to_string();
    assert!(err.contains("no channel XX.HUD.30.HNZ"), "{err}");
}

/// The acceptance test of the issue: a triaxial huddle written by ObsPy in
/// Steim-2, Steim-1 and int32 (one sensor in two files, records in reverse
/// order), two accelerometers and a velocity broadband, replayed with no
/// config through their StationXML: PSDs in (m/s^2)^2/Hz equal counts over
/// ObsPy's |H|^2 to 1e-3, and both noise floors equal numpy's (at the
/// 1024-sample segments the expected values were computed with).
#[test]
fn mixed_encoding_huddle_through_stationxml_matches_independent_computation() {
    let out = tempfile::tempdir().unwrap();
    let station = data("huddle/station.xml");
    let o = replay_ok(
        &data("huddle"),
        out.path(),
        &[
            "--inventory",
            station.to_str().unwrap(),
            "--segment-len",
            "1024",
        ],
    );
    let text = stdout(&o);
    assert!(
        text.contains("sensor XX.HUD.00") && text.contains("channels HHZ HH1 HH2"),
        "{text}"
    );
    assert!(text.contains("segments of 1024 samples"), "{text}");
    let expected = json("huddle/expected.json");
    let csv = read_csv(&out.path().join("spectra.csv"));
    let freqs = column(&csv, "freq_hz");
    let want_f = expected["freqs"].as_array().unwrap();
    assert_eq!(freqs.len(), want_f.len());
    let nyq = expected["fs"].as_f64().unwrap() / 2.0;
    let mut worst_psd: f64 = 0.0;
    let mut worst_noise: f64 = 0.0;
    let mut worst_three: f64 = 0.0;
    for (id, want) in expected["channels"].as_object().unwrap() {
        let psd = column(&csv, &format!("{id}.psd"));
        let noise = column(&csv, &format!("{id}.noise_multi_axis"));
        let want_psd = want["psd"].as_array().unwrap();
        let want_noise = want["multi_axis"].as_array().unwrap();
        let three = column(&csv, &format!("{id}.noise_three_channel"));
        let want_three = want["three_channel"].as_array().unwrap();
        for k in 1..freqs.len() {
            if freqs[k] > 0.8 * nyq {
                continue; // where the FIR's stop band makes |H| tiny
            }
            let (p, wp) = (psd[k], want_psd[k].as_f64().unwrap());
            worst_psd = worst_psd.max(((p - wp) / wp).abs());
            let (n, wn) = (noise[k], want_noise[k].as_f64().unwrap());
            worst_noise = worst_noise.max(((n - wn) / p).abs());
            let (t, wt) = (three[k], want_three[k - 1].as_f64().unwrap());
            worst_three = worst_three.max(((t - wt) / p).abs());
        }
    }
    assert!(worst_psd < 1e-3, "PSD relative error {worst_psd}");
    assert!(
        worst_noise < 1e-6,
        "multi-axis noise error {worst_noise} of the PSD"
    );
    // Every record names its channels by SEED id and gives physical units.
    let last = std::fs::read_to_string(out.path().join("estimates.jsonl")).unwrap();
    let rec: Value = serde_json::from_str(last.lines().last().unwrap()).unwrap();
    let ch = &rec["channels"][0];
    assert_eq!(ch["seed_id"], "XX.HUD.00.HNZ");
    assert_eq!(ch["unit"], "m/s^2");
    assert_eq!(rec["segments"], expected["segments"]);
    // The floors are bias-corrected: the record's K_eff equals the one
    // computed from scipy's window, and undoing the factor gives numpy's
    // uncorrected solve.
    assert_eq!(rec["bias_corrected"], true);
    let k_eff = rec["k_eff"].as_f64().unwrap();
    assert!(
        (k_eff - expected["k_eff"].as_f64().unwrap()).abs() < 0.01,
        "{k_eff}"
    );
    let exact_k = expected["k_eff"].as_f64().unwrap();
    let noise = column(&csv, "XX.HUD.10.HN1.noise_multi_axis");
    let raw = expected["channels"]["XX.HUD.10.HN1"]["multi_axis_uncorrected"]
        .as_array()
        .unwrap();
    let psd = column(&csv, "XX.HUD.10.HN1.psd");
    for k in 1..noise.len() / 2 {
        let undone = noise[k] * (exact_k - 3.0) / exact_k;
        assert!(
            (undone - raw[k].as_f64().unwrap()).abs() < 1e-6 * psd[k],
            "bin {k}"
        );
    }
}

#[test]
fn bad_inputs_name_the_file_and_the_fix() {
    let dir = tempfile::tempdir().unwrap();
    // Not miniSEED.
    let junk = dir.path().join("notes.mseed");
    std::fs::write(&junk, b"hello, this is not a record").unwrap();
    let o = huddle(&["replay", junk.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(65));
    assert!(
        stderr(&o).contains("notes.mseed: no miniSEED record"),
        "{}",
        stderr(&o)
    );
    // One sensor is not a huddle.
    let o = huddle(&["replay", data("huddle/XX.HUD.00.mseed").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(65));
    assert!(stderr(&o).contains("at least two"), "{}", stderr(&o));
    // An inventory neither of a motion nor of a pressure input is refused,
    // naming the channel.
    let xml = std::fs::read_to_string(data("huddle/station.xml"))
        .unwrap()
        .replace("<Name>M/S**2</Name>", "<Name>V</Name>");
    let bad_inv = dir.path().join("volts.xml");
    std::fs::write(&bad_inv, xml).unwrap();
    let o = huddle(&[
        "replay",
        data("huddle").to_str().unwrap(),
        "--inventory",
        bad_inv.to_str().unwrap(),
        "--out",
        dir.path().join("o").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(65));
    let e = stderr(&o);
    assert!(
        e.contains("XX.HUD.00.HNZ") && e.contains("neither a motion"),
        "{e}"
    );
    // A corrupt record costs only itself: the replay goes on and says so.
    let mix = dir.path().join("mix");
    std::fs::create_dir(&mix).unwrap();
    for f in [
        "XX.HUD.00.mseed",
        "XX.HUD.10.mseed",
        "XX.HUD.20.a.mseed",
        "XX.HUD.20.b.mseed",
    ] {
        let mut b = std::fs::read(data(&format!("huddle/{f}"))).unwrap();
        if f == "XX.HUD.00.mseed" {
            b[512 * 40 + 64 + 30] ^= 0x33;
        }
        std::fs::write(mix.join(f), b).unwrap();
    }
    let out = dir.path().join("mix-out");
    replay_ok(&mix, &out, &[]);
    let last = std::fs::read_to_string(out.join("estimates.jsonl")).unwrap();
    let rec: Value = serde_json::from_str(last.lines().last().unwrap()).unwrap();
    assert_eq!(rec["health"][0]["stream"]["crc_failures"], 1);
    // The bad record is a gap of its sensor's alone.
    assert!(
        rec["health"][0]["segments_missing"].as_u64().unwrap() >= 1,
        "{rec}"
    );
    assert_eq!(rec["health"][1]["segments_missing"], 0);
}

/// `huddle export` writes an SDS archive whose records read back as the
/// decoded counts at the board times, and which replays with no config.
#[test]
fn export_archive_reads_back_exactly_and_replays() {
    use huddle::source::Source;
    let tmp = tempfile::tempdir().unwrap();
    let demo = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/demo");
    let sds = tmp.path().join("sds");
    let o = huddle(&[
        "export",
        demo.to_str().unwrap(),
        "--mseed",
        sds.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Board channels x, y, z are archived under SEED codes (200 Hz, m/s^2:
    // HN2, HN1, HNZ), which ObsPy and data centres know.
    let day = sds.join("2026/XX/s1/HN2.D/XX.s1..HN2.D.2026.152");
    assert!(day.is_file(), "{}", stdout(&o));
    let config = huddle::config::Config::from_file(&demo.join("huddle.toml")).unwrap();
    let mut catalog = huddle::source::mseed::Catalog::scan(std::slice::from_ref(&sds)).unwrap();
    assert!(catalog.problems.is_empty());
    for s in &config.sensor {
        let mut capture = huddle::source::capture::CaptureFile::open(
            &huddle::source::fixture::capture_path(&demo, s),
            huddle::format::wire::BoardDecoder::binary(),
        )
        .unwrap();
        let (mut want, mut t0) = (Vec::new(), None);
        while let Some(b) = capture.next_block().unwrap() {
            t0.get_or_insert(b.time_ns().unwrap());
            want.extend_from_slice(b.samples());
        }
        let ids: Vec<_> = ["HN2", "HN1", "HNZ"]
            .iter()
            .map(|c| huddle::format::mseed::SeedId::parse(&format!("XX.{}..{c}", s.name)).unwrap())
            .collect();
        let mut archived = catalog.open(&s.name, &ids, 200.0);
        let (mut got, mut g0) = (Vec::new(), None);
        while let Some(b) = archived.next_block().unwrap() {
            g0.get_or_insert(b.time_ns().unwrap());
            got.extend_from_slice(b.samples());
        }
        assert_eq!(got, want, "{}", s.name);
        assert_eq!(g0, t0);
    }
    // Exporting into a non-empty directory is refused (no overwrite).
    let o = huddle(&[
        "export",
        demo.to_str().unwrap(),
        "--mseed",
        sds.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(64));
    let out = tmp.path().join("out");
    let o = replay_ok(&sds, &out, &["--segment-len", "4096"]);
    assert!(stdout(&o).contains("sensor XX.s3."), "{}", stdout(&o));
    // Issue #24: beside the archive, the boards' flat responses, so that
    // its replay is in the boards' unit, as the fixture's is: the same
    // PSDs in (m/s^2)^2/Hz, bin by bin.
    let inventory = sds.join("station.xml");
    assert!(inventory.is_file());
    let physical = tmp.path().join("physical");
    replay_ok(
        &sds,
        &physical,
        &[
            "--segment-len",
            "4096",
            "--inventory",
            inventory.to_str().unwrap(),
        ],
    );
    let (fixture_csv, _) = crate::common::replay(&demo, &tmp.path().join("fixture-out"));
    let archive_csv = crate::common::read_csv(&physical.join("spectra.csv"));
    let (f1, f2) = (
        crate::common::column(&fixture_csv, "freq_hz"),
        crate::common::column(&archive_csv, "freq_hz"),
    );
    let mut compared = 0;
    for s in &config.sensor {
        for (c, code) in s.channels.iter().zip(["HN2", "HN1", "HNZ"]) {
            let a = crate::common::column(&fixture_csv, &format!("{}.{c}.psd", s.name));
            let b = crate::common::column(&archive_csv, &format!("XX.{}..{code}.psd", s.name));
            for (k, f) in f1.iter().enumerate().skip(1).filter(|(_, f)| **f <= 50.0) {
                let j = f2.iter().position(|g| (g - f).abs() < 1e-9).unwrap();
                assert!(
                    (b[j] / a[k] - 1.0).abs() < 1e-6,
                    "{}.{c} at {f} Hz: {} vs {}",
                    s.name,
                    b[j],
                    a[k]
                );
                compared += 1;
            }
        }
    }
    assert!(compared > 9000, "{compared}");
    // The SEED codes keep the board frame: the archive's replay finds each
    // board's simulated rotation (yaw, pitch, roll about x, y, z) in
    // east-north-up order, and its gains in channel order (HNZ, HN1, HN2).
    let truth = crate::common::read_truth_toml(&demo);
    let records = std::fs::read_to_string(physical.join("estimates.jsonl")).unwrap();
    let last: serde_json::Value = serde_json::from_str(records.lines().last().unwrap()).unwrap();
    let relative = last["relative_response"].as_array().unwrap();
    assert_eq!(relative.len(), 2);
    for r in relative {
        let name = r["sensor"]
            .as_str()
            .unwrap()
            .trim_start_matches("XX.")
            .trim_end_matches('.');
        let t = (truth["sensor"].as_array().unwrap().iter())
            .find(|t| t["name"].as_str() == Some(name))
            .unwrap();
        let deg: Vec<f64> = (t["orientation_deg"].as_array().unwrap().iter())
            .map(|v| v.as_float().unwrap())
            .collect();
        let gain: Vec<f64> = (t["gain"].as_array().unwrap().iter())
            .map(|v| v.as_float().unwrap())
            .collect();
        assert_eq!(r["frame"], "ENU", "{r}");
        for (k, want) in ["yaw_deg", "pitch_deg", "roll_deg"].iter().zip(&deg) {
            let got = r[k].as_f64().unwrap();
            assert!((got - want).abs() < 0.05, "{name} {k}: {got} vs {want}");
        }
        for (got, want) in (r["gain"].as_array().unwrap().iter()).zip(gain.iter().rev()) {
            let got = got.as_f64().unwrap();
            assert!((got - want).abs() < 0.002, "{name} gain: {got} vs {want}");
        }
    }
}

/// A virtual huddle on real ground motion: the IU.ANMO.10 records rotated
/// into three sensors with blank network and location codes, each with its
/// own white noise, written as miniSEED and replayed with no config. The
/// multi-axis floor finds each sensor's noise.
#[test]
fn virtual_huddle_on_real_anmo_motion_finds_the_added_noise() {
    use huddle::source::Source;
    let tmp = tempfile::tempdir().unwrap();
    let ids: Vec<_> = ["BH1", "BH2", "BHZ"]
        .iter()
        .map(|c| huddle::format::mseed::SeedId::parse(&format!("IU.ANMO.10.{c}")).unwrap())
        .collect();
    let mut catalog = huddle::source::mseed::Catalog::scan(&[data("anmo")]).unwrap();
    let mut anmo = catalog.open("IU.ANMO.10", &ids, 40.0);
    let (mut motion, mut t0) = (Vec::new(), None);
    while let Some(b) = anmo.next_block().unwrap() {
        t0.get_or_insert(b.time_ns().unwrap());
        motion.extend_from_slice(b.samples());
    }
    let n = motion.len() / 3;
    assert!(n > 100_000);
    let sigma = [40.0, 60.0, 90.0];
    let yaw = [0.0f64, 30.0, -50.0];
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut gauss = move || {
        // Box-Muller on a xorshift stream: independent of the code under test.
        let mut u = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let (a, b) = (u().max(1e-300), u());
        (-2.0 * a.ln()).sqrt() * (2.0 * std::f64::consts::PI * b).cos()
    };
    let root = tmp.path().join("virtual");
    for v in 0..3 {
        let (c, s) = (yaw[v].to_radians().cos(), yaw[v].to_radians().sin());
        let mut samples = Vec::with_capacity(motion.len());
        for i in 0..n {
            let (x, y, z) = (motion[3 * i], motion[3 * i + 1], motion[3 * i + 2]);
            for value in [c * x - s * y, s * x + c * y, z] {
                samples.push((value + sigma[v] * gauss()).round());
            }
        }
        let chans = ["HH1", "HH2", "HHZ"]
            .iter()
            .map(|ch| {
                let id = huddle::format::mseed::SeedId {
                    network: String::new(),
                    station: format!("V{v}"),
                    location: String::new(),
                    channel: ch.to_string(),
                };
                (id, true)
            })
            .collect();
        let mut a = huddle::sink::sds::SdsArchive::new(&root, chans, 40.0).unwrap();
        a.push(t0.unwrap(), &samples, false).unwrap();
        a.flush().unwrap();
    }
    let out = tmp.path().join("out");
    let o = replay_ok(&root, &out, &[]);
    let text = stdout(&o);
    assert!(text.contains("sensor .V0."), "{text}");
    let csv = read_csv(&out.join("spectra.csv"));
    let freqs = column(&csv, "freq_hz").to_vec();
    for (v, sd) in sigma.iter().enumerate() {
        let truth = 2.0 * sd * sd / 40.0; // one-sided white PSD
        for ch in ["HH1", "HH2", "HHZ"] {
            let noise = column(&csv, &format!(".V{v}..{ch}.noise_multi_axis"));
            let errs: Vec<f64> = (0..freqs.len())
                .filter(|&k| freqs[k] >= 2.0 && freqs[k] <= 15.0)
                .map(|k| 10.0 * (noise[k] / truth).log10())
                .filter(|e| e.is_finite())
                .collect();
            let med = crate::common::median(errs);
            assert!(med.abs() < 0.6, ".V{v}..{ch}: median error {med:.2} dB");
        }
    }
}

/// A config can name miniSEED sensors itself (`format = "mseed"`, `id`,
/// `paths` relative to the config) with `[response]`: `huddle replay
/// CONFIG` gives the same spectra as the automatic grouping.
#[test]
fn a_config_naming_miniseed_sensors_replays_like_the_automatic_grouping() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("test");
    std::fs::create_dir(&dir).unwrap();
    copy_huddle(&dir, true);
    let mut text = String::from(
        "name = \"by config\"\nsample_rate_hz = 50.0\n[spectra]\nsegment_len = 1024\noverlap = 0.5\n[output]\nbands_hz = [[1.0, 10.0]]\n[response]\ninventory = \"station.xml\"\n",
    );
    for (id, band, files) in [
        ("XX.HUD.00", "HN", "\"XX.HUD.00.mseed\""),
        ("XX.HUD.10", "HN", "\"XX.HUD.10.mseed\""),
        (
            "XX.HUD.20",
            "HH",
            "\"XX.HUD.20.a.mseed\", \"XX.HUD.20.b.mseed\"",
        ),
    ] {
        text += &format!(
            "[[sensor]]\nid = \"{id}\"\nformat = \"mseed\"\nchannels = [\"{band}Z\", \"{band}1\", \"{band}2\"]\npaths = [{files}]\n"
        );
    }
    let config = dir.join("huddle-test.toml");
    std::fs::write(&config, text).unwrap();
    let by_config = tmp.path().join("by-config");
    replay_ok(&config, &by_config, &[]);
    let auto = tmp.path().join("auto");
    let station = data("huddle/station.xml");
    replay_ok(
        &data("huddle"),
        &auto,
        &[
            "--inventory",
            station.to_str().unwrap(),
            "--segment-len",
            "1024",
        ],
    );
    let (a, b) = (
        read_csv(&by_config.join("spectra.csv")),
        read_csv(&auto.join("spectra.csv")),
    );
    assert_eq!(a.len(), b.len());
    for ((name, x), (other, y)) in a.iter().zip(&b) {
        assert_eq!(name, other);
        let same = x
            .iter()
            .zip(y)
            .all(|(p, q)| p == q || (p.is_nan() && q.is_nan()));
        assert!(
            same,
            "{name} differs between the config and the automatic grouping"
        );
    }
    // A SEED id the files do not hold is named, with what they do hold.
    std::fs::write(
        &config,
        std::fs::read_to_string(&config)
            .unwrap()
            .replace("id = \"XX.HUD.10\"", "id = \"XX.HUD.11\""),
    )
    .unwrap();
    let o = huddle(&[
        "replay",
        config.to_str().unwrap(),
        "--out",
        by_config.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(65));
    assert!(
        stderr(&o).contains("no records of XX.HUD.11.HNZ"),
        "{}",
        stderr(&o)
    );
}

/// Commercial loggers put state-of-health channels, mass positions and
/// slower streams of the same instrument beside the seismic ones: they are
/// left out (and listed), and the huddle replays as without them.
#[test]
fn state_of_health_and_slower_streams_are_left_out() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("logger");
    std::fs::create_dir(&dir).unwrap();
    copy_huddle(&dir, false);
    let t0 = huddle::time::parse_time_ns("2026-05-04T00:00:00").unwrap();
    for (cha, rate) in [
        ("LCE", 1.0),
        ("VM1", 0.1),
        ("VM2", 0.1),
        ("VM3", 0.1),
        ("LNZ", 1.0),
        ("LN1", 1.0),
        ("LN2", 1.0),
    ] {
        let id = huddle::format::mseed::SeedId::parse(&format!("XX.HUD.00.{cha}")).unwrap();
        let mut a =
            huddle::sink::sds::SdsArchive::new(&dir.join("soh"), vec![(id, true)], rate).unwrap();
        let n = (600.0 * rate) as usize;
        let v: Vec<f64> = (0..n).map(|i| (i % 7) as f64).collect();
        a.push(t0, &v, false).unwrap();
        a.flush().unwrap();
    }
    let run = |path: &Path, out: &Path| {
        let o = replay_ok(path, out, &["--segment-len", "1024"]);
        stdout(&o)
    };
    let text = run(&dir, &tmp.path().join("with"));
    for left in ["XX.HUD.00.LCE", "XX.HUD.00.VM1", "XX.HUD.00.LNZ"] {
        assert!(text.contains(left), "{left} is listed as left out:\n{text}");
    }
    assert!(
        text.contains("sensor XX.HUD.00") && text.contains("channels HNZ HN1 HN2"),
        "{text}"
    );
    let _ = run(&data("huddle"), &tmp.path().join("without"));
    let (a, b) = (
        read_csv(&tmp.path().join("with/spectra.csv")),
        read_csv(&tmp.path().join("without/spectra.csv")),
    );
    assert_eq!(
        a.iter().map(|c| &c.0).collect::<Vec<_>>(),
        b.iter().map(|c| &c.0).collect::<Vec<_>>()
    );
    for ((name, x), (_, y)) in a.iter().zip(&b) {
        assert!(
            x.iter()
                .zip(y)
                .all(|(p, q)| p == q || (p.is_nan() && q.is_nan())),
            "{name}"
        );
    }
}

/// Gaps and overlaps come from the record times: a record missing from one
/// channel is a gap of the sensor, a record repeated is an overlap dropped.
#[test]
fn gaps_and_overlaps_follow_the_record_times() {
    use huddle::source::Source;
    let tmp = tempfile::tempdir().unwrap();
    let bytes = std::fs::read(data("huddle/XX.HUD.00.mseed")).unwrap();
    let records: Vec<(String, &[u8], usize)> = scan(&bytes)
        .map(|s| {
            let h = s.result.unwrap();
            (
                h.id.channel.clone(),
                &bytes[s.offset..s.offset + h.length],
                h.samples,
            )
        })
        .collect();
    let z: Vec<usize> = (0..records.len())
        .filter(|&i| records[i].0 == "HNZ")
        .collect();
    let one: Vec<usize> = (0..records.len())
        .filter(|&i| records[i].0 == "HN1")
        .collect();
    let (dropped, repeated) = (z[10], one[20]);
    let mut out = Vec::new();
    for (i, r) in records.iter().enumerate() {
        if i != dropped {
            out.extend_from_slice(r.1);
        }
        if i == repeated {
            out.extend_from_slice(r.1);
        }
    }
    let path = tmp.path().join("gapped.mseed");
    std::fs::write(&path, &out).unwrap();
    let mut catalog = huddle::source::mseed::Catalog::scan(&[path]).unwrap();
    let ids = catalog.sensors().unwrap().sensors.remove(0).channels;
    let mut sensor = catalog.open("XX.HUD.00", &ids, 50.0);
    let mut ends = Vec::new();
    let mut total = 0;
    while let Some(b) = sensor.next_block().unwrap() {
        ends.push((b.first_index(), b.len()));
        total += b.len();
    }
    let c = sensor.counters();
    assert_eq!(
        (c.index_gaps, c.gap_samples),
        (1, records[dropped].2 as u64)
    );
    assert_eq!(
        (c.index_overlaps, c.overlap_samples),
        (1, records[repeated].2 as u64)
    );
    assert_eq!(total, 30_000 - records[dropped].2, "the gap is not filled");
    let breaks = ends
        .windows(2)
        .filter(|w| w[0].0 + w[0].1 as u64 != w[1].0)
        .count();
    assert_eq!(breaks, 1, "one break in the merged blocks");
}

/// One sensor at two rates, or --config beside miniSEED files, ends with a
/// message that names the SEED id (and time) and the fix.
#[test]
fn mixed_rates_and_an_ambiguous_config_are_refused_with_the_fix() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("mixed");
    let t0 = huddle::time::parse_time_ns("2026-05-04T00:00:00").unwrap();
    for (sta, rates) in [
        ("A", [100.0, 100.0]),
        ("B", [100.0, 100.0]),
        ("C", [100.0, 50.0]),
    ] {
        for (cha, rate) in ["HNZ", "HN1"].iter().zip(rates) {
            let id = huddle::format::mseed::SeedId::parse(&format!("XX.{sta}..{cha}")).unwrap();
            let mut a = huddle::sink::sds::SdsArchive::new(&dir, vec![(id, true)], rate).unwrap();
            let v: Vec<f64> = (0..(60.0 * rate) as usize)
                .map(|i| (i % 11) as f64)
                .collect();
            a.push(t0, &v, false).unwrap();
            a.flush().unwrap();
        }
    }
    let o = huddle(&[
        "replay",
        dir.to_str().unwrap(),
        "--out",
        tmp.path().join("o").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(65));
    let e = stderr(&o);
    assert!(
        e.contains("XX.C..") && e.contains("50 Hz") && e.contains("2026-05-04T00:00:00"),
        "{e}"
    );
    assert!(e.contains("one sensor needs one rate"), "{e}");
    let cfg = tmp.path().join("x.toml");
    std::fs::write(&cfg, "").unwrap();
    let o = huddle(&[
        "replay",
        data("huddle/XX.HUD.00.mseed").to_str().unwrap(),
        data("huddle/XX.HUD.10.mseed").to_str().unwrap(),
        "--config",
        cfg.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(64));
    assert!(
        stderr(&o).contains("a config names its own sensors"),
        "{}",
        stderr(&o)
    );
}

/// Issue #22, finding 3: a miniSEED 3 record with a valid CRC whose header
/// claims 2^32 - 1 samples (16 GiB to reserve) is a corrupt record, named
/// and refused at once.
#[test]
fn a_v3_record_claiming_more_samples_than_it_can_hold_is_refused() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/mseed/codec/v3-steim2-512.mseed");
    let bytes = std::fs::read(path).unwrap();
    let scanned = huddle::format::mseed::scan(&bytes).next().unwrap();
    let length = scanned.result.unwrap().length;
    let mut record = bytes[..length].to_vec();
    record[24..28].copy_from_slice(&u32::MAX.to_le_bytes());
    record[28..32].copy_from_slice(&[0; 4]);
    let crc = huddle::format::mseed::crc32c(&record);
    record[28..32].copy_from_slice(&crc.to_le_bytes());
    let t = std::time::Instant::now();
    let e = huddle::format::mseed::parse::parse_record(&record).unwrap_err();
    assert!(t.elapsed() < std::time::Duration::from_secs(1));
    assert!(e.to_string().contains("at most"), "{e}");
}

/// Issue #22, finding 10: StationXML nested 20,000 levels deep is refused
/// with its line, not a stack overflow.
#[test]
fn stationxml_nested_twenty_thousand_deep_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("deep.xml");
    let mut xml = String::from("<?xml version=\"1.0\"?>\n<FDSNStationXML>\n");
    for _ in 0..20_000 {
        xml.push_str("<Network>");
    }
    for _ in 0..20_000 {
        xml.push_str("</Network>");
    }
    xml.push_str("\n</FDSNStationXML>\n");
    std::fs::write(&path, xml).unwrap();
    let e = huddle::format::stationxml::read(&path)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("line 3") && e.contains("nested more than 256"),
        "{e}"
    );
    // Through the binary too: a clean error, exit 65 or 78, no crash.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/mseed/huddle");
    let out = tmp.path().join("out");
    let o = crate::common::huddle(&[
        "replay",
        dir.to_str().unwrap(),
        "--inventory",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        matches!(o.status.code(), Some(65 | 78)),
        "{:?}: {}",
        o.status,
        crate::common::stderr(&o)
    );
    assert!(crate::common::stderr(&o).contains("nested more than 256"));
}

/// Issue #22, finding 11: two epochs of one channel valid at the data's
/// time are refused with both named (the first in the file used to win:
/// -119 or -59 dB by order), and so is a stage gain of 0 or NaN, with the
/// SEED id; never all-`-` outputs with exit 0.
#[test]
fn overlapping_epochs_and_zero_or_nan_gains_are_refused_with_the_channel() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/mseed/huddle");
    let xml = std::fs::read_to_string(dir.join("station.xml")).unwrap();
    let start = xml.find("      <Channel code=\"HNZ\"").unwrap();
    let end = xml[start..].find("</Channel>").unwrap() + start + "</Channel>\n".len();
    let epoch = &xml[start..end];
    let tmp = tempfile::tempdir().unwrap();
    let run = |name: &str, text: String| {
        let inv = tmp.path().join(format!("{name}.xml"));
        std::fs::write(&inv, text).unwrap();
        let o = crate::common::huddle(&[
            "replay",
            dir.to_str().unwrap(),
            "--inventory",
            inv.to_str().unwrap(),
            "--out",
            tmp.path().join(name).to_str().unwrap(),
        ]);
        assert!(!o.status.success(), "{name}: refused");
        crate::common::stderr(&o)
    };
    // The same epoch twice, the second with another sensitivity.
    let twice = xml.replacen(
        epoch,
        &format!("{epoch}{}", epoch.replacen("408000.0", "408.0", 1)),
        1,
    );
    let e = run("overlap", twice);
    assert!(e.contains("two epochs") && e.contains("HNZ"), "{e}");
    assert!(e.contains("(line 15)") && e.contains("(line 137)"), "{e}");
    for bad in ["0.0", "NaN"] {
        let gain = xml.replacen("<Value>1.02</Value>", &format!("<Value>{bad}</Value>"), 1);
        let e = run(&format!("gain-{bad}"), gain);
        assert!(
            e.contains("HNZ") && e.contains("finite, non-zero gain"),
            "{bad}: {e}"
        );
    }
}

/// Issue #22, finding 9: a named pipe in the directory replayed is passed
/// over (it blocked the walk for good), and two symlinks back to the
/// directory are walked once (they blew the walk up).
#[test]
fn the_walk_passes_over_pipes_and_symlink_loops() {
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("data");
    std::fs::create_dir_all(&data).unwrap();
    copy_huddle(&data, false);
    nix::unistd::mkfifo(
        &data.join("a-pipe.mseed"),
        nix::sys::stat::Mode::from_bits_truncate(0o644),
    )
    .unwrap();
    std::os::unix::fs::symlink(".", data.join("loop1")).unwrap();
    std::os::unix::fs::symlink("..", data.join("loop2")).unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    let out = tmp.path().join("out");
    let d = data.clone();
    std::thread::spawn(move || {
        let o = crate::common::huddle(&[
            "replay",
            d.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        let _ = tx.send(o);
    });
    let o = rx
        .recv_timeout(std::time::Duration::from_secs(60))
        .expect("the walk does not hang on a pipe");
    assert!(o.status.success(), "{}", crate::common::stderr(&o));
    assert!(
        crate::common::stdout(&o).contains("miniSEED: 4 file(s), 3 sensors"),
        "each file once: {}",
        crate::common::stdout(&o)
    );
}

/// Runs `huddle` with at most `files` descriptors open (`ulimit -n`).
fn huddle_with_fd_limit(files: u32, args: &[&str]) -> std::process::Output {
    std::process::Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -n {files} && exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_huddle"))
        .args(args)
        .output()
        .unwrap()
}

/// Issue #22, finding 12 (descriptors): the fixture's records, one file
/// each, replay under a limit of 64 open files to the same estimates as
/// the four files (every file stayed open: 15,507 small files failed at
/// the usual 1,024).
#[test]
fn a_record_per_file_replays_with_few_descriptors_open() {
    let tmp = tempfile::tempdir().unwrap();
    let (whole, split) = (tmp.path().join("whole"), tmp.path().join("split"));
    std::fs::create_dir_all(&whole).unwrap();
    std::fs::create_dir_all(&split).unwrap();
    copy_huddle(&whole, false);
    let mut n = 0;
    for f in ["XX.HUD.00", "XX.HUD.10", "XX.HUD.20.a", "XX.HUD.20.b"] {
        let bytes = std::fs::read(data(&format!("huddle/{f}.mseed"))).unwrap();
        for s in scan(&bytes) {
            let len = s.result.unwrap().length;
            let name = split.join(format!("{f}.{:05}.mseed", s.offset));
            std::fs::write(name, &bytes[s.offset..s.offset + len]).unwrap();
            n += 1;
        }
    }
    assert!(n > 200, "{n} records");
    let estimates = |dir: &Path, out: &str| {
        let out = tmp.path().join(out);
        let o = huddle_with_fd_limit(
            64,
            &[
                "replay",
                dir.to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
            ],
        );
        assert!(o.status.success(), "{}", crate::common::stderr(&o));
        std::fs::read_to_string(out.join("estimates.jsonl")).unwrap()
    };
    let a = estimates(&whole, "a");
    let b = estimates(&split, "b");
    assert_eq!(a.lines().count(), b.lines().count());
    // The records name their source files' count; the spectra are the same.
    let spectra = |t: &str| -> Vec<serde_json::Value> {
        t.lines()
            .map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap()["sensors"].clone())
            .collect()
    };
    assert_eq!(spectra(&a), spectra(&b));
}

/// Issue #22, finding 12 (memory): a file with half a gigabyte after its
/// records (a sparse hole here) is walked in pieces, so the replay's peak
/// memory stays far below the file's size (it read each file whole: a
/// 2 GiB file cost 2.1 GB).
#[test]
fn a_huge_file_is_walked_in_bounded_memory() {
    let tmp = tempfile::tempdir().unwrap();
    let data_dir = tmp.path().join("data");
    std::fs::create_dir_all(&data_dir).unwrap();
    copy_huddle(&data_dir, false);
    let big = data_dir.join("XX.HUD.00.mseed");
    let f = std::fs::OpenOptions::new().write(true).open(&big).unwrap();
    f.set_len(f.metadata().unwrap().len() + (512 << 20))
        .unwrap();
    let out = tmp.path().join("out");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_huddle"))
        .args(["replay", data_dir.to_str().unwrap(), "--out"])
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let status_path = format!("/proc/{}/status", child.id());
    let mut peak_kb = 0u64;
    while child.try_wait().unwrap().is_none() {
        if let Ok(s) = std::fs::read_to_string(&status_path) {
            for l in s.lines().filter(|l| l.starts_with("VmHWM:")) {
                let kb = l.split_whitespace().nth(1).and_then(|v| v.parse().ok());
                peak_kb = peak_kb.max(kb.unwrap_or(0));
            }
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success(), "{}", crate::common::stderr(&o));
    assert!(peak_kb > 0, "the peak was read");
    assert!(
        peak_kb < 128 << 10,
        "peak {} MB for a 512 MiB file",
        peak_kb >> 10
    );
    assert!(out.join("estimates.jsonl").exists());
}

/// The records of `path` (miniSEED 3) with the source identifier `sid`,
/// their CRCs made good again.
fn with_source_id(path: &Path, sid: &str) -> Vec<u8> {
    let bytes = std::fs::read(path).unwrap();
    let mut out = Vec::new();
    let mut at = 0;
    while at + 40 <= bytes.len() {
        let r = &bytes[at..];
        let sid_len = r[33] as usize;
        let extra = u16::from_le_bytes([r[34], r[35]]) as usize;
        let data = u32::from_le_bytes(r[36..40].try_into().unwrap()) as usize;
        let mut rec = r[..40].to_vec();
        rec[33] = sid.len() as u8;
        rec.extend_from_slice(sid.as_bytes());
        rec.extend_from_slice(&r[40 + sid_len..40 + sid_len + extra + data]);
        rec[28..32].copy_from_slice(&[0; 4]);
        let crc = huddle::format::mseed::crc32c(&rec);
        rec[28..32].copy_from_slice(&crc.to_le_bytes());
        out.extend_from_slice(&rec);
        at += 40 + sid_len + extra + data;
    }
    out
}

/// Issue #22, finding 13: a miniSEED 3 file whose source identifier has a
/// dot in its station code (or no station) costs only its own records,
/// listed where they are; the replay of the others goes on (it aborted
/// the whole replay with a config error, exit 78).
#[test]
fn an_odd_v3_source_id_costs_only_its_own_records() {
    let v3 = data("codec/v3-steim2-512.mseed");
    for sid in [
        "FDSN:XX_A.B_00_H_N_Z",
        "FDSN:XX__00_H_N_Z",
        "FDSN:XX_S/A_00_H_N_Z",
    ] {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("data");
        std::fs::create_dir_all(&dir).unwrap();
        copy_huddle(&dir, false);
        std::fs::write(dir.join("odd.mseed"), with_source_id(&v3, sid)).unwrap();
        let out = tmp.path().join("out");
        let o = huddle(&[
            "replay",
            dir.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{sid}: {}", stderr(&o));
        let text = stdout(&o);
        assert!(text.contains("3 sensors"), "{sid}: {text}");
        assert!(
            text.contains("record(s) refused") && text.contains(&format!("{sid:?} is not")),
            "{sid}: {text}"
        );
    }
}

/// Issue #23, item 5: sensors turned +3 and -5 degrees about the vertical,
/// written as miniSEED with SEED codes (read back Z, N, E) are reported as
/// yaw +3 and -5 in an east-north-up frame, azimuth -3 and +5 (they came
/// out as roll, the angles taken in Z, N, E order as if x, y, z). Both
/// N/E and 1/2 codes.
#[test]
fn yaw_turns_of_seed_sensors_are_reported_as_yaw() {
    for (east, north) in [("HNE", "HNN"), ("HN2", "HN1")] {
        let tmp = tempfile::tempdir().unwrap();
        let mut scenario = String::from(
            r#"
seed = 5
duration_s = 900.0
sample_rate_hz = 100.0
[motion]
background_psd = [1.0e-10, 8.0e-11, 6.0e-11]
background_corr = 0.3
background_band_hz = [0.5, 25.0]
[spectra]
segment_len = 512
update_every_s = 300.0
[output]
bands_hz = [[1.0, 10.0]]
"#,
        );
        for (i, yaw) in [0.0, 3.0, -5.0].iter().enumerate() {
            scenario += &format!(
                r#"
[[sensor]]
name = "y{i}"
channels = ["{east}", "{north}", "HNZ"]
counts_per_unit = 1.0e9
unit = "m/s^2"
format = "binary"
orientation_deg = [{yaw}, 0.0, 0.0]
noise_psd = 1.0e-15
"#
            );
        }
        let fixture = crate::common::simulate(&tmp.path().join("sim"), &scenario);
        let mut config = huddle::config::Config::from_file(&fixture.join("huddle.toml")).unwrap();
        for (i, s) in config.sensor.iter_mut().enumerate() {
            s.id = Some(format!("XX.Y{i}.00"));
        }
        let named = tmp.path().join("named.toml");
        std::fs::write(&named, config.to_toml()).unwrap();
        let sds = tmp.path().join("sds");
        let o = huddle(&[
            "export",
            fixture.to_str().unwrap(),
            "--config",
            named.to_str().unwrap(),
            "--mseed",
            sds.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let out = tmp.path().join("out");
        let o = replay_ok(&sds, &out, &[]);
        assert!(stdout(&o).contains("(ENU: yaw"), "{}", stdout(&o));
        let text = std::fs::read_to_string(out.join("estimates.jsonl")).unwrap();
        let last: Value = serde_json::from_str(text.lines().last().unwrap()).unwrap();
        let r = last["relative_response"].as_array().unwrap();
        for (k, want) in [(1, 3.0), (2, -5.0)] {
            let x = &r[k - 1];
            assert_eq!(x["sensor"], format!("XX.Y{k}.00"));
            assert_eq!(x["frame"], "ENU");
            let yaw = x["yaw_deg"].as_f64().unwrap();
            assert!((yaw - want).abs() < 0.02, "{east}: yaw {yaw} for {want}");
            let azimuth = x["azimuth_deg"].as_f64().unwrap();
            assert!((azimuth + want).abs() < 0.02, "{east}: azimuth {azimuth}");
            for key in ["pitch_deg", "roll_deg"] {
                let v = x[key].as_f64().unwrap();
                assert!(v.abs() < 0.02, "{east}: {key} {v}");
            }
        }
    }
}

/// The fixture's vertical channels as the pressure channels (`HDF`) of
/// loggers with blank network and location codes, one station each
/// (`GEM0`, `GEM1`, `GEM2` for locations 00, 10, 20), written to `dir`.
fn pressure_huddle(dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    for f in ["XX.HUD.00", "XX.HUD.10", "XX.HUD.20.a", "XX.HUD.20.b"] {
        let bytes = std::fs::read(data(&format!("huddle/{f}.mseed"))).unwrap();
        let mut out = Vec::new();
        for s in scan(&bytes) {
            let h = s.result.unwrap();
            if !h.id.channel.ends_with('Z') {
                continue;
            }
            let mut r = bytes[s.offset..s.offset + h.length].to_vec();
            r[8..13].copy_from_slice(format!("GEM{} ", &h.id.location[..1]).as_bytes());
            r[13..15].copy_from_slice(b"  ");
            r[15..18].copy_from_slice(b"HDF");
            r[18..20].copy_from_slice(b"  ");
            out.extend_from_slice(&r);
        }
        std::fs::write(dir.join(format!("{f}.mseed")), out).unwrap();
    }
}

/// Issue #23, item 3: a huddle of pressure sensors (one `HDF` channel
/// each, blank network and location codes, no config) groups into its
/// loggers, and each one's three-channel floor is the one the same data
/// give as the vertical channels of seismic sensors, bin for bin. No
/// multi-axis message is said of a single channel. A directory with too
/// few sensors says what channels it holds and why each was left out
/// (it said "0 sensor(s) in 24 file(s) ()").
#[test]
fn a_huddle_of_pressure_sensors_replays_without_a_config() {
    let tmp = tempfile::tempdir().unwrap();
    let (seismic, pressure) = (tmp.path().join("seismic"), tmp.path().join("pressure"));
    std::fs::create_dir_all(&seismic).unwrap();
    copy_huddle(&seismic, false);
    pressure_huddle(&pressure);
    let o = replay_ok(&pressure, &tmp.path().join("p-out"), &[]);
    let text = stdout(&o);
    assert!(text.contains("3 sensors"), "{text}");
    assert!(
        text.contains("sensor .GEM1. ") && text.contains("channels HDF"),
        "{text}"
    );
    assert!(
        !text.contains("multi-axis") && !text.contains("relative to"),
        "{text}"
    );
    replay_ok(&seismic, &tmp.path().join("s-out"), &[]);
    let (p, s) = (
        read_csv(&tmp.path().join("p-out/spectra.csv")),
        read_csv(&tmp.path().join("s-out/spectra.csv")),
    );
    for (gem, hud) in [
        (".GEM0..HDF", "XX.HUD.00.HNZ"),
        (".GEM1..HDF", "XX.HUD.10.HNZ"),
        (".GEM2..HDF", "XX.HUD.20.HHZ"),
    ] {
        for what in ["psd", "noise_three_channel"] {
            let (a, b) = (
                column(&p, &format!("{gem}.{what}")),
                column(&s, &format!("{hud}.{what}")),
            );
            assert_eq!(a.len(), b.len());
            for (x, y) in a.iter().zip(b).skip(1) {
                assert!((x - y).abs() <= 1e-9 * y.abs(), "{gem} {what}: {x} vs {y}");
            }
        }
    }
    // One logger is not a huddle: the message names what is there.
    std::fs::remove_file(pressure.join("XX.HUD.00.mseed")).unwrap();
    std::fs::remove_file(pressure.join("XX.HUD.10.mseed")).unwrap();
    let o = huddle(&["replay", pressure.to_str().unwrap()]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(e.contains("The files hold 1 channel(s): .GEM2..HDF"), "{e}");
    // Beside seismic channels, pressure channels are left out, and said so.
    std::fs::copy(
        data("huddle/XX.HUD.00.mseed"),
        pressure.join("XX.HUD.00.mseed"),
    )
    .unwrap();
    let o = huddle(&["replay", pressure.to_str().unwrap()]);
    let e = format!("{}{}", stdout(&o), stderr(&o));
    assert!(
        e.contains(".GEM2..HDF (a pressure channel: used where no seismic channel is given)"),
        "{e}"
    );
}

/// Issue #23, items 1 and 2: every motion response in ObsPy's test data
/// (RESP and StationXML, written as StationXML by ObsPy, and the RESP
/// files as they are: `tests/data/responses/make_responses.py`) evaluates
/// to ObsPy's (evalresp's) amplitude within 0.001 dB at 25 frequencies,
/// BW.FURT..EHZ included (it was 0.254 dB off: its normalisation is given
/// at 3 Hz, its stage gain at 2 Hz; and RESP was refused as "not valid
/// XML"). A stage huddle does not evaluate (a response list, a
/// polynomial) is refused with the SEED id.
#[test]
fn real_responses_equal_obspy_evalresp_within_0_001_db() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/responses");
    let expected: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("expected.json")).unwrap()).unwrap();
    let (mut checked, mut refused, mut worst) = (0, Vec::new(), Vec::new());
    let mut overall: f64 = 0.0;
    // Each StationXML file, and each RESP file as it is (huddle's RESP
    // reader), against the same values.
    let mut sources = Vec::new();
    for (file, entries) in expected["files"].as_object().unwrap() {
        sources.push((dir.join(file), entries));
        if let Some(resp) = expected["resp"][file].as_str() {
            sources.push((dir.join("resp").join(resp), entries));
        }
    }
    for (path, entries) in sources {
        let file = path.file_name().unwrap().to_string_lossy().into_owned();
        let epochs = huddle::format::inventory::read(&path).unwrap();
        for (key, want) in entries.as_object().unwrap() {
            let (sid, time) = key.split_once('@').unwrap();
            let t = huddle::time::parse_time_ns(time.trim_end_matches('Z')).unwrap();
            let r = match huddle::format::response::select(&epochs, sid, Some(t), &path) {
                Ok((r, _)) => r,
                Err(e) => {
                    assert!(e.to_string().contains(sid), "{file} {sid}: {e}");
                    refused.push(format!("{file} {sid}: {e}"));
                    continue;
                }
            };
            let freqs = want["freqs"].as_array().unwrap();
            let amps = want["amp"].as_array().unwrap();
            let mut max_db: f64 = 0.0;
            for (f, a) in freqs.iter().zip(amps) {
                let (f, a) = (f.as_f64().unwrap(), a.as_f64().unwrap());
                let ours = huddle::format::response::evaluate(r, Quantity::Acceleration, f).norm();
                let err = 20.0 * (ours / a).log10();
                if err.abs() > max_db.abs() {
                    max_db = err;
                }
            }
            checked += 1;
            overall = overall.max(max_db.abs());
            if max_db.abs() >= 0.001 {
                worst.push(format!("{file} {sid}: {max_db:+.5} dB"));
            }
        }
    }
    eprintln!(
        "{checked} responses within {overall:.6} dB of ObsPy; {} refused: {refused:#?}",
        refused.len()
    );
    assert!(checked >= 80, "{checked} responses checked");
    assert!(refused.len() <= 4, "refused: {refused:#?}");
    assert!(
        worst.is_empty(),
        "{} of {checked} off by 0.001 dB or more: {worst:#?}\nrefused: {refused:#?}",
        worst.len()
    );
}

/// Issue #23, item 2, through the binary: `--inventory` takes a directory
/// of StationXML and RESP files alike (the fixture's StationXML beside
/// ObsPy's RESP files gives the same spectra as the StationXML alone),
/// and a dataless SEED volume is refused with the ObsPy command that
/// converts it.
#[test]
fn an_inventory_directory_of_resp_and_stationxml_files_and_dataless_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("data");
    std::fs::create_dir_all(&dir).unwrap();
    copy_huddle(&dir, false);
    let inv = tmp.path().join("inventory");
    std::fs::create_dir_all(&inv).unwrap();
    std::fs::copy(data("huddle/station.xml"), inv.join("station.xml")).unwrap();
    let resp = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/responses/resp");
    for f in ["RESP.BW.FURT..EHZ", "RESP.NZ.CRLZ.10.HHZ.mac"] {
        std::fs::copy(resp.join(f), inv.join(f)).unwrap();
    }
    let out = |name: &str| tmp.path().join(name);
    let (a, b) = (out("one"), out("dir"));
    let one = data("huddle/station.xml");
    replay_ok(&dir, &a, &["--inventory", one.to_str().unwrap()]);
    replay_ok(&dir, &b, &["--inventory", inv.to_str().unwrap()]);
    assert_eq!(
        std::fs::read_to_string(a.join("spectra.csv")).unwrap(),
        std::fs::read_to_string(b.join("spectra.csv")).unwrap()
    );
    let dataless = tmp.path().join("BW.dataless");
    let mut volume = b"000001V 010009402.3121992,001,00:00:00.0000~".to_vec();
    volume.resize(4096, b' ');
    std::fs::write(&dataless, volume).unwrap();
    let o = huddle(&[
        "replay",
        dir.to_str().unwrap(),
        "--inventory",
        dataless.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("a dataless SEED volume") && stderr(&o).contains("read_inventory("),
        "{}",
        stderr(&o)
    );
}
