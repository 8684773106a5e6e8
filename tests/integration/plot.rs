//! `huddle plot` on the demo fixture: a valid PNG of the requested size
//! whose pixels show the curves, the noise models and the title; SVG; and
//! Peterson's NLNM and NHNM against the published tables.

use std::path::Path;

use crate::common::*;
use huddle::view::plot::noise_models::{in_unit_db, nhnm_db, nlnm_db};

/// Decodes a PNG into (width, height, RGB rows).
fn read_png(path: &Path) -> (u32, u32, Vec<[u8; 3]>) {
    let decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let step = info.color_type.samples();
    let pixels = buf[..info.buffer_size()]
        .chunks_exact(step)
        .map(|p| [p[0], p[1], p[2]])
        .collect();
    (info.width, info.height, pixels)
}

/// `huddle plot OUT -o PNG` at 1200 x 800, with `extra` arguments.
fn plot_demo(out: &Path, png: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "plot",
        out.to_str().unwrap(),
        "-o",
        png.to_str().unwrap(),
        "--width",
        "1200",
        "--height",
        "800",
    ];
    args.extend_from_slice(extra);
    huddle(&args)
}

#[test]
fn the_demo_plot_shows_its_curves() {
    let tmp = tempfile::tempdir().unwrap();
    let demo = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/demo");
    let out = tmp.path().join("out");
    replay(&demo, &out);
    let png = tmp.path().join("noise.png");
    let o = plot_demo(&out, &png, &["--smooth", "1/3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (w, h, px) = read_png(&png);
    assert_eq!((w, h), (1200, 800));
    let count = |rgb: [u8; 3]| px.iter().filter(|&&p| p == rgb).count();
    // The x channels' multi-axis floors (drawn 3 px wide), y and z, and the models.
    for (rgb, what) in [
        ([214, 39, 40], "x"),
        ([31, 119, 180], "y"),
        ([44, 160, 44], "z"),
    ] {
        let n = count(rgb);
        assert!(n > 2000, "{what}: only {n} pixels of its colour");
    }
    // Peterson's models: thin and grey, as ObsPy draws them (issue #24).
    let models = count([150, 150, 150]);
    assert!(
        models > 300,
        "NLNM/NHNM: only {models} pixels of their grey"
    );
    // One legend for the figure, in its strip under the title: the
    // colours (channels) and the line styles (methods) once each.
    // The title: dark text in the top band.
    let dark = px[..(w * 40) as usize]
        .iter()
        .filter(|p| p.iter().all(|&c| c < 80))
        .count();
    assert!(dark > 300, "title pixels: {dark}");
    // Mostly background, not a blank or black image.
    let white = count([255, 255, 255]);
    assert!(
        white > px.len() / 2 && white < px.len() * 98 / 100,
        "{white} white of {}",
        px.len()
    );

    let svg = tmp.path().join("noise.svg");
    let o = huddle(&[
        "plot",
        out.join("spectra.csv").to_str().unwrap(),
        "-o",
        svg.to_str().unwrap(),
        "--by",
        "axis",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.starts_with("<svg") && text.contains("<polyline"),
        "an SVG with lines"
    );
    assert!(text.contains("NLNM"));

    let o = huddle(&[
        "plot",
        demo.join("huddle.toml").to_str().unwrap(),
        "-o",
        png.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("not a huddle spectra.csv"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn peterson_models_match_the_tables() {
    // Peterson (1993), dB re 1 (m/s^2)^2/Hz: A + B log10(P) of the band holding P.
    let close = |a: f64, b: f64| (a - b).abs() < 1e-9;
    assert!(close(nlnm_db(0.1).unwrap(), -162.36 - 5.64));
    assert!(close(nlnm_db(10.0).unwrap(), -132.18 - 31.57));
    assert!(close(nhnm_db(0.1).unwrap(), -108.73 + 17.23));
    assert!(close(nhnm_db(10.0).unwrap(), -93.37 - 22.42));
    // The rounded values usually quoted: -168.0, -163.7, -91.5, -115.8 dB.
    assert_eq!(format!("{:.1}", nlnm_db(0.1).unwrap()), "-168.0");
    assert_eq!(format!("{:.1}", nlnm_db(10.0).unwrap()), "-163.8");
    assert_eq!(format!("{:.1}", nhnm_db(0.1).unwrap()), "-91.5");
    assert_eq!(format!("{:.1}", nhnm_db(10.0).unwrap()), "-115.8");
    assert_eq!(nlnm_db(0.05), None, "defined from 0.1 s");
    assert!(nlnm_db(1e5).is_some() && nlnm_db(2e5).is_none());
    // In velocity the curves drop by 20 log10(2 pi f).
    let v = in_unit_db(-160.0, 1.0, "m/s").unwrap();
    assert!(close(
        v,
        -160.0 - 20.0 * (2.0 * std::f64::consts::PI).log10()
    ));
    assert_eq!(in_unit_db(-160.0, 1.0, "counts"), None);
}

#[test]
fn period_axis_and_truth_overlay() {
    let tmp = tempfile::tempdir().unwrap();
    let demo = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/demo");
    let out = tmp.path().join("out");
    replay(&demo, &out);
    let png = tmp.path().join("period.png");
    let plot = |extra: &[&str]| plot_demo(&out, &png, extra);
    let o = plot(&["--x", "period", "--truth", demo.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (_, _, px) = read_png(&png);
    // The truth is drawn in black, one line per channel.
    let black = px.iter().filter(|&&p| p == [0, 0, 0]).count();
    assert!(black > 3000, "{black} black pixels");
    // A truth.csv on other bins is refused, naming the file.
    let other = tmp.path().join("truth.csv");
    std::fs::write(&other, "freq_hz,s1.x\n0,1\n1,1\n").unwrap();
    let o = plot(&["--truth", other.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("truth.csv"), "{}", stderr(&o));
}

/// Issue #23, item 4: a two-sensor huddle's plot draws Holcomb's estimate
/// and labels it the upper bound it is.
#[test]
fn a_two_sensor_huddle_plots_its_upper_bound() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    replay_two_sensors(&out);
    let svg = tmp.path().join("noise.svg");
    let o = huddle(&[
        "plot",
        out.join("spectra.csv").to_str().unwrap(),
        "-o",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("&lt;= 2-sensor bound") || text.contains("<= 2-sensor bound"),
        "the bound is in the legend"
    );
    // The legend names each method once, and no multi-axis for a huddle
    // that has none; the SNR panel says which estimator it shows.
    assert_eq!(text.matches("2-sensor bound").count(), 1, "one legend");
    assert!(
        !text.contains("multi-axis"),
        "no multi-axis words without it"
    );
    assert!(
        text.contains("SNR dB (three-channel)"),
        "the estimator is named"
    );
}

/// Issue #24, item 5: the history plot has one key for its lines and one
/// for its colours (never a legend over the data), a colour bar with its
/// unit, and 5 % and 95 % drawn differently.
#[test]
fn the_history_plot_has_one_key_and_a_colour_bar() {
    let tmp = tempfile::tempdir().unwrap();
    let demo = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/demo");
    let config = std::fs::read_to_string(demo.join("huddle.toml"))
        .unwrap()
        .replace("[output]", "[output]\nhistory_every_s = 60.0");
    let path = tmp.path().join("hourly.toml");
    std::fs::write(&path, config).unwrap();
    let out = tmp.path().join("out");
    replay_with_config(&demo, &path, &out);
    let svg = tmp.path().join("history.svg");
    let o = huddle(&[
        "plot",
        out.to_str().unwrap(),
        "--history",
        "-o",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&svg).unwrap();
    // SVG text elements hold their words on a line of their own.
    let texts = |t: &str| text.lines().filter(|l| l.trim() == t).count();
    for once in [
        "median",
        "95 %",
        "5 %",
        "NLNM, NHNM",
        "of intervals",
        "s2.y",
    ] {
        assert_eq!(texts(once), 1, "{once:?} once: one key");
    }
}

/// Issue #39, defect 13: a record whose `window_start` is not ASCII (a
/// byte slice cut a character: a panic) is drawn and tailed, not a panic.
#[test]
fn a_window_start_that_is_not_ascii_is_no_panic() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/demo");
    let out = tmp.path().join("out");
    crate::common::replay_ok(&dir, &out, &[]);
    let path = out.join("estimates.jsonl");
    // A character across byte 10 (the tail's date) and byte 19 (the
    // plot's time to the second).
    let odd = "2026-06-0\u{e9}T00:00:\u{e9}0Z";
    let text: String = std::fs::read_to_string(&path)
        .unwrap()
        .lines()
        .map(|l| {
            let mut r: serde_json::Value = serde_json::from_str(l).unwrap();
            r["window_start"] = odd.into();
            r["window_end"] = odd.into();
            format!("{r}\n")
        })
        .collect();
    std::fs::write(&path, text).unwrap();
    let svg = tmp.path().join("p.svg");
    let o = crate::common::huddle(&["plot", out.to_str().unwrap(), "-o", svg.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = crate::common::huddle(&["tail", "--once", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}
