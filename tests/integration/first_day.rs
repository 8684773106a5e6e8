//! Issue #24: the first day in the field. No command writes over someone
//! else's data, every account of where replay writes agrees, and
//! `check-config` knows the inventory.

use std::path::Path;
use std::process::Command;

use crate::common::{huddle, stderr, stdout};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// `huddle <command> <input> --out <out> <extra>...`.
fn into(command: &str, input: &Path, out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        command,
        input.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    huddle(&args)
}

/// Three of the infrasound loggers' files, copied into `dir`.
fn three_loggers(dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    for f in ["GEM01.mseed", "GEM02.mseed", "GEM03.mseed"] {
        std::fs::copy(
            root().join("tests/data/infrasound/mseed").join(f),
            dir.join(f),
        )
        .unwrap();
    }
}

/// `simulate` into a directory that is not empty is refused, naming what
/// it holds, and nothing in it is touched; `--force` writes anyway.
#[test]
fn simulate_refuses_a_directory_that_is_not_empty_without_force() {
    let tmp = tempfile::tempdir().unwrap();
    let scenario = root().join("config/scenario.toml");
    let out = tmp.path().join("recording");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("s1.bin"), b"a day of field data").unwrap();
    let o = into("simulate", &scenario, &out, &[]);
    assert_eq!(o.status.code(), Some(64), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("not empty (it holds s1.bin)") && stderr(&o).contains("--force"),
        "{}",
        stderr(&o)
    );
    assert_eq!(
        std::fs::read(out.join("s1.bin")).unwrap(),
        b"a day of field data"
    );
    let o = into("simulate", &scenario, &out, &["--force"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// `replay --out` into a directory of other files is refused (the data
/// directory itself, say); into its own earlier outputs it runs again.
#[test]
fn replay_refuses_a_directory_of_other_files_and_reruns_into_its_own() {
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("data");
    three_loggers(&data);
    let o = into("replay", &data, &data, &[]);
    assert_eq!(o.status.code(), Some(64), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("not empty (it holds GEM01.mseed, GEM02.mseed, GEM03.mseed)"),
        "{}",
        stderr(&o)
    );
    assert_eq!(
        std::fs::read_dir(&data).unwrap().count(),
        3,
        "nothing written"
    );
    let out = tmp.path().join("out");
    for _ in 0..2 {
        let o = into("replay", &data, &out, &[]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    std::fs::write(out.join("notes.txt"), b"mine").unwrap();
    let o = into("replay", &data, &out, &[]);
    assert_eq!(o.status.code(), Some(64), "{}", stderr(&o));
    let o = into("replay", &data, &out, &["--force"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read(out.join("notes.txt")).unwrap(), b"mine");
}

/// README, `replay --help` and `check-config` tell one rule for where a
/// replay writes without `--out`, and a replay follows it: the directory's
/// name for a directory of miniSEED, the directory the files are in for
/// files, the config's stem for a config.
#[test]
fn readme_help_and_check_config_agree_on_where_replay_writes() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let help = stdout(&huddle(&["replay", "--help"]));
    let flat = |t: &str| t.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(flat(&readme).contains("`./huddle-out/<name>`: the name of the first path if it is a directory, its stem if it is a config file, else the name of the directory its files are in"), "README");
    assert!(flat(&help).contains("./huddle-out/<name>, the name of the first PATH if it is a directory, its stem if it is a config file, else the name of the directory its files are in"), "{help}");
    let tmp = tempfile::tempdir().unwrap();
    let cwd = tmp.path();
    three_loggers(&cwd.join("gems"));
    let run = |args: &[&str]| {
        let o = Command::new(env!("CARGO_BIN_EXE_huddle"))
            .args(args)
            .current_dir(cwd)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", stderr(&o));
        stdout(&o)
    };
    run(&["replay", "gems"]);
    assert!(cwd.join("huddle-out/gems/estimates.jsonl").is_file());
    run(&["replay", "gems/GEM01.mseed", "gems/GEM02.mseed"]);
    assert!(
        cwd.join("huddle-out/gems/spectra.csv").is_file(),
        "files: their directory's name"
    );
    let demo = root().join("fixtures/demo/huddle.toml");
    let config = cwd.join("site-a.toml");
    std::fs::write(&config, std::fs::read_to_string(&demo).unwrap()).unwrap();
    let said = run(&["check-config", "site-a.toml"]);
    assert!(
        said.contains("`huddle replay site-a.toml` to huddle-out/site-a"),
        "{said}"
    );
    assert!(said.contains("`huddle run` writes to output.dir"), "{said}");
}

/// `check-config` with `[response]` lists the inventory, every channel's
/// epochs and units, warns of a channel it lacks, and gives no false
/// "no Peterson model" warning.
#[test]
fn check_config_knows_the_inventory() {
    let tmp = tempfile::tempdir().unwrap();
    let data = root().join("tests/data/ppsd");
    let mut text = format!(
        "name = \"anmo\"\nsample_rate_hz = 40.0\n[response]\ninventory = {:?}\n",
        data.join("inventory.xml").display().to_string()
    );
    for (name, id) in [
        ("a", "IU.ANMO.10"),
        ("b", "XX.ANMO.10"),
        ("c", "XX.NONE.10"),
    ] {
        text += &format!(
            "[[sensor]]\nname = \"{name}\"\nformat = \"mseed\"\nid = \"{id}\"\nchannels = [\"BHZ\", \"BH1\", \"BH2\"]\npaths = [{:?}]\n",
            data.join("mseed").display().to_string()
        );
    }
    let config = tmp.path().join("anmo.toml");
    std::fs::write(&config, text).unwrap();
    let o = huddle(&["check-config", config.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let said = stdout(&o);
    assert!(
        said.contains("responses from") && said.contains("(12 channel epochs)"),
        "{said}"
    );
    assert!(said.contains("IU.ANMO.10.BHZ: 2012-03-13T08:10:00 to 2014-08-12T00:00:00 (m/s^2), 2014-08-12T00:00:00 to open (m/s^2)"), "{said}");
    assert!(
        said.contains("warning: XX.NONE.10.BHZ is not in the inventory"),
        "{said}"
    );
    assert!(!said.contains("Peterson"), "{said}");
}

/// Issue #24, the smaller items: `inspect` of a miniSEED file says what it
/// is and what reads it; `plot -o x.jpg` is refused, not given PNG bytes; a
/// missing config exits 78, as the README says.
#[test]
fn the_smaller_first_day_mistakes_get_clear_answers() {
    let mseed = root().join("tests/data/infrasound/mseed/GEM01.mseed");
    let o = huddle(&["inspect", mseed.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(64));
    assert!(
        stderr(&o).contains("this is miniSEED") && stderr(&o).contains("huddle replay"),
        "{}",
        stderr(&o)
    );
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let o = huddle(&[
        "replay",
        root().join("fixtures/demo").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let jpg = tmp.path().join("noise.jpg");
    let o = huddle(&["plot", out.to_str().unwrap(), "-o", jpg.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(64));
    assert!(
        stderr(&o).contains("PNG or SVG, not .jpg"),
        "{}",
        stderr(&o)
    );
    assert!(!jpg.exists());
    let o = huddle(&[
        "check-config",
        tmp.path().join("none.toml").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(78), "{}", stderr(&o));
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    assert!(readme.contains("78 for a config error (a missing or unreadable config too"));
}
