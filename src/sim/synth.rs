//! Gaussian stationary processes with an exact spectrum, drawn in the
//! frequency domain: each bin gets an independent complex normal of the
//! variance its PSD asks for, then one inverse real FFT gives the series.
//! The record is periodic, so every bin is exact (no filter transients).

use nalgebra::{Matrix3, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use realfft::RealFftPlanner;
use rustfft::num_complex::Complex64;

/// An independent random stream per purpose, so adding a sensor or channel
/// leaves the others' draws unchanged.
pub fn rng(seed: u64, stream: u64) -> ChaCha8Rng {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    r.set_stream(stream);
    r
}

fn complex_normal(rng: &mut ChaCha8Rng) -> Complex64 {
    let re: f64 = StandardNormal.sample(rng);
    let im: f64 = StandardNormal.sample(rng);
    Complex64::new(re, im) * std::f64::consts::FRAC_1_SQRT_2
}

/// The frequency grid of an `n`-sample record: bin k is at k fs / n.
pub struct Grid {
    pub n: usize,
    pub fs: f64,
}

impl Grid {
    pub fn bins(&self) -> usize {
        self.n / 2 + 1
    }

    pub fn freq(&self, k: usize) -> f64 {
        k as f64 * self.fs / self.n as f64
    }

    /// Whether bin k is the (real) Nyquist bin.
    fn is_nyquist(&self, k: usize) -> bool {
        self.n % 2 == 0 && k == self.n / 2
    }

    /// Scale from one-sided PSD to the variance of an unnormalised DFT bin.
    fn scale(&self) -> f64 {
        self.n as f64 * self.fs / 2.0
    }

    /// DFT bins of a scalar process with one-sided PSD `psd(f)`. DC is 0:
    /// the processes are zero-mean.
    pub fn scalar(&self, rng: &mut ChaCha8Rng, psd: impl Fn(f64) -> f64) -> Vec<Complex64> {
        let s = self.scale();
        (0..self.bins())
            .map(|k| {
                if k == 0 {
                    return Complex64::new(0.0, 0.0);
                }
                let w = if self.is_nyquist(k) {
                    Complex64::new(StandardNormal.sample(rng), 0.0)
                } else {
                    complex_normal(rng)
                };
                w * (s * psd(self.freq(k))).sqrt()
            })
            .collect()
    }

    /// DFT bins of a 3-D process with spectral matrix `matrix(f)`
    /// (real, symmetric, positive semi-definite).
    pub fn vector(
        &self,
        rng: &mut ChaCha8Rng,
        matrix: impl Fn(f64) -> Matrix3<f64>,
    ) -> Vec<[Complex64; 3]> {
        let s = self.scale();
        (0..self.bins())
            .map(|k| {
                let zero = Complex64::new(0.0, 0.0);
                let w: [Complex64; 3] = std::array::from_fn(|_| {
                    if self.is_nyquist(k) {
                        Complex64::new(StandardNormal.sample(rng), 0.0)
                    } else {
                        complex_normal(rng)
                    }
                });
                if k == 0 {
                    return [zero; 3];
                }
                let l = matrix_sqrt(&(matrix(self.freq(k)) * s));
                std::array::from_fn(|a| (0..3).map(|b| w[b] * l[(a, b)]).sum())
            })
            .collect()
    }

    /// The real series of DFT bins (consumes the bins).
    pub fn to_series(&self, mut bins: Vec<Complex64>) -> Vec<f64> {
        bins[0].im = 0.0;
        if self.n % 2 == 0 {
            bins[self.n / 2].im = 0.0;
        }
        let ifft = RealFftPlanner::<f64>::new().plan_fft_inverse(self.n);
        let mut out = vec![0.0; self.n];
        ifft.process(&mut bins, &mut out)
            .expect("DC and Nyquist bins are real");
        let norm = 1.0 / self.n as f64;
        out.iter_mut().for_each(|x| *x *= norm);
        out
    }
}

/// A square root L (L L^T = S) of a symmetric positive semi-definite matrix:
/// Cholesky where it exists, else from the eigen-decomposition.
pub fn matrix_sqrt(s: &Matrix3<f64>) -> Matrix3<f64> {
    if s.iter().all(|&x| x == 0.0) {
        return Matrix3::zeros();
    }
    if let Some(c) = s.cholesky() {
        return c.l();
    }
    let e = s.symmetric_eigen();
    let d = Vector3::from_iterator(e.eigenvalues.iter().map(|&v| v.max(0.0).sqrt()));
    e.eigenvectors * Matrix3::from_diagonal(&d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn white_noise_has_the_requested_variance() {
        let g = Grid {
            n: 1 << 16,
            fs: 100.0,
        };
        let x = g.to_series(g.scalar(&mut rng(3, 0), |_| 2e-4));
        let var = x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64;
        // variance = PSD x bandwidth = 2e-4 x 50 Hz
        assert!((var / 1e-2 - 1.0).abs() < 0.02, "{var}");
    }

    #[test]
    fn matrix_sqrt_of_singular_matrix() {
        let s = Matrix3::new(1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0);
        let l = matrix_sqrt(&s);
        assert!((l * l.transpose() - s).norm() < 1e-12);
    }
}
