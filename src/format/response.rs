//! Instrument responses: each channel's transfer function from ground
//! motion to counts, read from StationXML and evaluated as evalresp (and
//! so ObsPy) does: the product of every stage's filter and gain, each
//! stage normalised as evalresp's `norm_resp` does (at its gain's
//! frequency, where that is not the sensitivity's), and asymmetric FIR
//! filters normalised to unity at 0 Hz when their sum is off by more than
//! 2 %. It agrees with ObsPy to 1e-6 dB on every motion response in
//! ObsPy's test data. Removing it turns spectra into (m/s^2)^2/Hz (or
//! velocity, displacement), where Peterson's models apply to any sensor.
//!
//! Why removal is exact for both estimators: channel a records
//! `X_a = H_a U_a`, so `S_ab = H_a conj(H_b) S^U_ab`. Dividing the whole
//! matrix by `H_a conj(H_b)` gives the spectra of U; the three-channel and
//! multi-axis noise of U then equal those of X divided by `|H_a|^2`, since
//! each term of `S_ii - S_ij S_kj^-1 S_ki` carries the same `H_i conj(H_i)`.

use std::f64::consts::PI;
use std::path::Path;

use rustfft::num_complex::Complex64;

use super::stationxml::{ChannelEpoch, Filter, PzKind, Response};
use crate::error::{Error, Result};
use crate::time::utc;
use serde::{Deserialize, Serialize};

/// The physical quantity spectra are given in once the response is removed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Quantity {
    /// m/s^2: where Peterson's models and ObsPy's PPSD are.
    #[default]
    Acceleration,
    Velocity,
    Displacement,
}

impl Quantity {
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::Acceleration => "m/s^2",
            Quantity::Velocity => "m/s",
            Quantity::Displacement => "m",
        }
    }

    /// Powers of i*omega that turn this quantity into acceleration.
    pub fn derivatives_to_acceleration(self) -> i32 {
        match self {
            Quantity::Acceleration => 0,
            Quantity::Velocity => 1,
            Quantity::Displacement => 2,
        }
    }
}

/// The pressure unit a response takes in, as its scale to pascals:
/// infrasound sensors, barometers and hydrophones.
fn pressure_of(units: &str) -> Option<f64> {
    match units.trim().to_ascii_uppercase().replace(' ', "").as_str() {
        "PA" | "PASCAL" | "PASCALS" => Some(1.0),
        "HPA" | "MBAR" => Some(100.0),
        "KPA" => Some(1e3),
        "BAR" => Some(1e5),
        "UPA" => Some(1e-6),
        _ => None,
    }
}

/// The unit of the spectra of a channel with response `r`: pascals for a
/// pressure sensor whatever `quantity` asks, else `quantity`'s.
pub fn unit_of(r: &Response, quantity: Quantity) -> &'static str {
    if pressure_of(&r.input_units).is_some() {
        "Pa"
    } else {
        quantity.unit()
    }
}

/// What motion a response takes in: the order of the time derivative of
/// displacement (0 displacement, 1 velocity, 2 acceleration) and the scale
/// of its unit to metres.
fn motion_of(units: &str) -> Option<(i32, f64)> {
    let u = units.trim().to_ascii_uppercase().replace(' ', "");
    let (length, rest) = ["NM", "MM", "CM", "M"]
        .iter()
        .find_map(|p| u.strip_prefix(p).map(|r| (*p, r)))?;
    let scale = match length {
        "NM" => 1e-9,
        "MM" => 1e-3,
        "CM" => 1e-2,
        _ => 1.0,
    };
    let order = match rest {
        "" => 0,
        "/S" | "/SEC" => 1,
        "/S**2" | "/S^2" | "/S2" | "/S/S" | "/SEC**2" | "/SEC^2" | "/SEC/SEC" => 2,
        _ => return None,
    };
    Some((order, scale))
}

/// evalresp's tolerance before it normalises a FIR filter's gain.
const FIR_NORM_TOL: f64 = 0.02;

/// Evaluates one stage, filter and gain, at `f` Hz, as evalresp does
/// (`norm_resp`): a stage whose gain is not given at the sensitivity's
/// frequency `fs` (or a pole-zero stage normalised elsewhere) is taken
/// as its filter normalised to 1 at the gain's frequency, times the gain.
/// So a normalisation factor given at 3 Hz beside a gain at 2 Hz is not
/// used as it is (BW.FURT..EHZ: 0.254 dB), and a FIR whose gain is given
/// at 0 Hz is scaled to 1 there.
fn stage_at(stage: &super::stationxml::Stage, fs: f64, f: f64) -> Complex64 {
    let plain = filter_at(&stage.filter, stage.input_rate, f);
    let Some(gain) = stage.gain else {
        return plain;
    };
    let fg = stage.gain_freq.unwrap_or(0.0);
    let unnormalised = match &stage.filter {
        Filter::PolesZeros {
            kind,
            a0_freq,
            zeros,
            poles,
            ..
        } if fg != fs || *a0_freq != Some(fs) => Some(Filter::PolesZeros {
            kind: *kind,
            a0: 1.0,
            a0_freq: *a0_freq,
            zeros: zeros.clone(),
            poles: poles.clone(),
        }),
        Filter::Coefficients { numerator, .. } if fg != fs && !numerator.is_empty() => {
            Some(stage.filter.clone())
        }
        _ => None,
    };
    if stage.number > 0
        && let Some(filter) = unnormalised
    {
        let at_gain = filter_at(&filter, stage.input_rate, fg).norm();
        if at_gain > 0.0 && at_gain.is_finite() {
            return filter_at(&filter, stage.input_rate, f) / at_gain * gain;
        }
    }
    plain * gain
}

/// Evaluates one filter (without its stage's gain) at `f` Hz.
fn filter_at(filter: &Filter, input_rate: Option<f64>, f: f64) -> Complex64 {
    let w = 2.0 * PI * f;
    let z_of = || {
        let t = 1.0 / input_rate.unwrap_or(1.0);
        Complex64::from_polar(1.0, w * t)
    };
    match filter {
        Filter::PolesZeros {
            kind,
            a0,
            zeros,
            poles,
            ..
        } => {
            let s = match kind {
                PzKind::LaplaceRadians => Complex64::new(0.0, w),
                PzKind::LaplaceHertz => Complex64::new(0.0, f),
                PzKind::Digital => z_of(),
            };
            let num: Complex64 = zeros.iter().map(|z| s - z).product();
            let den: Complex64 = poles.iter().map(|p| s - p).product();
            num / den * a0
        }
        Filter::Coefficients {
            analog,
            symmetric,
            numerator,
            denominator,
        } => {
            if numerator.is_empty() && denominator.is_empty() {
                return Complex64::new(1.0, 0.0);
            }
            let poly = |c: &[f64], x: Complex64| -> Complex64 {
                c.iter()
                    .rev()
                    .fold(Complex64::new(0.0, 0.0), |acc, &v| acc * x + v)
            };
            let (x, num) = match analog {
                Some(PzKind::LaplaceHertz) => {
                    let s = Complex64::new(0.0, f);
                    (s, poly(numerator, s))
                }
                Some(_) => {
                    let s = Complex64::new(0.0, w);
                    (s, poly(numerator, s))
                }
                None => {
                    // Sum of c_k z^-k.
                    let zi = z_of().inv();
                    let mut num = poly(numerator, zi);
                    if denominator.is_empty() {
                        let sum: f64 = numerator.iter().sum();
                        if !symmetric
                            && numerator.len() > 1
                            && sum != 0.0
                            && (sum - 1.0).abs() > FIR_NORM_TOL
                        {
                            num /= sum;
                        }
                    }
                    (zi, num)
                }
            };
            if denominator.is_empty() {
                num
            } else {
                num / poly(denominator, x)
            }
        }
        Filter::None | Filter::Unsupported(_) => Complex64::new(1.0, 0.0),
    }
}

/// The frequency every stage is checked against: the sensitivity's, or
/// without one the last non-zero stage gain frequency (as evalresp).
fn check_freq(r: &Response) -> f64 {
    match (r.sensitivity, r.sensitivity_freq) {
        (Some(v), Some(fs)) if v != 0.0 => fs,
        _ => r
            .stages
            .iter()
            .filter_map(|s| s.gain_freq.filter(|&g| g != 0.0))
            .next_back()
            .unwrap_or(0.0),
    }
}

/// The first stage of `r` whose value at `f` Hz is zero, NaN or infinite,
/// with that value: what makes the whole response so there.
pub fn bad_stage(r: &Response, f: f64) -> Option<(u32, Complex64)> {
    let fs = check_freq(r);
    r.stages
        .iter()
        .map(|s| (s.number, stage_at(s, fs, f)))
        .find(|(_, h)| !(h.is_finite() && h.norm() > 0.0))
}

/// The most poles, or zeros, a pole-zero stage takes, and the most
/// coefficients a FIR or coefficients stage takes: far beyond any
/// instrument's (a few dozen poles, a few thousand taps), and what one
/// evaluation at every bin of a long segment costs in time.
pub const MAX_POLES: usize = 256;
pub const MAX_TAPS: usize = 16_384;

/// A channel's response as counts per unit of `quantity` at `f` Hz.
pub fn evaluate(r: &Response, quantity: Quantity, f: f64) -> Complex64 {
    let mut h = Complex64::new(1.0, 0.0);
    let any_gain = r.stages.iter().any(|s| s.gain.is_some());
    let fs = check_freq(r);
    for s in &r.stages {
        h *= stage_at(s, fs, f);
    }
    if !any_gain {
        h *= r.sensitivity.unwrap_or(1.0);
    }
    // A pressure sensor's spectra stay in pascals.
    if let Some(scale) = pressure_of(&r.input_units) {
        return h / scale;
    }
    // From the input's motion to the wanted one: each derivative is i*omega.
    let (order, scale) = motion_of(&r.input_units).unwrap_or((2, 1.0));
    let want = 2 - quantity.derivatives_to_acceleration();
    let iw = Complex64::new(0.0, 2.0 * PI * f);
    h / scale * iw.powi(order - want)
}

/// Checks that `r` can be evaluated: a motion input and known stages.
fn check(r: &Response, what: &str) -> Result<()> {
    if motion_of(&r.input_units).is_none() && pressure_of(&r.input_units).is_none() {
        return Err(Error::Invalid(format!(
            "{what}: the response's input units are {:?}, neither a motion (m, m/s or m/s**2) nor a pressure (Pa, hPa, kPa, mbar, bar, uPa); huddle needs the response of a seismometer, accelerometer or pressure sensor",
            r.input_units
        )));
    }
    if let Some(s) = r.sensitivity.filter(|s| !s.is_finite() || *s == 0.0) {
        return Err(Error::Invalid(format!(
            "{what}: the overall sensitivity is {s}; a response needs a finite, non-zero one: fix the inventory"
        )));
    }
    for s in &r.stages {
        if let Some(g) = s.gain.filter(|g| !g.is_finite() || *g == 0.0) {
            return Err(Error::Invalid(format!(
                "{what}: stage {} has gain {g}; every stage needs a finite, non-zero gain: fix the inventory",
                s.number
            )));
        }
        match &s.filter {
            Filter::PolesZeros { zeros, poles, .. } if zeros.len().max(poles.len()) > MAX_POLES => {
                return Err(Error::Invalid(format!(
                    "{what}: stage {} has {} poles and {} zeros; huddle takes at most {MAX_POLES} of each: fix the inventory",
                    s.number,
                    poles.len(),
                    zeros.len()
                )));
            }
            Filter::Coefficients {
                numerator,
                denominator,
                ..
            } if numerator.len().max(denominator.len()) > MAX_TAPS => {
                return Err(Error::Invalid(format!(
                    "{what}: stage {} has {} coefficients; huddle takes at most {MAX_TAPS}: fix the inventory",
                    s.number,
                    numerator.len().max(denominator.len())
                )));
            }
            _ => {}
        }
        if let Filter::Unsupported(kind) = &s.filter {
            return Err(Error::Invalid(format!(
                "{what}: stage {} is {kind}, which huddle does not evaluate; give a StationXML with poles and zeros, coefficients or FIR stages",
                s.number
            )));
        }
        let digital = matches!(
            s.filter,
            Filter::PolesZeros {
                kind: PzKind::Digital,
                ..
            } | Filter::Coefficients { analog: None, .. }
        );
        if digital && s.input_rate.is_none_or(|r| r <= 0.0) {
            let trivial = matches!(&s.filter, Filter::Coefficients { numerator, denominator, .. } if numerator.len() <= 1 && denominator.is_empty());
            if !trivial {
                return Err(Error::Invalid(format!(
                    "{what}: digital stage {} has no <Decimation><InputSampleRate>; the inventory is incomplete",
                    s.number
                )));
            }
        }
    }
    Ok(())
}

/// Picks the epoch of `id` (`NET.STA.LOC.CHA`) valid at `time_ns`: its
/// response, and when the epoch ends (None: open).
pub fn select<'a>(
    epochs: &'a [ChannelEpoch],
    id: &str,
    time_ns: Option<i64>,
    inventory: &Path,
) -> Result<(&'a Response, Option<i64>)> {
    let parts: Vec<&str> = id.split('.').collect();
    let matching: Vec<&ChannelEpoch> = epochs
        .iter()
        .filter(|e| {
            [&e.network, &e.station, &e.location, &e.channel]
                .iter()
                .zip(&parts)
                .all(|(a, b)| a.as_str() == *b)
        })
        .collect();
    let span = |e: &ChannelEpoch| {
        format!(
            "{} to {} (line {})",
            e.start_ns.map_or("-".into(), utc),
            e.end_ns.map_or("open".into(), utc),
            e.line
        )
    };
    let chosen = match time_ns {
        Some(t) => {
            let valid: Vec<&&ChannelEpoch> = matching
                .iter()
                .filter(|e| e.start_ns.is_none_or(|s| s <= t) && e.end_ns.is_none_or(|end| t < end))
                .collect();
            // Two epochs at once would make the result depend on their
            // order in the file.
            if let [a, b, ..] = valid[..] {
                return Err(Error::Invalid(format!(
                    "{}: {id} has two epochs at {}: {} and {}; an inventory gives one response per channel and time: fix the epochs",
                    inventory.display(),
                    utc(t),
                    span(a),
                    span(b)
                )));
            }
            valid.first().copied()
        }
        None => matching.iter().max_by_key(|e| e.start_ns),
    };
    let when = time_ns.map_or("(time unknown: the latest epoch)".to_string(), utc);
    let Some(epoch) = chosen else {
        let have = if matching.is_empty() {
            format!(
                "it has no channel {id} (it has {})",
                epochs
                    .iter()
                    .take(12)
                    .map(|e| format!("{}.{}.{}.{}", e.network, e.station, e.location, e.channel))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        } else {
            format!(
                "its epochs of {id} are {}",
                matching
                    .iter()
                    .map(|e| span(e))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        };
        return Err(Error::Invalid(format!(
            "{}: no response for {id} at {when}: {have}; give the inventory of this station for the time of the data",
            inventory.display()
        )));
    };
    let Some(r) = &epoch.response else {
        return Err(Error::Invalid(format!(
            "{}: line {}: channel {id} has no <Response>; give an inventory at the response level",
            inventory.display(),
            epoch.line
        )));
    };
    check(
        r,
        &format!("{}: line {}: {id}", inventory.display(), epoch.line),
    )?;
    Ok((r, epoch.end_ns))
}

/// Per channel (in layout order), 1/H at every FFT bin (made by
/// [`crate::source::inventory::responses_for`]): what the spectra
/// are multiplied by. DC is set to 0 (a response is rarely defined there).
#[derive(Debug, Clone)]
pub struct ChannelResponses {
    pub inverse: Vec<Vec<Complex64>>,
    pub quantity: Quantity,
    /// The unit the spectra are in ([`unit_of`]), one for every channel.
    pub unit: &'static str,
    /// The first of the chosen epochs to end (a channel's id, and when):
    /// data past it were taken through a response no longer valid.
    pub valid_until: Option<(String, i64)>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn motion_units() {
        assert_eq!(motion_of("M/S**2"), Some((2, 1.0)));
        assert_eq!(motion_of("m/s"), Some((1, 1.0)));
        assert_eq!(motion_of("NM/S"), Some((1, 1e-9)));
        assert_eq!(motion_of("M"), Some((0, 1.0)));
        assert_eq!(motion_of("V"), None);
        assert_eq!(motion_of("COUNTS"), None);
        assert_eq!(motion_of("PA"), None);
        assert_eq!(pressure_of("Pa"), Some(1.0));
        assert_eq!(pressure_of("hPa"), Some(100.0));
        assert_eq!(pressure_of("M/S"), None);
    }
}
