//! How the text views draw: colour on a terminal, its width and height,
//! and lines cut to the width. Below `tail` and `health`, which share it.

/// How to draw.
#[derive(Debug, Clone, Copy)]
pub struct Style {
    pub color: bool,
    /// Columns to fit (80 at least).
    pub width: usize,
    /// Rows to fit, on a terminal that is redrawn in place (None: as many
    /// as it takes).
    pub rows: Option<usize>,
}

impl Style {
    /// For stdout: colour on a terminal, its width (else `COLUMNS`, else 80).
    pub fn for_stdout() -> Style {
        use std::io::IsTerminal;
        let color = std::io::stdout().is_terminal();
        let mut size = libc::winsize {
            ws_row: 0,
            ws_col: 0,
            ws_xpixel: 0,
            ws_ypixel: 0,
        };
        // SAFETY: TIOCGWINSZ writes a winsize into the struct we pass.
        let terminal =
            color && unsafe { libc::ioctl(libc::STDOUT_FILENO, libc::TIOCGWINSZ, &mut size) } == 0;
        let width = if terminal && size.ws_col > 0 {
            size.ws_col as usize
        } else {
            std::env::var("COLUMNS")
                .ok()
                .and_then(|c| c.parse().ok())
                .unwrap_or(80)
        };
        let rows = (terminal && size.ws_row > 0).then_some(size.ws_row as usize);
        Style { color, width, rows }
    }
}

impl Style {
    fn paint(&self, code: &str, text: &str) -> String {
        if self.color {
            format!("\x1b[{code}m{text}\x1b[0m")
        } else {
            text.to_string()
        }
    }
    pub(crate) fn red(&self, t: &str) -> String {
        self.paint("31;1", t)
    }
    pub(crate) fn yellow(&self, t: &str) -> String {
        self.paint("33", t)
    }
    pub(crate) fn bold(&self, t: &str) -> String {
        self.paint("1", t)
    }
}

/// `line` cut to `width` characters, marked `~` where it was cut (for
/// table rows; notes are wrapped instead).
pub(crate) fn clip_to(line: String, width: usize) -> String {
    if line.chars().count() <= width {
        line
    } else {
        let mut cut: String = line.chars().take(width - 1).collect();
        cut.push('~');
        cut
    }
}
