//! The kernels of `kernels.rs`, four neighbouring bins at a time (see
//! `lanes.rs`): nalgebra's LU with partial pivoting, its inverse and
//! solve; the multi-axis noise's fast kernel; Sleeman's estimate; the
//! relative response's `S_ik S_jk^-1`. Each replays, lane by lane, every
//! operation the scalar code does (products by one included), so each
//! lane's result is the scalar one's bits; the tests check that on random
//! matrices. Where a lane would take another path than the common one (a
//! zero pivot, a singular matrix, the exact noise kernel), the kernel
//! gives None and the group is done bin by bin instead.
// Loops over matrix indices, as the scalar code and nalgebra run them:
// the order of every operation is what keeps the bits.
#![allow(clippy::needless_range_loop)]

use super::ILL_CONDITIONED;
use super::lanes::{C4, F4, L, Mask, Tile4, and, any};

/// The row each step of an LU factorisation swapped in, per lane.
pub(super) type Pivots<const N: usize> = [[usize; L]; N];

/// Swaps rows `i` and `r` of `m` in the lanes of `swap`.
#[inline(always)]
fn swap_rows<const M: usize>(m: &mut [[C4; M]], i: usize, r: usize, swap: Mask) {
    for c in 0..M {
        let (x, y) = (m[i][c], m[r][c]);
        m[i][c] = C4::select(swap, y, x);
        m[r][c] = C4::select(swap, x, y);
    }
}

/// The lanes whose pivot at a step is row `r`.
#[inline(always)]
fn is_row(piv: [usize; L], r: usize) -> Mask {
    [piv[0] == r, piv[1] == r, piv[2] == r, piv[3] == r]
}

/// nalgebra's `LU::new` of four N x N matrices, in place, with the step
/// of `gauss_step_swap`: the pivot is the first entry of largest `norm1`
/// at or below the diagonal. False where a lane's column has no non-zero
/// entry (nalgebra skips the step). In place, with no arrays built or
/// returned: moving them was a tenth of the estimates' time.
#[inline(always)]
pub(super) fn lu4<const N: usize>(a: &mut [[C4; N]; N], piv: &mut Pivots<N>) -> bool {
    let one = C4::one();
    for i in 0..N {
        let mut the_max = a[i][i].norm1();
        let mut the_i = [i; L];
        for r in i + 1..N {
            let val = a[r][i].norm1();
            let m = val.gt(the_max);
            the_max = F4::select(m, val, the_max);
            for l in 0..L {
                if m[l] {
                    the_i[l] = r;
                }
            }
        }
        piv[i] = the_i;
        for r in i + 1..N {
            let m = is_row(the_i, r);
            if any(m) {
                swap_rows(a, i, r, m);
            }
        }
        let diag = a[i][i];
        if any(diag.is_zero()) {
            return false;
        }
        let inv_diag = one / diag;
        for r in i + 1..N {
            a[r][i] = a[r][i] * inv_diag;
        }
        for c in i + 1..N {
            let minus = -a[i][c];
            for r in i + 1..N {
                a[r][c] = minus * a[r][i] * one + one * a[r][c];
            }
        }
    }
    true
}

/// nalgebra's `LU::solve` for M right-hand sides, in place: the rows
/// permuted, then the unit lower and the upper triangular solves. False
/// where a lane's U has a zero on its diagonal.
#[inline(always)]
pub(super) fn solve4<const N: usize, const M: usize>(
    lu: &[[C4; N]; N],
    piv: &Pivots<N>,
    b: &mut [[C4; M]; N],
) -> bool {
    let one = C4::one();
    for i in 0..N {
        for r in i + 1..N {
            let m = is_row(piv[i], r);
            if any(m) {
                swap_rows(b, i, r, m);
            }
        }
    }
    for k in 0..M {
        for i in 0..N - 1 {
            let minus = -(b[i][k] / one);
            for r in i + 1..N {
                b[r][k] = minus * lu[r][i] * one + one * b[r][k];
            }
        }
    }
    for k in 0..M {
        for i in (0..N).rev() {
            let diag = lu[i][i];
            if any(diag.is_zero()) {
                return false;
            }
            let coeff = b[i][k] / diag;
            b[i][k] = coeff;
            let minus = -coeff;
            for r in 0..i {
                b[r][k] = minus * lu[r][i] * one + one * b[r][k];
            }
        }
    }
    true
}

/// The pivot-ratio estimate of the condition number of one lane, as
/// `kernels::pair_inverse` takes it from U's diagonal.
fn cond_of<const N: usize>(lu: &[[C4; N]; N], l: usize) -> f64 {
    let (mut max, mut min) = (0.0, f64::INFINITY);
    for d in 0..N {
        let p = lu[d][d].lane(l).norm();
        max = f64::max(max, p);
        min = f64::min(min, p);
    }
    if min > 0.0 { max / min } else { f64::INFINITY }
}

/// Per lane, whether that estimate is NaN or above [`ILL_CONDITIONED`]:
/// all the multi-axis noise takes from it. Decided from the pivots'
/// squared moduli (no `hypot`, which took a sixth of a group's time)
/// where their ratio is more than 1e-6 away from the bound's square,
/// which no rounding of the moduli can cross; from `cond_of` itself where
/// it is nearer, or a square could overflow or underflow.
fn ill4<const N: usize>(lu: &[[C4; N]; N]) -> Mask {
    const BOUND: f64 = ILL_CONDITIONED * ILL_CONDITIONED;
    std::array::from_fn(|l| {
        let (mut max, mut min, mut plain) = (0.0f64, f64::INFINITY, true);
        for d in 0..N {
            let z = lu[d][d].lane(l);
            for x in [z.re.abs(), z.im.abs()] {
                plain &= x == 0.0 || (1e-150..1e150).contains(&x);
            }
            let sq = z.re * z.re + z.im * z.im;
            max = max.max(sq);
            min = min.min(sq);
        }
        if plain && min > 0.0 {
            let ratio = max / min;
            if ratio > BOUND * (1.0 + 1e-6) {
                return true;
            }
            if ratio < BOUND * (1.0 - 1e-6) {
                return false;
            }
        }
        let cond = cond_of(lu, l);
        cond.is_nan() || cond > ILL_CONDITIONED
    })
}

/// `S_kj^-1` of a pair of sensors at the group's bins, padded to 3 x 3
/// with zeros, and whether `S_kj` is ill-conditioned
/// (`kernels::pair_inverse`'s estimate against [`ILL_CONDITIONED`]).
#[derive(Clone, Copy, Default)]
pub(super) struct Inverse4 {
    pub(super) inv: [[C4; 3]; 3],
    /// Per lane, `S_kj` ill-conditioned (see [`ill4`]).
    pub(super) ill: Mask,
}

/// [`Inverse4`] of the sensors at offsets `oj`, `ok`, into `out`; false
/// where a lane's `S_kj` is singular.
#[inline(always)]
pub(super) fn pair_inverse4<const N: usize>(
    t: &Tile4,
    oj: usize,
    ok: usize,
    out: &mut Inverse4,
) -> bool {
    let mut skj = [[C4::default(); N]; N];
    let mut inv = [[C4::default(); N]; N];
    for r in 0..N {
        for c in 0..N {
            skj[r][c] = t.get(ok + r, oj + c);
        }
        inv[r][r] = C4::one();
    }
    let mut piv = [[0; L]; N];
    if !(lu4(&mut skj, &mut piv) && solve4(&skj, &piv, &mut inv)) {
        return false;
    }
    out.ill = ill4(&skj);
    out.inv = [[C4::default(); 3]; 3];
    for r in 0..N {
        out.inv[r][..N].copy_from_slice(&inv[r]);
    }
    true
}

/// `kernels::response_bin`: `A_i A_j^-1` from `S_ik S_jk^-1`, solved as
/// `S_jk^T X = S_ik^T`, added to `sum` (as `X^T`); false where a lane's
/// `S_jk` is singular.
#[inline(always)]
pub(super) fn add_response4<const N: usize>(
    t: &Tile4,
    (oi, oj, ok): (usize, usize, usize),
    sum: &mut [[C4; 3]; 3],
) -> bool {
    let (mut a, mut x) = ([[C4::default(); N]; N], [[C4::default(); N]; N]);
    for r in 0..N {
        for c in 0..N {
            a[r][c] = t.get(oj + c, ok + r);
            x[r][c] = t.get(oi + c, ok + r);
        }
    }
    let mut piv = [[0; L]; N];
    if !(lu4(&mut a, &mut piv) && solve4(&a, &piv, &mut x)) {
        return false;
    }
    for r in 0..N {
        for c in 0..N {
            sum[r][c] = sum[r][c] + x[c][r];
        }
    }
    true
}

/// `sum_x a(x) b(x)` in `kernels::dot`'s order, without the products by
/// one (the fast kernel's).
#[inline(always)]
fn dot<const N: usize>(a: impl Fn(usize) -> C4, b: impl Fn(usize) -> C4) -> C4 {
    let mut y = a(0) * b(0);
    for x in 1..N {
        y = a(x) * b(x) + y;
    }
    y
}

/// The real part of [`dot`] alone (the same bits).
#[inline(always)]
fn dot_re<const N: usize>(a: impl Fn(usize) -> C4, b: impl Fn(usize) -> C4) -> F4 {
    let mut y = a(0).mul_re(b(0));
    for x in 1..N {
        y = a(x).mul_re(b(x)) + y;
    }
    y
}

/// `kernels::noise_with`'s fast kernel at the group's bins: the multi-axis
/// noise of the sensor at `oi` and its variance's product, per channel.
/// None where a lane needs the exact kernel (an input past the fast
/// kernel's bound, or a result of zero).
#[inline(always)]
pub(super) fn noise4<const N: usize>(
    t: &Tile4,
    inv: &[[C4; 3]; 3],
    oi: usize,
    oj: usize,
    ok: usize,
) -> Option<([F4; N], [F4; N])> {
    const LIMIT: f64 = 1e60;
    let limit = F4::splat(LIMIT);
    let mut small = [true; L];
    let mut check = |z: C4| small = and(small, and(z.re.abs().lt(limit), z.im.abs().lt(limit)));
    for r in 0..N {
        for c in 0..N {
            check(inv[r][c]);
            for (a, b) in [(oi, oi), (oi, oj), (ok, oi), (oi, ok), (ok, ok), (oj, oj)] {
                check(t.get(a + r, b + c));
            }
        }
    }
    if small != [true; L] {
        return None;
    }
    let at = |a: usize, r: usize, b: usize, c: usize| t.get(a + r, b + c);
    let zero = C4::default();
    let (mut p, mut q) = ([[zero; N]; N], [[zero; N]; N]);
    for r in 0..N {
        for c in 0..N {
            p[r][c] = dot::<N>(|x| inv[r][x], |x| at(ok, x, oi, c));
            q[r][c] = dot::<N>(|x| at(oi, r, oj, x), |x| inv[x][c]);
        }
    }
    let two = F4::splat(2.0);
    let (mut noise, mut uv) = ([F4::default(); N], [F4::default(); N]);
    let mut zero_result = [false; L];
    for d in 0..N {
        let sii = at(oi, d, oi, d);
        let sij_p = dot_re::<N>(|x| at(oi, d, oj, x), |x| p[x][d]);
        let n_dd = sii.re - sij_p;
        let sik_q = dot_re::<N>(|x| at(oi, d, ok, x), |x| q[d][x].conj());
        let mut q_skk = [zero; N];
        for (c, v) in q_skk.iter_mut().enumerate() {
            *v = dot::<N>(|x| q[d][x], |x| at(ok, x, ok, c));
        }
        let q_skk_q = dot_re::<N>(|x| q_skk[x], |x| q[d][x].conj());
        let cov_u = sii.re - two * sik_q + q_skk_q;
        let mut p_sjj = [zero; N];
        for (c, v) in p_sjj.iter_mut().enumerate() {
            *v = dot::<N>(|x| p[x][d].conj(), |x| at(oj, x, oj, c));
        }
        let p_sjj_p = dot_re::<N>(|x| p_sjj[x], |x| p[x][d]);
        let cov_v = sii.re - two * sij_p + p_sjj_p;
        for m in [n_dd.is_zero(), cov_u.is_zero(), cov_v.is_zero()] {
            zero_result = super::lanes::or(zero_result, m);
        }
        noise[d] = n_dd;
        uv[d] = cov_u * cov_v;
    }
    if any(zero_result) {
        return None;
    }
    Some((noise, uv))
}

/// `kernels::sleeman` at the group's bins: the estimate and its
/// variance's product.
#[inline(always)]
pub(super) fn sleeman4(s: impl Fn(usize, usize) -> C4, a: usize, b: usize, d: usize) -> (F4, F4) {
    let inv_db = s(d, b).inv();
    let q = s(a, b) * inv_db;
    let n = s(a, a).re - q.mul_re(s(d, a));
    let p = (s(d, a) * inv_db).conj();
    let var_u =
        s(a, a).re - q.conj().mul_re(s(a, d)) - q.mul_re(s(d, a)) + q.norm_sqr() * s(d, d).re;
    let var_v =
        s(a, a).re - p.conj().mul_re(s(a, b)) - p.mul_re(s(b, a)) + p.norm_sqr() * s(b, b).re;
    (n, var_u * var_v)
}

#[cfg(test)]
mod tests {
    use super::super::kernels::{Bin, noise_with, pair_inverse, response_bin, sleeman};
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rustfft::num_complex::Complex64;

    fn bits(v: f64) -> u64 {
        if v.is_nan() {
            0x7ff8_0000_0000_0000
        } else {
            v.to_bits()
        }
    }

    fn same(a: Complex64, b: Complex64) -> bool {
        bits(a.re) == bits(b.re) && bits(a.im) == bits(b.im)
    }

    /// Four random 9 x 9 matrices, one per lane, as the scalar kernels'
    /// tests make them (zeros of either sign, huge entries), and in a
    /// tenth two rows alike.
    fn lanes(rng: &mut rand_chacha::ChaCha8Rng) -> (Tile4, Vec<Vec<Complex64>>) {
        let c = 9;
        let mats: Vec<Vec<Complex64>> = (0..L)
            .map(|_| {
                let mut s = super::super::kernels::tests::matrix(rng, c);
                if rng.random_range(0..10) == 0 {
                    // Two rows alike: every block that holds both is singular.
                    let (r1, r2) = (rng.random_range(0..c), rng.random_range(0..c));
                    for b in 0..c {
                        s[r2 * c + b] = s[r1 * c + b];
                    }
                }
                s
            })
            .collect();
        let t = Tile4::from_lanes(&mats, c);
        (t, mats)
    }

    /// Every kernel, lane by lane, against the scalar code on the same
    /// matrix: where the lanes give a result, it is the scalar one's bits;
    /// and they give one in most groups.
    fn agree<const N: usize>(trials: usize, (oi, oj, ok): (usize, usize, usize)) -> [usize; 3]
    where
        nalgebra::Const<N>: nalgebra::DimMin<nalgebra::Const<N>, Output = nalgebra::Const<N>>,
    {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(N as u64);
        let mut served = [0; 3];
        for trial in 0..trials {
            let (t, mats) = lanes(&mut rng);
            let bin = |l: usize| Bin { c: 9, s: &mats[l] };
            let (a, b, d) = (oi, oj + 1, ok + 2);
            let (n4, p4) = sleeman4(|x, y| t.get(x, y), a, b, d);
            for l in 0..L {
                let (n, p) = sleeman(|x, y| bin(l).get(x, y), a, b, d);
                assert_eq!(
                    (bits(n), bits(p)),
                    (bits(n4.0[l]), bits(p4.0[l])),
                    "sleeman, trial {trial}"
                );
            }
            let mut inv4 = Inverse4::default();
            if pair_inverse4::<N>(&t, oj, ok, &mut inv4) {
                served[0] += 1;
                for l in 0..L {
                    let pair = pair_inverse::<N>(bin(l), oj, ok);
                    let inv = pair.inv.expect("the lanes found it invertible");
                    let ill = pair.cond.is_nan() || pair.cond > ILL_CONDITIONED;
                    assert_eq!(ill, inv4.ill[l], "ill-conditioned, trial {trial}");
                    for r in 0..3 {
                        for c in 0..3 {
                            assert!(
                                same(inv[(r, c)], inv4.inv[r][c].lane(l)),
                                "inverse, trial {trial}"
                            );
                        }
                    }
                }
                if let Some((noise, uv)) = noise4::<N>(&t, &inv4.inv, oi, oj, ok) {
                    served[1] += 1;
                    for l in 0..L {
                        let pair = pair_inverse::<N>(bin(l), oj, ok);
                        let (x, p, _) = noise_with::<N>(bin(l), pair, oi, oj, ok);
                        for c in 0..N {
                            assert_eq!(bits(x[c]), bits(noise[c].0[l]), "noise, trial {trial}");
                            assert_eq!(bits(p[c]), bits(uv[c].0[l]), "uv, trial {trial}");
                        }
                    }
                }
            }
            let mut r4 = [[C4::default(); 3]; 3];
            if add_response4::<N>(&t, (oi, oj, ok), &mut r4) {
                served[2] += 1;
                for l in 0..L {
                    let r = response_bin::<N>(bin(l), oi, oj, ok).expect("the lanes solved it");
                    for x in 0..N {
                        for c in 0..N {
                            // 0 + x: the sum's first term, as response_terms adds it.
                            let want = Complex64::default() + r[(x, c)];
                            assert!(same(want, r4[x][c].lane(l)), "response, trial {trial}");
                        }
                    }
                }
            }
        }
        served
    }

    /// The ill-conditioned flag from squared moduli is the one from the
    /// moduli themselves: near the bound, past the squares' range, with
    /// NaN and zero pivots.
    #[test]
    fn ill_conditioning_is_decided_as_from_the_moduli() {
        let b = ILL_CONDITIONED;
        let cases: [(Complex64, Complex64); 12] = [
            (Complex64::new(b, 0.0), Complex64::new(1.0, 0.0)),
            (
                Complex64::new(b * (1.0 + 1e-15), 0.0),
                Complex64::new(1.0, 0.0),
            ),
            (
                Complex64::new(b * (1.0 - 1e-15), 0.0),
                Complex64::new(1.0, 0.0),
            ),
            (Complex64::new(b * 0.6, b * 0.8), Complex64::new(0.0, 1.0)),
            (Complex64::new(b * 1.001, 0.0), Complex64::new(1.0, 0.0)),
            (Complex64::new(b * 0.999, 0.0), Complex64::new(1.0, 0.0)),
            (Complex64::new(1e200, 0.0), Complex64::new(1e197, 0.0)),
            (Complex64::new(1e-160, 1e-160), Complex64::new(1e-165, 0.0)),
            (Complex64::new(f64::NAN, 0.0), Complex64::new(1.0, 0.0)),
            (Complex64::new(0.0, 0.0), Complex64::new(1.0, 0.0)),
            (Complex64::new(3.0, -4.0), Complex64::new(-5e-4, 0.0)),
            (Complex64::new(f64::INFINITY, 0.0), Complex64::new(1.0, 0.0)),
        ];
        for (x, y) in cases {
            for swap in [false, true] {
                let (p, q) = if swap { (y, x) } else { (x, y) };
                let mut lu = [[C4::default(); 2]; 2];
                lu[0][0] = C4::splat(p);
                lu[1][1] = C4::splat(q);
                let cond = cond_of(&lu, 0);
                let want = cond.is_nan() || cond > b;
                assert_eq!(ill4(&lu), [want; L], "{p} {q}: cond {cond}");
            }
        }
    }

    #[test]
    fn four_lanes_give_the_scalar_kernels_bits() {
        let trials = 4000;
        for served in [agree::<3>(trials, (0, 3, 6)), agree::<2>(trials, (7, 2, 5))] {
            // Most groups are served; the rest (zeros, huge entries,
            // singular blocks in some lane) went bin by bin.
            assert!(
                served.iter().all(|&s| s > trials / 4 && s < trials),
                "{served:?}"
            );
        }
    }
}
