//! The inventory a config names (`[response] inventory`): read once, and
//! each channel's response picked for the data's time and sampled at the
//! FFT bins, so that the pipeline gets numbers and never a file.

use rustfft::num_complex::Complex64;

use crate::config::{Config, ResponseConfig};
use crate::error::{Error, Result};
use crate::format::response::{ChannelResponses, evaluate, select, unit_of};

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
    for id in config.channel_ids() {
        let r = select(&epochs, &id, time_ns, &rc.inventory)?;
        units.push((id.clone(), unit_of(r, rc.quantity)));
        inverse.push(
            (0..bins)
                .map(|k| {
                    if k == 0 {
                        return Complex64::new(0.0, 0.0);
                    }
                    let f = k as f64 * config.sample_rate_hz / len as f64;
                    let h = evaluate(r, rc.quantity, f);
                    if h.norm() > 0.0 && h.is_finite() {
                        h.inv()
                    } else {
                        Complex64::new(0.0, 0.0)
                    }
                })
                .collect(),
        );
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
    })
}
