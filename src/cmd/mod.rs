//! The subcommands' glue: parse nothing, print results, map errors.

pub mod check_config;
pub mod export;
pub mod inspect;
pub mod plot;
pub mod replay;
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
