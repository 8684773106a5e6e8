//! Issue #23, item 7: `huddle replay --ppsd` against ObsPy's own PPSD, on
//! an hour of real data (IU.ANMO.10, made by `tests/data/ppsd/make_ppsd.py`
//! from the ground-motion day, with IU.ANMO.10's real responses).

use std::path::Path;

use crate::common::{column, read_csv, replay_ok};

fn data() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/ppsd")
}

/// Every channel's PSD equals PPSD's, bin by bin before its smoothing and
/// in each of its octave bins after, within 0.01 dB.
#[test]
fn the_ppsd_preset_gives_obspys_ppsd_within_0_01_db() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let inventory = data().join("inventory.xml");
    let o = replay_ok(
        &data().join("mseed"),
        &out,
        &["--inventory", inventory.to_str().unwrap(), "--ppsd"],
    );
    let printed = String::from_utf8_lossy(&o.stdout);
    assert!(printed.contains("CosineTaper"), "{printed}");
    let expected: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data().join("expected.json")).unwrap())
            .unwrap();
    let nfft = expected["nfft"].as_u64().unwrap() as usize;
    let csv = read_csv(&out.join("spectra.csv"));
    let freq = column(&csv, "freq_hz");
    assert_eq!(freq.len(), nfft / 2 + 1, "every bin, from DC");
    assert!((freq[1] - 40.0 / nfft as f64).abs() < 1e-12);
    let channels = expected["channels"].as_object().unwrap();
    assert_eq!(channels.len(), 6);
    let (mut worst_raw, mut worst_binned): (f64, f64) = (0.0, 0.0);
    for (id, want) in channels {
        let db: Vec<f64> = column(&csv, &format!("{id}.psd"))
            .iter()
            .map(|p| 10.0 * p.log10())
            .collect();
        for pair in want["raw"].as_array().unwrap() {
            let (k, ppsd) = (
                pair[0].as_u64().unwrap() as usize,
                pair[1].as_f64().unwrap(),
            );
            let d = (db[k] - ppsd).abs();
            assert!(
                d < 0.01,
                "{id} at {} Hz: huddle {} dB, PPSD {ppsd} dB",
                freq[k],
                db[k]
            );
            worst_raw = worst_raw.max(d);
        }
        for bin in want["binned"].as_array().unwrap() {
            let (lo, hi) = (
                bin[0].as_u64().unwrap() as usize,
                bin[1].as_u64().unwrap() as usize,
            );
            let ppsd = bin[2].as_f64().unwrap();
            let mine = db[lo..=hi].iter().sum::<f64>() / (hi - lo + 1) as f64;
            let d = (mine - ppsd).abs();
            assert!(
                d < 0.01,
                "{id}, bins {lo}..={hi}: huddle {mine} dB, PPSD {ppsd} dB"
            );
            worst_binned = worst_binned.max(d);
        }
    }
    println!("worst: {worst_raw:.2e} dB bin by bin, {worst_binned:.2e} dB in PPSD's octave bins");
}
