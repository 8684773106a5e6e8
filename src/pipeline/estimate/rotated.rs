//! The de-rotated three-channel estimate: Sleeman's estimate of each
//! sensor's channels with the other sensors first turned onto it by their
//! fitted relative responses, so that it holds for sensors that are not
//! aligned.

use nalgebra::Matrix3;

use super::bins::over_chunks;
use super::lanes::{C4, F4, L, Tile4};
use super::quad::sleeman4;
use super::{Layout, RelativeResponse};
use crate::pipeline::csd::CsdMatrix;

/// What `rotated_group` computes once per partner sensor x and channel
/// c, not once per pair: `[S_ix T_x^T]_cc`, `[T_x S_xi]_cc` and
/// `[T_x S_xx T_x^T]_cc`, indexed `x * 3 + c`. Each is the same sum in the
/// same order as when it was taken per pair, so the bits are the same.
#[derive(Default)]
pub(super) struct Partners4 {
    i_x: Vec<C4>,
    x_i: Vec<C4>,
    x_x: Vec<C4>,
}

/// The three-channel estimate of every channel of sensor i with the
/// others rotated onto it (`T_j = M_i M_j^-1`), averaged over pairs, and
/// what its variance needs; at four bins (the matrices in `t`), on the
/// four-lane kernels. `partners` are the sensors in `pairs`. The tests
/// check each lane against the scalar code this replaced.
#[inline(always)]
fn rotated_group(
    t: &Tile4,
    layout: &Layout,
    (i, pairs, partners): (usize, &[(usize, usize)], &[usize]),
    turn: &[Matrix3<f64>],
    scratch: &mut Partners4,
) -> ([F4; 3], [F4; 3]) {
    let n = layout.sensors[i].channels.len();
    let offset = |x: usize| layout.sensors[x].offset;
    let oi = offset(i);
    let zero = C4::default();
    let size = layout.sensors.len() * 3;
    for v in [&mut scratch.i_x, &mut scratch.x_i, &mut scratch.x_x] {
        v.resize(size, zero);
    }
    let len = F4::splat(pairs.len() as f64);
    let (mut est, mut prod) = ([F4::default(); 3], [F4::default(); 3]);
    for c in 0..n {
        for &x in partners {
            let (ox, tx) = (offset(x), turn[x].row(c));
            let (mut i_x, mut x_i, mut x_x) = (zero, zero, zero);
            for q in 0..n {
                let w = F4::splat(tx[q]);
                i_x = i_x + t.get(oi + c, ox + q).scale(w);
                x_i = x_i + t.get(ox + q, oi + c).scale(w);
                for r in 0..n {
                    x_x = x_x + t.get(ox + q, ox + r).scale(F4::splat(tx[q] * tx[r]));
                }
            }
            scratch.i_x[x * 3 + c] = i_x;
            scratch.x_i[x * 3 + c] = x_i;
            scratch.x_x[x * 3 + c] = x_x;
        }
        let a_a = t.get(oi + c, oi + c);
        for &(j, k) in pairs {
            let (oj, ok) = (offset(j), offset(k));
            let (tj, tk) = (turn[j].row(c), turn[k].row(c));
            let mut d_b = zero;
            for q in 0..n {
                for r in 0..n {
                    d_b = d_b + t.get(ok + q, oj + r).scale(F4::splat(tk[q] * tj[r]));
                }
            }
            let a_b = scratch.i_x[j * 3 + c];
            let d_a = scratch.x_i[k * 3 + c];
            let (b_b, d_d) = (scratch.x_x[j * 3 + c], scratch.x_x[k * 3 + c]);
            let get = |x: usize, y: usize| match (x, y) {
                (0, 0) => a_a,
                (0, 1) => a_b,
                (1, 0) => a_b.conj(),
                (2, 0) => d_a,
                (0, 2) => d_a.conj(),
                (2, 1) => d_b,
                (1, 2) => d_b.conj(),
                (2, 2) => d_d,
                _ => b_b,
            };
            let (v, p) = sleeman4(get, 0, 1, 2);
            est[c] = est[c] + v / len;
            prod[c] = prod[c] + p / len;
        }
    }
    (est, prod)
}

crate::pipeline::spectra::dispatch!(
    /// [`rotated_group`] compiled for AVX2 where the CPU has it.
    rotated_group_best,
    rotated_group_wide,
    rotated_group,
    (
        t: &Tile4,
        layout: &Layout,
        sensor: (usize, &[(usize, usize)], &[usize]),
        turn: &[Matrix3<f64>],
        scratch: &mut Partners4
    ) -> ([F4; 3], [F4; 3])
);

/// The de-rotated three-channel estimate at the bins `wanted`, for every
/// sensor whose multi-axis partners all have a relative response (the
/// first sensor's is the identity), bias-corrected by `factor` like the
/// three-channel one; and its variance.
#[allow(clippy::type_complexity, clippy::too_many_arguments)]
pub(super) fn rotated_three_channel(
    m: &CsdMatrix,
    layout: &Layout,
    wanted: &[usize],
    multi_pairs: &[Vec<(usize, usize)>],
    relative: &[Option<RelativeResponse>],
    (k_eff, factor): (f64, f64),
) -> (Vec<Option<Vec<f64>>>, Vec<Option<Vec<f64>>>) {
    let channels = layout.channels();
    let bins = m.bins().min(wanted.iter().max().map_or(0, |k| k + 1));
    let (mut est, mut var) = (vec![None; channels], vec![None; channels]);
    let turn: Vec<Option<Matrix3<f64>>> = relative
        .iter()
        .enumerate()
        .map(|(i, r)| {
            if i == 0 {
                Some(Matrix3::identity())
            } else {
                r.as_ref().map(|r| r.matrix)
            }
        })
        .collect();
    // T_j = M_i M_j^-1 for each sensor i, from M = A A_0^-1.
    let inverse: Vec<Option<Matrix3<f64>>> = turn
        .iter()
        .map(|t| t.and_then(|t| t.try_inverse()))
        .collect();
    /// A sensor to estimate: its index, rotations, and estimate and
    /// variance per channel and bin.
    struct Rotated {
        i: usize,
        /// The sensors in its pairs.
        partners: Vec<usize>,
        t: Vec<Matrix3<f64>>,
        e: Vec<Vec<f64>>,
        p: Vec<Vec<f64>>,
    }
    let mut sensors: Vec<Rotated> = Vec::new();
    for (i, s) in layout.sensors.iter().enumerate() {
        let pairs = &multi_pairs[i];
        let needed = std::iter::once(i).chain(pairs.iter().flat_map(|&(j, k)| [j, k]));
        if pairs.is_empty()
            || needed
                .clone()
                .any(|x| turn[x].is_none() || inverse[x].is_none())
        {
            continue;
        }
        let mi = turn[i].expect("checked");
        let t: Vec<Matrix3<f64>> = (0..layout.sensors.len())
            .map(|x| inverse[x].map_or(Matrix3::zeros(), |inv| mi * inv))
            .collect();
        let n = s.channels.len();
        let mut partners: Vec<usize> = pairs.iter().flat_map(|&(j, k)| [j, k]).collect();
        partners.sort_unstable();
        partners.dedup();
        sensors.push(Rotated {
            i,
            partners,
            t,
            e: vec![vec![f64::NAN; bins]; n],
            p: vec![vec![f64::NAN; bins]; n],
        });
    }
    if sensors.is_empty() {
        return (est, var);
    }
    // Every sensor in one pass over the bins: gathering them is a third of
    // the cost of a pass. A chunk's row per bin: each sensor's channels'
    // estimates, then their variances' products.
    let width: usize = sensors.iter().map(|r| r.e.len()).sum();
    let work = wanted.len()
        * sensors
            .iter()
            .map(|r| multi_pairs[r.i].len())
            .sum::<usize>();
    let parts = over_chunks(wanted, work, |chunk, _| {
        let mut rows = vec![f64::NAN; chunk.len() * 2 * width];
        let (mut t4, mut scratch) = (Tile4::new(), Partners4::default());
        // Four bins at a time, neighbours or not; a last group of fewer
        // repeats its last bin in the spare lanes, which are not kept.
        for (g, bins) in chunk.chunks(L).enumerate() {
            let at = g * L;
            t4.load_bins(m, std::array::from_fn(|l| bins[l.min(bins.len() - 1)]));
            let mut x = 0;
            for r in &sensors {
                let sensor = (r.i, &multi_pairs[r.i][..], &r.partners[..]);
                let (v, q) = rotated_group_best(&t4, layout, sensor, &r.t, &mut scratch);
                for c in 0..r.e.len() {
                    for l in 0..bins.len() {
                        let row = &mut rows[(at + l) * 2 * width..(at + l + 1) * 2 * width];
                        row[x] = v[c].0[l];
                        row[width + x] = q[c].0[l];
                    }
                    x += 1;
                }
            }
        }
        rows
    });
    for (chunk, rows) in parts {
        for (at, &k) in chunk.iter().enumerate() {
            let row = &rows[at * 2 * width..(at + 1) * 2 * width];
            let mut x = 0;
            for r in &mut sensors {
                for c in 0..r.e.len() {
                    let (v, q) = (row[x], row[width + x]);
                    r.e[c][k] = v * factor;
                    r.p[c][k] = (q + v * v) * factor * factor / (2.0 * (k_eff - 1.0).max(1.0));
                    x += 1;
                }
            }
        }
    }
    for r in sensors {
        let offset = layout.sensors[r.i].offset;
        for (c, (ec, pc)) in r.e.into_iter().zip(r.p).enumerate() {
            est[offset + c] = Some(ec);
            var[offset + c] = Some(pc);
        }
    }
    (est, var)
}

#[cfg(test)]
mod tests {
    use nalgebra::Matrix3;
    use rand::{RngExt, SeedableRng};
    use rustfft::num_complex::Complex64;

    use super::super::kernels::{Bin, sleeman};
    use super::super::lanes::{L, Tile4};
    use super::{Layout, Partners4, rotated_group};

    /// What `rotated_bin` computes once per partner sensor x and channel c,
    /// not once per pair: `[S_ix T_x^T]_cc`, `[T_x S_xi]_cc` and
    /// `[T_x S_xx T_x^T]_cc`, indexed `x * 3 + c`. Each is the same sum in the
    /// same order as when it was taken per pair, so the bits are the same.
    #[derive(Default)]
    struct Partners {
        i_x: Vec<Complex64>,
        x_i: Vec<Complex64>,
        x_x: Vec<Complex64>,
    }

    /// The three-channel estimate of every channel of sensor i with the
    /// others rotated onto it (`T_j = M_i M_j^-1`), averaged over pairs, and
    /// what its variance needs; at one bin. `partners` are the sensors in
    /// `pairs`.
    fn rotated_bin(
        bin: Bin,
        layout: &Layout,
        (i, pairs, partners): (usize, &[(usize, usize)], &[usize]),
        turn: &[Matrix3<f64>],
        scratch: &mut Partners,
    ) -> ([f64; 3], [f64; 3]) {
        let n = layout.sensors[i].channels.len();
        let offset = |x: usize| layout.sensors[x].offset;
        let oi = offset(i);
        let zero = Complex64::default();
        let size = layout.sensors.len() * 3;
        for v in [&mut scratch.i_x, &mut scratch.x_i, &mut scratch.x_x] {
            v.resize(size, zero);
        }
        let (mut est, mut prod) = ([0.0; 3], [0.0; 3]);
        for c in 0..n {
            // Row c of T_x (real): channel c of the rotated sensor. Multi-axis
            // partners have the same channel count, and a biaxial sensor's T
            // is block-diagonal, so n axes suffice.
            for &x in partners {
                let (ox, tx) = (offset(x), turn[x].row(c));
                let (mut i_x, mut x_i, mut x_x) = (zero, zero, zero);
                for q in 0..n {
                    i_x += bin.get(oi + c, ox + q) * tx[q];
                    x_i += bin.get(ox + q, oi + c) * tx[q];
                    for r in 0..n {
                        x_x += bin.get(ox + q, ox + r) * (tx[q] * tx[r]);
                    }
                }
                scratch.i_x[x * 3 + c] = i_x;
                scratch.x_i[x * 3 + c] = x_i;
                scratch.x_x[x * 3 + c] = x_x;
            }
            let a_a = bin.get(oi + c, oi + c);
            for &(j, k) in pairs {
                let (oj, ok) = (offset(j), offset(k));
                let (tj, tk) = (turn[j].row(c), turn[k].row(c));
                let mut d_b = zero; // [T_k S_kj T_j^T]_cc
                for q in 0..n {
                    for r in 0..n {
                        d_b += bin.get(ok + q, oj + r) * (tk[q] * tj[r]);
                    }
                }
                let a_b = scratch.i_x[j * 3 + c]; // [S_ij T_j^T]_cc
                let d_a = scratch.x_i[k * 3 + c]; // [T_k S_ki]_cc
                let (b_b, d_d) = (scratch.x_x[j * 3 + c], scratch.x_x[k * 3 + c]);
                // Channels 0 = a (sensor i), 1 = b (j rotated), 2 = d (k rotated).
                let get = |x: usize, y: usize| match (x, y) {
                    (0, 0) => a_a,
                    (0, 1) => a_b,
                    (1, 0) => a_b.conj(),
                    (2, 0) => d_a,
                    (0, 2) => d_a.conj(),
                    (2, 1) => d_b,
                    (1, 2) => d_b.conj(),
                    (2, 2) => d_d,
                    _ => b_b,
                };
                let (v, p) = sleeman(get, 0, 1, 2);
                est[c] += v / pairs.len() as f64;
                prod[c] += p / pairs.len() as f64;
            }
        }
        (est, prod)
    }

    /// Each lane of the four-bin code is the scalar code's bits, on random
    /// matrices and turns: three and four sensors, biaxial ones too.
    #[test]
    fn four_lanes_give_the_scalar_bits() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        for counts in [&[3, 3, 3][..], &[3, 3, 3, 3], &[2, 2, 2]] {
            let layout = super::super::groups::tests::layout(counts);
            let c = layout.channels();
            let multi: Vec<Vec<(usize, usize)>> = (0..counts.len())
                .map(|i| layout.multi_axis_pairs(i))
                .collect();
            for _ in 0..200 {
                let mats: Vec<Vec<Complex64>> = (0..L)
                    .map(|_| {
                        (0..c * c)
                            .map(|_| {
                                Complex64::new(
                                    rng.random_range(-1.0..1.0),
                                    rng.random_range(-1.0..1.0),
                                )
                            })
                            .collect()
                    })
                    .collect();
                let turn: Vec<Matrix3<f64>> = (0..counts.len())
                    .map(|_| Matrix3::from_fn(|_, _| rng.random_range(-1.0..1.0)))
                    .collect();
                let t = Tile4::from_lanes(&mats, c);
                for (i, pairs) in multi.iter().enumerate() {
                    let mut partners: Vec<usize> =
                        pairs.iter().flat_map(|&(j, k)| [j, k]).collect();
                    partners.sort_unstable();
                    partners.dedup();
                    let sensor = (i, &pairs[..], &partners[..]);
                    let (v4, p4) =
                        rotated_group(&t, &layout, sensor, &turn, &mut Partners4::default());
                    for (l, s) in mats.iter().enumerate() {
                        let bin = Bin { c, s };
                        let (v, p) =
                            rotated_bin(bin, &layout, sensor, &turn, &mut Partners::default());
                        for ch in 0..3 {
                            assert_eq!(v[ch].to_bits(), v4[ch].0[l].to_bits(), "{counts:?}");
                            assert_eq!(p[ch].to_bits(), p4[ch].0[l].to_bits(), "{counts:?}");
                        }
                    }
                }
            }
        }
    }
}
