//! spectra.csv's text: its columns, and its rows at every bin of the
//! whole record's matrix, estimated and formatted a chunk at a time. Apart
//! from [`super::outputs`], which decides when the file is rewritten,
//! because this is how it reads, and the longest job at a replay's end.

use std::fmt::Write as _;
use std::io::Write;
use std::sync::Arc;

use crate::pipeline::estimate::{
    Estimates, Fit, Layout, RelativeResponse, estimate_fitting, estimate_with,
};
use crate::pipeline::spectra::CsdMatrix;

/// `freq_hz`, then per channel `.psd`, `.noise_three_channel` and (sensors
/// with 2-3 channels) `.noise_three_channel_rotated` and
/// `.noise_multi_axis`, in unit^2/Hz, each followed by
/// its 90 % interval (`_lo90`, `_hi90`); empty where a method has no
/// estimate (or a bound is undefined).
/// A quantity of spectra.csv, read at each row as it is written (a copy
/// of every column would be tens of MB at long segments).
enum Column<'a> {
    /// Its values alone.
    Plain(&'a [f64]),
    /// Its values and their 90 % interval, from the variances.
    Estimate(&'a [f64], Var<'a>),
}

/// The sampling variance of an estimate, per bin.
#[derive(Clone, Copy)]
enum Var<'a> {
    Of(&'a [f64]),
    /// A PSD's: its square over the equivalent number of segments.
    PsdOver(f64),
}

impl Var<'_> {
    fn at(self, value: f64, k: usize) -> f64 {
        match self {
            Var::Of(v) => v.get(k).copied().unwrap_or(f64::NAN),
            Var::PsdOver(k_eff) => value * value / k_eff,
        }
    }
}

/// Writes spectra.csv for `m`: an estimate at every bin, made and written a
/// chunk of rows at a time, so that neither the estimates nor the text of
/// every bin are in memory at once (tens of MB each at long segments). The
/// de-rotated three-channel rotates by the relative responses fit over the
/// bands, as the records do: `fitted`, when the caller has them for `m`,
/// else fit here.
pub(crate) fn write_spectra_csv(
    layout: &Layout,
    m: &Arc<CsdMatrix>,
    fitted: Option<Vec<Option<RelativeResponse>>>,
    out: &mut impl Write,
) -> std::io::Result<()> {
    let bands = &layout.band_bins;
    let relative =
        fitted.unwrap_or_else(|| estimate_fitting(Arc::clone(m), layout, bands, bands).relative);
    // The columns depend on the layout alone: an estimate of no bins names them.
    let named = estimate_with(Arc::clone(m), layout, &[], Fit::Given(relative.clone()));
    out.write_all(spectra_header(layout, &named).as_bytes())?;
    // Each chunk's halves are estimated and formatted on the two cores: the
    // final spectra of a replay are written while everything else waits.
    // A chunk's estimates and text are what each live rewrite adds to the
    // daemon's memory (some 10 MB at 2048 rows of nine channels).
    const CHUNK_ROWS: usize = 1024;
    let rows = |from: usize, to: usize| {
        let part = Arc::new(m.slice(from, to));
        let all: Vec<usize> = (0..to - from).collect();
        let e = estimate_with(part, layout, &all, Fit::Given(relative.clone()));
        spectra_rows(layout, &e)
    };
    let n = m.bins();
    for at in (0..n).step_by(CHUNK_ROWS) {
        let end = (at + CHUNK_ROWS).min(n);
        if end - at < 512 {
            out.write_all(rows(at, end).as_bytes())?;
            continue;
        }
        let mid = at + (end - at) / 2;
        let (first, second) = std::thread::scope(|s| {
            let second = s.spawn(|| rows(mid, end));
            let first = rows(at, mid);
            (first, second.join().expect("formatting rows cannot fail"))
        });
        out.write_all(first.as_bytes())?;
        out.write_all(second.as_bytes())?;
    }
    Ok(())
}

/// spectra.csv's columns for the estimates `e`, in order.
fn spectra_columns<'a>(layout: &Layout, e: &'a Estimates) -> Vec<(String, Column<'a>)> {
    let mut cols: Vec<(String, Column)> = Vec::new();
    for (i, s) in layout.sensors.iter().enumerate() {
        let multi = (2..=3).contains(&s.channels.len());
        for (c, ch) in s.channels.iter().enumerate() {
            let a = s.offset + c;
            let id = format!("{}.{ch}", s.name);
            let (psd, three) = (&e.psd[a], &e.three_channel[a]);
            let three_var = Var::Of(&e.three_channel_var[a]);
            cols.push((
                format!("{id}.psd"),
                Column::Estimate(psd, Var::PsdOver(e.k_eff)),
            ));
            let name = format!("{id}.noise_three_channel");
            cols.push((name, Column::Estimate(three, three_var)));
            if multi {
                let pairs = [
                    (
                        "three_channel_rotated",
                        &e.three_channel_rotated[a],
                        &e.three_channel_rotated_var[a],
                    ),
                    ("multi_axis", &e.multi_axis[a], &e.multi_axis_var[a]),
                ];
                for (method, m, v) in pairs {
                    let name = format!("{id}.noise_{method}");
                    let col = match (m, v) {
                        (Some(m), Some(v)) => Column::Estimate(m, Var::Of(v)),
                        _ => Column::Estimate(&[], Var::Of(&[])),
                    };
                    cols.push((name, col));
                }
            }
            if layout.has_two_sensor(i, c) {
                let name = format!("{id}.noise_two_sensor_upper_bound");
                cols.push((name, Column::Plain(&e.two_sensor[a])));
            }
        }
    }
    cols
}

/// spectra.csv's first line (the columns depend on the layout only; `e`
/// is any estimates of it).
fn spectra_header(layout: &Layout, e: &Estimates) -> String {
    let mut header = String::from("freq_hz");
    for (name, col) in &spectra_columns(layout, e) {
        match col {
            Column::Plain(_) => write!(header, ",{name}").unwrap(),
            Column::Estimate(..) => write!(header, ",{name},{name}_lo90,{name}_hi90").unwrap(),
        }
    }
    header.push('\n');
    header
}

/// Appends the shortest digits that read back as `x` (finite), written as
/// ryu writes them, `1e30` where zmij writes `1e+30`: zmij is twice as
/// fast on its own (21 against 46 ns for a spectra.csv number), and
/// spectra.csv stays byte for byte what it was.
fn push_shortest(out: &mut String, digits: &mut zmij::Buffer, x: f64) {
    let text = digits.format_finite(x);
    // A '+' is only ever an exponent's sign.
    match text.bytes().position(|c| c == b'+') {
        Some(at) => {
            out.push_str(&text[..at]);
            out.push_str(&text[at + 1..]);
        }
        None => out.push_str(text),
    }
}

/// spectra.csv's rows for every bin of `e`.
fn spectra_rows(layout: &Layout, e: &Estimates) -> String {
    let cols = spectra_columns(layout, e);
    // Shortest round-trip digits, several times faster than `{:e}`, which
    // matters when the file is rewritten at every update.
    let rows = |bins: std::ops::Range<usize>| {
        // Up to 24 bytes a field (a comma, a sign and 17 digits with an
        // exponent): grown by doubling, the text was copied three times.
        let fields: usize = (cols.iter())
            .map(|(_, c)| match c {
                Column::Plain(_) => 1,
                Column::Estimate(..) => 3,
            })
            .sum();
        let mut out = String::with_capacity(bins.len() * (fields + 1) * 24);
        let mut digits = zmij::Buffer::new();
        let mut field = |out: &mut String, x: Option<f64>| {
            out.push(',');
            if let Some(x) = x.filter(|x| x.is_finite()) {
                push_shortest(out, &mut digits, x);
            }
        };
        for k in bins {
            push_shortest(&mut out, &mut zmij::Buffer::new(), e.freqs[k]);
            for (_, col) in &cols {
                match *col {
                    Column::Plain(v) => field(&mut out, v.get(k).copied()),
                    Column::Estimate(v, var) => {
                        let x = v.get(k).copied();
                        let bounds =
                            x.and_then(|x| crate::pipeline::estimate::ci90(x, var.at(x, k)));
                        field(&mut out, x);
                        field(&mut out, bounds.map(|b| b[0]));
                        field(&mut out, bounds.map(|b| b[1]));
                    }
                }
            }
            out.push('\n');
        }
        out
    };
    rows(0..e.psd.first().map_or(0, Vec::len))
}

#[cfg(test)]
mod tests {
    use super::push_shortest;

    /// spectra.csv's numbers are the ones ryu wrote before (these are its
    /// outputs), and read back exactly.
    #[test]
    fn numbers_are_written_as_before_in_their_shortest_digits() {
        let cases = [
            (1e30, "1e30"),
            (-4.9911105725155504e135, "-4.9911105725155504e135"),
            (1.5e-7, "1.5e-7"),
            (0.0001, "0.0001"),
            (1e-5, "0.00001"),
            (123.25, "123.25"),
            (0.0, "0.0"),
            (5e-324, "5e-324"),
            (1e15, "1000000000000000.0"),
            (1e16, "1e16"),
            (2.5e-14, "2.5e-14"),
            (499.98779296875, "499.98779296875"),
        ];
        let mut digits = zmij::Buffer::new();
        for (x, want) in cases {
            let mut out = String::new();
            push_shortest(&mut out, &mut digits, x);
            assert_eq!(out, want);
            assert_eq!(out.parse::<f64>().unwrap(), x);
        }
    }
}
