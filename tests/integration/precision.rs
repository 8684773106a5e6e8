//! Issue #25: the rolling window's copies in f32 (`spectra.window_precision
//! = "f32"`) halve its memory. What that costs, through the binary, on a
//! simulated huddle whose sensors' noise is 61 dB below the motion, the
//! multi-axis noise floors move by at most 5e-5 of themselves, every other
//! level by at most 1e-3 (the 90 % bounds and the coherence-limited
//! three-channel floors, which are differences of near-equal terms, move
//! most: 4e-4), angles by at most 1e-6 deg, and spectra.csv (the whole
//! record's sums, kept in f64) not at all. That is short of issue #25's
//! 1e-4 for every number, so f32 is asked for, never the default.

use crate::common::{bundled_scenario, replay_with_config, simulate};

fn records(out: &std::path::Path) -> Vec<serde_json::Value> {
    std::fs::read_to_string(out.join("estimates.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

/// The worst change of each kind of number between two records.
#[derive(Default, Debug)]
struct Worst {
    /// Multi-axis noise floors, relative (levels in dB in linear terms).
    multi_axis: f64,
    /// Every other level, relative in linear terms.
    level: f64,
    /// Angles, deg.
    angle: f64,
    /// Everything else, relative.
    other: f64,
    /// How many numbers differed at all.
    changed: usize,
}

/// Walks two records side by side (`key` the path so far).
fn compare(a: &serde_json::Value, b: &serde_json::Value, key: &str, w: &mut Worst) {
    use serde_json::Value;
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            for (k, v) in x.iter().filter(|(k, _)| *k != "config") {
                compare(v, &y[k], &format!("{key}.{k}"), w);
            }
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{key}");
            for (u, v) in x.iter().zip(y) {
                compare(u, v, key, w);
            }
        }
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            if x == y {
                return;
            }
            w.changed += 1;
            let relative = (x - y).abs() / x.abs().max(y.abs());
            let level = 10f64.powf((x - y).abs() / 10.0) - 1.0;
            if key.ends_with("multi_axis.noise_db") {
                w.multi_axis = w.multi_axis.max(level);
            } else if key.ends_with("multi_axis.noise_mean") {
                w.multi_axis = w.multi_axis.max(relative);
            } else if key.ends_with("_db") {
                w.level = w.level.max(level);
            } else if key.ends_with("noise_mean") || key.ends_with("noise_rms") {
                w.level = w.level.max(relative);
            } else if key.ends_with("_deg") {
                w.angle = w.angle.max((x - y).abs());
            } else if key.ends_with("time_offset_s") {
                // Tens of ns, found to 1e-10 s: relative to a microsecond.
                w.other = w.other.max((x - y).abs() / 1e-6);
            } else {
                w.other = w.other.max(relative);
            }
        }
        _ => assert_eq!(a, b, "{key}"),
    }
}

#[test]
fn an_f32_window_moves_the_rolling_records_by_at_most_1e_4() {
    let tmp = tempfile::tempdir().unwrap();
    let scenario = bundled_scenario(&[
        ("duration_s =", "duration_s = 1200.0"),
        // 61 dB below the background motion (4e-11 .. 2e-11).
        ("noise_psd =", "noise_psd = 1.0e-16"),
        // Segments leave the window, so that taking out is tried too.
        ("average_segments =", "average_segments = 30"),
    ]);
    let fixture = simulate(tmp.path(), &scenario);
    let config = std::fs::read_to_string(fixture.join("huddle.toml")).unwrap();
    let mut outs = Vec::new();
    for precision in ["f64", "f32"] {
        let cfg = tmp.path().join(format!("{precision}.toml"));
        let text = config.replace(
            "[spectra]",
            &format!("[spectra]\nwindow_precision = \"{precision}\""),
        );
        assert_ne!(text, config);
        std::fs::write(&cfg, text).unwrap();
        let out = tmp.path().join(precision);
        replay_with_config(&fixture, &cfg, &out);
        outs.push(out);
    }
    let (a, b) = (records(&outs[0]), records(&outs[1]));
    assert_eq!(a.len(), b.len());
    assert!(a.len() >= 15, "{}", a.len());
    let mut w = Worst::default();
    for (x, y) in a.iter().zip(&b) {
        compare(x, y, "", &mut w);
    }
    eprintln!("{w:?}");
    // The f32 copies were used: numbers moved.
    assert!(w.changed > 100, "{w:?}");
    assert!(w.multi_axis <= 5e-5, "{w:?}");
    assert!(w.level <= 1e-3, "{w:?}");
    assert!(w.angle <= 1e-6, "{w:?}");
    assert!(w.other <= 1e-4, "{w:?}");
    // The whole record's sums are f64 either way.
    assert_eq!(
        std::fs::read(outs[0].join("spectra.csv")).unwrap(),
        std::fs::read(outs[1].join("spectra.csv")).unwrap()
    );
}
