//! spectra.csv's text: its columns, and its rows at every bin of the
//! whole record's matrix, estimated and formatted a chunk at a time. Apart
//! from [`super::outputs`], which decides when the file is rewritten,
//! because this is how it reads, and the longest job at a replay's end.

use std::fmt::Write as _;
use std::io::Write;

use crate::pipeline::estimate::{Estimates, Fit, Layout, RelativeResponse, estimate_density};
use crate::pipeline::presence::Density;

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
    m: &Density,
    fitted: Option<Vec<Option<RelativeResponse>>>,
    out: &mut impl Write,
) -> std::io::Result<()> {
    let bands = &layout.band_bins;
    let relative =
        fitted.unwrap_or_else(|| estimate_density(m, layout, bands, Fit::Over(bands)).relative);
    // The columns depend on the layout alone: an estimate of no bins names them.
    let named = estimate_density(m, layout, &[], Fit::Given(relative.clone()));
    out.write_all(spectra_header(layout, &named).as_bytes())?;
    let n = m.all.bins();
    let rows = |piece: usize, text: String| {
        let (from, to) = (piece * PIECE_ROWS, ((piece + 1) * PIECE_ROWS).min(n));
        let part = m.slice(from, to);
        let all: Vec<usize> = (0..to - from).collect();
        let e = estimate_density(&part, layout, &all, Fit::Given(relative.clone()));
        spectra_rows(layout, &e, text)
    };
    in_order_on_two_cores(n.div_ceil(PIECE_ROWS), rows, |text| {
        out.write_all(text.as_bytes())
    })
}

/// Rows a piece of spectra.csv: small enough that the two cores end
/// within a piece of each other (a piece at low bins, where more bins go
/// the slow way, took six times one at high bins), large enough that a
/// piece's matrix and estimates are worth a hand-off.
const PIECE_ROWS: usize = 64;

/// Pieces made and not yet written, at most, on each side (the other
/// core's channel, this one's out of order), besides the two being made:
/// what a live rewrite adds to the daemon's memory is twice this many
/// pieces' text (some 3 MB at nine channels), and two pieces' estimates.
const AHEAD: usize = 8;

/// Makes `pieces` texts with `make(piece, buffer)` on this thread and one
/// other, each taking the next piece not yet taken, and hands them to
/// `write` in order (the buffers written are reused). The final spectra
/// of a replay are written while everything else waits: the two cores
/// share them piece by piece, not half and half.
fn in_order_on_two_cores<E>(
    pieces: usize,
    make: impl Fn(usize, String) -> String + Sync,
    mut write: impl FnMut(&str) -> Result<(), E>,
) -> Result<(), E> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let next = AtomicUsize::new(0);
    let take = || {
        let p = next.fetch_add(1, Ordering::Relaxed);
        (p < pieces).then_some(p)
    };
    std::thread::scope(|s| {
        // The other core's texts; bounded, so that it waits for a slow
        // writer rather than run ahead of it. Dropped on an error, which
        // ends it.
        let (done, made) = std::sync::mpsc::sync_channel::<(usize, String)>(AHEAD);
        // Buffers written, for the other core's next pieces; as many as
        // can wait for it, the rest freed.
        let (spare_tx, spare) = std::sync::mpsc::sync_channel::<String>(AHEAD);
        let (make, take) = (&make, &take);
        s.spawn(move || {
            while let Some(p) = take() {
                let text = make(p, spare.try_recv().unwrap_or_default());
                if done.send((p, text)).is_err() {
                    return;
                }
            }
        });
        let mut ready = std::collections::BTreeMap::new();
        // One buffer kept for this core's next piece.
        let mut mine: Option<String> = None;
        let mut written = 0;
        while written < pieces {
            // Make the next piece here while few wait to be written; else
            // (or when none is left to take) wait for the other core's.
            match (ready.len() < AHEAD).then(take).flatten() {
                Some(p) => {
                    ready.insert(p, make(p, mine.take().unwrap_or_default()));
                }
                None => {
                    let (p, text) = made
                        .recv()
                        .expect("the other core sends each piece it takes");
                    ready.insert(p, text);
                }
            }
            while let Ok((p, text)) = made.try_recv() {
                ready.insert(p, text);
            }
            while let Some(text) = ready.remove(&written) {
                write(&text)?;
                written += 1;
                match mine {
                    None => mine = Some(text),
                    Some(_) => {
                        let _ = spare_tx.try_send(text);
                    }
                }
            }
        }
        Ok(())
    })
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
    // A '+' is only ever an exponent's sign, before its one to three
    // digits: only the last four bytes are looked at (scanning every
    // byte was three quarters of this function's time).
    let tail = text.len().saturating_sub(4);
    match text.as_bytes()[tail..].iter().position(|&c| c == b'+') {
        Some(at) => {
            out.push_str(&text[..tail + at]);
            out.push_str(&text[tail + at + 1..]);
        }
        None => out.push_str(text),
    }
}

/// spectra.csv's rows for every bin of `e`, in `out` (cleared first: a
/// buffer given back, so that its memory is reused).
fn spectra_rows(layout: &Layout, e: &Estimates, mut out: String) -> String {
    let cols = spectra_columns(layout, e);
    let bins = e.psd.first().map_or(0, Vec::len);
    // Up to 24 bytes a field (a comma, a sign and 17 digits with an
    // exponent): grown by doubling, the text was copied three times.
    let fields: usize = (cols.iter())
        .map(|(_, c)| match c {
            Column::Plain(_) => 1,
            Column::Estimate(..) => 3,
        })
        .sum();
    out.clear();
    out.reserve(bins * (fields + 1) * 24);
    // Shortest round-trip digits, several times faster than `{:e}`, which
    // matters when the file is rewritten at every update.
    let mut digits = zmij::Buffer::new();
    let mut field = |out: &mut String, x: Option<f64>| {
        out.push(',');
        if let Some(x) = x.filter(|x| x.is_finite()) {
            push_shortest(out, &mut digits, x);
        }
    };
    for k in 0..bins {
        push_shortest(&mut out, &mut zmij::Buffer::new(), e.freqs[k]);
        for (_, col) in &cols {
            match *col {
                Column::Plain(v) => field(&mut out, v.get(k).copied()),
                Column::Estimate(v, var) => {
                    let x = v.get(k).copied();
                    let bounds = x.and_then(|x| crate::pipeline::estimate::ci90(x, var.at(x, k)));
                    field(&mut out, x);
                    field(&mut out, bounds.map(|b| b[0]));
                    field(&mut out, bounds.map(|b| b[1]));
                }
            }
        }
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::{AHEAD, in_order_on_two_cores, push_shortest};
    use rand::{RngExt, SeedableRng};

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

    /// Looking for the exponent's '+' in the last bytes alone drops every
    /// '+' there is, at any magnitude (random bit patterns, so every
    /// exponent from 1e-308 to 1e308 comes up), and the text reads back.
    #[test]
    fn only_the_exponents_plus_is_dropped() {
        let mut digits = zmij::Buffer::new();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(25);
        let mut checked = 0;
        while checked < 200_000 {
            let x = f64::from_bits(rng.random::<u64>());
            if !x.is_finite() {
                continue;
            }
            let mut out = String::new();
            push_shortest(&mut out, &mut digits, x);
            let whole: String = digits
                .format_finite(x)
                .chars()
                .filter(|&c| c != '+')
                .collect();
            assert_eq!(out, whole, "{x:e}");
            assert_eq!(out.parse::<f64>().unwrap(), x);
            checked += 1;
        }
    }

    /// The pieces come out in order however long each takes, each once,
    /// and a failing write ends the work at once, with its error.
    #[test]
    fn pieces_are_written_in_order_and_a_failed_write_stops_them() {
        let make = |p: usize, mut text: String| {
            // Pieces of uneven length, so the cores overtake each other.
            std::thread::sleep(std::time::Duration::from_micros(
                (p * 7919 % 13) as u64 * 50,
            ));
            text.clear();
            text.push_str(&format!("{p};"));
            text
        };
        for pieces in [0, 1, 2, AHEAD, 3 * AHEAD + 1] {
            let mut all = String::new();
            let r: Result<(), ()> = in_order_on_two_cores(pieces, make, |t| {
                all.push_str(t);
                Ok(())
            });
            assert!(r.is_ok());
            let want: String = (0..pieces).map(|p| format!("{p};")).collect();
            assert_eq!(all, want);
        }
        let mut seen = 0;
        let r = in_order_on_two_cores(100, make, |t| {
            seen += 1;
            if t == "5;" { Err("disk full") } else { Ok(()) }
        });
        assert_eq!(r, Err("disk full"));
        assert_eq!(seen, 6, "nothing is written after the failure");
    }
}
