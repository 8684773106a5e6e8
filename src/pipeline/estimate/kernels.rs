//! The arithmetic of one bin: `S_kj^-1` of a pair of sensors, the
//! multi-axis noise of a sensor from it, Sleeman's three-channel estimate
//! and the relative response `S_ik S_jk^-1`. Apart from the rest so that
//! what each costs per bin, and that the lean kernels give the bits of the
//! matrix code they replaced, can be read and tested on its own.

use nalgebra::{Const, DimMin, Matrix3, SMatrix};
use rustfft::num_complex::Complex64;

/// One bin's full cross-spectral matrix (row-major), from a gathered tile.
#[derive(Clone, Copy)]
pub(super) struct Bin<'a> {
    pub(super) c: usize,
    pub(super) s: &'a [Complex64],
}

impl Bin<'_> {
    #[inline]
    pub(super) fn get(&self, a: usize, b: usize) -> Complex64 {
        self.s[a * self.c + b]
    }
}

pub(super) fn block<const N: usize>(m: Bin, a: usize, b: usize) -> SMatrix<Complex64, N, N> {
    SMatrix::from_fn(|r, c| m.get(a + r, b + c))
}

/// `S_kj^-1` of the sensors at offsets `oj`, `ok` (None where it is
/// singular) and the pivot-ratio estimate of its condition number: what
/// every sensor whose multi-axis noise is estimated from that pair needs,
/// so computed once per pair and bin (the same input into the same code
/// gives the same bits, however many sensors share it).
#[derive(Clone, Copy)]
pub(super) struct PairInverse {
    /// The inverse, in the top-left N x N block.
    pub(super) inv: Option<Matrix3<Complex64>>,
    pub(super) cond: f64,
}

pub(super) fn pair_inverse<const N: usize>(m: Bin, oj: usize, ok: usize) -> PairInverse
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let skj = block::<N>(m, ok, oj);
    let lu = skj.lu();
    let u = lu.u();
    let pivots: [f64; N] = std::array::from_fn(|d| u[(d, d)].norm());
    let max = pivots.iter().cloned().fold(0.0, f64::max);
    let min = pivots.iter().cloned().fold(f64::INFINITY, f64::min);
    let cond = if min > 0.0 { max / min } else { f64::INFINITY };
    let inv = lu.try_inverse().map(|inv| {
        let mut out = Matrix3::zeros();
        out.fixed_view_mut::<N, N>(0, 0).copy_from(&inv);
        out
    });
    PairInverse { inv, cond }
}

/// Multi-axis noise of the sensor at offset `oi` from the sensors at `oj`,
/// `ok`: the diagonal of `S_ii - S_ij S_kj^-1 S_ki`; per channel the
/// product `Cov(u)_cc Cov(v)_cc` its sampling variance needs (see
/// [`estimate`]); and the condition estimate of `S_kj`.
pub(super) fn multi_axis_bin<const N: usize>(
    m: Bin,
    oi: usize,
    oj: usize,
    ok: usize,
) -> ([f64; N], [f64; N], f64)
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    noise_with::<N>(m, pair_inverse::<N>(m, oj, ok), oi, oj, ok)
}

/// As [`multi_axis_bin`], with the pair's `S_kj^-1` given: a lean kernel
/// on fixed-size arrays, with no matrix built or allocated, the diagonal
/// terms as dot products, and `S_ij P` taken once for both places it is
/// used. The results are the bits of the matrix code it replaced
/// (`noise_with_matrices` in the tests checks it on random matrices):
///
/// - [`noise_kernel`] with `EXACT` sums each product in nalgebra's order
///   with its operations, products by one included (see [`dot`]);
/// - without them it is three times faster. A product by one changes a
///   finite value at most in the sign of a zero, and such a difference
///   survives sums and products only in a result that is itself zero. So
///   where every input is finite and small enough that no product of five
///   can overflow, and no result that the outputs take is zero, the fast
///   kernel's results are the exact one's; otherwise the exact one runs.
pub(super) fn noise_with<const N: usize>(
    m: Bin,
    pair: PairInverse,
    oi: usize,
    oj: usize,
    ok: usize,
) -> ([f64; N], [f64; N], f64) {
    let Some(inv) = pair.inv else {
        return ([f64::NAN; N], [f64::NAN; N], f64::INFINITY);
    };
    let (noise, uv) = fast_noise::<N>(m, &inv, oi, oj, ok).unwrap_or_else(|| {
        noise_kernel::<N, true>(m, &inv, oi, oj, ok)
            .expect("the exact kernel always gives its results")
    });
    (noise, uv, pair.cond)
}

/// The fast kernel's results, where they are the exact one's (see
/// [`noise_with`]).
fn fast_noise<const N: usize>(
    m: Bin,
    inv: &Matrix3<Complex64>,
    oi: usize,
    oj: usize,
    ok: usize,
) -> Option<([f64; N], [f64; N])> {
    // |x| < 1e60 for every input: a product of five stays below 1e300, and
    // the sums of such products below f64's 1.8e308.
    const LIMIT: f64 = 1e60;
    // Without short cuts: a plain loop of comparisons (NaN fails them).
    let mut inputs_small = true;
    let mut check = |z: Complex64| inputs_small &= (z.re.abs() < LIMIT) & (z.im.abs() < LIMIT);
    for r in 0..N {
        for c in 0..N {
            check(inv[(r, c)]);
            for (a, b) in [(oi, oi), (oi, oj), (ok, oi), (oi, ok), (ok, ok), (oj, oj)] {
                check(m.get(a + r, b + c));
            }
        }
    }
    if inputs_small {
        noise_kernel::<N, false>(m, inv, oi, oj, ok)
    } else {
        None
    }
}

/// The multi-axis noise and its variance's product per channel (see
/// [`noise_with`]); without `EXACT`, None where a result the outputs take
/// is zero.
#[inline(always)]
pub(super) fn noise_kernel<const N: usize, const EXACT: bool>(
    m: Bin,
    inv: &Matrix3<Complex64>,
    oi: usize,
    oj: usize,
    ok: usize,
) -> Option<([f64; N], [f64; N])> {
    let at = |a: usize, r: usize, b: usize, c: usize| m.get(a + r, b + c);
    // P = S_kj^-1 S_ki and Q = S_ij S_kj^-1; N = S_ii - S_ij P. Plain
    // loops: `array::from_fn`'s closures were not inlined, and cost as much
    // as the arithmetic.
    let zero = Complex64::default();
    let (mut p, mut q) = ([[zero; N]; N], [[zero; N]; N]);
    for r in 0..N {
        for c in 0..N {
            p[r][c] = dot::<N, EXACT>(|x| inv[(r, x)], |x| at(ok, x, oi, c));
            q[r][c] = dot::<N, EXACT>(|x| at(oi, r, oj, x), |x| inv[(x, c)]);
        }
    }
    let mut noise = [0.0; N];
    let mut uv = [0.0; N];
    for d in 0..N {
        // Only the diagonals are used: row d of Q, column d of P.
        let sii = at(oi, d, oi, d);
        let sij_p = dot::<N, EXACT>(|x| at(oi, d, oj, x), |x| p[x][d]);
        let n_dd = sii - sij_p;
        // Cov(u) = S_ii - S_ik Q^H - Q S_ki + Q S_kk Q^H, at (d, d).
        let sik_q = dot::<N, EXACT>(|x| at(oi, d, ok, x), |x| q[d][x].conj());
        let mut q_skk = [zero; N];
        for (c, v) in q_skk.iter_mut().enumerate() {
            *v = dot::<N, EXACT>(|x| q[d][x], |x| at(ok, x, ok, c));
        }
        let q_skk_q = dot::<N, EXACT>(|x| q_skk[x], |x| q[d][x].conj());
        let cov_u = sii.re - 2.0 * sik_q.re + q_skk_q.re;
        // Cov(v) = S_ii - S_ij P - P^H S_ji + P^H S_jj P, at (d, d).
        let mut p_sjj = [zero; N];
        for (c, v) in p_sjj.iter_mut().enumerate() {
            *v = dot::<N, EXACT>(|x| p[x][d].conj(), |x| at(oj, x, oj, c));
        }
        let p_sjj_p = dot::<N, EXACT>(|x| p_sjj[x], |x| p[x][d]);
        let cov_v = sii.re - 2.0 * sij_p.re + p_sjj_p.re;
        if !EXACT && (n_dd.re == 0.0 || cov_u == 0.0 || cov_v == 0.0) {
            return None;
        }
        noise[d] = n_dd.re;
        uv[d] = cov_u * cov_v;
    }
    Some((noise, uv))
}

/// `sum_x a(x) b(x)`. With `EXACT`, as nalgebra's small fixed-size product
/// sums it (`gemv`: `y = (1 a_0) b_0`, then `y = (1 a_x) b_x + 1 y`), with
/// the same complex operations, so that the same inputs give the same
/// bits; without, in the same order, less the products by one.
#[inline(always)]
pub(super) fn dot<const N: usize, const EXACT: bool>(
    a: impl Fn(usize) -> Complex64,
    b: impl Fn(usize) -> Complex64,
) -> Complex64 {
    let one = Complex64::new(1.0, 0.0);
    if EXACT {
        let mut y = one * a(0) * b(0);
        for x in 1..N {
            y = one * a(x) * b(x) + one * y;
        }
        y
    } else {
        let mut y = a(0) * b(0);
        for x in 1..N {
            y = a(x) * b(x) + y;
        }
        y
    }
}

/// `A_i A_j^-1` at one bin from `S_ik S_jk^-1`, solved as `S_jk^T X = S_ik^T`.
pub(super) fn response_bin<const N: usize>(
    m: Bin,
    oi: usize,
    oj: usize,
    ok: usize,
) -> Option<SMatrix<Complex64, N, N>>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let x = block::<N>(m, oj, ok)
        .transpose()
        .lu()
        .solve(&block::<N>(m, oi, ok).transpose())?;
    Some(x.transpose())
}

/// Sleeman's estimate for channel a from channels b and d, `Re(S_aa - S_ab
/// S_da / S_db)`, and the product `Var(u) Var(v)` its variance needs: the
/// estimate is `E[u v*]` with u = x_a - q x_d, v = x_a - p x_b.
#[inline(always)]
pub(super) fn sleeman(
    s: impl Fn(usize, usize) -> Complex64,
    a: usize,
    b: usize,
    d: usize,
) -> (f64, f64) {
    let inv_db = s(d, b).inv();
    let q = s(a, b) * inv_db;
    let n = (s(a, a) - q * s(d, a)).re;
    let p = (s(d, a) * inv_db).conj();
    let var_u = (s(a, a) - q.conj() * s(a, d) - q * s(d, a) + q.norm_sqr() * s(d, d)).re;
    let var_v = (s(a, a) - p.conj() * s(a, b) - p * s(b, a) + p.norm_sqr() * s(b, b)).re;
    (n, var_u * var_v)
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    /// The matrix code `noise_with` replaced, kept as the reference.
    fn noise_with_matrices<const N: usize>(
        m: Bin,
        oi: usize,
        oj: usize,
        ok: usize,
    ) -> ([f64; N], [f64; N], f64)
    where
        Const<N>: DimMin<Const<N>, Output = Const<N>>,
    {
        let pair = pair_inverse::<N>(m, oj, ok);
        let Some(inv3) = pair.inv else {
            return ([f64::NAN; N], [f64::NAN; N], f64::INFINITY);
        };
        let inv: SMatrix<Complex64, N, N> = inv3.fixed_view::<N, N>(0, 0).into_owned();
        let (sii, sij, ski) = (
            block::<N>(m, oi, oi),
            block::<N>(m, oi, oj),
            block::<N>(m, ok, oi),
        );
        let p = inv * ski;
        let q = sij * inv;
        let (sik, skk) = (block::<N>(m, oi, ok), block::<N>(m, ok, ok));
        let sjj = block::<N>(m, oj, oj);
        let mut noise = [0.0; N];
        let mut uv = [0.0; N];
        for d in 0..N {
            let (qr, pc) = (q.row(d), p.column(d));
            let n_dd = sii[(d, d)] - (sij.row(d) * pc)[0];
            let cov_u = sii[(d, d)] - 2.0 * (sik.row(d) * qr.adjoint())[0].re
                + (qr * skk * qr.adjoint())[0].re;
            let cov_v =
                sii[(d, d)].re - 2.0 * (sij.row(d) * pc)[0].re + (pc.adjoint() * sjj * pc)[0].re;
            noise[d] = n_dd.re;
            uv[d] = cov_u.re * cov_v;
        }
        (noise, uv, pair.cond)
    }

    fn bits<const N: usize>(x: ([f64; N], [f64; N], f64)) -> Vec<u64> {
        (x.0.iter().chain(&x.1).chain([&x.2]))
            .map(|v| {
                if v.is_nan() {
                    0x7ff8_0000_0000_0000
                } else {
                    v.to_bits()
                }
            })
            .collect()
    }

    /// A random matrix of `c` channels, its entries of one magnitude from
    /// 1e-30 to 1e30; in a third of them some exact zeros of either sign,
    /// in a tenth one huge entry (past the fast kernel's bound).
    pub(in crate::pipeline::estimate) fn matrix(
        rng: &mut rand_chacha::ChaCha8Rng,
        c: usize,
    ) -> Vec<Complex64> {
        let scale = 10f64.powi(rng.random_range(-30..30));
        let zeros = rng.random_range(0..3) == 0;
        let mut s: Vec<Complex64> = (0..c * c)
            .map(|_| {
                let mut part = || match rng.random_range(0..20) {
                    0 if zeros => 0.0,
                    1 if zeros => -0.0,
                    _ => scale * rng.random_range(-1.0..1.0),
                };
                Complex64::new(part(), part())
            })
            .collect();
        if rng.random_range(0..10) == 0 {
            let at = rng.random_range(0..c * c);
            s[at].re = 1e200;
        }
        s
    }

    /// Checks `noise_with` against the matrix code at one bin; returns
    /// whether the fast kernel was taken.
    fn agrees<const N: usize>(m: Bin, (oi, oj, ok): (usize, usize, usize), trial: usize) -> bool
    where
        Const<N>: DimMin<Const<N>, Output = Const<N>>,
    {
        let pair = pair_inverse::<N>(m, oj, ok);
        let got = noise_with::<N>(m, pair, oi, oj, ok);
        let want = noise_with_matrices::<N>(m, oi, oj, ok);
        assert_eq!(bits(got), bits(want), "trial {trial}, {N} x {N}");
        pair.inv
            .is_some_and(|inv| fast_noise::<N>(m, &inv, oi, oj, ok).is_some())
    }

    #[test]
    fn noise_with_gives_the_bits_of_the_matrix_code() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let (mut fast, trials) = (0, 40_000);
        for trial in 0..trials {
            let c = 9;
            let s = matrix(&mut rng, c);
            let m = Bin { c, s: &s };
            fast += if trial % 2 == 0 {
                agrees::<3>(m, (0, 3, 6), trial)
            } else {
                agrees::<2>(m, (7, 2, 5), trial)
            } as usize;
        }
        // Both kernels were tried: the fast one where it may be taken, the
        // exact one past its bound and where a result was zero.
        assert!(
            fast > trials / 2 && trials - fast > trials / 100,
            "{fast} of {trials}"
        );
    }
}
