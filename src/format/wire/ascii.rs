//! ASCII lines (`protocol.md` section 2): `<index>,<ch0>,...[*HH]\r?\n`.
//! Pure functions over one line; the codec finds line ends and counts.

/// The longest line the decoder accepts: 16 channels of long floats fit with
/// room to spare; anything longer is garbage and is skipped.
pub const MAX_LINE_LEN: usize = 1024;

/// One data line: a sample of every channel.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    pub sample_index: u64,
    /// Values in counts (decimal integers or floats as the board sent them).
    pub values: Vec<f64>,
}

/// What a line turned out to be, when it is not data.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LineError {
    #[error("board status line")]
    Status,
    #[error("empty line")]
    Empty,
    #[error("checksum {found:02X} does not match {computed:02X}")]
    Checksum { found: u8, computed: u8 },
    #[error("malformed line: {0}")]
    Malformed(&'static str),
}

fn xor_checksum(bytes: &[u8]) -> u8 {
    bytes.iter().fold(0, |acc, b| acc ^ b)
}

fn hex_digit(b: u8) -> Option<u8> {
    (b as char).to_digit(16).map(|d| d as u8)
}

/// Parses one line without its terminator (`\n`, and `\r` before it).
/// `channels` is the count the config expects; a line with another count is
/// malformed (ASCII lines do not say how many channels the board has).
pub fn parse_line(line: &[u8], channels: usize) -> Result<Line, LineError> {
    let line = line.strip_suffix(b"\r").unwrap_or(line);
    if line.is_empty() {
        return Err(LineError::Empty);
    }
    if line[0] == b'#' {
        return Err(LineError::Status);
    }
    let body = match line.iter().position(|&b| b == b'*') {
        Some(star) => {
            let hex = &line[star + 1..];
            let found = match hex {
                [h, l] => match (hex_digit(*h), hex_digit(*l)) {
                    (Some(h), Some(l)) => h << 4 | l,
                    _ => return Err(LineError::Malformed("checksum is not two hex digits")),
                },
                _ => return Err(LineError::Malformed("checksum is not two hex digits")),
            };
            let body = &line[..star];
            let computed = xor_checksum(body);
            if found != computed {
                return Err(LineError::Checksum { found, computed });
            }
            body
        }
        None => line,
    };
    let text = std::str::from_utf8(body).map_err(|_| LineError::Malformed("not ASCII"))?;
    let mut fields = text.split(',');
    let index = fields.next().unwrap_or("");
    if index.is_empty() || !index.bytes().all(|b| b.is_ascii_digit()) {
        return Err(LineError::Malformed(
            "sample index is not a decimal integer",
        ));
    }
    let sample_index = index
        .parse::<u64>()
        .map_err(|_| LineError::Malformed("sample index exceeds u64"))?;
    let mut values = Vec::with_capacity(channels);
    for field in fields {
        if field.is_empty() {
            return Err(LineError::Malformed("empty field"));
        }
        let v: f64 = field
            .parse()
            .map_err(|_| LineError::Malformed("value is not a decimal number"))?;
        if !v.is_finite() {
            return Err(LineError::Malformed("value is not finite"));
        }
        values.push(v);
    }
    if values.len() != channels {
        return Err(LineError::Malformed(
            "channel count differs from the config",
        ));
    }
    Ok(Line {
        sample_index,
        values,
    })
}

/// Appends one encoded line (with `\n`), integer values printed as integers.
pub fn encode(line: &Line, checksum: bool, out: &mut Vec<u8>) {
    use std::io::Write;
    let start = out.len();
    write!(out, "{}", line.sample_index).unwrap();
    for v in &line.values {
        if v.fract() == 0.0 && v.abs() < 1e15 {
            write!(out, ",{}", *v as i64).unwrap();
        } else {
            write!(out, ",{v:e}").unwrap();
        }
    }
    if checksum {
        let c = xor_checksum(&out[start..]);
        write!(out, "*{c:02X}").unwrap();
    }
    out.push(b'\n');
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn encode_then_parse_round_trips() {
        let line = Line {
            sample_index: 7,
            values: vec![-3.0, 0.25, 1e-9],
        };
        for checksum in [false, true] {
            let mut out = Vec::new();
            encode(&line, checksum, &mut out);
            assert_eq!(out.last(), Some(&b'\n'));
            let parsed = parse_line(&out[..out.len() - 1], 3).unwrap();
            assert_eq!(parsed, line);
        }
    }

    #[test]
    fn wrong_channel_count_is_malformed() {
        assert!(matches!(
            parse_line(b"1,2,3", 3),
            Err(LineError::Malformed(_))
        ));
    }
}
