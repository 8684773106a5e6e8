//! Regression tests of the faults a hostile review found (crashes, hangs,
//! lost or poisoned estimates, unsafe defaults), each through the binary
//! or the library as the review reached it.

mod common;

use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};

use common::*;

fn demo() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/fixtures/demo"))
}

#[test]
fn usage_mistakes_exit_64() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let o = huddle(&["replay", demo().to_str().unwrap(), "--speed", "fast"]);
    assert_eq!(o.status.code(), Some(64), "{}", stderr(&o));
    let dir = tmp.path().to_str().unwrap();
    for args in [
        vec!["plot", dir, "--smooth", "x"],
        vec!["plot", dir, "--smooth", "0"],
        vec!["plot", dir, "--height", "30"],
        vec!["plot", dir, "--width", "60000", "--height", "60000"],
        vec!["replay"],
        vec!["no-such-command"],
    ] {
        let o = huddle(&args);
        assert_eq!(o.status.code(), Some(64), "{args:?}: {}", stderr(&o));
    }
    assert!(!out.exists());
    assert_eq!(huddle(&["--help"]).status.code(), Some(0));
}

#[test]
fn no_command_overwrites_its_input() {
    let tmp = tempfile::tempdir().unwrap();
    let capture = tmp.path().join("s1.bin");
    std::fs::copy(demo().join("s1.bin"), &capture).unwrap();
    let before = std::fs::read(&capture).unwrap();
    let o = huddle(&[
        "inspect",
        capture.to_str().unwrap(),
        "--samples",
        capture.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(64), "{}", stderr(&o));
    assert!(stderr(&o).contains("input"), "{}", stderr(&o));
    assert_eq!(std::fs::read(&capture).unwrap(), before);
    // The same file by another path.
    let other = tmp.path().join(".").join("s1.bin");
    let o = huddle(&[
        "inspect",
        capture.to_str().unwrap(),
        "--samples",
        other.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(64));
    assert_eq!(std::fs::read(&capture).unwrap(), before);
}

#[test]
fn replay_without_out_writes_under_huddle_out_not_the_configs_output_dir() {
    let tmp = tempfile::tempdir().unwrap();
    let fixture = tmp.path().join("rec");
    std::fs::create_dir(&fixture).unwrap();
    for f in ["s1.bin", "s2.bin", "s3.bin"] {
        std::fs::copy(demo().join(f), fixture.join(f)).unwrap();
    }
    // The recording's config points at a live daemon's output directory.
    let live = tmp.path().join("live");
    std::fs::create_dir(&live).unwrap();
    std::fs::write(live.join("estimates.jsonl"), "{\"live\":true}\n").unwrap();
    let config = std::fs::read_to_string(demo().join("huddle.toml"))
        .unwrap()
        .replace(
            "dir = \"/var/lib/huddle\"",
            &format!("dir = {:?}", live.to_str().unwrap()),
        );
    assert!(config.contains(live.to_str().unwrap()));
    std::fs::write(fixture.join("huddle.toml"), config).unwrap();
    let cwd = tmp.path().join("cwd");
    std::fs::create_dir(&cwd).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_huddle"))
        .args(["replay", fixture.to_str().unwrap()])
        .current_dir(&cwd)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("huddle-out/rec"), "{}", stdout(&o));
    assert!(cwd.join("huddle-out/rec/estimates.jsonl").exists());
    assert_eq!(
        std::fs::read_to_string(live.join("estimates.jsonl")).unwrap(),
        "{\"live\":true}\n"
    );
}

#[test]
fn a_closed_pipe_ends_a_command_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_huddle"))
        .args([
            "inspect",
            demo().join("s1.bin").to_str().unwrap(),
            "--samples",
            "/dev/stdout",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 64];
    child
        .stdout
        .as_mut()
        .unwrap()
        .read_exact(&mut first)
        .unwrap();
    drop(child.stdout.take());
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    child.wait().unwrap();
    assert!(!err.contains("panicked"), "{err}");
}
