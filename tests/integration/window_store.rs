//! Issue #25: the rolling window can keep its segments' samples in a file
//! in the output directory and transform a leaving segment again, instead
//! of holding copies of every transform (`spectra.window_store`). The same
//! samples through the same code give the same bits, so every output is
//! byte for byte the one a window in memory gives: through a transient a
//! million times the background that leaves the window (the window summed
//! afresh, from disk), and with transients left out (only accepted
//! segments are kept). Nothing is left in the output directory.

use std::path::Path;

use crate::common::{bundled_scenario, huddle, replay_with_config, simulate, stderr, stdout};

const OUTPUTS: [&str; 3] = ["estimates.jsonl", "spectra.csv", "noise-history.jsonl"];

/// The bundled scenario for 20 minutes, with a 30-segment window (segments
/// leave) and a burst of motion far above the background.
fn scenario() -> String {
    bundled_scenario(&[
        ("duration_s =", "duration_s = 1200.0"),
        ("average_segments =", "average_segments = 30"),
        // 3e-3 peak against a background of 4e-11 unit^2/Hz.
        (
            "[motion]",
            "[[transient]]\nat_s = 300.0\nduration_s = 20.0\nfreq_hz = 3.0\namplitude = 3.0e-3\n\n[motion]",
        ),
    ])
}

/// Replays `fixture` with the window in `store`, transients left out if
/// `gated`; the output dir.
fn replay(fixture: &Path, tmp: &Path, store: &str, gated: bool) -> std::path::PathBuf {
    let config = std::fs::read_to_string(fixture.join("huddle.toml")).unwrap();
    let text = config
        .replace(
            "[spectra]",
            &format!("[spectra]\nwindow_store = \"{store}\""),
        )
        .replace(
            "reject_transients = false",
            &format!("reject_transients = {gated}"),
        );
    assert!(text.contains(&format!("reject_transients = {gated}")));
    let name = format!("{store}-{gated}");
    let cfg = tmp.join(format!("{name}.toml"));
    std::fs::write(&cfg, text).unwrap();
    let out = tmp.join(name);
    let o = replay_with_config(fixture, &cfg, &out);
    assert!(!stderr(&o).contains("window"), "{}", stderr(&o));
    out
}

#[test]
fn a_window_on_disk_gives_every_output_of_one_in_memory_byte_for_byte() {
    let tmp = tempfile::tempdir().unwrap();
    let fixture = simulate(tmp.path(), &scenario());
    for gated in [false, true] {
        let case = if gated { "transients left out" } else { "all" };
        let memory = replay(&fixture, tmp.path(), "memory", gated);
        let disk = replay(&fixture, tmp.path(), "disk", gated);
        let records = std::fs::read_to_string(memory.join("estimates.jsonl")).unwrap();
        assert!(records.lines().count() >= 15, "{case}");
        let last: serde_json::Value =
            serde_json::from_str(records.lines().last().unwrap()).unwrap();
        assert_eq!(
            last["segments_transient"].as_u64().unwrap() > 0,
            gated,
            "{case}: the burst is left out only when asked"
        );
        for file in OUTPUTS {
            let (a, b) = (memory.join(file), disk.join(file));
            if !a.exists() {
                assert!(!b.exists(), "{case}: {file}");
                continue;
            }
            assert!(
                std::fs::read(&a).unwrap() == std::fs::read(&b).unwrap(),
                "{case}: {file} differs"
            );
        }
        // The samples' file was removed as soon as it was open.
        let mut left: Vec<String> = std::fs::read_dir(&disk)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| !OUTPUTS.contains(&n.as_str()))
            .collect();
        left.sort();
        assert!(left.is_empty() || left == ["latest.json"], "{left:?}");
    }
}

#[test]
fn check_config_says_where_the_window_goes_and_what_it_takes() {
    let tmp = tempfile::tempdir().unwrap();
    let fixture = simulate(tmp.path(), &scenario());
    let config = std::fs::read_to_string(fixture.join("huddle.toml")).unwrap();
    let cfg = tmp.path().join("disk.toml");
    std::fs::write(
        &cfg,
        config.replace("[spectra]", "[spectra]\nwindow_store = \"disk\""),
    )
    .unwrap();
    let o = huddle(&["check-config", cfg.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.contains("samples on disk"), "{text}");
    let o = huddle(&[
        "check-config",
        fixture.join("huddle.toml").to_str().unwrap(),
    ]);
    assert!(!stdout(&o).contains("samples on disk"), "{}", stdout(&o));
    // A store that does not exist is named with the ones that do.
    std::fs::write(
        &cfg,
        config.replace("[spectra]", "[spectra]\nwindow_store = \"tape\""),
    )
    .unwrap();
    let o = huddle(&["check-config", cfg.to_str().unwrap()]);
    assert!(!o.status.success());
    let err = stderr(&o);
    assert!(
        err.contains("disk.toml:") && err.contains("`tape`"),
        "{err}"
    );
    assert!(err.contains("`memory`, `disk`"), "{err}");
}
