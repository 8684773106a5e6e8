//! The inventory a config names (`[response] inventory`): read once, and
//! each channel's response picked for the data's time and sampled at the
//! FFT bins, so that the pipeline gets numbers and never a file.

use rustfft::num_complex::Complex64;

use crate::config::{Config, ResponseConfig};
use crate::error::{Error, Result};
use crate::format::response::{ChannelResponses, bad_stage, evaluate, select, unit_of};

/// Every channel of `config` (in layout order): 1/H at each FFT bin of
/// the segment, for the epoch valid at `time_ns` (the latest one when the
/// time is not known). DC is 0, as is any bin where H is 0 or not finite.
pub fn responses_for(
    config: &Config,
    rc: &ResponseConfig,
    time_ns: Option<i64>,
) -> Result<ChannelResponses> {
    let epochs = crate::format::inventory::read(&rc.inventory)?;
    let len = config.spectra.segment_len;
    let bins = len / 2 + 1;
    let mut inverse = Vec::new();
    let mut units: Vec<(String, &'static str)> = Vec::new();
    let in_bands = |f: f64| {
        config
            .output
            .bands_hz
            .iter()
            .find(|[lo, hi]| *lo <= f && f <= *hi)
    };
    let mut valid_until: Option<(String, i64)> = None;
    for id in config.channel_ids() {
        let (r, ends) = select(&epochs, &id, time_ns, &rc.inventory)?;
        if let Some(end) = ends.filter(|&e| valid_until.as_ref().is_none_or(|(_, v)| e < *v)) {
            valid_until = Some((id.clone(), end));
        }
        units.push((id.clone(), unit_of(r, rc.quantity)));
        let mut inv = Vec::with_capacity(bins);
        for k in 0..bins {
            if k == 0 {
                inv.push(Complex64::new(0.0, 0.0));
                continue;
            }
            let f = k as f64 * config.sample_rate_hz / len as f64;
            let h = evaluate(r, rc.quantity, f);
            if h.norm() > 0.0 && h.is_finite() {
                inv.push(h.inv());
                continue;
            }
            // Zero or not a number in a band: every estimate there would
            // be '-' (issue #39); outside the bands the bin is left out.
            if let Some([lo, hi]) = in_bands(f) {
                let stage = match bad_stage(r, f) {
                    Some((n, v)) => format!(" (stage {n} is {v} there)"),
                    None => String::new(),
                };
                return Err(Error::Invalid(format!(
                    "{}: {id}: the response is {h} at {f:.4} Hz, in the band {lo}-{hi} Hz{stage}; fix the inventory, or leave out the band",
                    rc.inventory.display()
                )));
            }
            inv.push(Complex64::new(0.0, 0.0));
        }
        inverse.push(inv);
    }
    // The methods compare channels with each other: like with like.
    let unit = units.first().map_or(rc.quantity.unit(), |u| u.1);
    if let Some((other, u)) = units.iter().find(|u| u.1 != unit) {
        return Err(Error::Invalid(format!(
            "{}: channel {} responds to {unit} but {other} to {u}; a huddle compares sensors of one kind: give the pressure sensors and the seismic ones in separate replays or configs",
            rc.inventory.display(),
            units[0].0
        )));
    }
    Ok(ChannelResponses {
        inverse,
        quantity: rc.quantity,
        unit,
        valid_until,
    })
}
