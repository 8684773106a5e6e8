//! The bundled demo fixture, and huddles other than three triaxial sensors:
//! four sensors (estimates averaged over pairs) and biaxial sensors.

use crate::common::*;

/// 10 log10 of the median over the bins in [lo, hi] Hz of estimate / truth
/// (NaN when most estimates came out <= 0).
fn median_error(
    csv: &[(String, Vec<f64>)],
    truth: &[(String, Vec<f64>)],
    id: &str,
    method: &str,
    band: [f64; 2],
) -> f64 {
    let f = column(csv, "freq_hz");
    let est = column(csv, &format!("{id}.noise_{method}"));
    let t = column(truth, id);
    db(median(
        (1..f.len())
            .filter(|&k| f[k] >= band[0] && f[k] <= band[1])
            .map(|k| est[k] / t[k])
            .collect(),
    ))
}

#[test]
fn the_demo_shows_the_three_channel_method_failing_where_multi_axis_holds() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let demo = root.join("fixtures/demo");
    let size: u64 = std::fs::read_dir(&demo)
        .unwrap()
        .map(|e| e.unwrap().metadata().unwrap().len())
        .sum();
    assert!(size < 5_000_000, "the demo fixture is {size} bytes");
    let tmp = tempfile::tempdir().unwrap();
    let o = replay_ok(&demo, tmp.path(), &[]);
    assert!(stdout(&o).contains("truth dB"));
    let csv = read_csv(&tmp.path().join("spectra.csv"));
    let truth = read_csv(&demo.join("truth.csv"));
    // Ten minutes make only 57 segments: the multi-axis estimate's
    // finite-sample bias (about -n/n_d, -0.2 dB) and scatter allow 1 dB here.
    for s in ["s1", "s2", "s3"] {
        for c in ["x", "y", "z"] {
            let id = format!("{s}.{c}");
            let e = median_error(&csv, &truth, &id, "multi_axis", [1.0, 10.0]);
            assert!(e.abs() < 1.0, "{id}: multi-axis off by {e:.2} dB");
        }
    }
    // s2 is yawed 3 degrees: its horizontal three-channel floors are far off.
    for id in ["s2.x", "s2.y"] {
        let e = median_error(&csv, &truth, id, "three_channel", [1.0, 10.0]);
        assert!(e > 6.0, "{id}: three-channel only {e:.2} dB off");
    }
}

fn sensor(name: &str, channels: &str, orientation: [f64; 3], noise: f64) -> String {
    format!(
        "[[sensor]]\nname = \"{name}\"\nchannels = {channels}\ncounts_per_unit = 1.0e9\nformat = \"binary\"\norientation_deg = [{}, {}, {}]\nnoise_psd = {noise:e}\n",
        orientation[0], orientation[1], orientation[2]
    )
}

#[test]
fn four_sensors_average_the_estimates_over_pairs() {
    let mut scenario = String::from(
        "seed = 8\nduration_s = 1200.0\nsample_rate_hz = 100.0\n[motion]\nbackground_psd = [1.0e-10, 8.0e-11, 6.0e-11]\nbackground_corr = 0.2\nbackground_band_hz = [0.5, 30.0]\n[spectra]\nsegment_len = 512\n[output]\nbands_hz = [[1.0, 10.0]]\n",
    );
    let xyz = "[\"x\", \"y\", \"z\"]";
    for (i, o) in [
        [0.0, 0.0, 0.0],
        [6.0, 1.0, 0.0],
        [-4.0, 0.0, 2.0],
        [10.0, -2.0, 1.0],
    ]
    .iter()
    .enumerate()
    {
        scenario += &sensor(&format!("s{}", i + 1), xyz, *o, 1.0e-14 * (i + 1) as f64);
    }
    let tmp = tempfile::tempdir().unwrap();
    let dir = simulate(tmp.path(), &scenario);
    let (csv, records) = replay(&dir, &tmp.path().join("out"));
    let truth = read_csv(&dir.join("truth.csv"));
    for s in 1..=4 {
        for c in ["x", "y", "z"] {
            let id = format!("s{s}.{c}");
            let e = median_error(&csv, &truth, &id, "multi_axis", [1.0, 10.0]);
            assert!(e.abs() < 0.5, "{id}: multi-axis off by {e:.2} dB");
        }
    }
    let last = records.last().unwrap();
    assert_eq!(last["relative_response"].as_array().unwrap().len(), 3);
    let yaw = last["relative_response"][2]["yaw_deg"].as_f64().unwrap();
    assert!((yaw - 10.0).abs() < 0.1, "s4 yaw {yaw}");
}

#[test]
fn biaxial_sensors_under_horizontal_motion() {
    let mut scenario = String::from(
        "seed = 9\nduration_s = 1200.0\nsample_rate_hz = 100.0\n[motion]\ndims = 2\nbackground_psd = [1.0e-10, 7.0e-11, 0.0]\nbackground_corr = 0.3\nbackground_band_hz = [0.5, 30.0]\n[spectra]\nsegment_len = 512\n[output]\nbands_hz = [[1.0, 10.0]]\n",
    );
    let en = "[\"e\", \"n\"]";
    for (i, yaw) in [0.0, 30.0, -45.0].iter().enumerate() {
        scenario += &sensor(&format!("h{}", i + 1), en, [*yaw, 0.0, 0.0], 2.0e-14);
    }
    let tmp = tempfile::tempdir().unwrap();
    let dir = simulate(tmp.path(), &scenario);
    let (csv, records) = replay(&dir, &tmp.path().join("out"));
    let truth = read_csv(&dir.join("truth.csv"));
    for s in 1..=3 {
        for c in ["e", "n"] {
            let id = format!("h{s}.{c}");
            let e = median_error(&csv, &truth, &id, "multi_axis", [1.0, 10.0]);
            assert!(e.abs() < 0.5, "{id}: multi-axis off by {e:.2} dB");
        }
    }
    let last = records.last().unwrap();
    let yaw = last["relative_response"][1]["yaw_deg"].as_f64().unwrap();
    assert!((yaw + 45.0).abs() < 0.1, "h3 yaw {yaw}");
    assert_eq!(
        last["relative_response"][1]["pitch_deg"],
        serde_json::Value::Null
    );
}

#[test]
fn a_reversed_channel_is_reported_as_a_reflection() {
    let mut scenario = String::from(
        "seed = 10\nduration_s = 900.0\nsample_rate_hz = 100.0\n[motion]\nbackground_psd = [1.0e-10, 8.0e-11, 6.0e-11]\nbackground_corr = 0.2\nbackground_band_hz = [0.5, 30.0]\n[spectra]\nsegment_len = 512\n[output]\nbands_hz = [[1.0, 10.0]]\n",
    );
    let xyz = "[\"x\", \"y\", \"z\"]";
    scenario += &sensor("s1", xyz, [0.0, 0.0, 0.0], 1.0e-14);
    scenario += &sensor("s2", xyz, [4.0, 0.0, 0.0], 1.0e-14)
        .replace("noise_psd", "gain = [1.0, -1.0, 1.0]\nnoise_psd");
    scenario += &sensor("s3", xyz, [-2.0, 0.0, 0.0], 1.0e-14);
    let tmp = tempfile::tempdir().unwrap();
    let dir = simulate(tmp.path(), &scenario);
    let (_, records) = replay(&dir, &tmp.path().join("out"));
    let r = &records.last().unwrap()["relative_response"];
    assert_eq!(r[0]["reflection"], true, "{}", r[0]);
    assert_eq!(r[1]["reflection"], false, "{}", r[1]);
    let yaw = r[1]["yaw_deg"].as_f64().unwrap();
    assert!((yaw + 2.0).abs() < 0.05, "s3 yaw {yaw}");
    // The reversed channel is named, and the rotation is that of the
    // sign-corrected matrix: s2's true yaw of 4 degrees.
    assert_eq!(r[0]["reversed_channel"], "y", "{}", r[0]);
    assert!(r[1]["reversed_channel"].is_null());
    let yaw = r[0]["yaw_deg"].as_f64().unwrap();
    assert!((yaw - 4.0).abs() < 0.05, "s2 yaw {yaw}");
    let table = stdout(&huddle(&[
        "replay",
        dir.to_str().unwrap(),
        "--out",
        tmp.path().join("o2").to_str().unwrap(),
    ]));
    assert!(table.contains("s2.y reversed"), "{table}");
    let out = tmp.path().join("o2");
    let tail = stdout(&huddle(&["tail", "--once", out.to_str().unwrap()]));
    assert!(tail.contains("polarity: s2.y reversed"), "{tail}");
}

/// Early records are provisional and their relative responses withheld
/// with the reason; the final record of the demo is neither.
#[test]
fn early_records_are_provisional_and_withhold_the_response() {
    let tmp = tempfile::tempdir().unwrap();
    let demo = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/demo");
    let (_, records) = replay(&demo, &tmp.path().join("out"));
    let first = &records[0];
    assert_eq!(first["provisional"], true);
    assert!(first["segments"].as_u64().unwrap() < 20);
    for r in first["relative_response"].as_array().unwrap() {
        assert!(r["rotation_deg"].is_null(), "{r}");
        assert!(
            r["withheld"].as_str().unwrap().starts_with("provisional: "),
            "{r}"
        );
    }
    let last = records.last().unwrap();
    assert_eq!(last["provisional"], false);
    assert_eq!(last["bias_corrected"], true);
    for r in last["relative_response"].as_array().unwrap() {
        assert!(
            r["withheld"].is_null() && r["rotation_deg"].is_number(),
            "{r}"
        );
    }
    let early = tmp.path().join("early");
    std::fs::create_dir(&early).unwrap();
    std::fs::write(
        early.join("estimates.jsonl"),
        serde_json::to_string(first).unwrap() + "\n",
    )
    .unwrap();
    let tail = stdout(&huddle(&["tail", "--once", early.to_str().unwrap()]));
    assert!(tail.contains("PROVISIONAL"), "{tail}");
}

/// Band figures are the mean over every bin of the band in spectra.csv,
/// bins <= 0 included: where that mean is <= 0 the band is missing and
/// says how many bins were <= 0 (the demo's yawed s1.x three-channel
/// estimate used to read -145 dB with 33 dB SNR from its few positive bins).
#[test]
fn band_noise_is_the_mean_over_every_bin() {
    let tmp = tempfile::tempdir().unwrap();
    let demo = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/demo");
    let (csv, records) = replay(&demo, &tmp.path().join("out"));
    let last = records.last().unwrap();
    let f = column(&csv, "freq_hz");
    let mut missing = 0;
    for ch in last["channels"].as_array().unwrap() {
        let id = ch["id"].as_str().unwrap();
        for b in ch["bands"].as_array().unwrap() {
            let (lo, hi) = (
                b["band_hz"][0].as_f64().unwrap(),
                b["band_hz"][1].as_f64().unwrap(),
            );
            let bins: Vec<usize> = (1..f.len()).filter(|&k| f[k] >= lo && f[k] <= hi).collect();
            assert_eq!(b["bins"].as_u64().unwrap() as usize, bins.len());
            for (method, col) in [
                ("three_channel", "noise_three_channel"),
                ("multi_axis", "noise_multi_axis"),
            ] {
                let m = &b[method];
                let values = column(&csv, &format!("{id}.{col}"));
                let mean = bins.iter().map(|&k| values[k]).sum::<f64>() / bins.len() as f64;
                let got = m["noise_mean"].as_f64().unwrap();
                assert!(
                    (got - mean).abs() <= 1e-9 * mean.abs(),
                    "{id} {lo}-{hi} {method}: {got} vs {mean}"
                );
                let bad = bins.iter().filter(|&&k| values[k] <= 0.0).count();
                assert_eq!(m["nonpositive_bins"].as_u64().unwrap() as usize, bad);
                if mean > 0.0 {
                    let want = 10.0 * mean.log10();
                    assert!((m["noise_db"].as_f64().unwrap() - want).abs() < 1e-9);
                    let df = f[1] - f[0];
                    let rms = (mean * bins.len() as f64 * df).sqrt();
                    assert!((m["noise_rms"].as_f64().unwrap() - rms).abs() <= 1e-9 * rms);
                } else {
                    assert!(m["noise_db"].is_null() && m["noise_rms"].is_null());
                    missing += 1;
                }
            }
        }
    }
    assert!(
        missing >= 1,
        "the demo's yawed s1 has three-channel bands <= 0"
    );
    let table = stdout(&huddle(&[
        "replay",
        demo.to_str().unwrap(),
        "--out",
        tmp.path().join("o2").to_str().unwrap(),
    ]));
    assert!(table.contains("3-chan: 692 of 820 bins <= 0"), "{table}");
}

/// Where only two sensors share a channel (the third is biaxial), that
/// channel gets Holcomb's two-sensor estimate, reported as an upper bound:
/// for aligned sensors of equal gain its band mean sits at the truth. (It
/// scatters by about sqrt(S N / K) per bin, so the check is at 20 dB SNR
/// and on the mean over every bin, as records report it.)
#[test]
fn a_channel_two_sensors_share_gets_the_two_sensor_upper_bound() {
    let mut scenario = String::from(
        "seed = 12\nduration_s = 900.0\nsample_rate_hz = 100.0\n[motion]\nbackground_psd = [1.0e-12, 8.0e-13, 6.0e-13]\nbackground_corr = 0.2\nbackground_band_hz = [0.5, 30.0]\n[spectra]\nsegment_len = 512\n[output]\nbands_hz = [[1.0, 10.0]]\n",
    );
    let xyz = "[\"x\", \"y\", \"z\"]";
    scenario += &sensor("s1", xyz, [0.0, 0.0, 0.0], 1.0e-14);
    scenario += &sensor("s2", xyz, [0.0, 0.0, 0.0], 2.0e-14);
    scenario += &sensor("s3", "[\"x\", \"y\"]", [0.0, 0.0, 0.0], 1.0e-14);
    let tmp = tempfile::tempdir().unwrap();
    let dir = simulate(tmp.path(), &scenario);
    let (csv, records) = replay(&dir, &tmp.path().join("out"));
    let (_, truth) = read_truth(&dir);
    for id in ["s1.z", "s2.z"] {
        let est = column(&csv, &format!("{id}.noise_two_sensor_upper_bound"));
        let t = column(&truth, id);
        let f = column(&csv, "freq_hz");
        let bins: Vec<usize> = (1..f.len())
            .filter(|&k| f[k] >= 1.0 && f[k] <= 25.0)
            .collect();
        let mean = |v: &[f64]| bins.iter().map(|&k| v[k]).sum::<f64>() / bins.len() as f64;
        let m = db(mean(est) / mean(t));
        assert!(m.abs() < 0.5, "{id}: two-sensor band mean off by {m:.2} dB");
    }
    let last = records.last().unwrap();
    let z = last["channels"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == "s1.z")
        .unwrap();
    assert!(z["bands"][0]["three_channel"].is_null());
    assert!(z["bands"][0]["two_sensor_upper_bound"]["noise_db"].is_number());
    let x = &last["channels"][0]["bands"][0];
    assert!(x["two_sensor_upper_bound"].is_null() && x["three_channel"].is_object());
    let table = stdout(&huddle(&[
        "replay",
        dir.to_str().unwrap(),
        "--out",
        tmp.path().join("o2").to_str().unwrap(),
    ]));
    let row = table.lines().find(|l| l.starts_with("s1.z")).unwrap();
    assert!(row.contains("<= "), "{row}");
}
