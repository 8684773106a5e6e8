//! RESP files, evalresp's own format (what `rdseed -R` writes, and the
//! USGS ASL test data use): the channel epochs and response stages of
//! blockettes 50/52 (codes and dates), 53 (poles and zeros), 54
//! (coefficients), 57 (decimation), 58 (gains and the sensitivity) and 61
//! (FIR), into the same shape as StationXML gives, so one evaluator serves
//! both. Response lists (55) and polynomials (62) become stages the
//! evaluator refuses, with the SEED id. Every number is checked; a line
//! that cannot be read is named.

use std::collections::BTreeMap;
use std::path::Path;

use rustfft::num_complex::Complex64;

use super::stationxml::{ChannelEpoch, Filter, PzKind, Response, Stage};
use crate::error::{Error, Result};
use crate::format::response::{MAX_POLES, MAX_TAPS};

/// A stage's parts as its blockettes are met.
#[derive(Default)]
struct Parts {
    /// The blockette that gave the filter (53, 54, 61, 55, 62).
    kind: Option<(u32, char)>,
    a0: Option<f64>,
    a0_freq: Option<f64>,
    zeros: Vec<Complex64>,
    poles: Vec<Complex64>,
    numerator: Vec<f64>,
    denominator: Vec<f64>,
    symmetry: char,
    gain: Option<f64>,
    gain_freq: Option<f64>,
    input_rate: Option<f64>,
    input_units: Option<String>,
}

impl Parts {
    fn stage(self, number: u32) -> Stage {
        let filter = match self.kind {
            Some((53, k)) => Filter::PolesZeros {
                kind: pz_kind(k),
                a0: self.a0.unwrap_or(1.0),
                a0_freq: self.a0_freq,
                zeros: self.zeros,
                poles: self.poles,
            },
            Some((54, k)) => Filter::Coefficients {
                analog: (k != 'D').then(|| pz_kind(k)),
                symmetric: false,
                numerator: self.numerator,
                denominator: self.denominator,
            },
            // Symmetry A: all coefficients; B: odd, C: even (halves).
            Some((61, _)) => super::stationxml::fir(
                self.numerator,
                match self.symmetry {
                    'C' => Some(true),
                    'B' => Some(false),
                    _ => None,
                },
            ),
            Some((55, _)) => Filter::Unsupported("a response list stage (blockette 55)".into()),
            Some((62, _)) => {
                Filter::Unsupported("a Polynomial stage (blockette 62, a non-linear sensor)".into())
            }
            _ => Filter::None,
        };
        Stage {
            number,
            filter,
            gain: self.gain,
            gain_freq: self.gain_freq,
            input_rate: self.input_rate,
        }
    }
}

fn pz_kind(k: char) -> PzKind {
    match k {
        'B' => PzKind::LaplaceHertz,
        'D' => PzKind::Digital,
        _ => PzKind::LaplaceRadians,
    }
}

/// A channel epoch as its blockettes are met.
#[derive(Default)]
struct Epoch {
    codes: [String; 4],
    start_ns: Option<i64>,
    end_ns: Option<i64>,
    line: u32,
    stages: BTreeMap<u32, Parts>,
}

impl Epoch {
    fn finish(self) -> ChannelEpoch {
        let [network, station, location, channel] = self.codes;
        let (mut sensitivity, mut sensitivity_freq) = (None, None);
        let mut input_units = String::new();
        let mut stages = Vec::new();
        for (number, parts) in self.stages {
            if number == 0 {
                (sensitivity, sensitivity_freq) = (parts.gain, parts.gain_freq);
                if parts.kind.is_none() {
                    continue;
                }
                // A filter numbered 0 (a one-stage response written so):
                // its gain is the sensitivity, the filter a stage of its own.
            }
            if input_units.is_empty()
                && let Some(u) = &parts.input_units
            {
                input_units = u.clone();
            }
            let own_gain = number > 0;
            let mut stage = parts.stage(number);
            if !own_gain {
                stage.gain = None;
            }
            stages.push(stage);
        }
        ChannelEpoch {
            network,
            station,
            location,
            channel,
            start_ns: self.start_ns,
            end_ns: self.end_ns,
            response: Some(Response {
                input_units,
                sensitivity,
                sensitivity_freq,
                stages,
            }),
            line: self.line,
        }
    }
}

/// The lines of `text`, ended by LF, CR LF, or CR alone (as RESP files
/// from old Macs are).
fn lines(text: &str) -> Box<dyn Iterator<Item = &str> + '_> {
    if text.contains('\n') {
        Box::new(text.lines())
    } else {
        Box::new(text.split('\r'))
    }
}

/// Whether `text` looks like a RESP file: blockette lines (`B0nnFnn`).
pub fn looks_like_resp(text: &str) -> bool {
    lines(text)
        .take(200)
        .any(|l| l.starts_with("B05") && l.as_bytes().get(4) == Some(&b'F'))
}

/// A RESP date, `YYYY,DDD[,HH:MM:SS[.ffff]]`; `Some(None)` for "No
/// Ending Time"; None if it is not a date.
fn date(v: &str) -> Option<Option<i64>> {
    let v = v.trim();
    if v.is_empty() || v.to_ascii_lowercase().contains("no ending") {
        return Some(None);
    }
    let mut parts = v.split(',');
    let year: i64 = parts.next()?.trim().parse().ok()?;
    let doy: i64 = parts.next()?.trim().parse().ok()?;
    if !(1..=366).contains(&doy) || year < 1900 {
        return None;
    }
    // Some files end open epochs in 2599 or 2999: past what a time in ns
    // holds, and meant as no end at all.
    if year > 2200 {
        return Some(None);
    }
    let mut ns = crate::time::days_from_year_doy(year, doy) * 86_400_000_000_000;
    if let Some(hms) = parts.next() {
        let mut f = hms.trim().split(':');
        let mut next = || f.next().unwrap_or("0").trim().parse::<f64>().ok();
        let (h, m, s) = (next()?, next()?, next()?);
        if !(0.0..24.0).contains(&h) || !(0.0..60.0).contains(&m) || !(0.0..61.0).contains(&s) {
            return None;
        }
        ns += ((h * 3600.0 + m * 60.0 + s) * 1e9).round() as i64;
    }
    Some(Some(ns))
}

/// The blockette and field of the main kind that a dictionary blockette's
/// field stands for (rdseed writes 41 to 48 where the volume used them).
fn dictionary(blockette: u32, field: &str) -> Option<(u32, &'static str)> {
    Some(match (blockette, field) {
        (43, "05") => (53, "03"),
        (43, "06") => (53, "05"),
        (43, "08") => (53, "07"),
        (43, "09") => (53, "08"),
        (43, "11-14") => (53, "10-13"),
        (43, "16-19") => (53, "15-18"),
        (44, "05") => (54, "03"),
        (44, "06") => (54, "05"),
        (44, "09-10") => (54, "08-09"),
        (44, "12-13") => (54, "11-12"),
        (41, "05") => (61, "05"),
        (41, "06") => (61, "06"),
        (41, "09") => (61, "09"),
        (47, "05") => (57, "04"),
        (48, "05") => (58, "04"),
        (48, "06") => (58, "05"),
        (41 | 43 | 44 | 47 | 48, _) => (0, ""),
        _ => return None,
    })
}

/// Parses a RESP file's text; `path` names it in messages.
/// Pushes `v` onto a stage's `to`, which takes at most `most` (of `what`).
fn bounded_push<T>(
    to: &mut Vec<T>,
    v: T,
    most: usize,
    what: &str,
) -> std::result::Result<(), String> {
    if to.len() >= most {
        return Err(format!(
            "a stage of more than {most} {what}, which huddle does not take"
        ));
    }
    to.push(v);
    Ok(())
}

pub fn parse(text: &str, path: &Path) -> Result<Vec<ChannelEpoch>> {
    let mut out = Vec::new();
    let mut current: Option<Epoch> = None;
    // Network, station, location, channel as last given.
    let mut codes: [String; 4] = Default::default();
    // The blockette being read, and the stage it gave (its kind letter
    // comes before its stage number in 53 and 54).
    let (mut blockette_now, mut stage_now, mut kind_now) = (0u32, None::<u32>, 'A');
    let mut dictionary_stage = None::<u32>;
    for (i, raw) in lines(text).enumerate() {
        let line_no = i as u32 + 1;
        let line = raw.trim_end();
        let b = line.as_bytes();
        if b.len() < 7 || b[0] != b'B' || b[4] != b'F' {
            continue;
        }
        let bad = |what: &str| {
            Error::Invalid(format!(
                "{}: line {line_no}: {what}: {line:?}; give a RESP file as rdseed or ObsPy writes it",
                path.display()
            ))
        };
        let blockette: u32 = line[1..4].parse().map_err(|_| bad("no blockette number"))?;
        let key_end = line.find(char::is_whitespace).unwrap_or(line.len());
        let field = &line[5..key_end];
        let rest = line[key_end..].trim();
        // "Label: value" lines; lists ("F10-13") are "i  v1  v2 ...".
        let value = if field.contains('-') {
            rest
        } else {
            rest.split_once(':').map_or(rest, |(_, v)| v).trim()
        };
        let first = |v: &str| -> Result<f64> {
            v.split_whitespace()
                .next()
                .and_then(|t| t.parse::<f64>().ok())
                .filter(|x| x.is_finite())
                .ok_or_else(|| bad("not a number"))
        };
        let row = |v: &str| -> Result<Vec<f64>> {
            v.split_whitespace()
                .skip(1)
                .map(|t| t.parse::<f64>().ok().filter(|x| x.is_finite()))
                .collect::<Option<Vec<f64>>>()
                .ok_or_else(|| bad("not a row of numbers"))
        };
        let code = |v: &str| match v.trim() {
            "??" => String::new(),
            c => c.to_string(),
        };
        if blockette != blockette_now {
            (blockette_now, stage_now) = (blockette, None);
        }
        match (blockette, field) {
            (50, "03") => codes[1] = code(value),
            (50, "16") => codes[0] = code(value),
            (52, "03") => codes[2] = code(value),
            (52, "04") => codes[3] = code(value),
            (52, "22") => {
                if let Some(done) = current.take() {
                    out.push(done.finish());
                }
                current = Some(Epoch {
                    codes: codes.clone(),
                    start_ns: date(value).ok_or_else(|| bad("not a date"))?,
                    line: line_no,
                    ..Default::default()
                });
            }
            (52, "23") => {
                if let Some(e) = current.as_mut() {
                    e.end_ns = date(value).ok_or_else(|| bad("not a date"))?;
                }
            }
            (53 | 54, "03") => kind_now = value.trim().chars().next().unwrap_or('A'),
            (53 | 54, "04") | (55 | 57 | 58 | 61 | 62, "03") => {
                let n = first(value)?;
                if !(0.0..=1000.0).contains(&n) || n.fract() != 0.0 {
                    return Err(bad("a stage number that is not 0 to 1000"));
                }
                stage_now = Some(n as u32);
                if let Some(e) = current.as_mut() {
                    let p = e.stages.entry(n as u32).or_default();
                    if matches!(blockette, 53 | 54 | 55 | 61 | 62) {
                        p.kind.get_or_insert((blockette, kind_now));
                    }
                }
            }
            (60, "04") => {
                let n = first(value)?;
                if !(0.0..=1000.0).contains(&n) || n.fract() != 0.0 {
                    return Err(bad("a stage number that is not 0 to 1000"));
                }
                dictionary_stage = Some(n as u32);
            }
            _ => {
                // Dictionary blockettes (41 to 48, after a 60 that names
                // their stage) say what 61, 53, 54, 57 and 58 say.
                let (blockette, field) = match dictionary(blockette, field) {
                    Some(main) => {
                        stage_now = stage_now.or(dictionary_stage);
                        main
                    }
                    None => (blockette, field),
                };
                let (Some(e), Some(stage)) = (current.as_mut(), stage_now) else {
                    continue; // a header, or fields before a stage number
                };
                let p = e.stages.entry(stage).or_default();
                match (blockette, field) {
                    (53 | 54, "03") => {
                        let kind = value.trim().chars().next().unwrap_or('A');
                        p.kind.get_or_insert((blockette, kind));
                    }
                    (61, _) => {
                        p.kind.get_or_insert((61, 'A'));
                    }
                    _ => {}
                }
                match (blockette, field) {
                    (53, "05") | (54, "05") | (61, "06") => {
                        let unit = value.split_whitespace().next().unwrap_or("");
                        p.input_units.get_or_insert_with(|| unit.to_string());
                    }
                    (53, "07") => p.a0 = Some(first(value)?),
                    (53, "08") => p.a0_freq = Some(first(value)?),
                    (53, "10-13") | (53, "15-18") => {
                        let v = row(value)?;
                        let z = Complex64::new(
                            *v.first().ok_or_else(|| bad("no real part"))?,
                            *v.get(1).ok_or_else(|| bad("no imaginary part"))?,
                        );
                        let to = if field == "10-13" {
                            &mut p.zeros
                        } else {
                            &mut p.poles
                        };
                        bounded_push(to, z, MAX_POLES, "poles or zeros").map_err(|w| bad(&w))?;
                    }
                    (54, "08-09") | (61, "09") | (54, "11-12") => {
                        let to = if field == "11-12" {
                            &mut p.denominator
                        } else {
                            &mut p.numerator
                        };
                        // Bounded as it is read: a file of one FIR of
                        // millions of taps took minutes and 450 MB.
                        let v = *row(value)?.first().ok_or_else(|| bad("no value"))?;
                        bounded_push(to, v, MAX_TAPS, "coefficients").map_err(|w| bad(&w))?;
                    }
                    (61, "05") => p.symmetry = value.trim().chars().next().unwrap_or('A'),
                    (57, "04") => p.input_rate = Some(first(value)?),
                    (58, "04") => p.gain = Some(first(value)?),
                    (58, "05") => p.gain_freq = Some(first(value)?),
                    _ => {}
                }
            }
        }
    }
    if let Some(done) = current.take() {
        out.push(done.finish());
    }
    if out.is_empty() {
        return Err(Error::Invalid(format!(
            "{}: no channel (blockette 52) in this RESP file",
            path.display()
        )));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue #39, defect 17: a FIR of more taps than huddle takes is
    /// refused as it is read, with its line (one of millions of taps was
    /// read whole: minutes and 450 MB before the daemon was ready).
    #[test]
    fn a_fir_of_too_many_taps_is_refused_as_it_is_read() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data/responses/resp/RESP.BW.FURT..EHZ");
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(parse(&text, &path).is_ok());
        let at = text.find("B061F09       1 ").unwrap();
        let many: String = (0..MAX_TAPS + 10)
            .map(|i| format!("B061F09   {i:5} -1.000000E-06\n"))
            .collect();
        let huge = format!("{}{many}{}", &text[..at], &text[at..]);
        let e = parse(&huge, &path).unwrap_err().to_string();
        assert!(
            e.contains(&format!("more than {MAX_TAPS} coefficients")),
            "{e}"
        );
        assert!(e.contains("line "), "{e}");
    }
}
