//! Peterson's (1993) New Low and New High Noise Models: ground acceleration
//! PSD in dB re 1 (m/s^2)^2/Hz as `A + B log10(P)` per period band
//! (Peterson, J., Observations and modeling of seismic background noise,
//! USGS Open-File Report 93-322, tables of NLNM and NHNM coefficients).

/// (period from, A, B); each band runs to the next period, the last to 1e5 s.
const NLNM: [(f64, f64, f64); 21] = [
    (0.10, -162.36, 5.64),
    (0.17, -166.70, 0.00),
    (0.40, -170.00, -8.30),
    (0.80, -166.40, 28.90),
    (1.24, -168.60, 52.48),
    (2.40, -159.98, 29.81),
    (4.30, -141.10, 0.00),
    (5.00, -71.36, -99.77),
    (6.00, -97.26, -66.49),
    (10.00, -132.18, -31.57),
    (12.00, -205.27, 36.16),
    (15.60, -37.65, -104.33),
    (21.90, -114.37, -47.10),
    (31.60, -160.58, -16.28),
    (45.00, -187.50, 0.00),
    (70.00, -216.47, 15.70),
    (101.00, -185.00, 0.00),
    (154.00, -168.34, -7.61),
    (328.00, -217.43, 11.90),
    (600.00, -258.28, 26.60),
    (10000.00, -346.88, 48.75),
];

const NHNM: [(f64, f64, f64); 11] = [
    (0.10, -108.73, -17.23),
    (0.22, -150.34, -80.50),
    (0.32, -122.31, -23.87),
    (0.80, -116.85, 32.51),
    (3.80, -108.48, 18.08),
    (4.60, -74.66, -32.95),
    (6.30, 0.66, -127.18),
    (7.90, -93.37, -22.42),
    (15.40, 73.54, -162.98),
    (20.00, -151.52, 10.01),
    (354.80, -206.66, 31.63),
];

const LAST_PERIOD: f64 = 100_000.0;

fn model(table: &[(f64, f64, f64)], period_s: f64) -> Option<f64> {
    if !(table[0].0..=LAST_PERIOD).contains(&period_s) {
        return None;
    }
    let i = table.iter().rposition(|&(p, _, _)| p <= period_s)?;
    let (_, a, b) = table[i];
    Some(a + b * period_s.log10())
}

/// NLNM acceleration PSD at `period_s`, dB re 1 (m/s^2)^2/Hz (0.1 s to 1e5 s).
pub fn nlnm_db(period_s: f64) -> Option<f64> {
    model(&NLNM, period_s)
}

/// NHNM acceleration PSD at `period_s`, dB re 1 (m/s^2)^2/Hz (0.1 s to 1e5 s).
pub fn nhnm_db(period_s: f64) -> Option<f64> {
    model(&NHNM, period_s)
}

/// Converts an acceleration PSD in dB to the given unit's: velocity PSD is
/// the acceleration PSD over (2 pi f)^2. None for other units.
pub fn in_unit_db(accel_db: f64, freq_hz: f64, unit: &str) -> Option<f64> {
    match unit.replace(' ', "").as_str() {
        "m/s^2" | "m/s2" | "m/s**2" => Some(accel_db),
        "m/s" => Some(accel_db - 20.0 * (2.0 * std::f64::consts::PI * freq_hz).log10()),
        _ => None,
    }
}

/// Whether Peterson's models apply to spectra in `unit` (acceleration or
/// velocity): pressure, counts and volts have none.
pub fn apply_to(unit: &str) -> bool {
    in_unit_db(0.0, 1.0, unit).is_some()
}
