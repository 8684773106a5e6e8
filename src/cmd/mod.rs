//! The subcommands' glue: parse nothing, print results, map errors.

pub mod check_config;
pub mod export;
pub mod inspect;
pub mod plot;
pub mod replay;
pub mod serve;
pub mod simulate;
pub mod tail;

/// Refuses to write `output` where it is one of the command's `inputs`
/// (the same file by any path): a command never overwrites its input.
pub fn refuse_overwriting(
    output: &std::path::Path,
    inputs: &[&std::path::Path],
) -> huddle::error::Result<()> {
    use std::os::unix::fs::MetadataExt;
    let Ok(out) = std::fs::metadata(output) else {
        return Ok(());
    };
    for input in inputs {
        if let Ok(i) = std::fs::metadata(input) {
            if i.dev() == out.dev() && i.ino() == out.ino() {
                return Err(huddle::error::Error::Usage(format!(
                    "{}: that is an input of this command; write the output somewhere else",
                    output.display()
                )));
            }
        }
    }
    Ok(())
}

/// Refuses to write into `dir` when it holds anything but `ours` (the
/// files this command writes, which a rerun replaces), unless `force`: a
/// command never overwrites a directory of someone else's data. `how`
/// names the option that chose `dir`.
pub fn refuse_a_full_directory(
    dir: &std::path::Path,
    ours: &[&str],
    force: bool,
    how: &str,
) -> huddle::error::Result<()> {
    use huddle::error::IoContext;
    if force || !dir.exists() {
        return Ok(());
    }
    if !dir.is_dir() {
        return Err(huddle::error::Error::Usage(format!(
            "{how} {}: not a directory; give a new or empty directory",
            dir.display()
        )));
    }
    let mut others = Vec::new();
    for entry in std::fs::read_dir(dir).at(dir)? {
        let name = entry.at(dir)?.file_name().to_string_lossy().into_owned();
        if !ours.contains(&name.as_str()) {
            others.push(name);
        }
    }
    if others.is_empty() {
        return Ok(());
    }
    others.sort();
    let shown: Vec<&str> = others.iter().take(3).map(String::as_str).collect();
    Err(huddle::error::Error::Usage(format!(
        "{how} {}: not empty (it holds {}{}); give a new or empty directory, or --force to write into it anyway",
        dir.display(),
        shown.join(", "),
        if others.len() > 3 {
            format!(" and {} more", others.len() - 3)
        } else {
            String::new()
        }
    )))
}
