//! The passes over the bins of one estimate: the tiles the bins are
//! gathered in, the first pass (both noise estimates and the relative
//! responses' terms at each bin), and the split of a pass's bins over two
//! threads.

use std::sync::atomic::{AtomicUsize, Ordering};

use nalgebra::Matrix3;
use rustfft::num_complex::Complex64;

use super::bin_plan::{BinPlan, MULTI, MULTI_PROD, ROW, THREE, THREE_PROD, TWO};
use super::groups::{Group, groups_serve, pass_one_group};
use super::kernels::{Bin, PairInverse, noise_with, pair_inverse, sleeman};
use super::lanes::{L, Tile4};
use super::response::response_terms;
use super::{ILL_CONDITIONED, Layout};
use crate::pipeline::csd::CsdMatrix;

/// Bins gathered at a time: a tile of 9 channels fits in L2.
pub(super) const TILE_BINS: usize = 128;

thread_local! {
    /// The gathered tile of [`estimate_with`], kept for the thread's next.
    static TILE: std::cell::Cell<Vec<Complex64>> = const { std::cell::Cell::new(Vec::new()) };
    /// The tile the second thread of [`over_chunks`] gathers into, kept
    /// by the thread that starts it.
    static OTHER_TILE: std::cell::Cell<Vec<Complex64>> = const { std::cell::Cell::new(Vec::new()) };
}

/// Calls `f` for each bin of `wanted` (ascending) with its full matrix,
/// gathered a tile at a time so that the reads stream through memory.
pub(super) fn for_each_bin(
    m: &CsdMatrix,
    wanted: &[usize],
    tile: &mut Vec<Complex64>,
    mut f: impl FnMut(Bin, usize),
) {
    let channels = m.channels();
    let cc = channels * channels;
    let mut at = 0;
    while at < wanted.len() {
        let k0 = wanted[at];
        let mut end = at;
        while end < wanted.len() && wanted[end] < k0 + TILE_BINS {
            end += 1;
        }
        m.gather(k0, wanted[end - 1] - k0 + 1, tile);
        for &k in &wanted[at..end] {
            let bin = Bin {
                c: channels,
                s: &tile[(k - k0) * cc..(k - k0 + 1) * cc],
            };
            f(bin, k);
        }
        at = end;
    }
}

/// What pass one finds over a chunk of the bins: a row per bin (`ROW`
/// per channel), per bin and sensor whether `S_kj` was ill-conditioned,
/// and per response plan its motion-dominated bins' terms.
pub(super) struct PassOne {
    pub(super) rows: Vec<f64>,
    pub(super) ill: Vec<bool>,
    pub(super) good: Vec<Vec<(usize, Matrix3<Complex64>)>>,
}

#[allow(clippy::too_many_arguments)]
pub(super) fn pass_one(
    m: &CsdMatrix,
    layout: &Layout,
    plan: &BinPlan,
    psd: &[Vec<f64>],
    fit_bins: &[usize],
    chunk: &[usize],
    tile: &mut Vec<Complex64>,
    groups: bool,
) -> PassOne {
    let (channels, sensors) = (layout.channels(), layout.sensors.len());
    let mut out = PassOne {
        rows: vec![f64::NAN; chunk.len() * channels * ROW],
        ill: vec![false; chunk.len() * sensors],
        // Every bin may give a term: reserved, not grown by copying.
        good: (plan.responses.iter())
            .map(|p| match p {
                Some(_) if !fit_bins.is_empty() => Vec::with_capacity(chunk.len()),
                _ => Vec::new(),
            })
            .collect(),
    };
    let unset = PairInverse {
        inv: None,
        cond: f64::INFINITY,
    };
    let mut inverses = vec![unset; plan.inverses.len()];
    // Bin by bin: the bins `bins`, whose rows start at `first`.
    let mut by_bin =
        |out: &mut PassOne, bins: &[usize], first: usize, tile: &mut Vec<Complex64>| {
            let mut at = first;
            for_each_bin(m, bins, tile, |bin, k| {
                for (x, &(oj, ok, n)) in inverses.iter_mut().zip(&plan.inverses) {
                    *x = match n {
                        2 => pair_inverse::<2>(bin, oj, ok),
                        _ => pair_inverse::<3>(bin, oj, ok),
                    };
                }
                let row = &mut out.rows[at * channels * ROW..(at + 1) * channels * ROW];
                let ill = &mut out.ill[at * sensors..(at + 1) * sensors];
                estimate_bin(bin, layout, plan, &inverses, row, ill);
                at += 1;
                if fit_bins.binary_search(&k).is_err() {
                    return;
                }
                for (response, good) in plan.responses.iter().zip(&mut out.good) {
                    let Some(p) = response else { continue };
                    let noise = |a: usize| plan.has_multi[a].then(|| row[a * ROW + MULTI]);
                    if let Some(x) = response_terms(bin, k, p, psd, noise) {
                        good.push((k, x));
                    }
                }
            });
        };
    // Four neighbouring bins at a time where they can be (see groups.rs).
    let groups = groups && groups_serve(plan);
    let (mut t4, mut inv4) = (Tile4::new(), Vec::new());
    let width = channels * ROW;
    let mut at = 0;
    while at < chunk.len() {
        let k = chunk[at];
        if !(groups && at + L <= chunk.len() && chunk[at + L - 1] == k + L - 1) {
            by_bin(&mut out, &chunk[at..at + 1], at, tile);
            at += 1;
            continue;
        }
        t4.load(m, k);
        let fit = std::array::from_fn(|l| fit_bins.binary_search(&(k + l)).is_ok());
        let group = Group {
            rows: &mut out.rows[at * width..(at + L) * width],
            ill: &mut out.ill[at * sensors..(at + L) * sensors],
            good: &mut out.good,
        };
        if !pass_one_group(&t4, k, layout, plan, &mut inv4, psd, fit, group) {
            out.rows[at * width..(at + L) * width].fill(f64::NAN);
            out.ill[at * sensors..(at + L) * sensors].fill(false);
            by_bin(&mut out, &chunk[at..at + L], at, tile);
        }
        at += L;
    }
    out
}

/// Estimates above this much work (see [`BinPlan::work`]) are shared
/// between the calling thread and one more: below it a thread's start
/// costs more than it saves.
pub(super) const WORTH_A_THREAD: usize = 4096;

/// Bins a thread of [`over_chunks`] takes at a time: a multiple of the
/// lanes, and small enough that the faster thread takes more of them.
const PIECE_BINS: usize = 64;

/// Runs `f` over `wanted`, on two threads where `work` is worth it, and
/// returns each chunk with what `f` made of it, in order. The two take
/// pieces of [`PIECE_BINS`] bins in turn from a shared counter, so that
/// the thread that gets more of a core (the other core also runs the
/// pipeline's main thread) does more of them: in halves, the first done
/// waited for the other. Every bin is computed by the same code whichever
/// thread takes it, and a bin's estimates do not depend on its neighbours,
/// so the results are the same bits either way.
pub(super) fn over_chunks<R: Send>(
    wanted: &[usize],
    work: usize,
    f: impl Fn(&[usize], &mut Vec<Complex64>) -> R + Sync,
) -> Vec<(&[usize], R)> {
    // The calling thread's tile is kept for its next estimate: it is a few
    // hundred kB, and each fresh one was mapped and page-faulted in (the
    // worker estimates at every update).
    let mut tile = TILE.take();
    // One piece or less: a second thread would find nothing to take.
    let out = if work < WORTH_A_THREAD || wanted.len() <= PIECE_BINS {
        vec![(wanted, f(wanted, &mut tile))]
    } else {
        let next = AtomicUsize::new(0);
        let take = |tile: &mut Vec<Complex64>| {
            let mut done = Vec::new();
            loop {
                let at = next.fetch_add(1, Ordering::Relaxed) * PIECE_BINS;
                if at >= wanted.len() {
                    return done;
                }
                let piece = &wanted[at..(at + PIECE_BINS).min(wanted.len())];
                done.push((at, piece, f(piece, tile)));
            }
        };
        let mut other_tile = OTHER_TILE.take();
        let mut pieces = std::thread::scope(|scope| {
            let other = std::thread::Builder::new()
                .name("huddle-estimate".into())
                .spawn_scoped(scope, || take(&mut other_tile));
            let mut mine = take(&mut tile);
            // No thread to be had: this one has taken every piece.
            if let Ok(handle) = other {
                mine.extend(
                    handle
                        .join()
                        .unwrap_or_else(|e| std::panic::resume_unwind(e)),
                );
            }
            mine
        });
        OTHER_TILE.set(other_tile);
        pieces.sort_unstable_by_key(|&(at, _, _)| at);
        pieces.into_iter().map(|(_, piece, r)| (piece, r)).collect()
    };
    TILE.set(tile);
    out
}

/// Both noise estimates of every channel at one bin (uncorrected), with
/// what their variances need, into `row` (`ROW` per channel); and per
/// sensor whether a pair's `S_kj` was ill-conditioned, into `ill`.
pub(super) fn estimate_bin(
    bin: Bin,
    layout: &Layout,
    plan: &BinPlan,
    inverses: &[PairInverse],
    row: &mut [f64],
    ill: &mut [bool],
) {
    for (i, s) in layout.sensors.iter().enumerate() {
        for (c, pairs) in plan.three_pairs[i].iter().enumerate() {
            let a = s.offset + c;
            if pairs.is_empty() {
                // One other sensor with this channel: Holcomb's two-sensor
                // estimate, an upper bound.
                if let Some(b) = plan.two_sensor[i][c] {
                    row[a * ROW + TWO] = bin.get(a, a).re - bin.get(a, b).norm();
                }
                continue;
            }
            let (mut sum, mut prod) = (0.0, 0.0);
            for &(j, l) in pairs {
                let b = layout.sensors[j].offset + c;
                let d = layout.sensors[l].offset + c;
                let (n, p) = sleeman(|x, y| bin.get(x, y), a, b, d);
                sum += n;
                prod += p;
            }
            row[a * ROW + THREE] = sum / pairs.len() as f64;
            row[a * ROW + THREE_PROD] = prod / pairs.len() as f64;
        }
        let pairs = &plan.multi_pairs[i];
        if pairs.is_empty() {
            continue;
        }
        let n = s.channels.len();
        let (mut est, mut prod) = ([0.0f64; 3], [0.0f64; 3]);
        for (&(j, l), &x) in pairs.iter().zip(&plan.inverse_of[i]) {
            let (oj, ol) = (layout.sensors[j].offset, layout.sensors[l].offset);
            let (noise, uv, cond): ([f64; 3], [f64; 3], f64) = match n {
                2 => {
                    let (x, p, c) = noise_with::<2>(bin, inverses[x], s.offset, oj, ol);
                    ([x[0], x[1], 0.0], [p[0], p[1], 0.0], c)
                }
                _ => noise_with::<3>(bin, inverses[x], s.offset, oj, ol),
            };
            ill[i] |= cond.is_nan() || cond > ILL_CONDITIONED;
            for c in 0..n {
                est[c] += noise[c] / pairs.len() as f64;
                prod[c] += uv[c] / pairs.len() as f64;
            }
        }
        for c in 0..n {
            row[(s.offset + c) * ROW + MULTI] = est[c];
            row[(s.offset + c) * ROW + MULTI_PROD] = prod[c];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Split over two threads, the chunks are `wanted` in order, each with
    /// what `f` made of it; below the threshold, one chunk.
    #[test]
    fn chunks_come_back_whole_and_in_order() {
        let wanted: Vec<usize> = (0..1000).map(|k| 3 * k + 1).collect();
        let f = |chunk: &[usize], _: &mut Vec<Complex64>| {
            // Uneven work, so that the threads take different shares.
            let spin: usize = chunk.iter().map(|k| (0..k % 97).sum::<usize>()).sum();
            (chunk.iter().map(|k| k * k).collect::<Vec<_>>(), spin)
        };
        for (work, split) in [(WORTH_A_THREAD, true), (WORTH_A_THREAD - 1, false)] {
            let parts = over_chunks(&wanted, work, f);
            assert_eq!(parts.len() > 1, split);
            let bins: Vec<usize> = parts.iter().flat_map(|(c, _)| c.iter().copied()).collect();
            assert_eq!(bins, wanted);
            for (chunk, (squares, _)) in &parts {
                assert_eq!(*squares, chunk.iter().map(|k| k * k).collect::<Vec<_>>());
                assert!(chunk.len() <= if split { PIECE_BINS } else { wanted.len() });
            }
        }
    }
}
