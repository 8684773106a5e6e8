//! The physical model of a simulated huddle test (Zhu, Au & Wang 2019):
//! a common site motion with a known full-rank spectral matrix, sensors that
//! see it through gain x orientation, and noise with a known PSD.

use nalgebra::{Matrix3, Rotation3, Vector3};
use serde::{Deserialize, Serialize};

/// Below this frequency a 1/f noise term is flat, so the truth is finite at DC.
pub const FLICKER_FLAT_BELOW_HZ: f64 = 1e-3;

/// The motion at the site: broadband background plus lightly damped modes.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct MotionModel {
    /// 3: motion along east, north and up; 2: horizontal only (up is still).
    #[serde(default = "three")]
    pub dims: usize,
    /// Background PSD along each site axis (E, N, U), unit^2/Hz, in its band.
    #[serde(default)]
    pub background_psd: [f64; 3],
    /// Correlation coefficient of the background between any two axes
    /// (|c| < 1 keeps the matrix full rank).
    #[serde(default)]
    pub background_corr: f64,
    /// Band of the background, Hz: 4th-order roll-offs below and above.
    #[serde(default = "default_band")]
    pub background_band_hz: [f64; 2],
    /// Structural modes: each a rank-one resonance along its direction.
    #[serde(default)]
    pub mode: Vec<Mode>,
}

#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Mode {
    pub freq_hz: f64,
    /// Fraction of critical damping, e.g. 0.02.
    pub damping: f64,
    /// PSD at the resonance peak, unit^2/Hz.
    pub peak_psd: f64,
    /// Direction of the modal motion in site axes (normalised here).
    pub direction: [f64; 3],
}

fn three() -> usize {
    3
}
fn default_band() -> [f64; 2] {
    [0.05, 40.0]
}

impl MotionModel {
    /// The one-sided spectral matrix S_Z(f), unit^2/Hz, real and symmetric.
    pub fn spectral_matrix(&self, f: f64) -> Matrix3<f64> {
        let [lo, hi] = self.background_band_hz;
        let shape = if f <= 0.0 {
            0.0
        } else {
            1.0 / (1.0 + (lo / f).powi(4)) / (1.0 + (f / hi).powi(4))
        };
        let mut s = Matrix3::from_fn(|a, b| {
            let level = (self.background_psd[a] * self.background_psd[b]).sqrt();
            if a == b {
                level
            } else {
                level * self.background_corr
            }
        }) * shape;
        for m in &self.mode {
            let d = Vector3::from(m.direction).normalize();
            let r = f / m.freq_hz;
            let h2 = 1.0 / ((1.0 - r * r).powi(2) + (2.0 * m.damping * r).powi(2));
            let peak = 1.0 / (4.0 * m.damping * m.damping);
            s += d * d.transpose() * (m.peak_psd * h2 / peak);
        }
        if self.dims == 2 {
            for i in 0..3 {
                s[(2, i)] = 0.0;
                s[(i, 2)] = 0.0;
            }
        }
        s
    }

    pub fn validate(&self) -> Result<(), String> {
        if !(self.dims == 2 || self.dims == 3) {
            return Err(format!("motion.dims = {}; allowed: 2 or 3", self.dims));
        }
        if self
            .background_psd
            .iter()
            .any(|p| !(p.is_finite() && *p >= 0.0))
        {
            return Err("motion.background_psd: allowed: three numbers >= 0".into());
        }
        if self.background_corr.is_nan() || self.background_corr.abs() >= 1.0 {
            return Err("motion.background_corr: allowed: -1 < corr < 1".into());
        }
        let [lo, hi] = self.background_band_hz;
        if !(lo > 0.0 && hi > lo) {
            return Err(
                "motion.background_band_hz: allowed: [low, high] with 0 < low < high".into(),
            );
        }
        for (i, m) in self.mode.iter().enumerate() {
            if !(m.freq_hz > 0.0 && m.damping > 0.0 && m.damping < 1.0 && m.peak_psd >= 0.0) {
                return Err(format!(
                    "motion.mode[{i}]: allowed: freq_hz > 0, 0 < damping < 1, peak_psd >= 0"
                ));
            }
            if Vector3::from(m.direction).norm() == 0.0 {
                return Err(format!("motion.mode[{i}].direction: must not be zero"));
            }
        }
        Ok(())
    }
}

/// One channel's noise: a white floor with an optional 1/f corner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NoiseModel {
    /// White floor, unit^2/Hz.
    pub floor_psd: f64,
    /// Frequency where the 1/f part equals the floor (0: no 1/f part).
    pub corner_hz: f64,
}

impl NoiseModel {
    /// One-sided PSD in unit^2/Hz.
    pub fn psd(&self, f: f64) -> f64 {
        self.floor_psd * (1.0 + self.corner_hz / f.max(FLICKER_FLAT_BELOW_HZ))
    }
}

/// PSD of the rounding to integer counts, unit^2/Hz: variance q^2/12 spread
/// over 0..fs/2, q = one count in units (valid when noise spans many counts).
pub fn quantisation_psd(counts_per_unit: f64, sample_rate_hz: f64) -> f64 {
    let q = 1.0 / counts_per_unit.abs();
    q * q / (6.0 * sample_rate_hz)
}

/// A sensor's orientation: yaw about up, then pitch about the new north...
/// concretely R = Rz(yaw) Ry(pitch) Rx(roll), mapping sensor axes to site axes.
pub fn orientation(yaw_pitch_roll_deg: [f64; 3]) -> Matrix3<f64> {
    let [y, p, r] = yaw_pitch_roll_deg.map(f64::to_radians);
    Rotation3::from_axis_angle(&Vector3::z_axis(), y).into_inner()
        * Rotation3::from_axis_angle(&Vector3::y_axis(), p).into_inner()
        * Rotation3::from_axis_angle(&Vector3::x_axis(), r).into_inner()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mode_peaks_at_its_frequency_with_its_level() {
        let m = MotionModel {
            dims: 3,
            background_psd: [0.0; 3],
            background_corr: 0.0,
            background_band_hz: [0.1, 10.0],
            mode: vec![Mode {
                freq_hz: 2.0,
                damping: 0.01,
                peak_psd: 1e-6,
                direction: [0.0, 3.0, 4.0],
            }],
        };
        let s = m.spectral_matrix(2.0);
        assert!((s.trace() / 1e-6 - 1.0).abs() < 1e-3);
        assert!((s[(1, 1)] / s.trace() - 9.0 / 25.0).abs() < 1e-12);
        assert!(m.spectral_matrix(20.0).trace() < 1e-9);
    }

    #[test]
    fn flicker_corner_doubles_the_floor() {
        let n = NoiseModel {
            floor_psd: 2.0,
            corner_hz: 0.5,
        };
        assert_eq!(n.psd(0.5), 4.0);
        assert!(n.psd(0.0).is_finite());
    }

    #[test]
    fn yaw_turns_x_towards_north() {
        let r = orientation([90.0, 0.0, 0.0]);
        let x = r * Vector3::x();
        assert!((x - Vector3::y()).norm() < 1e-12);
    }
}
