//! Outputs pinned byte for byte: the demo and a miniSEED huddle with its
//! StationXML, replayed at full speed and paced (the daemon's path, with
//! spectra.csv at every update), against digests taken from the code
//! before the layers were rebuilt (`tests/data/golden/digests.txt`). A
//! refactor must leave every one of them as it was; a change of results
//! is blessed on purpose with `HUDDLE_BLESS=1 cargo test golden`, and says
//! why in its commit.

use std::path::{Path, PathBuf};

use crate::common::{huddle, stderr, stdout};

const DIGESTS: &str = "tests/data/golden/digests.txt";

/// FNV-1a, 64 bits: a change of any byte changes it (this is a tripwire,
/// not a signature), with the length beside it.
fn digest(bytes: &[u8]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x} {}", bytes.len())
}

fn run(name: &str, args: &[&str], out: &Path) -> String {
    let o = huddle(args);
    assert!(o.status.success(), "{name}: {}", stderr(&o));
    // The summary names the output directory, which is a temp dir.
    stdout(&o).replace(out.to_str().unwrap(), "OUT")
}

/// Every pinned output as `case/file digest length`.
fn outputs(tmp: &Path) -> Vec<String> {
    let mut lines = Vec::new();
    let mut add = |case: &str, file: &str, bytes: &[u8]| {
        lines.push(format!("{case}/{file} {}", digest(bytes)));
    };
    let read = |p: PathBuf| std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let files = ["estimates.jsonl", "spectra.csv", "noise-history.jsonl"];

    let demo = tmp.join("demo");
    let table = run(
        "demo",
        &["replay", "fixtures/demo", "--out", demo.to_str().unwrap()],
        &demo,
    );
    add("demo", "stdout", table.as_bytes());
    for f in files {
        add("demo", f, &read(demo.join(f)));
    }

    let mseed = tmp.join("mseed");
    let table = run(
        "mseed",
        &[
            "replay",
            "tests/data/mseed/huddle",
            "--inventory",
            "tests/data/mseed/huddle/station.xml",
            "--out",
            mseed.to_str().unwrap(),
        ],
        &mseed,
    );
    add("mseed", "stdout", table.as_bytes());
    for f in files {
        add("mseed", f, &read(mseed.join(f)));
    }

    // Paced: the health counters of the rolling records depend on how far
    // each reader had got, so only the final record is pinned.
    let paced = tmp.join("paced");
    run(
        "paced",
        &[
            "replay",
            "fixtures/demo",
            "--speed",
            "2000",
            "--out",
            paced.to_str().unwrap(),
        ],
        &paced,
    );
    let records = read(paced.join("estimates.jsonl"));
    let last = String::from_utf8(records).unwrap();
    add(
        "paced",
        "final-record",
        last.lines().last().unwrap().as_bytes(),
    );
    for f in &files[1..] {
        add("paced", f, &read(paced.join(f)));
    }
    lines
}

#[test]
fn replay_outputs_are_byte_identical_to_the_pinned_ones() {
    let tmp = tempfile::tempdir().unwrap();
    let now = outputs(tmp.path());
    if std::env::var_os("HUDDLE_BLESS").is_some() {
        std::fs::create_dir_all(Path::new(DIGESTS).parent().unwrap()).unwrap();
        std::fs::write(DIGESTS, now.join("\n") + "\n").unwrap();
        return;
    }
    let pinned = std::fs::read_to_string(DIGESTS).unwrap();
    let pinned: Vec<&str> = pinned.lines().collect();
    let changed: Vec<String> = now
        .iter()
        .filter(|l| !pinned.contains(&l.as_str()))
        .cloned()
        .collect();
    assert!(
        changed.is_empty(),
        "outputs differ from {DIGESTS}: {changed:?}; if the change is meant, bless it (HUDDLE_BLESS=1) and say why"
    );
    assert_eq!(now.len(), pinned.len(), "the pinned cases are all there");
}
