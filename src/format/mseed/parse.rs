//! Reading records: headers first (cheap, for indexing a file), payloads on
//! demand. Every offset and length read from the bytes is checked.

use super::steim;
use super::{ByteOrder, DataRecord, Encoding, RecordHeader, Samples, SeedId, crc32c_parts};

/// Why the bytes at some offset are not a usable record.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RecordError {
    #[error("not the start of a miniSEED record")]
    NotARecord,
    #[error("truncated: the record needs {need} bytes, {have} are left")]
    Truncated { need: usize, have: usize },
    /// The header is sound, so the record's `length` is known and reading
    /// can go on after it; its payload is not usable.
    #[error("{reason}")]
    Corrupt {
        length: usize,
        id: Option<Box<SeedId>>,
        reason: String,
    },
}

impl RecordError {
    /// Bytes to skip to the next record, where the header said.
    pub fn skip(&self) -> Option<usize> {
        match self {
            RecordError::Corrupt { length, .. } => Some(*length),
            _ => None,
        }
    }
}

fn u16_at(b: &[u8], at: usize, order: ByteOrder) -> u16 {
    let v = [b[at], b[at + 1]];
    match order {
        ByteOrder::Big => u16::from_be_bytes(v),
        ByteOrder::Little => u16::from_le_bytes(v),
    }
}

fn u32_at(b: &[u8], at: usize, order: ByteOrder) -> u32 {
    let v = [b[at], b[at + 1], b[at + 2], b[at + 3]];
    match order {
        ByteOrder::Big => u32::from_be_bytes(v),
        ByteOrder::Little => u32::from_le_bytes(v),
    }
}

fn code(bytes: &[u8]) -> Option<String> {
    let s = std::str::from_utf8(bytes).ok()?;
    let t = s.trim_matches(|c: char| c == ' ' || c == '\0');
    super::is_seed_code(t).then(|| t.to_string())
}

/// ns since 1970 of a calendar instant (`fract_ns` below the second).
fn instant_ns(year: u16, doy: u16, h: u8, m: u8, s: u8, fract_ns: i64) -> Option<i64> {
    if !(1900..=2200).contains(&year) || !(1..=366).contains(&doy) || h > 23 || m > 59 || s > 60 {
        return None;
    }
    let days = crate::time::days_from_year_doy(year as i64, doy as i64);
    Some(
        ((days * 24 + h as i64) * 60 + m as i64) * 60_000_000_000
            + s as i64 * 1_000_000_000
            + fract_ns,
    )
}

/// v2 rate from its factor and multiplier (SEED manual, field 10 and 11).
fn v2_rate(factor: i16, mult: i16) -> f64 {
    let (f, m) = (factor as f64, mult as f64);
    match (factor, mult) {
        (0, _) | (_, 0) => 0.0,
        (f0, m0) if f0 > 0 && m0 > 0 => f * m,
        (f0, _) if f0 > 0 => -f / m,
        (_, m0) if m0 > 0 => -m / f,
        _ => 1.0 / (f * m),
    }
}

/// Parses the header of the record at the start of `b`.
pub fn parse_header(b: &[u8]) -> Result<RecordHeader, RecordError> {
    Ok(locate(b)?.header)
}

/// A header plus where its payload is.
struct Located {
    header: RecordHeader,
    payload: std::ops::Range<usize>,
    order: ByteOrder,
}

fn locate(b: &[u8]) -> Result<Located, RecordError> {
    if b.len() >= 3 && &b[..2] == b"MS" && b[2] == 3 {
        return locate_v3(b);
    }
    locate_v2(b)
}

fn locate_v2(b: &[u8]) -> Result<Located, RecordError> {
    if b.len() < 48 {
        return Err(if b.len() >= 8 && looks_v2(b) {
            RecordError::Truncated {
                need: 48,
                have: b.len(),
            }
        } else {
            RecordError::NotARecord
        });
    }
    if !looks_v2(b) {
        return Err(RecordError::NotARecord);
    }
    // The header's byte order: the one in which the year makes sense.
    let order = [ByteOrder::Big, ByteOrder::Little]
        .into_iter()
        .find(|&o| (1900..=2200).contains(&u16_at(b, 20, o)))
        .ok_or(RecordError::NotARecord)?;
    let id = SeedId {
        station: code(&b[8..13]).ok_or(RecordError::NotARecord)?,
        location: code(&b[13..15]).ok_or(RecordError::NotARecord)?,
        channel: code(&b[15..18]).ok_or(RecordError::NotARecord)?,
        network: code(&b[18..20]).ok_or(RecordError::NotARecord)?,
    };
    let fract = u16_at(b, 28, order);
    let mut start_ns = instant_ns(
        u16_at(b, 20, order),
        u16_at(b, 22, order),
        b[24],
        b[25],
        b[26],
        fract as i64 * 100_000,
    )
    .ok_or(RecordError::NotARecord)?;
    let samples = u16_at(b, 30, order) as usize;
    let mut rate = v2_rate(u16_at(b, 32, order) as i16, u16_at(b, 34, order) as i16);
    let activity = b[36];
    let correction = u32_at(b, 40, order) as i32;
    if activity & 0x02 == 0 {
        start_ns += correction as i64 * 100_000;
    }
    let data_offset = u16_at(b, 44, order) as usize;
    // Blockettes: 1000 (encoding, word order, record length), 1001
    // (microseconds), 100 (exact rate). Offsets must increase: no cycles.
    let mut at = u16_at(b, 46, order) as usize;
    let mut b1000 = None;
    let mut guard = 0;
    while at != 0 && guard < 64 {
        guard += 1;
        if at < 48 || at + 4 > b.len().min(4096) {
            break;
        }
        let kind = u16_at(b, at, order);
        let next = u16_at(b, at + 2, order) as usize;
        match kind {
            1000 if at + 8 <= b.len() => b1000 = Some((b[at + 4], b[at + 5], b[at + 6])),
            1001 if at + 8 <= b.len() => start_ns += (b[at + 5] as i8) as i64 * 1000,
            100 if at + 8 <= b.len() => {
                let r = f32::from_bits(u32_at(b, at + 4, order));
                if r.is_finite() && r > 0.0 {
                    rate = r as f64;
                }
            }
            _ => {}
        }
        if next != 0 && next <= at {
            break;
        }
        at = next;
    }
    let Some((enc, word_order, exp)) = b1000 else {
        return Err(RecordError::NotARecord);
    };
    if !(7..=20).contains(&exp) {
        return Err(RecordError::NotARecord);
    }
    let length = 1usize << exp;
    let header = RecordHeader {
        id,
        start_ns,
        sample_rate_hz: rate,
        samples,
        encoding: Encoding::from_code(enc),
        length,
        version: 2,
        sequence: std::str::from_utf8(&b[0..6])
            .ok()
            .and_then(|s| s.trim().parse().ok())
            .unwrap_or(0),
    };
    if b.len() < length {
        return Err(RecordError::Truncated {
            need: length,
            have: b.len(),
        });
    }
    if samples > 0 && (data_offset < 48 || data_offset >= length) {
        return Err(RecordError::Corrupt {
            length,
            id: Some(Box::new(header.id)),
            reason: format!("data offset {data_offset} lies outside the {length}-byte record"),
        });
    }
    let order = if word_order == 0 {
        ByteOrder::Little
    } else {
        ByteOrder::Big
    };
    Ok(Located {
        header,
        payload: data_offset.min(length)..length,
        order,
    })
}

fn looks_v2(b: &[u8]) -> bool {
    b[..6]
        .iter()
        .all(|&c| c.is_ascii_digit() || c == b' ' || c == 0)
        && matches!(b[6], b'D' | b'R' | b'Q' | b'M')
}

fn locate_v3(b: &[u8]) -> Result<Located, RecordError> {
    if b.len() < 40 {
        return Err(RecordError::Truncated {
            need: 40,
            have: b.len(),
        });
    }
    let le = ByteOrder::Little;
    let sid_len = b[33] as usize;
    let extra_len = u16_at(b, 34, le) as usize;
    let data_len = u32_at(b, 36, le) as usize;
    let length = 40 + sid_len + extra_len + data_len;
    if b.len() < length {
        return Err(RecordError::Truncated {
            need: length,
            have: b.len(),
        });
    }
    let sid = std::str::from_utf8(&b[40..40 + sid_len]).ok();
    let id = sid.and_then(parse_sid);
    let corrupt = |reason: String| RecordError::Corrupt {
        length,
        id: id.clone().map(Box::new),
        reason,
    };
    let stored = u32_at(b, 28, le);
    let computed = crc32c_parts(&[&b[..28], &[0; 4], &b[32..length]]);
    if stored != computed {
        return Err(corrupt(format!(
            "CRC-32C mismatch: the record says {stored:#010x}, its bytes give {computed:#010x}"
        )));
    }
    let start_ns = instant_ns(
        u16_at(b, 8, le),
        u16_at(b, 10, le),
        b[12],
        b[13],
        b[14],
        u32_at(b, 4, le).min(999_999_999) as i64,
    )
    .ok_or_else(|| corrupt("the start time is not a valid date".into()))?;
    let raw_rate = f64::from_le_bytes(b[16..24].try_into().expect("8 bytes"));
    let rate = if raw_rate < 0.0 {
        -1.0 / raw_rate
    } else {
        raw_rate
    };
    let Some(id) = id.clone() else {
        return Err(corrupt(format!(
            "source identifier {:?} is not FDSN:NET_STA_LOC_B_S_SS with codes of up to 8 letters, digits or '-' (and a station)",
            sid.unwrap_or("(not text)")
        )));
    };
    let start = 40 + sid_len + extra_len;
    Ok(Located {
        header: RecordHeader {
            id,
            start_ns,
            sample_rate_hz: if rate.is_finite() { rate } else { 0.0 },
            samples: u32_at(b, 24, le) as usize,
            encoding: Encoding::from_code(b[15]),
            length,
            version: 3,
            sequence: 0,
        },
        payload: start..length,
        order: le,
    })
}

/// `FDSN:NET_STA_LOC_B_S_SS` -> the SEED codes (channel = B S SS).
fn parse_sid(sid: &str) -> Option<SeedId> {
    let rest = sid.strip_prefix("FDSN:")?;
    let parts: Vec<&str> = rest.split('_').collect();
    let [net, sta, loc, band, source, sub] = parts[..] else {
        return None;
    };
    let id = SeedId {
        network: net.into(),
        station: sta.into(),
        location: loc.into(),
        channel: format!("{band}{source}{sub}"),
    };
    id.is_valid().then_some(id)
}

/// Parses and decodes the record at the start of `b`.
pub fn parse_record(b: &[u8]) -> Result<DataRecord, RecordError> {
    let Located {
        header,
        payload,
        order,
    } = locate(b)?;
    let data = &b[payload];
    let n = header.samples;
    let corrupt = |reason: String| RecordError::Corrupt {
        length: header.length,
        id: Some(Box::new(header.id.clone())),
        reason,
    };
    let need = |width: usize| {
        if data.len() < n * width {
            Err(corrupt(format!(
                "{n} samples of {width} bytes do not fit the {}-byte payload",
                data.len()
            )))
        } else {
            Ok(data[..n * width].chunks_exact(width))
        }
    };
    let samples = match header.encoding {
        _ if n == 0 => Samples::Int(Vec::new()),
        None => return Err(corrupt(
            "the payload encoding is not one of int16, int32, float32, float64, Steim-1, Steim-2"
                .into(),
        )),
        Some(Encoding::Int16) => Samples::Int(
            need(2)?
                .map(|c| u16_at(c, 0, order) as i16 as i32)
                .collect(),
        ),
        Some(Encoding::Int32) => {
            Samples::Int(need(4)?.map(|c| u32_at(c, 0, order) as i32).collect())
        }
        Some(Encoding::Float32) => Samples::Float(
            need(4)?
                .map(|c| f32::from_bits(u32_at(c, 0, order)) as f64)
                .collect(),
        ),
        Some(Encoding::Float64) => Samples::Float(
            need(8)?
                .map(|c| {
                    let v: [u8; 8] = c.try_into().expect("8 bytes");
                    f64::from_bits(match order {
                        ByteOrder::Big => u64::from_be_bytes(v),
                        ByteOrder::Little => u64::from_le_bytes(v),
                    })
                })
                .collect(),
        ),
        Some(e @ (Encoding::Steim1 | Encoding::Steim2)) => {
            let level = if e == Encoding::Steim1 { 1 } else { 2 };
            // miniSEED 3 stores Steim frames big-endian whatever the header.
            let order = if header.version == 3 {
                ByteOrder::Big
            } else {
                order
            };
            Samples::Int(steim::decode(data, n, level, order).map_err(|e| corrupt(e.to_string()))?)
        }
    };
    Ok(DataRecord { header, samples })
}

/// One step of reading a file: a record's header at `offset`, or why the
/// bytes there are not one.
pub struct Scanned {
    pub offset: usize,
    pub result: Result<RecordHeader, RecordError>,
}

/// Walks the records of a file's bytes. After bytes that are not a record
/// it looks for the next record start one byte on; a corrupt record with a
/// sound header is skipped whole; a truncated tail ends the walk.
pub fn scan(bytes: &[u8]) -> impl Iterator<Item = Scanned> + '_ {
    let mut at = 0;
    std::iter::from_fn(move || {
        let mut junk_from = None;
        while at < bytes.len() {
            match locate(&bytes[at..]) {
                Ok(l) if junk_from.is_none() => {
                    let offset = at;
                    at += l.header.length;
                    return Some(Scanned {
                        offset,
                        result: Ok(l.header),
                    });
                }
                Ok(_) => break,
                Err(RecordError::NotARecord) => {
                    junk_from.get_or_insert(at);
                    at += 1;
                }
                Err(e) if junk_from.is_none() => {
                    let offset = at;
                    at = match e.skip() {
                        Some(len) => at + len,
                        None => bytes.len(),
                    };
                    return Some(Scanned {
                        offset,
                        result: Err(e),
                    });
                }
                Err(_) => break,
            }
        }
        junk_from.map(|offset| Scanned {
            offset,
            result: Err(RecordError::NotARecord),
        })
    })
}
