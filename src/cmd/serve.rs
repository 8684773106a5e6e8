//! `huddle serve DIR...`: the daemon's web view over output directories
//! (a replay's, or a copy of a logger's), following their files as
//! `tail` does, until SIGINT or SIGTERM.

use std::net::SocketAddr;
use std::path::PathBuf;

use huddle::error::{Error, Result};
use huddle::view::web::{Site, start};

/// Serves `dirs` on `addr`: one page, or with several an index and a page
/// each, named after their directories.
pub fn run(dirs: &[PathBuf], addr: SocketAddr, token: Option<String>) -> Result<()> {
    let mut sites: Vec<Site> = Vec::new();
    for dir in dirs {
        if !dir.is_dir() {
            return Err(Error::Usage(format!(
                "{}: not a directory; serve takes output directories (a replay's, or a copy of a logger's output.dir)",
                dir.display()
            )));
        }
        sites.push(Site {
            name: huddle::view::web::site_name(dir),
            dir: dir.clone(),
        });
    }
    let token = token.or_else(|| std::env::var("HUDDLE_HTTP_TOKEN").ok());
    let view = start(addr, token, sites)?;
    eprintln!(
        "huddle: serving the web view at http://{}/ (Ctrl-C stops)",
        view.addr
    );
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .map_err(|e| Error::Invalid(format!("cannot start the runtime: {e}")))?;
    runtime.block_on(async {
        use tokio::signal::unix::{SignalKind, signal};
        let (Ok(mut term), Ok(mut int)) = (
            signal(SignalKind::terminate()),
            signal(SignalKind::interrupt()),
        ) else {
            return;
        };
        tokio::select! {
            _ = term.recv() => {},
            _ = int.recv() => {},
        }
    });
    view.stop();
    Ok(())
}
